<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town04">
    <waypoint x="376.865" y="-172.863" z="0.000" pitch="0.000" roll="0.000" yaw="32.135"/>
    <waypoint x="418.321" y="-143.214" z="0.000" pitch="0.000" roll="0.000" yaw="39.130"/>
  </route>
  <route id="1" town="Town04">
    <waypoint x="372.698" y="355.444" z="0.000" pitch="0.000" roll="0.000" yaw="148.536"/>
    <waypoint x="327.792" y="379.563" z="0.000" pitch="0.000" roll="0.000" yaw="155.076"/>
  </route>
  <route id="2" town="Town04">
    <waypoint x="139.428" y="-229.835" z="0.000" pitch="0.000" roll="0.000" yaw="-176.071"/>
    <waypoint x="105.250" y="-212.180" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="3" town="Town04">
    <waypoint x="64.269" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="14.269" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="4" town="Town04">
    <waypoint x="-233.393" y="-130.302" z="0.000" pitch="0.000" roll="0.000" yaw="-41.845"/>
    <waypoint x="-193.428" y="-161.928" z="0.000" pitch="0.000" roll="0.000" yaw="-34.547"/>
  </route>
  <route id="5" town="Town04">
    <waypoint x="142.052" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="192.052" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-291.621" y="95.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-319.526" y="118.925" z="0.000" pitch="0.000" roll="0.000" yaw="83.393"/>
  </route>
  <route id="7" town="Town04">
    <waypoint x="174.222" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="224.691" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="8" town="Town04">
    <waypoint x="98.250" y="35.484" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="115.782" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="9" town="Town04">
    <waypoint x="64.889" y="410.131" z="0.000" pitch="0.000" roll="0.000" yaw="3.533"/>
    <waypoint x="94.750" y="387.853" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="10" town="Town04">
    <waypoint x="66.346" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="16.346" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="11" town="Town04">
    <waypoint x="162.527" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="112.527" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="12" town="Town04">
    <waypoint x="459.417" y="257.432" z="0.000" pitch="0.000" roll="0.000" yaw="-51.521"/>
    <waypoint x="487.883" y="215.189" z="0.000" pitch="0.000" roll="0.000" yaw="-60.847"/>
  </route>
  <route id="13" town="Town04">
    <waypoint x="98.250" y="52.396" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="8.396" z="0.000" pitch="0.000" roll="0.000" yaw="-89.535"/>
  </route>
  <route id="14" town="Town04">
    <waypoint x="1.750" y="63.132" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="-24.398" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town04">
    <waypoint x="-127.892" y="-199.516" z="0.000" pitch="0.000" roll="0.000" yaw="-24.924"/>
    <waypoint x="-80.673" y="-218.725" z="0.000" pitch="0.000" roll="0.000" yaw="-19.241"/>
  </route>
  <route id="16" town="Town04">
    <waypoint x="1.750" y="145.334" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="21.481" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="17" town="Town04">
    <waypoint x="198.250" y="113.196" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="166.287" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="18" town="Town04">
    <waypoint x="67.214" y="-230.268" z="0.000" pitch="0.000" roll="0.000" yaw="176.756"/>
    <waypoint x="16.520" y="-224.865" z="0.000" pitch="0.000" roll="0.000" yaw="171.297"/>
  </route>
  <route id="19" town="Town04">
    <waypoint x="98.250" y="138.893" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="107.979" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="-3.685"/>
  </route>
  <route id="20" town="Town04">
    <waypoint x="173.913" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="149.940" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="21" town="Town04">
    <waypoint x="-211.125" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="-161.125" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="22" town="Town04">
    <waypoint x="135.563" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="185.563" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="23" town="Town04">
    <waypoint x="98.250" y="137.023" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="98.250" y="82.023" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="24" town="Town04">
    <waypoint x="38.135" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="18.012" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="25" town="Town04">
    <waypoint x="470.383" y="242.921" z="0.000" pitch="0.000" roll="0.000" yaw="-54.660"/>
    <waypoint x="496.197" y="199.014" z="0.000" pitch="0.000" roll="0.000" yaw="-64.808"/>
  </route>
  <route id="26" town="Town04">
    <waypoint x="161.281" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="162.572" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="27" town="Town04">
    <waypoint x="165.096" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="115.096" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="28" town="Town04">
    <waypoint x="98.250" y="48.740" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="94.750" y="-7.729" z="0.000" pitch="0.000" roll="0.000" yaw="-92.679"/>
  </route>
  <route id="29" town="Town04">
    <waypoint x="-1.750" y="32.847" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="17.653" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="30" town="Town04">
    <waypoint x="16.518" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="66.518" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="31" town="Town04">
    <waypoint x="76.676" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="26.676" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="32" town="Town04">
    <waypoint x="84.509" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="34.509" y="181.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="33" town="Town04">
    <waypoint x="60.121" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="98.250" y="73.151" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="34" town="Town04">
    <waypoint x="105.250" y="394.553" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="141.794" y="409.658" z="0.000" pitch="0.000" roll="0.000" yaw="-4.292"/>
  </route>
  <route id="35" town="Town04">
    <waypoint x="394.503" y="341.187" z="0.000" pitch="0.000" roll="0.000" yaw="145.426"/>
    <waypoint x="351.074" y="367.870" z="0.000" pitch="0.000" roll="0.000" yaw="151.497"/>
  </route>
  <route id="36" town="Town04">
    <waypoint x="-316.353" y="41.211" z="0.000" pitch="0.000" roll="0.000" yaw="101.205"/>
    <waypoint x="-311.742" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="37" town="Town04">
    <waypoint x="408.985" y="-128.262" z="0.000" pitch="0.000" roll="0.000" yaw="-140.970"/>
    <waypoint x="367.602" y="-158.010" z="0.000" pitch="0.000" roll="0.000" yaw="-147.860"/>
  </route>
  <route id="38" town="Town04">
    <waypoint x="127.026" y="428.100" z="0.000" pitch="0.000" roll="0.000" yaw="177.194"/>
    <waypoint x="98.250" y="396.331" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="39" town="Town04">
    <waypoint x="414.085" y="303.961" z="0.000" pitch="0.000" roll="0.000" yaw="-40.501"/>
    <waypoint x="450.388" y="268.206" z="0.000" pitch="0.000" roll="0.000" yaw="-48.801"/>
  </route>
  <route id="40" town="Town04">
    <waypoint x="70.453" y="-230.450" z="0.000" pitch="0.000" roll="0.000" yaw="176.829"/>
    <waypoint x="19.729" y="-225.347" z="0.000" pitch="0.000" roll="0.000" yaw="171.458"/>
  </route>
  <route id="41" town="Town04">
    <waypoint x="175.932" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="198.250" y="147.921" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="42" town="Town04">
    <waypoint x="1.750" y="157.385" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="33.532" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="43" town="Town04">
    <waypoint x="-260.920" y="-75.538" z="0.000" pitch="0.000" roll="0.000" yaw="128.377"/>
    <waypoint x="-289.051" y="-33.073" z="0.000" pitch="0.000" roll="0.000" yaw="118.499"/>
  </route>
  <route id="44" town="Town04">
    <waypoint x="101.750" y="11.568" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="101.750" y="61.568" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="45" town="Town04">
    <waypoint x="198.250" y="154.781" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="104.781" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="46" town="Town04">
    <waypoint x="69.269" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="119.269" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="47" town="Town04">
    <waypoint x="101.750" y="154.803" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="131.712" y="178.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="48" town="Town04">
    <waypoint x="517.640" y="131.873" z="0.000" pitch="0.000" roll="0.000" yaw="-80.009"/>
    <waypoint x="520.953" y="78.078" z="0.000" pitch="0.000" roll="0.000" yaw="-92.792"/>
  </route>
  <route id="49" town="Town04">
    <waypoint x="-1.750" y="154.761" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="104.761" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="50" town="Town04">
    <waypoint x="471.948" y="240.707" z="0.000" pitch="0.000" roll="0.000" yaw="-55.484"/>
    <waypoint x="497.351" y="196.560" z="0.000" pitch="0.000" roll="0.000" yaw="-65.156"/>
  </route>
  <route id="51" town="Town04">
    <waypoint x="294.688" y="393.611" z="0.000" pitch="0.000" roll="0.000" yaw="158.912"/>
    <waypoint x="246.215" y="409.400" z="0.000" pitch="0.000" roll="0.000" yaw="164.677"/>
  </route>
  <route id="52" town="Town04">
    <waypoint x="121.949" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="171.949" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="53" town="Town04">
    <waypoint x="45.136" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="11.011" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="54" town="Town04">
    <waypoint x="63.630" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="113.630" y="88.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="55" town="Town04">
    <waypoint x="360.842" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="410.842" y="84.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="56" town="Town04">
    <waypoint x="536.680" y="57.123" z="0.000" pitch="0.000" roll="0.000" yaw="82.629"/>
    <waypoint x="511.325" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="57" town="Town04">
    <waypoint x="-181.677" y="349.802" z="0.000" pitch="0.000" roll="0.000" yaw="-147.294"/>
    <waypoint x="-222.719" y="319.583" z="0.000" pitch="0.000" roll="0.000" yaw="-140.178"/>
  </route>
  <route id="58" town="Town04">
    <waypoint x="-1.750" y="51.573" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="6.573" z="0.000" pitch="0.000" roll="0.000" yaw="-88.282"/>
  </route>
  <route id="59" town="Town04">
    <waypoint x="198.250" y="135.375" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="198.250" y="81.375" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="60" town="Town04">
    <waypoint x="-1.750" y="76.711" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="26.711" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="61" town="Town04">
    <waypoint x="-1.750" y="23.749" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="26.751" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="62" town="Town04">
    <waypoint x="201.750" y="42.268" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="192.466" y="91.750" z="0.000" pitch="0.000" roll="0.000" yaw="175.662"/>
  </route>
  <route id="63" town="Town04">
    <waypoint x="130.679" y="427.921" z="0.000" pitch="0.000" roll="0.000" yaw="177.194"/>
    <waypoint x="98.250" y="399.595" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
</routes>
