#pragma once
/// Turning run results into the output folder of docs/output-format.md.

#include <filesystem>
#include <string>
#include <vector>

#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {

/// The CSV time series of one run: '# ' comment lines (provenance, units), a header, rows.
std::string log_csv(const Scenario& scenario, const RunResult& result);

/// NAME.measurements.csv of a run with an estimator: one row per aiding measurement, in
/// arrival order (docs/output-format.md): t_arrival, t_valid (s), sensor, decision (accepted,
/// rejected, too_late), y1..y3 its value, inn1..inn3 the innovation, nis, outlier (0/1).
std::string measurements_csv(const Scenario& scenario, const RunResult& result);

/// The columns of a run's CSV, in order: t, the eleven (N-wide) groups eta ... s, then the real
/// plant's optional groups, present as the scenario has them: thruster forces f_NAME and the
/// allocation's residual res_DOF (thrusters), vc_n vc_e vc_d (a current), DOF_m (measured pose:
/// a pose sensor that is not ideal), VEL_m (measured velocity).
struct LogColumns {
  std::vector<std::string> names;
  DofSet dofs = DofSet::all();
  bool thrusters = false, current = false, pose_measured = false, velocity_measured = false;
  bool estimator = false;   ///< *_hat, var_*, inn_*, nees (docs/navigation.md)
  bool waves = false;       ///< wave_elevation, vw_n vw_e vw_d (docs/waves.md)
  bool delta_true = false;  ///< delta_true_* after delta_* (where it is computed)
  /// A torpedo AUV (docs/auv.md): its actuators (delta_r delta_s n ...), their commands
  /// (*_cmd), psi_d theta_d u_d; with a path also cross_track vertical_track along_path leg
  /// crab_angle.
  int auv_actuators = 0;  ///< 0: not a torpedo AUV
  bool auv_path = false;
  bool auv_allocation = false;  ///< a force controller's run: fin_saturated, fins_effective
};
LogColumns log_columns(const Scenario& scenario, const RunResult& result);

/// One logged sample's values in the order of `columns.names` (into `out`, cleared first);
/// `auv` is its torpedo AUV's row (RunResult::auv_log, the same index) when columns has them.
void log_row_values(const LogRow& row, const LogColumns& columns, std::vector<double>& out,
                    const AuvLogRow* auv = nullptr);

/// metrics.json: the scenario as run and every metric of every controller.
std::string metrics_json(const Scenario& scenario, const std::vector<RunResult>& results);

/// metrics.md: the same as Markdown tables.
std::string metrics_markdown(const Scenario& scenario, const std::vector<RunResult>& results);

/// `x` to `digits` significant figures for people to read (metrics.md, the console): fixed
/// notation from 1e-3 to 1e5 ("0.4661", "14.03", "489.2", "0.002519"), else scientific
/// ("2.519e-05"); "0" for zero, "nan", "inf", "-inf".
std::string significant(double x, int digits = 4);

/// Checks before anything runs that `dir` may become an output folder (output_folder.h: it is
/// missing, empty or a uuvtrack output folder) and that a staging folder can be made beside
/// it; creates its parent folders. Otherwise an InputError "<label> DIR: exists and is not a
/// directory" (or "... is not a uuvtrack output folder ...") or an OutputError (cannot
/// create). The CLI passes the label "--out".
void prepare_output_dir(const std::filesystem::path& dir,
                        const std::string& label = "output folder");

/// Writes DIR/NAME.csv per result (and NAME.measurements.csv with an estimator), metrics.json, metrics.md, scenario.yaml and the marker
/// .uuvtrack-output, each atomically (metrics.json last), into DIR as it is: callers that
/// replace an output folder write into a StagedFolder's path(). Creates DIR if needed. Throws
/// OutputError naming the file when one cannot be written.
void write_run_folder(const std::filesystem::path& dir, const Scenario& scenario,
                      const std::vector<RunResult>& results);

}  // namespace uuvtrack
