# REMUS 100, a torpedo-shaped AUV with a tail rudder, stern planes and one propeller, after
# Fossen's PythonVehicleSimulator (PVS), src/python_vehicle_simulator/vehicles/remus100.py at
# commit c717e073d7a839dcb5956cf20c595132f1fa249a (class remus100, __init__ and dynamics()),
# the same model as MSS CRAFT/AUV/models/remus100.m. Every number below is PVS's; "derived"
# values are what PVS computes from them (run on that commit), given for checking.
#
# The loader reads `hull`, `fins` and `propeller` into the plant of docs/auv.md (the
# fins' deflections and the propeller's rpm are plant states); its xdot equals PVS's
# remus100.dynamics() (tests/model/auv_plant_test.cpp).
#
# Units SI, angles in rad unless a key ends in _deg; Fossen's body frame (x forward, y
# starboard, z down, origin CO at the hull's centre).
name: remus100
source: >-
  Fossen, PythonVehicleSimulator remus100.py (c717e07); Fossen (2021), Handbook of Marine Craft
  Hydrodynamics and Motion Control, 2nd ed., Sec. 8.4.2; Allen, Vorus and Prestero (2000),
  "Propulsion system performance enhancements on REMUS AUVs", OCEANS 2000 (drag and propeller).
dofs: [x, y, z, phi, theta, psi]
rho: 1026                   # kg/m^3, self.rho
g: 9.81                     # m/s^2, g
hull:
  length: 1.6               # m, self.L
  diameter: 0.19            # m, self.diam; spheroid semi-axes a = L/2 = 0.8, b = diam/2 = 0.095
  # Mass of the spheroid m = 4/3 pi rho a b^2 (derived 31.0293849758 kg); W = B = m g
  # (derived 304.398266613 N): neutrally buoyant. Inertia about the CG: I_x = 2/5 m b^2,
  # I_y = I_z = 1/5 m (a^2 + b^2); M_RB moved to the CO by H(r_bg)^T M_RB,CG H(r_bg).
  r_G: [0, 0, 0.02]         # m, self.r_bg, CG below the CO
  r_B: [0, 0, 0]            # m, self.r_bb
  # Added mass by Lamb's k-factors of the spheroid (e = sqrt(1 - (b/a)^2), alpha_0, beta_0,
  # k1, k2, k'): M_A = diag(m k1, m k2, m k2, r44 I_x, k' I_y, k' I_y), derived
  # diag(0.8389085933, 29.4376366157, 29.4376366157, 0.0336048239, 3.4262101147, 3.4262101147).
  added_roll_inertia_ratio: 0.3   # r44, A_44 = r44 I_x
  # C_A's terms (4,0), (0,4), (4,2), (2,4), (5,0), (0,5), (5,1), (1,5) (0-based) are set to
  # zero: PVS, "CA-terms in roll, pitch and yaw can destabilize the model if quadratic
  # rotational damping is missing" (the Munk moment among them).
  zero_munk_terms: true
  # Linear damping D = diag(M11 / T_surge, M22 / T_sway, M33 / T_heave, 2 zeta_roll w_roll M44,
  # 2 zeta_pitch w_pitch M55, M66 / T_yaw), w_roll, w_pitch = sqrt(W (z_G - z_B) / M44, M55);
  # surge and sway scaled by exp(-3 U_r), "vanish at high speed where quadratic drag and lift
  # forces dominate".
  T_surge: 20               # s
  T_sway: 20                # s
  T_heave: 20               # s, = T_sway, "equal for a cylinder-shaped AUV"
  zeta_roll: 0.3
  zeta_pitch: 0.8
  T_yaw: 1                  # s
  linear_damping_fade: 3    # s/m, the 3 in exp(-3 U_r)
  # forceLiftDrag(diam, S, CD_0, alpha, U_r): hull lift and drag, span b = diam, area
  # S = 0.7 L diam (derived 0.2128 m^2), CD_0 = Cd pi b^2 / S (derived 0.0559596191), Oswald
  # e = 0.7, alpha = atan2(w_r, u_r).
  wetted_area_ratio: 0.7    # S = 0.7 L diam, "70% of rectangle L * diam"
  drag_coefficient: 0.42    # Cd, from Allen et al. (2000)
  # crossFlowDrag(L, diam, diam, nu_r): 20 strips, Hoerner's 2-D coefficient at B/2T = 0.5.
  cross_flow_strips: 20
fins:                       # fin.h: force 1/2 rho U_f^2 A C_L delta along axis x e_x
  - name: rudder            # delta_r, "Tail rudder"
    position: [-0.8, 0, 0]  # m, x_r = -a
    axis: [0, 0, -1]        # PVS's sign: Y_r = -1/2 rho U_rh^2 A_r CL_delta_r delta_r
    area: 0.0133            # m^2, A_r = 2 S_fin, S_fin = 0.00665
    lift_slope: 0.5         # 1/rad, CL_delta_r
    max_deflection_deg: 15  # deltaMax_r
    time_constant: 0.1      # s, T_delta
  - name: stern_plane       # delta_s, "Stern plane (double)"
    position: [-0.8, 0, 0]  # m, x_s = -a
    axis: [0, 1, 0]         # Z_s = -1/2 rho U_rv^2 A_s CL_delta_s delta_s
    area: 0.0133            # m^2, A_s = 2 S_fin
    lift_slope: 0.7         # 1/rad, CL_delta_s
    max_deflection_deg: 15  # deltaMax_s
    time_constant: 0.1      # s, T_delta
propeller:                  # propeller.h
  diameter: 0.14            # m, D_prop, "5.5 inches"
  # K_T, K_Q linear in J through MSS wageningen(0, 1, 0.718, 3) and wageningen(0.6632, 1,
  # 0.718, 3): 3 blades, blade-area ratio 0.718; J_max = 0.944 * 2.5 / (0.14 * 1525 / 60).
  kt0: 0.4566               # KT_0
  kt_max: 0.1798            # KT_max at j_max (slope (KT_max - KT_0) / Ja_max)
  kq0: 0.0700               # KQ_0
  kq_max: 0.0312            # KQ_max at j_max
  j_max: 0.6632             # Ja_max
  wake_fraction: 0.056      # Va = 0.944 U, U the speed over ground (not nu_r)
  thrust_deduction: 0.1     # t_prop
  roll_moment_factor: 0.1   # K = K_prop / 10, "scaled down by a factor of 10 to match exp. results"
  max_rpm: 1525             # nMax, "maximum speed of 2.5 m/s ... at 1525 rpm"
  time_constant: 1.0        # s, T_n
