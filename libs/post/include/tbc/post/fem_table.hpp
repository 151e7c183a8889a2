// The table of the reference cell against the finite-element reference over several runs (issue
// 18, `post fem-table`, `make -C pipelines/tbc fem-compare`): one `post report --fem` report per
// configuration (elastic and creep, plane stress and plane strain), gathered into one JSON and one
// Markdown table: per configuration and cycle point the largest |ours - FEM| of sigma_xx and
// sigma_yy over the probes against the FEM's largest |value| (B and C against A's, as in the
// report), and every probe's differences on that scale. Schema in docs/formats.md ("FEM table").
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace tbc::post {

struct FemTableOptions {
  double bound = 0.05;  ///< the acceptance bound on the worst ratio (issue 18: 5 % of the FEM scale)
  double goal = 0.03;   ///< the goal (3 %)
};

/// Builds the table from (configuration name, report JSON) pairs, in the order given. InputError
/// naming `sources[i]` when a report has no `fem` block or no probes at a point of its `fem.worst`.
nlohmann::json fem_table_json(const std::vector<std::pair<std::string, nlohmann::json>>& reports,
                              const std::vector<std::string>& sources, const FemTableOptions& options = {});

/// The Markdown of a fem_table_json table.
std::string fem_table_markdown(const nlohmann::json& table);

}  // namespace tbc::post
