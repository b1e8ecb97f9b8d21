<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town05">
    <waypoint x="409.525" y="445.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="309.525" y="445.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="1" town="Town05">
    <waypoint x="409.579" y="111.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.619"/>
    <waypoint x="358.250" y="58.138" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="2" town="Town05">
    <waypoint x="114.750" y="56.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="62.645" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="3" town="Town05">
    <waypoint x="361.750" y="280.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="361.750" y="380.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="4" town="Town05">
    <waypoint x="49.579" y="111.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.611"/>
    <waypoint x="-1.750" y="58.138" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="5" town="Town05">
    <waypoint x="121.750" y="156.862" z="0.000" pitch="0.000" roll="0.000" yaw="89.763"/>
    <waypoint x="177.111" y="214.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="6" town="Town05">
    <waypoint x="529.467" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="429.467" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="7" town="Town05">
    <waypoint x="121.750" y="59.437" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="68.122" y="111.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="8" town="Town05">
    <waypoint x="234.750" y="56.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="182.645" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="9" town="Town05">
    <waypoint x="121.750" y="280.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="121.750" y="380.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="10" town="Town05">
    <waypoint x="430.421" y="328.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.381"/>
    <waypoint x="481.750" y="381.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="11" town="Town05">
    <waypoint x="416.525" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="365.250" y="57.203" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="12" town="Town05">
    <waypoint x="49.100" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-50.900" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="13" town="Town05">
    <waypoint x="289.579" y="331.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.619"/>
    <waypoint x="238.250" y="278.138" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="14" town="Town05">
    <waypoint x="234.750" y="276.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="182.645" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town05">
    <waypoint x="169.100" y="445.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="69.100" y="445.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="16" town="Town05">
    <waypoint x="190.421" y="438.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.389"/>
    <waypoint x="241.750" y="491.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="17" town="Town05">
    <waypoint x="183.900" y="434.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="234.750" y="382.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="18" town="Town05">
    <waypoint x="70.475" y="434.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="170.475" y="434.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="19" town="Town05">
    <waypoint x="289.579" y="221.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.619"/>
    <waypoint x="238.250" y="168.138" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="20" town="Town05">
    <waypoint x="234.750" y="386.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="182.645" y="335.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="21" town="Town05">
    <waypoint x="-5.250" y="269.025" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="169.025" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="22" town="Town05">
    <waypoint x="310.421" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.389"/>
    <waypoint x="361.750" y="51.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="23" town="Town05">
    <waypoint x="176.100" y="335.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="121.750" y="393.149" z="0.000" pitch="0.000" roll="0.000" yaw="90.229"/>
  </route>
  <route id="24" town="Town05">
    <waypoint x="481.750" y="280.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="481.750" y="380.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="25" town="Town05">
    <waypoint x="289.579" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.619"/>
    <waypoint x="238.250" y="-51.862" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="26" town="Town05">
    <waypoint x="474.750" y="276.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="422.645" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="27" town="Town05">
    <waypoint x="169.100" y="115.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="69.100" y="115.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="28" town="Town05">
    <waypoint x="-1.750" y="157.079" z="0.000" pitch="0.000" roll="0.000" yaw="-89.524"/>
    <waypoint x="51.362" y="108.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="29" town="Town05">
    <waypoint x="114.750" y="276.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="62.645" y="225.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="30" town="Town05">
    <waypoint x="409.100" y="335.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="309.100" y="335.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="31" town="Town05">
    <waypoint x="118.250" y="46.851" z="0.000" pitch="0.000" roll="0.000" yaw="-89.771"/>
    <waypoint x="171.590" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
</routes>
