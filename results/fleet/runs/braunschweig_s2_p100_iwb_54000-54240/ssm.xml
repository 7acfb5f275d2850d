<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="54145.60" end="54209.80" ego="1695567745137750" foe="1695569525266753.0" equipped="1">
        <minTTC time="54146.90" position="298.03,182.73" value="1.68" speed="10.85" />
        <maxDRAC time="54146.00" position="298.49,181.22" value="3.40" speed="13.78" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54204.80" position="272.82,198.04" value="8.49" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54147.20" end="54213.00" ego="1695567746790102" foe="1695569525266753.0" equipped="1">
        <minTTC time="54148.20" position="297.38,184.92" value="1.42" speed="13.88" />
        <maxDRAC time="54148.20" position="297.38,184.92" value="4.87" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54157.40" position="292.17,200.21" value="2.94" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54156.00" end="54170.60" ego="1695567673539933" foe="1695568738601786.1" equipped="1">
        <minTTC time="54165.40" position="271.43,251.35" value="2.65" speed="6.61" />
        <maxDRAC time="54165.40" position="271.43,251.35" value="1.25" speed="6.61" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54168.10" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54165.60" end="54173.20" ego="1695567723937503" foe="1695568738601786.1" equipped="1">
        <minTTC time="54167.60" position="271.43,251.35" value="2.59" speed="6.70" />
        <maxDRAC time="54167.60" position="271.43,251.35" value="1.29" speed="6.70" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54170.60" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54192.70" end="54201.40" ego="1695567783364856" foe="1695569525266753.0" equipped="1">
        <minTTC time="54193.60" position="272.82,198.04" value="2.97" speed="7.31" />
        <maxDRAC time="54193.60" position="272.82,198.04" value="1.23" speed="7.31" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54199.10" position="272.82,198.04" value="0.68" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54198.10" end="54216.30" ego="1695567797568421" foe="1695569525266753.3" equipped="1">
        <minTTC time="54198.30" position="294.60,193.44" value="2.18" speed="13.88" />
        <maxDRAC time="54198.30" position="294.60,193.44" value="3.18" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54202.50" position="292.11,200.38" value="5.81" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54200.00" end="54217.60" ego="1695567799666351" foe="1695569525266753.4" equipped="1">
        <minTTC time="54200.00" position="301.52,171.13" value="1.06" speed="13.66" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54200.86" position="301.09,172.58" value="2.98" />
        <brakeActivations value="1" times="54200.41" />
    </conflict>
    <conflict begin="54214.70" end="54222.20" ego="1695567734140662" foe="1695569525266753.0" equipped="1">
        <minTTC time="54218.00" position="272.82,198.04" value="1.39" speed="7.02" />
        <maxDRAC time="54218.00" position="272.82,198.04" value="2.52" speed="7.02" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54219.60" position="272.82,198.04" value="4.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54215.10" end="54223.10" ego="1695567740239157" foe="1695569525266753.0" equipped="1">
        <minTTC time="54219.40" position="272.82,198.04" value="0.50" speed="6.79" />
        <maxDRAC time="54219.40" position="272.82,198.04" value="6.77" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54220.59" position="272.82,198.04" value="0.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54216.00" end="54229.30" ego="1695567816964576" foe="1695569525266753.5" equipped="1">
        <minTTC time="54217.90" position="300.06,176.00" value="0.58" speed="13.78" />
        <maxDRAC time="54217.90" position="300.06,176.00" value="11.95" speed="13.78" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.28" position="297.84,183.37" value="2.99" />
        <brakeActivations value="1" times="54217.68" />
    </conflict>
    <conflict begin="54217.30" end="54224.60" ego="1695567740788824" foe="1695569525266753.0" equipped="1">
        <minTTC time="54220.30" position="272.82,198.04" value="1.45" speed="6.79" />
        <maxDRAC time="54220.30" position="272.82,198.04" value="2.35" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54221.90" position="272.82,198.04" value="4.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54217.60" end="54224.80" ego="1695567768563931" foe="1695569525266753.0" equipped="1">
        <minTTC time="54221.60" position="272.82,198.04" value="0.44" speed="7.56" />
        <maxDRAC time="54221.60" position="272.82,198.04" value="8.63" speed="7.56" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.58" position="272.82,198.04" value="0.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54218.20" end="54230.70" ego="1695567814865479" foe="1695569525266753.5" equipped="1">
        <minTTC time="54220.10" position="298.94,179.70" value="1.74" speed="8.44" />
        <maxDRAC time="54220.10" position="298.94,179.70" value="2.42" speed="8.44" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54223.00" position="297.48,184.58" value="5.88" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54219.90" end="54227.70" ego="1695567808713489" foe="1695569525266753.0" equipped="0">
        <minTTC time="54224.10" position="272.82,198.04" value="0.40" speed="6.80" />
        <maxDRAC time="54224.10" position="272.82,198.04" value="8.58" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.38" position="272.82,198.04" value="0.54" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.50" end="54228.10" ego="1695567766014506" foe="1695569525266753.0" equipped="0">
        <minTTC time="54223.70" position="272.82,198.04" value="1.26" speed="6.80" />
        <maxDRAC time="54223.70" position="272.82,198.04" value="2.70" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.10" position="272.82,198.04" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.50" end="54240.00" ego="1695567819763981" foe="1695569525266753.5" equipped="1">
        <minTTC time="54222.60" position="297.68,183.91" value="1.66" speed="9.00" />
        <maxDRAC time="54222.60" position="297.68,183.91" value="2.71" speed="9.00" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54232.40" position="292.17,200.21" value="2.92" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54222.30" end="54230.10" ego="1695567815663813" foe="1695569525266753.0" equipped="1">
        <minTTC time="54226.40" position="272.82,198.04" value="0.54" speed="6.80" />
        <maxDRAC time="54226.40" position="272.82,198.04" value="6.30" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.60" position="272.82,198.04" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54223.10" end="54230.20" ego="1695567819312302" foe="1695569525266753.0" equipped="1">
        <minTTC time="54226.00" position="272.82,198.04" value="1.43" speed="6.98" />
        <maxDRAC time="54226.00" position="272.82,198.04" value="2.44" speed="6.98" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.60" position="272.82,198.04" value="4.17" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54224.80" end="54232.90" ego="1695567809612117" foe="1695569525266753.0" equipped="0">
        <minTTC time="54229.10" position="272.82,198.04" value="0.26" speed="6.80" />
        <maxDRAC time="54229.10" position="272.82,198.04" value="13.11" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54230.30" position="272.82,198.04" value="0.40" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54226.10" end="54240.00" ego="1695567825462201" foe="1695569525266753.5" equipped="1">
        <minTTC time="54226.60" position="295.53,190.60" value="1.83" speed="13.88" />
        <maxDRAC time="54226.60" position="295.53,190.60" value="3.79" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="285.73,201.97" value="7.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.50" end="54240.00" ego="1695567829360747" foe="1695569525266753.3" equipped="1">
        <minTTC time="54230.50" position="292.35,202.88" value="2.19" speed="13.18" />
        <maxDRAC time="54230.50" position="292.35,202.88" value="3.01" speed="13.18" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="282.18,199.72" value="3.85" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.1" equipped="1">
        <minTTC time="54230.60" position="291.85,203.87" value="2.28" speed="12.58" />
        <maxDRAC time="54230.60" position="291.85,203.87" value="2.76" speed="12.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="281.85,200.77" value="4.84" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.2" equipped="1">
        <minTTC time="54230.60" position="292.02,203.35" value="2.24" speed="12.58" />
        <maxDRAC time="54230.60" position="292.02,203.35" value="2.81" speed="12.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="282.01,200.24" value="4.34" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.4" equipped="1">
        <minTTC time="54230.60" position="291.69,204.40" value="2.32" speed="12.58" />
        <maxDRAC time="54230.60" position="291.69,204.40" value="2.71" speed="12.58" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54236.60" position="281.69,201.29" value="5.35" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.1" equipped="1">
        <minTTC time="54235.20" position="284.18,201.49" value="2.48" speed="6.43" />
        <maxDRAC time="54235.30" position="284.02,201.44" value="1.13" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.85,200.15" value="11.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.2" equipped="1">
        <minTTC time="54235.20" position="284.35,200.97" value="2.48" speed="6.43" />
        <maxDRAC time="54235.30" position="284.18,200.92" value="1.17" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.01,199.62" value="11.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54233.90" end="54240.00" ego="1695567829463229" foe="1695569525266753.3" equipped="1">
        <minTTC time="54235.30" position="284.34,200.39" value="2.41" speed="5.84" />
        <maxDRAC time="54235.30" position="284.34,200.39" value="1.21" speed="5.84" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.17,199.09" value="10.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54234.00" end="54240.00" ego="1695567829463229" foe="1695569525266753.4" equipped="1">
        <minTTC time="54235.20" position="284.02,202.02" value="2.54" speed="6.43" />
        <maxDRAC time="54235.20" position="284.02,202.02" value="1.27" speed="6.43" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.68,200.67" value="12.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54235.90" end="54240.00" ego="1695567833262247" foe="1695569525266753.6" equipped="1">
        <minTTC time="54237.40" position="297.78,183.57" value="0.95" speed="13.50" />
        <maxDRAC time="54237.40" position="297.78,183.57" value="7.12" speed="13.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54239.40" position="296.74,186.93" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54237.90" end="54240.00" ego="1695567837264401" foe="1695569525266753.6" equipped="1">
        <minTTC time="54239.30" position="296.79,186.76" value="1.64" speed="10.42" />
        <maxDRAC time="54238.40" position="297.28,185.25" value="3.24" speed="13.09" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="296.41,187.93" value="9.27" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
