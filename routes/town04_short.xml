<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town04">
    <waypoint x="155.609" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="55.483" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="164.335" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="98.250" y="-63.931" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="105.250" y="-19.372" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="138.259" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="32.759" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="68.759" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="185.017" y="-242.336" z="0.000" pitch="0.000" roll="0.000" yaw="8.497"/>
    <waypoint x="367.940" y="-178.313" z="0.000" pitch="0.000" roll="0.000" yaw="30.860"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="-1.750" y="142.709" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-156.922" y="95.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="198.250" y="136.594" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="54.594" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="193.447" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-178.158"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="94.750" y="-189.644" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="31.254" y="-226.938" z="0.000" pitch="0.000" roll="0.000" yaw="172.831"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="94.750" y="209.553" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="61.922" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="6.922" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.688"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="61.428" y="409.893" z="0.000" pitch="0.000" roll="0.000" yaw="3.929"/>
    <waypoint x="94.750" y="329.322" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="94.750" y="188.322" z="0.000" pitch="0.000" roll="0.000" yaw="-89.382"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="94.750" y="351.754" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="146.285" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="116.588" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="101.750" y="52.805" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="137.532" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="238.002" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="502.323" y="-5.131" z="0.000" pitch="0.000" roll="0.000" yaw="-112.264"/>
    <waypoint x="386.814" y="-145.195" z="0.000" pitch="0.000" roll="0.000" yaw="-144.764"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="105.250" y="-128.553" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="61.765" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="32.382" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="50.382" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="198.250" y="34.323" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="164.176" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="98.250" y="-21.090" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="52.013" y="409.159" z="0.000" pitch="0.000" roll="0.000" yaw="4.869"/>
    <waypoint x="94.750" y="328.766" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="164.296" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="-129.629" y="95.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-270.629" y="95.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="72.974" y="-248.100" z="0.000" pitch="0.000" roll="0.000" yaw="-2.806"/>
    <waypoint x="251.072" y="-228.054" z="0.000" pitch="0.000" roll="0.000" yaw="15.830"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="198.250" y="37.066" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="163.919" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="98.250" y="-76.348" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="-298.910" y="95.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-301.293" y="187.602" z="0.000" pitch="0.000" roll="0.000" yaw="67.152"/>
    <waypoint x="-218.433" y="300.201" z="0.000" pitch="0.000" roll="0.000" yaw="41.227"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="198.250" y="49.244" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="164.097" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="33.812" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="59.812" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="201.750" y="25.280" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="126.280" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="20" town="Town04">
    <waypoint x="-335.928" y="128.362" z="0.000" pitch="0.000" roll="0.000" yaw="-98.271"/>
    <waypoint x="-288.130" y="-68.067" z="0.000" pitch="0.000" roll="0.000" yaw="-55.454"/>
  </route>
  <route id="21" town="Town04">
    <waypoint x="481.114" y="-77.941" z="0.000" pitch="0.000" roll="0.000" yaw="53.933"/>
    <waypoint x="529.198" y="54.025" z="0.000" pitch="0.000" roll="0.000" yaw="81.789"/>
  </route>
  <route id="22" town="Town04">
    <waypoint x="101.750" y="13.128" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="136.856" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="55.236" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="164.089" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="151.089" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="23" town="Town04">
    <waypoint x="65.392" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="147.892" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="122.892" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="24" town="Town04">
    <waypoint x="-1.750" y="127.329" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-158.302" y="95.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="25" town="Town04">
    <waypoint x="94.750" y="224.776" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="61.146" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="147.646" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="135.646" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="26" town="Town04">
    <waypoint x="322.733" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="514.733" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="-1.382"/>
  </route>
  <route id="27" town="Town04">
    <waypoint x="-1.750" y="139.504" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="36.762" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="71.762" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="28" town="Town04">
    <waypoint x="1.750" y="147.765" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="35.912" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="101.750" y="188.178" z="0.000" pitch="0.000" roll="0.000" yaw="88.559"/>
  </route>
  <route id="29" town="Town04">
    <waypoint x="137.918" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="147.935" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="50.935" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="30" town="Town04">
    <waypoint x="-33.165" y="-214.748" z="0.000" pitch="0.000" roll="0.000" yaw="165.648"/>
    <waypoint x="-164.623" y="-159.863" z="0.000" pitch="0.000" roll="0.000" yaw="148.558"/>
  </route>
  <route id="31" town="Town04">
    <waypoint x="160.909" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="33.999" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="123.999" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="105.250" y="217.468" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
</routes>
