# REMUS 100's depth and heading step (PythonVehicleSimulator's demo, main.py's remus100
# 'depthHeadingAutopilot' case): from rest at the surface, dive to 30 m and turn to 50 deg with
# the propeller at 1525 rpm, no current; PVS's integral sliding-mode heading autopilot and PI
# depth / PID pitch autopilot with PVS's gains (docs/auv.md). PVS steps the plant by forward
# Euler at its sample time 0.02 s; here the plant (pose, velocity, fin and rpm states) steps
# by RK4 at 0.02 s, the commands held, the autopilot at 0.02 s as PVS's. Run it beside PVS
# (N = 30000 samples) to compare the two tools.
name: remus100-depth-heading
description: REMUS 100 depth (30 m) and heading (50 deg) step, PVS's autopilots
vehicle: ../../vehicles/remus100.yaml

simulation:
  horizon: 600           # s (PVS: N = 30000 samples of 0.02 s)
  plant_step: 0.02       # s
  control_period: 0.02   # s, PVS's sampleTime
  log_decimation: 5      # a row every 0.1 s
  settling_time: 400     # s: max |error| after the dive and the turn

initial:
  eta: [0, 0, 0, 0, 0, 0]   # m, rad: at the surface
  nu: [0, 0, 0, 0, 0, 0]    # at rest

reference:
  setpoint:
    depth: 30        # m, PVS z_d
    heading_deg: 50  # deg, PVS psi_d
    rpm: 1525        # PVS n_d

controllers:
  ismc-pid:
    type: depth-heading   # PVS's gains (DepthHeadingAutopilotParams)
