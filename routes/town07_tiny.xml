<?xml version="1.0" encoding="UTF-8"?>
<routes>
  <route id="0" town="Town07">
    <waypoint x="-174.471" y="55.101" z="0.000" pitch="0.000" roll="0.000" yaw="-26.208"/>
    <waypoint x="-127.861" y="34.433" z="0.000" pitch="0.000" roll="0.000" yaw="-21.823"/>
  </route>
  <route id="1" town="Town07">
    <waypoint x="146.899" y="-246.009" z="0.000" pitch="0.000" roll="0.000" yaw="-137.518"/>
    <waypoint x="104.603" y="-273.285" z="0.000" pitch="0.000" roll="0.000" yaw="-163.816"/>
  </route>
  <route id="2" town="Town07">
    <waypoint x="-61.095" y="280.511" z="0.000" pitch="0.000" roll="0.000" yaw="49.890"/>
    <waypoint x="-33.179" y="286.194" z="0.000" pitch="0.000" roll="0.000" yaw="-71.505"/>
  </route>
  <route id="3" town="Town07">
    <waypoint x="-298.146" y="102.899" z="0.000" pitch="0.000" roll="0.000" yaw="72.537"/>
    <waypoint x="-265.642" y="136.706" z="0.000" pitch="0.000" roll="0.000" yaw="20.248"/>
  </route>
  <route id="4" town="Town07">
    <waypoint x="298.946" y="33.988" z="0.000" pitch="0.000" roll="0.000" yaw="-158.430"/>
    <waypoint x="253.920" y="31.626" z="0.000" pitch="0.000" roll="0.000" yaw="122.813"/>
  </route>
  <route id="5" town="Town07">
    <waypoint x="392.634" y="243.296" z="0.000" pitch="0.000" roll="0.000" yaw="154.811"/>
    <waypoint x="344.839" y="260.923" z="0.000" pitch="0.000" roll="0.000" yaw="164.369"/>
  </route>
  <route id="6" town="Town07">
    <waypoint x="-16.331" y="226.865" z="0.000" pitch="0.000" roll="0.000" yaw="-76.799"/>
    <waypoint x="-6.477" y="176.838" z="0.000" pitch="0.000" roll="0.000" yaw="-80.896"/>
  </route>
  <route id="7" town="Town07">
    <waypoint x="16.951" y="-57.751" z="0.000" pitch="0.000" roll="0.000" yaw="-70.494"/>
    <waypoint x="34.978" y="-105.453" z="0.000" pitch="0.000" roll="0.000" yaw="-67.971"/>
  </route>
  <route id="8" town="Town07">
    <waypoint x="-40.279" y="6.748" z="0.000" pitch="0.000" roll="0.000" yaw="-13.451"/>
    <waypoint x="-13.183" y="-14.842" z="0.000" pitch="0.000" roll="0.000" yaw="-127.925"/>
  </route>
  <route id="9" town="Town07">
    <waypoint x="451.119" y="153.783" z="0.000" pitch="0.000" roll="0.000" yaw="57.022"/>
    <waypoint x="464.469" y="196.906" z="0.000" pitch="0.000" roll="0.000" yaw="138.868"/>
  </route>
  <route id="10" town="Town07">
    <waypoint x="-87.968" y="-98.092" z="0.000" pitch="0.000" roll="0.000" yaw="-136.042"/>
    <waypoint x="-125.662" y="-132.432" z="0.000" pitch="0.000" roll="0.000" yaw="-139.584"/>
  </route>
  <route id="11" town="Town07">
    <waypoint x="22.375" y="7.109" z="0.000" pitch="0.000" roll="0.000" yaw="-166.980"/>
    <waypoint x="-27.655" y="6.941" z="0.000" pitch="0.000" roll="0.000" yaw="167.793"/>
  </route>
  <route id="12" town="Town07">
    <waypoint x="252.580" y="-57.412" z="0.000" pitch="0.000" roll="0.000" yaw="-100.747"/>
    <waypoint x="239.289" y="-106.601" z="0.000" pitch="0.000" roll="0.000" yaw="-109.222"/>
  </route>
  <route id="13" town="Town07">
    <waypoint x="-248.768" y="146.549" z="0.000" pitch="0.000" roll="0.000" yaw="-157.669"/>
    <waypoint x="-282.762" y="122.441" z="0.000" pitch="0.000" roll="0.000" yaw="-38.419"/>
  </route>
  <route id="14" town="Town07">
    <waypoint x="-58.308" y="-283.545" z="0.000" pitch="0.000" roll="0.000" yaw="170.519"/>
    <waypoint x="-107.954" y="-272.047" z="0.000" pitch="0.000" roll="0.000" yaw="163.092"/>
  </route>
  <route id="15" town="Town07">
    <waypoint x="14.039" y="-39.963" z="0.000" pitch="0.000" roll="0.000" yaw="108.471"/>
    <waypoint x="-9.154" y="-9.624" z="0.000" pitch="0.000" roll="0.000" yaw="-127.481"/>
  </route>
  <route id="16" town="Town07">
    <waypoint x="-119.267" y="-130.882" z="0.000" pitch="0.000" roll="0.000" yaw="41.016"/>
    <waypoint x="-81.816" y="-96.276" z="0.000" pitch="0.000" roll="0.000" yaw="44.524"/>
  </route>
  <route id="17" town="Town07">
    <waypoint x="204.799" y="25.267" z="0.000" pitch="0.000" roll="0.000" yaw="178.589"/>
    <waypoint x="153.811" y="24.933" z="0.000" pitch="0.000" roll="0.000" yaw="-177.576"/>
  </route>
  <route id="18" town="Town07">
    <waypoint x="-313.184" y="47.425" z="0.000" pitch="0.000" roll="0.000" yaw="-96.731"/>
    <waypoint x="-315.470" y="-3.472" z="0.000" pitch="0.000" roll="0.000" yaw="-88.090"/>
  </route>
  <route id="19" town="Town07">
    <waypoint x="63.420" y="12.317" z="0.000" pitch="0.000" roll="0.000" yaw="9.883"/>
    <waypoint x="113.952" y="19.129" z="0.000" pitch="0.000" roll="0.000" yaw="5.678"/>
  </route>
  <route id="20" town="Town07">
    <waypoint x="95.952" y="-278.799" z="0.000" pitch="0.000" roll="0.000" yaw="14.885"/>
    <waypoint x="140.520" y="-255.644" z="0.000" pitch="0.000" roll="0.000" yaw="40.502"/>
  </route>
  <route id="21" town="Town07">
    <waypoint x="157.389" y="-240.240" z="0.000" pitch="0.000" roll="0.000" yaw="44.273"/>
    <waypoint x="191.157" y="-202.083" z="0.000" pitch="0.000" roll="0.000" yaw="52.515"/>
  </route>
  <route id="22" town="Town07">
    <waypoint x="250.206" y="-68.796" z="0.000" pitch="0.000" roll="0.000" yaw="-103.119"/>
    <waypoint x="235.233" y="-117.499" z="0.000" pitch="0.000" roll="0.000" yaw="-111.502"/>
  </route>
  <route id="23" town="Town07">
    <waypoint x="141.510" y="24.316" z="0.000" pitch="0.000" roll="0.000" yaw="-176.607"/>
    <waypoint x="90.750" y="19.488" z="0.000" pitch="0.000" roll="0.000" yaw="-172.608"/>
  </route>
  <route id="24" town="Town07">
    <waypoint x="95.952" y="-278.799" z="0.000" pitch="0.000" roll="0.000" yaw="14.885"/>
    <waypoint x="140.520" y="-255.644" z="0.000" pitch="0.000" roll="0.000" yaw="40.502"/>
  </route>
  <route id="25" town="Town07">
    <waypoint x="-143.572" y="-262.408" z="0.000" pitch="0.000" roll="0.000" yaw="-22.479"/>
    <waypoint x="-95.310" y="-278.767" z="0.000" pitch="0.000" roll="0.000" yaw="-14.674"/>
  </route>
  <route id="26" town="Town07">
    <waypoint x="42.865" y="-124.453" z="0.000" pitch="0.000" roll="0.000" yaw="-66.801"/>
    <waypoint x="63.952" y="-170.884" z="0.000" pitch="0.000" roll="0.000" yaw="-64.199"/>
  </route>
  <route id="27" town="Town07">
    <waypoint x="-253.093" y="144.779" z="0.000" pitch="0.000" roll="0.000" yaw="-158.262"/>
    <waypoint x="-279.844" y="120.210" z="0.000" pitch="0.000" roll="0.000" yaw="-37.395"/>
  </route>
  <route id="28" town="Town07">
    <waypoint x="327.874" y="43.652" z="0.000" pitch="0.000" roll="0.000" yaw="27.168"/>
    <waypoint x="371.356" y="70.199" z="0.000" pitch="0.000" roll="0.000" yaw="36.247"/>
  </route>
  <route id="29" town="Town07">
    <waypoint x="4.169" y="35.466" z="0.000" pitch="0.000" roll="0.000" yaw="87.263"/>
    <waypoint x="4.789" y="86.451" z="0.000" pitch="0.000" roll="0.000" yaw="91.601"/>
  </route>
  <route id="30" town="Town07">
    <waypoint x="153.627" y="24.925" z="0.000" pitch="0.000" roll="0.000" yaw="-177.506"/>
    <waypoint x="102.792" y="20.962" z="0.000" pitch="0.000" roll="0.000" yaw="-173.409"/>
  </route>
  <route id="31" town="Town07">
    <waypoint x="-212.331" y="-197.118" z="0.000" pitch="0.000" roll="0.000" yaw="-146.814"/>
    <waypoint x="-250.053" y="-183.161" z="0.000" pitch="0.000" roll="0.000" yaw="126.529"/>
  </route>
  <route id="32" town="Town07">
    <waypoint x="224.284" y="98.366" z="0.000" pitch="0.000" roll="0.000" yaw="104.836"/>
    <waypoint x="216.197" y="148.622" z="0.000" pitch="0.000" roll="0.000" yaw="92.845"/>
  </route>
  <route id="33" town="Town07">
    <waypoint x="293.172" y="267.643" z="0.000" pitch="0.000" roll="0.000" yaw="-5.642"/>
    <waypoint x="343.238" y="258.245" z="0.000" pitch="0.000" roll="0.000" yaw="-15.291"/>
  </route>
  <route id="34" town="Town07">
    <waypoint x="82.446" y="-282.097" z="0.000" pitch="0.000" roll="0.000" yaw="12.900"/>
    <waypoint x="129.761" y="-264.450" z="0.000" pitch="0.000" roll="0.000" yaw="38.375"/>
  </route>
  <route id="35" town="Town07">
    <waypoint x="-208.011" y="-224.201" z="0.000" pitch="0.000" roll="0.000" yaw="145.959"/>
    <waypoint x="-245.109" y="-189.706" z="0.000" pitch="0.000" roll="0.000" yaw="127.803"/>
  </route>
  <route id="36" town="Town07">
    <waypoint x="261.299" y="-10.254" z="0.000" pitch="0.000" roll="0.000" yaw="87.437"/>
    <waypoint x="238.381" y="23.492" z="0.000" pitch="0.000" roll="0.000" yaw="175.801"/>
  </route>
  <route id="37" town="Town07">
    <waypoint x="428.097" y="127.612" z="0.000" pitch="0.000" roll="0.000" yaw="-129.513"/>
    <waypoint x="392.634" y="91.038" z="0.000" pitch="0.000" roll="0.000" yaw="-138.708"/>
  </route>
  <route id="38" town="Town07">
    <waypoint x="157.196" y="323.195" z="0.000" pitch="0.000" roll="0.000" yaw="159.523"/>
    <waypoint x="107.883" y="335.838" z="0.000" pitch="0.000" roll="0.000" yaw="171.245"/>
  </route>
  <route id="39" town="Town07">
    <waypoint x="-26.954" y="266.533" z="0.000" pitch="0.000" roll="0.000" yaw="-73.487"/>
    <waypoint x="-14.126" y="217.186" z="0.000" pitch="0.000" roll="0.000" yaw="-77.608"/>
  </route>
  <route id="40" town="Town07">
    <waypoint x="145.745" y="-247.057" z="0.000" pitch="0.000" roll="0.000" yaw="-138.261"/>
    <waypoint x="109.879" y="-250.333" z="0.000" pitch="0.000" roll="0.000" yaw="120.494"/>
  </route>
  <route id="41" town="Town07">
    <waypoint x="92.037" y="-279.814" z="0.000" pitch="0.000" roll="0.000" yaw="14.534"/>
    <waypoint x="109.940" y="-250.436" z="0.000" pitch="0.000" roll="0.000" yaw="120.494"/>
  </route>
  <route id="42" town="Town07">
    <waypoint x="10.975" y="-30.621" z="0.000" pitch="0.000" roll="0.000" yaw="108.001"/>
    <waypoint x="-18.372" y="4.981" z="0.000" pitch="0.000" roll="0.000" yaw="168.713"/>
  </route>
  <route id="43" town="Town07">
    <waypoint x="239.784" y="-105.170" z="0.000" pitch="0.000" roll="0.000" yaw="-109.089"/>
    <waypoint x="219.531" y="-151.925" z="0.000" pitch="0.000" roll="0.000" yaw="-117.491"/>
  </route>
  <route id="44" town="Town07">
    <waypoint x="-257.299" y="-178.198" z="0.000" pitch="0.000" roll="0.000" yaw="-55.341"/>
    <waypoint x="-223.959" y="-216.522" z="0.000" pitch="0.000" roll="0.000" yaw="-37.180"/>
  </route>
  <route id="45" town="Town07">
    <waypoint x="300.348" y="34.546" z="0.000" pitch="0.000" roll="0.000" yaw="-158.325"/>
    <waypoint x="249.388" y="22.555" z="0.000" pitch="0.000" roll="0.000" yaw="174.810"/>
  </route>
  <route id="46" town="Town07">
    <waypoint x="-67.567" y="272.961" z="0.000" pitch="0.000" roll="0.000" yaw="48.776"/>
    <waypoint x="-33.237" y="311.670" z="0.000" pitch="0.000" roll="0.000" yaw="28.132"/>
  </route>
  <route id="47" town="Town07">
    <waypoint x="13.724" y="-39.019" z="0.000" pitch="0.000" roll="0.000" yaw="108.471"/>
    <waypoint x="2.462" y="10.220" z="0.000" pitch="0.000" roll="0.000" yaw="85.238"/>
  </route>
  <route id="48" town="Town07">
    <waypoint x="-17.493" y="321.762" z="0.000" pitch="0.000" roll="0.000" yaw="-158.350"/>
    <waypoint x="-56.471" y="290.841" z="0.000" pitch="0.000" roll="0.000" yaw="-128.752"/>
  </route>
  <route id="49" town="Town07">
    <waypoint x="-26.703" y="275.904" z="0.000" pitch="0.000" roll="0.000" yaw="107.422"/>
    <waypoint x="-21.905" y="316.746" z="0.000" pitch="0.000" roll="0.000" yaw="22.886"/>
  </route>
  <route id="50" town="Town07">
    <waypoint x="-78.418" y="265.399" z="0.000" pitch="0.000" roll="0.000" yaw="-132.664"/>
    <waypoint x="-114.934" y="229.831" z="0.000" pitch="0.000" roll="0.000" yaw="-138.536"/>
  </route>
  <route id="51" town="Town07">
    <waypoint x="4.988" y="72.987" z="0.000" pitch="0.000" roll="0.000" yaw="90.228"/>
    <waypoint x="2.839" y="123.930" z="0.000" pitch="0.000" roll="0.000" yaw="94.460"/>
  </route>
  <route id="52" town="Town07">
    <waypoint x="452.001" y="155.146" z="0.000" pitch="0.000" roll="0.000" yaw="57.150"/>
    <waypoint x="463.242" y="197.970" z="0.000" pitch="0.000" roll="0.000" yaw="139.556"/>
  </route>
  <route id="53" town="Town07">
    <waypoint x="261.063" y="-14.349" z="0.000" pitch="0.000" roll="0.000" yaw="86.694"/>
    <waypoint x="252.188" y="34.359" z="0.000" pitch="0.000" roll="0.000" yaw="121.511"/>
  </route>
  <route id="54" town="Town07">
    <waypoint x="246.043" y="-85.156" z="0.000" pitch="0.000" roll="0.000" yaw="-105.709"/>
    <waypoint x="228.704" y="-133.066" z="0.000" pitch="0.000" roll="0.000" yaw="-114.044"/>
  </route>
  <route id="55" town="Town07">
    <waypoint x="-57.703" y="284.583" z="0.000" pitch="0.000" roll="0.000" yaw="50.525"/>
    <waypoint x="-20.216" y="317.440" z="0.000" pitch="0.000" roll="0.000" yaw="21.844"/>
  </route>
  <route id="56" town="Town07">
    <waypoint x="203.463" y="25.300" z="0.000" pitch="0.000" roll="0.000" yaw="178.639"/>
    <waypoint x="152.476" y="24.875" z="0.000" pitch="0.000" roll="0.000" yaw="-177.506"/>
  </route>
  <route id="57" town="Town07">
    <waypoint x="237.480" y="-111.587" z="0.000" pitch="0.000" roll="0.000" yaw="-110.462"/>
    <waypoint x="216.301" y="-157.929" z="0.000" pitch="0.000" roll="0.000" yaw="-119.011"/>
  </route>
  <route id="58" town="Town07">
    <waypoint x="-32.532" y="284.235" z="0.000" pitch="0.000" roll="0.000" yaw="-71.783"/>
    <waypoint x="-18.368" y="235.254" z="0.000" pitch="0.000" roll="0.000" yaw="-76.103"/>
  </route>
  <route id="59" town="Town07">
    <waypoint x="29.363" y="-91.303" z="0.000" pitch="0.000" roll="0.000" yaw="-68.685"/>
    <waypoint x="48.926" y="-138.397" z="0.000" pitch="0.000" roll="0.000" yaw="-66.084"/>
  </route>
  <route id="60" town="Town07">
    <waypoint x="228.170" y="237.545" z="0.000" pitch="0.000" roll="0.000" yaw="71.241"/>
    <waypoint x="229.054" y="281.701" z="0.000" pitch="0.000" roll="0.000" yaw="140.529"/>
  </route>
  <route id="61" town="Town07">
    <waypoint x="-10.693" y="200.699" z="0.000" pitch="0.000" roll="0.000" yaw="-78.780"/>
    <waypoint x="-2.799" y="150.326" z="0.000" pitch="0.000" roll="0.000" yaw="-83.158"/>
  </route>
  <route id="62" town="Town07">
    <waypoint x="-27.750" y="279.215" z="0.000" pitch="0.000" roll="0.000" yaw="107.640"/>
    <waypoint x="-18.687" y="318.053" z="0.000" pitch="0.000" roll="0.000" yaw="21.844"/>
  </route>
  <route id="63" town="Town07">
    <waypoint x="-207.786" y="-224.353" z="0.000" pitch="0.000" roll="0.000" yaw="145.959"/>
    <waypoint x="-202.186" y="-194.046" z="0.000" pitch="0.000" roll="0.000" yaw="33.816"/>
  </route>
</routes>
