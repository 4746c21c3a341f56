// replay_bag: recomputes every recorded arbitration cycle of a bag offline with the same core
// library as the Arbiter nodelet, and reports where the outcome differs from the recording.
// With --weights or --mode it answers "what would the vehicle have done" (open loop: the
// behaviors' votes are the recorded ones).
//
//   rosrun damn_arbiter replay_bag FILE [--weights name=w,...] [--mode damn|priority|average]
//                                       [--space NAME] [--safety name,...] [--tolerance X]
//                                       [--csv FILE] [--show N]
//
// How a cycle is reproduced exactly: each recorded ArbiterState names, per behavior, the age of
// its last accepted votes, so those votes are the VoteArray stamped state.stamp - age (matched
// within 1 us). They are submitted to an ArbiterCore configured from the state itself (grid from
// min, max and len(combined); mode, smoothing_sigma, vote_timeout, weights), which then
// arbitrates at state.stamp. A coupled arbiter's state (its `axes`) is replayed on its grid: a
// behavior's parts are its VoteGrid (on the state's space) and its VoteArrays on each axis' space;
// the newest is the one stamped state.stamp - age, each other part the latest stamped no later
// (exact when a behavior stamps the votes it sends together alike, as the Behavior base does).
// Exit status: 0 = reproduced (or a what-if run), 1 = differences, 2 = usage or bag error.
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/VoteArray.h>
#include <damn_msgs/VoteGrid.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "damn_arbiter/arbiter_core.h"
#include "damn_arbiter/arbiter_params.h"
#include "damn_arbiter/arbitration_mode.h"
#include "damn_arbiter/conversions.h"
#include "damn_arbiter/recorded_message.h"

using namespace damn_arbiter;

namespace {

constexpr double kStampTolerance = 1e-6;  // s, matching state.stamp - age to a vote's stamp

struct Options {
  std::string bag;
  std::map<std::string, double> weights;  // overrides
  bool has_mode = false;
  ArbitrationMode mode = ArbitrationMode::kDamn;
  std::string space;  // "" = every space in the bag
  std::set<std::string> safety;
  double tolerance = 0.0;  // on |command difference|; 0 = bit-exact
  std::string csv;
  int show = 10;  // differing cycles printed per space
  bool whatIf() const { return has_mode || !weights.empty(); }
};

void usage(std::ostream& o) {
  o << "usage: replay_bag FILE [--weights name=w,...] [--mode damn|priority|average] [--space NAME]\n"
       "                  [--safety name,...] [--tolerance X] [--csv FILE] [--show N]\n";
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

bool parseArgs(int argc, char** argv, Options* o, std::string* err) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= argc) {
        *err = a + " needs a value";
        return false;
      }
      *v = argv[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      usage(std::cout);
      std::exit(0);
    } else if (a == "--weights") {
      if (!value(&v)) return false;
      for (const std::string& kv : split(v, ',')) {
        const auto eq = kv.find('=');
        char* end = nullptr;
        const double w = eq == std::string::npos ? NAN : std::strtod(kv.c_str() + eq + 1, &end);
        if (eq == std::string::npos || !end || *end || !std::isfinite(w) || w < 0) {
          *err = "--weights: expected name=weight (>= 0), got '" + kv + "'";
          return false;
        }
        o->weights[kv.substr(0, eq)] = w;
      }
    } else if (a == "--mode") {
      if (!value(&v)) return false;
      if (!parseMode(v, &o->mode)) {
        *err = "--mode: unknown mode '" + v + "' (damn, priority, average)";
        return false;
      }
      o->has_mode = true;
    } else if (a == "--space") {
      if (!value(&o->space)) return false;
    } else if (a == "--safety") {
      if (!value(&v)) return false;
      for (auto& n : split(v, ',')) o->safety.insert(n);
    } else if (a == "--tolerance") {
      if (!value(&v)) return false;
      o->tolerance = std::atof(v.c_str());
    } else if (a == "--csv") {
      if (!value(&o->csv)) return false;
    } else if (a == "--show") {
      if (!value(&v)) return false;
      o->show = std::atoi(v.c_str());
    } else if (!a.empty() && a[0] == '-') {
      *err = "unknown option " + a;
      return false;
    } else if (o->bag.empty())
      o->bag = a;
    else {
      *err = "more than one bag given";
      return false;
    }
  }
  if (o->bag.empty()) {
    *err = "no bag given";
    return false;
  }
  return true;
}

// The double a float32 field most likely came from: the shortest decimal that rounds to it
// (parameters are decimal in YAML; 0.8 is stored as 0.800000011920929 in a float32).
double decimalOf(float f) {
  char buf[32];
  for (int p = 1; p <= 9; ++p) {
    std::snprintf(buf, sizeof(buf), "%.*g", p, static_cast<double>(f));
    if (std::strtof(buf, nullptr) == f) return std::strtod(buf, nullptr);
  }
  return f;
}

// "damn/turn/votes" -> "turn"
std::string spaceOfTopic(const std::string& topic) {
  const std::vector<std::string> parts = split(topic, '/');
  return parts.size() >= 2 ? parts[parts.size() - 2] : "";
}

struct Vote {
  double stamp;
  Ballot ballot;  // a VoteArray's or a VoteGrid's
};

using VotesOf = std::map<std::string, std::vector<Vote>>;  // behavior -> votes by stamp

struct Cycle {
  double t;
  bool rec_valid, rep_valid;
  int rec_peak, rep_peak;
  double rec_command, rep_command;  // a coupled arbiter's: its first axis'
  std::string status;               // "same", "differs", "skipped: ..."
};

// One space's replay: an ArbiterCore rebuilt whenever the grid or the behavior set changes.
class SpaceReplay {
 public:
  // votes: every space's (a coupled arbiter reads its own and its axes').
  SpaceReplay(std::string space, const Options& opt, const std::map<std::string, VotesOf>* votes, double bag_start)
      : space_(std::move(space)), opt_(opt), votes_(votes), bag_start_(bag_start) {}

  void run(const damn_msgs::ArbiterState& s) {
    Cycle c{s.header.stamp.toSec(), s.valid != 0, false, s.peak_index, -1, s.command, NAN, ""};
    std::string why;
    if (!configure(s, &why)) {
      c.status = "skipped: " + why;
      cycles_.push_back(c);
      return;
    }
    const double now = s.header.stamp.toSec();
    if (!s.axes.empty() && now - s.vote_timeout < bag_start_) {
      // A part the behavior sent before the recording began may still count: not in the bag.
      c.status = "skipped: coupled state within vote_timeout of the bag's start";
      cycles_.push_back(c);
      return;
    }
    // The spaces a behavior's parts come from: the state's own (a VoteArray on a 1-D arbiter, a
    // VoteGrid on a coupled one) and, on a coupled arbiter, each axis' (VoteArrays).
    std::vector<std::string> sources{space_};
    for (const damn_msgs::VoteAxis& a : s.axes) sources.push_back(a.name);
    for (const damn_msgs::BehaviorState& b : s.behaviors) {
      if (b.age < 0) continue;
      const double newest = now - b.age;
      std::vector<const Vote*> parts;
      bool exact = false;
      for (std::size_t k = 0; k < sources.size(); ++k) {
        const Vote* v = find(sources[k], b.name, newest, k > 0 || !s.axes.empty());
        if (!v) continue;
        exact = exact || std::fabs(v->stamp - newest) <= kStampTolerance;
        parts.push_back(v);
      }
      if (!exact) {
        if (b.active) {
          c.status = "skipped: votes of '" + b.name + "' not in the bag (recorded before it started?)";
          cycles_.push_back(c);
          return;
        }
        continue;  // stale either way; its votes do not count
      }
      for (const Vote* v : parts) {
        double& done = submitted_[b.name + "\n" + v->ballot.axis + "\n" + std::to_string(v->ballot.axes.size())];
        if (done == v->stamp) continue;
        Ballot ballot = v->ballot;
        ballot.behavior = b.name;
        ballot.stamp = v->stamp;
        const RejectReason r = core_->submit(ballot, now);
        if (r != RejectReason::kNone) {
          c.status = std::string("skipped: recorded votes of '") + b.name + "' rejected: " + reasonName(r);
          cycles_.push_back(c);
          return;
        }
        done = v->stamp;
      }
    }
    const ArbitrationResult& r = core_->arbitrate(now);
    bool finite = true;
    for (const double x : r.commands) finite = finite && std::isfinite(x);
    c.rep_valid = r.fusion.valid && finite;
    c.rep_peak = c.rep_valid ? static_cast<int>(r.fusion.peak_index) : -1;
    c.rep_command = c.rep_valid ? r.command : NAN;
    bool same = c.rep_valid == c.rec_valid;
    if (same && c.rec_valid)
      same = c.rep_peak == c.rec_peak && std::fabs(c.rep_command - c.rec_command) <= opt_.tolerance;
    for (std::size_t d = 1; same && c.rec_valid && d < s.commands.size() && d < r.commands.size(); ++d)
      same = std::fabs(r.commands[d] - s.commands[d]) <= opt_.tolerance;
    if (same && !c.rec_valid && !opt_.whatIf()) same = r.fusion.reason == s.reason;
    if (same && !opt_.whatIf()) {
      const auto& bs = core_->behaviors();
      for (std::size_t i = 0; i < bs.size() && i < s.behaviors.size(); ++i)
        same &= bs[i].active == s.behaviors[i].active;
    }
    c.status = same ? "same" : "differs";
    if (!same && c.rep_valid && c.rec_valid) max_diff_ = std::max(max_diff_, std::fabs(c.rep_command - c.rec_command));
    cycles_.push_back(c);
  }

  const std::vector<Cycle>& cycles() const { return cycles_; }
  const std::string& space() const { return space_; }
  double maxDiff() const { return max_diff_; }

 private:
  // The behavior's vote on `source` stamped `stamp`; or, if `latest`, the last one stamped no
  // later than that. Grids and lines of the same space are told apart by the state's kind.
  const Vote* find(const std::string& source, const std::string& behavior, double stamp, bool latest) const {
    auto sp = votes_->find(source);
    if (sp == votes_->end()) return nullptr;
    auto it = sp->second.find(behavior);
    if (it == sp->second.end()) return nullptr;
    const std::vector<Vote>& v = it->second;
    if (latest) {
      auto hi = std::upper_bound(v.begin(), v.end(), stamp + kStampTolerance,
                                 [](double t, const Vote& a) { return t < a.stamp; });
      return hi == v.begin() ? nullptr : &*(hi - 1);
    }
    auto lo = std::lower_bound(v.begin(), v.end(), stamp - kStampTolerance,
                               [](const Vote& a, double t) { return a.stamp < t; });
    if (lo != v.end() && std::fabs(lo->stamp - stamp) <= kStampTolerance) return &*lo;
    return nullptr;
  }

  bool configure(const damn_msgs::ArbiterState& s, std::string* why) {
    std::vector<std::string> names;
    for (const auto& b : s.behaviors) names.push_back(b.name);
    const int count = static_cast<int>(s.combined.size());
    std::vector<AxisParams> axes;
    for (std::size_t d = 0; d < s.axes.size(); ++d)
      axes.push_back(AxisParams{s.axes[d].name, decimalOf(s.axes[d].min), decimalOf(s.axes[d].max),
                                static_cast<int>(s.axes[d].count), d < s.axis_sigmas.size() ? s.axis_sigmas[d] : 0.0,
                                0.0});
    std::vector<double> sigmas;
    for (const AxisParams& a : axes) sigmas.push_back(a.smoothing_sigma);
    bool rebuild =
        !core_ || names != names_ || count != count_ || s.min != min_ || s.max != max_ || axisKey(axes) != axis_key_;
    for (const auto& b : s.behaviors)  // an arbiter restart forgets votes
      if (b.age < 0 && submitted_.count(b.name)) rebuild = true;
    if (rebuild) {
      ArbiterParams p = ArbiterParams::defaultsFor(s.space);
      p.space = s.space;
      p.min = decimalOf(s.min);
      p.max = decimalOf(s.max);
      p.count = count;
      p.smoothing_sigma = s.smoothing_sigma;
      p.vote_timeout = s.vote_timeout;
      p.axes = axes;
      p.max_options = std::max(p.max_options, count);
      p.behaviors.clear();
      for (const auto& b : s.behaviors) {
        BehaviorParams bp;
        bp.name = b.name;
        bp.weight = decimalOf(b.weight);
        bp.veto = b.veto;
        bp.safety = opt_.safety.count(b.name) > 0;
        p.behaviors.push_back(bp);
      }
      try {
        core_ = std::make_unique<ArbiterCore>(p);
      } catch (const std::exception& e) {
        *why = std::string("state does not configure an arbiter: ") + e.what();
        core_.reset();
        return false;
      }
      names_ = names;
      axis_key_ = axisKey(axes);
      count_ = count;
      min_ = s.min;
      max_ = s.max;
      submitted_.clear();
    }
    try {
      if (!axes.empty()) {
        if (sigmas != core_->smoothingSigmas()) core_->setSmoothingSigmas(sigmas);
      } else if (s.smoothing_sigma != core_->params().smoothing_sigma) {
        core_->setSmoothingSigma(s.smoothing_sigma);
      }
      if (s.vote_timeout != core_->params().vote_timeout) core_->setVoteTimeout(s.vote_timeout);
    } catch (const std::exception& e) {
      *why = e.what();
      return false;
    }
    ArbitrationMode mode;
    if (opt_.has_mode)
      mode = opt_.mode;
    else if (!parseMode(s.mode, &mode)) {
      *why = "unknown mode '" + s.mode + "'";
      return false;
    }
    core_->setMode(mode);
    // Weights in force: parameters are decimal (YAML), set_weights sends float32; a named
    // weight set comes from set_weights (mode_manager), so its float value is exact.
    std::vector<double> weights;
    for (const auto& b : s.behaviors) {
      auto o = opt_.weights.find(b.name);
      weights.push_back(o != opt_.weights.end() ? o->second
                        : s.weight_set.empty()  ? decimalOf(b.weight)
                                                : static_cast<double>(b.weight));
    }
    std::string msg;
    if (!core_->setWeights(names, weights, s.weight_set, &msg)) {
      *why = msg;
      return false;
    }
    return true;
  }

  static std::string axisKey(const std::vector<AxisParams>& axes) {
    std::string k;
    for (const AxisParams& a : axes)
      k += a.name + "/" + std::to_string(a.min) + "/" + std::to_string(a.max) + "/" + std::to_string(a.count) + ";";
    return k;
  }

  std::string space_;
  const Options& opt_;
  const std::map<std::string, VotesOf>* votes_;
  double bag_start_;  // s, the bag's first message
  std::unique_ptr<ArbiterCore> core_;
  std::vector<std::string> names_;
  std::string axis_key_;
  int count_ = 0;
  float min_ = 0, max_ = 0;
  std::map<std::string, double> submitted_;  // behavior and part -> stamp of the votes in the core
  std::vector<Cycle> cycles_;
  double max_diff_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::string err;
  if (!parseArgs(argc, argv, &opt, &err)) {
    std::cerr << "replay_bag: " << err << "\n";
    usage(std::cerr);
    return 2;
  }
  std::map<std::string, VotesOf> votes;  // space -> behavior -> votes
  std::vector<std::pair<std::string, damn_msgs::ArbiterState::ConstPtr>> states;
  double bag_start = 0.0;
  std::size_t malformed = 0;
  std::string first_malformed;
  try {
    rosbag::Bag bag(opt.bag, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TypeQuery(std::vector<std::string>{"damn_msgs/VoteArray", "damn_msgs/VoteGrid",
                                                                      "damn_msgs/ArbiterState"}));
    bag_start = view.getBeginTime().toSec();
    std::vector<std::uint8_t> buffer;
    for (const rosbag::MessageInstance& m : view) {
      // Bounded, not m.instantiate<>() (recorded_message.h): a hostile bag costs nothing.
      std::string why;
      const std::string space = spaceOfTopic(m.getTopic());
      if (m.getDataType() == ros::message_traits::DataType<damn_msgs::VoteArray>::value()) {
        damn_msgs::VoteArray v;
        why = decodeRecorded(m, &buffer, &v);
        if (why.empty()) {
          Vote vote{v.header.stamp.toSec(), toBallot(v)};
          vote.ballot.axis = space;  // a 1-D arbiter takes its own; a coupled one, the axis of that name
          votes[space][v.behavior].push_back(std::move(vote));
        }
      } else if (m.getDataType() == ros::message_traits::DataType<damn_msgs::VoteGrid>::value()) {
        damn_msgs::VoteGrid v;
        why = decodeRecorded(m, &buffer, &v);
        if (why.empty()) votes[space][v.behavior].push_back(Vote{v.header.stamp.toSec(), toBallot(v)});
      } else {
        auto s = boost::make_shared<damn_msgs::ArbiterState>();
        why = decodeRecorded(m, &buffer, s.get());
        if (why.empty() && (opt.space.empty() || s->space == opt.space)) states.emplace_back(s->space, s);
      }
      if (!why.empty() && malformed++ == 0) first_malformed = m.getTopic() + ": " + why;
    }
  } catch (const std::exception& e) {
    std::cerr << "replay_bag: " << opt.bag << ": " << e.what() << "\n";
    return 2;
  }
  if (malformed > 0)
    std::cerr << "replay_bag: " << opt.bag << ": " << malformed
              << " messages skipped, not decodable (first: " << first_malformed << ")\n";
  for (auto& sp : votes)
    for (auto& b : sp.second)
      std::stable_sort(b.second.begin(), b.second.end(),
                       [](const Vote& a, const Vote& c) { return a.stamp < c.stamp; });
  if (states.empty()) {
    std::cerr << "replay_bag: " << opt.bag << ": no damn_msgs/ArbiterState"
              << (opt.space.empty() ? "" : " of space " + opt.space) << "\n";
    return 2;
  }

  std::map<std::string, std::unique_ptr<SpaceReplay>> replays;
  for (const auto& st : states) {
    auto& r = replays[st.first];
    if (!r) r = std::make_unique<SpaceReplay>(st.first, opt, &votes, bag_start);
    r->run(*st.second);
  }

  std::ofstream csv;
  if (!opt.csv.empty()) {
    csv.open(opt.csv);
    csv << "space,time,recorded_valid,recorded_peak,recorded_command,replayed_valid,replayed_peak,replayed_command,"
           "status\n";
  }
  if (opt.whatIf()) {
    std::cout << "what-if:";
    if (opt.has_mode) std::cout << " mode " << modeName(opt.mode);
    for (const auto& w : opt.weights) std::cout << " " << w.first << "=" << w.second;
    std::cout << " (open loop: the recorded votes)\n";
  }
  bool differs = false;
  for (const auto& kv : replays) {
    const SpaceReplay& r = *kv.second;
    std::size_t same = 0, diff = 0, skipped = 0;
    std::map<std::string, std::size_t> skip_reasons;
    for (const Cycle& c : r.cycles()) {
      if (c.status == "same")
        ++same;
      else if (c.status == "differs")
        ++diff;
      else {
        ++skipped;
        ++skip_reasons[c.status];
      }
      if (csv.is_open()) {
        char line[256];
        std::snprintf(line, sizeof(line), "%s,%.9f,%d,%d,%.17g,%d,%d,%.17g,%s\n", r.space().c_str(), c.t, c.rec_valid,
                      c.rec_peak, c.rec_command, c.rep_valid, c.rep_peak, c.rep_command, c.status.c_str());
        csv << line;
      }
    }
    char buf[512];
    std::snprintf(buf, sizeof(buf),
                  "%s: %zu cycles, %zu replayed, %zu same, %zu differ, %zu skipped; max |command difference| %.3g\n",
                  r.space().c_str(), r.cycles().size(), same + diff, same, diff, skipped, r.maxDiff());
    std::cout << buf;
    for (const auto& s : skip_reasons) std::cout << "  " << s.second << " " << s.first << "\n";
    int shown = 0;
    for (const Cycle& c : r.cycles()) {
      if (c.status != "differs" || shown >= opt.show) continue;
      ++shown;
      std::snprintf(buf, sizeof(buf), "  t=%.6f (+%.3f s): recorded %s %.6g (peak %d), replayed %s %.6g (peak %d)\n",
                    c.t, c.t - bag_start, c.rec_valid ? "valid" : "invalid", c.rec_command, c.rec_peak,
                    c.rep_valid ? "valid" : "invalid", c.rep_command, c.rep_peak);
      std::cout << buf;
    }
    if (diff > static_cast<std::size_t>(shown))
      std::cout << "  ... " << diff - shown << " more (--show N, --csv FILE)\n";
    differs |= diff > 0;
  }
  if (opt.whatIf()) return 0;
  std::cout << (differs ? "replay differs from the recording\n" : "replay reproduces the recording\n");
  return differs ? 1 : 0;
}
