<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>LBP</featureType>
  <height>30</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.95e-01</minHitRate>
    <maxFalseAlarm>5.0e-01</maxFalseAlarm>
    <weightTrimRate>9.5e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>256</maxCatCount>
    <featSize>1</featSize></featureParams>
  <stageNum>1</stageNum>
  <stages>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-1.0</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 939343871 367280127 -16385 1073496060 938819580
            2147352575 1073496044 -170606644</internalNodes>
          <leafValues>
            -0.43 0.46</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 1879031791 687800319 -285262100 -1561526298
            2147434359 1960181711 -166044 -185270282</internalNodes>
          <leafValues>
            -0.32 0.41</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rect>
        0 0 3 4</rect></_>
    <_>
      <rect>
        5 9 2 7</rect></_></features></cascade>
</opencv_storage>
