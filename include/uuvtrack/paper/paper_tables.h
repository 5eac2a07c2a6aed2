#pragma once
/// The paper's Tables 1-3 (IAE and ITAE per DOF for each controller and condition) and ours
/// beside them. The paper's numbers ship as data: data/paper-tables.csv (built in).

#include <map>
#include <string>
#include <vector>

#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {

struct PaperValue {
  int table = 0;           ///< 1, 2, 3 = condition
  std::string metric;      ///< "IAE" or "ITAE"
  std::string dof;         ///< "x" ... "psi"
  std::string controller;  ///< "fdo-ntsmc", "bsmc", "ntsmc"
  double value = 0;
};

/// Every value of the paper's three tables.
const std::vector<PaperValue>& paper_table_values();

/// Our results per condition (index 0 = condition 1), each controller by name.
using ConditionResults = std::vector<std::vector<RunResult>>;

/// tables.csv: table,condition,metric,dof,controller,ours,paper,status (one value per row;
/// ours is nan when that run diverged).
std::string tables_csv(const ConditionResults& ours);

/// tables.md: Tables 1-3 in the paper's layout, ours beside the paper's, with the differences
/// explained.
std::string tables_markdown(const ConditionResults& ours);

}  // namespace uuvtrack
