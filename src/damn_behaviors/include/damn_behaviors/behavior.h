#pragma once
// damn_behaviors::Behavior: the voting interface shared by every DAMN behavior nodelet.
//
// A behavior only says how much it likes each option of one or more command spaces; the
// arbiters weigh and combine (paper, sec. 2). Lifecycle:
//   1. onInit() reads ~name (default: the nodelet's name), ~rate (Hz, default
//      defaultRate()) and ~lifetime (s, 0 = the arbiter's timeout), then calls setup(),
//      where the subclass reads its parameters, declares its spaces with addSpace() and
//      subscribes to its inputs. A bad parameter throws std::runtime_error("~name: why"):
//      the nodelet fails to load, naming the parameter.
//   2. Every 1/~rate s, vote(now) fills space.votes with raw votes in [-1, 1] (never
//      weighted: only the arbiter applies weights) and returns false if it has nothing to
//      say yet (e.g. no sensor data). The base checks every vector (length, finite, range)
//      and publishes it as damn_msgs/VoteArray on damn/<space>/votes, stamped `now`.
//   3. Input callbacks run on other threads: lock mutex() around state they share with vote().
// Bad input (reportBadInput) and bad votes get a throttled warning naming the source and
// the reason and are counted in diagnostics. Every behavior also runs as its own process:
//   rosrun nodelet nodelet standalone damn_behaviors/<Name>
#include <damn_msgs/VoteArray.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace damn_behaviors {

class Behavior : public nodelet::Nodelet {
 public:
  struct Space {
    std::string name;
    double min = 0.0, max = 1.0;
    int count = 2;
    std::vector<double> values;  // command value of each option
    std::vector<float> votes;    // filled by vote()
    bool enabled = true;         // vote() may switch a space off for one cycle
    ros::Publisher pub;
  };

 protected:
  virtual void setup(ros::NodeHandle& nh, ros::NodeHandle& pnh) = 0;
  virtual bool vote(const ros::Time& now) = 0;
  virtual double defaultRate() const { return 10.0; }
  // Extra diagnostics of the subclass (called with mutex() held).
  virtual void diagnose(diagnostic_updater::DiagnosticStatusWrapper&) {}

  // Declares a space the behavior votes on. ~<name>/min, ~<name>/max and ~<name>/count
  // override the defaults. Call from setup().
  Space& addSpace(const std::string& name, double min, double max, int count);
  // Throttled warning (per source) and a count in diagnostics.
  void reportBadInput(const std::string& source, const std::string& reason);
  const std::string& behaviorName() const { return name_; }
  std::mutex& mutex() { return mutex_; }

 private:
  void onInit() final;
  void onTimer(const ros::TimerEvent&);
  void diagnoseBase(diagnostic_updater::DiagnosticStatusWrapper& stat);
  bool publishable(const Space& s, std::string* why) const;

  std::mutex mutex_;
  std::string name_;
  double rate_ = 10.0, lifetime_ = 0.0;
  std::vector<std::unique_ptr<Space>> spaces_;
  ros::Timer timer_, diag_timer_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  std::map<std::string, std::uint64_t> bad_inputs_;
  std::map<std::string, ros::WallTime> last_warning_;
  std::uint64_t cycles_ = 0, published_ = 0, silent_ = 0, bad_votes_ = 0;
  double compute_us_sum_ = 0.0, compute_us_max_ = 0.0;
  ros::WallTime last_diag_;
};

}  // namespace damn_behaviors
