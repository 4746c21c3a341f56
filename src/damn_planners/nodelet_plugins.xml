<library path="lib/libdamn_planners_nodelets">
  <class name="damn_planners/DStarBehavior" type="damn_planners::DStarBehaviorNodelet" base_class_type="nodelet::Nodelet">
    <description>D* Lite cost-to-goal grid from sensed obstacles; votes on each turn by the cost-to-goal a lookahead distance along its arc (paper, Figure 6).</description>
  </class>
</library>
