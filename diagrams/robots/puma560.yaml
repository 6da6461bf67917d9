# Unimation PUMA 560, standard Denavit-Hartenberg convention: the consensus parameter set of Corke &
# Armstrong-Helouvry, "A search for consensus among model parameters reported for the PUMA 560 robot",
# ICRA 1994 (inertial data from Armstrong, Khatib & Burdick 1986), exactly as the Robotics Toolbox for MATLAB
# ships it in models/mdl_puma560.m ("params of 8/95"; joint limits from Wang & Chen, IEEE T-RA 7(4), 1991).
#
# Units: m, rad, kg, kg m^2. Per link: com = centre of mass in the link's DH frame, inertia about the centre of
# mass in that frame as [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] (the toolbox's order). Jm, B and Tc are referred to the
# motor side; G is the gear ratio (negative where motor and joint turn in opposite senses). On the link side the
# drive adds G^2 Jm to the inertia and G^2 B qd + |G| Tc(sign qd) of friction. Tc = [Tc+, Tc-]: Tc+ acts for
# qd > 0, Tc- for qd < 0.
# Frame 0 is at the shoulder (d1 = 0, as mdl_puma560; the Python toolbox's Puma560 puts d1 = 0.672 m, the
# height above the mounting surface). Gravity load is the torque that holds the arm still.
#
# Drives (not part of mdl_puma560, which has no torque limits and no encoders):
# tau_max = 97.6, 186.4, 89.4, 24.2, 20.1, 21.3 N m at the joints: the limits widely used with the Robotics
# Toolbox PUMA 560 model in the control literature. encoder_counts = 4000 is an ASSUMPTION: a 1000-line quadrature
# encoder on each motor shaft, so the joint resolution is 2 pi / (4000 |G|) (2.5e-5 rad on joint 1, G = 62.61).
# robot_dynamics with `ideal: true` ignores both (the paper's idealised arm).
name: puma560
description: Unimation PUMA 560 (standard DH, Corke & Armstrong-Helouvry consensus parameters, mdl_puma560)
convention: standard
gravity: [0, 0, -9.81]
links:
  - {a: 0, alpha: pi/2, d: 0, qlim: [-160deg, 160deg],
     mass: 0, com: [0, 0, 0], inertia: [0, 0.35, 0, 0, 0, 0],
     # Only the inertia about the joint axis (Iyy) is known; m1 = 0 (Armstrong found no value and it does not
     # enter tau1). Not a physical body, so the triangle-inequality check is off.
     lumped: true,
     Jm: 200e-6, G: -62.6111, B: 1.48e-3, Tc: [0.395, -0.435],
     tau_max: 97.6, encoder_counts: 4000}
  - {a: 0.4318, alpha: 0, d: 0, qlim: [-45deg, 225deg],
     mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539, 0, 0, 0],
     Jm: 200e-6, G: 107.815, B: 0.817e-3, Tc: [0.126, -0.071],
     tau_max: 186.4, encoder_counts: 4000}
  - {a: 0.0203, alpha: -pi/2, d: 0.15005, qlim: [-225deg, 45deg],
     mass: 4.8, com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.0125, 0, 0, 0],
     # The published tensor breaks the triangle inequality (0.066 + 0.0125 < 0.086): kept as published.
     lumped: true,
     Jm: 200e-6, G: -53.7063, B: 1.38e-3, Tc: [0.132, -0.105],
     tau_max: 89.4, encoder_counts: 4000}
  - {a: 0, alpha: pi/2, d: 0.4318, qlim: [-110deg, 170deg],
     mass: 0.82, com: [0, 0.019, 0], inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0],
     Jm: 33e-6, G: 76.0364, B: 71.2e-6, Tc: [11.2e-3, -16.9e-3],
     tau_max: 24.2, encoder_counts: 4000}
  - {a: 0, alpha: -pi/2, d: 0, qlim: [-100deg, 100deg],
     mass: 0.34, com: [0, 0, 0], inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0],
     Jm: 33e-6, G: 71.923, B: 82.6e-6, Tc: [9.26e-3, -14.5e-3],
     tau_max: 20.1, encoder_counts: 4000}
  - {a: 0, alpha: 0, d: 0, qlim: [-266deg, 266deg],
     mass: 0.09, com: [0, 0, 0.032], inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0],
     Jm: 33e-6, G: 76.686, B: 36.7e-6, Tc: [3.96e-3, -10.5e-3],
     tau_max: 21.3, encoder_counts: 4000}
configurations:
  qz: [0, 0, 0, 0, 0, 0]              # zero angles, L-shaped pose
  qr: [0, pi/2, -pi/2, 0, 0, 0]       # ready pose, arm up
  qs: [0, 0, -pi/2, 0, 0, 0]          # arm stretched out horizontally along x
  qn: [0, pi/4, pi, 0, pi/4, 0]       # nominal non-singular pose (the toolbox's; q3 = pi is outside qlim)
