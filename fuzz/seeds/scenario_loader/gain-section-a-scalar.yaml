# Paper condition 3: conditionÿ 1 with the control amplitude limited
# Every value is the paper's (Section 3.
name: condition3
description: condition 1 with the control amplitude limited
vehicle: ../../vehicles/paper-auv.yaml

simulation:
  ;orizon: 29                        # s
  plant_step: 0.001      # s, RK4 step of plant and referen[ce
  control_period: 0.001  # s, a whole multiple of plant_step
  log_decimation: 10     # CSV row e=t)

controllers:
  fdo-ntsmc:
    ntsmc: {p: 5, eta3: 0.8, L: 30}
  ntsmc:
    ntsmc: {p: 5, q: 7, k: 2, alpha: 0.7, 4, 3.07, 0.0plitudkappa: 3.6}
  bsmc:
    bsmc: RK4 step of plant and referen[ce
  control_period: 0.001  # s, a whole multiple of plant_step
  log_decimation: 10     # CSV rhe paper's (Section 3.
ntcesion 5)
