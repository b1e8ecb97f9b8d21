<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town01">
    <waypoint x="26.894" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="152.894" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="182.894" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="1" town="Town01">
    <waypoint x="198.771" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="257.771" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="328.250" y="164.082" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="328.250" y="112.082" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="2" town="Town01">
    <waypoint x="169.922" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="111.750" y="136.805" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="69.114" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="189.614" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="3" town="Town01">
    <waypoint x="331.750" y="135.530" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="287.970" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="244.970" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="4" town="Town01">
    <waypoint x="39.654" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="144.654" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="5" town="Town01">
    <waypoint x="64.629" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="108.250" y="162.643" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="150.438" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="192.438" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="6" town="Town01">
    <waypoint x="251.249" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="331.750" y="49.749" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="7" town="Town01">
    <waypoint x="108.250" y="142.570" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="68.843" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="137.885" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="35.032" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="8" town="Town01">
    <waypoint x="29.573" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="164.073" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="56.073" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="9" town="Town01">
    <waypoint x="84.305" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="150.305" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="218.250" y="80.967" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="10" town="Town01">
    <waypoint x="295.904" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="331.750" y="137.985" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="315.515" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="11" town="Town01">
    <waypoint x="92.441" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="154.942" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="12" town="Town01">
    <waypoint x="25.600" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="137.600" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="13" town="Town01">
    <waypoint x="295.108" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="177.108" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="136.108" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="14" town="Town01">
    <waypoint x="111.750" y="154.467" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="68.452" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="17.452" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="15" town="Town01">
    <waypoint x="241.689" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="182.689" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="108.250" y="166.608" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="16" town="Town01">
    <waypoint x="297.552" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="331.750" y="36.052" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="288.868" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="218.250" y="71.787" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="17" town="Town01">
    <waypoint x="331.750" y="118.031" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="288.469" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="252.469" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="18" town="Town01">
    <waypoint x="275.299" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="331.750" y="35.799" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="289.120" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="250.120" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="19" town="Town01">
    <waypoint x="192.335" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="260.335" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="328.250" y="80.937" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="20" town="Town01">
    <waypoint x="1.750" y="160.298" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="39.445" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="146.445" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="21" town="Town01">
    <waypoint x="221.750" y="19.802" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="197.117" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="22" town="Town01">
    <waypoint x="218.250" y="22.858" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="177.130" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="72.130" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="36.017" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="55.017" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="23" town="Town01">
    <waypoint x="328.250" y="124.943" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="289.215" y="101.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="218.250" y="63.134" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="218.250" y="13.134" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="24" town="Town01">
    <waypoint x="152.513" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="68.513" y="201.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="164.013" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="22.068" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="25" town="Town01">
    <waypoint x="40.536" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="152.536" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="257.536" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="282.536" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="26" town="Town01">
    <waypoint x="-1.750" y="138.151" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="62.151" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="47.349" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="27" town="Town01">
    <waypoint x="108.250" y="162.486" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="150.595" y="98.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="218.250" y="62.678" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="218.250" y="32.678" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="28" town="Town01">
    <waypoint x="328.250" y="53.032" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="289.885" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="221.750" y="36.843" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="221.750" y="49.843" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="29" town="Town01">
    <waypoint x="277.728" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="177.728" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="72.728" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="27.728" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="30" town="Town01">
    <waypoint x="75.314" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="152.314" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="189.314" y="198.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="31" town="Town01">
    <waypoint x="328.250" y="133.662" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="328.250" y="62.662" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="290.515" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="235.515" y="1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
</routes>
