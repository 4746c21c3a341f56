<launch>
  <!-- The entry typed from the workspace root: damn_bringup's coupled.launch with every
       command-line arg (roslaunch passes the args set on the command line on through
       pass_all_args). Its args and their docs: src/damn_bringup/launch/coupled.launch. -->
  <include file="$(find damn_bringup)/launch/coupled.launch" pass_all_args="true"/>
</launch>
