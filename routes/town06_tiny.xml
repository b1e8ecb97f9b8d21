<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town06">
    <waypoint x="1096.831" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1046.831" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="1" town="Town06">
    <waypoint x="1394.750" y="226.458" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1394.750" y="176.458" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="2" town="Town06">
    <waypoint x="705.250" y="212.852" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="688.576" y="265.250" z="0.000" pitch="0.000" roll="0.000" yaw="176.397"/>
  </route>
  <route id="3" town="Town06">
    <waypoint x="5.250" y="182.481" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="5.250" y="232.481" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="4" town="Town06">
    <waypoint x="655.100" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="701.750" y="14.774" z="0.000" pitch="0.000" roll="0.000" yaw="87.669"/>
  </route>
  <route id="5" town="Town06">
    <waypoint x="744.900" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="698.250" y="245.226" z="0.000" pitch="0.000" roll="0.000" yaw="-92.331"/>
  </route>
  <route id="6" town="Town06">
    <waypoint x="1264.381" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1214.381" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="7" town="Town06">
    <waypoint x="646.580" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="596.580" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="8" town="Town06">
    <waypoint x="1405.250" y="164.905" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="214.905" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="9" town="Town06">
    <waypoint x="879.108" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="929.108" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="10" town="Town06">
    <waypoint x="-5.250" y="222.700" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="172.700" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="11" town="Town06">
    <waypoint x="1394.750" y="37.197" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1369.969" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="12" town="Town06">
    <waypoint x="1405.250" y="186.769" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="236.769" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="13" town="Town06">
    <waypoint x="5.250" y="51.682" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="102.203" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="14" town="Town06">
    <waypoint x="401.302" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="351.302" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town06">
    <waypoint x="1255.149" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1205.149" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="16" town="Town06">
    <waypoint x="694.750" y="157.812" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="660.584" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="17" town="Town06">
    <waypoint x="211.212" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="261.212" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="18" town="Town06">
    <waypoint x="1394.750" y="168.223" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1394.750" y="115.223" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="19" town="Town06">
    <waypoint x="1355.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1394.750" y="237.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="20" town="Town06">
    <waypoint x="1114.311" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1064.311" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="21" town="Town06">
    <waypoint x="-5.250" y="88.721" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="38.721" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="22" town="Town06">
    <waypoint x="655.100" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="701.750" y="14.774" z="0.000" pitch="0.000" roll="0.000" yaw="87.669"/>
  </route>
  <route id="23" town="Town06">
    <waypoint x="190.012" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="240.012" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="24" town="Town06">
    <waypoint x="1332.179" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1282.179" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="25" town="Town06">
    <waypoint x="998.844" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1048.844" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="26" town="Town06">
    <waypoint x="655.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="711.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="27" town="Town06">
    <waypoint x="1355.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1394.750" y="237.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="28" town="Town06">
    <waypoint x="-5.250" y="103.791" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="53.791" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="29" town="Town06">
    <waypoint x="1405.250" y="228.647" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1386.905" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="30" town="Town06">
    <waypoint x="705.250" y="187.618" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="705.250" y="237.618" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="31" town="Town06">
    <waypoint x="-5.250" y="68.496" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-5.250" y="18.496" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="32" town="Town06">
    <waypoint x="1394.750" y="183.665" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1386.438" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="33" town="Town06">
    <waypoint x="694.750" y="173.543" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="711.029" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="-5.022"/>
  </route>
  <route id="34" town="Town06">
    <waypoint x="1405.250" y="154.372" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="204.372" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="35" town="Town06">
    <waypoint x="744.900" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="688.900" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="36" town="Town06">
    <waypoint x="5.250" y="100.549" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="37.776" y="121.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="37" town="Town06">
    <waypoint x="1405.250" y="192.186" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="242.186" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="38" town="Town06">
    <waypoint x="1238.128" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1188.128" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="39" town="Town06">
    <waypoint x="870.840" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="920.840" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="40" town="Town06">
    <waypoint x="1405.250" y="218.078" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1388.474" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="177.275"/>
  </route>
  <route id="41" town="Town06">
    <waypoint x="655.100" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="711.100" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="42" town="Town06">
    <waypoint x="694.750" y="50.037" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="682.810" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="43" town="Town06">
    <waypoint x="233.461" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="283.461" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="44" town="Town06">
    <waypoint x="1405.250" y="87.633" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="144.633" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="45" town="Town06">
    <waypoint x="1355.100" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="1394.750" y="237.672" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="46" town="Town06">
    <waypoint x="1394.750" y="154.775" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1394.750" y="104.775" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="47" town="Town06">
    <waypoint x="521.862" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="471.862" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="48" town="Town06">
    <waypoint x="1394.750" y="30.941" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1363.713" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="49" town="Town06">
    <waypoint x="694.750" y="95.514" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="694.750" y="45.514" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="50" town="Town06">
    <waypoint x="1405.250" y="26.529" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="77.529" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="51" town="Town06">
    <waypoint x="1405.250" y="168.617" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="218.617" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="52" town="Town06">
    <waypoint x="-5.250" y="27.718" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="16.730" y="-8.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="53" town="Town06">
    <waypoint x="1394.750" y="39.844" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1372.616" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="54" town="Town06">
    <waypoint x="5.250" y="218.945" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="26.173" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="55" town="Town06">
    <waypoint x="932.272" y="121.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="982.272" y="121.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="56" town="Town06">
    <waypoint x="259.189" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="309.189" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="57" town="Town06">
    <waypoint x="1311.063" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1261.063" y="268.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="58" town="Town06">
    <waypoint x="651.877" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="711.877" y="251.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="59" town="Town06">
    <waypoint x="1405.250" y="24.839" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="74.839" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="60" town="Town06">
    <waypoint x="44.900" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="22.328" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="61" town="Town06">
    <waypoint x="1394.750" y="27.963" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="1360.736" y="8.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="62" town="Town06">
    <waypoint x="1405.250" y="86.549" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1405.250" y="144.549" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="63" town="Town06">
    <waypoint x="694.750" y="154.573" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="657.345" y="138.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
</routes>
