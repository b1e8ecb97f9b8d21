<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town10">
    <waypoint x="95.975" y="-54.013" z="0.000" pitch="0.000" roll="0.000" yaw="-13.160"/>
    <waypoint x="258.915" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="179.189"/>
    <waypoint x="233.393" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="179.568"/>
  </route>
  <route id="1" town="Town10">
    <waypoint x="76.750" y="88.702" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="46.626" y="131.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="103.955" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="76.955" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="2" town="Town10">
    <waypoint x="102.105" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="178.105" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="226.750" y="26.298" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="253.526" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="298.250" y="50.247" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="3" town="Town10">
    <waypoint x="116.182" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="46.182" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="103.989" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="28.683" y="63.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="64.683" y="63.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="4" town="Town10">
    <waypoint x="223.250" y="152.808" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="196.581" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="151.750" y="161.647" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="5" town="Town10">
    <waypoint x="18.042" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="103.042" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="151.750" y="156.236" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="131.093" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="6" town="Town10">
    <waypoint x="250.620" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="298.250" y="169.152" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="271.925" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="258.925" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="7" town="Town10">
    <waypoint x="301.750" y="144.517" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="271.811" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="196.811" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="121.811" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="89.811" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="8" town="Town10">
    <waypoint x="256.358" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="298.250" y="104.414" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="271.187" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="226.750" y="91.041" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="226.750" y="156.041" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="226.750" y="183.041" z="0.000" pitch="0.000" roll="0.000" yaw="90.122"/>
  </route>
  <route id="9" town="Town10">
    <waypoint x="301.750" y="158.370" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="271.002" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="233.002" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="10" town="Town10">
    <waypoint x="73.250" y="90.171" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="46.943" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="38.750" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="20.508" y="-21.789" z="0.000" pitch="0.000" roll="0.000" yaw="-35.552"/>
  </route>
  <route id="11" town="Town10">
    <waypoint x="24.998" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="156.230" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="28.457" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="103.457" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="148.250" y="169.315" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="148.250" y="153.315" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="12" town="Town10">
    <waypoint x="15.896" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="76.750" y="156.089" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="87.317" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="13" town="Town10">
    <waypoint x="42.367" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="104.174" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="39.174" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="47.634" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="14" town="Town10">
    <waypoint x="257.097" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="223.250" y="38.912" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="242.760" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-0.059"/>
    <waypoint x="243.636" y="-29.510" z="0.000" pitch="0.000" roll="0.000" yaw="-155.197"/>
  </route>
  <route id="15" town="Town10">
    <waypoint x="153.455" y="-49.717" z="0.000" pitch="0.000" roll="0.000" yaw="-178.717"/>
    <waypoint x="42.738" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="103.738" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="169.738" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="16" town="Town10">
    <waypoint x="204.434" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="121.434" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="73.250" y="104.241" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="103.431" y="63.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="132.431" y="63.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="17" town="Town10">
    <waypoint x="226.750" y="24.525" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="253.752" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="90.945" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="301.750" y="109.945" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="18" town="Town10">
    <waypoint x="18.829" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="169.200" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="28.471" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="76.750" y="156.143" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="86.371" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="19" town="Town10">
    <waypoint x="223.250" y="33.148" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="243.524" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-0.999"/>
    <waypoint x="137.767" y="-49.421" z="0.000" pitch="0.000" roll="0.000" yaw="176.918"/>
  </route>
  <route id="20" town="Town10">
    <waypoint x="298.250" y="110.098" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="271.870" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="226.750" y="91.357" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="226.750" y="141.357" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="21" town="Town10">
    <waypoint x="246.229" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="91.423" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="301.750" y="118.423" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="22" town="Town10">
    <waypoint x="-1.750" y="156.113" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="28.559" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="103.559" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="114.559" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="23" town="Town10">
    <waypoint x="264.249" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="196.249" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="121.249" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="73.250" y="169.056" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="73.250" y="99.056" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="24" town="Town10">
    <waypoint x="-1.750" y="21.219" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="108.766" y="-56.623" z="0.000" pitch="0.000" roll="0.000" yaw="-9.866"/>
    <waypoint x="244.825" y="-40.468" z="0.000" pitch="0.000" roll="0.000" yaw="23.521"/>
  </route>
  <route id="25" town="Town10">
    <waypoint x="243.186" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="183.495" y="-47.247" z="0.000" pitch="0.000" roll="0.000" yaw="-171.325"/>
  </route>
  <route id="26" town="Town10">
    <waypoint x="76.750" y="90.702" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="76.750" y="155.702" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="46.627" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="168.476" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="103.476" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="85.476" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="27" town="Town10">
    <waypoint x="1.750" y="36.157" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="91.157" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="156.157" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="28.384" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="103.384" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="121.384" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="28" town="Town10">
    <waypoint x="200.995" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="148.250" y="38.802" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="121.574" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="56.574" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-179.187"/>
    <waypoint x="58.175" y="-37.953" z="0.000" pitch="0.000" roll="0.000" yaw="-23.332"/>
  </route>
  <route id="29" town="Town10">
    <waypoint x="247.151" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="26.435" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="271.893" y="66.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="226.750" y="91.856" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="30" town="Town10">
    <waypoint x="38.968" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="103.775" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="38.775" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="43.034" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="76.750" y="18.706" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="31" town="Town10">
    <waypoint x="223.250" y="99.542" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="196.314" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="121.314" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="53.314" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
</routes>
