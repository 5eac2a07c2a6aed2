#include "uuvtrack/paper/paper_tables.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "uuvtrack/paper/builtin.h"

namespace uuvtrack {

namespace {

const std::vector<std::string> kTableControllers{"fdo-ntsmc", "bsmc", "ntsmc"};  // paper's order
const std::vector<std::string> kTableNames{
    "Table 1: Performance comparison of three methods (condition 1, time-varying disturbance)",
    "Table 2: Performance comparison of three methods under step disturbance (condition 2)",
    "Table 3: Performance comparison of three methods under amplitude limitation (condition 3)"};

const RunResult* find(const std::vector<RunResult>& results, const std::string& name) {
  for (const RunResult& r : results)
    if (r.controller == name) return &r;
  return nullptr;
}

/// The DOFs of the paper's tables, in its order.
constexpr std::array<std::string_view, 5> kPaperDofNames{"x", "y", "z", "theta", "psi"};

int dof_index(const std::string& dof) {
  for (int i = 0; i < kMaxDofs; ++i)
    if (kPoseNames[static_cast<size_t>(i)] == dof) return i;
  throw std::logic_error("unknown DOF " + dof);
}

/// Our value, nan when the run is missing or diverged.
double ours(const ConditionResults& results, int table, const std::string& metric,
            const std::string& dof, const std::string& controller) {
  if (table < 1 || static_cast<size_t>(table) > results.size()) return std::nan("");
  const RunResult* r = find(results[static_cast<size_t>(table - 1)], controller);
  if (!r || r->status != RunStatus::Ok) return std::nan("");
  const Vec6& v = metric == "IAE" ? r->metrics.IAE : r->metrics.ITAE;
  return v[dof_index(dof)];
}

std::string status(const ConditionResults& results, int table, const std::string& controller) {
  if (table < 1 || static_cast<size_t>(table) > results.size()) return "not run";
  const RunResult* r = find(results[static_cast<size_t>(table - 1)], controller);
  if (!r) return "not run";
  if (r->status == RunStatus::Ok) return "ok";
  return fmt::format("diverged at {:.3f} s", r->diverged_at_s);
}

double paper(int table, const std::string& metric, const std::string& dof,
             const std::string& controller) {
  for (const PaperValue& v : paper_table_values())
    if (v.table == table && v.metric == metric && v.dof == dof && v.controller == controller)
      return v.value;
  throw std::logic_error("paper table value missing");
}

}  // namespace

const std::vector<PaperValue>& paper_table_values() {
  static const std::vector<PaperValue> values = [] {
    std::vector<PaperValue> out;
    const auto text = builtin_file("data/paper-tables.csv");
    if (!text) throw std::logic_error("data/paper-tables.csv is not built in");
    std::istringstream in{std::string(*text)};
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header) {
        header = false;
        continue;
      }
      std::istringstream fields(line);
      PaperValue v;
      std::string table, value;
      std::getline(fields, table, ',');
      std::getline(fields, v.metric, ',');
      std::getline(fields, v.dof, ',');
      std::getline(fields, v.controller, ',');
      std::getline(fields, value, ',');
      v.table = std::stoi(table);
      v.value = std::stod(value);
      out.push_back(v);
    }
    return out;
  }();
  return values;
}

std::string tables_csv(const ConditionResults& results) {
  std::string out = "table,condition,metric,dof,controller,ours,paper,status\n";
  for (int table = 1; table <= 3; ++table)
    for (const std::string metric : {"IAE", "ITAE"})
      for (const std::string_view dof : kPaperDofNames)
        for (const std::string& c : kTableControllers)
          out += fmt::format("{},condition{},{},{},{},{},{},{}\n", table, table, metric, dof, c,
                             ours(results, table, metric, std::string(dof), c),
                             paper(table, metric, std::string(dof), c), status(results, table, c));
  return out;
}

std::string tables_markdown(const ConditionResults& results) {
  std::string out =
      "# Tables 1-3: ours beside the paper's\n\n"
      "IAE = int |e| dt, ITAE = int t |e| dt over 0-60 s (Eqs. 38-39), e = eta - eta_d; x, y, z in "
      "m, "
      "theta and psi in rad. Each cell: **ours** / paper. Ratio = ours / paper.\n\n"
      "Exact agreement is not expected: the paper does not print its vehicle's parameters, "
      "the initial desired pose, the BSMC law or gains, the step sizes or the limits of "
      "condition 3; uuvtrack's choices for them are in docs/model.md (section 6). "
      "Compare the orderings between controllers, not the digits.\n";
  constexpr double deg = 180.0 / M_PI;
  out += fmt::format(
      "\nThe paper does not give the unit of its theta and psi rows. Ours are in rad, with the "
      "value in deg beside it: FDO-NTSMC's condition-1 IAE in deg ({:.2f}, {:.2f}) against the "
      "paper's ({:.2f}, {:.2f}) suggests deg, but the paper's other angle values do not follow "
      "one unit consistently.\n",
      ours(results, 1, "IAE", "theta", "fdo-ntsmc") * deg,
      ours(results, 1, "IAE", "psi", "fdo-ntsmc") * deg, paper(1, "IAE", "theta", "fdo-ntsmc"),
      paper(1, "IAE", "psi", "fdo-ntsmc"));
  for (int table = 1; table <= 3; ++table) {
    out += fmt::format("\n## {}\n\n", kTableNames[static_cast<size_t>(table - 1)]);
    for (const std::string& c : kTableControllers) {
      const std::string s = status(results, table, c);
      if (s != "ok") out += fmt::format("- **{}: {}** (its values are left out)\n", c, s);
    }
    out +=
        "\n| index | DOF | FDO-NTSMC ours / paper | ratio | BSMC ours / paper | ratio | NTSMC ours "
        "/ paper | ratio |\n"
        "|---|---|---|---|---|---|---|---|\n";
    for (const std::string metric : {"IAE", "ITAE"})
      for (const std::string_view dof_view : kPaperDofNames) {
        const std::string dof(dof_view);
        out += fmt::format("| {} | {}_e |", metric, dof);
        for (const std::string& c : kTableControllers) {
          const double o = ours(results, table, metric, dof, c);
          const double p = paper(table, metric, dof, c);
          const bool angle = dof == "theta" || dof == "psi";
          if (std::isnan(o))
            out += fmt::format(" - / {:.4f} | - |", p);
          else if (angle)  // ours in rad, and in deg in case the paper's angle rows are in deg
            out += fmt::format(" **{:.4f}** ({:.4f} in deg) / {:.4f} | {:.2f} |", o,
                               o * 180.0 / M_PI, p, o / p);
          else
            out += fmt::format(" **{:.4f}** / {:.4f} | {:.2f} |", o, p, o / p);
        }
        out += "\n";
      }
  }
  return out;
}

}  // namespace uuvtrack
