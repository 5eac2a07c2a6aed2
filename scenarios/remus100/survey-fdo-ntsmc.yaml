# REMUS 100 on survey.yaml's lawnmower (20 m, 1.5 m/s, 0.3 m/s current at 45 deg to the legs,
# ALOS guidance), flown two ways side by side:
#  - fdo-ntsmc: the paper's FDO-NTSMC closing the DOFs the actuators reach, surge (through the
#    propeller), pitch (the stern planes) and yaw (the rudder), its model the hull's reduced to
#    them; its force goes to rpm and deflections by the allocation (docs/auv.md, "Force
#    controllers"); pitch follows the depth through the autopilot's outer loop, yaw the
#    guidance's heading through a reference filter;
#  - ismc-pid: PVS's autopilot, as in survey.yaml (its numbers are survey.yaml's).
# The README's table ("Underactuated AUVs") is from this file and its variants (commands there).
name: remus100-survey-fdo-ntsmc
description: REMUS 100 survey, FDO-NTSMC on [x, theta, psi] beside PVS's autopilot, ALOS
vehicle: ../../vehicles/remus100.yaml

simulation:
  horizon: 1500          # s
  plant_step: 0.02       # s
  control_period: 0.02   # s
  log_decimation: 5      # a row every 0.1 s
  settling_time: 400     # s

initial:
  eta: [0, 0, 20, 0, 0, 0]   # m, rad: at the first waypoint, on depth
  nu: [1.5, 0, 0, 0, 0, 0]   # m/s: at survey speed

environment:
  current:
    speed: 0.3           # m/s
    direction: pi/4      # rad, towards north-east

reference:
  path:
    waypoints:
      - [0, 0, 20]
      - [500, 0, 20]
      - [500, 100, 20]
      - [0, 100, 20]
      - [0, 200, 20]
      - [500, 200, 20]
    speed: 1.5
    guidance: {kind: alos, lookahead: 20, gain: 0.001}
    acceptance_radius: 30
    settling_distance: 500
    leg_settling_distance: 100

control:
  dofs: [x, theta, psi]  # surge, pitch, yaw: what the propeller, stern planes and rudder reach
  min_fin_speed: 0.3     # m/s: below it the fins are held at zero (they cannot act)
  heading_filter: 0.3    # rad/s: psi_d, r_d from the guidance's heading
  # depth to pitch: theta_d = 0.1 ((z - z_d) + z_int / 100), z_d filtered at 0.02 rad/s (defaults)

controllers:
  fdo-ntsmc:
    type: fdo-ntsmc      # the paper's gains
  ismc-pid:
    type: depth-heading
    heading: {wn_d: 0.3, r_max: 0.15}
