# BlueROV2 Heavy holding a pose 3 m deep in a JONSWAP sea (Hs 0.5 m, Tp 6 s, gamma 3.3, spread
# as cos^2 around waves travelling towards north-east): the only disturbance is the sea. The
# waves' water velocity at the body enters the relative velocity as a current does, and their
# acceleration the inertial force through the added mass and Froude-Krylov (docs/waves.md).
# At 3 m the orbital velocity of the peak (k = 0.11 1/m) is e^(-0.34) = 0.71 of the surface's.
# Every key is documented in docs/waves.md; units SI, angles in rad.
name: bluerov2-station-keeping-waves
description: BlueROV2 Heavy station keeping 3 m deep in a JONSWAP sea, Hs 0.5 m, Tp 6 s, 6 DOF
vehicle: ../../vehicles/bluerov2-heavy.yaml

simulation:
  horizon: 120           # s: twenty peak periods
  plant_step: 0.001      # s
  control_period: 0.01   # s: a 100 Hz controller
  log_decimation: 5      # a CSV row every 0.05 s
  settling_time: 20      # s

initial:
  eta: [0, 0, 3, 0, 0, 0]   # m, rad: on the station
  nu: [0, 0, 0, 0, 0, 0]

reference:
  waypoints:   # one pose held: the station, 3 m deep
    points:
      - {t: 0,   pose: [0, 0, 3, 0, 0, 0]}
      - {t: 120, pose: [0, 0, 3, 0, 0, 0]}

environment:
  waves:
    jonswap: {Hs: 0.5, Tp: 6, gamma: 3.3}   # m, s, -
    direction: 0.785    # rad: travelling towards north-east
    spreading: 1        # cos^2 around it
    components: 200     # frequencies in [0.52, 5.2] rad/s (half to five times the peak)

seed: 1   # the sea's phases, frequencies and directions (random_streams.h)

controllers:
  fdo-ntsmc:
    ntsmc: {p: 5, q: 7, k: 1, alpha: 0.7, kappa: 2}
    fdo: {beta1: 2.2, beta2: 2.6, beta3: 0.8, L: 30}
  ntsmc:
    ntsmc: {p: 5, q: 7, k: 1, alpha: 0.7, kappa: 2}
  bsmc:
    bsmc: {c1: 1, c2: 2, eps: 0.5, phi: 0.05}
