// CURVE authentication with real `ponder` processes over loopback TCP:
// keygen's files, a keyed run that admits only the peers holding the right
// keys (reread as the operator changes them), the refusal to expose a keyless
// learner, and clear errors for bad key files.
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/file_util.h"
#include "gtest/gtest.h"
#include "tests/e2e/cluster.h"
#include "tests/testing/ponder_process.h"

namespace ponder {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

mode_t Mode(const std::string& path) {
  struct stat info;
  EXPECT_EQ(::stat(path.c_str(), &info), 0) << path;
  return info.st_mode & 0777;
}

// Keys as a user makes them: the learner's pair in DIR, the actors' (and
// probes') pair in DIR/clients, the learner's --authorized_keys, and a
// stranger's pair in DIR/other.
class Keys {
 public:
  explicit Keys(const std::string& name) : dir_(FreshDir(name)) {
    Make(dir_, "learner");
    Make(dir_ + "/clients", "actor");
    Make(dir_ + "/other", "stranger");
  }
  std::vector<std::string> Learner() const {
    return {"--curve_key=" + dir_ + "/learner.key",
            "--authorized_keys=" + dir_ + "/clients"};
  }
  std::vector<std::string> Peer(const std::string& own = "clients/actor",
                                const std::string& learner = "learner") const {
    return {"--curve_key=" + dir_ + "/" + own + ".key",
            "--learner_key=" + dir_ + "/" + learner + ".pub"};
  }
  const std::string& dir() const { return dir_; }

 private:
  void Make(const std::string& dir, const std::string& name) {
    PonderResult made =
        RunPonder({"keygen", "--out=" + dir, "--name=" + name}, dir_);
    EXPECT_EQ(made.exit_code, 0) << made.output;
  }
  std::string dir_;
};

std::vector<std::string> Join(std::vector<std::string> a,
                              const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(CurveAuthTest, KeygenWritesAPairAndNeverReplacesIt) {
  const std::string dir = FreshDir("keygen");
  PonderResult made =
      RunPonder({"keygen", "--out=" + dir + "/keys", "--name=actor"}, dir);
  ASSERT_EQ(made.exit_code, 0) << made.output;
  EXPECT_EQ(Mode(dir + "/keys/actor.key"), 0600);
  EXPECT_EQ(Mode(dir + "/keys/actor.pub"), 0644);
  const std::string public_key = ReadFile(dir + "/keys/actor.pub").value();
  EXPECT_EQ(public_key.size(), 41u);  // 40 Z85 characters and a newline
  EXPECT_TRUE(Contains(made.output, public_key.substr(0, 40))) << made.output;
  const std::string secret = ReadFile(dir + "/keys/actor.key").value();

  PonderResult again =
      RunPonder({"keygen", "--out=" + dir + "/keys", "--name=actor"}, dir);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_TRUE(Contains(again.output, "actor.key exists")) << again.output;
  EXPECT_EQ(ReadFile(dir + "/keys/actor.key").value(), secret);

  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"keygen", "--name=actor"},
        {"keygen", "--out=" + dir, "--name=../actor"},
        {"keygen", "--out=" + dir}}) {
    PonderResult refused = RunPonder(bad, dir);
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
  }
}

// The refusals in the learner's last line, "refused N connection(s) in
// all: D denied by --authorized_keys, F failed CURVE handshake(s)", against
// at least `min_denied` and `min_failed`, and N in summary.json.
void ExpectRefusals(const std::string& log, const Json& summary, int min_denied,
                    int min_failed) {
  std::smatch match;
  const std::regex line(
      "refused ([0-9]+) connection\\(s\\) in all: ([0-9]+) denied by "
      "--authorized_keys, ([0-9]+) failed CURVE handshake");
  ASSERT_TRUE(std::regex_search(log, match, line)) << log;
  int total = 0;
  int denied = 0;
  int failed = 0;
  ASSERT_TRUE(absl::SimpleAtoi(match[1].str(), &total));
  ASSERT_TRUE(absl::SimpleAtoi(match[2].str(), &denied));
  ASSERT_TRUE(absl::SimpleAtoi(match[3].str(), &failed));
  // Refused peers retry, so each may be counted more than once.
  EXPECT_GE(denied, min_denied) << log;
  EXPECT_GE(failed, min_failed) << log;
  EXPECT_EQ(total, denied + failed) << log;
  EXPECT_EQ(summary["refused_connections"], total) << summary.dump();
}

TEST(CurveAuthTest, AKeyedLearnerAdmitsOnlyPeersWithTheRightKeys) {
  Keys keys("admits_keys");
  Cluster cluster("admits");
  cluster.StartLearner(
      Join({"--actors=1", "--budget=2s", "--n_mcts=4"}, keys.Learner()));
  ASSERT_FALSE(cluster.endpoint().empty());

  // While the learner waits for its one actor, three that cannot join: no
  // keys, a key it does not authorize, the wrong learner key. None gets a
  // Welcome (so no weights); each fails saying what is wrong with its keys.
  const std::vector<std::string> quick = {"--n_mcts=4", "--connect_timeout=3s"};
  const int without = cluster.StartActor(quick);
  const int stranger =
      cluster.StartActor(Join(quick, keys.Peer("other/stranger")));
  const int wrong_learner = cluster.StartActor(
      Join(quick, keys.Peer("clients/actor", "other/stranger")));
  for (int actor : {without, stranger, wrong_learner}) {
    EXPECT_EQ(cluster.WaitActor(actor, 60), 1) << cluster.ActorLog(actor);
    EXPECT_FALSE(Contains(cluster.ActorLog(actor), "welcomed"))
        << cluster.ActorLog(actor);
  }
  EXPECT_TRUE(Contains(cluster.ActorLog(without), "--curve_key"))
      << cluster.ActorLog(without);
  EXPECT_TRUE(
      Contains(cluster.ActorLog(stranger), "is not in its --authorized_keys"))
      << cluster.ActorLog(stranger);
  // A learner with another key just drops the connection: silence.
  EXPECT_TRUE(Contains(cluster.ActorLog(wrong_learner), "no learner answered"))
      << cluster.ActorLog(wrong_learner);
  EXPECT_TRUE(Contains(cluster.ActorLog(wrong_learner), "--learner_key"))
      << cluster.ActorLog(wrong_learner);

  // A probe without keys gets no Pong; with them it does.
  PonderResult unkeyed = RunPonder(
      {"probe", "--connect=" + cluster.endpoint(), "--timeout=2s"}, keys.dir());
  EXPECT_EQ(unkeyed.exit_code, 1) << unkeyed.output;
  EXPECT_FALSE(Contains(unkeyed.output, "actors")) << unkeyed.output;
  EXPECT_TRUE(Contains(unkeyed.output, "--curve_key")) << unkeyed.output;
  PonderResult keyed = RunPonder(
      Join({"probe", "--connect=" + cluster.endpoint(), "--timeout=30s"},
           keys.Peer()),
      keys.dir());
  EXPECT_EQ(keyed.exit_code, 0) << keyed.output;
  EXPECT_TRUE(Contains(keyed.output, "0/1 actors")) << keyed.output;

  // The actor with the right keys runs the experiment to its end.
  const int good = cluster.StartActor(Join({"--n_mcts=4"}, keys.Peer()));
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(good), 0) << cluster.ActorLog(good);
  Json summary = cluster.ReadJson("summary.json");
  EXPECT_EQ(summary["finished"], true);
  EXPECT_GT(summary["episodes"].get<double>(), 0);
  EXPECT_EQ(summary["bad_messages"], 0);
  // The stranger was denied by key; the keyless actor and probe and the
  // actor holding the wrong learner key failed the handshake.
  ExpectRefusals(cluster.LearnerLog(), summary, 1, 3);
}

// The issue: a default `ponder run` (loopback, no keys given) let any local
// user join as a peer. Now every run makes keys of its own: a peer without
// them is refused at the handshake, and learns nothing.
TEST(CurveAuthTest, ADefaultRunAdmitsNoPeerWithoutItsKeys) {
  const std::string dir = FreshDir("default_run");
  const std::string out = dir + "/run";
  absl::StatusOr<ChildProcess> run = ChildProcess::Spawn(
      {.argv = {PONDER_BINARY, "run", "--actors=1", "--n_mcts=4", "--budget=6s",
                "--out=" + out},
       .log_path = dir + "/run.log",
       .name = "run"});
  ASSERT_TRUE(run.ok()) << run.status();
  std::string endpoint;
  for (int i = 0; i < 600 && endpoint.empty(); ++i) {
    endpoint = ReadFile(out + "/endpoint").value_or("");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_FALSE(endpoint.empty()) << ReadFile(dir + "/run.log").value_or("");
  while (!endpoint.empty() && endpoint.back() == '\n') endpoint.pop_back();

  PonderResult actor = RunPonder(
      {"actor", "--connect=" + endpoint, "--n_mcts=4", "--connect_timeout=3s"},
      dir);
  EXPECT_EQ(actor.exit_code, 1) << actor.output;
  EXPECT_FALSE(Contains(actor.output, "welcomed")) << actor.output;
  EXPECT_TRUE(Contains(actor.output, "--curve_key")) << actor.output;
  PonderResult probe =
      RunPonder({"probe", "--connect=" + endpoint, "--timeout=2s"}, dir);
  EXPECT_EQ(probe.exit_code, 1) << probe.output;
  EXPECT_FALSE(Contains(probe.output, "actors")) << probe.output;

  ASSERT_EQ(run->WaitFor(120.0 * kHangGuardScale), 0)
      << ReadFile(dir + "/run.log").value_or("");
  absl::StatusOr<Json> summary =
      ParseJson(ReadFile(out + "/summary.json").value_or(""));
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_EQ((*summary)["finished"], true);
  EXPECT_EQ((*summary)["bad_messages"], 0);
  EXPECT_GE((*summary)["refused_connections"].get<double>(), 2);
}

TEST(CurveAuthTest, KeysAddedAndRemovedTakeEffectWithoutARestart) {
  Keys keys("reload_keys");
  Cluster cluster("reload");
  cluster.StartLearner(
      Join({"--actors=1", "--budget=2s", "--n_mcts=4"}, keys.Learner()));
  ASSERT_FALSE(cluster.endpoint().empty());
  const std::vector<std::string> quick = {"--n_mcts=4", "--connect_timeout=3s"};
  const int early =
      cluster.StartActor(Join(quick, keys.Peer("other/stranger")));
  EXPECT_EQ(cluster.WaitActor(early, 60), 1) << cluster.ActorLog(early);
  EXPECT_TRUE(
      Contains(cluster.ActorLog(early), "is not in its --authorized_keys"))
      << cluster.ActorLog(early);

  // The operator admits the stranger and revokes the actor's key. The
  // learner rereads the directory at most once a second, when a peer
  // arrives: wait that second out.
  std::filesystem::copy_file(keys.dir() + "/other/stranger.pub",
                             keys.dir() + "/clients/stranger.pub");
  std::filesystem::remove(keys.dir() + "/clients/actor.pub");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const int revoked = cluster.StartActor(Join(quick, keys.Peer()));
  EXPECT_EQ(cluster.WaitActor(revoked, 60), 1) << cluster.ActorLog(revoked);
  EXPECT_TRUE(
      Contains(cluster.ActorLog(revoked), "is not in its --authorized_keys"))
      << cluster.ActorLog(revoked);
  const int admitted =
      cluster.StartActor(Join({"--n_mcts=4"}, keys.Peer("other/stranger")));
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(admitted), 0) << cluster.ActorLog(admitted);
  Json summary = cluster.ReadJson("summary.json");
  EXPECT_EQ(summary["finished"], true);
  EXPECT_GT(summary["episodes"].get<double>(), 0);
  EXPECT_TRUE(Contains(cluster.LearnerLog(),
                       "--authorized_keys changed: 1 key(s) added, 1 removed"))
      << cluster.LearnerLog();
  ExpectRefusals(cluster.LearnerLog(), summary, 2, 0);
}

TEST(CurveAuthTest, AnExposedBindNeedsKeysOrInsecure) {
  const std::string dir = FreshDir("exposed");
  struct Case {
    std::string bind;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"tcp://*:5555", {"--insecure", "ponder keygen"}},
      {"tcp://0.0.0.0:5555", {"--insecure", "ponder keygen"}},
      // The issue: ZeroMQ took port 99999 modulo 65536 and listened on
      // another port without a word.
      {"tcp://127.0.0.1:99999", {"port 99999 is out of range"}},
  };
  for (const Case& c : cases) {
    PonderResult refused = RunPonder(
        {"learner", "--bind=" + c.bind, "--actors=1", "--out=" + dir + "/run"},
        dir);
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    for (const std::string& text : c.says) {
      EXPECT_TRUE(Contains(refused.output, text)) << refused.output;
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/run"));
  }
  // The default is loopback.
  PonderResult help = RunPonder({"learner", "--help"}, dir);
  EXPECT_TRUE(Contains(help.output, "default: tcp://127.0.0.1:5555"))
      << help.output;

  Cluster cluster("insecure");
  cluster.StartLearner({"--bind=tcp://0.0.0.0:*", "--insecure", "--actors=1",
                        "--budget=1s", "--n_mcts=4"});
  ASSERT_FALSE(cluster.endpoint().empty());
  cluster.StartActor({"--n_mcts=4"});
  ASSERT_EQ(cluster.WaitLearner(), 0) << cluster.LearnerLog();
  EXPECT_EQ(cluster.WaitActor(0), 0) << cluster.ActorLog(0);
  EXPECT_TRUE(Contains(cluster.LearnerLog(), "--insecure"))
      << cluster.LearnerLog();
}

TEST(CurveAuthTest, BadKeyFilesAreUsageErrorsNamingTheFile) {
  Keys keys("bad_keys");
  const std::string& dir = keys.dir();
  ASSERT_TRUE(WriteFileAtomically(dir + "/garbage.key", "garbage\n").ok());
  ASSERT_EQ(::chmod((dir + "/garbage.key").c_str(), 0600), 0);
  ASSERT_TRUE(WriteFileAtomically(dir + "/garbage.pub", "garbage\n").ok());
  std::filesystem::create_directories(dir + "/empty");
  const std::string learner_key = dir + "/learner.key";
  const std::string out = "--out=" + dir + "/run";

  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"learner", out, "--curve_key=" + dir + "/none.key",
        "--authorized_keys=" + dir + "/clients"},
       dir + "/none.key"},
      {{"learner", out, "--curve_key=" + dir + "/garbage.key",
        "--authorized_keys=" + dir + "/clients"},
       dir + "/garbage.key is not a secret key file"},
      {{"learner", out, "--curve_key=" + learner_key},
       "--curve_key and --authorized_keys go together"},
      {{"learner", out, "--curve_key=" + learner_key,
        "--authorized_keys=" + dir + "/empty"},
       "has no *.pub files"},
      {{"learner", out, "--insecure", "--curve_key=" + learner_key,
        "--authorized_keys=" + dir + "/clients"},
       "--insecure contradicts --curve_key"},
      {{"actor", "--connect=tcp://127.0.0.1:1",
        "--curve_key=" + dir + "/clients/actor.key"},
       "--curve_key and --learner_key go together"},
      {{"probe", "--connect=tcp://127.0.0.1:1",
        "--curve_key=" + dir + "/clients/actor.key",
        "--learner_key=" + dir + "/garbage.pub"},
       dir + "/garbage.pub is not a public key file"},
  };
  for (const Case& c : cases) {
    PonderResult result = RunPonder(c.args, dir);
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_TRUE(Contains(result.output, c.says))
        << "expected '" << c.says << "' in:\n"
        << result.output;
  }

  // A secret key others can read is refused, not used.
  ASSERT_EQ(::chmod(learner_key.c_str(), 0644), 0);
  PonderResult exposed =
      RunPonder({"learner", out, "--curve_key=" + learner_key,
                 "--authorized_keys=" + dir + "/clients"},
                dir);
  EXPECT_EQ(exposed.exit_code, 2) << exposed.output;
  EXPECT_TRUE(Contains(exposed.output, "readable by other users"))
      << exposed.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/run"));
}

// A folder of authorized keys others could drop a key into is refused at
// the start (a key dropped into a world-writable one was once admitted 1.5 s
// later), naming the path and its mode, as ssh refuses one.
TEST(CurveAuthTest, AuthorizedKeysOthersCouldWriteAreRefused) {
  Keys keys("writable_keys");
  const std::string clients = keys.dir() + "/clients";
  struct Case {
    std::string path;
    mode_t mode;
  };
  for (const Case& c : {Case{clients, 01777}, Case{clients, 0775},
                        Case{clients + "/actor.pub", 0666}}) {
    ASSERT_EQ(::chmod(c.path.c_str(), c.mode), 0);
    std::vector<std::string> args = {"learner", "--out=" + keys.dir() + "/run"};
    for (const std::string& flag : keys.Learner()) args.push_back(flag);
    PonderResult refused = RunPonder(args, keys.dir());
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    EXPECT_TRUE(Contains(refused.output,
                         absl::StrFormat("%s has mode %04o", c.path, c.mode)))
        << refused.output;
    EXPECT_FALSE(std::filesystem::exists(keys.dir() + "/run"));
    ASSERT_EQ(::chmod(c.path.c_str(), c.path == clients ? 0755 : 0644), 0);
  }
}

}  // namespace
}  // namespace ponder
