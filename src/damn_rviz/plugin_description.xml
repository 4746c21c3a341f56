<library path="lib/libdamn_rviz">
  <class name="damn_rviz/VoteHistogram" type="damn_rviz::VoteHistogramDisplay" base_class_type="rviz::Display">
    <description>DAMN arbiter state (damn_msgs/ArbiterState) in the vehicle frame: a fan of candidate
      arcs coloured by vote, bars of each behavior's, the combined and the smoothed votes, and the
      chosen command (Rosenblatt and Thorpe, Figure 2).</description>
    <message_type>damn_msgs/ArbiterState</message_type>
  </class>
</library>
