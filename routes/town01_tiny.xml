<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town01">
    <waypoint x="-1.750" y="184.020" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="134.020" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="-1.750" y="181.436" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="131.436" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="1.750" y="17.139" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="67.139" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="218.250" y="65.587" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="218.250" y="15.587" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="328.250" y="25.041" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="298.893" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="130.224" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="80.224" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="218.250" y="55.809" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="218.250" y="7.809" z="0.000" pitch="0.000" roll="0.000" yaw="-87.187"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="240.323" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="290.323" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="108.250" y="187.581" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="108.250" y="137.581" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="328.250" y="52.646" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="323.499" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-177.943"/>
  </route>
  <route id="10" town="Town01">
    <waypoint x="75.394" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="125.394" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="11" town="Town01">
    <waypoint x="137.453" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="187.453" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="12" town="Town01">
    <waypoint x="221.750" y="43.197" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="221.750" y="92.197" z="0.000" pitch="0.000" roll="0.000" yaw="87.170"/>
  </route>
  <route id="13" town="Town01">
    <waypoint x="285.472" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="235.472" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="14" town="Town01">
    <waypoint x="69.996" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="19.996" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town01">
    <waypoint x="-1.750" y="163.617" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="113.617" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="16" town="Town01">
    <waypoint x="177.603" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="127.603" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="17" town="Town01">
    <waypoint x="60.354" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="10.354" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="18" town="Town01">
    <waypoint x="-1.750" y="170.694" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="120.694" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="19" town="Town01">
    <waypoint x="218.250" y="79.151" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="218.250" y="29.151" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="20" town="Town01">
    <waypoint x="1.750" y="34.356" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="84.356" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="21" town="Town01">
    <waypoint x="41.425" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="91.425" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="22" town="Town01">
    <waypoint x="307.644" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="257.644" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="23" town="Town01">
    <waypoint x="174.738" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="124.738" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="24" town="Town01">
    <waypoint x="328.250" y="41.039" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="314.892" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="25" town="Town01">
    <waypoint x="328.250" y="172.791" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="328.250" y="122.791" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="26" town="Town01">
    <waypoint x="133.918" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="108.250" y="172.837" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="27" town="Town01">
    <waypoint x="174.937" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="124.937" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="28" town="Town01">
    <waypoint x="218.250" y="73.088" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="218.250" y="23.088" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="29" town="Town01">
    <waypoint x="256.297" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="306.297" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="30" town="Town01">
    <waypoint x="331.750" y="167.036" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="312.464" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="31" town="Town01">
    <waypoint x="92.874" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="143.874" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="32" town="Town01">
    <waypoint x="260.213" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="210.213" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="33" town="Town01">
    <waypoint x="-1.750" y="61.661" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="11.661" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="34" town="Town01">
    <waypoint x="15.229" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="65.229" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="35" town="Town01">
    <waypoint x="259.996" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="209.996" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="36" town="Town01">
    <waypoint x="111.750" y="175.791" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="142.519" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="37" town="Town01">
    <waypoint x="180.547" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="218.250" y="82.725" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="38" town="Town01">
    <waypoint x="286.254" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="328.250" y="87.019" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="39" town="Town01">
    <waypoint x="331.750" y="45.744" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="331.750" y="91.744" z="0.000" pitch="0.000" roll="0.000" yaw="90.992"/>
  </route>
  <route id="40" town="Town01">
    <waypoint x="331.750" y="155.302" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="323.199" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="179.201"/>
  </route>
  <route id="41" town="Town01">
    <waypoint x="31.513" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="24.634" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="42" town="Town01">
    <waypoint x="218.250" y="83.630" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="218.250" y="33.630" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="43" town="Town01">
    <waypoint x="245.173" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="195.173" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="44" town="Town01">
    <waypoint x="195.013" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="245.013" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="45" town="Town01">
    <waypoint x="185.308" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="135.308" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="46" town="Town01">
    <waypoint x="328.250" y="37.446" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="311.299" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="47" town="Town01">
    <waypoint x="47.082" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="97.082" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="48" town="Town01">
    <waypoint x="284.359" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="331.750" y="108.440" z="0.000" pitch="0.000" roll="0.000" yaw="89.755"/>
  </route>
  <route id="49" town="Town01">
    <waypoint x="29.983" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="26.164" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="50" town="Town01">
    <waypoint x="1.750" y="48.208" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="7.935" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="2.294"/>
  </route>
  <route id="51" town="Town01">
    <waypoint x="32.968" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="23.179" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="52" town="Town01">
    <waypoint x="248.768" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="298.768" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="53" town="Town01">
    <waypoint x="108.250" y="151.088" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="102.360" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-176.503"/>
  </route>
  <route id="54" town="Town01">
    <waypoint x="328.250" y="78.563" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="328.250" y="28.563" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="55" town="Town01">
    <waypoint x="328.250" y="179.892" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="328.250" y="129.892" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="56" town="Town01">
    <waypoint x="127.987" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="77.987" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="57" town="Town01">
    <waypoint x="260.593" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="310.593" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="58" town="Town01">
    <waypoint x="191.468" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="241.468" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="59" town="Town01">
    <waypoint x="21.680" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="34.468" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="60" town="Town01">
    <waypoint x="24.912" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="73.831" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="61" town="Town01">
    <waypoint x="65.314" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="15.314" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="62" town="Town01">
    <waypoint x="25.082" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="75.082" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="63" town="Town01">
    <waypoint x="263.960" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="218.250" y="91.879" z="0.000" pitch="0.000" roll="0.000" yaw="-91.543"/>
  </route>
</routes>
