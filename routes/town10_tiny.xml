<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town10">
    <waypoint x="73.250" y="89.985" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="73.250" y="39.985" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="1" town="Town10">
    <waypoint x="124.945" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="83.424" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-179.579"/>
  </route>
  <route id="2" town="Town10">
    <waypoint x="73.250" y="174.311" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="83.361" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="-0.772"/>
  </route>
  <route id="3" town="Town10">
    <waypoint x="21.013" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="67.013" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="4" town="Town10">
    <waypoint x="-1.750" y="171.981" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="9.691" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="5" town="Town10">
    <waypoint x="26.954" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="40.888" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="6" town="Town10">
    <waypoint x="284.557" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="234.035" y="131.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="7" town="Town10">
    <waypoint x="104.840" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="151.750" y="76.033" z="0.000" pitch="0.000" roll="0.000" yaw="87.131"/>
  </route>
  <route id="8" town="Town10">
    <waypoint x="301.750" y="103.437" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="274.891" y="131.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="9" town="Town10">
    <waypoint x="223.250" y="108.627" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="223.250" y="53.627" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="10" town="Town10">
    <waypoint x="287.500" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="236.979" y="131.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="11" town="Town10">
    <waypoint x="73.250" y="101.373" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="73.250" y="51.373" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="12" town="Town10">
    <waypoint x="183.290" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="233.290" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="13" town="Town10">
    <waypoint x="148.250" y="36.267" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="165.405" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="14" town="Town10">
    <waypoint x="57.251" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="23.177" y="-19.361" z="0.000" pitch="0.000" roll="0.000" yaw="-36.581"/>
  </route>
  <route id="15" town="Town10">
    <waypoint x="226.750" y="21.829" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="216.499" y="66.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="16" town="Town10">
    <waypoint x="1.750" y="100.901" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="31.128" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="17" town="Town10">
    <waypoint x="248.674" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="298.250" y="183.099" z="0.000" pitch="0.000" roll="0.000" yaw="-89.600"/>
  </route>
  <route id="18" town="Town10">
    <waypoint x="223.250" y="40.413" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="236.259" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="19" town="Town10">
    <waypoint x="76.750" y="101.696" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="106.923" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="20" town="Town10">
    <waypoint x="258.792" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="298.250" y="110.980" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="21" town="Town10">
    <waypoint x="89.546" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="140.068" y="63.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="22" town="Town10">
    <waypoint x="223.250" y="115.310" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="233.362" y="63.250" z="0.000" pitch="0.000" roll="0.000" yaw="-0.768"/>
  </route>
  <route id="23" town="Town10">
    <waypoint x="301.750" y="30.737" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="301.750" y="81.737" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="24" town="Town10">
    <waypoint x="43.628" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="93.628" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="25" town="Town10">
    <waypoint x="125.682" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="83.160" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="-178.108"/>
  </route>
  <route id="26" town="Town10">
    <waypoint x="133.705" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="83.705" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="27" town="Town10">
    <waypoint x="89.475" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="139.475" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="28" town="Town10">
    <waypoint x="76.750" y="40.860" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="47.468" y="66.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="29" town="Town10">
    <waypoint x="46.760" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="118.567" z="0.000" pitch="0.000" roll="0.000" yaw="-91.657"/>
  </route>
  <route id="30" town="Town10">
    <waypoint x="226.750" y="164.476" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="254.704" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="31" town="Town10">
    <waypoint x="39.392" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="53.199" z="0.000" pitch="0.000" roll="0.000" yaw="-90.583"/>
  </route>
  <route id="32" town="Town10">
    <waypoint x="272.375" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="217.375" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="33" town="Town10">
    <waypoint x="252.908" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="226.750" y="32.320" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="34" town="Town10">
    <waypoint x="223.250" y="47.283" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="233.389" y="-1.750" z="0.000" pitch="0.000" roll="0.000" yaw="-0.616"/>
  </route>
  <route id="35" town="Town10">
    <waypoint x="223.250" y="179.109" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="232.563" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="-5.235"/>
  </route>
  <route id="36" town="Town10">
    <waypoint x="103.188" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="53.188" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="37" town="Town10">
    <waypoint x="301.750" y="24.321" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="289.008" y="66.750" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
  </route>
  <route id="38" town="Town10">
    <waypoint x="246.163" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="292.163" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="-2.693"/>
  </route>
  <route id="39" town="Town10">
    <waypoint x="301.750" y="28.387" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="301.750" y="79.387" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="40" town="Town10">
    <waypoint x="38.764" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="-1.750" y="183.135" z="0.000" pitch="0.000" roll="0.000" yaw="-90.314"/>
  </route>
  <route id="41" town="Town10">
    <waypoint x="301.750" y="22.816" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="301.750" y="76.816" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="42" town="Town10">
    <waypoint x="270.405" y="124.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="301.750" y="151.538" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="43" town="Town10">
    <waypoint x="73.250" y="163.057" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="93.614" y="128.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="44" town="Town10">
    <waypoint x="151.750" y="149.847" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="142.482" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="174.516"/>
  </route>
  <route id="45" town="Town10">
    <waypoint x="76.750" y="150.623" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="66.705" y="196.750" z="0.000" pitch="0.000" roll="0.000" yaw="178.861"/>
  </route>
  <route id="46" town="Town10">
    <waypoint x="167.718" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="216.718" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="47" town="Town10">
    <waypoint x="18.061" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="1.750" y="156.166" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="172.166" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="48" town="Town10">
    <waypoint x="1.750" y="144.631" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="9.859" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="49" town="Town10">
    <waypoint x="301.750" y="153.911" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="292.460" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="173.218"/>
  </route>
  <route id="50" town="Town10">
    <waypoint x="48.693" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="7.693" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-174.302"/>
  </route>
  <route id="51" town="Town10">
    <waypoint x="197.314" y="135.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="148.250" y="118.121" z="0.000" pitch="0.000" roll="0.000" yaw="-90.358"/>
  </route>
  <route id="52" town="Town10">
    <waypoint x="244.307" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="292.307" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="-3.280"/>
  </route>
  <route id="53" town="Town10">
    <waypoint x="118.689" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="73.250" y="53.496" z="0.000" pitch="0.000" roll="0.000" yaw="-91.451"/>
  </route>
  <route id="54" town="Town10">
    <waypoint x="1.750" y="159.919" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="25.147" y="189.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="55" town="Town10">
    <waypoint x="177.022" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="148.250" y="170.954" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="56" town="Town10">
    <waypoint x="54.115" y="5.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="23.274" y="-19.424" z="0.000" pitch="0.000" roll="0.000" yaw="-35.473"/>
  </route>
  <route id="57" town="Town10">
    <waypoint x="174.632" y="70.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="151.750" y="100.596" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="58" town="Town10">
    <waypoint x="103.926" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
    <waypoint x="157.926" y="-5.250" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="59" town="Town10">
    <waypoint x="151.750" y="25.898" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="171.125" y="59.750" z="0.000" pitch="0.000" roll="0.000" yaw="0.000"/>
  </route>
  <route id="60" town="Town10">
    <waypoint x="298.250" y="103.740" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="298.250" y="53.740" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
  <route id="61" town="Town10">
    <waypoint x="267.394" y="200.250" z="0.000" pitch="0.000" roll="0.000" yaw="-180.000"/>
    <waypoint x="223.250" y="183.201" z="0.000" pitch="0.000" roll="0.000" yaw="-90.596"/>
  </route>
  <route id="62" town="Town10">
    <waypoint x="1.750" y="87.660" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
    <waypoint x="1.750" y="141.660" z="0.000" pitch="0.000" roll="0.000" yaw="90.000"/>
  </route>
  <route id="63" town="Town10">
    <waypoint x="-1.750" y="96.808" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
    <waypoint x="-1.750" y="46.808" z="0.000" pitch="0.000" roll="0.000" yaw="-90.000"/>
  </route>
</routes>
