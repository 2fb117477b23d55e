#pragma once
// What the planner publishes: an immutable picture of the search, plain values only. Nothing in
// a Snapshot points into live engine state, so the UI, the CLI and the JSON export read it on any
// thread while the search goes on. Also what the planner answers about one node of a snapshot
// (NodeEvaluation, Planner::inspect).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lgp/core/pose.hpp"
#include "lgp/geom/shape.hpp"
#include "lgp/kin/model.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/logic/state.hpp"
#include "lgp/scene/scene.hpp"
#include "lgp/search/evaluation.hpp"
#include "lgp/search/evaluation_log.hpp"
#include "lgp/search/mcts.hpp"
#include "lgp/search/tree.hpp"

namespace lgp::planner {

enum class RunState : std::uint8_t {
  kIdle,      // nothing searched yet (or reset)
  kRunning,   // the search thread is iterating
  kPaused,    // stopped in the middle; start() resumes, step(n) runs n iterations
  kFinished,  // a budget is spent, the tree is exhausted, or stop() was called
  kFailed,    // the search threw: Snapshot::message says what; reset() starts over
};
const char* runStateName(RunState s);  // "idle", "running", "paused", "finished", "failed"

/// What is constant about a table or object of the scene, with what is needed to draw it.
struct BodyModel {
  std::string name;
  std::string kind;  // "table", or scene::objectKindName: "block", "cylinder", "board", "cup"
  geom::ShapeType shape = geom::ShapeType::kBox;  // Box or Cylinder (a cup: its cylinder)
  Vec3 size = Vec3::Zero();  // Box: full extents (sx, sy, sz); Cylinder: (radius, height, 0); m
  std::string mesh;          // cups drawn as a mesh: the file, else ""
  double mass = 0.0;         // kg (scene::Object::mass()); 0 for a table (fixed in the world)
};

/// One shape of a robot link, to draw (the robot is drawn at a configuration q by
/// robotShapePoses).
struct RobotShape {
  int link = 0;                                   // index into RobotModel::links
  geom::ShapeType shape = geom::ShapeType::kBox;  // Box, Cylinder, Sphere, Capsule or Mesh
  Vec3 size = Vec3::Zero();                       // as geom::Shape::size, metres
  Pose local;                                     // the shape centre in its link's frame
  std::string mesh;                               // Mesh: the file
  Vec3 scale = Vec3::Ones();  // Mesh: factor per axis of the file's vertices (URDF's scale)
  Vec4 rgba = Vec4::Zero();   // the URDF material's colour (linear RGBA); all zero: none given
};

/// The scene's robot as the UI draws it: its links' shapes (a link's visual geometry where it has
/// any, as a URDF's <visual> elements give it, else its collision shapes), its rest configuration
/// and the chain that places the shapes at any configuration (immutable, shared by every
/// snapshot).
struct RobotModel {
  std::vector<std::string> links;   // link names, parents first (scene order)
  std::vector<std::string> joints;  // per link: its URDF joint's name (empty: none, or no URDF)
  std::vector<RobotShape> shapes;
  VecX home;  // the configuration the scene starts in (scene robot coordinates; size 0: no robot)
  std::shared_ptr<const kin::Model> kinematics;  // the robot's chain alone (null: no robot)

  int coordinates() const { return static_cast<int>(home.size()); }
  bool empty() const { return shapes.empty(); }
};

/// The bodies of a scene, listed once (Model/Data: every configuration of a snapshot is a pose
/// vector in this order). Built once per scene load and shared by every snapshot of it.
struct SceneModel {
  std::vector<BodyModel> bodies;   // tables, then objects, in scene order
  std::vector<Pose> initialPoses;  // the scene's poses, the same order
  int numTables = 0;               // bodies[0, numTables) are the tables
  RobotModel robot;                // the scene's robot (empty when the scene has none)

  int size() const { return static_cast<int>(bodies.size()); }
};

/// The model of `scene`'s bodies and robot.
std::shared_ptr<const SceneModel> sceneModel(const scene::Scene& scene);

/// World pose of every RobotModel::shapes entry with the robot at `q` (RobotModel::coordinates()
/// entries; empty: home). Throws std::invalid_argument for a q of another size.
std::vector<Pose> robotShapePoses(const SceneModel& model, const VecX& q = VecX());

/// A body at a pose: a plan document's object (io::readPlan), the physics verifier's input.
struct Body : BodyModel {
  Pose pose;  // world pose of the shape's centre, metres
};

/// Every body of the model at `poses` (one per body; empty: the initial poses).
std::vector<Body> bodiesAt(const SceneModel& model, const std::vector<Pose>& poses = {});
/// The same for a scene (builds its model).
std::vector<Body> bodiesAt(const scene::Scene& scene, const std::vector<Pose>& poses = {});

/// One node of the search tree, flattened. Parents come before their children.
struct TreeNode {
  int id = 0;
  int parent = -1;
  int depth = 0;
  std::string action;           // PDDL text of the action from the parent ("" at the root)
  std::uint64_t stateHash = 0;  // State::hash() of the node's state
  int visits = 0;
  int inFlight = 0;
  double mean = 0.0;  // mean backed-up value (score, less the infeasibility penalty)
  double best = 0.0;  // best backed-up value (meaningless while visits == 0)
  // The evaluation that gave `best` (Planner::inspect answers with its state and sequence):
  // its index in Snapshot::evaluations (-1 while visits == 0), its final state's hash (the
  // node's own stateHash only when the node itself was evaluated), its number of actions (tree
  // path + rollout) and whether its level-1 result came from the evaluation cache.
  int bestEvaluation = -1;
  std::uint64_t bestStateHash = 0;
  int bestActions = 0;
  bool bestFromCache = false;
  bool lastFromCache = false;  // the latest evaluation backed up through it was a cache hit
  int children = 0;
  int untried = 0;  // successors not yet expanded (MCTS)
  bool terminal = false;
  bool exhausted = false;
  std::array<search::LevelStats, search::kNumLevels> levels{};
};

/// A top-K candidate and its end configuration (data of the snapshot's model).
struct CandidateView {
  search::Candidate candidate;  // actions, results per level (r, f, score, poses), trajectory
  std::vector<Pose> poses;      // the end configuration, one pose per model body: the level-1
                                // poses, or the initial ones where the evaluator gave none
};

struct Snapshot {
  std::uint64_t version = 0;  // grows by one with every publication
  RunState state = RunState::kIdle;
  std::string message;  // why it stopped or failed; "" while running
  search::StopReason stop = search::StopReason::kNone;
  search::Options options;  // the options in effect
  search::Counters counters;
  int totalNodes = 1;                     // nodes in the tree
  std::vector<TreeNode> nodes;            // the first min(totalNodes, Options::snapshotNodes) nodes
  std::vector<CandidateView> candidates;  // best first
  // Levels 2 and 3 (the planner's refinement of its best candidates, refine.hpp): the levels a
  // plan must pass, the candidate that is the plan (index into candidates: the best that passed
  // every one of them; -1 none yet), and refinements queued or running.
  int levels = 1;
  int plan = -1;
  int refining = 0;
  std::shared_ptr<const SceneModel> model;  // the scene's bodies (never null), shared by every
                                            // snapshot of one scene load
  // The search's evaluation log (never null): the records TreeNode::bestEvaluation indexes,
  // shared by every snapshot of one search (until reset) and append-only, so this snapshot's
  // indices stay valid while the search goes on.
  std::shared_ptr<const search::EvaluationLog> evaluations;
  std::string sceneName;
};

/// What Planner::inspect answers about a tree node: the evaluation that gave it its value
/// (TreeNode::best), ready to be solved again (levels::inspectLevel1(scene, problem, finalState,
/// seed) reproduces the search's solve), and the node's own state.
struct NodeEvaluation {
  int node = -1;           // the tree node asked about
  int depth = 0;           // its depth (actions from the root)
  bool evaluated = false;  // false: nothing to inspect, `reason` says why
  std::string reason;      // !evaluated: one sentence ("node 7 has not been evaluated yet ...")
  logic::State nodeState;  // the node's own symbolic state (when the node exists)

  // The best evaluation through the node (evaluated only).
  int evaluation = -1;                       // its index in Snapshot::evaluations
  logic::State finalState;                   // the state level 1 solved
  std::uint64_t stateHash = 0;               // finalState.hash() (TreeNode::bestStateHash)
  std::vector<logic::GroundAction> actions;  // the whole sequence from the initial state
  std::vector<std::string> actionTexts;      // logic::toString of each, PDDL style
  std::uint64_t seed = 0;  // search::evaluationSeed(options.seed, stateHash): the search's seed
  int leaf = -1;           // the deepest tree node of the sequence: `node` or a descendant
  int treeActions = 0;     // actions of the sequence along the tree (the leaf's depth)
  int rolloutActions = 0;  // actions of the rollout beyond the leaf
  int iteration = -1;      // the 0-based iteration that backed it up
  double value = 0.0;      // its backed-up value: the node's best
  bool feasible = false;   // level 1 found its end configuration feasible
  bool fromCache = false;  // the search took its result from the evaluation cache

  /// Where the final state comes from, one line: "the node's own state", "a rollout of 3 actions
  /// beyond it", "descendant node 57 (2 actions below) and a rollout of 4 actions".
  std::string source() const;
};

}  // namespace lgp::planner
