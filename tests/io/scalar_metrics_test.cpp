// The scalar metrics (include/uuvtrack/simulation/scalar_metrics.h) reach metrics.json and
// metrics.md from their table alone: each row's key and value, its column and value.

#include "uuvtrack/simulation/scalar_metrics.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

TEST(ScalarMetrics, EachRowIsWrittenToMetricsJsonAndMetricsMd) {
  const Scenario s = builtin_paper_scenario(1);
  RunResult r;
  r.controller = "c";
  r.dofs = s.dofs();
  for (size_t i = 0; i < kScalarMetrics.size(); ++i)
    r.metrics.*kScalarMetrics[i].member = 1.25 + static_cast<double>(i);  // a value per row
  const nlohmann::json json = nlohmann::json::parse(metrics_json(s, {r}));
  const std::string md = metrics_markdown(s, {r});
  std::string head = "| controller |", row = "| c |";
  for (size_t i = 0; i < kScalarMetrics.size(); ++i) {
    const ScalarMetric& m = kScalarMetrics[i];
    EXPECT_EQ(json["controllers"]["c"][m.name].get<double>(), 1.25 + static_cast<double>(i))
        << m.name;
    head += std::string(" ") + m.column + " |";
    row += " " + significant(1.25 + static_cast<double>(i)) + " |";
  }
  EXPECT_NE(md.find(head + "\n"), std::string::npos) << md;
  EXPECT_NE(md.find(row + "\n"), std::string::npos) << md;
}

}  // namespace
}  // namespace uuvtrack
