<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="2.90" end="65.60" ego="car_WN.0" foe="walk_WN.0" equipped="1">
        <minTTC time="51.10" position="2.08,8.00" value="0.56" speed="4.29" />
        <maxDRAC time="51.10" position="2.08,8.00" value="3.81" speed="4.29" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.50" position="2.63,8.00" value="1.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.00" end="74.40" ego="car_EN.0" foe="walk_WN.0" equipped="1">
        <minTTC time="47.00" position="-3.62,8.00" value="2.33" speed="3.26" />
        <maxDRAC time="47.00" position="-3.62,8.00" value="0.70" speed="3.26" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54.56" position="6.88,8.00" value="1.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.40" end="10.40" ego="car_NW.0" foe="walk_WN.0" equipped="1">
        <minTTC time="6.80" position="-11.02,-8.00" value="2.28" speed="6.64" />
        <maxDRAC time="6.80" position="-11.02,-8.00" value="1.46" speed="6.64" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="8.20" position="-9.04,-7.41" value="11.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.10" end="53.00" ego="car_WS.0" foe="walk_WN.2" equipped="1">
        <minTTC time="49.50" position="-1.19,-9.28" value="0.96" speed="6.71" />
        <maxDRAC time="49.50" position="-1.19,-9.28" value="3.51" speed="6.71" />
        <PET time="50.00" position="-4.11,-9.28" value="2.60" />
        <minDistance time="23.10" position="-21.85,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="10.20" end="52.80" ego="car_WS.0" foe="walk_WE.2" equipped="1">
        <minTTC time="49.40" position="-0.47,-8.00" value="1.11" speed="6.71" />
        <maxDRAC time="49.40" position="-0.47,-8.00" value="3.03" speed="6.71" />
        <PET time="49.80" position="-4.36,-8.00" value="3.20" />
        <minDistance time="28.80" position="-21.88,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="18.30" end="63.80" ego="car_WN.0" foe="walk_NE.3" equipped="1">
        <minTTC time="51.20" position="2.22,8.64" value="0.63" speed="4.19" />
        <maxDRAC time="51.20" position="2.22,8.64" value="3.34" speed="4.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.57" position="2.73,8.64" value="1.61" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="18.70" end="76.60" ego="car_EN.0" foe="walk_NE.3" equipped="1">
        <minTTC time="55.70" position="7.56,7.90" value="1.55" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.00" position="9.16,7.06" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="20.10" end="53.00" ego="car_WS.0" foe="walk_SW.3" equipped="1">
        <minTTC time="49.50" position="0.49,-8.64" value="0.81" speed="6.71" />
        <maxDRAC time="49.50" position="0.49,-8.64" value="4.13" speed="6.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.59" position="-0.05,-8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="21.00" end="52.60" ego="car_WS.0" foe="walk_SN.0" equipped="1">
        <minTTC time="49.10" position="8.64,-6.40" value="2.61" speed="6.33" />
        <maxDRAC time="49.10" position="8.64,-6.40" value="1.21" speed="6.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="49.95" position="8.64,-6.40" value="12.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="24.30" end="81.10" ego="car_EW.0" foe="walk_NE.3" equipped="1">
        <minTTC time="57.00" position="9.16,7.06" value="2.88" speed="0.00" />
        <maxDRAC time="55.80" position="7.68,7.82" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.40" position="16.85,7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="52.90" ego="car_WS.0" foe="walk_WE.5" equipped="1">
        <minTTC time="49.50" position="-0.33,-9.28" value="1.10" speed="6.71" />
        <maxDRAC time="49.50" position="-0.33,-9.28" value="3.05" speed="6.71" />
        <PET time="50.00" position="-4.08,-9.28" value="3.20" />
        <minDistance time="27.00" position="-21.91,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.10" end="52.90" ego="car_WS.0" foe="walk_WN.5" equipped="1">
        <minTTC time="49.40" position="-1.33,-8.00" value="0.96" speed="6.71" />
        <maxDRAC time="49.40" position="-1.33,-8.00" value="3.51" speed="6.71" />
        <PET time="49.80" position="-4.39,-8.00" value="2.60" />
        <minDistance time="28.10" position="-21.89,-8.00" value="2.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.60" end="63.80" ego="car_WN.0" foe="walk_NE.2" equipped="1">
        <minTTC time="51.40" position="2.13,7.36" value="0.19" speed="2.18" />
        <maxDRAC time="51.20" position="2.13,7.36" value="8.15" speed="4.19" />
        <PET time="51.50" position="1.38,7.36" value="0.90" />
        <minDistance time="51.60" position="2.13,7.44" value="0.26" />
        <brakeActivations value="1" times="51.15" />
    </conflict>
    <conflict begin="26.90" end="76.90" ego="car_EN.0" foe="walk_NE.2" equipped="1">
        <minTTC time="46.90" position="-3.76,7.36" value="2.03" speed="4.10" />
        <maxDRAC time="46.90" position="-3.76,7.36" value="1.01" speed="4.10" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.40" position="9.40,7.00" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="30.00" end="52.90" ego="car_WS.0" foe="walk_SW.0" equipped="1">
        <minTTC time="49.40" position="0.63,-7.36" value="0.85" speed="6.71" />
        <maxDRAC time="49.40" position="0.63,-7.36" value="3.96" speed="6.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.46" position="0.13,-7.34" value="4.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.30" end="76.30" ego="car_EN.0" foe="walk_EN.2" equipped="1">
        <minTTC time="54.20" position="10.70,7.39" value="1.82" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54.70" position="10.01,7.02" value="1.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.40" end="63.90" ego="car_WN.0" foe="walk_NE.0" equipped="1">
        <minTTC time="51.40" position="-0.30,8.64" value="0.69" speed="2.18" />
        <maxDRAC time="51.50" position="-0.16,8.64" value="0.59" speed="1.16" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.94" position="0.44,8.64" value="0.89" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.50" end="81.40" ego="car_EW.0" foe="walk_NE.2" equipped="1">
        <minTTC time="57.30" position="9.09,7.10" value="2.94" speed="0.00" />
        <maxDRAC time="54.30" position="5.33,7.96" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="62.80" position="16.90,7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.70" end="78.20" ego="car_EN.0" foe="walk_NE.0" equipped="1">
        <minTTC time="57.30" position="7.54,7.93" value="1.59" speed="0.00" />
        <maxDRAC time="47.10" position="-6.28,8.64" value="0.31" speed="2.25" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="58.60" position="9.13,7.07" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="77.00" ego="car_EN.0" foe="walk_EW.7" equipped="1">
        <minTTC time="50.20" position="13.56,7.37" value="2.73" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="52.50" position="10.36,7.01" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.70" end="52.60" ego="car_WS.0" foe="walk_SN.7" equipped="1">
        <minTTC time="49.10" position="8.00,-6.40" value="2.51" speed="6.33" />
        <maxDRAC time="49.10" position="8.00,-6.40" value="1.26" speed="6.33" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.41" position="8.00,-6.40" value="12.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="38.30" end="82.70" ego="car_EW.0" foe="walk_NE.0" equipped="1">
        <minTTC time="58.60" position="9.13,7.07" value="2.90" speed="0.00" />
        <maxDRAC time="54.30" position="3.73,8.59" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.00" position="16.82,7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.10" end="120.00" ego="car_EN.0" foe="walk_NE.8" equipped="1">
        <minTTC time="64.60" position="7.55,6.59" value="0.00" speed="0.00" />
        <maxDRAC time="47.00" position="-8.00,15.63" value="0.35" speed="3.26" />
        <PET time="64.60" position="7.55,6.59" value="0.00" />
        <minDistance time="73.20" position="7.36,6.40" value="-0.33" />
        <contact time="64.54" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="1" times="73.13" />
    </conflict>
    <conflict begin="40.10" end="64.20" ego="car_WN.0" foe="walk_NE.8" equipped="1">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="60.00" position="2.15,8.00" value="1.20" />
        <minDistance time="57.57" position="0.44,8.00" value="0.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="40.80" end="87.40" ego="car_EN.0" foe="walk_EW.0" equipped="1">
        <minTTC time="62.40" position="11.12,7.39" value="1.96" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="63.00" position="10.29,7.04" value="1.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.60" end="52.60" ego="car_WS.0" foe="walk_SE.4" equipped="1">
        <minTTC time="49.20" position="7.36,-10.70" value="2.25" speed="6.59" />
        <maxDRAC time="49.20" position="7.36,-10.70" value="1.47" speed="6.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.08" position="7.00,-9.48" value="10.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="42.70" end="120.00" ego="car_EN.0" foe="walk_ES.2" equipped="1">
        <minTTC time="64.70" position="10.52,7.39" value="1.75" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.80" position="10.38,7.01" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.20" end="68.50" ego="car_SN.1" foe="walk_SW.0" equipped="1">
        <minTTC time="45.30" position="6.33,-8.00" value="1.81" speed="1.84" />
        <maxDRAC time="45.30" position="6.33,-8.00" value="0.51" speed="1.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.45" position="6.12,-7.93" value="3.30" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.20" end="68.70" ego="car_SN.1" foe="walk_SW.3" equipped="1">
        <minTTC time="45.30" position="6.33,-8.64" value="1.46" speed="1.84" />
        <maxDRAC time="45.30" position="6.33,-8.64" value="0.63" speed="1.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.90" position="5.50,-8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.30" end="70.50" ego="car_NE.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.40" position="-5.85,8.64" value="2.34" speed="1.98" />
        <maxDRAC time="45.50" position="-5.71,8.64" value="0.18" speed="0.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="70.80" ego="car_NE.1" foe="walk_NE.2" equipped="1">
        <minTTC time="45.40" position="-5.85,7.36" value="2.34" speed="1.98" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="77.40" ego="car_NE.1" foe="walk_WN.0" equipped="1">
        <minTTC time="45.40" position="-5.85,8.00" value="2.34" speed="1.98" />
        <maxDRAC time="45.50" position="-5.71,8.00" value="0.14" speed="0.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.00" position="-2.23,8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="68.50" ego="car_NS.1" foe="walk_NE.2" equipped="1">
        <minTTC time="45.10" position="-6.26,7.36" value="0.95" speed="5.59" />
        <maxDRAC time="45.10" position="-6.26,7.36" value="2.93" speed="5.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,7.36" value="3.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="68.20" ego="car_NS.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.10" position="-6.26,8.64" value="0.73" speed="5.59" />
        <maxDRAC time="45.10" position="-6.26,8.64" value="3.85" speed="5.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,8.64" value="2.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.40" end="76.50" ego="car_NS.1" foe="walk_WN.0" equipped="1">
        <minTTC time="45.10" position="-6.26,8.00" value="0.84" speed="5.59" />
        <maxDRAC time="45.10" position="-6.26,8.00" value="3.32" speed="5.59" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.70" position="-5.43,8.00" value="3.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.80" end="120.00" ego="car_WS.1" foe="walk_WN.4" equipped="1">
        <minTTC time="71.70" position="-10.43,-7.58" value="1.94" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="71.80" position="-10.29,-7.25" value="1.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="48.40" ego="car_SW.1" foe="walk_NE.2" equipped="1">
        <minTTC time="45.40" position="-5.85,7.36" value="1.15" speed="9.71" />
        <maxDRAC time="45.40" position="-5.85,7.36" value="4.23" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.16" position="-4.80,7.36" value="5.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="48.90" ego="car_SW.1" foe="walk_NS.0" equipped="1">
        <minTTC time="45.80" position="-8.64,6.40" value="0.91" speed="9.71" />
        <maxDRAC time="45.80" position="-8.64,6.40" value="5.36" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.49" position="-8.64,6.40" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="43.90" end="48.40" ego="car_SW.1" foe="walk_WN.0" equipped="1">
        <minTTC time="45.40" position="-5.85,8.00" value="1.21" speed="9.71" />
        <maxDRAC time="45.40" position="-5.85,8.00" value="4.02" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.16" position="-4.79,8.00" value="6.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.00" end="48.40" ego="car_SW.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.40" position="-5.85,8.64" value="1.26" speed="9.71" />
        <maxDRAC time="45.40" position="-5.85,8.64" value="3.84" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.16" position="-4.79,8.64" value="6.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="53.20" ego="car_SN.1" foe="walk_EN.3" equipped="1">
        <minTTC time="44.70" position="9.37,7.00" value="2.67" speed="7.96" />
        <maxDRAC time="44.70" position="9.37,7.00" value="1.49" speed="7.96" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.40" position="8.62,8.01" value="19.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="64.10" ego="car_SN.1" foe="walk_EW.2" equipped="1">
        <minTTC time="44.50" position="8.96,7.88" value="2.57" speed="10.00" />
        <maxDRAC time="44.60" position="8.84,7.94" value="1.62" speed="8.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="45.40" position="7.85,8.45" value="19.78" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.10" end="48.90" ego="car_SW.1" foe="walk_NS.7" equipped="1">
        <minTTC time="45.80" position="-8.47,7.82" value="0.95" speed="9.71" />
        <maxDRAC time="45.80" position="-8.47,7.82" value="5.09" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.51" position="-8.60,6.87" value="4.48" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="63.30" ego="car_EN.1" foe="walk_EN.3" equipped="1">
        <minTTC time="44.40" position="9.78,7.05" value="2.44" speed="12.75" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.00" position="8.00,13.94" value="14.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="48.50" ego="car_SW.1" foe="walk_NE.0" equipped="1">
        <minTTC time="45.60" position="-6.99,9.86" value="1.14" speed="9.71" />
        <maxDRAC time="45.60" position="-6.99,9.86" value="4.28" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.60" position="-6.58,8.53" value="6.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.20" end="49.00" ego="car_SW.1" foe="walk_NW.0" equipped="1">
        <minTTC time="45.60" position="-7.29,10.60" value="1.20" speed="9.71" />
        <maxDRAC time="45.60" position="-7.29,10.60" value="4.04" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.92" position="-7.41,8.76" value="6.59" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="48.90" ego="car_SW.1" foe="walk_NW.7" equipped="1">
        <minTTC time="45.60" position="-7.62,11.46" value="1.31" speed="9.71" />
        <maxDRAC time="45.50" position="-7.68,11.59" value="3.50" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="46.88" position="-7.00,9.68" value="7.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.30" end="64.10" ego="car_WN.0" foe="walk_ES.5" equipped="1">
        <minTTC time="50.60" position="8.78,8.69" value="2.38" speed="3.31" />
        <maxDRAC time="48.20" position="11.59,8.00" value="1.01" speed="4.92" />
        <PET time="60.40" position="0.57,9.28" value="4.10" />
        <minDistance time="56.39" position="0.44,9.28" value="1.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.50" end="68.40" ego="car_ES.1" foe="walk_SW.7" equipped="1">
        <minTTC time="60.30" position="-1.20,-6.72" value="0.62" speed="3.62" />
        <maxDRAC time="60.30" position="-1.20,-6.72" value="2.92" speed="3.62" />
        <PET time="64.50" position="-2.04,-6.72" value="3.60" />
        <minDistance time="60.60" position="-1.62,-6.72" value="1.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.50" end="50.20" ego="car_SW.1" foe="walk_NW.3" equipped="1">
        <minTTC time="46.30" position="-23.56,7.36" value="2.05" speed="9.70" />
        <maxDRAC time="46.30" position="-23.56,7.36" value="2.37" speed="9.70" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.10" position="-26.06,7.36" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="48.70" ego="car_SW.1" foe="walk_NE.8" equipped="1">
        <minTTC time="45.40" position="-8.00,17.85" value="2.02" speed="9.71" />
        <maxDRAC time="45.40" position="-8.00,17.85" value="2.40" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.01" position="-8.00,15.61" value="13.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="44.80" end="50.30" ego="car_SW.1" foe="walk_NW.2" equipped="1">
        <minTTC time="46.30" position="-25.31,8.00" value="2.27" speed="9.70" />
        <maxDRAC time="46.30" position="-25.31,8.00" value="2.14" speed="9.70" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.20" position="-27.95,8.00" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="65.50" ego="car_NW.1" foe="walk_NW.0" equipped="1">
        <minTTC time="46.50" position="-7.04,9.45" value="2.41" speed="6.94" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.30" position="-7.79,8.39" value="9.74" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="67.50" ego="car_SE.1" foe="walk_SW.3" equipped="1">
        <minTTC time="45.50" position="6.05,-8.64" value="1.56" speed="13.95" />
        <maxDRAC time="45.30" position="6.33,-8.64" value="4.87" speed="15.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.40" position="3.41,-8.64" value="9.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.00" end="48.60" ego="car_SW.1" foe="walk_NS.4" equipped="1">
        <minTTC time="45.40" position="-8.00,20.30" value="2.23" speed="9.71" />
        <maxDRAC time="45.40" position="-8.00,20.30" value="2.17" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.04" position="-8.00,18.02" value="15.66" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="120.00" ego="car_EN.0" foe="walk_ES.9" equipped="1">
        <minTTC time="62.80" position="8.16,6.49" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="62.80" position="8.16,6.49" value="0.00" />
        <minDistance time="73.20" position="8.16,6.40" value="-0.10" />
        <contact time="62.78" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="68.60" ego="car_NW.1" foe="walk_NE.0" equipped="1">
        <minTTC time="46.70" position="-6.83,8.80" value="2.04" speed="5.44" />
        <maxDRAC time="46.50" position="-6.62,8.66" value="1.57" speed="6.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.70" position="-5.44,8.64" value="9.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.10" end="67.20" ego="car_SE.1" foe="walk_SW.0" equipped="1">
        <minTTC time="45.30" position="6.33,-8.00" value="1.63" speed="15.50" />
        <maxDRAC time="45.30" position="6.33,-8.00" value="4.75" speed="15.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.40" position="3.41,-7.36" value="10.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.20" end="67.00" ego="car_NW.1" foe="walk_NE.3" equipped="1">
        <minTTC time="45.20" position="-6.12,8.64" value="1.65" speed="16.99" />
        <maxDRAC time="45.20" position="-6.12,8.64" value="5.13" speed="16.99" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="47.50" position="-2.93,8.64" value="9.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.40" end="50.50" ego="car_SW.1" foe="walk_NW.1" equipped="1">
        <minTTC time="46.40" position="-29.24,8.00" value="2.60" speed="9.71" />
        <maxDRAC time="46.40" position="-29.24,8.00" value="1.87" speed="9.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="48.60" position="-32.30,8.00" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="45.50" end="52.90" ego="car_WS.0" foe="walk_SW.7" equipped="1">
        <minTTC time="49.40" position="8.00,-14.41" value="2.24" speed="6.71" />
        <maxDRAC time="49.40" position="8.00,-14.41" value="1.50" speed="6.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.92" position="7.74,-12.30" value="11.55" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.00" end="58.60" ego="car_ES.0" foe="walk_WE.7" equipped="1">
        <minTTC time="54.50" position="-6.55,-9.28" value="1.49" speed="3.86" />
        <maxDRAC time="47.90" position="-15.48,-8.00" value="1.24" speed="6.32" />
        <PET time="58.20" position="-2.31,-9.28" value="2.20" />
        <minDistance time="56.10" position="-5.23,-9.28" value="2.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.40" end="64.30" ego="car_WN.0" foe="walk_EW.7" equipped="1">
        <minTTC time="48.10" position="16.48,8.00" value="2.76" speed="5.93" />
        <maxDRAC time="48.10" position="16.48,8.00" value="1.07" speed="5.93" />
        <PET time="60.40" position="0.60,9.28" value="0.70" />
        <minDistance time="60.24" position="-0.16,9.28" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="46.80" end="53.10" ego="car_WS.0" foe="walk_SN.1" equipped="1">
        <minTTC time="49.50" position="8.00,-17.58" value="2.34" speed="6.71" />
        <maxDRAC time="49.50" position="8.00,-17.58" value="1.43" speed="6.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="50.90" position="8.00,-15.63" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.30" end="53.20" ego="car_WS.0" foe="walk_SE.2" equipped="1">
        <minTTC time="49.60" position="8.00,-19.44" value="2.39" speed="6.71" />
        <maxDRAC time="49.60" position="8.00,-19.44" value="1.40" speed="6.71" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.10" position="8.00,-17.36" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="47.50" end="91.20" ego="car_EN.0" foe="walk_EW.3" equipped="1">
        <minTTC time="66.30" position="10.40,7.53" value="1.88" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="66.40" position="10.26,7.22" value="1.27" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.40" end="53.70" ego="car_WS.0" foe="walk_SN.4" equipped="1">
        <minTTC time="49.70" position="8.00,-25.44" value="2.97" speed="6.71" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="51.70" position="8.00,-22.66" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="48.50" end="55.50" ego="car_WE.1" foe="walk_SE.4" equipped="1">
        <minTTC time="52.10" position="9.00,-7.17" value="1.41" speed="9.42" />
        <maxDRAC time="51.20" position="8.12,-8.06" value="1.62" speed="7.65" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="53.20" position="10.79,-7.36" value="1.57" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.00" end="68.50" ego="car_ES.1" foe="walk_WE.4" equipped="1">
        <minTTC time="60.30" position="-3.34,-8.00" value="0.92" speed="3.62" />
        <maxDRAC time="60.30" position="-3.34,-8.00" value="1.97" speed="3.62" />
        <PET time="64.70" position="-0.28,-8.00" value="2.20" />
        <minDistance time="62.54" position="-0.23,-8.00" value="2.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="120.00" ego="car_EN.0" foe="walk_ES.1" equipped="1">
        <minTTC time="67.80" position="10.49,7.38" value="1.73" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="67.90" position="10.36,7.02" value="1.11" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.10" end="77.10" ego="car_WS.1" foe="walk_SW.0" equipped="1">
        <minTTC time="57.40" position="-8.80,-6.52" value="0.74" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.40" position="-8.80,-6.52" value="0.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="49.20" end="77.10" ego="car_WS.1" foe="walk_SW.3" equipped="1">
        <minTTC time="57.50" position="-9.25,-7.30" value="1.43" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="57.90" position="-9.87,-7.04" value="0.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="50.10" end="120.00" ego="car_EN.0" foe="walk_NE.10" equipped="1">
        <minTTC time="75.10" position="7.00,6.81" value="0.00" speed="0.00" />
        <maxDRAC time="69.50" position="3.59,7.94" value="0.00" speed="0.00" />
        <PET time="75.10" position="7.00,6.81" value="0.00" />
        <minDistance time="75.30" position="6.89,6.53" value="-0.28" />
        <contact time="75.05" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.20" end="120.00" ego="car_WS.1" foe="walk_SN.7" equipped="1">
        <minTTC time="53.20" position="8.00,-6.40" value="2.69" speed="6.01" />
        <maxDRAC time="53.20" position="8.00,-6.40" value="1.12" speed="6.01" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.10" position="8.00,-6.40" value="14.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.30" end="120.00" ego="car_WS.1" foe="walk_SN.0" equipped="1">
        <minTTC time="53.20" position="8.64,-6.40" value="2.79" speed="6.01" />
        <maxDRAC time="53.20" position="8.64,-6.40" value="1.07" speed="6.01" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="64.10" position="8.64,-6.40" value="14.90" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="51.30" end="120.00" ego="car_WS.1" foe="walk_SW.7" equipped="1">
        <minTTC time="64.30" position="-6.76,-6.72" value="0.00" speed="0.00" />
        <maxDRAC time="52.80" position="7.85,-9.53" value="1.15" speed="6.56" />
        <PET time="64.30" position="-6.76,-6.72" value="0.00" />
        <minDistance time="65.80" position="-7.15,-5.98" value="-0.69" />
        <contact time="64.22" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="1" times="63.98" />
    </conflict>
    <conflict begin="52.00" end="80.50" ego="car_WN.1" foe="walk_EW.0" equipped="1">
        <minTTC time="63.50" position="9.59,7.32" value="2.88" speed="2.72" />
        <maxDRAC time="63.50" position="9.59,7.32" value="0.47" speed="2.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="70.41" position="0.23,8.64" value="2.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.40" end="120.00" ego="car_EN.0" foe="walk_EW.5" equipped="1">
        <minTTC time="69.60" position="12.62,7.41" value="2.47" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="71.20" position="10.40,7.00" value="1.10" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="52.70" end="97.90" ego="car_WS.1" foe="walk_SW.4" equipped="1">
        <minTTC time="77.20" position="-7.44,-7.07" value="0.44" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="78.30" position="-8.86,-6.49" value="0.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="53.70" end="120.00" ego="car_EN.0" foe="walk_ES.0" equipped="1">
        <minTTC time="73.00" position="9.74,7.01" value="1.08" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="73.00" position="9.74,7.01" value="0.93" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54.30" end="120.00" ego="car_EN.0" foe="walk_EW.6" equipped="1">
        <minTTC time="72.50" position="11.30,7.98" value="2.67" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="73.90" position="9.46,7.62" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="68.50" ego="car_ES.1" foe="walk_WE.11" equipped="1">
        <minTTC time="60.30" position="-4.09,-9.28" value="1.26" speed="3.62" />
        <maxDRAC time="60.30" position="-4.09,-9.28" value="1.44" speed="3.62" />
        <PET time="65.10" position="-0.48,-9.28" value="2.20" />
        <minDistance time="64.60" position="1.88,-9.35" value="2.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="104.50" ego="car_WS.1" foe="walk_SW.5" equipped="1">
        <minTTC time="84.00" position="-8.12,-6.87" value="1.29" speed="0.00" />
        <maxDRAC time="80.10" position="-4.09,-7.95" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="84.00" position="-8.12,-6.87" value="0.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="55.10" end="80.10" ego="car_WS.1" foe="walk_WE.11" equipped="1">
        <minTTC time="55.80" position="-9.99,-7.48" value="1.68" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="55.90" position="-9.85,-7.49" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="56.70" end="120.00" ego="car_WS.1" foe="walk_WN.1" equipped="1">
        <minTTC time="77.30" position="-8.16,-6.48" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="77.30" position="-8.16,-6.48" value="0.00" />
        <minDistance time="77.40" position="-8.16,-6.40" value="-0.10" />
        <contact time="77.28" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="58.90" end="120.00" ego="car_WS.1" foe="walk_WE.1" equipped="1">
        <minTTC time="76.90" position="-11.45,-7.21" value="1.86" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="78.40" position="-9.19,-7.04" value="0.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.50" end="81.00" ego="car_WN.1" foe="walk_EW.6" equipped="1">
        <minTTC time="76.30" position="7.00,8.45" value="2.62" speed="1.66" />
        <maxDRAC time="76.30" position="7.00,8.45" value="0.32" speed="1.66" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="78.24" position="6.40,9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="60.60" end="120.00" ego="car_WS.1" foe="walk_WE.0" equipped="1">
        <minTTC time="80.10" position="-9.45,-7.26" value="1.26" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="80.60" position="-8.64,-7.33" value="0.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="63.50" end="120.00" ego="car_WS.1" foe="walk_WE.6" equipped="1">
        <minTTC time="82.70" position="-9.90,-7.03" value="1.15" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="83.10" position="-9.16,-7.06" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.10" end="120.00" ego="car_WS.1" foe="walk_SW.13" equipped="1">
        <minTTC time="81.80" position="-7.35,-6.68" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="81.80" position="-7.35,-6.68" value="0.00" />
        <minDistance time="82.70" position="-7.36,-6.40" value="-0.33" />
        <contact time="81.70" speed="0.00" sumoTime="NA" sumoSpeed="NA" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="65.30" end="105.90" ego="car_EN.0" foe="walk_EN.4" equipped="1">
        <minTTC time="82.80" position="12.25,7.97" value="2.97" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="84.90" position="9.50,7.58" value="1.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="66.20" end="120.00" ego="car_WS.1" foe="walk_WN.6" equipped="1">
        <minTTC time="86.60" position="-8.16,-6.89" value="0.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.70" position="-8.20,-6.87" value="0.36" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="66.50" end="120.00" ego="car_WS.1" foe="walk_WE.10" equipped="1">
        <minTTC time="86.30" position="-9.50,-7.65" value="1.71" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.40" position="-9.47,-7.62" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.10" end="120.00" ego="car_EN.0" foe="walk_ES.11" equipped="1">
        <minTTC time="87.70" position="8.80,6.49" value="0.12" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.80" position="8.80,6.40" value="0.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.20" end="120.00" ego="car_WS.1" foe="walk_WN.7" equipped="1">
        <minTTC time="87.80" position="-8.16,-6.90" value="0.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.90" position="-8.16,-6.87" value="0.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="67.50" end="120.00" ego="car_EN.0" foe="walk_EW.4" equipped="1">
        <minTTC time="85.80" position="11.11,7.41" value="1.97" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.40" position="10.40,7.30" value="1.39" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.00" end="120.00" ego="car_NE.1" foe="walk_SW.2" equipped="1">
        <minTTC time="93.00" position="6.40,-8.16" value="1.96" speed="5.94" />
        <maxDRAC time="93.00" position="6.40,-8.16" value="1.51" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.40,-8.16" value="6.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.20" end="120.00" ego="car_WS.1" foe="walk_WN.9" equipped="1">
        <minTTC time="89.10" position="-8.80,-7.33" value="1.27" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.20" position="-8.88,-6.69" value="0.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="69.70" end="120.00" ego="car_WS.1" foe="walk_WN.3" equipped="1">
        <minTTC time="89.30" position="-9.17,-7.45" value="1.54" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.40" position="-9.32,-6.82" value="0.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.00" end="120.00" ego="car_EN.0" foe="walk_ES.8" equipped="1">
        <minTTC time="90.30" position="8.33,7.19" value="0.91" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.40" position="8.17,6.87" value="0.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.10" end="120.00" ego="car_NE.1" foe="walk_SW.14" equipped="1">
        <minTTC time="93.00" position="6.40,-8.80" value="2.06" speed="5.94" />
        <maxDRAC time="93.00" position="6.40,-8.80" value="1.44" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.40,-8.80" value="6.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.10" end="120.00" ego="car_WS.1" foe="walk_WN.14" equipped="1">
        <minTTC time="83.20" position="-8.66,-6.46" value="0.09" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="83.30" position="-8.72,-6.40" value="0.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="70.60" end="111.20" ego="car_EN.0" foe="walk_EN.9" equipped="1">
        <minTTC time="89.60" position="10.17,7.21" value="1.44" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.70" position="10.03,7.21" value="1.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="71.40" end="120.00" ego="car_WS.1" foe="walk_WE.3" equipped="1">
        <minTTC time="88.80" position="-12.29,-7.81" value="2.80" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="93.60" position="-6.87,-8.00" value="1.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="72.90" end="120.00" ego="car_NE.1" foe="walk_SW.1" equipped="1">
        <minTTC time="93.00" position="6.40,-7.52" value="1.86" speed="5.94" />
        <maxDRAC time="93.00" position="6.40,-7.52" value="1.59" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="6.40,-7.52" value="5.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="75.60" end="120.00" ego="car_EN.0" foe="walk_EW.15" equipped="1">
        <minTTC time="93.40" position="11.78,7.81" value="2.64" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="95.10" position="9.41,7.64" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="80.10" end="120.00" ego="car_EN.0" foe="walk_EW.16" equipped="1">
        <minTTC time="81.40" position="12.43,7.39" value="2.39" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="83.60" position="9.37,7.00" value="0.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="81.40" end="120.00" ego="car_EN.0" foe="walk_ES.4" equipped="1">
        <minTTC time="101.40" position="9.00,6.72" value="0.58" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="101.50" position="8.88,6.69" value="0.37" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.50" end="120.00" ego="car_WE.2" foe="walk_WN.6" equipped="1">
        <minTTC time="85.70" position="-9.46,-7.55" value="2.03" speed="3.38" />
        <maxDRAC time="85.90" position="-9.20,-7.45" value="0.17" speed="1.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.70" position="-8.80,-6.87" value="4.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="88.70" ego="car_ES.2" foe="walk_SW.13" equipped="1">
        <minTTC time="85.60" position="-7.36,-6.40" value="1.05" speed="9.86" />
        <maxDRAC time="85.60" position="-7.36,-6.40" value="4.72" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.34" position="-7.36,-6.40" value="5.26" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="88.70" ego="car_ES.2" foe="walk_SW.7" equipped="1">
        <minTTC time="85.70" position="-6.72,-6.40" value="0.89" speed="9.86" />
        <maxDRAC time="85.70" position="-6.72,-6.40" value="5.52" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.33" position="-6.72,-6.40" value="4.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="88.90" ego="car_ES.2" foe="walk_WE.0" equipped="1">
        <minTTC time="85.80" position="-6.40,-9.28" value="0.95" speed="9.86" />
        <maxDRAC time="85.80" position="-6.40,-9.28" value="5.18" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.97" position="-6.40,-9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="88.80" ego="car_ES.2" foe="walk_WE.1" equipped="1">
        <minTTC time="85.80" position="-6.40,-8.00" value="0.87" speed="9.86" />
        <maxDRAC time="85.80" position="-6.40,-8.00" value="5.70" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.46" position="-6.40,-8.00" value="4.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="88.90" ego="car_ES.2" foe="walk_WN.4" equipped="1">
        <minTTC time="85.80" position="-6.40,-8.64" value="0.91" speed="9.86" />
        <maxDRAC time="85.80" position="-6.40,-8.64" value="5.43" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.92" position="-6.40,-8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="92.50" ego="car_WN.2" foe="walk_ES.0" equipped="1">
        <minTTC time="88.50" position="6.40,8.00" value="1.80" speed="4.86" />
        <maxDRAC time="88.50" position="6.40,8.00" value="1.35" speed="4.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.64" position="6.40,8.00" value="4.09" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="83.90" end="92.40" ego="car_WN.2" foe="walk_NE.10" equipped="1">
        <minTTC time="88.30" position="6.72,6.40" value="2.01" speed="4.46" />
        <maxDRAC time="88.30" position="6.72,6.40" value="1.11" speed="4.46" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.96" position="6.72,6.40" value="4.64" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="88.60" ego="car_ES.2" foe="walk_SW.5" equipped="1">
        <minTTC time="85.50" position="-10.16,-7.00" value="1.63" speed="9.87" />
        <maxDRAC time="85.50" position="-10.16,-7.00" value="3.02" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.35" position="-11.35,-7.36" value="9.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="89.00" ego="car_ES.2" foe="walk_WE.6" equipped="1">
        <minTTC time="85.80" position="-6.87,-8.47" value="0.93" speed="9.86" />
        <maxDRAC time="85.80" position="-6.87,-8.47" value="5.29" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.97" position="-6.87,-9.22" value="4.39" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="88.70" ego="car_ES.2" foe="walk_WN.1" equipped="1">
        <minTTC time="85.60" position="-8.16,-6.40" value="1.12" speed="9.86" />
        <maxDRAC time="85.60" position="-8.16,-6.40" value="4.42" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.35" position="-8.16,-6.40" value="6.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="88.70" ego="car_ES.2" foe="walk_WN.14" equipped="1">
        <minTTC time="85.60" position="-8.80,-6.40" value="1.17" speed="9.86" />
        <maxDRAC time="85.60" position="-8.80,-6.40" value="4.21" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.35" position="-8.80,-6.40" value="6.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="92.30" ego="car_WN.2" foe="walk_ES.9" equipped="1">
        <minTTC time="88.20" position="8.16,6.40" value="2.48" speed="4.27" />
        <maxDRAC time="88.20" position="8.16,6.40" value="0.86" speed="4.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.45" position="8.16,6.40" value="6.06" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="92.50" ego="car_WN.2" foe="walk_EW.5" equipped="1">
        <minTTC time="88.60" position="6.40,8.64" value="1.72" speed="5.05" />
        <maxDRAC time="88.60" position="6.40,8.64" value="1.47" speed="5.05" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.23" position="6.40,8.64" value="4.01" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="92.60" ego="car_WN.2" foe="walk_EW.6" equipped="1">
        <minTTC time="88.70" position="6.40,9.28" value="1.63" speed="5.25" />
        <maxDRAC time="88.70" position="6.40,9.28" value="1.61" speed="5.25" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.80" position="6.40,9.28" value="3.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.00" end="92.40" ego="car_WN.2" foe="walk_NE.8" equipped="1">
        <minTTC time="88.30" position="7.36,6.40" value="2.13" speed="4.46" />
        <maxDRAC time="88.30" position="7.36,6.40" value="1.05" speed="4.46" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.97" position="7.36,6.40" value="5.27" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="89.10" ego="car_ES.2" foe="walk_WS.11" equipped="1">
        <minTTC time="85.80" position="-8.88,-8.20" value="1.06" speed="9.86" />
        <maxDRAC time="85.80" position="-8.88,-8.20" value="4.66" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.00" position="-7.70,-9.38" value="5.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="93.60" ego="car_WN.2" foe="walk_EN.11" equipped="1">
        <minTTC time="89.30" position="8.00,18.04" value="2.54" speed="6.42" />
        <maxDRAC time="89.30" position="8.00,18.04" value="1.27" speed="6.42" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="91.10" position="8.00,20.54" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.10" end="92.60" ego="car_WN.2" foe="walk_EW.16" equipped="1">
        <minTTC time="88.70" position="6.40,9.92" value="1.72" speed="5.25" />
        <maxDRAC time="88.70" position="6.40,9.92" value="1.53" speed="5.25" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.85" position="6.40,9.92" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="88.90" ego="car_ES.2" foe="walk_WE.10" equipped="1">
        <minTTC time="85.70" position="-10.33,-7.64" value="1.17" speed="9.86" />
        <maxDRAC time="85.70" position="-10.33,-7.64" value="4.20" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.96" position="-8.79,-7.97" value="6.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="88.70" ego="car_ES.2" foe="walk_WN.6" equipped="1">
        <minTTC time="85.60" position="-9.57,-7.65" value="1.14" speed="9.86" />
        <maxDRAC time="85.60" position="-9.57,-7.65" value="4.31" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.60" position="-8.16,-6.89" value="6.00" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="120.00" ego="car_SW.2" foe="walk_NE.6" equipped="1">
        <minTTC time="93.00" position="-6.40,8.16" value="1.98" speed="5.84" />
        <maxDRAC time="93.00" position="-6.40,8.16" value="1.47" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,8.16" value="6.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="120.00" ego="car_SW.2" foe="walk_NE.7" equipped="1">
        <minTTC time="93.00" position="-6.40,8.80" value="2.08" speed="5.84" />
        <maxDRAC time="93.00" position="-6.40,8.80" value="1.41" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,8.80" value="6.98" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.20" end="93.20" ego="car_WN.2" foe="walk_EN.4" equipped="1">
        <minTTC time="89.00" position="8.00,12.31" value="2.15" speed="5.84" />
        <maxDRAC time="89.00" position="8.00,12.31" value="1.36" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.33" position="8.00,14.16" value="5.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="88.70" ego="car_ES.2" foe="walk_WN.7" equipped="1">
        <minTTC time="85.70" position="-11.19,-8.00" value="1.22" speed="9.86" />
        <maxDRAC time="85.70" position="-11.19,-8.00" value="4.05" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.94" position="-9.43,-7.46" value="7.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.30" end="92.30" ego="car_WN.2" foe="walk_ES.11" equipped="1">
        <minTTC time="88.20" position="8.80,6.40" value="2.61" speed="4.27" />
        <maxDRAC time="88.20" position="8.80,6.40" value="0.82" speed="4.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="89.46" position="8.80,6.40" value="6.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.40" end="92.50" ego="car_WN.2" foe="walk_EW.4" equipped="1">
        <minTTC time="88.70" position="7.65,8.62" value="1.47" speed="5.25" />
        <maxDRAC time="88.70" position="7.65,8.62" value="1.79" speed="5.25" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.24" position="6.87,8.64" value="4.47" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.50" end="88.80" ego="car_ES.2" foe="walk_WN.3" equipped="1">
        <minTTC time="85.50" position="-14.49,-8.00" value="1.65" speed="9.87" />
        <maxDRAC time="85.50" position="-14.49,-8.00" value="2.98" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.00" position="-12.41,-8.00" value="10.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.50" end="88.80" ego="car_ES.2" foe="walk_WN.9" equipped="1">
        <minTTC time="85.50" position="-13.83,-7.89" value="1.58" speed="9.87" />
        <maxDRAC time="85.50" position="-13.83,-7.89" value="3.13" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.00" position="-11.75,-8.00" value="9.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.60" end="92.40" ego="car_WN.2" foe="walk_ES.8" equipped="1">
        <minTTC time="88.40" position="10.98,8.00" value="2.22" speed="4.67" />
        <maxDRAC time="88.40" position="10.98,8.00" value="1.05" speed="4.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.22" position="8.45,7.22" value="6.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.70" end="88.10" ego="car_ES.2" foe="walk_SW.4" equipped="1">
        <minTTC time="85.30" position="-19.06,-6.72" value="2.84" speed="9.86" />
        <maxDRAC time="85.30" position="-19.06,-6.72" value="1.74" speed="9.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="86.35" position="-20.52,-6.72" value="18.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.70" end="88.70" ego="car_ES.2" foe="walk_WE.3" equipped="1">
        <minTTC time="85.50" position="-16.88,-8.00" value="1.85" speed="9.87" />
        <maxDRAC time="85.50" position="-16.88,-8.00" value="2.67" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.00" position="-14.79,-8.00" value="12.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.70" end="92.60" ego="car_WN.2" foe="walk_EN.9" equipped="1">
        <minTTC time="88.40" position="11.83,8.00" value="2.34" speed="4.67" />
        <maxDRAC time="88.40" position="11.83,8.00" value="1.00" speed="4.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="90.24" position="9.37,7.52" value="7.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="84.90" end="120.00" ego="car_EN.0" foe="walk_EN.7" equipped="1">
        <minTTC time="103.70" position="10.44,7.81" value="2.19" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="104.50" position="9.50,7.58" value="1.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.10" end="88.50" ego="car_ES.2" foe="walk_WS.16" equipped="1">
        <minTTC time="85.40" position="-21.88,-8.00" value="2.35" speed="9.87" />
        <maxDRAC time="85.40" position="-21.88,-8.00" value="2.10" speed="9.87" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="87.05" position="-19.58,-8.00" value="17.22" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.40" end="120.00" ego="car_WS.1" foe="walk_WN.13" equipped="1">
        <minTTC time="105.00" position="-9.26,-7.47" value="1.61" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.10" position="-9.13,-7.43" value="1.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.50" end="120.00" ego="car_WS.2" foe="walk_WN.6" equipped="1">
        <minTTC time="86.60" position="-8.16,-6.89" value="1.91" speed="8.79" />
        <maxDRAC time="86.60" position="-8.16,-6.89" value="2.30" speed="8.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="88.10" position="-8.80,-6.87" value="10.53" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="85.60" end="120.00" ego="car_EN.0" foe="walk_EN.13" equipped="1">
        <minTTC time="104.10" position="10.74,7.79" value="2.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.10" position="9.35,7.64" value="1.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.00" end="120.00" ego="car_WS.1" foe="walk_WS.6" equipped="1">
        <minTTC time="105.30" position="-9.75,-7.64" value="1.78" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.50" position="-9.48,-7.64" value="1.46" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.50" end="120.00" ego="car_SW.2" foe="walk_NE.4" equipped="1">
        <minTTC time="93.00" position="-6.87,8.67" value="2.09" speed="5.84" />
        <maxDRAC time="93.00" position="-6.87,8.67" value="1.39" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.40,7.52" value="5.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.70" end="120.00" ego="car_WS.1" foe="walk_WS.15" equipped="1">
        <minTTC time="106.70" position="-9.40,-7.99" value="2.05" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.60" position="-10.21,-7.67" value="1.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="86.90" end="120.00" ego="car_EN.0" foe="walk_EW.10" equipped="1">
        <minTTC time="105.30" position="11.00,7.82" value="2.39" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="107.40" position="8.34,8.20" value="1.67" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="88.90" end="120.00" ego="car_EN.0" foe="walk_EW.8" equipped="1">
        <minTTC time="106.10" position="12.65,7.80" value="2.92" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="108.50" position="9.43,7.64" value="1.44" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="89.50" end="120.00" ego="car_EN.0" foe="walk_EN.6" equipped="1">
        <minTTC time="108.10" position="10.73,7.79" value="2.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="108.40" position="10.32,7.55" value="1.60" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="89.60" end="120.00" ego="car_SW.2" foe="walk_NS.10" equipped="1">
        <minTTC time="93.10" position="-8.00,12.09" value="2.53" speed="4.83" />
        <maxDRAC time="93.10" position="-8.00,12.09" value="0.96" speed="4.83" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-7.88,7.58" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.10" end="120.00" ego="car_EN.0" foe="walk_EN.18" equipped="1">
        <minTTC time="104.70" position="10.77,7.81" value="2.30" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="105.70" position="9.38,7.64" value="1.43" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.20" end="120.00" ego="car_NE.1" foe="walk_SW.16" equipped="1">
        <minTTC time="93.00" position="7.88,-13.15" value="2.29" speed="5.94" />
        <maxDRAC time="93.00" position="7.88,-13.15" value="1.30" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="7.88,-7.58" value="6.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.60" end="120.00" ego="car_EN.0" foe="walk_ES.16" equipped="1">
        <minTTC time="110.90" position="8.16,6.89" value="0.28" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.00" position="8.16,6.87" value="0.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.60" end="113.50" ego="car_NE.1" foe="walk_SE.15" equipped="1">
        <minTTC time="93.00" position="8.00,-14.01" value="2.45" speed="5.94" />
        <maxDRAC time="93.00" position="8.00,-14.01" value="1.21" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="98.30" position="9.48,-7.60" value="11.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="90.90" end="114.20" ego="car_NE.1" foe="walk_SE.16" equipped="1">
        <minTTC time="93.00" position="8.00,-14.86" value="2.56" speed="5.94" />
        <maxDRAC time="93.00" position="8.00,-14.86" value="1.16" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="99.00" position="9.41,-7.64" value="11.18" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.40" end="120.00" ego="car_EN.0" foe="walk_ES.6" equipped="1">
        <minTTC time="111.40" position="8.73,7.31" value="1.22" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="111.50" position="8.69,7.30" value="0.91" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.50" end="116.00" ego="car_NE.1" foe="walk_SE.11" equipped="1">
        <minTTC time="93.00" position="8.00,-17.44" value="2.88" speed="5.94" />
        <maxDRAC time="93.00" position="8.00,-17.44" value="1.03" speed="5.94" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="100.80" position="9.51,-7.57" value="11.19" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="91.60" end="120.00" ego="car_SW.2" foe="walk_NE.1" equipped="1">
        <minTTC time="93.00" position="-8.00,17.82" value="2.95" speed="5.84" />
        <maxDRAC time="92.90" position="-8.00,17.96" value="0.99" speed="5.97" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-6.87,8.16" value="6.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="93.10" end="120.00" ego="car_EN.0" foe="walk_ES.12" equipped="1">
        <minTTC time="112.70" position="9.21,7.46" value="1.57" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="113.80" position="9.32,6.82" value="0.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_WS.1" foe="walk_WN.19" equipped="1">
        <minTTC time="96.20" position="-8.73,-7.31" value="1.21" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="96.30" position="-8.69,-7.30" value="0.91" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="95.10" end="120.00" ego="car_WS.1" foe="walk_WS.19" equipped="1">
        <minTTC time="113.70" position="-10.07,-7.67" value="1.92" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.20" position="-9.41,-7.65" value="1.45" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="96.60" end="120.00" ego="car_EN.0" foe="walk_ES.18" equipped="1">
        <minTTC time="116.30" position="9.17,7.45" value="1.54" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="116.40" position="9.13,7.43" value="1.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="97.40" end="120.00" ego="car_WS.1" foe="walk_WN.16" equipped="1">
        <minTTC time="116.60" position="-9.70,-7.61" value="1.94" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-7.00,-6.90" value="0.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="100.80" end="120.00" ego="car_WS.1" foe="walk_WS.7" equipped="1">
        <minTTC time="120.00" position="-9.85,-7.71" value="1.90" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="-9.85,-7.71" value="1.63" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="102.80" end="120.00" ego="car_NE.1" foe="walk_SE.18" equipped="1">
        <minTTC time="119.80" position="10.45,-8.25" value="2.67" speed="3.89" />
        <maxDRAC time="119.80" position="10.45,-8.25" value="0.73" speed="3.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="10.73,-8.14" value="8.05" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="105.10" end="120.00" ego="car_WS.1" foe="walk_WE.21" equipped="1">
        <minTTC time="118.60" position="-11.19,-7.97" value="2.62" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="119.20" position="-10.35,-7.66" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="110.10" end="120.00" ego="car_NE.1" foe="walk_SE.22" equipped="1">
        <minTTC time="119.30" position="7.73,-9.73" value="2.88" speed="2.89" />
        <maxDRAC time="119.20" position="7.68,-9.87" value="0.44" speed="2.68" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="120.00" position="8.32,-9.44" value="8.04" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="110.10" end="120.00" ego="car_WS.1" foe="walk_WE.22" equipped="1">
        <minTTC time="113.50" position="-11.22,-7.98" value="2.65" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="114.10" position="-10.38,-7.65" value="1.72" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
