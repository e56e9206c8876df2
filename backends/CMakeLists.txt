# NLP backends. Each is a static library (for tests and benchmarks) plus a plugin module
# that the registry loads at run time.
add_subdirectory(sqp)
add_subdirectory(ipopt)
add_subdirectory(nlopt)
