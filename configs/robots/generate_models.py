#!/usr/bin/env python3
"""Writes the project's robot models (URDF) from the figures below.

Figures (masses, centres of mass, inertias, link offsets, axes, limits) are those of an
Aliengo-class quadruped and a Z1-class 6-DoF arm, taken from the public reference
descriptions; the limits follow the paper authors' controller (design-notes section 2).
The MuJoCo models next to them are generated from these URDFs by `dwmpc model mjcf`
(see README.md); a test checks that they stay consistent.

usage: python3 configs/robots/generate_models.py   (from the repository root)
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def inertial(mass, com, inertia):
    ixx, ixy, ixz, iyy, iyz, izz = inertia
    return (f'    <inertial>\n      <origin xyz="{com[0]} {com[1]} {com[2]}" rpy="0 0 0"/>\n'
            f'      <mass value="{mass}"/>\n'
            f'      <inertia ixx="{ixx}" ixy="{ixy}" ixz="{ixz}" iyy="{iyy}" iyz="{iyz}" izz="{izz}"/>\n'
            f'    </inertial>\n')


def link(name, mass=None, com=(0, 0, 0), inertia=None, sphere=None):
    body = inertial(mass, com, inertia) if mass is not None else ''
    if sphere is not None:  # a collision sphere at the link origin: the foot's contact
        body += f'    <collision>\n      <geometry>\n        <sphere radius="{sphere}"/>\n      </geometry>\n    </collision>\n'
    return f'  <link name="{name}">\n{body}  </link>\n'


def joint(name, kind, parent, child, xyz, axis=None, limit=None):
    s = f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    s += f'    <origin xyz="{xyz[0]} {xyz[1]} {xyz[2]}" rpy="0 0 0"/>\n'
    if axis is not None:
        s += f'    <axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>\n'
    if limit is not None:
        lo, hi, effort, vel = limit
        s += f'    <limit lower="{lo}" upper="{hi}" effort="{effort}" velocity="{vel}"/>\n'
    return s + '  </joint>\n'


TORQUE = 44.0
HIP = (-1.22, 1.22, TORQUE, 20.0)
THIGH = (-1.57, 1.57, TORQUE, 20.0)
CALF = (-2.775, -0.646, TORQUE, 15.89)
FOOT_RADIUS = 0.0265
# The standing pose (an SRDF group_state for `dwmpc robot init`): hips splayed, knees bent.
STANDING = {'hip': 0.2, 'thigh': 0.8, 'calf': -1.8}
ROTOR_HIP = (0.146, (0, 0, 0), (0.000138702, 0, 0, 8.3352e-05, 0, 8.3352e-05))
ROTOR_THIGH = (0.146, (0, 0, 0), (8.3352e-05, 0, 0, 0.000138702, 0, 8.3352e-05))
ROTOR_CALF = (0.132, (0, 0, 0), (0.000145463, 0, 0, 0.000133031, 0, 0.000145463))


def leg(prefix, fx, fy):
    """fx = +1 front / -1 hind, fy = +1 left / -1 right."""
    s = ''
    s += joint(f'{prefix}_hip_joint', 'revolute', 'trunk', f'{prefix}_hip', (fx * 0.2407, fy * 0.051, 0),
               (1, 0, 0), HIP)
    s += link(f'{prefix}_hip', 1.993, (-fx * 0.022191, fy * 0.015144, -1.5e-05),
              (0.002446735, -fx * fy * 0.00059805, fx * 1.945e-06, 0.003925876, fy * 1.284e-06, 0.004148145))
    s += joint(f'{prefix}_hip_rotor_joint', 'fixed', 'trunk', f'{prefix}_hip_rotor', (fx * 0.139985, fy * 0.051, 0))
    s += link(f'{prefix}_hip_rotor', *ROTOR_HIP)
    s += joint(f'{prefix}_thigh_joint', 'revolute', f'{prefix}_hip', f'{prefix}_thigh', (0, fy * 0.0868, 0),
               (0, 1, 0), THIGH)
    s += link(f'{prefix}_thigh', 0.639, (-0.005607, -fy * 0.003877, -0.048199),
              (0.004173855, fy * 1.0284e-05, -0.000318874, 0.004343802, fy * 0.000109233, 0.000340136))
    s += joint(f'{prefix}_thigh_rotor_joint', 'fixed', f'{prefix}_hip', f'{prefix}_thigh_rotor', (0, fy * 0.0298, 0))
    s += link(f'{prefix}_thigh_rotor', *ROTOR_THIGH)
    s += joint(f'{prefix}_calf_joint', 'revolute', f'{prefix}_thigh', f'{prefix}_calf', (0, 0, -0.25), (0, 1, 0), CALF)
    s += link(f'{prefix}_calf', 0.207, (0.002781, 6.3e-05, -0.142518),
              (0.002129279, 3.9e-08, 5.757e-06, 0.002141463, -5.16e-07, 3.7583e-05))
    s += joint(f'{prefix}_calf_rotor_joint', 'fixed', f'{prefix}_thigh', f'{prefix}_calf_rotor', (0, -fy * 0.0997, 0))
    s += link(f'{prefix}_calf_rotor', *ROTOR_CALF)
    s += joint(f'{prefix}_foot_joint', 'fixed', f'{prefix}_calf', f'{prefix}_foot', (0, 0, -0.25))
    s += link(f'{prefix}_foot', 0.06, (0, 0, 0), (1.6854e-05, 0, 0, 1.6854e-05, 0, 1.6854e-05), FOOT_RADIUS)
    return s


def quadruped_body():
    s = link('trunk', 11.644, (0.008811, 0.003839, 0.000273),
             (0.051944892, 0.001703617, 0.000235941, 0.24693924, 0.000119783, 0.270948307))
    for prefix, fx, fy in (('FL', 1, 1), ('FR', 1, -1), ('RL', -1, 1), ('RR', -1, -1)):
        s += leg(prefix, fx, fy)
    return s


def arm(parent, mount):
    ARM = 30.0
    s = joint('arm_mount_joint', 'fixed', parent, 'arm_link00', mount)
    s += link('arm_link00', 0.47247481, (-0.00334984, -0.00013615, 0.02495843),
              (0.00037937, -3.5e-07, -1.037e-05, 0.00041521, -9.9e-07, 0.00053066))
    chain = [
        ('arm_joint1', 'arm_link00', 'arm_link01', (0, 0, 0.0585), (0, 0, 1), (-2.618, 2.618, ARM, 3.1415),
         (0.67332551, (2.47e-06, -0.00025198, 0.02317169),
          (0.00128328, -6e-08, -4e-07, 0.00071931, 5e-07, 0.00083936))),
        ('arm_joint2', 'arm_link01', 'arm_link02', (0, 0, 0.045), (0, 1, 0), (0.0, 2.967, 60.0, 3.1415),
         (1.19132258, (-0.11012601, 0.00240029, 0.00158266),
          (0.00102138, 0.00062358, 5.13e-06, 0.02429457, -2.1e-06, 0.02466114))),
        ('arm_joint3', 'arm_link02', 'arm_link03', (-0.35, 0, 0), (0, 1, 0), (-2.880, 0.0, ARM, 3.1415),
         (0.83940874, (0.10609208, -0.00541815, 0.03476383),
          (0.00108061, -8.669e-05, -0.00208102, 0.00954238, -1.332e-05, 0.00886621))),
        ('arm_joint4', 'arm_link03', 'arm_link04', (0.218, 0, 0.057), (0, 1, 0), (-1.518, 1.518, ARM, 3.1415),
         (0.56404563, (0.04366681, 0.00364738, -0.00170192),
          (0.00031576, 8.13e-05, 4.091e-05, 0.00092996, -5.96e-06, 0.00097912))),
        ('arm_joint5', 'arm_link04', 'arm_link05', (0.07, 0, 0), (0, 0, 1), (-1.344, 1.344, ARM, 3.1415),
         (0.38938492, (0.03121533, 0.0, 0.00646316),
          (0.00017605, 4e-07, 5.689e-05, 0.00055896, -1.3e-07, 0.0005386))),
        ('arm_joint6', 'arm_link05', 'arm_link06', (0.0492, 0, 0), (1, 0, 0), (-2.793, 2.793, ARM, 3.1415),
         (0.28875807, (0.0241569, -0.00017355, -0.00143876),
          (0.00018328, 1.22e-06, 5.4e-07, 0.0001475, 8e-08, 0.0001468))),
    ]
    for name, p, c, xyz, axis, lim, (m, com, inertia) in chain:
        s += joint(name, 'revolute', p, c, xyz, axis, lim)
        s += link(c, m, com, inertia)
    # Gripper held closed: two fixed links; the end-effector frame sits at the jaw tip.
    s += joint('arm_gripper_joint', 'fixed', 'arm_link06', 'arm_gripper', (0.051, 0, 0))
    s += link('arm_gripper', 0.52603655, (0.04764427, -0.00035819, -0.00249162),
              (0.00038683, -3.59e-06, 7.662e-05, 0.00068614, 2.09e-06, 0.00066293))
    s += joint('arm_gripper_jaw_joint', 'fixed', 'arm_gripper', 'arm_gripper_jaw', (0.049, 0, 0))
    s += link('arm_gripper_jaw', 0.27621302, (0.01320633, 0.00476708, 0.00380534),
              (0.00017716, 1.683e-05, -1.786e-05, 0.00026787, 2.62e-06, 0.00035728))
    s += joint('arm_ee_joint', 'fixed', 'arm_gripper', 'arm_ee', (0.12, 0, 0))
    s += link('arm_ee')
    return s


def write(name, body, comment):
    text = (f'<?xml version="1.0"?>\n<!-- {comment} Written by generate_models.py; edit that, not this. -->\n'
            f'<robot name="{name}">\n{body}</robot>\n')
    with open(os.path.join(HERE, f'{name}.urdf'), 'w') as f:
        f.write(text)


def write_srdf(name, extra_joints=()):
    lines = [f'<?xml version="1.0"?>\n<!-- The standing pose of {name}. Written by generate_models.py; edit that, not this. -->',
             f'<robot name="{name}">', '  <group_state name="standing" group="all">']
    for prefix, fy in (('FL', 1), ('FR', -1), ('RL', 1), ('RR', -1)):
        for part in ('hip', 'thigh', 'calf'):
            value = STANDING[part] * (fy if part == 'hip' else 1)
            lines.append(f'    <joint name="{prefix}_{part}_joint" value="{value}"/>')
    for joint_name, value in extra_joints:
        lines.append(f'    <joint name="{joint_name}" value="{value}"/>')
    lines += ['  </group_state>', '</robot>']
    with open(os.path.join(HERE, f'{name}.srdf'), 'w') as f:
        f.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    write('quadruped', quadruped_body(), 'Aliengo-class quadruped, 12 joints, about 25 kg.')
    write('quadruped_arm', quadruped_body() + arm('trunk', (0.05, 0, 0.057)),
          'The quadruped with a Z1-class 6-DoF arm on the trunk, 18 joints.')
    write_srdf('quadruped')
    write_srdf('quadruped_arm', [(f'arm_joint{i + 1}', v) for i, v in enumerate((0.0, 1.0, -1.0, 0.0, 0.0, 0.0))])
