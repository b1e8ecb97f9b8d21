<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="south_left" town="HighwayIntersection">
    <waypoint x="2.000" y="-66.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="-51.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="south_straight" town="HighwayIntersection">
    <waypoint x="2.000" y="-66.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="2.000" y="51.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="south_right" town="HighwayIntersection">
    <waypoint x="2.000" y="-66.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="51.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="west_left" town="HighwayIntersection">
    <waypoint x="-66.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="2.000" y="51.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="west_straight" town="HighwayIntersection">
    <waypoint x="-66.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="51.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="west_right" town="HighwayIntersection">
    <waypoint x="-66.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="-2.000" y="-51.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="north_left" town="HighwayIntersection">
    <waypoint x="-2.000" y="66.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="51.000" y="-2.000" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="north_straight" town="HighwayIntersection">
    <waypoint x="-2.000" y="66.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-2.000" y="-51.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="north_right" town="HighwayIntersection">
    <waypoint x="-2.000" y="66.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-51.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="east_left" town="HighwayIntersection">
    <waypoint x="66.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-2.000" y="-51.000" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="east_straight" town="HighwayIntersection">
    <waypoint x="66.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-51.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="east_right" town="HighwayIntersection">
    <waypoint x="66.000" y="2.000" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="2.000" y="51.000" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
</routes>
