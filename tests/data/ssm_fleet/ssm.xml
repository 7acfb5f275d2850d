<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="3.60" end="17.30" ego="car_SE.0" foe="walk_SN.0" equipped="1">
        <minTTC time="12.50" position="7.64,-10.29" value="2.48" speed="1.08" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="15.60" position="8.64,-6.23" value="1.80" />
        <minDistance time="13.10" position="7.64,-9.46" value="2.12" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="4.20" end="17.10" ego="car_SE.0" foe="walk_SW.0" equipped="1">
        <minTTC time="7.50" position="8.67,-6.11" value="1.11" speed="4.66" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="13.10" position="8.64,-4.15" value="2.80" />
        <minDistance time="9.14" position="8.64,-5.76" value="0.41" />
        <brakeActivations value="2" times="7.23 9.18" />
    </conflict>
    <conflict begin="5.10" end="14.50" ego="car_NW.0" foe="walk_NE.1" equipped="1">
        <minTTC time="8.90" position="-8.56,6.21" value="0.00" speed="0.00" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="8.90" position="-8.56,6.21" value="0.00" />
        <minDistance time="10.20" position="-8.27,5.69" value="-0.82" />
        <contact time="8.87" speed="0.00" sumoTime="8.99" sumoSpeed="0.00" />
        <brakeActivations value="1" times="7.98" />
    </conflict>
    <conflict begin="5.30" end="11.30" ego="car_NE.0" foe="walk_SW.0" equipped="1">
        <minTTC time="7.50" position="8.67,-6.11" value="0.96" speed="8.02" />
        <maxDRAC time="7.50" position="8.67,-6.11" value="4.19" speed="8.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.06" position="8.64,-5.87" value="3.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="5.30" end="11.10" ego="car_SW.0" foe="walk_NE.1" equipped="0">
        <minTTC time="7.50" position="-8.55,7.67" value="1.05" speed="8.06" />
        <maxDRAC time="7.50" position="-8.55,7.67" value="3.84" speed="8.06" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="8.93" position="-8.55,6.16" value="3.83" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="6.00" end="11.00" ego="car_SW.0" foe="walk_NW.1" equipped="0">
        <minTTC time="7.00" position="-8.00,16.63" value="2.43" speed="7.13" />
        <maxDRAC time="7.00" position="-8.00,16.63" value="1.47" speed="7.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.00" position="-8.00,13.85" value="11.51" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="6.10" end="14.00" ego="car_NW.0" foe="walk_WE.0" equipped="1">
        <minTTC time="7.70" position="-6.40,-8.64" value="2.41" speed="6.67" />
        <maxDRAC time="7.70" position="-6.40,-8.64" value="1.38" speed="6.67" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="11.04" position="-6.40,-8.64" value="12.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="6.20" end="11.10" ego="car_NE.0" foe="walk_SN.0" equipped="1">
        <minTTC time="7.10" position="8.00,-17.80" value="2.61" speed="7.03" />
        <maxDRAC time="7.10" position="8.00,-17.80" value="1.35" speed="7.03" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="9.17" position="8.00,-14.93" value="12.62" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="24.90" end="40.00" ego="car_ES.1" foe="walk_SN.1" equipped="0">
        <minTTC time="25.70" position="8.64,-0.73" value="2.16" speed="9.12" />
        <maxDRAC time="24.90" position="8.64,-1.84" value="2.74" speed="12.48" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="28.40" position="8.64,3.03" value="9.08" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="24.90" end="40.00" ego="car_ES.1" foe="walk_SN.2" equipped="0">
        <minTTC time="26.30" position="8.00,-2.71" value="2.39" speed="6.62" />
        <maxDRAC time="26.40" position="8.00,-2.57" value="1.28" speed="6.21" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="28.90" position="8.00,0.90" value="9.69" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.20" end="31.30" ego="car_SE.1" foe="walk_SN.2" equipped="0">
        <minTTC time="27.90" position="8.00,-0.49" value="1.18" speed="6.86" />
        <maxDRAC time="27.90" position="8.00,-0.49" value="2.90" speed="6.86" />
        <PET time="28.40" position="8.00,-4.38" value="3.30" />
        <minDistance time="28.44" position="8.00,0.27" value="4.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.30" end="32.10" ego="car_NE.1" foe="walk_SN.2" equipped="1">
        <minTTC time="NA" position="NA" value="NA" speed="NA" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="29.00" position="8.00,-0.35" value="1.00" />
        <minDistance time="28.94" position="8.00,0.95" value="1.25" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.40" end="31.20" ego="car_SE.1" foe="walk_SN.1" equipped="0">
        <minTTC time="27.90" position="8.64,2.33" value="1.71" speed="6.86" />
        <maxDRAC time="27.90" position="8.64,2.33" value="2.01" speed="6.86" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="28.54" position="8.64,3.22" value="7.20" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.60" end="33.00" ego="car_NE.1" foe="walk_SE.2" equipped="1">
        <minTTC time="28.60" position="14.36,-7.36" value="1.94" speed="6.90" />
        <maxDRAC time="28.60" position="14.36,-7.36" value="1.77" speed="6.90" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="30.20" position="16.59,-7.36" value="4.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="25.60" end="31.90" ego="car_SW.1" foe="walk_NE.3" equipped="1">
        <minTTC time="28.00" position="-6.40,8.16" value="1.46" speed="7.12" />
        <maxDRAC time="28.00" position="-6.40,8.16" value="2.43" speed="7.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="28.96" position="-6.40,8.16" value="6.07" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.10" end="31.00" ego="car_SE.1" foe="walk_EW.0" equipped="0">
        <minTTC time="27.70" position="6.40,8.64" value="2.50" speed="6.62" />
        <maxDRAC time="27.70" position="6.40,8.64" value="1.32" speed="6.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="28.55" position="6.40,8.64" value="12.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.10" end="31.00" ego="car_SE.1" foe="walk_EW.2" equipped="0">
        <minTTC time="27.70" position="6.40,8.00" value="2.40" speed="6.62" />
        <maxDRAC time="27.70" position="6.40,8.00" value="1.38" speed="6.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="28.93" position="6.40,8.00" value="12.24" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.20" end="31.00" ego="car_SE.1" foe="walk_SW.0" equipped="0">
        <minTTC time="27.70" position="6.40,9.28" value="2.60" speed="6.62" />
        <maxDRAC time="27.70" position="6.40,9.28" value="1.28" speed="6.62" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="28.55" position="6.40,9.28" value="13.50" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.30" end="31.30" ego="car_SE.1" foe="walk_ES.5" equipped="0">
        <minTTC time="28.00" position="14.74,8.00" value="2.35" speed="6.41" />
        <maxDRAC time="28.00" position="14.74,8.00" value="1.37" speed="6.41" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="29.05" position="13.28,8.00" value="11.80" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.40" end="32.10" ego="car_SW.1" foe="walk_NW.3" equipped="1">
        <minTTC time="28.00" position="-8.00,13.80" value="1.97" speed="7.12" />
        <maxDRAC time="27.90" position="-8.00,13.94" value="1.75" speed="7.12" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="29.90" position="-8.00,11.16" value="8.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.50" end="31.60" ego="car_SE.1" foe="walk_EW.1" equipped="0">
        <minTTC time="28.10" position="17.96,8.00" value="2.56" speed="6.46" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="29.40" position="16.15,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.60" end="31.70" ego="car_SE.1" foe="walk_EW.3" equipped="0">
        <minTTC time="28.20" position="19.60,8.00" value="2.40" speed="6.72" />
        <maxDRAC time="28.20" position="19.60,8.00" value="1.40" speed="6.72" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="29.60" position="17.65,8.00" value="11.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="26.70" end="32.00" ego="car_NE.1" foe="walk_SN.3" equipped="1">
        <minTTC time="27.80" position="8.00,-16.47" value="2.41" speed="7.10" />
        <maxDRAC time="27.80" position="8.00,-16.47" value="1.47" speed="7.10" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="29.90" position="8.00,-13.55" value="11.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="28.40" end="29.20" ego="car_SN.1" foe="walk_NE.4" equipped="0">
        <minTTC time="29.20" position="4.36,150.32" value="0.03" speed="32.11" />
        <maxDRAC time="29.20" position="4.36,150.32" value="627.89" speed="32.11" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="29.20" position="4.36,150.32" value="0.82" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="32.20" end="40.00" ego="car_NW.1" foe="walk_NE.2" equipped="1">
        <minTTC time="39.60" position="-6.94,8.16" value="1.68" speed="0.00" />
        <maxDRAC time="39.60" position="-6.94,8.16" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="39.70" position="-6.87,8.13" value="0.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="35.10" end="40.00" ego="car_NW.1" foe="walk_NE.7" equipped="1">
        <minTTC time="37.50" position="-6.45,8.67" value="0.31" speed="0.00" />
        <maxDRAC time="36.60" position="-6.95,8.16" value="0.00" speed="0.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="37.60" position="-6.40,8.73" value="0.35" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
