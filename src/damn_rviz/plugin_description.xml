<library path="lib/libdamn_rviz">
  <class name="damn_rviz/VoteHistogram" type="damn_rviz::VoteHistogramDisplay" base_class_type="rviz::Display">
    <description>DAMN arbiter state (damn_msgs/ArbiterState) in the vehicle frame: a fan of candidate
      arcs coloured by vote, bars of each behavior's, the combined and the smoothed votes, and the
      chosen command (Rosenblatt and Thorpe, Figure 2).</description>
    <message_type>damn_msgs/ArbiterState</message_type>
  </class>
  <class name="damn_rviz/FieldOfRegard" type="damn_rviz::FieldOfRegardDisplay" base_class_type="rviz::Display">
    <description>DAMN field-of-regard arbiter state (damn_msgs/FieldOfRegardState): every pan-tilt
      option's ground footprint shaded by its vote, the chosen one darkest (Rosenblatt and Thorpe,
      Figure 3).</description>
    <message_type>damn_msgs/FieldOfRegardState</message_type>
  </class>
  <class name="damn_rviz/VotesPanel" type="damn_rviz::VotesPanel" base_class_type="rviz::Panel">
    <description>DAMN votes of one arbiter (damn/&lt;space&gt;/state) as a 2-D chart in the layout of
      Rosenblatt and Thorpe's Figure 2 (each behavior, combined, smoothed with the chosen command),
      the mode and weight set, each behavior's age/active state, and weight sliders that call
      damn/&lt;space&gt;/set_weights.</description>
  </class>
</library>
