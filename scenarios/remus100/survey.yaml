# REMUS 100 on a lawnmower survey at 20 m depth, 1.5 m/s, in a 0.3 m/s current flowing at
# 45 deg to the legs (towards bearing 45 deg: across the north-south legs and the east
# crossings alike), following the waypoints by adaptive line-of-sight guidance (ALOS, MSS
# ALOSpsi: the crab angle the current imposes is estimated and compensated). The autopilot is
# PVS's (integral SMC heading, PI depth / PID pitch) with a speed loop on the propeller;
# docs/auv.md has the equations. Compare the guidance laws with (README, "Underactuated AUVs")
#   uuvtrack run scenarios/remus100/survey.yaml --out X --set \
#     'reference.path.guidance={kind: los, lookahead: 20}'
# The cross-track metrics count after the first leg (500 m) and, on each leg, from 100 m after
# its start (the turn onto it is left out; the 100 m crossings count not at all).
name: remus100-survey
description: REMUS 100 lawnmower survey at 20 m, 1.5 m/s, 0.3 m/s current at 45 deg, ALOS
vehicle: ../../vehicles/remus100.yaml

simulation:
  horizon: 1500          # s: 1700 m of legs at 1.5 m/s and the turns
  plant_step: 0.02       # s, RK4 of pose, velocity, fins and rpm (PVS's sample time)
  control_period: 0.02   # s
  log_decimation: 5      # a row every 0.1 s
  settling_time: 400     # s, for the per-DOF max |error|

initial:
  eta: [0, 0, 20, 0, 0, 0]   # m, rad: at the first waypoint, on depth
  nu: [1.5, 0, 0, 0, 0, 0]   # m/s: at survey speed

environment:
  current:
    speed: 0.3           # m/s
    direction: pi/4      # rad, towards north-east: 45 deg to every leg

reference:
  path:
    waypoints:           # NED, m: 500 m survey legs north and back, 100 m crossings east
      - [0, 0, 20]
      - [500, 0, 20]
      - [500, 100, 20]
      - [0, 100, 20]
      - [0, 200, 20]
      - [500, 200, 20]
    speed: 1.5                       # m/s, held by the propeller's speed loop
    guidance: {kind: alos, lookahead: 20, gain: 0.001}   # Delta m, gamma rad/(m s) (MSS's)
    acceptance_radius: 30            # m: about REMUS 100's turning radius at 1.5 m/s (26 m)
    settling_distance: 500           # m: the cross-track metrics count after the first leg,
    leg_settling_distance: 100       # m: and on each leg from 100 m after its start (the turn)

controllers:
  ismc-pid:
    type: depth-heading
    heading: {wn_d: 0.3, r_max: 0.15}   # rad/s: a reference model fast enough for the turns
