<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.95e-01</minHitRate>
    <maxFalseAlarm>5.0e-01</maxFalseAlarm>
    <weightTrimRate>9.5e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>2</stageNum>
  <stages>
    <_>
      <maxWeakCount>2</maxWeakCount>
      <stageThreshold>-0.5</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 1.5e-03</internalNodes>
          <leafValues>
            -0.8 0.6</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -2.0e-02</internalNodes>
          <leafValues>
            0.4 -0.7</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>1</maxWeakCount>
      <stageThreshold>-0.3</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            1 -2 2 4.0e-03 0 -1 0 1.0e-03</internalNodes>
          <leafValues>
            -0.5 0.2 0.9</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          2 4 12 6 -1.</_>
        <_>
          2 7 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 6 6 -1.</_>
        <_>
          10 2 3 3 2.</_>
        <_>
          13 5 3 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 24 24 -1.</_>
        <_>
          8 8 8 8 9.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
