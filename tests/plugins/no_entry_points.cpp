// A shared library that is not a dwmpc plugin.
extern "C" __attribute__((visibility("default"))) int something_else() { return 3; }
