#pragma once
// Messages <-> the arbiter cores' plain types, in one place (as grid_map_ros'
// GridMapRosConverter): the nodelets and replay_bag convert through these and nothing else.
#include <damn_msgs/ArbiterState.h>
#include <damn_msgs/BehaviorState.h>
#include <damn_msgs/GroundVotes.h>
#include <damn_msgs/PanTiltVotes.h>
#include <damn_msgs/VoteArray.h>
#include <damn_msgs/VoteGrid.h>
#include <geometry_msgs/Point32.h>

#include "damn_arbiter/arbiter_core.h"
#include "damn_arbiter/behavior_table.h"
#include "damn_arbiter/field_of_regard.h"

namespace damn_arbiter {

// The message as a Ballot stamped with its header stamp.
Ballot toBallot(const damn_msgs::VoteArray& msg);
// A VoteGrid as a Ballot (axes and their names; counts clamped, the core checks them).
Ballot toBallot(const damn_msgs::VoteGrid& msg);
// One behavior's row of an arbiter state: its weight, freshness, last votes and the
// number of its messages rejected so far.
damn_msgs::BehaviorState toMsg(const BehaviorRecord& b, const std::vector<float>& votes, std::uint64_t rejected);
// The whole state of an arbiter (1-D or coupled) after a cycle at `stamp`; `out` is reused between
// cycles (its vectors keep their capacity).
void toMsg(const ArbiterCore& core, const ros::Time& stamp, damn_msgs::ArbiterState* out);
geometry_msgs::Point32 toPoint32(const Point2& p);
// Ground votes in the message's own frame (the caller transforms them into odom): its
// polygons, then its patch as one square per voted cell; why the patch is unusable, or kNone.
RejectReason toGroundBallot(const damn_msgs::GroundVotes& msg, GroundBallot* out);
PanTiltBallot toPanTiltBallot(const damn_msgs::PanTiltVotes& msg);

}  // namespace damn_arbiter
