<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town03">
    <waypoint x="134.258" y="160.340" z="0.000" pitch="0.000" roll="0.000" yaw="-139.806"/>
    <waypoint x="130.012" y="123.788" z="0.000" pitch="0.000" roll="0.000" yaw="-50.027"/>
    <waypoint x="148.250" y="75.541" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="193.900" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="1" town="Town03">
    <waypoint x="305.250" y="204.961" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="244.077" y="281.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="2" town="Town03">
    <waypoint x="5.250" y="63.414" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="5.250" y="180.414" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="3" town="Town03">
    <waypoint x="330.891" y="267.819" z="0.000" pitch="0.000" roll="0.000" yaw="143.373"/>
    <waypoint x="298.250" y="223.860" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="294.750" y="199.338" z="0.000" pitch="0.000" roll="0.000" yaw="-91.130"/>
  </route>
  <route id="4" town="Town03">
    <waypoint x="144.750" y="33.815" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="94.087" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-13.676" y="13.791" z="0.000" pitch="0.000" roll="0.000" yaw="137.035"/>
  </route>
  <route id="5" town="Town03">
    <waypoint x="325.834" y="21.512" z="0.000" pitch="0.000" roll="0.000" yaw="-143.295"/>
    <waypoint x="305.250" y="56.273" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="275.765" y="141.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="6" town="Town03">
    <waypoint x="172.295" y="152.635" z="0.000" pitch="0.000" roll="0.000" yaw="122.174"/>
    <waypoint x="133.556" y="159.756" z="0.000" pitch="0.000" roll="0.000" yaw="-137.916"/>
    <waypoint x="81.763" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="189.965" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="223.486" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="7" town="Town03">
    <waypoint x="251.923" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="390.958" y="176.660" z="0.000" pitch="0.000" roll="0.000" yaw="103.677"/>
  </route>
  <route id="8" town="Town03">
    <waypoint x="101.704" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="144.750" y="234.568" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="134.028" y="160.195" z="0.000" pitch="0.000" roll="0.000" yaw="-142.084"/>
    <waypoint x="75.410" y="145.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="9" town="Town03">
    <waypoint x="5.250" y="61.887" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="5.250" y="189.887" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="10" town="Town03">
    <waypoint x="155.250" y="189.137" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="126.901" y="281.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="11" town="Town03">
    <waypoint x="105.602" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="60.976" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="12" town="Town03">
    <waypoint x="328.776" y="23.810" z="0.000" pitch="0.000" roll="0.000" yaw="-141.359"/>
    <waypoint x="243.971" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="134.971" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="13" town="Town03">
    <waypoint x="265.777" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="56.704" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="301.750" y="81.704" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="14" town="Town03">
    <waypoint x="174.662" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="94.662" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="29.662" y="285.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town03">
    <waypoint x="104.619" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="55.959" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="5.250" y="194.959" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="16" town="Town03">
    <waypoint x="20.088" y="134.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="129.622" y="124.319" z="0.000" pitch="0.000" roll="0.000" yaw="-54.294"/>
    <waypoint x="144.750" y="93.754" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="17" town="Town03">
    <waypoint x="138.521" y="163.022" z="0.000" pitch="0.000" roll="0.000" yaw="-147.826"/>
    <waypoint x="82.169" y="141.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="127.728" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="18" town="Town03">
    <waypoint x="186.475" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="56.436" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="301.750" y="151.436" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="19" town="Town03">
    <waypoint x="42.518" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="229.518" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="20" town="Town03">
    <waypoint x="137.485" y="162.370" z="0.000" pitch="0.000" roll="0.000" yaw="-147.826"/>
    <waypoint x="81.945" y="141.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="89.504" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-19.208" y="19.248" z="0.000" pitch="0.000" roll="0.000" yaw="133.953"/>
  </route>
  <route id="21" town="Town03">
    <waypoint x="269.808" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="369.704" y="74.860" z="0.000" pitch="0.000" roll="0.000" yaw="-115.840"/>
  </route>
  <route id="22" town="Town03">
    <waypoint x="127.695" y="127.381" z="0.000" pitch="0.000" roll="0.000" yaw="-57.826"/>
    <waypoint x="144.750" y="75.372" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="94.644" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="5.250" y="24.934" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="23" town="Town03">
    <waypoint x="263.265" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="393.176" y="114.447" z="0.000" pitch="0.000" roll="0.000" yaw="80.899"/>
  </route>
  <route id="24" town="Town03">
    <waypoint x="52.388" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="205.388" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="288.909" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="5.431"/>
  </route>
  <route id="25" town="Town03">
    <waypoint x="180.865" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="155.250" y="45.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="155.250" y="84.862" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="26" town="Town03">
    <waypoint x="294.750" y="242.363" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="294.750" y="89.363" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="298.250" y="25.842" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="27" town="Town03">
    <waypoint x="144.750" y="97.361" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="205.602" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="53.041" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="28" town="Town03">
    <waypoint x="155.250" y="247.186" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="205.914" y="274.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="294.750" y="223.511" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="294.750" y="154.511" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="29" town="Town03">
    <waypoint x="273.909" y="134.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="294.750" y="89.363" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="298.250" y="47.842" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="30" town="Town03">
    <waypoint x="305.250" y="191.309" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="243.730" y="281.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="148.250" y="246.289" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="31" town="Town03">
    <waypoint x="305.250" y="174.720" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="270.319" y="281.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
</routes>
