#pragma once
// The workbench's session file (`lgp-session`, docs/plan-json.md "Sessions"): what a search in
// the workbench was and what it showed, so that Open session gives the same tree, candidates
// and paths again and the same view of them. The search is deterministic in its iterations, so
// a session records the scene and the iterations, not the tree's bytes: Open runs the search
// again, refines the same candidates and checks the result against the tree and candidates
// recorded beside (the `plan` and `tree` documents, which `lgp verify` and any JSON tool read
// as they read an exported plan and tree). The JSON library stays inside engine/src/io.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lgp/search/mcts.hpp"

namespace lgp::io {

inline constexpr int kSessionFormatVersion = 1;
/// Bytes of a session file at most (its plan and tree included: io/limits.hpp's plan limit).
std::size_t maxSessionBytes();

/// What the workbench showed (Open session restores it).
struct SessionView {
  std::optional<std::uint64_t> candidate;  // the shown candidate's final-state hash (none: scene)
  std::optional<std::uint64_t> ghost;      // the ghost candidate's, none without a ghost
  int node = -1;                           // the selected tree node, -1 none
  std::string clip = "path";               // what the timeline plays: "path", "keyframes"
  double time = 0;                         // seconds into it (>= 0, finite)
  float speed = 1;                         // 0.1 .. 4
  bool loop = true, robot = true, trails = false, follow = false, pairs = true;
  bool treeAsList = false;
  // The viewport's orbit camera; absent: the scene framed.
  bool camera = false;
  double target[3] = {0, 0, 0};
  double distance = 2.5, azimuth = 0, elevation = 0.6;  // metres, radians
};

/// One candidate as the search left it: what the replay must give again.
struct SessionCandidate {
  std::uint64_t stateHash = 0;
  double score = 0;
  bool feasible = false;                                           // level 1
  std::string level2 = "not requested", level3 = "not requested";  // levelStatusName
};

struct Session {
  std::string scenePath;  // where the scene was loaded from ("" generated)
  // The scene with the options in effect as scene::writeScene writes it, file paths absolute,
  // planner.rollouts the iterations the search ran (planner.seconds unlimited).
  std::string sceneYaml;
  // The search options a scene file does not hold.
  search::Mode mode = search::Mode::kGuided;
  double exploration = 0;
  int topK = 0;
  bool boundStop = true;
  int levels = 3;      // planner::RefineOptions::levels in effect
  int iterations = 0;  // the search's iterations (>= 0)
  // Candidates refined on request (Planner::refineCandidate), by final-state hash.
  std::vector<std::uint64_t> refined;
  SessionView view;
  // The result recorded: tree nodes and the candidates, best first.
  int nodes = 0;
  std::vector<SessionCandidate> candidates;
};

/// The session document: `session` plus the plan (an `lgp-plan` document, planJson's text) and
/// the tree (an `lgp-snapshot` document, snapshotJson's text), embedded as JSON values. Throws
/// std::invalid_argument when either text is not JSON.
std::string sessionJson(const Session& session, const std::string& planJson,
                        const std::string& treeJson);

/// Reads a session document back (the `plan` and `tree` members are not read here: readPlan
/// reads the plan of a session file). Throws lgp::InputError naming the file, the line and
/// column of a syntax error, or the field (e.g. "view.time") with what was expected.
Session parseSession(const std::string& text, const std::string& path);
Session readSession(const std::string& path);

}  // namespace lgp::io
