<?xml version="1.0" encoding="UTF-8"?>
<SSMLog>
    <conflict begin="54145.50" end="54210.00" ego="1695567745137750" foe="1695569525266753.0" equipped="0">
        <minTTC time="54147.00" position="297.98,182.90" value="2.26" speed="8.76" />
        <maxDRAC time="54146.00" position="298.49,181.22" value="2.52" speed="11.89" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54205.10" position="272.82,198.04" value="8.47" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54146.20" end="54157.30" ego="1695567743487001" foe="1695568738601786.0" equipped="0">
        <minTTC time="54153.50" position="265.29,248.77" value="0.00" speed="4.16" />
        <maxDRAC time="54153.40" position="265.29,248.77" value="21.61" speed="3.97" />
        <PET time="54153.50" position="265.29,248.77" value="0.00" />
        <minDistance time="54154.40" position="264.91,248.78" value="-0.99" />
        <contact time="54153.49" speed="4.15" sumoTime="54153.52" sumoSpeed="4.21" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54147.20" end="54213.00" ego="1695567746790102" foe="1695569525266753.0" equipped="0">
        <minTTC time="54148.20" position="297.38,184.92" value="1.44" speed="13.88" />
        <maxDRAC time="54148.20" position="297.38,184.92" value="4.84" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54157.40" position="292.17,200.21" value="2.94" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54149.00" end="54159.10" ego="1695567745489694" foe="1695568738601786.0" equipped="0">
        <minTTC time="54156.00" position="264.06,248.40" value="0.00" speed="6.75" />
        <maxDRAC time="54155.90" position="264.06,248.40" value="42.80" speed="6.58" />
        <PET time="54156.00" position="264.06,248.40" value="0.00" />
        <minDistance time="54156.60" position="264.00,248.42" value="-0.37" />
        <contact time="54155.97" speed="6.71" sumoTime="54155.97" sumoSpeed="6.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54156.00" end="54170.60" ego="1695567673539933" foe="1695568738601786.1" equipped="0">
        <minTTC time="54165.40" position="271.43,251.35" value="2.64" speed="6.64" />
        <maxDRAC time="54165.40" position="271.43,251.35" value="1.26" speed="6.64" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54168.20" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54165.60" end="54173.20" ego="1695567723937503" foe="1695568738601786.1" equipped="1">
        <minTTC time="54167.60" position="271.43,251.35" value="2.61" speed="6.70" />
        <maxDRAC time="54167.60" position="271.43,251.35" value="1.29" speed="6.70" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54170.60" position="271.43,251.35" value="6.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54190.90" end="54195.30" ego="1695567755166847" foe="1695569525266753.0" equipped="1">
        <minTTC time="54191.50" position="272.82,198.04" value="1.73" speed="12.49" />
        <maxDRAC time="54191.50" position="272.82,198.04" value="3.60" speed="12.49" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54193.50" position="272.82,198.04" value="0.70" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54214.70" end="54222.30" ego="1695567740239157" foe="1695569525266753.0" equipped="0">
        <minTTC time="54218.00" position="272.82,198.04" value="1.53" speed="6.79" />
        <maxDRAC time="54218.00" position="272.82,198.04" value="2.23" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54219.70" position="272.82,198.04" value="4.16" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54215.00" end="54223.10" ego="1695567727338724" foe="1695569525266753.0" equipped="0">
        <minTTC time="54219.40" position="272.82,198.04" value="0.48" speed="6.79" />
        <maxDRAC time="54219.40" position="272.82,198.04" value="7.13" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54220.50" position="272.82,198.04" value="0.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54216.00" end="54222.80" ego="1695567816964576" foe="1695569525266753.5" equipped="0">
        <minTTC time="54217.90" position="300.06,176.00" value="0.57" speed="13.88" />
        <maxDRAC time="54217.90" position="300.06,176.00" value="12.17" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54218.39" position="299.81,176.83" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54217.30" end="54224.70" ego="1695567740788824" foe="1695569525266753.0" equipped="0">
        <minTTC time="54220.40" position="272.82,198.04" value="1.46" speed="6.80" />
        <maxDRAC time="54220.40" position="272.82,198.04" value="2.33" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.00" position="272.82,198.04" value="4.14" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54217.50" end="54224.80" ego="1695567768563931" foe="1695569525266753.0" equipped="0">
        <minTTC time="54221.60" position="272.82,198.04" value="0.50" speed="7.64" />
        <maxDRAC time="54221.60" position="272.82,198.04" value="7.64" speed="7.64" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54222.60" position="272.82,198.04" value="0.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54218.20" end="54227.80" ego="1695567814865479" foe="1695569525266753.5" equipped="0">
        <minTTC time="54220.20" position="298.89,179.87" value="0.77" speed="12.66" />
        <maxDRAC time="54220.20" position="298.89,179.87" value="8.26" speed="12.66" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54221.55" position="298.21,182.15" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54219.90" end="54227.80" ego="1695567808713489" foe="1695569525266753.0" equipped="0">
        <minTTC time="54224.20" position="272.82,198.04" value="0.36" speed="6.79" />
        <maxDRAC time="54224.20" position="272.82,198.04" value="9.46" speed="6.79" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.40" position="272.82,198.04" value="0.52" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.40" end="54228.10" ego="1695567766014506" foe="1695569525266753.0" equipped="0">
        <minTTC time="54223.60" position="272.82,198.04" value="1.35" speed="6.80" />
        <maxDRAC time="54223.60" position="272.82,198.04" value="2.51" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54225.10" position="272.82,198.04" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.40" end="54231.00" ego="1695567819763981" foe="1695569525266753.5" equipped="0">
        <minTTC time="54222.20" position="297.88,183.24" value="1.21" speed="10.91" />
        <maxDRAC time="54222.20" position="297.88,183.24" value="4.50" speed="10.91" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54224.20" position="296.85,186.60" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54220.50" end="54229.20" ego="1695567814865479" foe="1695569525266753.4" equipped="0">
        <minTTC time="54221.30" position="292.83,204.60" value="2.57" speed="10.17" />
        <maxDRAC time="NA" position="NA" value="NA" speed="NA" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54224.30" position="292.71,204.66" value="3.72" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54222.50" end="54230.30" ego="1695567815663813" foe="1695569525266753.0" equipped="0">
        <minTTC time="54226.60" position="272.82,198.04" value="0.48" speed="6.80" />
        <maxDRAC time="54226.60" position="272.82,198.04" value="7.06" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.70" position="272.82,198.04" value="0.71" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54223.40" end="54230.40" ego="1695567819312302" foe="1695569525266753.0" equipped="0">
        <minTTC time="54226.30" position="272.82,198.04" value="1.37" speed="7.13" />
        <maxDRAC time="54226.30" position="272.82,198.04" value="2.60" speed="7.13" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54227.80" position="272.82,198.04" value="4.13" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54224.90" end="54233.10" ego="1695567809612117" foe="1695569525266753.0" equipped="0">
        <minTTC time="54229.20" position="272.82,198.04" value="0.33" speed="6.80" />
        <maxDRAC time="54229.20" position="272.82,198.04" value="10.21" speed="6.80" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54230.50" position="272.82,198.04" value="0.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54226.10" end="54240.00" ego="1695567825462201" foe="1695569525266753.5" equipped="1">
        <minTTC time="54226.60" position="295.53,190.60" value="1.83" speed="13.88" />
        <maxDRAC time="54226.60" position="295.53,190.60" value="3.79" speed="13.88" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="285.73,201.97" value="7.58" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54227.00" end="54233.20" ego="1695567820764770" foe="1695569525266753.0" equipped="0">
        <minTTC time="54229.50" position="272.82,198.04" value="1.17" speed="8.27" />
        <maxDRAC time="54229.50" position="272.82,198.04" value="3.54" speed="8.27" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54230.80" position="272.82,198.04" value="4.15" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.00" end="54240.00" ego="1695567829360747" foe="1695569525266753.5" equipped="0">
        <minTTC time="54230.40" position="293.45,196.94" value="1.94" speed="14.24" />
        <maxDRAC time="54230.40" position="293.45,196.94" value="3.66" speed="14.24" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54238.50" position="288.23,202.75" value="4.38" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.50" end="54240.00" ego="1695567829360747" foe="1695569525266753.2" equipped="0">
        <minTTC time="54232.50" position="288.85,202.36" value="1.31" speed="6.09" />
        <maxDRAC time="54230.70" position="291.85,203.30" value="3.83" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.89" position="286.52,201.64" value="3.86" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.50" end="54240.00" ego="1695567829360747" foe="1695569525266753.3" equipped="0">
        <minTTC time="54232.60" position="288.85,201.79" value="1.21" speed="5.64" />
        <maxDRAC time="54230.70" position="292.01,202.77" value="3.91" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.88" position="286.71,201.12" value="3.31" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.1" equipped="0">
        <minTTC time="54232.40" position="288.85,202.94" value="1.40" speed="6.54" />
        <maxDRAC time="54230.70" position="291.69,203.82" value="3.75" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.90" position="286.35,202.17" value="4.41" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54230.60" end="54240.00" ego="1695567829360747" foe="1695569525266753.4" equipped="0">
        <minTTC time="54232.40" position="288.69,203.47" value="1.49" speed="6.54" />
        <maxDRAC time="54230.70" position="291.52,204.35" value="3.68" speed="14.19" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54233.90" position="286.19,202.69" value="4.96" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54234.00" end="54240.00" ego="1695567829463229" foe="1695569525266753.2" equipped="0">
        <minTTC time="54234.90" position="284.85,201.12" value="2.61" speed="7.73" />
        <maxDRAC time="54235.00" position="284.68,201.07" value="1.40" speed="7.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.01,199.62" value="11.32" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54234.00" end="54240.00" ego="1695567829463229" foe="1695569525266753.3" equipped="0">
        <minTTC time="54235.00" position="284.84,200.55" value="2.55" speed="7.37" />
        <maxDRAC time="54235.00" position="284.84,200.55" value="1.44" speed="7.37" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="280.17,199.09" value="10.77" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54234.10" end="54240.00" ego="1695567829463229" foe="1695569525266753.1" equipped="0">
        <minTTC time="54234.90" position="284.68,201.65" value="2.68" speed="7.73" />
        <maxDRAC time="54234.90" position="284.68,201.65" value="1.44" speed="7.73" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.85,200.15" value="11.87" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54234.10" end="54240.00" ego="1695567829463229" foe="1695569525266753.4" equipped="0">
        <minTTC time="54234.80" position="284.69,202.22" value="2.73" speed="8.08" />
        <maxDRAC time="54234.80" position="284.69,202.22" value="1.48" speed="8.08" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54237.80" position="279.68,200.67" value="12.42" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54235.90" end="54240.00" ego="1695567833262247" foe="1695569525266753.6" equipped="1">
        <minTTC time="54237.10" position="297.93,183.07" value="1.40" speed="12.50" />
        <maxDRAC time="54237.10" position="297.93,183.07" value="4.45" speed="12.50" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54238.97" position="296.97,186.22" value="2.99" />
        <brakeActivations value="0" times="" />
    </conflict>
    <conflict begin="54237.70" end="54240.00" ego="1695567837264401" foe="1695569525266753.6" equipped="0">
        <minTTC time="54239.50" position="296.68,187.10" value="2.28" speed="8.09" />
        <maxDRAC time="54238.40" position="297.28,185.25" value="2.22" speed="10.95" />
        <PET time="NA" position="NA" value="NA" />
        <minDistance time="54240.00" position="296.41,187.93" value="11.44" />
        <brakeActivations value="0" times="" />
    </conflict>
</SSMLog>
