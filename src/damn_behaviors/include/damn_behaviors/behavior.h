#pragma once
// damn_behaviors::Behavior: the voting interface shared by every DAMN behavior nodelet.
//
// A behavior only says how much it likes each option of one or more command spaces; the
// arbiters weigh and combine (paper, sec. 2). Lifecycle:
//   1. onInit() reads ~name (default: the nodelet's name), ~rate (Hz, default
//      defaultRate()) and ~lifetime (s, 0 = the arbiter's timeout), then calls setup(),
//      where the subclass reads its parameters, declares its spaces with addSpace() and
//      subscribes to its inputs. A bad parameter throws std::runtime_error("~name: why"),
//      and so does a parameter in the private namespace that nothing read (a misspelt
//      key): the nodelet fails to load, naming the parameter.
//   2. Every 1/~rate s, vote(now) fills space.votes with raw votes in [-1, 1] (never
//      weighted: only the arbiter applies weights) and returns false if it has nothing to
//      say yet (e.g. no sensor data). The base checks every vector (length, finite, range)
//      and publishes it as damn_msgs/VoteArray on damn/<space>/votes, stamped `now`.
//   2b. A coupled voter (paper, sec. 2.4) also declares a grid over some of its spaces with
//      addGrid(): vote(now) fills grid.votes (row-major, the last axis fastest) and the base
//      publishes it as damn_msgs/VoteGrid on damn/<grid>/votes, for a coupled arbiter; the
//      spaces it spans are then computed but not published on their own.
//   3. A behavior may also vote as soon as an input arrives (voteOnInput(stamp), from its
//      input callback): vote(now) runs at once and the votes are stamped with the input's
//      stamp, so the arbiters answer it within one cycle instead of up to one timer period
//      later, and a command can be traced to it (damn_msgs/Command votes_stamp). The timer
//      then only fills in: it skips a tick that comes less than 1/~rate after such a vote.
// Threading: every subscription and timer is on the nodelet's single-threaded node handle
// (getNodeHandle()), so one behavior's callbacks never overlap and need no lock; a
// behavior that wants parallel input processing subscribes on getMTNodeHandle() and locks
// there. Bad input (reporter()) and bad votes get a throttled warning naming the source
// and the reason and are counted in diagnostics. Every behavior also runs as its own
// process: rosrun nodelet nodelet standalone damn_behaviors/<Name>
#include <damn_msgs/VoteArray.h>
#include <damn_msgs/VoteGrid.h>

#include <memory>
#include <string>
#include <vector>

#include "damn_behaviors/voter_nodelet.h"
#include "damn_common/command_spaces.h"

namespace damn_behaviors {

class Behavior : public VoterNodelet {
 public:
  struct Space {
    std::string name;
    double min = 0.0, max = 1.0;
    int count = 2;
    std::vector<double> values;  // command value of each option
    std::vector<float> votes;    // filled by vote()
    bool enabled = true;         // vote() may switch a space off for one cycle
    bool published = true;       // false: it is an axis of a grid, not sent on its own
    ros::Publisher pub;
  };
  struct Grid {
    std::string name;                // the coupled arbiter's space: damn/<name>/votes
    std::vector<const Space*> axes;  // in the arbiter's order, the last fastest
    std::vector<float> votes;        // filled by vote(): product of the axes' counts
    ros::Publisher pub;
  };

 protected:
  virtual void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) = 0;
  virtual bool vote(const ros::Time& now) = 0;
  virtual double defaultRate() const { return 10.0; }
  // Extra diagnostics of the subclass.
  virtual void diagnose(diagnostic_updater::DiagnosticStatusWrapper&) {}

  // Declares a space the behavior votes on, with the stack's definition as the default
  // (damn_common/command_spaces.h); ~<name>/min, ~<name>/max and ~<name>/count override
  // it. Call from setup().
  Space& addSpace(const damn_common::CommandSpace& space);

  // Declares a grid (see 2b. above) on `axes`, published on damn/<name>/votes; the axes stop
  // being published on their own. Call from setup(), after addSpace().
  Grid& addGrid(const std::string& name, const std::vector<Space*>& axes);
  // ~coupled_space (default ""): "" = vote the two lines turn and speed; a coupled arbiter's
  // space (e.g. drive) = one turn x speed grid there instead. The grid, or nullptr.
  Grid* addCoupledGrid(Space* turn, Space* speed);

  // Votes now (see 3. above); `stamp`: the input's header stamp.
  void voteOnInput(const ros::Time& stamp);

 private:
  void onInit() final;
  // vote(now), published stamped `stamp`.
  void tick(const ros::Time& now, const ros::Time& stamp);
  void publishGrid(const ros::Time& stamp);
  void diagnoseBase(diagnostic_updater::DiagnosticStatusWrapper& stat);
  bool publishable(const Space& s, std::string* why) const;
  static bool publishable(const std::vector<float>& votes, std::size_t size, std::string* why);

  double lifetime_ = 0.0;
  std::vector<std::unique_ptr<Space>> spaces_;
  std::unique_ptr<Grid> grid_;
  std::uint64_t cycles_ = 0, published_ = 0, silent_ = 0, bad_votes_ = 0;
  std::uint64_t input_votes_ = 0;  // ticks run by voteOnInput()
  ros::Time last_input_vote_;      // ros::Time::now() of the last voteOnInput()
};

}  // namespace damn_behaviors
