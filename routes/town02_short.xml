<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town02">
    <waypoint x="98.250" y="59.957" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="138.124" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="168.124" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="1" town="Town02">
    <waypoint x="198.250" y="64.638" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="163.490" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="30.237" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="144.965" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="2" town="Town02">
    <waypoint x="201.750" y="28.634" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="110.634" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="163.867" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="130.867" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="3" town="Town02">
    <waypoint x="70.699" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="31.448" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="107.448" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="36.595" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="73.595" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="4" town="Town02">
    <waypoint x="98.250" y="103.247" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="50.247" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="66.519" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="5" town="Town02">
    <waypoint x="98.250" y="139.233" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="50.233" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="62.505" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="44.505" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="6" town="Town02">
    <waypoint x="165.734" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="29.234" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="191.685" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="179.248"/>
  </route>
  <route id="7" town="Town02">
    <waypoint x="32.409" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="30.738" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="92.738" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="8" town="Town02">
    <waypoint x="101.750" y="37.708" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="137.436" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="110.517" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="176.983" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="9" town="Town02">
    <waypoint x="-1.750" y="68.409" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="36.090" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="138.090" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="180.090" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="10" town="Town02">
    <waypoint x="30.661" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="137.661" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="131.192" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="88.192" z="0.000" pitch="0.000" roll="0.000" yaw="-91.251"/>
  </route>
  <route id="11" town="Town02">
    <waypoint x="-1.750" y="147.210" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="53.210" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="36.289" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="69.289" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="12" town="Town02">
    <waypoint x="-1.750" y="145.027" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="53.027" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="36.473" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="65.473" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="13" town="Town02">
    <waypoint x="101.750" y="136.614" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="62.305" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="128.805" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="63.805" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="14" town="Town02">
    <waypoint x="152.784" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="29.944" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="87.944" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="15" town="Town02">
    <waypoint x="-1.750" y="33.072" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="36.428" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="101.750" y="30.509" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="87.509" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="16" town="Town02">
    <waypoint x="156.996" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="61.996" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="31.151" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="101.151" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="17" town="Town02">
    <waypoint x="146.248" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="62.248" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="153.748" z="0.000" pitch="0.000" roll="0.000" yaw="-93.012"/>
  </route>
  <route id="18" town="Town02">
    <waypoint x="-1.750" y="20.103" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="36.397" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="137.397" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="30.897" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="19" town="Town02">
    <waypoint x="181.252" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="29.752" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="110.752" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="158.748" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="20" town="Town02">
    <waypoint x="101.750" y="32.674" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="110.674" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="142.674" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="21" town="Town02">
    <waypoint x="198.250" y="57.514" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="150.367" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="22" town="Town02">
    <waypoint x="14.543" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="101.750" y="30.624" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="111.352" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="23" town="Town02">
    <waypoint x="128.448" y="161.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="98.250" y="129.368" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="137.713" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="161.713" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="24" town="Town02">
    <waypoint x="64.403" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="30.745" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="106.745" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="133.745" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="25" town="Town02">
    <waypoint x="79.619" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="101.750" y="30.700" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="110.700" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="151.700" z="0.000" pitch="0.000" roll="0.000" yaw="89.189"/>
  </route>
  <route id="26" town="Town02">
    <waypoint x="101.750" y="39.376" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="110.376" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="138.104" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="130.749" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="99.749" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="27" town="Town02">
    <waypoint x="184.184" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="30.543" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="137.271" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="156.271" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="28" town="Town02">
    <waypoint x="1.750" y="125.529" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="36.676" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="98.250" y="129.597" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="108.484" y="78.250" z="0.000" pitch="0.000" roll="0.000" yaw="-0.063"/>
  </route>
  <route id="29" town="Town02">
    <waypoint x="158.328" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="28.828" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="201.750" y="71.828" z="0.000" pitch="0.000" roll="0.000" yaw="91.334"/>
  </route>
  <route id="30" town="Town02">
    <waypoint x="129.499" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="201.750" y="28.999" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="162.920" y="81.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="101.750" y="95.808" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="31" town="Town02">
    <waypoint x="147.717" y="158.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="131.135" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="97.135" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
</routes>
