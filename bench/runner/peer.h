// igacast bench-peer MANIFEST --out DIR: the peer's side of the benchmark (issue 12):
// VTK's pipelines, run by scripts/bench_peer.py on the export of a scene, leave one
// triangle file per configuration (peer_mesh.h) and a manifest of them with VTK's
// filter times; this casts every file at the view's pixel centres (Embree), times the
// BVH build and the cast at the job's size, casts once more at the error size and
// compares that with the cached truth exactly as `igacast bench` compares its own
// renders (truth_cache.h), and merges the results into DIR/results.json as the group
// `peer` (peer.cpp says what a result holds).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace igacast::bench {

inline constexpr const char* kPeerGroup = "peer";

struct PeerOptions {
  std::string manifest;    // written by scripts/bench_peer.py
  std::string out;         // DIR/results.json (merged into, or made)
  std::string cache;       // truth renders (default OUT/truth-cache)
  std::string root = ".";  // the manifest's scene path is relative to it
  std::string commit;      // recorded in results.json
  bool quiet = false;
};

int runBenchPeer(const PeerOptions& o);

// The merge: `fresh` (results of the peer group, all of scene file `sceneFile` and view
// `view`) and `skipped` (configurations not run there, each {"label", "reason"}) take
// the place of the peer group's results and skips of that view in `doc`; every other
// result, of other groups and other views, is kept in its order.
void mergePeerResults(nlohmann::json& doc, const std::string& sceneFile, const std::string& view,
                      const nlohmann::json& fresh, const nlohmann::json& skipped);

}  // namespace igacast::bench
