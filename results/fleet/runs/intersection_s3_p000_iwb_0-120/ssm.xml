<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="4.00" end="54.90" ego="car_WN.0" foe="walk_WN.0" equipped="0">
        <minTTC time="51.70" position="2.15,8.00" value="0.00" speed="5.62" />
        <maxDRAC time="51.60" position="2.15,8.00" value="273.90" speed="5.36" />
        <PET time="51.70" position="2.15,8.00" value="0.00" />
        <minDistance time="51.65" position="2.15,8.00" value="-0.11" />
        <contact time="51.61" speed="5.39" sumoTime="51.67" sumoSpeed="5.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.60" end="10.90" ego="car_NW.0" foe="walk_WN.0" equipped="0">
        <minTTC time="7.20" position="-10.47,-8.00" value="2.32" speed="6.64" />
        <maxDRAC time="7.20" position="-10.47,-8.00" value="1.43" speed="6.64" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="8.80" position="-8.16,-6.87" value="11.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.10" end="53.00" ego="car_WS.0" foe="walk_WN.2" equipped="0">
        <minTTC time="49.50" position="-1.01,-9.28" value="1.03" speed="6.44" />
        <maxDRAC time="49.50" position="-1.01,-9.28" value="3.12" speed="6.44" />
        <PET time="50.00" position="-4.07,-9.28" value="2.70" />
        <minDistance time="23.10" position="-21.85,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.20" end="52.80" ego="car_WS.0" foe="walk_WE.2" equipped="0">
        <minTTC time="49.40" position="-0.29,-8.00" value="1.19" speed="6.39" />
        <maxDRAC time="49.30" position="-0.43,-8.00" value="2.74" speed="6.71" />
        <PET time="49.80" position="-4.32,-8.00" value="3.30" />
        <minDistance time="28.80" position="-21.88,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="18.30" end="54.90" ego="car_WN.0" foe="walk_NE.3" equipped="0">
        <minTTC time="51.80" position="2.29,8.64" value="0.00" speed="5.88" />
        <maxDRAC time="51.70" position="2.29,8.64" value="140.27" speed="5.62" />
        <PET time="51.80" position="2.29,8.64" value="0.00" />
        <minDistance time="51.76" position="2.29,8.64" value="-0.07" />
        <contact time="51.73" speed="5.69" sumoTime="51.79" sumoSpeed="5.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="18.70" end="75.80" ego="car_EN.0" foe="walk_NE.3" equipped="0">
        <minTTC time="56.80" position="7.49,7.97" value="1.61" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.20" position="9.38,7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="20.10" end="53.00" ego="car_WS.0" foe="walk_SW.3" equipped="0">
        <minTTC time="49.40" position="0.29,-8.64" value="0.88" speed="6.39" />
        <maxDRAC time="49.40" position="0.29,-8.64" value="3.62" speed="6.39" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.59" position="-0.07,-8.64" value="3.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.00" end="52.60" ego="car_WS.0" foe="walk_SN.0" equipped="0">
        <minTTC time="49.10" position="8.64,-6.40" value="2.60" speed="6.34" />
        <maxDRAC time="49.10" position="8.64,-6.40" value="1.22" speed="6.34" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.95" position="8.64,-6.40" value="12.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="24.30" end="76.50" ego="car_EW.0" foe="walk_NE.3" equipped="0">
        <minTTC time="58.10" position="9.07,7.10" value="2.95" speed="0.00" />
        <maxDRAC time="56.90" position="7.59,7.87" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.60" position="16.89,7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="52.90" ego="car_WS.0" foe="walk_WE.5" equipped="0">
        <minTTC time="49.50" position="-0.15,-9.28" value="1.18" speed="6.44" />
        <maxDRAC time="49.50" position="-0.15,-9.28" value="2.73" speed="6.44" />
        <PET time="50.00" position="-4.04,-9.28" value="3.30" />
        <minDistance time="27.00" position="-21.91,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="52.90" ego="car_WS.0" foe="walk_WN.5" equipped="0">
        <minTTC time="49.40" position="-1.15,-8.00" value="1.03" speed="6.39" />
        <maxDRAC time="49.30" position="-1.29,-8.00" value="3.14" speed="6.71" />
        <PET time="49.80" position="-4.34,-8.00" value="2.70" />
        <minDistance time="28.10" position="-21.89,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.60" end="54.80" ego="car_WN.0" foe="walk_NE.2" equipped="0">
        <minTTC time="51.50" position="1.99,7.36" value="0.00" speed="5.10" />
        <maxDRAC time="51.40" position="1.99,7.36" value="24.36" speed="4.84" />
        <PET time="51.50" position="1.99,7.36" value="0.00" />
        <minDistance time="51.90" position="1.99,7.36" value="-0.17" />
        <contact time="51.49" speed="5.08" sumoTime="51.55" sumoSpeed="5.23" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.90" end="75.50" ego="car_EN.0" foe="walk_NE.2" equipped="0">
        <minTTC time="57.60" position="8.79,6.53" value="0.75" speed="0.00" />
        <maxDRAC time="46.90" position="-3.76,7.36" value="0.58" speed="2.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.60" position="8.79,6.53" value="0.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.00" end="52.90" ego="car_WS.0" foe="walk_SW.0" equipped="0">
        <minTTC time="49.40" position="0.29,-7.36" value="0.83" speed="6.39" />
        <maxDRAC time="49.40" position="0.29,-7.36" value="3.85" speed="6.39" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.45" position="0.12,-7.36" value="4.38" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.30" end="80.80" ego="car_EN.0" foe="walk_EN.2" equipped="0">
        <minTTC time="54.20" position="10.70,7.39" value="1.82" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54.80" position="9.87,7.00" value="0.95" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.40" end="55.00" ego="car_WN.0" foe="walk_NE.0" equipped="0">
        <minTTC time="51.20" position="-0.58,8.64" value="1.25" speed="4.32" />
        <maxDRAC time="45.20" position="-7.00,10.29" value="0.03" speed="0.51" />
        <PET time="52.70" position="0.31,8.64" value="0.50" />
        <minDistance time="52.33" position="-0.20,8.52" value="0.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.70" end="76.20" ego="car_EN.0" foe="walk_NE.0" equipped="0">
        <minTTC time="58.00" position="7.47,7.95" value="1.58" speed="0.00" />
        <maxDRAC time="52.20" position="-0.38,8.59" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="59.40" position="9.38,7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="76.50" ego="car_EN.0" foe="walk_EW.7" equipped="0">
        <minTTC time="50.20" position="13.56,7.37" value="2.73" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.50" position="10.36,7.01" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.70" end="52.60" ego="car_WS.0" foe="walk_SN.7" equipped="0">
        <minTTC time="49.10" position="8.00,-6.40" value="2.49" speed="6.34" />
        <maxDRAC time="49.10" position="8.00,-6.40" value="1.27" speed="6.34" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.41" position="8.00,-6.40" value="12.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="36.10" end="81.50" ego="car_EW.0" foe="walk_EW.0" equipped="0">
        <minTTC time="77.40" position="-9.50,7.94" value="2.05" speed="6.67" />
        <maxDRAC time="76.80" position="-8.91,8.62" value="1.02" speed="5.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="61.30" position="12.65,7.88" value="2.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.30" end="76.80" ego="car_EW.0" foe="walk_NE.0" equipped="0">
        <minTTC time="59.30" position="9.07,7.10" value="2.95" speed="0.00" />
        <maxDRAC time="55.40" position="4.06,8.62" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.80" position="16.89,7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.60" end="54.90" ego="car_WN.0" foe="walk_EW.2" equipped="0">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="51.80" position="0.55,9.28" value="1.20" />
        <minDistance time="51.70" position="-0.98,9.28" value="1.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="78.20" ego="car_EN.0" foe="walk_NE.8" equipped="0">
        <minTTC time="64.60" position="7.55,6.59" value="0.00" speed="0.00" />
        <maxDRAC time="46.90" position="-8.00,15.77" value="0.29" speed="2.99" />
        <PET time="64.60" position="7.55,6.59" value="0.00" />
        <minDistance time="74.30" position="7.36,6.40" value="-0.65" />
        <contact time="64.54" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.80" end="78.00" ego="car_EN.0" foe="walk_EW.0" equipped="0">
        <minTTC time="62.00" position="11.68,7.83" value="2.63" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.70" position="9.43,7.64" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.50" end="81.90" ego="car_EN.1" foe="walk_ES.0" equipped="0">
        <minTTC time="78.80" position="6.40,8.00" value="0.00" speed="6.99" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="78.80" position="6.40,8.00" value="0.00" />
        <minDistance time="79.00" position="6.40,8.00" value="-0.31" />
        <contact time="78.77" speed="6.90" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.60" end="82.00" ego="car_EN.1" foe="walk_EW.5" equipped="0">
        <minTTC time="79.00" position="6.40,8.64" value="0.00" speed="7.16" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="79.00" position="6.40,8.64" value="0.00" />
        <minDistance time="79.00" position="6.40,8.64" value="-0.01" />
        <contact time="79.00" speed="7.16" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.60" end="120.00" ego="car_SE.1" foe="walk_SW.2" equipped="0">
        <minTTC time="94.50" position="6.40,-8.16" value="0.00" speed="2.28" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="94.50" position="6.40,-8.16" value="0.00" />
        <minDistance time="95.10" position="6.40,-8.16" value="-0.10" />
        <contact time="94.47" speed="2.42" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.60" end="52.60" ego="car_WS.0" foe="walk_SE.4" equipped="0">
        <minTTC time="49.20" position="7.36,-10.70" value="2.23" speed="6.60" />
        <maxDRAC time="49.20" position="7.36,-10.70" value="1.48" speed="6.60" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.08" position="7.00,-9.48" value="10.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.70" end="78.10" ego="car_EN.0" foe="walk_ES.2" equipped="0">
        <minTTC time="64.00" position="11.49,7.41" value="2.09" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.80" position="10.38,7.01" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.90" end="81.60" ego="car_EN.1" foe="walk_ES.1" equipped="0">
        <minTTC time="78.40" position="-4.00,8.64" value="2.00" speed="6.80" />
        <maxDRAC time="78.40" position="-4.00,8.64" value="1.70" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.29" position="41.78,8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.00" end="81.60" ego="car_EN.1" foe="walk_EW.3" equipped="0">
        <minTTC time="78.30" position="-6.04,8.71" value="2.43" speed="6.76" />
        <maxDRAC time="78.30" position="-6.04,8.71" value="1.39" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.56" position="39.23,8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="87.50" ego="car_WS.1" foe="walk_WN.4" equipped="0">
        <minTTC time="84.00" position="-6.40,-8.64" value="0.00" speed="4.65" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="84.00" position="-6.40,-8.64" value="0.00" />
        <minDistance time="84.00" position="-6.40,-8.64" value="-0.01" />
        <contact time="83.91" speed="4.42" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="72.90" ego="car_NE.1" foe="walk_NE.0" equipped="0">
        <minTTC time="46.90" position="-6.56,8.80" value="2.85" speed="0.60" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.00" position="-2.25,8.64" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="71.70" ego="car_NE.1" foe="walk_NE.3" equipped="0">
        <minTTC time="46.60" position="-4.18,8.64" value="1.14" speed="2.06" />
        <maxDRAC time="46.70" position="-4.04,8.64" value="0.64" speed="1.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.64" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="70.90" ego="car_SW.1" foe="walk_SW.0" equipped="0">
        <minTTC time="46.30" position="4.60,-7.36" value="1.49" speed="2.09" />
        <maxDRAC time="46.30" position="4.60,-7.36" value="0.70" speed="2.09" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,-7.36" value="2.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="71.10" ego="car_SW.1" foe="walk_SW.3" equipped="0">
        <minTTC time="46.40" position="4.46,-8.64" value="1.41" speed="1.19" />
        <maxDRAC time="46.40" position="4.46,-8.64" value="0.42" speed="1.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,-8.64" value="1.60" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="71.10" ego="car_NE.1" foe="walk_NE.2" equipped="0">
        <minTTC time="46.40" position="-4.46,7.36" value="1.34" speed="3.00" />
        <maxDRAC time="46.50" position="-4.32,7.36" value="0.87" speed="2.53" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,7.36" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="77.90" ego="car_NE.1" foe="walk_WN.0" equipped="0">
        <minTTC time="46.50" position="-4.32,8.00" value="1.24" speed="2.53" />
        <maxDRAC time="46.60" position="-4.18,8.00" value="0.76" speed="2.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.00" value="2.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="70.50" ego="car_NS.1" foe="walk_NE.0" equipped="0">
        <minTTC time="46.70" position="-6.83,8.80" value="1.02" speed="4.69" />
        <maxDRAC time="46.70" position="-6.83,8.80" value="2.29" speed="4.69" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.80" position="-5.31,8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="69.30" ego="car_NS.1" foe="walk_NE.3" equipped="0">
        <minTTC time="45.40" position="-5.85,8.64" value="1.41" speed="10.54" />
        <maxDRAC time="45.10" position="-6.26,8.64" value="3.88" speed="11.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="-2.79,8.64" value="2.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="68.50" ego="car_SN.1" foe="walk_SW.0" equipped="0">
        <minTTC time="45.40" position="5.85,-7.78" value="1.57" speed="10.53" />
        <maxDRAC time="45.10" position="6.26,-7.95" value="3.57" speed="11.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="2.79,-7.36" value="4.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="68.70" ego="car_SN.1" foe="walk_SW.3" equipped="0">
        <minTTC time="45.40" position="5.85,-8.64" value="1.41" speed="10.53" />
        <maxDRAC time="45.10" position="6.26,-8.64" value="3.88" speed="11.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="2.79,-8.64" value="2.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="55.00" ego="car_WN.0" foe="walk_ES.5" equipped="0">
        <minTTC time="50.70" position="8.66,8.76" value="2.34" speed="3.33" />
        <maxDRAC time="50.70" position="8.66,8.76" value="0.71" speed="3.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.59" position="6.00,9.28" value="3.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="68.80" ego="car_NS.1" foe="walk_NE.2" equipped="0">
        <minTTC time="45.20" position="-6.12,7.36" value="1.60" speed="11.44" />
        <maxDRAC time="45.10" position="-6.26,7.36" value="3.62" speed="11.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="-2.79,7.36" value="4.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.40" end="77.60" ego="car_NS.1" foe="walk_WN.0" equipped="0">
        <minTTC time="45.30" position="-5.99,8.00" value="1.51" speed="10.99" />
        <maxDRAC time="45.10" position="-6.26,8.00" value="3.75" speed="11.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.60" position="-2.79,8.00" value="3.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.60" end="81.50" ego="car_EN.1" foe="walk_ES.5" equipped="0">
        <minTTC time="78.20" position="-9.40,6.90" value="2.65" speed="6.50" />
        <maxDRAC time="78.20" position="-9.40,6.90" value="1.23" speed="6.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.80" position="9.66,7.98" value="10.73" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.70" end="66.00" ego="car_NW.1" foe="walk_NW.7" equipped="0">
        <minTTC time="46.20" position="-7.29,10.62" value="2.90" speed="7.83" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-7.98,8.19" value="10.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="65.50" ego="car_NW.1" foe="walk_NW.0" equipped="0">
        <minTTC time="46.40" position="-7.09,9.59" value="2.58" speed="7.02" />
        <maxDRAC time="46.40" position="-7.09,9.59" value="1.36" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-8.47,7.70" value="10.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.90" end="69.30" ego="car_NW.1" foe="walk_NE.0" equipped="0">
        <minTTC time="46.10" position="-6.78,9.20" value="2.53" speed="8.22" />
        <maxDRAC time="46.10" position="-6.78,9.20" value="1.62" speed="8.22" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.70" position="-4.05,8.64" value="9.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="78.20" ego="car_EN.0" foe="walk_ES.9" equipped="0">
        <minTTC time="62.80" position="8.16,6.49" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="62.80" position="8.16,6.49" value="0.00" />
        <minDistance time="74.10" position="8.16,6.40" value="-0.23" />
        <contact time="62.78" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="81.80" ego="car_EN.1" foe="walk_ES.9" equipped="0">
        <minTTC time="78.40" position="8.16,6.40" value="0.00" speed="6.80" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="78.40" position="8.16,6.40" value="0.00" />
        <minDistance time="78.60" position="8.16,6.40" value="-0.23" />
        <contact time="78.34" speed="6.77" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="65.90" ego="car_NE.1" foe="walk_WE.2" equipped="0">
        <minTTC time="45.30" position="-5.99,-8.00" value="2.44" speed="10.90" />
        <maxDRAC time="45.40" position="-5.85,-8.00" value="1.98" speed="10.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,-8.00" value="18.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="65.50" ego="car_NE.1" foe="walk_WE.5" equipped="0">
        <minTTC time="45.30" position="-5.99,-8.81" value="2.63" speed="10.90" />
        <maxDRAC time="45.40" position="-5.85,-8.86" value="1.82" speed="10.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,-9.28" value="19.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="65.60" ego="car_SW.1" foe="walk_EW.1" equipped="0">
        <minTTC time="45.40" position="5.85,8.86" value="2.57" speed="10.19" />
        <maxDRAC time="45.40" position="5.85,8.86" value="1.98" speed="10.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="2.23,9.28" value="19.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="65.30" ego="car_WN.1" foe="walk_NE.8" equipped="0">
        <minTTC time="57.20" position="-0.08,8.00" value="1.15" speed="2.67" />
        <maxDRAC time="57.20" position="-0.08,8.00" value="1.16" speed="2.67" />
        <PET time="61.70" position="2.15,8.00" value="2.90" />
        <minDistance time="57.70" position="0.62,8.00" value="2.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="52.80" ego="car_WS.0" foe="walk_SW.7" equipped="0">
        <minTTC time="49.40" position="8.00,-14.41" value="2.33" speed="6.39" />
        <maxDRAC time="49.40" position="8.00,-14.41" value="1.37" speed="6.39" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.91" position="7.74,-12.31" value="11.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.70" end="68.50" ego="car_ES.1" foe="walk_SW.7" equipped="0">
        <minTTC time="60.30" position="-0.88,-6.72" value="0.83" speed="3.03" />
        <maxDRAC time="60.20" position="-0.74,-6.72" value="1.99" speed="3.31" />
        <PET time="64.50" position="-1.99,-6.72" value="3.40" />
        <minDistance time="60.80" position="-1.58,-6.72" value="1.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.00" end="58.60" ego="car_ES.0" foe="walk_WE.7" equipped="0">
        <minTTC time="54.50" position="-6.55,-9.28" value="1.49" speed="3.80" />
        <maxDRAC time="54.40" position="-6.69,-9.28" value="1.12" speed="3.60" />
        <PET time="58.40" position="-2.35,-9.28" value="2.40" />
        <minDistance time="56.13" position="-5.50,-9.27" value="3.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.80" end="53.10" ego="car_WS.0" foe="walk_SN.1" equipped="0">
        <minTTC time="49.50" position="8.00,-17.58" value="2.42" speed="6.44" />
        <maxDRAC time="49.50" position="8.00,-17.58" value="1.33" speed="6.44" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.90" position="8.00,-15.63" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.30" end="53.20" ego="car_WS.0" foe="walk_SE.2" equipped="0">
        <minTTC time="49.60" position="8.00,-19.44" value="2.39" speed="6.70" />
        <maxDRAC time="49.60" position="8.00,-19.44" value="1.40" speed="6.70" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.10" position="8.00,-17.36" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.50" end="78.20" ego="car_EN.0" foe="walk_EW.3" equipped="0">
        <minTTC time="66.10" position="10.68,7.38" value="1.80" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="74.80" position="4.25,8.64" value="3.90" />
        <minDistance time="66.40" position="10.26,7.05" value="1.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.40" end="53.70" ego="car_WS.0" foe="walk_SN.4" equipped="0">
        <minTTC time="49.70" position="8.00,-25.44" value="2.86" speed="6.71" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.70" position="8.00,-22.66" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.50" end="55.60" ego="car_WE.1" foe="walk_SE.4" equipped="0">
        <minTTC time="52.10" position="9.00,-7.17" value="1.41" speed="9.05" />
        <maxDRAC time="51.40" position="8.32,-7.86" value="1.80" speed="7.69" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.30" position="10.93,-7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.70" end="81.60" ego="car_EN.1" foe="walk_NS.7" equipped="0">
        <minTTC time="78.20" position="-8.00,6.40" value="2.43" speed="6.50" />
        <maxDRAC time="78.20" position="-8.00,6.40" value="1.34" speed="6.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.43" position="-8.00,6.40" value="12.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.90" end="66.60" ego="car_WN.1" foe="walk_EN.2" equipped="0">
        <minTTC time="56.90" position="7.38,8.82" value="2.38" speed="3.07" />
        <maxDRAC time="56.90" position="7.38,8.82" value="0.64" speed="3.07" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.50" position="7.36,18.16" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="78.30" ego="car_EN.0" foe="walk_ES.1" equipped="0">
        <minTTC time="67.80" position="10.49,7.54" value="1.92" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="74.80" position="4.20,8.64" value="2.30" />
        <minDistance time="67.90" position="10.36,7.16" value="1.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="81.50" ego="car_EN.1" foe="walk_NS.0" equipped="0">
        <minTTC time="78.20" position="-8.64,6.40" value="2.53" speed="6.50" />
        <maxDRAC time="78.20" position="-8.64,6.40" value="1.29" speed="6.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.44" position="-8.64,6.40" value="12.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="68.60" ego="car_ES.1" foe="walk_WE.4" equipped="0">
        <minTTC time="60.30" position="-3.34,-8.00" value="1.13" speed="3.03" />
        <maxDRAC time="60.20" position="-3.48,-8.00" value="1.45" speed="3.31" />
        <PET time="64.80" position="-0.28,-8.00" value="2.30" />
        <minDistance time="62.54" position="-0.23,-8.00" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="77.00" ego="car_WS.1" foe="walk_SW.0" equipped="0">
        <minTTC time="57.40" position="-8.83,-6.51" value="0.72" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.40" position="-8.83,-6.51" value="0.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="77.10" ego="car_WS.1" foe="walk_SW.3" equipped="0">
        <minTTC time="57.50" position="-9.20,-7.35" value="1.47" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.00" position="-9.94,-7.00" value="0.97" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.30" end="81.80" ego="car_EN.1" foe="walk_NE.8" equipped="0">
        <minTTC time="78.30" position="7.36,6.40" value="0.00" speed="6.76" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="78.40" position="7.36,6.40" value="0.00" />
        <minDistance time="78.70" position="7.36,6.40" value="-0.65" />
        <contact time="78.30" speed="6.76" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.80" end="81.50" ego="car_EN.1" foe="walk_NS.4" equipped="0">
        <minTTC time="78.20" position="-9.28,6.40" value="2.63" speed="6.50" />
        <maxDRAC time="78.20" position="-9.28,6.40" value="1.24" speed="6.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.05" position="-9.28,6.40" value="13.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="78.20" ego="car_EN.0" foe="walk_NE.10" equipped="0">
        <minTTC time="74.20" position="7.74,6.87" value="0.00" speed="2.81" />
        <maxDRAC time="69.60" position="3.37,7.97" value="0.00" speed="0.00" />
        <PET time="74.20" position="7.74,6.87" value="0.00" />
        <minDistance time="74.70" position="7.42,6.87" value="-0.12" />
        <contact time="74.11" speed="2.57" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="79.90" ego="car_EW.0" foe="walk_NE.10" equipped="0">
        <minTTC time="75.60" position="6.87,6.48" value="0.69" speed="3.12" />
        <maxDRAC time="75.60" position="6.87,6.48" value="2.26" speed="3.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="76.80" position="6.72,6.40" value="0.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.20" end="120.00" ego="car_SE.1" foe="walk_SW.1" equipped="0">
        <minTTC time="94.40" position="6.40,-7.52" value="0.00" speed="2.73" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="94.40" position="6.40,-7.52" value="0.00" />
        <minDistance time="103.10" position="6.40,-7.30" value="-0.35" />
        <contact time="94.36" speed="2.90" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.20" end="87.30" ego="car_WS.1" foe="walk_SW.7" equipped="0">
        <minTTC time="64.50" position="-6.72,-6.72" value="0.00" speed="0.00" />
        <maxDRAC time="64.40" position="-6.58,-6.72" value="32.09" speed="0.44" />
        <PET time="64.50" position="-6.72,-6.72" value="0.00" />
        <minDistance time="83.70" position="-6.72,-6.40" value="-0.98" />
        <contact time="64.41" speed="0.40" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.50" end="119.40" ego="car_SE.1" foe="walk_NE.8" equipped="0">
        <minTTC time="94.40" position="7.36,0.29" value="1.86" speed="2.73" />
        <maxDRAC time="94.40" position="7.36,0.29" value="0.73" speed="2.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.56" position="7.36,-6.88" value="0.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.40" end="78.40" ego="car_EN.0" foe="walk_EW.5" equipped="0">
        <minTTC time="74.90" position="6.40,8.64" value="0.00" speed="4.63" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="74.90" position="6.40,8.64" value="0.00" />
        <minDistance time="74.90" position="6.40,8.64" value="-0.02" />
        <contact time="74.85" speed="4.51" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.70" end="86.90" ego="car_WS.1" foe="walk_SW.4" equipped="0">
        <minTTC time="77.20" position="-7.43,-7.08" value="0.43" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="78.30" position="-8.85,-6.50" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="53.00" end="120.00" ego="car_NW.1" foe="walk_SW.7" equipped="0">
        <minTTC time="99.40" position="-6.72,6.66" value="0.00" speed="0.00" />
        <maxDRAC time="94.30" position="-6.72,-0.43" value="0.94" speed="3.24" />
        <PET time="99.40" position="-6.72,6.66" value="0.00" />
        <minDistance time="99.56" position="-6.72,6.88" value="-0.16" />
        <contact time="99.39" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="53.70" end="78.40" ego="car_EN.0" foe="walk_ES.0" equipped="0">
        <minTTC time="72.50" position="10.43,7.65" value="2.02" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="76.10" position="6.42,8.12" value="0.90" />
        <minDistance time="75.20" position="6.92,8.64" value="0.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54.20" end="120.00" ego="car_SE.1" foe="walk_ES.9" equipped="0">
        <minTTC time="101.20" position="7.40,-6.53" value="2.99" speed="0.00" />
        <maxDRAC time="94.50" position="8.00,0.26" value="0.34" speed="2.28" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.46" position="7.36,-6.88" value="0.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54.30" end="78.50" ego="car_EN.0" foe="walk_EW.6" equipped="0">
        <minTTC time="73.10" position="10.46,7.78" value="2.17" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="75.50" position="7.37,8.64" value="1.33" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="81.50" ego="car_EN.1" foe="walk_NS.11" equipped="0">
        <minTTC time="78.20" position="-9.92,6.40" value="2.72" speed="6.50" />
        <maxDRAC time="78.20" position="-9.92,6.40" value="1.19" speed="6.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.05" position="-9.92,6.40" value="14.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="68.60" ego="car_ES.1" foe="walk_WE.11" equipped="0">
        <minTTC time="55.80" position="-9.99,-7.48" value="2.60" speed="3.98" />
        <maxDRAC time="55.80" position="-9.99,-7.48" value="0.77" speed="3.98" />
        <PET time="65.10" position="-0.58,-9.28" value="2.20" />
        <minDistance time="64.80" position="2.07,-9.22" value="2.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="87.30" ego="car_WS.1" foe="walk_SW.5" equipped="0">
        <minTTC time="80.30" position="-4.36,-7.84" value="1.77" speed="0.00" />
        <maxDRAC time="80.10" position="-4.09,-7.95" value="0.00" speed="0.00" />
        <PET time="83.50" position="-7.14,-7.38" value="0.30" />
        <minDistance time="83.40" position="-7.38,-7.25" value="0.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="80.20" ego="car_WS.1" foe="walk_WE.11" equipped="0">
        <minTTC time="55.80" position="-9.99,-7.48" value="1.68" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="55.90" position="-9.85,-7.46" value="1.39" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.90" end="81.80" ego="car_EN.1" foe="walk_NE.10" equipped="0">
        <minTTC time="78.50" position="6.72,6.40" value="0.00" speed="6.35" />
        <maxDRAC time="78.40" position="6.72,6.40" value="4879.02" speed="6.80" />
        <PET time="78.50" position="6.72,6.40" value="0.00" />
        <minDistance time="78.80" position="6.72,6.40" value="-0.98" />
        <contact time="78.40" speed="6.79" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="56.70" end="87.30" ego="car_WS.1" foe="walk_WN.1" equipped="0">
        <minTTC time="77.30" position="-8.16,-6.48" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="77.30" position="-8.16,-6.48" value="0.00" />
        <minDistance time="83.20" position="-8.17,-6.40" value="-0.23" />
        <contact time="77.28" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="58.90" end="108.60" ego="car_SW.1" foe="walk_WN.4" equipped="0">
        <minTTC time="99.10" position="-7.36,0.77" value="1.02" speed="3.10" />
        <maxDRAC time="99.00" position="-7.36,0.63" value="1.54" speed="3.25" />
        <PET time="104.80" position="-7.36,1.88" value="4.90" />
        <minDistance time="99.60" position="-7.36,1.47" value="1.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="58.90" end="87.40" ego="car_WS.1" foe="walk_WE.1" equipped="0">
        <minTTC time="83.50" position="-6.40,-8.00" value="0.00" speed="3.35" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="83.50" position="-6.40,-8.00" value="0.00" />
        <minDistance time="83.90" position="-6.40,-8.00" value="-0.31" />
        <contact time="83.47" speed="3.28" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="59.70" end="120.00" ego="car_NE.1" foe="walk_ES.0" equipped="0">
        <minTTC time="99.60" position="8.64,-1.59" value="1.66" speed="3.15" />
        <maxDRAC time="99.50" position="8.64,-1.45" value="0.95" speed="3.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.10" position="8.64,-2.29" value="3.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.60" end="87.50" ego="car_WS.1" foe="walk_WE.0" equipped="0">
        <minTTC time="84.00" position="-6.41,-9.16" value="0.21" speed="4.65" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="84.00" position="-6.41,-9.16" value="0.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="61.10" end="120.00" ego="car_SE.1" foe="walk_NE.10" equipped="0">
        <minTTC time="99.20" position="6.72,-6.39" value="0.19" speed="0.00" />
        <maxDRAC time="94.20" position="6.72,0.56" value="1.09" speed="3.63" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.30" position="6.72,-6.49" value="0.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="63.50" end="87.60" ego="car_WS.1" foe="walk_WE.6" equipped="0">
        <minTTC time="82.70" position="-9.90,-7.03" value="1.13" speed="1.27" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="83.10" position="-9.16,-7.06" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="64.00" end="81.60" ego="car_EN.1" foe="walk_NS.9" equipped="0">
        <minTTC time="78.20" position="-8.64,6.87" value="2.53" speed="6.50" />
        <maxDRAC time="78.20" position="-8.64,6.87" value="1.28" speed="6.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.05" position="-8.64,6.87" value="12.79" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="64.40" end="120.00" ego="car_NW.1" foe="walk_NE.4" equipped="0">
        <minTTC time="93.10" position="-6.42,8.80" value="0.99" speed="4.13" />
        <maxDRAC time="93.10" position="-6.42,8.80" value="2.08" speed="4.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.30" position="-6.40,8.80" value="0.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="64.60" end="81.10" ego="car_EW.0" foe="walk_NS.5" equipped="0">
        <minTTC time="77.20" position="-7.36,8.58" value="2.26" speed="6.30" />
        <maxDRAC time="76.30" position="-6.99,9.93" value="0.69" speed="4.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="78.90" position="-8.00,7.33" value="1.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="64.90" end="120.00" ego="car_NW.1" foe="walk_WN.4" equipped="0">
        <minTTC time="104.60" position="-6.74,7.30" value="0.00" speed="0.00" />
        <maxDRAC time="94.50" position="-8.00,-0.26" value="0.36" speed="2.34" />
        <PET time="104.60" position="-6.74,7.30" value="0.00" />
        <minDistance time="116.60" position="-6.87,7.36" value="-0.27" />
        <contact time="104.56" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.10" end="87.30" ego="car_WS.1" foe="walk_SW.13" equipped="0">
        <minTTC time="81.70" position="-7.26,-6.78" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="81.70" position="-7.26,-6.78" value="0.00" />
        <minDistance time="83.30" position="-7.36,-6.40" value="-0.65" />
        <contact time="81.68" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.70" end="120.00" ego="car_SE.1" foe="walk_ES.0" equipped="0">
        <minTTC time="105.90" position="6.45,-8.51" value="0.04" speed="0.00" />
        <maxDRAC time="94.70" position="8.64,0.26" value="0.13" speed="1.38" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="106.00" position="6.40,-8.57" value="0.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="66.50" end="81.60" ego="car_EN.1" foe="walk_NS.6" equipped="0">
        <minTTC time="78.20" position="-8.00,6.87" value="2.44" speed="6.50" />
        <maxDRAC time="78.20" position="-8.00,6.87" value="1.33" speed="6.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.05" position="-8.00,6.87" value="12.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="68.40" end="120.00" ego="car_NE.1" foe="walk_SW.2" equipped="0">
        <minTTC time="92.80" position="6.40,-8.16" value="2.70" speed="4.49" />
        <maxDRAC time="92.80" position="6.40,-8.16" value="0.83" speed="4.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.30" position="6.40,-8.16" value="6.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="68.70" end="120.00" ego="car_NW.1" foe="walk_WN.1" equipped="0">
        <minTTC time="103.20" position="-6.68,7.35" value="0.00" speed="0.00" />
        <maxDRAC time="94.80" position="-8.00,-0.72" value="0.06" speed="0.99" />
        <PET time="103.20" position="-6.68,7.35" value="0.00" />
        <minDistance time="103.80" position="-6.28,7.53" value="-0.40" />
        <contact time="103.11" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.90" end="120.00" ego="car_NW.1" foe="walk_SW.13" equipped="0">
        <minTTC time="94.40" position="-7.36,-0.29" value="1.84" speed="2.79" />
        <maxDRAC time="94.40" position="-7.36,-0.29" value="0.76" speed="2.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.56" position="-7.36,6.88" value="0.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.10" end="87.30" ego="car_WS.1" foe="walk_WN.14" equipped="0">
        <minTTC time="83.20" position="-8.66,-6.46" value="0.08" speed="2.57" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="83.20" position="-8.66,-6.46" value="0.07" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.20" end="120.00" ego="car_SE.1" foe="walk_SE.11" equipped="0">
        <minTTC time="97.50" position="7.38,-11.19" value="1.96" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.80" position="7.00,-9.38" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.50" end="120.00" ego="car_NW.1" foe="walk_NE.1" equipped="0">
        <minTTC time="100.20" position="-6.44,8.16" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="100.20" position="-6.44,8.16" value="0.00" />
        <minDistance time="116.40" position="-6.40,8.16" value="-0.23" />
        <contact time="100.15" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="72.20" end="108.60" ego="car_SW.1" foe="walk_WN.6" equipped="0">
        <minTTC time="99.40" position="-7.46,-0.21" value="0.84" speed="1.75" />
        <maxDRAC time="99.40" position="-7.46,-0.21" value="1.04" speed="1.75" />
        <PET time="104.80" position="-7.36,1.88" value="3.90" />
        <minDistance time="99.80" position="-7.36,0.35" value="1.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="72.30" end="120.00" ego="car_NE.1" foe="walk_SW.1" equipped="0">
        <minTTC time="92.90" position="6.40,-7.52" value="2.76" speed="4.04" />
        <maxDRAC time="92.90" position="6.40,-7.52" value="0.73" speed="4.04" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="103.10" position="6.40,-7.30" value="5.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="72.70" end="120.00" ego="car_NW.1" foe="walk_NW.5" equipped="0">
        <minTTC time="100.30" position="-7.23,9.39" value="1.21" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.40" position="-7.30,9.11" value="1.03" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="73.70" end="81.80" ego="car_EN.1" foe="walk_NE.7" equipped="0">
        <minTTC time="78.30" position="-7.56,10.35" value="2.37" speed="6.76" />
        <maxDRAC time="78.30" position="-7.56,10.35" value="1.43" speed="6.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.65" position="-7.23,8.96" value="11.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="74.30" end="81.80" ego="car_EN.1" foe="walk_NE.6" equipped="0">
        <minTTC time="78.40" position="-7.93,11.43" value="2.02" speed="6.80" />
        <maxDRAC time="78.40" position="-7.93,11.43" value="1.68" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.70" position="-7.08,9.71" value="10.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="74.70" end="81.70" ego="car_EN.1" foe="walk_NS.3" equipped="0">
        <minTTC time="78.40" position="-8.00,12.48" value="2.21" speed="6.80" />
        <maxDRAC time="78.40" position="-8.00,12.48" value="1.54" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.90" position="-7.64,10.40" value="11.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="74.70" end="120.00" ego="car_NW.1" foe="walk_NW.8" equipped="0">
        <minTTC time="101.60" position="-7.04,10.23" value="1.27" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.20" position="-7.00,9.40" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.10" end="120.00" ego="car_SE.1" foe="walk_SW.15" equipped="0">
        <minTTC time="97.30" position="7.39,-12.33" value="2.35" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.70" position="7.35,-10.38" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.10" end="108.50" ego="car_SW.1" foe="walk_WN.9" equipped="0">
        <minTTC time="99.00" position="-7.36,1.82" value="1.35" speed="3.25" />
        <maxDRAC time="99.00" position="-7.36,1.82" value="1.21" speed="3.25" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.60" position="-7.36,2.65" value="2.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.30" end="120.00" ego="car_NW.1" foe="walk_NE.9" equipped="0">
        <minTTC time="101.40" position="-7.84,11.37" value="2.54" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.10" position="-7.64,10.40" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.70" end="81.90" ego="car_EN.1" foe="walk_NS.2" equipped="0">
        <minTTC time="78.50" position="-8.00,15.92" value="2.66" speed="6.35" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.14" position="-7.86,13.64" value="11.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.10" end="82.10" ego="car_EN.1" foe="walk_NS.1" equipped="0">
        <minTTC time="78.60" position="-8.00,17.62" value="2.41" speed="6.47" />
        <maxDRAC time="78.60" position="-8.00,17.62" value="1.34" speed="6.47" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="79.90" position="-8.00,15.81" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="76.10" end="120.00" ego="car_NW.1" foe="walk_NW.14" equipped="0">
        <minTTC time="103.30" position="-7.05,9.86" value="1.16" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="103.60" position="-7.00,9.45" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.10" end="120.00" ego="car_SE.1" foe="walk_SE.6" equipped="0">
        <minTTC time="103.50" position="7.91,-11.01" value="2.49" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="104.70" position="7.64,-9.34" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.60" end="82.60" ego="car_EN.1" foe="walk_NW.4" equipped="0">
        <minTTC time="78.80" position="-8.00,25.51" value="2.71" speed="6.99" />
        <maxDRAC time="78.80" position="-8.00,25.51" value="1.29" speed="6.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.70" position="-8.00,22.87" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.80" end="97.00" ego="car_NS.1" foe="walk_WE.3" equipped="0">
        <minTTC time="92.80" position="-6.97,-8.64" value="1.95" speed="5.81" />
        <maxDRAC time="92.80" position="-6.97,-8.64" value="1.49" speed="5.81" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="94.40" position="-6.87,-8.64" value="1.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="77.80" end="120.00" ego="car_SE.1" foe="walk_SN.5" equipped="0">
        <minTTC time="104.10" position="7.91,-11.17" value="2.55" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="104.70" position="7.66,-10.34" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="78.20" end="120.00" ego="car_NW.1" foe="walk_WN.6" equipped="0">
        <minTTC time="105.70" position="-6.69,7.35" value="0.00" speed="0.00" />
        <maxDRAC time="94.80" position="-8.64,-0.72" value="0.06" speed="0.99" />
        <PET time="105.70" position="-6.69,7.35" value="0.00" />
        <minDistance time="117.00" position="-6.87,6.72" value="-0.69" />
        <contact time="105.61" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="79.10" end="120.00" ego="car_SE.1" foe="walk_ES.11" equipped="0">
        <minTTC time="101.20" position="7.31,-5.31" value="1.05" speed="0.00" />
        <maxDRAC time="94.80" position="8.64,0.72" value="0.06" speed="0.93" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.05" position="7.61,-6.49" value="0.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="79.10" end="120.00" ego="car_SE.1" foe="walk_SN.15" equipped="0">
        <minTTC time="106.60" position="7.83,-9.40" value="1.88" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="106.80" position="7.80,-9.29" value="1.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="79.20" end="120.00" ego="car_NW.1" foe="walk_WN.7" equipped="0">
        <minTTC time="101.50" position="-6.77,7.26" value="0.00" speed="0.00" />
        <maxDRAC time="94.40" position="-7.36,-1.50" value="0.65" speed="2.79" />
        <PET time="101.50" position="-6.77,7.26" value="0.00" />
        <minDistance time="116.60" position="-6.40,7.36" value="-0.65" />
        <contact time="101.50" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.10" end="118.00" ego="car_SE.1" foe="walk_SE.16" equipped="0">
        <minTTC time="96.90" position="7.05,-9.44" value="1.02" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="97.00" position="7.14,-9.03" value="0.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.20" end="119.50" ego="car_NW.1" foe="walk_WN.9" equipped="0">
        <minTTC time="104.80" position="-7.32,8.62" value="1.21" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.30" position="-7.44,6.39" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.70" end="120.00" ego="car_NW.1" foe="walk_WN.3" equipped="0">
        <minTTC time="102.30" position="-6.73,7.31" value="0.00" speed="0.00" />
        <maxDRAC time="94.80" position="-7.95,-1.42" value="0.14" speed="0.99" />
        <PET time="102.30" position="-6.73,7.31" value="0.00" />
        <minDistance time="116.80" position="-6.40,6.72" value="-0.99" />
        <contact time="102.25" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="82.00" end="120.00" ego="car_SE.1" foe="walk_ES.8" equipped="0">
        <minTTC time="102.90" position="6.62,-7.46" value="0.00" speed="0.00" />
        <maxDRAC time="94.50" position="7.96,1.12" value="0.50" speed="2.28" />
        <PET time="102.90" position="6.62,-7.46" value="0.00" />
        <minDistance time="104.10" position="6.51,-6.88" value="-0.27" />
        <contact time="102.82" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="120.00" ego="car_SE.1" foe="walk_SW.6" equipped="0">
        <minTTC time="111.00" position="7.03,-10.01" value="1.19" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.30" position="7.03,-9.59" value="0.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="120.00" ego="car_WE.2" foe="walk_WN.6" equipped="0">
        <minTTC time="86.60" position="-8.16,-6.89" value="1.16" speed="5.13" />
        <maxDRAC time="86.60" position="-8.16,-6.89" value="2.22" speed="5.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.60" position="-8.80,-6.44" value="2.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.60" end="114.60" ego="car_EN.2" foe="walk_ES.11" equipped="0">
        <minTTC time="86.50" position="9.67,6.93" value="2.84" speed="5.84" />
        <maxDRAC time="86.50" position="9.67,6.93" value="1.03" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.50" position="8.80,6.40" value="8.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.90" end="120.00" ego="car_WS.2" foe="walk_WN.6" equipped="0">
        <minTTC time="85.50" position="-9.69,-7.74" value="2.34" speed="10.76" />
        <maxDRAC time="85.50" position="-9.69,-7.74" value="2.30" speed="10.76" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.60" position="-8.80,-6.44" value="8.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="89.90" ego="car_ES.2" foe="walk_SW.13" equipped="0">
        <minTTC time="86.90" position="-7.36,-6.40" value="0.97" speed="9.86" />
        <maxDRAC time="86.90" position="-7.36,-6.40" value="5.09" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.55" position="-7.36,-6.40" value="5.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="89.90" ego="car_ES.2" foe="walk_SW.7" equipped="0">
        <minTTC time="86.90" position="-6.72,-6.40" value="0.91" speed="9.86" />
        <maxDRAC time="86.90" position="-6.72,-6.40" value="5.39" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.55" position="-6.72,-6.40" value="4.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.10" ego="car_ES.2" foe="walk_WE.0" equipped="0">
        <minTTC time="87.10" position="-6.40,-9.28" value="0.87" speed="9.86" />
        <maxDRAC time="87.10" position="-6.40,-9.28" value="5.65" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.80" position="-6.40,-9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.10" ego="car_ES.2" foe="walk_WE.1" equipped="0">
        <minTTC time="87.00" position="-6.40,-8.00" value="0.89" speed="9.86" />
        <maxDRAC time="87.00" position="-6.40,-8.00" value="5.56" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.67" position="-6.40,-8.00" value="4.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.20" ego="car_ES.2" foe="walk_WE.6" equipped="0">
        <minTTC time="87.00" position="-6.87,-9.24" value="1.00" speed="9.86" />
        <maxDRAC time="87.00" position="-6.87,-9.24" value="4.91" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.22" position="-6.40,-9.92" value="3.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.00" ego="car_ES.2" foe="walk_WN.4" equipped="0">
        <minTTC time="87.00" position="-6.40,-8.64" value="0.93" speed="9.86" />
        <maxDRAC time="87.00" position="-6.40,-8.64" value="5.31" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.14" position="-6.40,-8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.20" ego="car_WN.2" foe="walk_ES.0" equipped="0">
        <minTTC time="87.20" position="6.40,8.00" value="0.94" speed="9.20" />
        <maxDRAC time="87.20" position="6.40,8.00" value="4.90" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.93" position="6.40,8.00" value="4.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.50" ego="car_WN.2" foe="walk_EW.5" equipped="0">
        <minTTC time="87.20" position="6.40,8.64" value="0.98" speed="9.20" />
        <maxDRAC time="87.20" position="6.40,8.64" value="4.67" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.97" position="6.40,8.64" value="4.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.00" end="90.30" ego="car_WN.2" foe="walk_NE.10" equipped="0">
        <minTTC time="87.10" position="6.72,6.40" value="0.96" speed="9.20" />
        <maxDRAC time="87.10" position="6.72,6.40" value="4.78" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.76" position="6.72,6.40" value="4.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="89.90" ego="car_ES.2" foe="walk_WN.1" equipped="0">
        <minTTC time="86.80" position="-8.16,-6.40" value="1.14" speed="9.86" />
        <maxDRAC time="86.80" position="-8.16,-6.40" value="4.33" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.55" position="-8.16,-6.40" value="6.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="89.90" ego="car_ES.2" foe="walk_WN.14" equipped="0">
        <minTTC time="86.80" position="-8.80,-6.40" value="1.19" speed="9.86" />
        <maxDRAC time="86.80" position="-8.80,-6.40" value="4.13" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.56" position="-8.80,-6.40" value="6.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="120.00" ego="car_NW.1" foe="walk_NW.17" equipped="0">
        <minTTC time="104.70" position="-7.68,9.70" value="1.81" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.00" position="-7.61,9.47" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.20" ego="car_WN.2" foe="walk_ES.9" equipped="0">
        <minTTC time="87.00" position="8.16,6.40" value="1.19" speed="9.20" />
        <maxDRAC time="87.00" position="8.16,6.40" value="3.86" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.77" position="8.16,6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.50" ego="car_WN.2" foe="walk_EW.16" equipped="0">
        <minTTC time="87.20" position="6.87,9.03" value="1.05" speed="9.20" />
        <maxDRAC time="87.20" position="6.87,9.03" value="4.38" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.50" position="6.40,9.84" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.50" ego="car_WN.2" foe="walk_EW.6" equipped="0">
        <minTTC time="87.30" position="6.40,9.28" value="0.93" speed="9.19" />
        <maxDRAC time="87.30" position="6.40,9.28" value="4.93" speed="9.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.46" position="6.40,9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="90.20" ego="car_WN.2" foe="walk_NE.8" equipped="0">
        <minTTC time="87.00" position="7.36,6.40" value="1.12" speed="9.20" />
        <maxDRAC time="87.00" position="7.36,6.40" value="4.12" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.76" position="7.36,6.40" value="5.27" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="89.80" ego="car_ES.2" foe="walk_SW.5" equipped="0">
        <minTTC time="86.70" position="-11.83,-7.36" value="1.85" speed="9.87" />
        <maxDRAC time="86.70" position="-11.83,-7.36" value="2.66" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.56" position="-13.02,-7.36" value="10.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="89.90" ego="car_ES.2" foe="walk_WN.6" equipped="0">
        <minTTC time="86.90" position="-8.33,-6.87" value="1.08" speed="9.86" />
        <maxDRAC time="86.90" position="-8.33,-6.87" value="4.58" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.56" position="-8.75,-6.87" value="6.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.40" ego="car_ES.2" foe="walk_WS.11" equipped="0">
        <minTTC time="87.10" position="-7.60,-9.48" value="0.98" speed="9.86" />
        <maxDRAC time="87.10" position="-7.60,-9.48" value="5.06" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.80" position="-7.64,-10.27" value="5.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.20" end="90.90" ego="car_WN.2" foe="walk_EN.4" equipped="0">
        <minTTC time="87.30" position="7.64,9.94" value="1.21" speed="9.19" />
        <maxDRAC time="87.30" position="7.64,9.94" value="3.80" speed="9.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.60" position="8.00,11.75" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="90.10" ego="car_ES.2" foe="walk_WE.10" equipped="0">
        <minTTC time="87.00" position="-8.73,-8.00" value="1.01" speed="9.86" />
        <maxDRAC time="87.00" position="-8.73,-8.00" value="4.87" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.19" position="-7.12,-8.64" value="4.75" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="90.00" ego="car_ES.2" foe="walk_WN.7" equipped="0">
        <minTTC time="86.90" position="-9.49,-7.46" value="1.09" speed="9.86" />
        <maxDRAC time="86.90" position="-9.49,-7.46" value="4.54" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.98" position="-8.16,-6.87" value="6.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.30" end="91.30" ego="car_WN.2" foe="walk_EN.11" equipped="0">
        <minTTC time="87.60" position="8.00,15.68" value="1.47" speed="9.19" />
        <maxDRAC time="87.60" position="8.00,15.68" value="3.12" speed="9.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.90" position="8.00,17.49" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="90.30" ego="car_WN.2" foe="walk_ES.11" equipped="0">
        <minTTC time="87.00" position="9.00,6.73" value="1.12" speed="9.20" />
        <maxDRAC time="87.00" position="9.00,6.73" value="4.09" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.77" position="8.80,6.43" value="6.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="90.40" ego="car_WN.2" foe="walk_EW.4" equipped="0">
        <minTTC time="87.10" position="9.51,7.64" value="1.14" speed="9.20" />
        <maxDRAC time="87.10" position="9.51,7.64" value="4.02" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.48" position="7.97,8.58" value="5.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.50" end="89.90" ego="car_ES.2" foe="walk_WN.9" equipped="0">
        <minTTC time="86.90" position="-11.89,-8.00" value="1.29" speed="9.86" />
        <maxDRAC time="86.90" position="-11.89,-8.00" value="3.82" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.17" position="-10.12,-7.64" value="7.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="89.90" ego="car_ES.2" foe="walk_WN.3" equipped="0">
        <minTTC time="86.80" position="-12.69,-8.00" value="1.44" speed="9.86" />
        <maxDRAC time="86.80" position="-12.69,-8.00" value="3.42" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.19" position="-10.76,-7.89" value="8.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.70" end="90.30" ego="car_WN.2" foe="walk_ES.8" equipped="0">
        <minTTC time="87.00" position="12.92,8.00" value="1.53" speed="9.20" />
        <maxDRAC time="87.00" position="12.92,8.00" value="3.01" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.49" position="10.86,8.00" value="8.56" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="90.00" ego="car_ES.2" foe="walk_WE.3" equipped="0">
        <minTTC time="86.70" position="-15.21,-8.00" value="1.73" speed="9.87" />
        <maxDRAC time="86.70" position="-15.21,-8.00" value="2.85" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.22" position="-13.10,-8.00" value="10.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.80" end="90.30" ego="car_WN.2" foe="walk_EN.9" equipped="0">
        <minTTC time="87.00" position="13.78,8.00" value="1.60" speed="9.20" />
        <maxDRAC time="87.00" position="13.78,8.00" value="2.88" speed="9.20" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.50" position="11.70,8.00" value="9.39" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.20" end="89.80" ego="car_ES.2" foe="walk_WS.16" equipped="0">
        <minTTC time="86.70" position="-20.07,-8.00" value="2.41" speed="9.87" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.28" position="-17.88,-8.00" value="15.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.20" end="90.20" ego="car_WN.2" foe="walk_EW.9" equipped="0">
        <minTTC time="86.80" position="19.10,8.00" value="2.24" speed="9.19" />
        <maxDRAC time="86.80" position="19.10,8.00" value="2.05" speed="9.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.52" position="16.71,8.00" value="14.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.40" end="120.00" ego="car_NW.1" foe="walk_NE.5" equipped="0">
        <minTTC time="114.70" position="-6.59,8.57" value="0.26" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.70" position="-6.59,8.57" value="0.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.40" end="90.20" ego="car_WN.2" foe="walk_EW.15" equipped="0">
        <minTTC time="86.80" position="20.95,8.00" value="2.41" speed="9.19" />
        <maxDRAC time="86.80" position="20.95,8.00" value="1.91" speed="9.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.54" position="18.53,8.00" value="16.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.60" end="91.70" ego="car_ES.2" foe="walk_WS.8" equipped="0">
        <minTTC time="87.60" position="-8.00,-28.69" value="2.53" speed="9.86" />
        <maxDRAC time="87.60" position="-8.00,-28.69" value="1.95" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.70" position="-8.00,-31.61" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="89.70" end="120.00" ego="car_NE.1" foe="walk_SW.16" equipped="0">
        <minTTC time="99.60" position="8.00,-4.22" value="1.24" speed="3.15" />
        <maxDRAC time="99.60" position="8.00,-4.22" value="1.27" speed="3.15" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="102.47" position="8.00,-0.23" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.10" end="120.00" ego="car_NW.1" foe="walk_NW.18" equipped="0">
        <minTTC time="105.30" position="-7.39,10.68" value="1.81" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.60" position="-7.11,10.26" value="1.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.80" end="120.00" ego="car_NS.2" foe="walk_WN.14" equipped="0">
        <minTTC time="107.20" position="-7.08,9.11" value="2.92" speed="0.00" />
        <maxDRAC time="102.10" position="-8.60,2.44" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="109.90" position="-7.36,13.04" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.80" end="120.00" ego="car_SN.2" foe="walk_ES.9" equipped="0">
        <minTTC time="104.00" position="7.08,-9.12" value="2.91" speed="0.00" />
        <maxDRAC time="96.20" position="7.66,0.24" value="0.14" speed="1.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="106.70" position="7.36,-13.05" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.30" end="119.30" ego="car_NE.1" foe="walk_SE.11" equipped="0">
        <minTTC time="99.50" position="7.78,-8.40" value="2.49" speed="3.24" />
        <maxDRAC time="99.50" position="7.78,-8.40" value="0.65" speed="3.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.10" position="9.01,-7.16" value="6.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.40" end="120.00" ego="car_SN.2" foe="walk_ES.11" equipped="0">
        <minTTC time="104.60" position="7.09,-9.10" value="2.93" speed="0.00" />
        <maxDRAC time="96.90" position="7.64,0.67" value="0.04" speed="0.60" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.30" position="7.36,-13.03" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.50" end="120.00" ego="car_NE.1" foe="walk_SW.15" equipped="0">
        <minTTC time="99.30" position="7.68,-9.55" value="2.77" speed="2.85" />
        <maxDRAC time="92.80" position="8.00,-18.58" value="0.58" speed="4.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="106.66" position="9.28,-0.23" value="3.28" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.90" end="119.80" ego="car_NS.2" foe="walk_WN.9" equipped="0">
        <minTTC time="105.60" position="-7.01,9.60" value="2.41" speed="0.00" />
        <maxDRAC time="96.80" position="-7.88,-1.11" value="0.05" speed="0.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="108.30" position="-7.36,12.97" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="92.00" end="120.00" ego="car_SE.1" foe="walk_ES.4" equipped="0">
        <minTTC time="114.60" position="6.93,-8.64" value="0.41" speed="0.00" />
        <maxDRAC time="94.50" position="18.37,8.00" value="0.17" speed="2.28" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="115.70" position="6.87,-8.00" value="0.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.10" end="120.00" ego="car_NW.1" foe="walk_WN.13" equipped="0">
        <minTTC time="94.60" position="-23.76,-8.00" value="9.68" speed="1.89" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="116.60" position="-8.00,6.22" value="1.20" />
        <minDistance time="116.60" position="-7.84,7.65" value="0.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="94.40" end="120.00" ego="car_SE.1" foe="walk_ES.16" equipped="0">
        <minTTC time="118.00" position="7.96,-2.97" value="2.81" speed="0.00" />
        <maxDRAC time="118.00" position="7.96,-2.97" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.67,-5.75" value="1.29" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_NS.2" foe="walk_WN.19" equipped="0">
        <minTTC time="108.40" position="-7.06,9.16" value="2.88" speed="0.00" />
        <maxDRAC time="105.40" position="-7.98,5.41" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.10" position="-7.36,13.09" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="108.60" ego="car_SW.1" foe="walk_WN.19" equipped="0">
        <minTTC time="99.60" position="-7.36,-2.65" value="2.57" speed="0.85" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="104.80" position="-7.36,1.94" value="1.90" />
        <minDistance time="101.67" position="-7.36,0.23" value="1.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.80" end="120.00" ego="car_SE.1" foe="walk_SE.18" equipped="0">
        <minTTC time="116.70" position="7.38,-9.46" value="1.40" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.80" position="7.36,-9.27" value="1.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.20" end="119.50" ego="car_SW.2" foe="walk_NW.18" equipped="0">
        <minTTC time="107.80" position="-8.77,8.30" value="2.70" speed="3.27" />
        <maxDRAC time="107.80" position="-8.77,8.30" value="0.61" speed="3.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.50" position="-20.39,8.00" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="98.80" end="120.00" ego="car_SE.1" foe="walk_SN.9" equipped="0">
        <minTTC time="118.30" position="7.06,-9.41" value="1.03" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="118.40" position="7.09,-9.10" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="99.40" end="120.00" ego="car_SE.1" foe="walk_SE.19" equipped="0">
        <minTTC time="117.50" position="7.72,-11.38" value="2.41" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.00" position="7.60,-9.48" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="102.40" end="120.00" ego="car_SE.1" foe="walk_SW.8" equipped="0">
        <minTTC time="119.90" position="7.40,-12.14" value="2.30" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.36,-12.00" value="2.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="103.20" end="120.00" ego="car_SE.1" foe="walk_SW.9" equipped="0">
        <minTTC time="120.00" position="7.68,-13.14" value="2.94" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.68,-13.14" value="3.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="105.10" end="120.00" ego="car_SE.1" foe="walk_SE.21" equipped="0">
        <minTTC time="115.90" position="7.05,-9.71" value="1.11" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.10" position="7.00,-9.43" value="0.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="107.20" end="120.00" ego="car_NS.2" foe="walk_WN.8" equipped="0">
        <minTTC time="118.90" position="-9.91,-7.00" value="2.97" speed="5.07" />
        <maxDRAC time="118.30" position="-10.75,-7.36" value="0.52" speed="3.91" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-8.56,-6.59" value="5.29" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="110.10" end="120.00" ego="car_SE.1" foe="walk_SE.22" equipped="0">
        <minTTC time="118.50" position="7.91,-10.84" value="2.44" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.60" position="7.59,-9.49" value="1.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="110.10" end="120.00" ego="car_SE.1" foe="walk_SN.22" equipped="0">
        <minTTC time="114.30" position="7.94,-11.12" value="2.57" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.90" position="7.68,-10.29" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
