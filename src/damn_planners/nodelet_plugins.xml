<library path="lib/libdamn_planners_nodelets">
  <class name="damn_planners/DStarBehavior" type="damn_planners::DStarBehaviorNodelet" base_class_type="nodelet::Nodelet">
    <description>D* Lite cost-to-goal grid from sensed obstacles; votes on each turn by the cost-to-goal a lookahead distance along its arc (paper, Figure 6).</description>
  </class>
  <class name="damn_planners/OmplBehavior" type="damn_planners::OmplBehaviorNodelet" base_class_type="nodelet::Nodelet">
    <description>OMPL (RRT*) Dubins or Reeds-Shepp path over the sensed obstacle grid with the minimum turning radius; replans when the path is blocked or the vehicle strays; votes on turn like pure pursuit along the path.</description>
  </class>
</library>
