<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="4.80" end="11.70" ego="car_NE.0" foe="walk_SW.0" equipped="1">
        <minTTC time="5.80" position="8.00,-15.84" value="2.58" speed="6.30" />
        <maxDRAC time="5.80" position="8.00,-15.84" value="1.22" speed="6.30" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.60" position="8.00,-10.56" value="8.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.30" end="11.20" ego="car_SW.0" foe="walk_NE.1" equipped="0">
        <minTTC time="7.50" position="-8.55,7.67" value="1.05" speed="8.06" />
        <maxDRAC time="7.50" position="-8.55,7.67" value="3.84" speed="8.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="8.94" position="-8.64,6.14" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="6.10" end="11.00" ego="car_SW.0" foe="walk_NW.0" equipped="0">
        <minTTC time="7.00" position="-8.00,17.94" value="2.57" speed="7.13" />
        <maxDRAC time="7.00" position="-8.00,17.94" value="1.39" speed="7.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.00" position="-8.00,15.16" value="12.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.10" end="26.60" ego="car_NW.0" foe="walk_NS.2" equipped="0">
        <minTTC time="21.70" position="-7.93,11.17" value="2.54" speed="1.12" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="25.60" position="-9.28,5.99" value="2.00" />
        <minDistance time="22.30" position="-7.42,10.33" value="1.74" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.10" end="27.00" ego="car_NW.0" foe="walk_NW.2" equipped="0">
        <minTTC time="19.70" position="-7.37,11.64" value="2.11" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="21.30" position="-7.00,9.42" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.10" end="26.30" ego="car_NW.0" foe="walk_WN.2" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="22.50" position="-8.00,6.29" value="1.20" />
        <minDistance time="22.30" position="-7.71,7.36" value="0.49" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="62.10" ego="car_EN.0" foe="walk_NE.3" equipped="0">
        <minTTC time="56.00" position="8.56,7.40" value="1.29" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="58.70" position="6.25,8.64" value="4.60" />
        <minDistance time="56.50" position="9.16,7.06" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="75.00" ego="car_EW.0" foe="walk_NE.3" equipped="0">
        <minTTC time="56.50" position="9.16,7.06" value="2.88" speed="0.00" />
        <maxDRAC time="52.50" position="4.02,8.62" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.59" position="13.63,7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="15.10" end="26.30" ego="car_NW.0" foe="walk_NE.3" equipped="0">
        <minTTC time="21.70" position="-6.75,10.52" value="1.05" speed="1.12" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="21.80" position="-6.37,10.38" value="0.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.70" end="62.00" ego="car_EN.0" foe="walk_NE.2" equipped="0">
        <minTTC time="56.20" position="7.94,6.57" value="0.00" speed="0.00" />
        <maxDRAC time="46.90" position="-3.76,7.36" value="0.54" speed="2.86" />
        <PET time="56.20" position="7.94,6.57" value="0.00" />
        <minDistance time="56.50" position="8.22,6.25" value="-0.23" />
        <contact time="56.19" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="29.70" end="62.20" ego="car_EN.0" foe="walk_EW.1" equipped="0">
        <minTTC time="51.80" position="10.49,7.39" value="1.75" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="58.70" position="4.34,8.00" value="2.30" />
        <minDistance time="52.60" position="9.38,7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="33.00" end="63.00" ego="car_EN.0" foe="walk_EN.6" equipped="0">
        <minTTC time="55.10" position="10.40,7.39" value="1.72" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="55.20" position="10.27,7.08" value="1.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="62.20" ego="car_EN.0" foe="walk_NE.7" equipped="0">
        <minTTC time="55.30" position="6.72,6.76" value="0.00" speed="0.00" />
        <maxDRAC time="47.10" position="-3.48,8.00" value="0.31" speed="1.96" />
        <PET time="55.30" position="6.72,6.76" value="0.00" />
        <minDistance time="58.20" position="6.72,6.40" value="-0.99" />
        <contact time="55.28" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="84.20" ego="car_WS.0" foe="walk_WN.7" equipped="0">
        <minTTC time="60.50" position="-10.88,-6.74" value="1.16" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.90" position="-10.32,-6.39" value="0.50" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="36.60" end="86.80" ego="car_WS.0" foe="walk_WS.7" equipped="0">
        <minTTC time="62.60" position="-11.78,-7.74" value="2.57" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.40" position="-9.47,-7.61" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.80" end="84.00" ego="car_WS.0" foe="walk_WE.1" equipped="0">
        <minTTC time="64.70" position="-11.71,-7.39" value="2.15" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="66.40" position="-9.16,-7.06" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="66.80" ego="car_ES.0" foe="walk_SW.2" equipped="0">
        <minTTC time="58.90" position="0.58,-8.00" value="1.43" speed="2.17" />
        <maxDRAC time="59.00" position="0.44,-8.00" value="0.53" speed="1.72" />
        <PET time="63.30" position="-2.20,-8.00" value="2.40" />
        <minDistance time="59.49" position="-0.23,-8.00" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="87.20" ego="car_WS.0" foe="walk_WS.8" equipped="0">
        <minTTC time="58.00" position="-12.32,-7.37" value="2.33" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.10" position="-9.40,-7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="41.10" end="80.40" ego="car_WS.0" foe="walk_SW.5" equipped="0">
        <minTTC time="60.80" position="-8.17,-6.49" value="0.00" speed="0.00" />
        <maxDRAC time="48.80" position="7.41,-9.06" value="0.93" speed="5.42" />
        <PET time="60.80" position="-8.17,-6.49" value="0.00" />
        <minDistance time="60.90" position="-8.29,-6.44" value="-0.03" />
        <contact time="60.78" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="41.70" end="86.30" ego="car_WS.0" foe="walk_WS.1" equipped="0">
        <minTTC time="69.40" position="-9.68,-7.01" value="1.05" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.60" position="-9.40,-7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.00" end="85.70" ego="car_EW.0" foe="walk_EW.2" equipped="0">
        <minTTC time="69.70" position="9.67,7.01" value="2.37" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.90" position="9.40,7.00" value="1.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.80" end="98.70" ego="car_SE.1" foe="walk_SN.5" equipped="0">
        <minTTC time="94.60" position="8.00,-1.72" value="1.25" speed="4.96" />
        <maxDRAC time="94.60" position="8.00,-1.72" value="1.99" speed="4.96" />
        <PET time="95.10" position="8.00,-4.36" value="2.40" />
        <minDistance time="44.50" position="8.00,-47.74" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.90" end="98.70" ego="car_SE.1" foe="walk_SN.7" equipped="0">
        <minTTC time="94.60" position="8.00,-0.86" value="1.47" speed="4.96" />
        <maxDRAC time="94.60" position="8.00,-0.86" value="1.69" speed="4.96" />
        <PET time="95.10" position="8.00,-4.34" value="3.00" />
        <minDistance time="44.60" position="8.00,-46.05" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="70.00" ego="car_NE.1" foe="walk_NE.3" equipped="0">
        <minTTC time="46.50" position="-4.32,8.64" value="1.24" speed="1.80" />
        <maxDRAC time="46.60" position="-4.18,8.64" value="0.47" speed="1.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.64" value="1.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="120.00" ego="car_NE.1" foe="walk_NE.7" equipped="0">
        <minTTC time="46.40" position="-4.46,8.00" value="1.34" speed="2.27" />
        <maxDRAC time="46.50" position="-4.32,8.00" value="0.61" speed="1.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.00" value="2.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="70.00" ego="car_SW.1" foe="walk_SW.0" equipped="0">
        <minTTC time="46.30" position="4.60,-8.00" value="1.44" speed="2.31" />
        <maxDRAC time="46.40" position="4.46,-8.00" value="0.61" speed="1.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,-8.00" value="2.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="70.20" ego="car_SW.1" foe="walk_SW.1" equipped="0">
        <minTTC time="46.40" position="4.46,-8.64" value="1.34" speed="1.79" />
        <maxDRAC time="46.50" position="4.32,-8.64" value="0.47" speed="1.31" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,-8.64" value="1.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="70.70" ego="car_NE.1" foe="walk_NE.2" equipped="0">
        <minTTC time="46.30" position="-4.60,7.36" value="1.44" speed="2.74" />
        <maxDRAC time="46.40" position="-4.46,7.36" value="0.74" speed="2.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,7.36" value="2.96" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="67.70" ego="car_NS.1" foe="walk_NE.3" equipped="0">
        <minTTC time="45.40" position="-5.85,8.64" value="1.41" speed="10.55" />
        <maxDRAC time="45.10" position="-6.26,8.64" value="3.88" speed="11.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="-2.79,8.64" value="2.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="96.20" ego="car_NS.1" foe="walk_NE.7" equipped="0">
        <minTTC time="45.30" position="-5.99,8.00" value="1.51" speed="11.00" />
        <maxDRAC time="45.10" position="-6.26,8.00" value="3.75" speed="11.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="-2.79,8.00" value="3.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="67.60" ego="car_SN.1" foe="walk_SW.0" equipped="0">
        <minTTC time="45.30" position="5.99,-8.00" value="1.51" speed="10.98" />
        <maxDRAC time="45.10" position="6.26,-8.00" value="3.75" speed="11.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="2.79,-8.00" value="3.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="67.90" ego="car_SN.1" foe="walk_SW.1" equipped="0">
        <minTTC time="45.40" position="5.85,-8.64" value="1.41" speed="10.53" />
        <maxDRAC time="45.10" position="6.26,-8.64" value="3.88" speed="11.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="2.79,-8.64" value="2.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="68.30" ego="car_NS.1" foe="walk_NE.2" equipped="0">
        <minTTC time="45.20" position="-6.12,7.36" value="1.60" speed="11.45" />
        <maxDRAC time="45.10" position="-6.26,7.36" value="3.62" speed="11.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="-2.79,7.36" value="4.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="112.20" ego="car_EN.1" foe="walk_ES.7" equipped="1">
        <minTTC time="44.80" position="8.58,6.60" value="2.51" speed="13.05" />
        <maxDRAC time="44.80" position="8.58,6.60" value="2.60" speed="13.05" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.70" position="-8.64,5.43" value="18.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="98.70" ego="car_SE.1" foe="walk_SN.8" equipped="0">
        <minTTC time="94.60" position="8.64,-0.01" value="1.75" speed="4.96" />
        <maxDRAC time="94.60" position="8.64,-0.01" value="1.42" speed="4.96" />
        <PET time="95.20" position="8.64,-4.32" value="3.70" />
        <minDistance time="95.16" position="8.64,0.77" value="4.95" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="119.50" ego="car_SW.1" foe="walk_ES.7" equipped="0">
        <minTTC time="45.50" position="6.05,8.00" value="2.53" speed="9.23" />
        <maxDRAC time="45.50" position="6.05,8.00" value="1.83" speed="9.23" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.30" position="-8.63,0.24" value="6.07" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="62.20" ego="car_EN.0" foe="walk_ES.9" equipped="0">
        <minTTC time="56.40" position="8.42,6.43" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="56.40" position="8.42,6.43" value="0.00" />
        <minDistance time="58.10" position="8.16,6.40" value="-0.23" />
        <contact time="56.40" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="65.50" ego="car_NE.1" foe="walk_NE.1" equipped="0">
        <minTTC time="45.30" position="-5.98,-8.81" value="2.63" speed="10.98" />
        <maxDRAC time="45.40" position="-5.85,-8.86" value="1.89" speed="10.08" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,-9.28" value="19.60" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="113.20" ego="car_NW.1" foe="walk_NS.7" equipped="0">
        <minTTC time="94.50" position="-8.00,0.24" value="2.93" speed="2.42" />
        <maxDRAC time="94.50" position="-8.00,0.24" value="0.41" speed="2.42" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.10" position="-8.00,0.24" value="6.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="65.50" ego="car_SW.1" foe="walk_EW.3" equipped="0">
        <minTTC time="45.40" position="5.85,8.86" value="2.62" speed="10.13" />
        <maxDRAC time="45.40" position="5.85,8.86" value="1.93" speed="10.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,9.28" value="19.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.30" end="66.80" ego="car_ES.0" foe="walk_WN.1" equipped="0">
        <minTTC time="47.90" position="-13.42,-7.75" value="2.93" speed="4.62" />
        <maxDRAC time="47.90" position="-13.42,-7.75" value="0.79" speed="4.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.30" position="2.19,-9.14" value="3.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.30" end="98.60" ego="car_SE.1" foe="walk_SN.2" equipped="0">
        <minTTC time="94.50" position="8.00,-0.15" value="1.80" speed="4.96" />
        <maxDRAC time="94.50" position="8.00,-0.15" value="1.38" speed="4.96" />
        <PET time="95.10" position="8.00,-4.32" value="3.60" />
        <minDistance time="95.06" position="8.00,0.63" value="4.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.60" end="98.80" ego="car_SE.1" foe="walk_WN.0" equipped="0">
        <minTTC time="94.70" position="9.92,0.13" value="1.79" speed="4.96" />
        <maxDRAC time="94.70" position="9.92,0.13" value="1.39" speed="4.96" />
        <PET time="95.50" position="9.92,-4.04" value="3.80" />
        <minDistance time="95.36" position="9.92,1.05" value="5.02" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.70" end="98.70" ego="car_SE.1" foe="walk_WN.8" equipped="0">
        <minTTC time="94.60" position="9.28,-0.01" value="1.81" speed="4.96" />
        <maxDRAC time="94.60" position="9.28,-0.01" value="1.37" speed="4.96" />
        <PET time="95.30" position="9.28,-4.18" value="3.70" />
        <minDistance time="95.26" position="9.28,0.91" value="4.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.70" end="78.90" ego="car_WN.0" foe="walk_EW.4" equipped="1">
        <minTTC time="48.00" position="14.16,8.00" value="2.48" speed="5.88" />
        <maxDRAC time="48.00" position="14.16,8.00" value="1.19" speed="5.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.19" position="0.23,9.28" value="3.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.90" end="82.70" ego="car_WS.0" foe="walk_SW.2" equipped="0">
        <minTTC time="65.20" position="-7.64,-7.18" value="0.66" speed="0.00" />
        <maxDRAC time="49.30" position="8.00,-15.30" value="0.32" speed="3.17" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="66.20" position="-8.85,-6.50" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.00" end="98.80" ego="car_SE.1" foe="walk_WN.1" equipped="0">
        <minTTC time="94.70" position="9.28,-1.52" value="1.31" speed="4.96" />
        <maxDRAC time="94.70" position="9.28,-1.52" value="1.89" speed="4.96" />
        <PET time="95.30" position="9.28,-4.16" value="2.50" />
        <minDistance time="95.27" position="9.28,-0.73" value="3.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.10" end="79.60" ego="car_WN.0" foe="walk_EW.1" equipped="1">
        <minTTC time="56.60" position="4.06,8.00" value="0.99" speed="3.66" />
        <maxDRAC time="56.60" position="4.06,8.00" value="1.85" speed="3.66" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.36" position="0.23,8.00" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.10" end="80.20" ego="car_WE.1" foe="walk_SW.0" equipped="0">
        <minTTC time="58.50" position="-12.12,-6.75" value="1.87" speed="0.00" />
        <maxDRAC time="55.00" position="-7.31,-8.01" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.20" position="-13.09,-6.72" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.10" end="80.30" ego="car_WE.1" foe="walk_SW.1" equipped="0">
        <minTTC time="56.50" position="-9.45,-7.63" value="2.88" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="60.30" position="-14.41,-7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.10" end="76.00" ego="car_WN.0" foe="walk_EN.6" equipped="1">
        <minTTC time="56.40" position="8.98,8.09" value="2.68" speed="3.28" />
        <maxDRAC time="47.90" position="20.41,8.00" value="0.90" speed="5.97" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.90" position="7.64,9.42" value="7.29" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.20" end="98.70" ego="car_SE.1" foe="walk_NE.7" equipped="0">
        <minTTC time="94.50" position="6.72,0.15" value="1.02" speed="4.96" />
        <maxDRAC time="94.50" position="6.72,0.15" value="2.43" speed="4.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.80" position="6.72,-0.31" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.00" end="98.70" ego="car_SE.1" foe="walk_ES.9" equipped="0">
        <minTTC time="94.60" position="7.36,0.88" value="1.08" speed="4.96" />
        <maxDRAC time="94.60" position="7.36,0.88" value="2.29" speed="4.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.02" position="7.36,0.38" value="4.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.20" end="98.70" ego="car_SE.1" foe="walk_SN.3" equipped="0">
        <minTTC time="94.60" position="8.64,-0.86" value="1.53" speed="4.96" />
        <maxDRAC time="94.60" position="8.64,-0.86" value="1.62" speed="4.96" />
        <PET time="95.20" position="8.64,-4.20" value="3.00" />
        <minDistance time="69.80" position="8.00,-21.88" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.50" end="98.80" ego="car_SE.1" foe="walk_WN.7" equipped="0">
        <minTTC time="94.70" position="9.92,-0.72" value="1.58" speed="4.96" />
        <maxDRAC time="94.70" position="9.92,-0.72" value="1.57" speed="4.96" />
        <PET time="95.50" position="9.92,-3.92" value="3.10" />
        <minDistance time="95.36" position="9.92,0.20" value="4.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.60" end="81.90" ego="car_ES.1" foe="walk_WN.7" equipped="0">
        <minTTC time="65.20" position="-4.94,-8.64" value="1.40" speed="3.59" />
        <maxDRAC time="65.20" position="-4.94,-8.64" value="1.28" speed="3.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="68.59" position="-0.23,-8.64" value="2.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.90" end="84.50" ego="car_WS.0" foe="walk_SW.6" equipped="0">
        <minTTC time="80.40" position="-6.70,-7.34" value="0.00" speed="2.44" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="80.40" position="-6.70,-7.34" value="0.00" />
        <minDistance time="80.70" position="-6.99,-7.04" value="-0.36" />
        <contact time="80.36" speed="2.33" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="53.70" end="98.70" ego="car_SE.1" foe="walk_SN.4" equipped="0">
        <minTTC time="94.70" position="8.00,-2.43" value="0.94" speed="4.96" />
        <maxDRAC time="94.70" position="8.00,-2.43" value="2.64" speed="4.96" />
        <PET time="95.10" position="8.00,-4.38" value="1.80" />
        <minDistance time="72.20" position="8.00,-21.94" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54.00" end="94.30" ego="car_EN.1" foe="walk_NE.0" equipped="1">
        <minTTC time="71.90" position="8.81,6.52" value="1.18" speed="0.00" />
        <maxDRAC time="70.40" position="6.96,7.47" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="72.70" position="10.39,6.36" value="0.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="84.10" ego="car_ES.1" foe="walk_WS.7" equipped="0">
        <minTTC time="65.20" position="-8.68,-8.40" value="2.43" speed="3.59" />
        <maxDRAC time="65.20" position="-8.68,-8.40" value="0.74" speed="3.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="81.70" position="-8.00,-30.71" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.20" end="82.10" ego="car_ES.1" foe="walk_SW.6" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="78.30" position="-2.01,-7.36" value="1.90" />
        <minDistance time="75.12" position="-0.23,-7.36" value="1.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.40" end="84.70" ego="car_WS.0" foe="walk_WE.5" equipped="0">
        <minTTC time="81.20" position="-6.40,-8.64" value="0.00" speed="4.52" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="81.20" position="-6.40,-8.64" value="0.00" />
        <minDistance time="81.20" position="-6.40,-8.64" value="-0.01" />
        <contact time="81.18" speed="4.48" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.90" end="82.10" ego="car_WN.0" foe="walk_EW.2" equipped="1">
        <minTTC time="69.70" position="9.67,7.01" value="6.75" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="78.30" position="0.33,8.00" value="1.70" />
        <minDistance time="77.76" position="-1.28,8.00" value="1.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="57.10" end="120.00" ego="car_WE.1" foe="walk_SW.6" equipped="0">
        <minTTC time="80.60" position="-6.90,-7.14" value="1.54" speed="2.13" />
        <maxDRAC time="80.60" position="-6.90,-7.14" value="0.69" speed="2.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="81.30" position="-7.58,-6.45" value="3.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="59.20" end="84.50" ego="car_WS.0" foe="walk_WN.5" equipped="0">
        <minTTC time="79.80" position="-8.16,-6.51" value="0.00" speed="0.88" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="79.80" position="-8.16,-6.51" value="0.00" />
        <minDistance time="80.50" position="-8.16,-6.40" value="-0.23" />
        <contact time="79.79" speed="0.86" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="59.60" end="98.70" ego="car_SE.1" foe="walk_SN.0" equipped="0">
        <minTTC time="94.70" position="8.00,-3.29" value="0.73" speed="4.96" />
        <maxDRAC time="94.70" position="8.00,-3.29" value="3.39" speed="4.96" />
        <PET time="95.10" position="8.00,-4.40" value="1.20" />
        <minDistance time="95.12" position="8.00,-2.70" value="1.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.10" end="98.70" ego="car_SE.1" foe="walk_SN.12" equipped="0">
        <minTTC time="94.70" position="8.64,-1.58" value="1.22" speed="4.96" />
        <maxDRAC time="94.70" position="8.64,-1.58" value="2.03" speed="4.96" />
        <PET time="95.20" position="8.64,-4.22" value="2.40" />
        <minDistance time="76.80" position="8.00,-21.85" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.10" end="98.80" ego="car_SE.1" foe="walk_SW.12" equipped="0">
        <minTTC time="94.90" position="9.28,-3.08" value="0.69" speed="4.96" />
        <maxDRAC time="94.90" position="9.28,-3.08" value="3.57" speed="4.96" />
        <PET time="95.30" position="9.28,-4.19" value="1.20" />
        <minDistance time="95.33" position="9.28,-2.48" value="1.50" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.50" end="98.80" ego="car_SE.1" foe="walk_SW.9" equipped="0">
        <minTTC time="94.70" position="8.64,-2.41" value="1.02" speed="4.96" />
        <maxDRAC time="94.70" position="8.64,-2.41" value="2.43" speed="4.96" />
        <PET time="95.20" position="8.64,-4.21" value="1.80" />
        <minDistance time="79.40" position="8.00,-21.85" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.70" end="82.80" ego="car_WN.0" foe="walk_EN.10" equipped="1">
        <minTTC time="77.80" position="7.35,8.82" value="2.94" speed="2.18" />
        <maxDRAC time="77.70" position="7.45,8.72" value="0.29" speed="1.92" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="78.80" position="7.00,10.40" value="4.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="61.70" end="84.50" ego="car_WS.0" foe="walk_WN.10" equipped="0">
        <minTTC time="79.40" position="-11.87,-7.22" value="2.01" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.50" position="-10.34,-7.00" value="1.39" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="64.70" end="85.60" ego="car_EW.0" foe="walk_NS.0" equipped="0">
        <minTTC time="81.60" position="-8.79,8.60" value="2.27" speed="5.46" />
        <maxDRAC time="80.60" position="-8.02,9.44" value="0.50" speed="3.46" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="83.20" position="-9.38,7.33" value="1.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="64.80" end="98.80" ego="car_SE.1" foe="walk_ES.0" equipped="0">
        <minTTC time="94.60" position="7.36,0.01" value="0.95" speed="4.96" />
        <maxDRAC time="94.60" position="7.36,0.01" value="2.61" speed="4.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.96" position="7.36,-0.42" value="3.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.10" end="84.30" ego="car_WS.0" foe="walk_WE.13" equipped="0">
        <minTTC time="67.10" position="-12.01,-7.88" value="2.80" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="69.00" position="-9.48,-7.61" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.40" end="98.90" ego="car_SE.1" foe="walk_SW.13" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="97.60" position="8.64,-5.96" value="1.70" />
        <minDistance time="94.80" position="7.57,-9.61" value="1.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.90" end="88.90" ego="car_WN.1" foe="walk_EN.9" equipped="0">
        <minTTC time="84.20" position="7.36,12.63" value="2.86" speed="4.29" />
        <maxDRAC time="84.20" position="7.36,12.63" value="0.75" speed="4.29" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="85.75" position="7.36,14.79" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.20" end="119.60" ego="car_NW.1" foe="walk_SW.6" equipped="0">
        <minTTC time="99.00" position="-7.11,6.11" value="0.46" speed="0.00" />
        <maxDRAC time="94.50" position="-7.36,-0.15" value="0.62" speed="2.42" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.66" position="-7.36,6.88" value="0.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.00" end="88.20" ego="car_WN.1" foe="walk_EW.7" equipped="0">
        <minTTC time="83.80" position="6.96,8.64" value="1.75" speed="3.47" />
        <maxDRAC time="83.70" position="7.10,8.64" value="0.89" speed="3.26" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="85.01" position="6.40,9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.20" end="120.00" ego="car_NW.1" foe="walk_WN.5" equipped="0">
        <minTTC time="101.50" position="-6.76,7.28" value="0.00" speed="0.00" />
        <maxDRAC time="94.50" position="-8.00,-0.26" value="0.39" speed="2.42" />
        <PET time="101.50" position="-6.76,7.28" value="0.00" />
        <minDistance time="102.50" position="-6.40,7.36" value="-0.33" />
        <contact time="101.48" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.70" end="120.00" ego="car_NW.1" foe="walk_NS.8" equipped="0">
        <minTTC time="97.20" position="-7.97,12.25" value="2.97" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.60" position="-7.66,10.30" value="1.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="72.70" end="120.00" ego="car_NW.1" foe="walk_NS.9" equipped="0">
        <minTTC time="99.60" position="-7.05,10.29" value="1.30" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.30" position="-7.07,9.14" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="73.30" end="120.00" ego="car_NW.1" foe="walk_NE.6" equipped="0">
        <minTTC time="100.80" position="-7.31,9.40" value="1.29" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.40" position="-7.42,8.47" value="0.96" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="73.70" end="120.00" ego="car_NW.1" foe="walk_WN.10" equipped="0">
        <minTTC time="103.90" position="-7.11,9.16" value="1.15" speed="0.00" />
        <maxDRAC time="94.70" position="-8.64,-0.26" value="0.16" speed="1.52" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="104.60" position="-6.66,10.29" value="0.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.10" end="120.00" ego="car_NW.1" foe="walk_NS.15" equipped="0">
        <minTTC time="95.40" position="-7.41,12.99" value="2.59" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.00" position="-7.00,9.38" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.80" end="96.90" ego="car_SN.1" foe="walk_EW.0" equipped="0">
        <minTTC time="92.80" position="6.98,8.00" value="1.82" speed="5.86" />
        <maxDRAC time="92.80" position="6.98,8.00" value="1.61" speed="5.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.30" position="6.87,8.00" value="1.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="78.80" end="97.30" ego="car_SN.1" foe="walk_EN.14" equipped="0">
        <minTTC time="93.00" position="8.46,8.62" value="2.72" speed="6.25" />
        <maxDRAC time="92.30" position="9.15,7.93" value="0.70" speed="4.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.60" position="7.64,10.30" value="1.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.10" end="120.00" ego="car_NW.1" foe="walk_NS.16" equipped="0">
        <minTTC time="101.20" position="-7.02,9.69" value="1.07" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.50" position="-7.09,9.10" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.10" end="98.80" ego="car_SE.1" foe="walk_SN.16" equipped="0">
        <minTTC time="95.00" position="8.00,-6.40" value="0.00" speed="4.96" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="95.00" position="8.00,-6.40" value="0.00" />
        <minDistance time="95.20" position="8.00,-6.40" value="-0.31" />
        <contact time="94.92" speed="4.96" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.10" end="98.80" ego="car_SE.1" foe="walk_SW.16" equipped="0">
        <minTTC time="94.80" position="8.64,-2.85" value="0.78" speed="4.96" />
        <maxDRAC time="94.80" position="8.64,-2.85" value="3.16" speed="4.96" />
        <PET time="95.20" position="8.64,-4.24" value="1.40" />
        <minDistance time="95.23" position="8.64,-2.26" value="1.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.30" end="120.00" ego="car_NE.1" foe="walk_SW.3" equipped="0">
        <minTTC time="92.80" position="6.40,-8.80" value="2.85" speed="4.44" />
        <maxDRAC time="92.80" position="6.40,-8.80" value="0.78" speed="4.44" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.40,-8.80" value="7.22" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.20" end="120.00" ego="car_NW.1" foe="walk_NW.15" equipped="0">
        <minTTC time="107.50" position="-7.36,11.08" value="1.90" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="108.70" position="-7.00,9.41" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.50" ego="car_ES.2" foe="walk_SW.6" equipped="0">
        <minTTC time="87.20" position="-7.36,-6.40" value="1.12" speed="8.72" />
        <maxDRAC time="87.20" position="-7.36,-6.40" value="3.89" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.95" position="-7.36,-6.40" value="5.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.70" ego="car_ES.2" foe="walk_WE.5" equipped="0">
        <minTTC time="87.40" position="-6.40,-8.64" value="0.99" speed="8.73" />
        <maxDRAC time="87.40" position="-6.40,-8.64" value="4.41" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.17" position="-6.40,-8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="120.00" ego="car_NW.1" foe="walk_NW.4" equipped="0">
        <minTTC time="110.90" position="-7.75,11.79" value="2.58" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.70" position="-7.61,9.47" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="102.20" ego="car_SE.2" foe="walk_SN.11" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="101.20" position="8.64,-6.37" value="1.70" />
        <minDistance time="98.90" position="7.07,-9.14" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="102.20" ego="car_SE.2" foe="walk_SW.10" equipped="0">
        <minTTC time="95.50" position="7.63,-13.19" value="4.47" speed="3.93" />
        <maxDRAC time="95.50" position="7.63,-13.19" value="0.44" speed="3.93" />
        <PET time="100.60" position="8.64,-6.35" value="1.10" />
        <minDistance time="99.30" position="8.28,-8.18" value="1.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.50" ego="car_ES.2" foe="walk_WN.10" equipped="0">
        <minTTC time="87.10" position="-8.80,-6.40" value="1.36" speed="8.72" />
        <maxDRAC time="87.10" position="-8.80,-6.40" value="3.20" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.96" position="-8.80,-6.40" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.50" ego="car_ES.2" foe="walk_WN.5" equipped="0">
        <minTTC time="87.20" position="-8.16,-6.40" value="1.20" speed="8.72" />
        <maxDRAC time="87.20" position="-8.16,-6.40" value="3.64" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.96" position="-8.16,-6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="91.20" ego="car_ES.2" foe="walk_WS.9" equipped="0">
        <minTTC time="87.50" position="-8.00,-10.56" value="1.33" speed="8.73" />
        <maxDRAC time="87.50" position="-8.00,-10.56" value="3.29" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.47" position="-8.00,-11.91" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="90.20" ego="car_WN.2" foe="walk_ES.0" equipped="0">
        <minTTC time="87.40" position="6.40,8.64" value="0.86" speed="9.88" />
        <maxDRAC time="87.40" position="6.40,8.64" value="5.74" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.07" position="6.40,8.64" value="4.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="90.40" ego="car_WN.2" foe="walk_EW.5" equipped="0">
        <minTTC time="87.30" position="6.40,8.00" value="0.92" speed="9.87" />
        <maxDRAC time="87.30" position="6.40,8.00" value="5.38" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.02" position="6.40,8.00" value="4.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="90.50" ego="car_WN.2" foe="walk_EW.7" equipped="0">
        <minTTC time="87.40" position="6.40,9.28" value="0.91" speed="9.88" />
        <maxDRAC time="87.40" position="6.40,9.28" value="5.45" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.13" position="6.40,9.28" value="3.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="90.20" ego="car_WN.2" foe="walk_NE.7" equipped="0">
        <minTTC time="87.20" position="6.72,6.40" value="0.94" speed="9.87" />
        <maxDRAC time="87.20" position="6.72,6.40" value="5.23" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.86" position="6.72,6.40" value="4.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="90.70" ego="car_ES.2" foe="walk_WE.14" equipped="0">
        <minTTC time="87.30" position="-8.34,-7.48" value="1.11" speed="8.72" />
        <maxDRAC time="87.30" position="-8.34,-7.48" value="3.94" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.63" position="-6.81,-8.00" value="4.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="90.30" ego="car_WN.2" foe="walk_ES.9" equipped="0">
        <minTTC time="87.20" position="8.16,6.40" value="1.07" speed="9.87" />
        <maxDRAC time="87.20" position="8.16,6.40" value="4.62" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.87" position="8.16,6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.50" end="102.20" ego="car_SE.2" foe="walk_SW.13" equipped="0">
        <minTTC time="99.70" position="8.65,-4.13" value="0.00" speed="8.07" />
        <maxDRAC time="99.30" position="8.64,-4.13" value="201.45" speed="7.37" />
        <PET time="99.70" position="8.65,-4.13" value="0.00" />
        <minDistance time="99.34" position="8.64,-4.13" value="-0.05" />
        <contact time="99.32" speed="7.43" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="91.30" ego="car_WN.2" foe="walk_EN.9" equipped="0">
        <minTTC time="87.80" position="7.36,17.64" value="1.43" speed="9.88" />
        <maxDRAC time="87.80" position="7.36,17.64" value="3.45" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.10" position="7.36,19.45" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="90.50" ego="car_WN.2" foe="walk_EW.16" equipped="0">
        <minTTC time="87.40" position="8.14,8.30" value="0.98" speed="9.88" />
        <maxDRAC time="87.30" position="8.26,8.24" value="4.84" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.48" position="6.87,8.75" value="4.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.70" end="120.00" ego="car_NW.1" foe="walk_NS.11" equipped="0">
        <minTTC time="113.00" position="-7.03,9.73" value="1.10" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.30" position="-7.07,9.13" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.70" end="102.10" ego="car_SE.2" foe="walk_SN.16" equipped="0">
        <minTTC time="98.90" position="8.00,-1.88" value="0.86" speed="6.33" />
        <maxDRAC time="98.80" position="8.00,-2.02" value="3.71" speed="6.64" />
        <PET time="99.30" position="8.00,-4.38" value="2.20" />
        <minDistance time="99.26" position="8.00,-1.38" value="2.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.90" end="90.60" ego="car_ES.2" foe="walk_WS.13" equipped="0">
        <minTTC time="87.10" position="-14.33,-8.00" value="1.76" speed="8.72" />
        <maxDRAC time="87.10" position="-14.33,-8.00" value="2.48" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.71" position="-12.10,-8.00" value="9.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.90" end="90.30" ego="car_WN.2" foe="walk_EW.6" equipped="0">
        <minTTC time="87.10" position="12.83,7.36" value="1.45" speed="9.88" />
        <maxDRAC time="87.10" position="12.83,7.36" value="3.40" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.49" position="10.90,7.36" value="8.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.00" end="91.70" ego="car_WN.2" foe="walk_EN.10" equipped="0">
        <minTTC time="87.90" position="7.36,23.05" value="1.91" speed="9.87" />
        <maxDRAC time="87.90" position="7.36,23.05" value="2.59" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.60" position="7.36,25.41" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.10" end="102.00" ego="car_SE.2" foe="walk_SW.16" equipped="0">
        <minTTC time="98.70" position="8.64,2.57" value="1.76" speed="7.02" />
        <maxDRAC time="98.70" position="8.64,2.57" value="1.99" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="8.64,3.47" value="7.49" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.10" end="90.30" ego="car_WN.2" foe="walk_EW.0" equipped="0">
        <minTTC time="87.10" position="14.66,8.00" value="1.62" speed="9.88" />
        <maxDRAC time="87.10" position="14.66,8.00" value="3.04" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.56" position="12.62,8.00" value="10.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.20" end="92.20" ego="car_ES.2" foe="walk_WS.12" equipped="0">
        <minTTC time="88.00" position="-8.00,-25.39" value="2.51" speed="8.73" />
        <maxDRAC time="88.00" position="-8.00,-25.39" value="1.74" speed="8.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.10" position="-8.00,-28.31" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.20" end="90.30" ego="car_WN.2" foe="walk_EN.14" equipped="0">
        <minTTC time="87.10" position="16.06,8.00" value="1.74" speed="9.88" />
        <maxDRAC time="87.10" position="16.06,8.00" value="2.84" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.58" position="14.00,8.00" value="11.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.30" end="120.00" ego="car_NW.1" foe="walk_NE.5" equipped="0">
        <minTTC time="114.60" position="-6.64,8.53" value="0.20" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.60" position="-6.64,8.53" value="0.23" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.30" end="101.90" ego="car_SE.2" foe="walk_SW.9" equipped="0">
        <minTTC time="98.70" position="8.64,3.15" value="1.86" speed="7.02" />
        <maxDRAC time="98.70" position="8.64,3.15" value="1.88" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="8.64,4.06" value="8.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.30" end="91.80" ego="car_WN.2" foe="walk_EN.3" equipped="0">
        <minTTC time="87.90" position="8.00,24.84" value="2.13" speed="9.87" />
        <maxDRAC time="87.90" position="8.00,24.84" value="2.32" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.70" position="8.00,27.35" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.40" end="102.00" ego="car_SE.2" foe="walk_SN.0" equipped="0">
        <minTTC time="98.70" position="8.00,2.27" value="1.69" speed="7.02" />
        <maxDRAC time="98.70" position="8.00,2.27" value="2.08" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.26" position="8.00,3.05" value="7.23" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.50" end="90.40" ego="car_ES.2" foe="walk_WN.14" equipped="0">
        <minTTC time="86.90" position="-21.06,-8.00" value="2.55" speed="8.72" />
        <maxDRAC time="86.90" position="-21.06,-8.00" value="1.71" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-18.42,-8.00" value="16.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.50" end="90.20" ego="car_WN.2" foe="walk_ES.1" equipped="0">
        <minTTC time="87.00" position="19.35,8.00" value="2.10" speed="9.88" />
        <maxDRAC time="87.00" position="19.35,8.00" value="2.35" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.60" position="17.13,8.00" value="14.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="90.40" ego="car_ES.2" foe="walk_WS.14" equipped="0">
        <minTTC time="86.90" position="-22.22,-8.00" value="2.66" speed="8.72" />
        <maxDRAC time="86.90" position="-22.22,-8.00" value="1.64" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-19.58,-8.00" value="17.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="91.90" ego="car_WN.2" foe="walk_EN.7" equipped="0">
        <minTTC time="87.90" position="8.00,26.57" value="2.32" speed="9.87" />
        <maxDRAC time="87.90" position="8.00,26.57" value="2.12" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.90" position="8.00,29.35" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="90.20" ego="car_WN.2" foe="walk_EW.12" equipped="0">
        <minTTC time="87.00" position="20.21,8.00" value="2.17" speed="9.88" />
        <maxDRAC time="87.00" position="20.21,8.00" value="2.27" speed="9.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.60" position="17.98,8.00" value="15.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.70" end="101.90" ego="car_SE.2" foe="walk_SN.12" equipped="0">
        <minTTC time="98.70" position="8.64,3.98" value="2.00" speed="7.02" />
        <maxDRAC time="98.70" position="8.64,3.98" value="1.75" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="8.64,4.89" value="8.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.70" end="102.10" ego="car_SE.2" foe="walk_SW.12" equipped="0">
        <minTTC time="98.80" position="9.28,2.34" value="1.75" speed="6.64" />
        <maxDRAC time="98.80" position="9.28,2.34" value="1.90" speed="6.64" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.36" position="9.28,3.13" value="7.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.80" end="90.30" ego="car_ES.2" foe="walk_WE.10" equipped="0">
        <minTTC time="86.90" position="-23.50,-8.00" value="2.79" speed="8.72" />
        <maxDRAC time="86.90" position="-23.50,-8.00" value="1.56" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-20.86,-8.00" value="18.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.80" end="102.00" ego="car_SE.2" foe="walk_SN.4" equipped="0">
        <minTTC time="98.70" position="8.00,3.13" value="1.83" speed="7.02" />
        <maxDRAC time="98.70" position="8.00,3.13" value="1.91" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.34" position="8.00,4.02" value="8.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.90" end="90.30" ego="car_ES.2" foe="walk_WS.5" equipped="0">
        <minTTC time="86.90" position="-24.36,-8.00" value="2.87" speed="8.72" />
        <maxDRAC time="86.90" position="-24.36,-8.00" value="1.52" speed="8.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.80" position="-21.72,-8.00" value="19.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.90" end="101.80" ego="car_SE.2" foe="walk_SN.3" equipped="0">
        <minTTC time="98.70" position="8.64,4.84" value="2.15" speed="7.02" />
        <maxDRAC time="98.70" position="8.64,4.84" value="1.63" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="8.64,5.74" value="9.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.90" end="101.90" ego="car_SE.2" foe="walk_SN.5" equipped="0">
        <minTTC time="98.70" position="8.00,3.98" value="1.98" speed="7.02" />
        <maxDRAC time="98.70" position="8.00,3.98" value="1.77" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.34" position="8.00,4.87" value="8.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.90" end="101.90" ego="car_SE.2" foe="walk_SN.7" equipped="0">
        <minTTC time="98.70" position="8.00,4.84" value="2.13" speed="7.02" />
        <maxDRAC time="98.70" position="8.00,4.84" value="1.65" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="8.00,5.71" value="9.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.90" end="102.00" ego="car_SE.2" foe="walk_WN.1" equipped="0">
        <minTTC time="98.70" position="9.28,4.04" value="2.04" speed="7.02" />
        <maxDRAC time="98.70" position="9.28,4.04" value="1.72" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.36" position="9.36,4.96" value="8.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.00" end="101.80" ego="car_SE.2" foe="walk_SN.2" equipped="0">
        <minTTC time="98.70" position="8.00,5.69" value="2.28" speed="7.02" />
        <maxDRAC time="98.70" position="8.00,5.69" value="1.54" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.45" position="8.00,6.20" value="10.22" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.00" end="101.80" ego="car_SE.2" foe="walk_SN.8" equipped="0">
        <minTTC time="98.70" position="8.64,5.69" value="2.30" speed="7.02" />
        <maxDRAC time="98.70" position="8.64,5.69" value="1.52" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="8.64,6.60" value="10.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.00" end="101.90" ego="car_SE.2" foe="walk_WN.0" equipped="0">
        <minTTC time="98.70" position="9.92,5.69" value="2.35" speed="7.02" />
        <maxDRAC time="98.80" position="9.92,5.83" value="1.38" speed="6.64" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.46" position="9.92,6.74" value="10.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.00" end="102.10" ego="car_SE.2" foe="walk_WN.7" equipped="0">
        <minTTC time="98.80" position="9.92,4.97" value="2.26" speed="6.64" />
        <maxDRAC time="98.80" position="9.92,4.97" value="1.47" speed="6.64" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.46" position="9.92,5.89" value="9.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.00" end="101.80" ego="car_SE.2" foe="walk_WN.8" equipped="0">
        <minTTC time="98.70" position="9.28,5.69" value="2.32" speed="7.02" />
        <maxDRAC time="98.70" position="9.28,5.69" value="1.51" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.36" position="9.28,6.61" value="10.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.30" end="98.40" ego="car_SE.1" foe="walk_EW.12" equipped="0">
        <minTTC time="94.00" position="10.48,7.05" value="2.87" speed="4.96" />
        <maxDRAC time="94.00" position="10.48,7.05" value="0.86" speed="4.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.35" position="8.51,7.39" value="11.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="87.80" end="120.00" ego="car_NW.1" foe="walk_WN.14" equipped="0">
        <minTTC time="107.90" position="-6.53,8.80" value="0.75" speed="0.00" />
        <maxDRAC time="94.00" position="-11.19,-8.00" value="0.65" speed="4.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.90" position="-6.53,8.80" value="0.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.10" end="120.00" ego="car_SW.1" foe="walk_NS.18" equipped="0">
        <minTTC time="92.80" position="-7.77,10.95" value="2.64" speed="4.32" />
        <maxDRAC time="92.80" position="-7.77,10.95" value="0.82" speed="4.32" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.93" position="-8.00,-1.50" value="5.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.30" end="120.00" ego="car_SW.1" foe="walk_WN.4" equipped="0">
        <minTTC time="109.30" position="-7.36,-1.18" value="1.54" speed="1.16" />
        <maxDRAC time="107.80" position="-7.36,-3.26" value="0.12" speed="1.29" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="110.31" position="-7.36,0.23" value="1.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.80" end="120.00" ego="car_NS.2" foe="walk_WN.10" equipped="0">
        <minTTC time="105.10" position="-6.74,10.98" value="1.85" speed="0.00" />
        <maxDRAC time="97.40" position="-8.63,0.52" value="0.01" speed="0.22" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.30" position="-6.72,16.82" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.90" end="120.00" ego="car_EN.1" foe="walk_SN.13" equipped="1">
        <minTTC time="110.80" position="9.40,2.24" value="1.67" speed="0.00" />
        <maxDRAC time="110.50" position="9.30,1.83" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.20" position="9.28,4.19" value="0.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.90" end="120.00" ego="car_NW.1" foe="walk_WN.18" equipped="0">
        <minTTC time="111.20" position="-6.54,8.00" value="0.00" speed="0.00" />
        <maxDRAC time="94.40" position="-15.04,-8.00" value="0.27" speed="2.87" />
        <PET time="111.20" position="-6.54,8.00" value="0.00" />
        <minDistance time="111.30" position="-6.40,8.00" value="-0.15" />
        <contact time="111.19" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.80" end="120.00" ego="car_NW.1" foe="walk_WN.4" equipped="0">
        <minTTC time="116.20" position="-6.74,7.30" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="116.20" position="-6.74,7.30" value="0.00" />
        <minDistance time="117.50" position="-6.58,6.90" value="-0.28" />
        <contact time="116.16" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.40" end="120.00" ego="car_NW.1" foe="walk_WN.16" equipped="0">
        <minTTC time="119.00" position="-6.92,8.13" value="0.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.30" position="-6.87,8.00" value="0.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.50" end="100.90" ego="car_SN.2" foe="walk_EW.12" equipped="1">
        <minTTC time="97.30" position="6.89,8.52" value="1.50" speed="7.53" />
        <maxDRAC time="97.30" position="6.89,8.52" value="2.51" speed="7.53" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.60" position="6.87,8.64" value="1.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.90" end="101.00" ego="car_SN.2" foe="walk_EW.15" equipped="1">
        <minTTC time="96.90" position="8.84,7.29" value="2.21" speed="6.72" />
        <maxDRAC time="95.80" position="10.48,8.00" value="0.81" speed="5.60" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.50" position="7.33,8.16" value="1.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.10" end="102.10" ego="car_SE.2" foe="walk_NE.7" equipped="0">
        <minTTC time="99.00" position="6.72,-4.54" value="0.12" speed="6.59" />
        <maxDRAC time="99.00" position="6.72,-4.54" value="28.47" speed="6.59" />
        <PET time="100.30" position="6.72,-4.97" value="0.80" />
        <minDistance time="99.59" position="6.72,-4.54" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.20" end="102.10" ego="car_SE.2" foe="walk_ES.0" equipped="0">
        <minTTC time="99.20" position="7.36,-4.54" value="0.00" speed="7.11" />
        <maxDRAC time="99.10" position="7.36,-4.54" value="57.85" speed="6.85" />
        <PET time="99.20" position="7.36,-4.54" value="0.00" />
        <minDistance time="99.65" position="7.36,-4.54" value="-0.14" />
        <contact time="99.15" speed="6.99" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.40" end="120.00" ego="car_NW.1" foe="walk_WN.11" equipped="0">
        <minTTC time="119.40" position="-7.38,4.92" value="1.34" speed="0.00" />
        <maxDRAC time="119.00" position="-7.61,4.36" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-7.36,5.75" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.40" end="102.10" ego="car_SE.2" foe="walk_ES.9" equipped="0">
        <minTTC time="99.00" position="7.36,-3.66" value="0.28" speed="6.59" />
        <maxDRAC time="99.00" position="7.36,-3.66" value="11.81" speed="6.59" />
        <PET time="100.60" position="7.36,-4.61" value="1.00" />
        <minDistance time="99.69" position="7.36,-3.66" value="0.65" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.90" end="120.00" ego="car_NW.1" foe="walk_NS.17" equipped="0">
        <minTTC time="114.40" position="-7.82,9.50" value="1.91" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.60" position="-7.74,9.39" value="1.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_NE.2" foe="walk_NE.19" equipped="0">
        <minTTC time="112.30" position="-6.45,8.80" value="2.95" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.30" position="-6.40,8.80" value="3.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_NW.1" foe="walk_NE.19" equipped="0">
        <minTTC time="112.30" position="-6.45,8.80" value="0.09" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="112.40" position="-6.40,8.80" value="0.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.00" end="120.00" ego="car_NW.1" foe="walk_NS.19" equipped="0">
        <minTTC time="114.60" position="-7.96,10.70" value="2.45" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="115.60" position="-7.64,9.43" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.00" end="102.10" ego="car_SE.2" foe="walk_ES.1" equipped="0">
        <minTTC time="98.80" position="7.36,2.34" value="1.10" speed="6.64" />
        <maxDRAC time="98.70" position="7.36,2.48" value="3.06" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.87" position="7.36,2.04" value="6.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.30" end="101.80" ego="car_SE.2" foe="walk_EW.0" equipped="0">
        <minTTC time="98.60" position="6.87,8.00" value="2.32" speed="6.76" />
        <maxDRAC time="98.60" position="6.87,8.00" value="1.46" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="6.87,8.00" value="12.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.30" end="101.80" ego="car_SE.2" foe="walk_EW.12" equipped="0">
        <minTTC time="98.60" position="6.87,8.64" value="2.41" speed="6.76" />
        <maxDRAC time="98.60" position="6.87,8.64" value="1.40" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.36" position="6.87,8.64" value="12.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.30" end="101.80" ego="car_SE.2" foe="walk_EW.15" equipped="0">
        <minTTC time="98.60" position="7.33,8.22" value="2.36" speed="6.76" />
        <maxDRAC time="98.60" position="7.33,8.22" value="1.43" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="7.33,8.71" value="12.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.30" end="101.80" ego="car_SE.2" foe="walk_EW.5" equipped="0">
        <minTTC time="98.60" position="6.40,8.00" value="2.31" speed="6.76" />
        <maxDRAC time="98.60" position="6.40,8.00" value="1.46" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="6.40,8.00" value="12.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.40" end="101.80" ego="car_SE.2" foe="walk_EW.10" equipped="0">
        <minTTC time="97.90" position="8.52,7.39" value="2.95" speed="7.20" />
        <maxDRAC time="97.90" position="8.52,7.39" value="1.22" speed="7.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.36" position="7.77,8.26" value="12.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.40" end="101.70" ego="car_SE.2" foe="walk_EW.6" equipped="0">
        <minTTC time="98.60" position="6.40,8.64" value="2.40" speed="6.76" />
        <maxDRAC time="98.60" position="6.40,8.64" value="1.41" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="6.40,8.64" value="12.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.50" end="102.00" ego="car_SE.2" foe="walk_ES.2" equipped="0">
        <minTTC time="98.60" position="8.67,7.35" value="1.96" speed="6.76" />
        <maxDRAC time="98.60" position="8.67,7.35" value="1.72" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.45" position="7.96,6.41" value="10.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.60" end="102.00" ego="car_SE.2" foe="walk_ES.19" equipped="0">
        <minTTC time="98.70" position="11.34,7.28" value="1.94" speed="7.02" />
        <maxDRAC time="98.70" position="11.34,7.28" value="1.81" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.54" position="10.24,7.09" value="10.91" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.60" end="101.70" ego="car_SE.2" foe="walk_EW.7" equipped="0">
        <minTTC time="98.60" position="6.40,9.28" value="2.50" speed="6.76" />
        <maxDRAC time="98.60" position="6.40,9.28" value="1.35" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="6.40,9.28" value="13.49" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.70" end="101.70" ego="car_SE.2" foe="walk_EW.16" equipped="0">
        <minTTC time="98.60" position="6.40,9.92" value="2.59" speed="6.76" />
        <maxDRAC time="98.60" position="6.40,9.92" value="1.30" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.35" position="6.40,9.92" value="14.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.80" end="120.00" ego="car_NW.1" foe="walk_NE.11" equipped="0">
        <minTTC time="115.20" position="-7.79,10.97" value="2.35" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.30" position="-7.64,9.44" value="1.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.50" end="102.50" ego="car_SE.2" foe="walk_EW.19" equipped="0">
        <minTTC time="99.10" position="21.03,8.00" value="2.43" speed="6.85" />
        <maxDRAC time="99.10" position="21.03,8.00" value="1.41" speed="6.85" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.60" position="18.95,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.60" end="102.60" ego="car_SE.2" foe="walk_ES.13" equipped="0">
        <minTTC time="99.10" position="21.88,8.00" value="2.49" speed="6.85" />
        <maxDRAC time="99.10" position="21.88,8.00" value="1.37" speed="6.85" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.60" position="19.80,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.20" end="102.90" ego="car_SE.2" foe="walk_ES.12" equipped="0">
        <minTTC time="99.20" position="26.90,8.00" value="2.76" speed="7.11" />
        <maxDRAC time="99.20" position="26.90,8.00" value="1.29" speed="7.11" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.10" position="24.26,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.90" end="120.00" ego="car_NW.1" foe="walk_NS.4" equipped="0">
        <minTTC time="116.00" position="-7.79,12.75" value="2.94" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.00" position="-7.64,9.97" value="1.60" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
