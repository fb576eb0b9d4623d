#pragma once
// A sweep's grid figure (the paper's Fig. 3 left, Fig. 4, the bars beside the paper's
// numbers) and its Markdown table, for mtc sweep and mtc reproduce.
#include <string>
#include <utility>
#include <vector>

#include "env/baseline.h"
#include "eval/results.h"

namespace mtc::eval {

// One line of a grid figure: a run's (or the all-HV baseline's) metric per setting.
struct GridCurve {
  std::string name;
  std::vector<std::string> labels;
  std::vector<double> x;  // density (ring, figure eight) or the setting's axis value
  std::vector<env::Moments> values;
};

// A sweep's curves under `name`: the policy's, then all-HV's (x: the density where there is
// one, else the setting's axis value).
std::pair<GridCurve, GridCurve> curves_from_rows(const std::string& name,
                                                 const std::vector<SweepRow>& rows);

// The grid figure of an environment: mean speed vs density (ring: Fig. 3 left, figure
// eight: Fig. 4 left), merge bars per inflow pair (Fig. 4 right), bottleneck outflow bars
// (with the paper's numbers beside), intersection speed bars. First curve: all-HV.
std::string write_grid_figure(const std::string& dir, const std::string& stem,
                              const std::string& env, const std::vector<GridCurve>& curves,
                              std::string* warning);
// Convenience for one run's sweep.
std::string write_grid_figure(
    const std::string& dir, const std::string& stem, const std::string& env,
    const std::vector<std::pair<std::string, std::vector<SweepRow>>>& runs, std::string* warning);

// The sweep as a Markdown table (policy, all-HV, gain).
std::string sweep_table(const std::vector<SweepRow>& rows);

}  // namespace mtc::eval
