// The planner service: commands from other threads (start, pause, step, stop, reset, options),
// snapshots that are consistent values, a failing search that becomes a failed state, and a
// stress run of concurrent commands and readers (run it under ThreadSanitizer: build-tsan).
#include "lgp/planner/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "engine/search/search_fixtures.hpp"
#include "lgp/core/error.hpp"
#include "lgp/levels/inspect.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::planner {
namespace {

constexpr double kTimeout = 60.0;  // generous: sanitizers and a loaded machine are slow

scene::Scene tower3() {
  return scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
}

Options randomOptions(int rollouts) {
  Options o;
  o.search.mode = search::Mode::kRandom;
  o.search.rollouts = rollouts;
  o.search.seed = 3;
  o.publishSeconds = 0.005;
  return o;
}

// A synthetic evaluator: score = number of facts, with an optional delay and failure switch.
struct SyntheticEvaluator {
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> failAfter = std::make_shared<std::atomic<int>>(-1);
  std::chrono::microseconds delay{0};

  EvaluatorFactory factory() const {
    return [*this](const scene::Scene&, const logic::Problem&) {
      return [*this](const search::EvaluationRequest& r) {
        const logic::State& s = r.finalState;
        const int n = ++*calls;
        const int limit = failAfter->load();
        if (limit >= 0 && n > limit) throw std::runtime_error("evaluator failed on purpose");
        if (delay.count() > 0) std::this_thread::sleep_for(delay);
        search::Level1Result e;
        e.status = search::LevelStatus::kFeasible;
        e.reward = e.score = static_cast<double>(s.size());
        return e;
      };
    };
  }
};

bool isState(const Snapshot& s, RunState st) { return s.state == st; }

void expectConsistent(const Snapshot& s) {
  ASSERT_FALSE(s.nodes.empty());
  EXPECT_LE(static_cast<int>(s.nodes.size()), s.totalNodes);
  EXPECT_EQ(s.nodes[0].parent, -1);
  for (size_t i = 1; i < s.nodes.size(); ++i) {
    EXPECT_EQ(s.nodes[i].id, static_cast<int>(i));
    EXPECT_GE(s.nodes[i].parent, 0);
    EXPECT_LT(s.nodes[i].parent, static_cast<int>(i));  // parents first
    EXPECT_FALSE(s.nodes[i].action.empty());
  }
  // the root saw every backed-up iteration (taken at the same moment as the counters)
  EXPECT_EQ(s.nodes[0].visits, s.counters.iterations);
  EXPECT_EQ(s.counters.nodes, s.totalNodes);
  for (size_t i = 1; i < s.candidates.size(); ++i)
    EXPECT_FALSE(search::betterCandidate(s.candidates[i].candidate, s.candidates[i - 1].candidate));
}

TEST(Planner, StartsIdleAndRunsToTheBudget) {
  Planner p(tower3(), randomOptions(40));
  auto s = p.snapshot();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->state, RunState::kIdle);
  EXPECT_EQ(s->counters.iterations, 0);
  ASSERT_NE(s->model, nullptr);
  EXPECT_EQ(s->model->size(), 5u);
  EXPECT_EQ(s->model->initialPoses.size(), 5u);
  EXPECT_EQ(s->sceneName, "tower3");
  p.start();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  ASSERT_EQ(s->state, RunState::kFinished) << s->message;
  EXPECT_EQ(s->counters.iterations, 40);
  EXPECT_EQ(s->stop, search::StopReason::kRollouts);
  expectConsistent(*s);
  ASSERT_FALSE(s->candidates.empty());
  const CandidateView& best = s->candidates.front();
  EXPECT_TRUE(best.candidate.levels.level1.feasible());
  EXPECT_NEAR(best.candidate.levels.level1.reward, 30.6, 1e-9);  // the level-1 evaluator
  ASSERT_EQ(best.poses.size(), 5u);
  EXPECT_EQ(s->model->bodies[2].name, "cyl1");
  EXPECT_EQ(s->model->bodies[2].shape, geom::ShapeType::kCylinder);
  EXPECT_TRUE(best.poses[2].pos.isApprox(best.candidate.levels.level1.poses[2].pos));
  // start again: nothing left to do
  p.start();
  s = p.waitFor([&](const Snapshot& x) { return x.version > s->version; }, kTimeout);
  EXPECT_EQ(s->state, RunState::kFinished);
  EXPECT_EQ(s->counters.iterations, 40);
}

// The bodies are listed once per scene load (the model) and shared by every snapshot; each
// configuration is a pose vector of the model's size.
// The robot as drawn: a link's URDF visuals where it has any (with their colours), else its
// collision shapes (all_joints.urdf: base's grey box visual, tool's red sphere; link1 only a
// collision cylinder).
TEST(SceneModel, RobotDrawsUrdfVisualsElseCollisionShapes) {
  const scene::Scene s =
      scene::loadScene(std::string(LGP_SOURCE_DIR) + "/tests/data/urdf/all_joints.yaml");
  const std::shared_ptr<const SceneModel> m = sceneModel(s);
  auto shapesOf = [&](const std::string& link) {
    std::vector<RobotShape> out;
    const auto it = std::find(m->robot.links.begin(), m->robot.links.end(), link);
    EXPECT_NE(it, m->robot.links.end()) << link;
    const int k = static_cast<int>(it - m->robot.links.begin());
    for (const RobotShape& r : m->robot.shapes)
      if (r.link == k) out.push_back(r);
    return out;
  };
  const std::vector<RobotShape> base = shapesOf("base"), tool = shapesOf("tool"),
                                link1 = shapesOf("link1");
  ASSERT_EQ(base.size(), 1u);
  EXPECT_EQ(base[0].shape, geom::ShapeType::kBox);
  EXPECT_TRUE(base[0].rgba.isApprox(Vec4(0.5, 0.5, 0.5, 1)));
  ASSERT_EQ(tool.size(), 1u);  // the tool has no collision shape: its visual alone
  EXPECT_EQ(tool[0].shape, geom::ShapeType::kSphere);
  EXPECT_TRUE(tool[0].rgba.isApprox(Vec4(1, 0, 0, 0.5)));
  ASSERT_EQ(link1.size(), 1u);
  EXPECT_EQ(link1[0].shape, geom::ShapeType::kCylinder);
  EXPECT_TRUE(link1[0].rgba.isZero());  // a collision shape has no colour: the robot's shade
  EXPECT_EQ(robotShapePoses(*m, VecX()).size(), m->robot.shapes.size());
  // Each link's URDF joint name beside it (the workbench's Joints tab names coordinates so).
  ASSERT_EQ(m->robot.joints.size(), m->robot.links.size());
  for (size_t l = 0; l < s.robot.size(); ++l) EXPECT_EQ(m->robot.joints[l], s.robot[l].jointName);
  EXPECT_NE(std::count_if(m->robot.joints.begin(), m->robot.joints.end(),
                          [](const std::string& j) { return !j.empty(); }),
            0);
}

TEST(Planner, SnapshotsShareTheSceneModel) {
  Planner p(tower3(), randomOptions(30));
  const auto idle = p.snapshot();
  p.step(10);
  const auto s =
      p.waitFor([](const Snapshot& x) { return isState(x, RunState::kPaused); }, kTimeout);
  ASSERT_EQ(s->state, RunState::kPaused) << s->message;
  ASSERT_NE(idle, s);
  EXPECT_EQ(idle->model.get(), s->model.get());  // one model, not a copy per snapshot
  const SceneModel& m = *s->model;
  ASSERT_EQ(m.size(), 5);
  EXPECT_EQ(m.numTables, 2);
  EXPECT_EQ(m.bodies[0].kind, "table");
  EXPECT_EQ(m.bodies[0].mass, 0.0);
  EXPECT_EQ(m.bodies[4].name, "board1");
  EXPECT_GT(m.bodies[4].mass, 0.0);
  EXPECT_EQ(m.initialPoses[2].pos, p.scene().objects[0].pose.pos);
  ASSERT_FALSE(s->candidates.empty());
  for (const CandidateView& c : s->candidates) {
    EXPECT_EQ(static_cast<int>(c.poses.size()), m.size());
    EXPECT_EQ(c.poses.size(), c.candidate.levels.level1.poses.size());
  }
  // bodiesAt joins the model and a configuration
  const std::vector<Body> b = bodiesAt(m, s->candidates.front().poses);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b[2].name, "cyl1");
  EXPECT_TRUE(b[2].pose.isApprox(s->candidates.front().poses[2]));
  // every tree node carries its state's hash, and the planner answers with that state
  for (const TreeNode& n : s->nodes) EXPECT_EQ(p.inspect(*s, n.id).nodeState.hash(), n.stateHash);
  // a synthetic evaluator gives no poses: the initial configuration stands in
  SyntheticEvaluator ev;
  Planner q(tower3(), randomOptions(5), ev.factory());
  q.start();
  const auto t =
      q.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  ASSERT_FALSE(t->candidates.empty());
  EXPECT_TRUE(t->candidates.front().candidate.levels.level1.poses.empty());
  EXPECT_EQ(t->candidates.front().poses.size(), 5u);
  EXPECT_NE(t->model.get(), s->model.get());  // another scene load, another model
}

TEST(Planner, StepRunsExactlyThatManyIterations) {
  SyntheticEvaluator ev;
  Planner p(tower3(), randomOptions(1000), ev.factory());
  p.step(5);
  auto s = p.waitFor(
      [](const Snapshot& x) { return isState(x, RunState::kPaused) && x.counters.iterations > 0; },
      kTimeout);
  ASSERT_EQ(s->state, RunState::kPaused) << s->message;
  EXPECT_EQ(s->counters.iterations, 5);
  p.step(3);
  s = p.waitFor(
      [](const Snapshot& x) { return isState(x, RunState::kPaused) && x.counters.iterations > 5; },
      kTimeout);
  EXPECT_EQ(s->counters.iterations, 8);
  expectConsistent(*s);
  EXPECT_THROW(p.step(0), std::invalid_argument);
}

// Steps given faster than they run add up (ten quick taps of S in the workbench).
TEST(Planner, StepsGivenWhileOneRunsAddUp) {
  SyntheticEvaluator ev;
  ev.delay = std::chrono::microseconds(2000);  // each iteration outlasts the calls below
  Planner p(tower3(), randomOptions(1000), ev.factory());
  for (int i = 0; i < 10; ++i) p.step(1);
  auto s = p.waitFor(
      [](const Snapshot& x) {
        return isState(x, RunState::kPaused) && x.counters.iterations >= 10;
      },
      kTimeout);
  ASSERT_EQ(s->state, RunState::kPaused) << s->message;
  EXPECT_EQ(s->counters.iterations, 10);
}

TEST(Planner, PauseHoldsAndStartResumes) {
  SyntheticEvaluator ev;
  ev.delay = std::chrono::microseconds(500);
  Planner p(tower3(), randomOptions(1000000), ev.factory());
  p.start();
  auto s = p.waitFor([](const Snapshot& x) { return x.counters.iterations >= 5; }, kTimeout);
  EXPECT_EQ(s->state, RunState::kRunning);
  p.pause();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kPaused); }, kTimeout);
  ASSERT_EQ(s->state, RunState::kPaused);
  const int held = s->counters.iterations;
  const int calls = ev.calls->load();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(p.snapshot()->counters.iterations, held);
  EXPECT_EQ(ev.calls->load(), calls);  // no evaluation runs while paused
  p.start();
  s = p.waitFor([&](const Snapshot& x) { return x.counters.iterations >= held + 5; }, kTimeout);
  EXPECT_GE(s->counters.iterations, held + 5);
  p.stop();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  EXPECT_EQ(s->state, RunState::kFinished);
  EXPECT_EQ(s->message, "stopped");
  expectConsistent(*s);
}

// Issue #23 item 3: a running search's snapshots hold the first snapshotNodes nodes; paused or
// finished, the whole tree (the workbench's tree and its export showed 20,000 of 43,109).
TEST(Planner, APausedOrFinishedSnapshotHoldsTheWholeTree) {
  SyntheticEvaluator ev;
  ev.delay = std::chrono::microseconds(200);
  Options o = randomOptions(1000000);
  o.snapshotNodes = 7;
  Planner p(scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml"), o,
            ev.factory());
  p.start();
  auto s = p.waitFor([](const Snapshot& x) { return x.totalNodes > 20; }, kTimeout);
  ASSERT_GT(s->totalNodes, 20);
  if (s->state == RunState::kRunning) {
    EXPECT_EQ(static_cast<int>(s->nodes.size()), 7);
  }
  p.pause();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kPaused); }, kTimeout);
  ASSERT_EQ(s->state, RunState::kPaused);
  EXPECT_EQ(static_cast<int>(s->nodes.size()), s->totalNodes);
  expectConsistent(*s);
  p.start();
  s = p.waitFor(
      [&](const Snapshot& x) { return x.state == RunState::kRunning && x.version > s->version; },
      kTimeout);
  EXPECT_LE(static_cast<int>(s->nodes.size()), 7);
  p.stop();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  ASSERT_EQ(s->state, RunState::kFinished);
  EXPECT_EQ(static_cast<int>(s->nodes.size()), s->totalNodes);
  for (int i = 0; i < s->totalNodes; ++i) EXPECT_EQ(s->nodes[static_cast<size_t>(i)].id, i);
}

// Solver options whose every Newton iteration sleeps 100 ms and whose steps are bounded by 1e-6
// (the bound never grows): a solve runs to maxIterations unless something stops it.
optim::Options slowSolverOptions(int ms) {
  optim::Options o = searchEndSpaceSolverOptions();
  o.maxStep = 1e-6;
  o.stepIncrease = 1.0;
  o.infeasibleStallIterations = 1000;
  if (ms > 0)
    o.callback = [ms](const optim::IterationRecord&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(ms));
      return optim::CallbackResult::kContinue;
    };
  return o;
}

// Polls (no snapshot is published while a solve runs).
template <class F>
void waitUntil(F done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(kTimeout);
  while (!done() && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(done());
}

// Pause and the time budget do not wait for a solve in flight: with solves that take at least
// 10x the bound asserted, Pause holds and a 0.3 s budget finishes within the bound, nothing
// evaluated (the interrupted solves are discarded, not backed up as infeasible).
TEST(PlannerTimeBudget, PauseAndTheBudgetStopASolveInFlight) {
  const double bound = 2.0;  // s: the budget, one 100 ms iteration, a loaded machine
  {
    const search::test::TowerScene t;
    const search::Evaluator fast = level1Evaluator(t.scene, *t.problem, slowSolverOptions(0));
    for (const logic::State& s : t.terminalStates())
      ASSERT_GE(fast(search::test::request(s, 1)).solverIterations * 0.1, 10 * bound);
  }
  auto started = std::make_shared<std::atomic<int>>(0);
  auto interrupted = std::make_shared<std::atomic<int>>(0);
  EvaluatorFactory slow = [started, interrupted](const scene::Scene& sc,
                                                 const logic::Problem& problem) {
    search::Evaluator inner = level1Evaluator(sc, problem, slowSolverOptions(100));
    return [inner, started, interrupted](const search::EvaluationRequest& r) {
      ++*started;
      search::Level1Result e = inner(r);
      if (e.interrupted) ++*interrupted;
      return e;
    };
  };
  using Clock = std::chrono::steady_clock;
  {
    Planner p(tower3(), randomOptions(1000), slow);
    p.start();
    waitUntil([&] { return started->load() > 0; });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto t0 = Clock::now();
    p.pause();
    auto s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kPaused); }, kTimeout);
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), bound);
    ASSERT_EQ(s->state, RunState::kPaused) << s->message;
    EXPECT_EQ(s->counters.iterations, 0);
    EXPECT_TRUE(s->candidates.empty());
    EXPECT_GE(interrupted->load(), 1);
    // Start solves the interrupted state again; Stop does not wait for it either.
    const int before = started->load();
    p.start();
    waitUntil([&] { return started->load() > before; });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto t1 = Clock::now();
    p.stop();
    s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - t1).count(), bound);
    EXPECT_EQ(s->message, "stopped");
  }
  Options o = randomOptions(1000);
  o.search.seconds = 0.3;
  Planner p(tower3(), o, slow);
  const auto t0 = Clock::now();
  p.start();
  auto s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), bound);
  ASSERT_EQ(s->state, RunState::kFinished) << s->message;
  EXPECT_EQ(s->stop, search::StopReason::kSeconds);
  EXPECT_TRUE(s->candidates.empty());
  EXPECT_EQ(s->counters.iterations, 0);
}

TEST(Planner, ResetAndOptions) {
  SyntheticEvaluator ev;
  Planner p(tower3(), randomOptions(10), ev.factory());
  p.start();
  auto s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  EXPECT_EQ(s->counters.iterations, 10);
  // a larger budget continues the same search
  Options more = randomOptions(25);
  more.search.seed = 99;  // structural: only after reset
  p.setOptions(more);
  p.start();
  s = p.waitFor(
      [](const Snapshot& x) {
        return isState(x, RunState::kFinished) && x.counters.iterations > 10;
      },
      kTimeout);
  EXPECT_EQ(s->counters.iterations, 25);
  EXPECT_EQ(s->options.seed, 3u);
  p.reset();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kIdle); }, kTimeout);
  EXPECT_EQ(s->counters.iterations, 0);
  EXPECT_EQ(s->totalNodes, 1);
  EXPECT_TRUE(s->candidates.empty());
  EXPECT_EQ(s->options.seed, 99u);
  Options bad = more;
  bad.search.rollouts = 0;
  EXPECT_THROW(p.setOptions(bad), std::invalid_argument);
  bad = more;
  bad.publishSeconds = 0;
  EXPECT_THROW(p.setOptions(bad), std::invalid_argument);
}

TEST(Planner, ExceptionInTheSearchBecomesAFailedState) {
  for (int threads : {1, 2}) {
    SyntheticEvaluator ev;
    ev.failAfter->store(6);
    Options o = randomOptions(1000);
    o.search.cache = false;
    o.search.threads = threads;
    Planner p(tower3(), o, ev.factory());
    p.step(3);  // a good snapshot first
    p.waitFor([](const Snapshot& x) { return isState(x, RunState::kPaused); }, kTimeout);
    p.start();
    auto s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFailed); }, kTimeout);
    ASSERT_EQ(s->state, RunState::kFailed) << threads << " threads";
    EXPECT_EQ(s->message, "evaluator failed on purpose");
    EXPECT_GE(s->counters.iterations, 3);  // the last good tree is still shown
    // commands other than reset are ignored while failed
    p.start();
    p.step(2);
    s = p.waitFor([&](const Snapshot& x) { return x.version >= s->version + 1; }, kTimeout);
    EXPECT_EQ(s->state, RunState::kFailed);
    // reset recovers
    ev.failAfter->store(-1);
    p.reset();
    p.step(4);
    s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kPaused); }, kTimeout);
    ASSERT_EQ(s->state, RunState::kPaused) << s->message;
    EXPECT_EQ(s->counters.iterations, 4);
  }
}

TEST(Planner, BadDomainThrowsOnTheCallingThread) {
  scene::Scene s = tower3();
  s.domain = std::string(LGP_SOURCE_DIR) + "/tests/data/logic/blocks.pddl";
  EXPECT_THROW(Planner p(s), lgp::InputError);
}

TEST(Planner, DestroyedWhileRunning) {
  SyntheticEvaluator ev;
  ev.delay = std::chrono::microseconds(200);
  for (int threads : {1, 3}) {
    Options o = randomOptions(1000000);
    o.search.threads = threads;
    Planner p(tower3(), o, ev.factory());
    p.start();
    p.waitFor([](const Snapshot& x) { return x.counters.iterations > 2; }, kTimeout);
  }  // the destructor interrupts the search and joins
}

// Commands from several threads at once, readers walking snapshots meanwhile. The assertions
// are the snapshot invariants; ThreadSanitizer (build-tsan) checks the rest.
TEST(Planner, ConcurrentCommandsAndReadersAreRaceFree) {
  SyntheticEvaluator ev;
  for (int threads : {1, 2}) {
    Options o = randomOptions(1000000);
    o.search.threads = threads;
    o.search.mode = threads == 1 ? search::Mode::kRandom : search::Mode::kMcts;
    Planner p(tower3(), o, ev.factory());
    std::atomic<bool> done{false};
    std::vector<std::thread> workers;
    for (int w = 0; w < 3; ++w) {
      workers.emplace_back([&, w] {
        std::mt19937 gen(static_cast<unsigned>(w + 1));
        while (!done) {
          switch (gen() % 7) {
            case 0:
              p.start();
              break;
            case 1:
              p.pause();
              break;
            case 2:
              p.step(1 + static_cast<int>(gen() % 5));
              break;
            case 3:
              p.stop();
              break;
            case 4:
              if (gen() % 4 == 0) p.reset();
              break;
            case 5: {
              Options n = o;
              n.search.rollouts = 100 + static_cast<int>(gen() % 1000);
              n.snapshotNodes = 1 + static_cast<int>(gen() % 50);
              p.setOptions(n);
              break;
            }
            default:
              p.snapshot();
              break;
          }
          std::this_thread::sleep_for(std::chrono::microseconds(gen() % 300));
        }
      });
    }
    std::atomic<int> snapshotsRead{0};
    std::thread reader([&] {
      uint64_t last = 0;
      while (!done) {
        const auto s = p.snapshot();
        EXPECT_GE(s->version, last);  // versions only grow
        last = s->version;
        if (s->state != RunState::kFailed) expectConsistent(*s);
        ++snapshotsRead;
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    done = true;
    for (auto& t : workers) t.join();
    reader.join();
    EXPECT_GT(snapshotsRead.load(), 10);
    p.start();
    p.stop();
    const auto s =
        p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
    EXPECT_EQ(s->state, RunState::kFinished) << s->message;
    expectConsistent(*s);
  }
}

}  // namespace
}  // namespace lgp::planner

namespace lgp::planner {
namespace {

// Levels 2 and 3 run on their own thread as the search goes on: the best candidate gets its
// keyframes and its path, and becomes the plan with a trajectory.
TEST(PlannerRefinement, TheBestCandidateGetsKeyframesAndAPath) {
  Options o;
  o.search.rollouts = 20;
  o.search.seed = 1;
  o.publishSeconds = 0.005;
  Planner p(tower3(), o);
  p.start();
  auto s = p.waitFor(
      [](const Snapshot& x) {
        return isState(x, RunState::kFinished) && x.refining == 0 && x.plan >= 0;
      },
      kTimeout);
  ASSERT_GE(s->plan, 0) << s->message;
  EXPECT_EQ(s->levels, 3);
  const search::Candidate& c = s->candidates[static_cast<size_t>(s->plan)].candidate;
  EXPECT_TRUE(c.levels.level1.feasible());
  EXPECT_TRUE(c.levels.level2.feasible()) << c.levels.level2.reason;
  EXPECT_TRUE(c.levels.level3.feasible()) << c.levels.level3.reason;
  ASSERT_TRUE(c.trajectory);
  std::string why;
  EXPECT_TRUE(c.trajectory->IsValid(&why, static_cast<int>(s->model->bodies.size()))) << why;
  EXPECT_EQ(c.trajectory->numSlices(), 2 * 20 * static_cast<int>(c.actions.size()));
  // Only level-1-feasible candidates are refined (each one that was among the best refine.top
  // when a snapshot was published), and nothing is left pending.
  for (const CandidateView& v : s->candidates)
    if (v.candidate.levels.level2.status != search::LevelStatus::kNotRequested) {
      EXPECT_TRUE(v.candidate.levels.level1.feasible());
      EXPECT_TRUE(v.candidate.levels.level2.solved());
    }
}

// The multi-bound search in the planner service: the refinement thread refutes the candidate
// that stopped the search at the bound; the search runs again and finishes with another plan at
// the bound, and the verdict is in the tree and in every later snapshot (the anytime plan: once
// one passed, the snapshot names it).
TEST(PlannerRefinement, ARefutedCandidateAtTheBoundSetsTheSearchGoingAgain) {
  scene::GeneratorOptions g;
  g.objects = 12;
  g.seed = 100;
  g.domain = std::string(LGP_SOURCE_DIR) + "/assets/domains/tower.pddl";
  const scene::Scene scene = scene::generateTowerProblem(g);
  Options o;
  o.search = searchOptionsFromScene(scene);
  o.publishSeconds = 0.005;
  ASSERT_GT(o.search.stopDepth, 0);
  auto seen = std::make_shared<std::vector<std::uint64_t>>();  // the refinement thread's
  search::Refiner refiner = [seen](const search::Candidate& c,
                                   std::chrono::steady_clock::time_point,
                                   const std::atomic<bool>*) {
    seen->push_back(c.stateHash);
    search::Refinement r;
    const bool pass = seen->size() > 1;
    r.level2.status = pass ? search::LevelStatus::kFeasible : search::LevelStatus::kInfeasible;
    r.level2.reason = pass ? "" : "a scripted refutation";
    if (pass) r.level3.status = search::LevelStatus::kFeasible;
    return r;
  };
  Planner p(scene, o, level1EvaluatorFactory(), refiner);
  p.start();
  auto s = p.waitFor(
      [&](const Snapshot& x) {
        // Both verdicts recorded by the search (the snapshot's plan may come from the
        // refinement thread's results a command point earlier).
        return isState(x, RunState::kFinished) && x.refining == 0 && x.plan >= 0 &&
               x.counters.refuted == 1 && x.counters.refinements >= 2 &&
               x.candidates[static_cast<size_t>(x.plan)].candidate.levels.level1.depth ==
                   o.search.stopDepth;
      },
      kTimeout);
  ASSERT_GE(s->plan, 0) << s->message;
  EXPECT_EQ(s->counters.refuted, 1);
  ASSERT_FALSE(seen->empty());
  const std::uint64_t refuted = seen->front();
  const search::Candidate& plan = s->candidates[static_cast<size_t>(s->plan)].candidate;
  EXPECT_NE(plan.stateHash, refuted);
  EXPECT_EQ(plan.levels.level1.depth, o.search.stopDepth);
  EXPECT_EQ(s->stop, search::StopReason::kBound);
  bool found = false;
  for (const CandidateView& v : s->candidates)
    if (v.candidate.stateHash == refuted) {
      found = true;
      EXPECT_TRUE(v.candidate.refuted());
      EXPECT_EQ(v.candidate.levels.level2.reason, "a scripted refutation");
    }
  EXPECT_TRUE(found);
  // The tree saw the verdict: the root has level-2 results, the best of which is feasible.
  EXPECT_GE(s->nodes[0].levels[1].evaluations, 2);
  EXPECT_TRUE(s->nodes[0].levels[1].feasible);
  bool infeasibleNode = false;
  for (const TreeNode& n : s->nodes)
    infeasibleNode = infeasibleNode || (n.levels[1].evaluations > 0 && !n.levels[1].feasible);
  EXPECT_TRUE(infeasibleNode);
  expectConsistent(*s);
}

// Every snapshot carries the motion records of what has been refined so far: level 2's as soon
// as it is solved (also while level 3 runs), level 3's once it is; none for candidates not
// refined (yet). Checked on every snapshot the test gets to see, then on the final one.
TEST(PlannerRefinement, SnapshotsCarryTheMotionRecords) {
  Options o;
  o.search.rollouts = 20;
  o.search.seed = 1;
  o.publishSeconds = 0.005;
  Planner p(tower3(), o);
  p.start();
  std::vector<std::string> broken;
  auto check = [&](const Snapshot& x) {
    using S = search::LevelStatus;
    for (size_t i = 0; i < x.candidates.size(); ++i) {
      const search::Candidate& c = x.candidates[i].candidate;
      const S l2 = c.levels.level2.status, l3 = c.levels.level3.status;
      const std::string where =
          "snapshot " + std::to_string(x.version) + " candidate " + std::to_string(i) + ": ";
      // Solved: a record; not (yet) solved: none; failed (a breakdown): either.
      auto expectRecord = [&](S l, bool has, const char* what) {
        if ((l == S::kFeasible || l == S::kInfeasible) && !has)
          broken.push_back(where + "no " + what);
        if ((l == S::kNotRequested || l == S::kPending || l == S::kRunning) && has)
          broken.push_back(where + "an early " + what);
      };
      expectRecord(l2, static_cast<bool>(c.motions[0]), "level-2 record");
      expectRecord(l3, static_cast<bool>(c.motions[1]), "level-3 record");
      if (l3 == S::kRunning && !c.motions[0]) broken.push_back(where + "no level 2 at level 3");
      if (c.motions[0] && c.motions[0]->level != 2) broken.push_back(where + "motions[0] level");
      if (c.motions[1] && c.motions[1]->level != 3) broken.push_back(where + "motions[1] level");
    }
  };
  auto s = p.waitFor(
      [&](const Snapshot& x) {
        check(x);
        return isState(x, RunState::kFinished) && x.refining == 0 && x.plan >= 0;
      },
      kTimeout);
  ASSERT_GE(s->plan, 0) << s->message;
  EXPECT_TRUE(broken.empty()) << broken.size()
                              << " broken, first: " << (broken.empty() ? "" : broken.front());
  const search::Candidate& c = s->candidates[static_cast<size_t>(s->plan)].candidate;
  ASSERT_TRUE(c.motions[0] && c.motions[1]);
  EXPECT_TRUE(c.motions[0]->feasible && c.motions[1]->feasible);
  EXPECT_EQ(c.motions[0]->trajectory.numSlices(), 2 * static_cast<int>(c.actions.size()));
  EXPECT_EQ(c.motions[1]->trajectory.numSlices(), c.trajectory->numSlices());
  // The same immutable records in a later snapshot (shared, not copied).
  p.step(1);
  const auto later = p.waitFor([&](const Snapshot& x) { return x.version > s->version; }, kTimeout);
  for (const CandidateView& v : later->candidates)
    if (v.candidate.stateHash == c.stateHash && v.candidate.actionTexts == c.actionTexts) {
      EXPECT_EQ(v.candidate.motions[1], c.motions[1]);
    }
  for (const CandidateView& v : s->candidates)
    if (v.candidate.levels.level2.status == search::LevelStatus::kNotRequested) {
      EXPECT_FALSE(v.candidate.motions[0]);
      EXPECT_FALSE(v.candidate.motions[1]);
    }
}

TEST(PlannerRefinement, LevelOneOnlyAndResetForgetsResults) {
  Options o;
  o.search.rollouts = 10;
  o.search.seed = 1;
  o.publishSeconds = 0.005;
  o.refine.levels = 1;
  Planner p(tower3(), o);
  p.start();
  auto s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  EXPECT_EQ(s->refining, 0);
  EXPECT_EQ(s->plan, 0);  // level 1 only: the best feasible candidate is the plan
  for (const CandidateView& v : s->candidates) {
    EXPECT_EQ(v.candidate.levels.level2.status, search::LevelStatus::kNotRequested);
    EXPECT_FALSE(v.candidate.motions[0] || v.candidate.motions[1]);  // nothing refined
  }
  // Now with levels 2 and 3, reset in the middle of a refinement, then run again.
  o.refine.levels = 3;
  p.setOptions(o);
  p.reset();
  p.start();
  p.reset();  // cancels whatever refinement had started
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kIdle); }, kTimeout);
  EXPECT_TRUE(s->candidates.empty());
  p.start();
  s = p.waitFor(
      [](const Snapshot& x) {
        return isState(x, RunState::kFinished) && x.refining == 0 && x.plan >= 0;
      },
      kTimeout);
  ASSERT_GE(s->plan, 0);
  EXPECT_TRUE(s->candidates[static_cast<size_t>(s->plan)].candidate.trajectory);
}

}  // namespace
}  // namespace lgp::planner

namespace lgp::planner {
namespace {

// "Refine" (issue 23 item 11): levels 2 and 3 for a candidate the refinement would not take,
// here with the automatic refinement off (refine.levels 1) and for the second candidate; the
// others stay unrefined, and a reset forgets the request.
TEST(PlannerRefinement, ACandidateAskedForIsRefinedWhateverTheLevels) {
  Options o;
  o.search.rollouts = 20;
  o.search.seed = 1;
  o.publishSeconds = 0.005;
  o.refine.levels = 1;
  Planner p(tower3(), o);
  p.start();
  auto s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  int feasible = 0, asked = -1;
  for (int i = 0; i < static_cast<int>(s->candidates.size()); ++i)
    if (s->candidates[i].candidate.levels.level1.feasible() && ++feasible == 2) asked = i;
  ASSERT_GE(asked, 0) << "tower3 seed 1 has fewer than two feasible candidates";
  const std::uint64_t hash = s->candidates[static_cast<size_t>(asked)].candidate.stateHash;
  p.refineCandidate(hash);
  auto refined = [hash](const Snapshot& x) {
    for (const CandidateView& v : x.candidates)
      if (v.candidate.stateHash == hash)
        return x.refining == 0 && v.candidate.levels.level3.solved();
    return false;
  };
  s = p.waitFor(refined, kTimeout);
  ASSERT_TRUE(refined(*s));
  for (const CandidateView& v : s->candidates) {
    if (v.candidate.stateHash == hash) {
      EXPECT_TRUE(v.candidate.levels.level2.solved());
      EXPECT_TRUE(v.candidate.motions[0]);  // its keyframes' record
    } else {
      EXPECT_EQ(v.candidate.levels.level2.status, search::LevelStatus::kNotRequested);
    }
  }
  p.reset();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kIdle); }, kTimeout);
  EXPECT_TRUE(s->candidates.empty());
  p.start();
  s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  ASSERT_FALSE(s->candidates.empty());
  for (const CandidateView& v : s->candidates)
    EXPECT_EQ(v.candidate.levels.level2.status, search::LevelStatus::kNotRequested);
}

}  // namespace
}  // namespace lgp::planner

namespace lgp::planner {
namespace {

// Niceness of every thread of this process, from /proc (Linux): field 19 of task/*/stat.
std::vector<int> taskNiceValues() {
  std::vector<int> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream in(e.path() / "stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    std::string field;
    for (int i = 3; i <= 19 && rest >> field; ++i)
      if (i == 19) out.push_back(std::stoi(field));
  }
  return out;
}

// search::Options::nice puts the planner's search and refinement threads and its evaluation
// workers below normal priority (the workbench's frames come first), and changes no result.
TEST(Planner, BackgroundThreadsRunAtTheNicenessAsked) {
  Options o = randomOptions(30);
  o.search.threads = 2;
  o.search.nice = 7;
  const std::vector<int> start = taskNiceValues();
  const auto before = std::count(start.begin(), start.end(), 7);
  {
    Planner p(tower3(), o);
    p.start();
    auto s = p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
    ASSERT_EQ(s->state, RunState::kFinished) << s->message;
    const std::vector<int> nice = taskNiceValues();
    // The search thread, the refinement thread and the two workers.
    EXPECT_GE(std::count(nice.begin(), nice.end(), 7) - before, 4);
  }
  o.search.nice = 20;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("nice"), std::string::npos) << why;
}

}  // namespace
}  // namespace lgp::planner

namespace lgp::planner {
namespace {

// The nodes on the path of some candidate (Candidate::node and its ancestors).
std::vector<char> onCandidatePaths(const Snapshot& s) {
  std::vector<char> on(s.nodes.size(), 0);
  for (const CandidateView& c : s.candidates)
    for (int id = c.candidate.node; id >= 0 && id < static_cast<int>(s.nodes.size());
         id = s.nodes[static_cast<size_t>(id)].parent)
      on[static_cast<size_t>(id)] = 1;
  return on;
}

// What inspect must answer for node `t` of `s`, whatever the node.
void expectAnswerMatchesTheSnapshot(const Planner& p, const Snapshot& s, const TreeNode& t,
                                    const NodeEvaluation& e) {
  ASSERT_EQ(e.node, t.id);
  EXPECT_EQ(e.nodeState.hash(), t.stateHash) << t.id;
  if (t.visits == 0) {
    EXPECT_FALSE(e.evaluated) << t.id;
    EXPECT_NE(e.reason.find("not been evaluated"), std::string::npos) << e.reason;
    return;
  }
  ASSERT_TRUE(e.evaluated) << t.id << ": " << e.reason;
  EXPECT_EQ(e.evaluation, t.bestEvaluation);
  EXPECT_EQ(e.value, t.best) << t.id;
  EXPECT_EQ(e.stateHash, t.bestStateHash) << t.id;
  EXPECT_EQ(e.finalState.hash(), e.stateHash) << t.id;
  EXPECT_EQ(static_cast<int>(e.actions.size()), t.bestActions) << t.id;
  EXPECT_EQ(e.treeActions + e.rolloutActions, t.bestActions) << t.id;
  EXPECT_EQ(e.fromCache, t.bestFromCache) << t.id;
  EXPECT_EQ(e.feasible, t.levels[0].feasible) << t.id;
  EXPECT_EQ(e.seed, search::evaluationSeed(s.options.seed, e.stateHash)) << t.id;
  ASSERT_EQ(e.actionTexts.size(), e.actions.size());
  // The sequence passes through the node: its first `depth` actions reach the node's state.
  logic::State st = p.problem().initialState();
  for (size_t i = 0; i < e.actions.size(); ++i) {
    ASSERT_TRUE(logic::isApplicable(p.problem(), st, e.actions[i])) << t.id << " action " << i;
    EXPECT_EQ(e.actionTexts[i], logic::toString(p.problem(), e.actions[i]));
    st = logic::apply(p.problem(), e.actions[i], st);
    if (static_cast<int>(i) + 1 == t.depth) {
      EXPECT_EQ(st, e.nodeState) << t.id;
    }
  }
  EXPECT_EQ(st, e.finalState) << t.id;
  EXPECT_GE(e.treeActions, t.depth);
  EXPECT_FALSE(e.source().empty());
}

// Issue #13: a node that no candidate passes through, whose best evaluation was infeasible, is
// explained by that evaluation's final state (a rollout beyond it or a descendant's), not by its
// own state; solved again with the answer's seed, level 1 is infeasible with the node's value.
TEST(PlannerInspect, ANodeOffTheCandidatesPathsAnswersItsInfeasibleBestEvaluation) {
  Options o;
  o.search.mode = search::Mode::kMcts;
  o.search.rollouts = 60;
  o.search.seed = 1;
  o.search.boundStop = false;
  o.refine.levels = 1;
  Planner p(scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower6.yaml"), o);
  p.start();
  const auto s =
      p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  ASSERT_EQ(s->state, RunState::kFinished) << s->message;
  const std::vector<char> onPath = onCandidatePaths(*s);
  int offPath = 0, notItsOwn = 0, solved = 0;
  for (const TreeNode& t : s->nodes) {
    const NodeEvaluation e = p.inspect(*s, t.id);
    expectAnswerMatchesTheSnapshot(p, *s, t, e);
    if (onPath[static_cast<size_t>(t.id)] || t.visits == 0 || t.levels[0].feasible) continue;
    ++offPath;
    EXPECT_FALSE(e.feasible) << t.id;
    if (e.finalState == e.nodeState) continue;
    ++notItsOwn;
    EXPECT_NE(e.source(), "the node's own state");
    if (solved >= 3) continue;  // a few real solves suffice
    ++solved;
    const levels::Level1Inspection in =
        levels::inspectLevel1(p.scene(), p.problem(), e.finalState, e.seed);
    EXPECT_FALSE(in.result.feasible) << "node " << t.id << " (" << e.source() << ")";
    EXPECT_NEAR(in.result.score - s->options.infeasiblePenalty, t.best, 1e-6) << t.id;
  }
  EXPECT_GT(offPath, 0) << "no infeasible node off the candidates' paths";
  EXPECT_GT(notItsOwn, 0) << "every such node was explained by its own state";
  EXPECT_GT(solved, 0);
}

TEST(PlannerInspect, NothingToInspectHasAReason) {
  SyntheticEvaluator ev;
  Planner p(tower3(), randomOptions(5), ev.factory());
  const auto idle = p.snapshot();
  NodeEvaluation e = p.inspect(0);
  EXPECT_FALSE(e.evaluated);
  EXPECT_EQ(e.nodeState, p.problem().initialState());
  EXPECT_NE(e.reason.find("node 0 has not been evaluated yet"), std::string::npos) << e.reason;
  e = p.inspect(5);
  EXPECT_FALSE(e.evaluated);
  EXPECT_NE(e.reason.find("not in the snapshot"), std::string::npos) << e.reason;
  Planner q(tower3(), randomOptions(5), ev.factory());
  EXPECT_NE(q.inspect(*idle, 0).reason.find("not this planner's"), std::string::npos);
  // Once run, every node was visited and answers; after a reset the old snapshot still does.
  p.start();
  const auto s =
      p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  ASSERT_EQ(s->state, RunState::kFinished);
  for (const TreeNode& t : s->nodes) expectAnswerMatchesTheSnapshot(p, *s, t, p.inspect(*s, t.id));
  p.reset();
  p.waitFor([](const Snapshot& x) { return isState(x, RunState::kIdle); }, kTimeout);
  EXPECT_FALSE(p.inspect(0).evaluated);
  for (const TreeNode& t : s->nodes) expectAnswerMatchesTheSnapshot(p, *s, t, p.inspect(*s, t.id));
}

// Readers inspect nodes of the latest snapshots while the search runs on two workers and
// another thread starts, steps and resets it. The answers match their snapshots; ThreadSanitizer
// (build-tsan) checks the rest.
TEST(PlannerInspect, InspectWhileTheSearchRunsIsRaceFree) {
  SyntheticEvaluator ev;
  ev.delay = std::chrono::microseconds(100);
  Options o = randomOptions(1000000);
  o.search.mode = search::Mode::kMcts;
  o.search.threads = 2;
  Planner p(tower3(), o, ev.factory());
  p.start();
  std::atomic<bool> done{false};
  std::atomic<int> answered{0}, unvisited{0};
  std::thread commands([&] {
    std::mt19937 gen(7);
    while (!done) {
      switch (gen() % 4) {
        case 0:
          p.reset();
          break;
        case 1:
          p.step(1 + static_cast<int>(gen() % 20));
          break;
        default:
          p.start();
          break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5 + gen() % 20));
    }
  });
  std::vector<std::thread> readers;
  for (int r = 0; r < 2; ++r)
    readers.emplace_back([&, r] {
      std::mt19937 gen(static_cast<unsigned>(r + 1));
      while (!done) {
        const auto s = p.snapshot();
        const TreeNode& t = s->nodes[gen() % s->nodes.size()];
        expectAnswerMatchesTheSnapshot(p, *s, t, p.inspect(*s, t.id));
        const NodeEvaluation latest = p.inspect(t.id);  // maybe another tree by now
        if (latest.evaluated) {
          EXPECT_EQ(latest.finalState.hash(), latest.stateHash);
        }
        ++answered;
        unvisited += t.visits == 0;
      }
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  done = true;
  commands.join();
  for (std::thread& t : readers) t.join();
  EXPECT_GT(answered.load(), 100);
  p.stop();
  const auto s =
      p.waitFor([](const Snapshot& x) { return isState(x, RunState::kFinished); }, kTimeout);
  for (const TreeNode& t : s->nodes) expectAnswerMatchesTheSnapshot(p, *s, t, p.inspect(*s, t.id));
}

}  // namespace
}  // namespace lgp::planner
