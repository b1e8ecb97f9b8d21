<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town06">
    <waypoint x="1405.250" y="189.798" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1260.754" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="705.250" y="176.293" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="497.134" y="265.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="473.641" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="245.641" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="44.900" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="210.327" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="150.327" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="1394.750" y="217.852" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1348.624" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="1355.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1394.750" y="209.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1394.750" y="79.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1380.445" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="694.750" y="219.831" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="904.740" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="70.493" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="353.493" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="705.250" y="192.557" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="821.784" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="44.900" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-5.250" y="210.452" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="114.452" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="916.318" y="121.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1082.318" y="121.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="1355.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1394.750" y="209.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1394.750" y="77.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="744.900" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="607.900" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="651.743" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="834.743" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="705.250" y="216.460" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="484.967" y="265.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="1405.250" y="220.398" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1246.154" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="705.250" y="57.664" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="597.764" y="131.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="1035.527" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1313.527" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="18" town="Town06">
    <waypoint x="705.250" y="77.507" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="905.734" y="121.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="19" town="Town06">
    <waypoint x="1093.845" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="845.845" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="20" town="Town06">
    <waypoint x="655.100" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="701.750" y="49.774" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="674.176" y="131.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="21" town="Town06">
    <waypoint x="1186.051" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="996.051" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="22" town="Town06">
    <waypoint x="5.250" y="191.456" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="209.684" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="23" town="Town06">
    <waypoint x="1185.610" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1057.610" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="24" town="Town06">
    <waypoint x="744.900" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="698.250" y="210.226" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="763.824" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="25" town="Town06">
    <waypoint x="705.250" y="25.474" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="705.250" y="179.474" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="701.750" y="207.995" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="26" town="Town06">
    <waypoint x="694.750" y="85.254" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="485.026" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="27" town="Town06">
    <waypoint x="705.250" y="78.354" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="458.074" y="131.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="28" town="Town06">
    <waypoint x="-5.250" y="199.983" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="97.983" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="29" town="Town06">
    <waypoint x="655.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="694.750" y="209.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="694.750" y="102.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="30" town="Town06">
    <waypoint x="5.250" y="211.377" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="263.604" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="31" town="Town06">
    <waypoint x="1405.250" y="230.616" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1310.935" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
</routes>
