#include "io/sheet_cuts.h"

#include <Eigen/Geometry>

#include "core/creases/crease_sheet.h"

namespace paperfold::io {

void add_cuts_if_taken(Scene& S, const std::vector<std::vector<Vec2>>& patterns, const std::vector<std::vector<Vec3>>& lips,
                       const std::string& source, const std::string& what, std::vector<Message>& warnings) {
  if (patterns.empty()) return;
  for (size_t c = 0; c < patterns.size(); ++c) S.cuts.push_back({patterns[c], lips[c], lips[c]});
  const Validation v = validate_scene(S, S.settings);
  std::string why;
  for (const Message& m : v.errors)
    if (why.empty() && (m.code.rfind("cut", 0) == 0 || m.text.find("cuts[") != std::string::npos)) why = m.text;
  if (why.empty() && v.ok() && !S.creases.empty() && lies_flat(S)) {  // the crease solver's sheet must hang together
    Eigen::AlignedBox2d box;
    for (const Vec2& p : S.pattern) box.extend(p);
    const CreaseSheet C = build_crease_sheet(S, S.settings.crease_vertex_tolerance * box.diagonal().norm());
    for (const Message& m : C.messages)
      if (why.empty() && m.severity == Message::Severity::Error) why = m.text;
  }
  if (why.empty()) return;
  const size_t n = patterns.size();
  warnings.push_back({Message::Severity::Warning, "cuts_ignored",
                      source + ": " + std::to_string(n) + " " + what + (n == 1 ? " was" : "s were") + " left out: " + why, -1});
  S.cuts.clear();
}

CutChains chain_cut_edges(const std::map<int, std::vector<int>>& next, const std::set<int>& border) {
  CutChains out;
  std::set<std::pair<int, int>> walked;
  auto is_end = [&](int v) { return border.count(v) || next.at(v).size() != 2; };
  std::vector<int> starts;
  for (const auto& [v, nb] : next)
    if (border.count(v)) starts.push_back(v);
  for (const auto& [v, nb] : next)
    if (!border.count(v) && nb.size() != 2) starts.push_back(v);
  for (int start : starts)
    for (int first : next.at(start)) {
      if (walked.count(std::minmax(start, first))) continue;
      std::vector<int> chain{start};
      for (int prev = start, cur = first;;) {
        walked.insert(std::minmax(prev, cur));
        chain.push_back(cur);
        if (is_end(cur)) break;
        const std::vector<int>& nb = next.at(cur);
        const int after = nb[0] == prev ? nb[1] : nb[0];
        prev = cur, cur = after;
      }
      out.chains.push_back(std::move(chain));
    }
  for (const auto& [v, nb] : next)
    for (int w : nb) out.closed += v < w && !walked.count({v, w});
  return out;
}

}  // namespace paperfold::io
