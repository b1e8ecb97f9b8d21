<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="south_first_exit" town="HighwayRoundabout">
    <waypoint x="2.000" y="-100.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="72.500" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="south_second_exit" town="HighwayRoundabout">
    <waypoint x="2.000" y="-100.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="2.000" y="72.500" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="south_third_exit" town="HighwayRoundabout">
    <waypoint x="2.000" y="-100.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="-72.500" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="east_first_exit" town="HighwayRoundabout">
    <waypoint x="100.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="2.000" y="72.500" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="east_second_exit" town="HighwayRoundabout">
    <waypoint x="100.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-72.500" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="east_third_exit" town="HighwayRoundabout">
    <waypoint x="100.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-2.000" y="-72.500" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="north_first_exit" town="HighwayRoundabout">
    <waypoint x="-2.000" y="100.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-72.500" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="north_second_exit" town="HighwayRoundabout">
    <waypoint x="-2.000" y="100.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-2.000" y="-72.500" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="north_third_exit" town="HighwayRoundabout">
    <waypoint x="-2.000" y="100.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="72.500" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="west_first_exit" town="HighwayRoundabout">
    <waypoint x="-100.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="-2.000" y="-72.500" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="west_second_exit" town="HighwayRoundabout">
    <waypoint x="-100.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="72.500" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="west_third_exit" town="HighwayRoundabout">
    <waypoint x="-100.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="2.000" y="72.500" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
</routes>
