<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.9500000000000000e-01</minHitRate>
    <maxFalseAlarm>5.0000000000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.4999999999999996e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>ALL</mode></featureParams>
  <stageNum>20</stageNum>
  <stages>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.4305118173360825e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -2.7263803407549858e-02</internalNodes>
          <leafValues>
            6.3197797536849976e-01 -3.5974892973899841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -2.5842659175395966e-02</internalNodes>
          <leafValues>
            6.3055354356765747e-01 -2.6711803674697876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1.8627054989337921e-02</internalNodes>
          <leafValues>
            -2.2777649760246277e-01 6.7965495586395264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 4.5337423682212830e-02</internalNodes>
          <leafValues>
            -1.8978887796401978e-01 6.0723727941513062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -2.7160659432411194e-02</internalNodes>
          <leafValues>
            5.2587491273880005e-01 -2.7318283915519714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.7230633646249771e-02</internalNodes>
          <leafValues>
            5.0535702705383301e-01 -2.2814430296421051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 3.1833268702030182e-02</internalNodes>
          <leafValues>
            -1.8138228356838226e-01 6.2275761365890503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -6.5710172057151794e-03</internalNodes>
          <leafValues>
            3.9141684770584106e-01 -2.6705136895179749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.5792155265808105e-01</internalNodes>
          <leafValues>
            7.8260886669158936e-01 -1.2395138293504715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.8900619819760323e-02</internalNodes>
          <leafValues>
            -1.2798464298248291e-01 5.1660370826721191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -3.7418246269226074e-02</internalNodes>
          <leafValues>
            6.9005191326141357e-01 -1.0401202738285065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 2.7139713056385517e-03</internalNodes>
          <leafValues>
            1.2057162076234818e-01 -7.5660681724548340e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.4935316145420074e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 8.3588138222694397e-03</internalNodes>
          <leafValues>
            -4.3530499935150146e-01 5.1307189464569092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -9.7421444952487946e-03</internalNodes>
          <leafValues>
            6.0271525382995605e-01 -2.7899733185768127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1.2386711314320564e-03</internalNodes>
          <leafValues>
            -3.1136718392372131e-01 4.4385436177253723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -7.3376260697841644e-03</internalNodes>
          <leafValues>
            5.0754421949386597e-01 -1.9855464994907379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 5.3081586956977844e-03</internalNodes>
          <leafValues>
            -1.7858140170574188e-01 5.5111831426620483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -2.1473579108715057e-02</internalNodes>
          <leafValues>
            5.9177106618881226e-01 -9.3107923865318298e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 7.1220431709662080e-04</internalNodes>
          <leafValues>
            -2.6336240768432617e-01 4.1284146904945374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -7.8143476275727153e-04</internalNodes>
          <leafValues>
            3.1798961758613586e-01 -2.1581192314624786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 2.3043477907776833e-02</internalNodes>
          <leafValues>
            -1.5258617699146271e-01 4.5477765798568726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 3.8218756671994925e-03</internalNodes>
          <leafValues>
            1.6770324110984802e-01 -5.2887648344039917e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 9.8296981304883957e-03</internalNodes>
          <leafValues>
            -2.1843984723091125e-01 3.6355456709861755e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.3560750856995583e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 23 -1.5496882610023022e-02</internalNodes>
          <leafValues>
            5.3071081638336182e-01 -3.0145040154457092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -1.5682257711887360e-02</internalNodes>
          <leafValues>
            5.0187146663665771e-01 -2.7842271327972412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -9.0239848941564560e-03</internalNodes>
          <leafValues>
            5.0805437564849854e-01 -2.1364538371562958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 1.9314533099532127e-02</internalNodes>
          <leafValues>
            -2.0879682898521423e-01 4.4911873340606689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 9.9741145968437195e-03</internalNodes>
          <leafValues>
            -2.4565400183200836e-01 4.4190397858619690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -2.8893424198031425e-02</internalNodes>
          <leafValues>
            5.6383758783340454e-01 -1.1820578575134277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 1.2788489460945129e-02</internalNodes>
          <leafValues>
            -1.9148631393909454e-01 5.2257651090621948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.6910441219806671e-02</internalNodes>
          <leafValues>
            3.8743007183074951e-01 -1.8897899985313416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 4.6675974130630493e-01</internalNodes>
          <leafValues>
            -1.3112099468708038e-01 6.1194282770156860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.4094829559326172e-01</internalNodes>
          <leafValues>
            5.4178798198699951e-01 -1.2312026321887970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.4103189110755920e-02</internalNodes>
          <leafValues>
            -1.1080867052078247e-01 6.4008343219757080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -1.3908207416534424e-02</internalNodes>
          <leafValues>
            4.4074460864067078e-01 -1.4338997006416321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 1.3464203104376793e-02</internalNodes>
          <leafValues>
            -1.5816664695739746e-01 4.0752559900283813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -2.2343650460243225e-01</internalNodes>
          <leafValues>
            4.7863098978996277e-01 -1.1148164421319962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -3.1457212753593922e-04</internalNodes>
          <leafValues>
            2.6848983764648438e-01 -2.6938587427139282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -1.8441494830767624e-05</internalNodes>
          <leafValues>
            1.9025705754756927e-01 -2.7406612038612366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1.9549723714590073e-02</internalNodes>
          <leafValues>
            -1.2044412642717361e-01 4.8711505532264709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -7.0854001678526402e-03</internalNodes>
          <leafValues>
            4.5355924963951111e-01 -1.0250477492809296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 8.0100074410438538e-04</internalNodes>
          <leafValues>
            1.3170397281646729e-01 -4.1477039456367493e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.3037687167525291e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 42 -2.0370949059724808e-02</internalNodes>
          <leafValues>
            4.5100972056388855e-01 -2.2643634676933289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -1.7091087996959686e-02</internalNodes>
          <leafValues>
            3.7343737483024597e-01 -3.2449114322662354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 2.3564361035823822e-02</internalNodes>
          <leafValues>
            -1.9944167137145996e-01 4.4922596216201782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 1.7455966770648956e-01</internalNodes>
          <leafValues>
            -1.5696014463901520e-01 4.7618407011032104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 9.8929423838853836e-03</internalNodes>
          <leafValues>
            9.7781069576740265e-02 -6.3340753316879272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.7007511109113693e-02</internalNodes>
          <leafValues>
            -6.7917919158935547e-01 9.8903164267539978e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.9755544140934944e-02</internalNodes>
          <leafValues>
            3.5584366321563721e-01 -1.5454196929931641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -4.1979264467954636e-02</internalNodes>
          <leafValues>
            3.1710296869277954e-01 -1.5792104601860046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 2.8436206281185150e-02</internalNodes>
          <leafValues>
            -1.8440954387187958e-01 3.7207794189453125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.7063884064555168e-02</internalNodes>
          <leafValues>
            -6.8457311391830444e-01 1.0120666772127151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -2.4703875184059143e-02</internalNodes>
          <leafValues>
            2.8389695286750793e-01 -1.8428540229797363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.5621997416019440e-02</internalNodes>
          <leafValues>
            2.7418980002403259e-01 -2.2508133947849274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -5.4727560281753540e-01</internalNodes>
          <leafValues>
            5.7376927137374878e-01 -1.0282565653324127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -2.2469505667686462e-02</internalNodes>
          <leafValues>
            -7.3658007383346558e-01 7.6700739562511444e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 3.6644292413257062e-04</internalNodes>
          <leafValues>
            -2.3725275695323944e-01 1.9862411916255951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.7623525112867355e-02</internalNodes>
          <leafValues>
            -7.5190681219100952e-01 4.9713291227817535e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 1.9932617433369160e-03</internalNodes>
          <leafValues>
            6.7501425743103027e-02 -5.2333903312683105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.3616544893011451e-03</internalNodes>
          <leafValues>
            -1.9105528295040131e-01 2.0769199728965759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -5.8750919997692108e-02</internalNodes>
          <leafValues>
            3.3825805783271790e-01 -1.4963592588901520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 4.3427092023193836e-03</internalNodes>
          <leafValues>
            -1.5166030824184418e-01 3.6644634604454041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -3.7727947346866131e-03</internalNodes>
          <leafValues>
            3.4316343069076538e-01 -1.1271071434020996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -3.3073753584176302e-03</internalNodes>
          <leafValues>
            -6.1742371320724487e-01 6.7707024514675140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 1.1876352131366730e-02</internalNodes>
          <leafValues>
            -1.3552382588386536e-01 3.0270805954933167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -9.9002886563539505e-03</internalNodes>
          <leafValues>
            3.2691240310668945e-01 -1.4141994714736938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -7.9842712730169296e-03</internalNodes>
          <leafValues>
            3.1297773122787476e-01 -1.4264735579490662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 3.3529670909047127e-03</internalNodes>
          <leafValues>
            8.6945027112960815e-02 -5.1525062322616577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -4.0916390717029572e-02</internalNodes>
          <leafValues>
            2.7935168147087097e-01 -1.4671115577220917e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 2.1433776617050171e-01</internalNodes>
          <leafValues>
            -7.4111573398113251e-02 5.4927998781204224e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.2651286423206329e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 69 -1.8108773976564407e-02</internalNodes>
          <leafValues>
            4.9054726958274841e-01 -1.6460767388343811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -1.8149949610233307e-03</internalNodes>
          <leafValues>
            -5.1696038246154785e-01 1.2579004466533661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 2.7708033099770546e-02</internalNodes>
          <leafValues>
            -1.6384415328502655e-01 3.7143319845199585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 8.3965659141540527e-01</internalNodes>
          <leafValues>
            -1.4593777060508728e-01 5.5758547782897949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 4.2036138474941254e-03</internalNodes>
          <leafValues>
            1.3818003237247467e-01 -5.5759823322296143e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 2.2488003596663475e-03</internalNodes>
          <leafValues>
            5.5576600134372711e-02 -5.9188228845596313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 7.2615906596183777e-02</internalNodes>
          <leafValues>
            -1.0499209910631180e-01 4.1282308101654053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -2.9876161715947092e-04</internalNodes>
          <leafValues>
            1.8933662772178650e-01 -2.7327015995979309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 2.6398268528282642e-03</internalNodes>
          <leafValues>
            1.0535777360200882e-01 -5.5274873971939087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -5.9930947609245777e-03</internalNodes>
          <leafValues>
            -5.5192631483078003e-01 6.0845475643873215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -6.8284654989838600e-03</internalNodes>
          <leafValues>
            2.9833173751831055e-01 -1.6950349509716034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 1.3665063306689262e-02</internalNodes>
          <leafValues>
            -6.8729035556316376e-02 4.8128160834312439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.3145398590713739e-03</internalNodes>
          <leafValues>
            7.0621639490127563e-02 -6.0183620452880859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 2.2664975374937057e-02</internalNodes>
          <leafValues>
            -1.0659240186214447e-01 3.7640714645385742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.1392756365239620e-02</internalNodes>
          <leafValues>
            3.1801265478134155e-01 -1.2893158197402954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -3.1540195923298597e-03</internalNodes>
          <leafValues>
            -6.3504976034164429e-01 7.4781581759452820e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -2.5797272101044655e-03</internalNodes>
          <leafValues>
            1.9060648977756500e-01 -2.0090286433696747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 2.0918799564242363e-03</internalNodes>
          <leafValues>
            7.4583634734153748e-02 -4.9533471465110779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -8.4359645843505859e-03</internalNodes>
          <leafValues>
            3.7812545895576477e-01 -1.0306877642869949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 2.0689185708761215e-02</internalNodes>
          <leafValues>
            -5.6873466819524765e-02 6.3148176670074463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -7.1387523785233498e-03</internalNodes>
          <leafValues>
            3.6224922537803650e-01 -8.7344676256179810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 6.8927798420190811e-03</internalNodes>
          <leafValues>
            1.0023965686559677e-01 -4.1682857275009155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -6.0710277408361435e-02</internalNodes>
          <leafValues>
            3.4615483880043030e-01 -1.3641221821308136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -8.4472616435959935e-05</internalNodes>
          <leafValues>
            1.6787613928318024e-01 -2.3654754459857941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -2.6714652776718140e-03</internalNodes>
          <leafValues>
            -3.3581781387329102e-01 1.0461653023958206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 5.0349747762084007e-03</internalNodes>
          <leafValues>
            5.4207157343626022e-02 -5.7130837440490723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 1.4243275858461857e-02</internalNodes>
          <leafValues>
            -9.0125173330307007e-02 3.9032039046287537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -7.0620994083583355e-03</internalNodes>
          <leafValues>
            2.8910487890243530e-01 -1.2685978412628174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -4.4517205096781254e-03</internalNodes>
          <leafValues>
            -4.5847895741462708e-01 7.2280608117580414e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 4.4828793033957481e-03</internalNodes>
          <leafValues>
            6.0323666781187057e-02 -5.6075441837310791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 2.7988895773887634e-01</internalNodes>
          <leafValues>
            -5.7133853435516357e-02 6.0546082258224487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 2.8834657859988511e-04</internalNodes>
          <leafValues>
            -1.9908273220062256e-01 1.9160431623458862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -4.3420159816741943e-01</internalNodes>
          <leafValues>
            4.7033685445785522e-01 -8.0241538584232330e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -5.6050583953037858e-04</internalNodes>
          <leafValues>
            1.6586536169052124e-01 -1.9233152270317078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -1.1670622229576111e-01</internalNodes>
          <leafValues>
            3.9717367291450500e-01 -8.4591038525104523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 4.6479792217724025e-04</internalNodes>
          <leafValues>
            -1.6248162090778351e-01 2.3738627135753632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -9.4094034284353256e-03</internalNodes>
          <leafValues>
            3.3162164688110352e-01 -1.1249651759862900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -1.8183693289756775e-02</internalNodes>
          <leafValues>
            3.9252147078514099e-01 -8.5534408688545227e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.1398259811103344e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 106 9.2720258980989456e-03</internalNodes>
          <leafValues>
            -2.4989742040634155e-01 3.8963532447814941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 4.2086511850357056e-02</internalNodes>
          <leafValues>
            -2.0561966300010681e-01 4.2207875847816467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -3.3599595190025866e-04</internalNodes>
          <leafValues>
            2.1413671970367432e-01 -2.6578548550605774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -2.7884326875209808e-02</internalNodes>
          <leafValues>
            2.8388619422912598e-01 -2.2079274058341980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -9.3179550021886826e-03</internalNodes>
          <leafValues>
            4.0612012147903442e-01 -1.2183439731597900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -1.2822223827242851e-02</internalNodes>
          <leafValues>
            3.8071820139884949e-01 -1.5928368270397186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -2.9652168974280357e-02</internalNodes>
          <leafValues>
            -9.0338969230651855e-01 1.0786191374063492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 1.3162438757717609e-02</internalNodes>
          <leafValues>
            -1.4482803642749786e-01 5.3028124570846558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -2.9784195125102997e-02</internalNodes>
          <leafValues>
            -8.2810598611831665e-01 1.1173561215400696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -4.3343996367184445e-05</internalNodes>
          <leafValues>
            1.3703106343746185e-01 -3.0572235584259033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -5.2699521183967590e-02</internalNodes>
          <leafValues>
            -9.0142834186553955e-01 6.3672915101051331e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 2.1212246268987656e-02</internalNodes>
          <leafValues>
            -1.2033753097057343e-01 4.0234437584877014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -1.4729676768183708e-02</internalNodes>
          <leafValues>
            4.5719242095947266e-01 -1.0729607939720154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 1.1992003768682480e-02</internalNodes>
          <leafValues>
            -1.1970032006502151e-01 3.3777087926864624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 1.0203769430518150e-02</internalNodes>
          <leafValues>
            -1.2661752104759216e-01 3.6814051866531372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -8.0128572881221771e-03</internalNodes>
          <leafValues>
            3.5712736845016479e-01 -9.9727094173431396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 8.0775618553161621e-03</internalNodes>
          <leafValues>
            -1.3889551162719727e-01 3.3255505561828613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 6.9164829328656197e-03</internalNodes>
          <leafValues>
            9.8824329674243927e-02 -5.4440110921859741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.6954924911260605e-02</internalNodes>
          <leafValues>
            4.3515682220458984e-01 -1.1383663117885590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 4.8944433219730854e-03</internalNodes>
          <leafValues>
            1.0117568820714951e-01 -4.8722761869430542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 1.2880817055702209e-02</internalNodes>
          <leafValues>
            -1.0892485082149506e-01 4.6420586109161377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.1310298927128315e-02</internalNodes>
          <leafValues>
            -6.0246199369430542e-01 9.3722924590110779e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.6652554273605347e-02</internalNodes>
          <leafValues>
            -9.8963253200054169e-02 4.5972838997840881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -6.2059625051915646e-03</internalNodes>
          <leafValues>
            -4.5812296867370605e-01 9.6683755517005920e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -4.3930525862379000e-05</internalNodes>
          <leafValues>
            1.5280272066593170e-01 -2.3863324522972107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -4.8227018117904663e-01</internalNodes>
          <leafValues>
            4.5842099189758301e-01 -9.4131909310817719e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 1.3311242684721947e-02</internalNodes>
          <leafValues>
            -1.3069313764572144e-01 3.3154293894767761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -2.9451869428157806e-02</internalNodes>
          <leafValues>
            -7.5111126899719238e-01 5.0500962883234024e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.2949123717844486e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 132 -1.3451488688588142e-02</internalNodes>
          <leafValues>
            4.2599096894264221e-01 -1.4133511483669281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -2.6832669973373413e-02</internalNodes>
          <leafValues>
            5.3268688917160034e-01 -1.0284811258316040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 1.2571038678288460e-04</internalNodes>
          <leafValues>
            1.3678738474845886e-01 -3.5792982578277588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 2.0124246366322041e-03</internalNodes>
          <leafValues>
            9.3856297433376312e-02 -4.5968627929687500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -2.6016226038336754e-03</internalNodes>
          <leafValues>
            -4.1856637597084045e-01 1.0110673308372498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -2.1112637594342232e-02</internalNodes>
          <leafValues>
            2.9468676447868347e-01 -1.4413072168827057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.3002775609493256e-02</internalNodes>
          <leafValues>
            -1.6922685503959656e-01 3.0293491482734680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 2.6253560557961464e-02</internalNodes>
          <leafValues>
            -6.3975609838962555e-02 6.4267641305923462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 2.1387878223322332e-04</internalNodes>
          <leafValues>
            1.3268826901912689e-01 -3.2135233283042908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -1.4788261614739895e-03</internalNodes>
          <leafValues>
            -5.2017158269882202e-01 8.9027255773544312e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -6.2876977026462555e-03</internalNodes>
          <leafValues>
            2.7510860562324524e-01 -1.4484997093677521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -2.2723864763975143e-02</internalNodes>
          <leafValues>
            5.0900757312774658e-01 -8.8139176368713379e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 1.5317680314183235e-02</internalNodes>
          <leafValues>
            1.1231180280447006e-01 -4.1485598683357239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 8.8497042655944824e-01</internalNodes>
          <leafValues>
            -9.2099122703075409e-02 4.5657771825790405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -7.4182182550430298e-02</internalNodes>
          <leafValues>
            4.4895964860916138e-01 -7.1419067680835724e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 1.3391682878136635e-03</internalNodes>
          <leafValues>
            8.2173183560371399e-02 -4.3832921981811523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -3.9554161048727110e-05</internalNodes>
          <leafValues>
            1.3971993327140808e-01 -2.4571326375007629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -2.2962203249335289e-02</internalNodes>
          <leafValues>
            -7.6337844133377075e-01 3.8424279540777206e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 5.7901777327060699e-03</internalNodes>
          <leafValues>
            -1.0488824546337128e-01 2.9557764530181885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 6.2755197286605835e-03</internalNodes>
          <leafValues>
            5.4770089685916901e-02 -5.7578021287918091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -3.6061755963601172e-04</internalNodes>
          <leafValues>
            1.6938152909278870e-01 -1.6077150404453278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -1.4095991849899292e-01</internalNodes>
          <leafValues>
            2.6329529285430908e-01 -1.4253051578998566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -1.9469651306280866e-05</internalNodes>
          <leafValues>
            1.5492948889732361e-01 -2.0153826475143433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -2.0815660245716572e-03</internalNodes>
          <leafValues>
            -4.4021353125572205e-01 6.3569791615009308e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -1.5839107334613800e-02</internalNodes>
          <leafValues>
            3.9036720991134644e-01 -7.4153549969196320e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 2.1467642858624458e-02</internalNodes>
          <leafValues>
            -5.2641130983829498e-02 5.5923992395401001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -8.4730312228202820e-03</internalNodes>
          <leafValues>
            3.5220247507095337e-01 -7.1054980158805847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 3.3391989767551422e-02</internalNodes>
          <leafValues>
            -1.0822170972824097e-01 2.8559648990631104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 8.2828738959506154e-04</internalNodes>
          <leafValues>
            6.0808923095464706e-02 -4.6994480490684509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -1.4531265012919903e-02</internalNodes>
          <leafValues>
            4.2538890242576599e-01 -6.6004395484924316e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 1.0088035836815834e-02</internalNodes>
          <leafValues>
            5.5924441665410995e-02 -4.9835878610610962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -7.1145081892609596e-03</internalNodes>
          <leafValues>
            -4.8925337195396423e-01 5.1266100257635117e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 4.6992274001240730e-03</internalNodes>
          <leafValues>
            -1.0628893226385117e-01 2.8621071577072144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 5.0696721300482750e-03</internalNodes>
          <leafValues>
            5.4296452552080154e-02 -5.0806874036788940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 7.8505098819732666e-02</internalNodes>
          <leafValues>
            3.6213897168636322e-02 -6.0879582166671753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -4.3691492464859039e-05</internalNodes>
          <leafValues>
            1.2866303324699402e-01 -1.7994378507137299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -9.2140976339578629e-03</internalNodes>
          <leafValues>
            2.1312749385833740e-01 -1.2652501463890076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -7.8440454672090709e-05</internalNodes>
          <leafValues>
            1.2614063918590546e-01 -1.9552390277385712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -9.1074414551258087e-02</internalNodes>
          <leafValues>
            4.9189537763595581e-01 -5.1987543702125549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -5.4755592718720436e-03</internalNodes>
          <leafValues>
            -5.1111686229705811e-01 5.1629360765218735e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -6.4096652204170823e-04</internalNodes>
          <leafValues>
            1.5573151409626007e-01 -1.4884953200817108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 2.7136746793985367e-02</internalNodes>
          <leafValues>
            -4.4918905943632126e-02 5.7008904218673706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 3.9509465568698943e-04</internalNodes>
          <leafValues>
            9.1795392334461212e-02 -2.7911585569381714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 9.2175081372261047e-03</internalNodes>
          <leafValues>
            -9.0965487062931061e-02 2.6954168081283569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -5.0152803305536509e-04</internalNodes>
          <leafValues>
            -2.5894346833229065e-01 9.0506978332996368e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 4.7706947661936283e-03</internalNodes>
          <leafValues>
            -8.4119878709316254e-02 2.9291930794715881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -7.0483684539794922e-03</internalNodes>
          <leafValues>
            -5.9460878372192383e-01 4.0946040302515030e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -4.9985237419605255e-03</internalNodes>
          <leafValues>
            2.4468347430229187e-01 -9.3787752091884613e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 8.6679328233003616e-03</internalNodes>
          <leafValues>
            4.5631516724824905e-02 -6.1011028289794922e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.2055630013346672e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 179 -1.5012822586868424e-05</internalNodes>
          <leafValues>
            1.8582257628440857e-01 -2.9079833626747131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -2.6956178247928619e-02</internalNodes>
          <leafValues>
            3.4416723251342773e-01 -1.5832665562629700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -1.8676295439945534e-05</internalNodes>
          <leafValues>
            1.8141417205333710e-01 -2.4421274662017822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 6.9913696497678757e-03</internalNodes>
          <leafValues>
            -1.6034980118274689e-01 2.3815937340259552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 1.0577144101262093e-02</internalNodes>
          <leafValues>
            -1.6581888496875763e-01 2.3495994508266449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 2.7235632762312889e-02</internalNodes>
          <leafValues>
            -7.4008233845233917e-02 4.2118826508522034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 2.9801307246088982e-03</internalNodes>
          <leafValues>
            7.4047647416591644e-02 -5.0246065855026245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -9.3187876045703888e-03</internalNodes>
          <leafValues>
            2.4071551859378815e-01 -1.5906807780265808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -2.9251333326101303e-03</internalNodes>
          <leafValues>
            2.6403570175170898e-01 -1.5511959791183472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 5.4821185767650604e-04</internalNodes>
          <leafValues>
            1.6739316284656525e-01 -2.6985773444175720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 1.0079494677484035e-02</internalNodes>
          <leafValues>
            -1.5410161018371582e-01 2.6883676648139954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -7.6758852228522301e-03</internalNodes>
          <leafValues>
            -4.3265646696090698e-01 1.1263100802898407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 3.9721671491861343e-03</internalNodes>
          <leafValues>
            1.9463995471596718e-02 -6.0729908943176270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 3.3661318011581898e-03</internalNodes>
          <leafValues>
            -1.2550584971904755e-01 2.5815027952194214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 2.8668555896729231e-03</internalNodes>
          <leafValues>
            -1.3018684089183807e-01 2.7548548579216003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -3.9504487067461014e-03</internalNodes>
          <leafValues>
            -5.4754066467285156e-01 6.0051791369915009e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.9462779164314270e-02</internalNodes>
          <leafValues>
            2.1597260236740112e-01 -1.5183237195014954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 1.0024753399193287e-02</internalNodes>
          <leafValues>
            -1.1314617097377777e-01 3.2474517822265625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 1.1477457359433174e-02</internalNodes>
          <leafValues>
            3.6123424768447876e-02 -6.8885850906372070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -8.9413244277238846e-03</internalNodes>
          <leafValues>
            2.8533631563186646e-01 -1.0933407396078110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -2.7549933642148972e-02</internalNodes>
          <leafValues>
            2.1566684544086456e-01 -1.3412326574325562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -4.9719633534550667e-04</internalNodes>
          <leafValues>
            -3.2942956686019897e-01 8.3296693861484528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 1.1734440922737122e-03</internalNodes>
          <leafValues>
            8.0400384962558746e-02 -4.7618347406387329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 6.2248911708593369e-03</internalNodes>
          <leafValues>
            -1.0994482040405273e-01 2.9502117633819580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -3.2930026645772159e-04</internalNodes>
          <leafValues>
            1.5604020655155182e-01 -2.0066842436790466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -2.1018534898757935e-01</internalNodes>
          <leafValues>
            3.5039445757865906e-01 -8.6614146828651428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 9.6887425752356648e-04</internalNodes>
          <leafValues>
            -1.6877028346061707e-01 1.8995530903339386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -9.7583718597888947e-03</internalNodes>
          <leafValues>
            2.6628196239471436e-01 -1.0901835560798645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -1.1804187670350075e-02</internalNodes>
          <leafValues>
            -5.8909493684768677e-01 5.0178136676549911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 1.5287050977349281e-02</internalNodes>
          <leafValues>
            -6.9391719996929169e-02 4.1618555784225464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -8.9243613183498383e-03</internalNodes>
          <leafValues>
            -6.0935425758361816e-01 4.4887483119964600e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 7.1965097449719906e-03</internalNodes>
          <leafValues>
            -1.0868796706199646e-01 2.6539552211761475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 4.1677318513393402e-03</internalNodes>
          <leafValues>
            6.2734618782997131e-02 -4.9184966087341309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -4.0173511952161789e-03</internalNodes>
          <leafValues>
            1.7454865574836731e-01 -1.5639381110668182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.8574059009552002e-02</internalNodes>
          <leafValues>
            -4.1821873188018799e-01 7.5687438249588013e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -2.0140433683991432e-02</internalNodes>
          <leafValues>
            -3.6919790506362915e-01 6.5379649400711060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 6.3189263455569744e-03</internalNodes>
          <leafValues>
            -1.2691885232925415e-01 2.1344150602817535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -8.2745645195245743e-03</internalNodes>
          <leafValues>
            -4.5828676223754883e-01 5.7139318436384201e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -4.9551473930478096e-03</internalNodes>
          <leafValues>
            2.2279652953147888e-01 -1.1695387214422226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -4.1860318742692471e-03</internalNodes>
          <leafValues>
            2.6949954032897949e-01 -1.0199215263128281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 4.4487826526165009e-03</internalNodes>
          <leafValues>
            6.3234753906726837e-02 -4.1472691297531128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -2.6094604982063174e-04</internalNodes>
          <leafValues>
            1.3057683408260345e-01 -1.8860217928886414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 6.8706333637237549e-02</internalNodes>
          <leafValues>
            -8.5190579295158386e-02 3.5874900221824646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -1.7269611358642578e-02</internalNodes>
          <leafValues>
            2.5205081701278687e-01 -1.2171678990125656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 4.4131586328148842e-03</internalNodes>
          <leafValues>
            -1.3302853703498840e-01 2.3427607119083405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -5.6815184652805328e-03</internalNodes>
          <leafValues>
            -4.5685562491416931e-01 6.3030190765857697e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -2.1309185773134232e-02</internalNodes>
          <leafValues>
            2.8449928760528564e-01 -1.0127155482769012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -1.5064968727529049e-02</internalNodes>
          <leafValues>
            1.6880843043327332e-01 -1.7483036220073700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -6.1501422896981239e-03</internalNodes>
          <leafValues>
            1.7641651630401611e-01 -1.4875255525112152e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>66</maxWeakCount>
      <stageThreshold>-1.2982728779315948e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 225 -2.0825253159273416e-05</internalNodes>
          <leafValues>
            1.6389919817447662e-01 -2.9121834039688110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 8.5803009569644928e-03</internalNodes>
          <leafValues>
            -1.2931831181049347e-01 3.8370773196220398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -2.1005565300583839e-02</internalNodes>
          <leafValues>
            4.9197828769683838e-01 -8.6356483399868011e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 1.4112121425569057e-03</internalNodes>
          <leafValues>
            8.7619960308074951e-02 -4.1840255260467529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1.5983229968696833e-03</internalNodes>
          <leafValues>
            -4.1680845618247986e-01 1.0932639241218567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -2.5136235356330872e-01</internalNodes>
          <leafValues>
            3.6077606678009033e-01 -8.9524671435356140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 2.3095724827726372e-05</internalNodes>
          <leafValues>
            -2.6177167892456055e-01 1.4104503393173218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -8.2482732832431793e-03</internalNodes>
          <leafValues>
            -4.6551445126533508e-01 7.8689098358154297e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 1.9397833966650069e-05</internalNodes>
          <leafValues>
            -2.4169088900089264e-01 1.1721549928188324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -7.6438480755314231e-04</internalNodes>
          <leafValues>
            -3.2452383637428284e-01 8.7824113667011261e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 7.0283084642142057e-04</internalNodes>
          <leafValues>
            8.1243187189102173e-02 -3.5373562574386597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -7.6924012973904610e-03</internalNodes>
          <leafValues>
            2.6928901672363281e-01 -1.1560201644897461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 5.9361783787608147e-03</internalNodes>
          <leafValues>
            -1.0135034471750259e-01 3.4797120094299316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 3.9080637507140636e-03</internalNodes>
          <leafValues>
            7.2620540857315063e-02 -4.0008997917175293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -6.5732114017009735e-03</internalNodes>
          <leafValues>
            -4.3908059597015381e-01 5.8092474937438965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -3.9245391963049769e-04</internalNodes>
          <leafValues>
            1.5447512269020081e-01 -1.8862137198448181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -4.4360420107841492e-01</internalNodes>
          <leafValues>
            3.3353435993194580e-01 -1.1549893021583557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -6.4488954376429319e-04</internalNodes>
          <leafValues>
            1.9527338445186615e-01 -1.8283146619796753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -2.0982619374990463e-02</internalNodes>
          <leafValues>
            4.6883264183998108e-01 -6.5774701535701752e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -9.2999935150146484e-03</internalNodes>
          <leafValues>
            3.0613178014755249e-01 -8.0232307314872742e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -4.1834324598312378e-01</internalNodes>
          <leafValues>
            3.9412438869476318e-01 -7.6035402715206146e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 1.4616640328313224e-05</internalNodes>
          <leafValues>
            -2.1336069703102112e-01 1.1736692488193512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 3.2021631486713886e-03</internalNodes>
          <leafValues>
            -8.8104352355003357e-02 2.5187316536903381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -6.0570731875486672e-05</internalNodes>
          <leafValues>
            1.3832727074623108e-01 -1.9191677868366241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 3.1835013628005981e-01</internalNodes>
          <leafValues>
            -4.9078829586505890e-02 5.6159025430679321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -2.8231099247932434e-02</internalNodes>
          <leafValues>
            1.9666156172752380e-01 -1.2513798475265503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -6.5593798353802413e-05</internalNodes>
          <leafValues>
            1.4243192970752716e-01 -1.7650511860847473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 6.1543220654129982e-03</internalNodes>
          <leafValues>
            5.9081200510263443e-02 -4.0803113579750061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -2.1698195487260818e-03</internalNodes>
          <leafValues>
            -3.6524942517280579e-01 6.3489712774753571e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 1.6460452228784561e-02</internalNodes>
          <leafValues>
            -5.1752660423517227e-02 4.4803982973098755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -1.0498091578483582e-02</internalNodes>
          <leafValues>
            3.0741760134696960e-01 -8.6492419242858887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -1.0280866175889969e-02</internalNodes>
          <leafValues>
            -4.1841930150985718e-01 5.4393861442804337e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -9.3069016933441162e-02</internalNodes>
          <leafValues>
            -7.2378402948379517e-01 2.8766879811882973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 8.2361400127410889e-03</internalNodes>
          <leafValues>
            -9.4322152435779572e-02 2.5287577509880066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -2.1557122468948364e-02</internalNodes>
          <leafValues>
            3.2778143882751465e-01 -9.7863905131816864e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -9.3078729696571827e-04</internalNodes>
          <leafValues>
            -3.5471349954605103e-01 7.3299936950206757e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -6.0117738321423531e-03</internalNodes>
          <leafValues>
            2.0278190076351166e-01 -1.2600511312484741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 4.8781512305140495e-03</internalNodes>
          <leafValues>
            -1.4374695718288422e-01 1.7422868311405182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 3.7118598818778992e-02</internalNodes>
          <leafValues>
            -3.8611155003309250e-02 6.2959522008895874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -5.2296940702944994e-04</internalNodes>
          <leafValues>
            -2.8186166286468506e-01 8.7038464844226837e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -3.9330618164967746e-05</internalNodes>
          <leafValues>
            1.3071735203266144e-01 -1.7327249050140381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 8.5760764777660370e-03</internalNodes>
          <leafValues>
            5.8336660265922546e-02 -3.7238755822181702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 1.5218351781368256e-01</internalNodes>
          <leafValues>
            2.4139052256941795e-02 -7.7236372232437134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 4.7256198740797117e-05</internalNodes>
          <leafValues>
            -1.8636699020862579e-01 1.0309846699237823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 1.4373769052326679e-02</internalNodes>
          <leafValues>
            4.4732574373483658e-02 -4.4146201014518738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 1.1642136611044407e-02</internalNodes>
          <leafValues>
            -7.0002138614654541e-02 3.4229090809822083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 3.0680825002491474e-03</internalNodes>
          <leafValues>
            -1.3238072395324707e-01 1.7521247267723083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 1.2938961386680603e-02</internalNodes>
          <leafValues>
            4.7054246068000793e-02 -4.2173206806182861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 1.0830176994204521e-02</internalNodes>
          <leafValues>
            -6.5252780914306641e-02 3.2248491048812866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 1.0346518829464912e-03</internalNodes>
          <leafValues>
            5.7006932795047760e-02 -3.6706325411796570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -9.8306350409984589e-03</internalNodes>
          <leafValues>
            1.6036045551300049e-01 -1.3876986503601074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -1.1218972504138947e-01</internalNodes>
          <leafValues>
            3.5841077566146851e-01 -6.4109645783901215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -1.7907837405800819e-02</internalNodes>
          <leafValues>
            3.6987173557281494e-01 -5.5150736123323441e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -1.0061085922643542e-03</internalNodes>
          <leafValues>
            -2.8801313042640686e-01 6.8414643406867981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -5.0757275894284248e-03</internalNodes>
          <leafValues>
            2.3978671431541443e-01 -8.2983531057834625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -7.3330253362655640e-03</internalNodes>
          <leafValues>
            -3.6449712514877319e-01 5.6251361966133118e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 4.2349938303232193e-03</internalNodes>
          <leafValues>
            -9.4322405755519867e-02 2.2822397947311401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -3.6668539978563786e-03</internalNodes>
          <leafValues>
            1.6975288093090057e-01 -1.2536950409412384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 3.1991302967071533e-03</internalNodes>
          <leafValues>
            -9.6477270126342773e-02 2.0322115719318390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 5.0127331633120775e-04</internalNodes>
          <leafValues>
            8.5155464708805084e-02 -2.4348242580890656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -2.9455576092004776e-02</internalNodes>
          <leafValues>
            -6.2544357776641846e-01 3.0508324503898621e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 1.0170100722461939e-03</internalNodes>
          <leafValues>
            8.8495284318923950e-02 -2.0229645073413849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -1.5974383801221848e-02</internalNodes>
          <leafValues>
            -4.4165876507759094e-01 4.3054156005382538e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -6.2534306198358536e-03</internalNodes>
          <leafValues>
            1.9272877275943756e-01 -9.4425551593303680e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -9.4073656946420670e-03</internalNodes>
          <leafValues>
            1.8046368658542633e-01 -1.0847716778516769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -2.7993817348033190e-03</internalNodes>
          <leafValues>
            1.3857014477252960e-01 -1.3775616884231567e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>65</maxWeakCount>
      <stageThreshold>-1.1516755297780037e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 285 -1.6387633979320526e-02</internalNodes>
          <leafValues>
            4.6733668446540833e-01 -9.8531857132911682e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -1.5738163710921071e-05</internalNodes>
          <leafValues>
            1.5360482037067413e-01 -2.5119331479072571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -8.0348802730441093e-03</internalNodes>
          <leafValues>
            2.9696416854858398e-01 -1.3174438476562500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -1.7422224118490703e-05</internalNodes>
          <leafValues>
            1.0988467186689377e-01 -2.6637616753578186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 3.9091729559004307e-03</internalNodes>
          <leafValues>
            -7.7697485685348511e-02 3.2315278053283691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 4.5622996985912323e-03</internalNodes>
          <leafValues>
            -1.2985019385814667e-01 2.7960845828056335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 5.7942075654864311e-03</internalNodes>
          <leafValues>
            -1.0473848134279251e-01 3.0975002050399780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 6.1858836561441422e-03</internalNodes>
          <leafValues>
            7.5514979660511017e-02 -3.9152991771697998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -4.3334881775081158e-03</internalNodes>
          <leafValues>
            2.4273431301116943e-01 -1.0247779637575150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 3.9982348680496216e-03</internalNodes>
          <leafValues>
            -1.2313135713338852e-01 2.5257498025894165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -8.2705989480018616e-03</internalNodes>
          <leafValues>
            -5.4102379083633423e-01 6.3008971512317657e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -7.4035879224538803e-03</internalNodes>
          <leafValues>
            -4.1254314780235291e-01 5.4281581193208694e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 5.3386697545647621e-03</internalNodes>
          <leafValues>
            -7.6913543045520782e-02 2.9666432738304138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 7.6104504987597466e-03</internalNodes>
          <leafValues>
            -1.2641365826129913e-01 2.2540263831615448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -1.1581206694245338e-02</internalNodes>
          <leafValues>
            2.4844521284103394e-01 -1.0765294730663300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -1.6610341146588326e-02</internalNodes>
          <leafValues>
            4.6233686804771423e-01 -4.8680074512958527e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 3.9823902770876884e-03</internalNodes>
          <leafValues>
            6.2690332531929016e-02 -4.9464800953865051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -8.2584563642740250e-03</internalNodes>
          <leafValues>
            -5.2334618568420410e-01 3.1496807932853699e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -1.9469651306280866e-05</internalNodes>
          <leafValues>
            1.1973746120929718e-01 -1.7753641307353973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -6.0144221782684326e-01</internalNodes>
          <leafValues>
            3.6418208479881287e-01 -7.3323413729667664e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 2.0459662482608110e-04</internalNodes>
          <leafValues>
            -2.1540372073650360e-01 1.4667633175849915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -1.1551023926585913e-03</internalNodes>
          <leafValues>
            -2.7274370193481445e-01 7.1299917995929718e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 6.6917780786752701e-03</internalNodes>
          <leafValues>
            -1.1186340451240540e-01 2.1036730706691742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -4.0651890449225903e-03</internalNodes>
          <leafValues>
            1.7102438211441040e-01 -1.3082683086395264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 2.3137775715440512e-03</internalNodes>
          <leafValues>
            -1.0622610896825790e-01 2.5755205750465393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 3.5993102937936783e-03</internalNodes>
          <leafValues>
            5.4337933659553528e-02 -4.4924792647361755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 2.2203575354069471e-03</internalNodes>
          <leafValues>
            4.9906231462955475e-02 -4.1081047058105469e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 9.0430686250329018e-03</internalNodes>
          <leafValues>
            -8.7912522256374359e-02 2.3281015455722809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 4.5221922919154167e-03</internalNodes>
          <leafValues>
            -9.0546540915966034e-02 2.4568071961402893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -7.1567632257938385e-03</internalNodes>
          <leafValues>
            -3.7691304087638855e-01 5.3701154887676239e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 5.2501149475574493e-03</internalNodes>
          <leafValues>
            -7.8302048146724701e-02 3.3036911487579346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 2.1266266703605652e-02</internalNodes>
          <leafValues>
            -5.5203001946210861e-02 4.1541144251823425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -4.3061859905719757e-03</internalNodes>
          <leafValues>
            2.0549494028091431e-01 -9.6361905336380005e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -4.3003717437386513e-03</internalNodes>
          <leafValues>
            -3.0689781904220581e-01 6.8854823708534241e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -6.3964771106839180e-03</internalNodes>
          <leafValues>
            1.8774934113025665e-01 -1.1237857490777969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 -4.8248984967358410e-05</internalNodes>
          <leafValues>
            1.1651534587144852e-01 -1.6345934569835663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 1.2637054547667503e-02</internalNodes>
          <leafValues>
            -7.4976481497287750e-02 3.1240689754486084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -5.7998490519821644e-03</internalNodes>
          <leafValues>
            -3.4524291753768921e-01 6.2625624239444733e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -1.9709259504452348e-05</internalNodes>
          <leafValues>
            1.0875841230154037e-01 -1.6735020279884338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -5.1264222711324692e-03</internalNodes>
          <leafValues>
            1.6838602721691132e-01 -1.2442135810852051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -9.7771778702735901e-02</internalNodes>
          <leafValues>
            -4.9925300478935242e-01 3.9378512650728226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 3.7233429029583931e-03</internalNodes>
          <leafValues>
            -1.3072988390922546e-01 1.4115044474601746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 2.7473751455545425e-02</internalNodes>
          <leafValues>
            3.2628402113914490e-02 -5.7433402538299561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -3.1227795407176018e-03</internalNodes>
          <leafValues>
            1.8798308074474335e-01 -9.7390070557594299e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -4.6168854460120201e-03</internalNodes>
          <leafValues>
            -3.2163438200950623e-01 5.4827615618705750e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 4.7727776691317558e-03</internalNodes>
          <leafValues>
            5.1402356475591660e-02 -3.7099033594131470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 1.3816964812576771e-02</internalNodes>
          <leafValues>
            6.0696307569742203e-02 -2.8820362687110901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 1.9244022667407990e-02</internalNodes>
          <leafValues>
            -1.0122025012969971e-01 2.2550900280475616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -1.1842630337923765e-03</internalNodes>
          <leafValues>
            1.5825906395912170e-01 -1.3251286745071411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 8.3051831461489201e-04</internalNodes>
          <leafValues>
            6.6141270101070404e-02 -2.7833971381187439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -2.0523774437606335e-03</internalNodes>
          <leafValues>
            -3.0785518884658813e-01 6.0080204159021378e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 1.0438586585223675e-02</internalNodes>
          <leafValues>
            -6.3261963427066803e-02 3.1004509329795837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 -4.9660522490739822e-03</internalNodes>
          <leafValues>
            1.9114395976066589e-01 -1.1867216229438782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -3.6988335195928812e-03</internalNodes>
          <leafValues>
            2.2472460567951202e-01 -8.8158629834651947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -5.6077960878610611e-02</internalNodes>
          <leafValues>
            -5.5143600702285767e-01 3.4131605178117752e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -1.6133878380060196e-02</internalNodes>
          <leafValues>
            1.6204559803009033e-01 -1.0679344087839127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 2.0910971798002720e-03</internalNodes>
          <leafValues>
            -1.2450861185789108e-01 1.7198833823204041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -6.9459006190299988e-02</internalNodes>
          <leafValues>
            2.2355468571186066e-01 -9.5593176782131195e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -9.4135440886020660e-03</internalNodes>
          <leafValues>
            3.7373536825180054e-01 -5.0244320183992386e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -1.0297524277120829e-03</internalNodes>
          <leafValues>
            -3.2321438193321228e-01 6.0416806489229202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -1.1383269913494587e-02</internalNodes>
          <leafValues>
            -4.8200082778930664e-01 3.3834572881460190e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -3.0660545453429222e-03</internalNodes>
          <leafValues>
            -4.4605013728141785e-01 3.4007966518402100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -2.5898811873048544e-03</internalNodes>
          <leafValues>
            2.1273297071456909e-01 -7.5858026742935181e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -1.9330082461237907e-02</internalNodes>
          <leafValues>
            1.6157488524913788e-01 -9.4460248947143555e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 6.1408791225403547e-04</internalNodes>
          <leafValues>
            -1.2109105288982391e-01 1.5283796191215515e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>91</maxWeakCount>
      <stageThreshold>-1.1563621461391449e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 227 -1.6504280269145966e-02</internalNodes>
          <leafValues>
            3.9279386401176453e-01 -1.0543840378522873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -8.0545991659164429e-02</internalNodes>
          <leafValues>
            2.7312445640563965e-01 -1.1468797922134399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -4.1471212171018124e-05</internalNodes>
          <leafValues>
            1.0715817660093307e-01 -2.6895317435264587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -8.0888494267128408e-05</internalNodes>
          <leafValues>
            1.4637504518032074e-01 -1.7858070135116577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 2.1458737552165985e-02</internalNodes>
          <leafValues>
            -5.8640353381633759e-02 4.1445973515510559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 1.0617423802614212e-02</internalNodes>
          <leafValues>
            -7.8307159245014191e-02 3.4143394231796265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 5.4947556927800179e-03</internalNodes>
          <leafValues>
            -8.0726668238639832e-02 2.6790711283683777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -8.9102389756590128e-04</internalNodes>
          <leafValues>
            2.1177257597446442e-01 -1.2430080026388168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -1.3098467141389847e-02</internalNodes>
          <leafValues>
            2.0324590802192688e-01 -1.6386632621288300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -1.7084859791793860e-05</internalNodes>
          <leafValues>
            1.3255536556243896e-01 -1.9238980114459991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 1.3894217088818550e-02</internalNodes>
          <leafValues>
            -8.0437548458576202e-02 3.8025867938995361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 6.9217816926538944e-03</internalNodes>
          <leafValues>
            6.7617177963256836e-02 -3.5258340835571289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -1.7422224118490703e-05</internalNodes>
          <leafValues>
            1.4232124388217926e-01 -1.6988399624824524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 4.9397815018892288e-03</internalNodes>
          <leafValues>
            -1.0977678745985031e-01 2.5096264481544495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 4.5851655304431915e-03</internalNodes>
          <leafValues>
            8.6741924285888672e-02 -3.2414832711219788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 3.5444686654955149e-03</internalNodes>
          <leafValues>
            2.2893408313393593e-02 -5.0710082054138184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -9.3390103429555893e-03</internalNodes>
          <leafValues>
            2.8550904989242554e-01 -7.3229655623435974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 1.1335903778672218e-02</internalNodes>
          <leafValues>
            -4.8913881182670593e-02 3.4535682201385498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -8.0480854958295822e-03</internalNodes>
          <leafValues>
            2.4991144239902496e-01 -9.6435084939002991e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 3.5128712654113770e-02</internalNodes>
          <leafValues>
            4.6917233616113663e-02 -4.0813535451889038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -3.8129940629005432e-01</internalNodes>
          <leafValues>
            2.6264542341232300e-01 -7.7843457460403442e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -4.0561237256042659e-05</internalNodes>
          <leafValues>
            1.2709687650203705e-01 -1.8595719337463379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 4.9808455514721572e-05</internalNodes>
          <leafValues>
            -1.7027345299720764e-01 1.1743547022342682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -2.8797306120395660e-02</internalNodes>
          <leafValues>
            -6.3258218765258789e-01 3.5161375999450684e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -9.5325410366058350e-03</internalNodes>
          <leafValues>
            2.1185795962810516e-01 -9.3352958559989929e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 3.9249109104275703e-03</internalNodes>
          <leafValues>
            -9.0735264122486115e-02 2.4350586533546448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 2.4920655414462090e-03</internalNodes>
          <leafValues>
            5.3508788347244263e-02 -3.4275949001312256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 5.1523661240935326e-03</internalNodes>
          <leafValues>
            -1.0113251954317093e-01 1.7713993787765503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 3.0599424242973328e-01</internalNodes>
          <leafValues>
            -5.7269934564828873e-02 3.3850112557411194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -1.0464865714311600e-02</internalNodes>
          <leafValues>
            2.1811059117317200e-01 -8.3753354847431183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -6.7877309629693627e-04</internalNodes>
          <leafValues>
            1.7867346107959747e-01 -1.1695912480354309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 6.9192599039524794e-04</internalNodes>
          <leafValues>
            7.0326544344425201e-02 -2.5081655383110046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 1.0737531818449497e-02</internalNodes>
          <leafValues>
            4.3607287108898163e-02 -3.2495123147964478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -4.1938750073313713e-03</internalNodes>
          <leafValues>
            1.5763840079307556e-01 -1.0691311955451965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 2.7756817638874054e-02</internalNodes>
          <leafValues>
            4.9091640859842300e-02 -3.4605246782302856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -3.3690219424897805e-05</internalNodes>
          <leafValues>
            1.0635264962911606e-01 -1.6280764341354370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -1.5938076376914978e-01</internalNodes>
          <leafValues>
            -5.3064191341400146e-01 2.6747802272439003e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -1.9281616806983948e-01</internalNodes>
          <leafValues>
            2.4376149475574493e-01 -6.6221766173839569e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 9.5752009656280279e-04</internalNodes>
          <leafValues>
            -1.0129828006029129e-01 1.9438058137893677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -7.0567606016993523e-03</internalNodes>
          <leafValues>
            1.3402341306209564e-01 -1.1433475464582443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 1.7179227434098721e-03</internalNodes>
          <leafValues>
            5.4659903049468994e-02 -2.9862970113754272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -8.2598657172638923e-05</internalNodes>
          <leafValues>
            1.1621272563934326e-01 -1.4366960525512695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 9.6360337920486927e-04</internalNodes>
          <leafValues>
            4.4917579740285873e-02 -3.2911404967308044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -5.6333128362894058e-02</internalNodes>
          <leafValues>
            -7.6334053277969360e-01 1.9288673996925354e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -8.5678279399871826e-02</internalNodes>
          <leafValues>
            -7.3998725414276123e-01 1.7495803534984589e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 7.2780917398631573e-03</internalNodes>
          <leafValues>
            3.6994956433773041e-02 -3.4469544887542725e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 2.5088263209909201e-03</internalNodes>
          <leafValues>
            -8.7592519819736481e-02 2.0111449062824249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 2.1128392219543457e-01</internalNodes>
          <leafValues>
            -5.0078898668289185e-02 2.9633125662803650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -9.4074947992339730e-04</internalNodes>
          <leafValues>
            1.5119987726211548e-01 -1.2160871177911758e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -6.6554796649143100e-04</internalNodes>
          <leafValues>
            -2.0559732615947723e-01 7.4087470769882202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 6.1105024069547653e-03</internalNodes>
          <leafValues>
            -7.1864925324916840e-02 1.9585424661636353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -2.6567291468381882e-02</internalNodes>
          <leafValues>
            -4.8941433429718018e-01 3.1509280204772949e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -1.4292699052020907e-04</internalNodes>
          <leafValues>
            -1.6768440604209900e-01 8.4635876119136810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 2.7441440615803003e-03</internalNodes>
          <leafValues>
            -8.4984041750431061e-02 1.8870198726654053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 8.1440061330795288e-03</internalNodes>
          <leafValues>
            5.4479971528053284e-02 -3.0144238471984863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 3.6241097841411829e-03</internalNodes>
          <leafValues>
            -7.9303495585918427e-02 1.7100830376148224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -6.8406118080019951e-03</internalNodes>
          <leafValues>
            1.9557437300682068e-01 -9.5734708011150360e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -4.7794118523597717e-02</internalNodes>
          <leafValues>
            -4.3458834290504456e-01 3.5674437880516052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -3.5612215287983418e-04</internalNodes>
          <leafValues>
            -2.2033259272575378e-01 6.4525745809078217e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 4.0787353646010160e-04</internalNodes>
          <leafValues>
            6.6905178129673004e-02 -2.4446883797645569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -4.4172052294015884e-03</internalNodes>
          <leafValues>
            2.9546853899955750e-01 -5.0126589834690094e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 -2.4240088462829590e-01</internalNodes>
          <leafValues>
            1.9978481531143188e-01 -7.0081852376461029e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 2.6543665677309036e-02</internalNodes>
          <leafValues>
            -3.0373929068446159e-02 4.7996139526367188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 1.1854227632284164e-02</internalNodes>
          <leafValues>
            4.5880429446697235e-02 -3.2093808054924011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 2.0391596481204033e-03</internalNodes>
          <leafValues>
            -1.1174888163805008e-01 1.1999955773353577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 -1.0237270593643188e-01</internalNodes>
          <leafValues>
            -7.6557743549346924e-01 1.6762852668762207e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 5.4899258539080620e-03</internalNodes>
          <leafValues>
            -6.4048811793327332e-02 2.1349142491817474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 1.3193219201639295e-03</internalNodes>
          <leafValues>
            6.2205545604228973e-02 -2.4539190530776978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -4.2485310696065426e-03</internalNodes>
          <leafValues>
            1.3538174331188202e-01 -1.0700776427984238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -3.6690376698970795e-02</internalNodes>
          <leafValues>
            -7.0036387443542480e-01 1.9139891490340233e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 7.7964825322851539e-05</internalNodes>
          <leafValues>
            -1.2306191772222519e-01 1.0485509783029556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 1.3047539629042149e-02</internalNodes>
          <leafValues>
            -5.7860448956489563e-02 2.2350387275218964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 3.4032650291919708e-03</internalNodes>
          <leafValues>
            -1.2651364505290985e-01 1.0261947661638260e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -3.9029989391565323e-02</internalNodes>
          <leafValues>
            -6.0741621255874634e-01 2.0728895440697670e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 5.1220878958702087e-03</internalNodes>
          <leafValues>
            -9.0111672878265381e-02 1.5448381006717682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -1.5224971575662494e-03</internalNodes>
          <leafValues>
            1.9011445343494415e-01 -7.0670358836650848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 2.5536282919347286e-03</internalNodes>
          <leafValues>
            -7.9540804028511047e-02 1.6243201494216919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -7.0087738335132599e-02</internalNodes>
          <leafValues>
            1.8771865963935852e-01 -6.8643674254417419e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 1.3617352815344930e-03</internalNodes>
          <leafValues>
            -9.5658659934997559e-02 1.5289469063282013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 9.5968674868345261e-03</internalNodes>
          <leafValues>
            -5.1086936146020889e-02 2.5749382376670837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -4.8803966492414474e-03</internalNodes>
          <leafValues>
            1.4777351915836334e-01 -8.8506393134593964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 1.9670687834150158e-05</internalNodes>
          <leafValues>
            -1.6042181849479675e-01 8.8212199509143829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 8.3743277937173843e-03</internalNodes>
          <leafValues>
            2.6664137840270996e-02 -4.9087789654731750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -4.1041840449906886e-04</internalNodes>
          <leafValues>
            -2.0127364993095398e-01 6.4138621091842651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -5.8093238621950150e-03</internalNodes>
          <leafValues>
            -3.2068702578544617e-01 3.7269599735736847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 5.4059643298387527e-03</internalNodes>
          <leafValues>
            -8.5589073598384857e-02 1.3839896023273468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -7.5102914124727249e-03</internalNodes>
          <leafValues>
            -3.5090506076812744e-01 4.7685906291007996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 -1.3925764709711075e-02</internalNodes>
          <leafValues>
            2.4389016628265381e-01 -5.4413657635450363e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -2.0383663475513458e-02</internalNodes>
          <leafValues>
            2.1917979419231415e-01 -5.7076368480920792e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -2.7332099154591560e-02</internalNodes>
          <leafValues>
            -8.2279747724533081e-01 1.8048482015728951e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 4.5856814831495285e-03</internalNodes>
          <leafValues>
            -6.7360676825046539e-02 2.0516182482242584e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>98</maxWeakCount>
      <stageThreshold>-1.1195522025227547e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 431 -1.5293451724573970e-05</internalNodes>
          <leafValues>
            1.1915367841720581e-01 -2.4578866362571716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 8.8175117969512939e-02</internalNodes>
          <leafValues>
            -1.0822887718677521e-01 2.8572660684585571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -6.1046965420246124e-03</internalNodes>
          <leafValues>
            3.3435145020484924e-01 -7.9076193273067474e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 -3.2731358078308403e-04</internalNodes>
          <leafValues>
            1.4428980648517609e-01 -1.5975166857242584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -1.7422224118490703e-05</internalNodes>
          <leafValues>
            1.2075179070234299e-01 -1.9340795278549194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 2.3465591948479414e-03</internalNodes>
          <leafValues>
            -1.1138698458671570e-01 2.0491155982017517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -4.9475149717181921e-04</internalNodes>
          <leafValues>
            -2.3707430064678192e-01 9.3687295913696289e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -6.2030758708715439e-03</internalNodes>
          <leafValues>
            -3.6874771118164062e-01 6.3651174306869507e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 3.6011699121445417e-03</internalNodes>
          <leafValues>
            -6.5803863108158112e-02 2.7745789289474487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 3.5354639403522015e-03</internalNodes>
          <leafValues>
            4.7470927238464355e-02 -3.6163654923439026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -3.7076426669955254e-03</internalNodes>
          <leafValues>
            -3.6854180693626404e-01 6.3649438321590424e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 -6.7353472113609314e-03</internalNodes>
          <leafValues>
            1.7759618163108826e-01 -1.1159868538379669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 1.6052853316068649e-02</internalNodes>
          <leafValues>
            4.4188193976879120e-02 -3.4412771463394165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -1.0755674913525581e-02</internalNodes>
          <leafValues>
            -2.9899552464485168e-01 7.7386498451232910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 2.0927786827087402e-03</internalNodes>
          <leafValues>
            -9.2398129403591156e-02 1.8503203988075256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -3.2355278730392456e-02</internalNodes>
          <leafValues>
            4.7737929224967957e-01 -3.7245705723762512e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 5.0656944513320923e-03</internalNodes>
          <leafValues>
            4.7414395958185196e-02 -4.4895166158676147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -6.4489282667636871e-03</internalNodes>
          <leafValues>
            -2.9565933346748352e-01 5.3769193589687347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -1.5792167186737061e-01</internalNodes>
          <leafValues>
            -3.5975322127342224e-01 4.1553135961294174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -6.5080411732196808e-03</internalNodes>
          <leafValues>
            2.1048793196678162e-01 -7.5946860015392303e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -6.0552112699951977e-05</internalNodes>
          <leafValues>
            1.1022661626338959e-01 -1.4763702452182770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 1.0867391247302294e-03</internalNodes>
          <leafValues>
            5.2932284772396088e-02 -3.5470694303512573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 6.6861286759376526e-03</internalNodes>
          <leafValues>
            -7.2107888758182526e-02 2.2212854027748108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -5.0238547846674919e-03</internalNodes>
          <leafValues>
            1.9487480819225311e-01 -8.2657672464847565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 9.9778553703799844e-05</internalNodes>
          <leafValues>
            -1.5475584566593170e-01 9.2873498797416687e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -2.5110530853271484e-01</internalNodes>
          <leafValues>
            2.5172913074493408e-01 -6.9216616451740265e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 5.0435191951692104e-05</internalNodes>
          <leafValues>
            -1.7965458333492279e-01 1.0062915086746216e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -1.4516863040626049e-02</internalNodes>
          <leafValues>
            2.7331995964050293e-01 -5.4539058357477188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -6.1759273521602154e-03</internalNodes>
          <leafValues>
            -2.8260409832000732e-01 5.2518978714942932e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -1.2513531371951103e-02</internalNodes>
          <leafValues>
            2.3994864523410797e-01 -7.2336025536060333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 3.5711242817342281e-03</internalNodes>
          <leafValues>
            -7.4859671294689178e-02 2.1767215430736542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 8.1387404352426529e-03</internalNodes>
          <leafValues>
            -6.7741632461547852e-02 2.4188901484012604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 1.4899520203471184e-02</internalNodes>
          <leafValues>
            4.0648330003023148e-02 -4.4918343424797058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -9.0349130332469940e-03</internalNodes>
          <leafValues>
            1.9355337321758270e-01 -8.6576886475086212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -3.1692064367234707e-03</internalNodes>
          <leafValues>
            -3.2386839389801025e-01 5.4786343127489090e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 5.6165941059589386e-03</internalNodes>
          <leafValues>
            4.5931305736303329e-02 -3.3473780751228333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 5.8594038709998131e-03</internalNodes>
          <leafValues>
            3.6346770823001862e-02 -3.9102560281753540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 9.9054854363203049e-03</internalNodes>
          <leafValues>
            -5.7428881525993347e-02 2.7089887857437134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -6.7467935150489211e-04</internalNodes>
          <leafValues>
            1.0799469053745270e-01 -1.4820469915866852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 1.1435196734964848e-02</internalNodes>
          <leafValues>
            -6.3109502196311951e-02 2.4753780663013458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -1.4200783334672451e-02</internalNodes>
          <leafValues>
            1.7879751324653625e-01 -1.1246903240680695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 3.0318979406729341e-04</internalNodes>
          <leafValues>
            -1.4220827817916870e-01 1.2773199379444122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 2.6156079769134521e-01</internalNodes>
          <leafValues>
            -4.6693876385688782e-02 3.1674087047576904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -1.5029118912934791e-05</internalNodes>
          <leafValues>
            1.0173692554235458e-01 -1.4987942576408386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 6.7038985434919596e-04</internalNodes>
          <leafValues>
            5.7350222021341324e-02 -2.6153087615966797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 8.2368068397045135e-03</internalNodes>
          <leafValues>
            -6.3445955514907837e-02 2.3263992369174957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -2.5482673197984695e-02</internalNodes>
          <leafValues>
            -4.6142196655273438e-01 3.1641528010368347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 3.2013661693781614e-03</internalNodes>
          <leafValues>
            -8.4869377315044403e-02 1.6511510312557220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -4.1393088176846504e-03</internalNodes>
          <leafValues>
            1.6881237924098969e-01 -8.1205829977989197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 -1.0323281399905682e-02</internalNodes>
          <leafValues>
            2.2688651084899902e-01 -5.9916194528341293e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 1.0195262730121613e-02</internalNodes>
          <leafValues>
            3.0480246990919113e-02 -4.8032602667808533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 2.2975679486989975e-02</internalNodes>
          <leafValues>
            3.6812551319599152e-02 -3.4164929389953613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 2.0208465866744518e-03</internalNodes>
          <leafValues>
            3.0071251094341278e-02 -4.0069806575775146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 3.8806837983429432e-03</internalNodes>
          <leafValues>
            2.9097616672515869e-02 -3.7438797950744629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 2.9706879286095500e-04</internalNodes>
          <leafValues>
            -1.2243805825710297e-01 9.9836587905883789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -8.7092397734522820e-03</internalNodes>
          <leafValues>
            2.1969722211360931e-01 -5.7142760604619980e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 3.3758735656738281e-01</internalNodes>
          <leafValues>
            -2.8783146291971207e-02 4.4623479247093201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -4.2908947914838791e-02</internalNodes>
          <leafValues>
            -6.6135925054550171e-01 2.0769020542502403e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 3.8517080247402191e-04</internalNodes>
          <leafValues>
            -1.0322748869657516e-01 1.1855314671993256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -9.5372155308723450e-02</internalNodes>
          <leafValues>
            1.6689586639404297e-01 -7.6565898954868317e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -1.6273476183414459e-02</internalNodes>
          <leafValues>
            -2.6234400272369385e-01 5.1591761410236359e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 4.4749095104634762e-03</internalNodes>
          <leafValues>
            4.1656333953142166e-02 -2.8898957371711731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 2.6211892254650593e-03</internalNodes>
          <leafValues>
            -7.8460007905960083e-02 1.8427859246730804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -4.5965038239955902e-02</internalNodes>
          <leafValues>
            -6.0419511795043945e-01 2.1867999807000160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -7.9769864678382874e-03</internalNodes>
          <leafValues>
            1.5830516815185547e-01 -8.1941574811935425e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 4.8178201541304588e-03</internalNodes>
          <leafValues>
            -7.4231982231140137e-02 1.6980271041393280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 3.9824299514293671e-02</internalNodes>
          <leafValues>
            -4.2409360408782959e-02 2.6907864212989807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 5.4117449326440692e-04</internalNodes>
          <leafValues>
            5.3981166332960129e-02 -2.3526346683502197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -2.5843773037195206e-02</internalNodes>
          <leafValues>
            3.1825670599937439e-01 -3.7629224359989166e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -8.3421515300869942e-03</internalNodes>
          <leafValues>
            -3.7514114379882812e-01 3.1579542905092239e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 1.1754546314477921e-02</internalNodes>
          <leafValues>
            -4.7372441738843918e-02 2.4572010338306427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 3.0924677848815918e-03</internalNodes>
          <leafValues>
            3.8317278027534485e-02 -3.1627878546714783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 1.2363085523247719e-02</internalNodes>
          <leafValues>
            -4.5246213674545288e-02 2.5747814774513245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 2.9567116871476173e-03</internalNodes>
          <leafValues>
            5.8644089847803116e-02 -2.0244587957859039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -1.0071734897792339e-02</internalNodes>
          <leafValues>
            1.5409398078918457e-01 -7.8378088772296906e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -7.9735741019248962e-03</internalNodes>
          <leafValues>
            1.2731456756591797e-01 -1.0136137902736664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 1.9808493088930845e-03</internalNodes>
          <leafValues>
            -7.6555468142032623e-02 1.4403416216373444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -1.0303653776645660e-02</internalNodes>
          <leafValues>
            -2.9669699072837830e-01 3.7122391164302826e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.1459168046712875e-02</internalNodes>
          <leafValues>
            -5.2716229110956192e-02 2.1480828523635864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -3.0699744820594788e-03</internalNodes>
          <leafValues>
            1.1814737319946289e-01 -9.7340300679206848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -5.7990510016679764e-02</internalNodes>
          <leafValues>
            -3.9771425724029541e-01 2.7161188423633575e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -4.3414942920207977e-03</internalNodes>
          <leafValues>
            1.2551268935203552e-01 -8.9107513427734375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -3.8099531084299088e-03</internalNodes>
          <leafValues>
            1.8033659458160400e-01 -7.4606895446777344e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 5.4941068810876459e-05</internalNodes>
          <leafValues>
            -1.0256550461053848e-01 1.1143939942121506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 9.1268843971192837e-04</internalNodes>
          <leafValues>
            4.7544997185468674e-02 -2.4877394735813141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 3.3236830495297909e-03</internalNodes>
          <leafValues>
            -9.2739455401897430e-02 1.1901529878377914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -6.9535914808511734e-03</internalNodes>
          <leafValues>
            -3.1526640057563782e-01 3.7494551390409470e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -4.8108580813277513e-05</internalNodes>
          <leafValues>
            1.0410050302743912e-01 -1.2841750681400299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 2.2174045443534851e-03</internalNodes>
          <leafValues>
            -7.1378916501998901e-02 1.5549176931381226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 5.5706864222884178e-03</internalNodes>
          <leafValues>
            -5.4859094321727753e-02 1.8747153878211975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 -3.3613196574151516e-03</internalNodes>
          <leafValues>
            1.3288617134094238e-01 -8.4739521145820618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 8.1902730744332075e-04</internalNodes>
          <leafValues>
            3.9488837122917175e-02 -2.8782394528388977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 6.4379284158349037e-03</internalNodes>
          <leafValues>
            -3.7290938198566437e-02 2.9076302051544189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -9.5709580928087234e-03</internalNodes>
          <leafValues>
            1.1350252479314804e-01 -1.0146778821945190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 1.2919441796839237e-03</internalNodes>
          <leafValues>
            9.6446402370929718e-02 -1.2714554369449615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 7.6871758210472763e-05</internalNodes>
          <leafValues>
            -1.1806124448776245e-01 1.0458620637655258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 4.7797299921512604e-03</internalNodes>
          <leafValues>
            -7.5175687670707703e-02 1.6506263613700867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -1.1116069508716464e-03</internalNodes>
          <leafValues>
            -2.4822238087654114e-01 4.6415176242589951e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1824876209720969e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 69 -1.4528178609907627e-02</internalNodes>
          <leafValues>
            2.3669064044952393e-01 -1.2605364620685577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 -7.1720127016305923e-03</internalNodes>
          <leafValues>
            2.9710674285888672e-01 -9.3448095023632050e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -4.7089142753975466e-05</internalNodes>
          <leafValues>
            7.4538104236125946e-02 -2.6135805249214172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -4.3224696069955826e-02</internalNodes>
          <leafValues>
            2.5422400236129761e-01 -7.6139234006404877e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 1.2349151074886322e-03</internalNodes>
          <leafValues>
            7.5228296220302582e-02 -3.6706432700157166e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 1.6213585622608662e-03</internalNodes>
          <leafValues>
            -1.1122440546751022e-01 2.0122444629669189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -1.5293451724573970e-05</internalNodes>
          <leafValues>
            1.3884881138801575e-01 -1.4498345553874969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 -6.6157341934740543e-03</internalNodes>
          <leafValues>
            1.6102908551692963e-01 -1.2873457372188568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 8.5226837545633316e-03</internalNodes>
          <leafValues>
            3.3824279904365540e-02 -3.8915565609931946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -1.5293451724573970e-05</internalNodes>
          <leafValues>
            1.1066167056560516e-01 -1.4549693465232849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 1.9068093970417976e-02</internalNodes>
          <leafValues>
            8.0401092767715454e-02 -3.0247226357460022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 1.8847740720957518e-03</internalNodes>
          <leafValues>
            -9.6853546798229218e-02 1.9027017056941986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 4.6334248036146164e-03</internalNodes>
          <leafValues>
            -1.3939599692821503e-01 1.5313935279846191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -3.9696300518698990e-05</internalNodes>
          <leafValues>
            1.1145274341106415e-01 -1.7141053080558777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -4.7437418252229691e-03</internalNodes>
          <leafValues>
            2.2597207129001617e-01 -7.6552793383598328e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 3.2746782526373863e-03</internalNodes>
          <leafValues>
            -6.6203221678733826e-02 2.4589750170707703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 2.0404164679348469e-03</internalNodes>
          <leafValues>
            7.1978710591793060e-02 -2.2184588015079498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -5.9347097703721374e-05</internalNodes>
          <leafValues>
            1.0573703050613403e-01 -1.7213866114616394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -2.6544021442532539e-02</internalNodes>
          <leafValues>
            2.2395458817481995e-01 -7.9686850309371948e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -5.2074342966079712e-04</internalNodes>
          <leafValues>
            -2.0706954598426819e-01 7.7955998480319977e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -4.4212880730628967e-01</internalNodes>
          <leafValues>
            -7.2916960716247559e-01 1.6790343448519707e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 6.9368426920846105e-05</internalNodes>
          <leafValues>
            -1.2699410319328308e-01 1.1026585847139359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -3.3413060009479523e-02</internalNodes>
          <leafValues>
            -6.4716923236846924e-01 1.7475323751568794e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.0164190083742142e-02</internalNodes>
          <leafValues>
            2.8938069939613342e-01 -5.2955396473407745e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -3.2326118089258671e-03</internalNodes>
          <leafValues>
            -3.9383974671363831e-01 3.6063726991415024e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -1.3714776374399662e-02</internalNodes>
          <leafValues>
            -6.8490713834762573e-01 1.8890324980020523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 3.1968029215931892e-03</internalNodes>
          <leafValues>
            -9.7236126661300659e-02 1.4179326593875885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -5.0514882802963257e-01</internalNodes>
          <leafValues>
            2.5020995736122131e-01 -6.9241680204868317e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 1.0843652999028563e-03</internalNodes>
          <leafValues>
            -1.1123682558536530e-01 1.3670812547206879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -5.4447446018457413e-03</internalNodes>
          <leafValues>
            2.2556282579898834e-01 -5.8385055512189865e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 1.6767811030149460e-02</internalNodes>
          <leafValues>
            2.5941776111721992e-02 -4.3924054503440857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 5.4695424623787403e-03</internalNodes>
          <leafValues>
            2.7931939810514450e-02 -4.1790178418159485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -2.3396438919007778e-03</internalNodes>
          <leafValues>
            1.3129693269729614e-01 -9.2606529593467712e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 1.6390645178034902e-03</internalNodes>
          <leafValues>
            -8.4454804658889771e-02 1.6304892301559448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -4.4122547842562199e-04</internalNodes>
          <leafValues>
            -1.9743077456951141e-01 7.0388771593570709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 2.4784212000668049e-03</internalNodes>
          <leafValues>
            3.4636799246072769e-02 -3.5776597261428833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 7.1770451962947845e-02</internalNodes>
          <leafValues>
            2.0987438037991524e-02 -6.0861092805862427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -4.9082651734352112e-02</internalNodes>
          <leafValues>
            -4.1180172562599182e-01 2.9687652364373207e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 7.3292870074510574e-03</internalNodes>
          <leafValues>
            -6.8526111543178558e-02 2.1449798345565796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 5.6742085143923759e-04</internalNodes>
          <leafValues>
            -1.0246902704238892e-01 1.2975291907787323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -7.5234770774841309e-03</internalNodes>
          <leafValues>
            2.0553778111934662e-01 -6.6146776080131531e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -1.1590616777539253e-03</internalNodes>
          <leafValues>
            1.2625685334205627e-01 -1.0889896005392075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -2.3272505030035973e-02</internalNodes>
          <leafValues>
            -7.6243251562118530e-01 1.7012311145663261e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 9.5659917860757560e-05</internalNodes>
          <leafValues>
            -1.6999404132366180e-01 7.4224904179573059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -5.2170500159263611e-02</internalNodes>
          <leafValues>
            -4.4779288768768311e-01 2.6856921613216400e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 3.9629554376006126e-03</internalNodes>
          <leafValues>
            3.4899692982435226e-02 -3.4947788715362549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 5.4200142621994019e-03</internalNodes>
          <leafValues>
            -5.5284541100263596e-02 2.3229184746742249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 -2.5688041932880878e-03</internalNodes>
          <leafValues>
            -2.7441805601119995e-01 4.7011990100145340e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -5.8812377974390984e-03</internalNodes>
          <leafValues>
            -3.4249719977378845e-01 3.4430488944053650e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -1.3882420957088470e-02</internalNodes>
          <leafValues>
            3.2021993398666382e-01 -4.0848772972822189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 3.3604579512029886e-03</internalNodes>
          <leafValues>
            -6.9484695792198181e-02 1.8135021626949310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 2.5963729619979858e-01</internalNodes>
          <leafValues>
            -4.7736644744873047e-02 2.6345875859260559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -6.3412669987883419e-05</internalNodes>
          <leafValues>
            8.8557370007038116e-02 -1.5299984812736511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 1.4227048959583044e-03</internalNodes>
          <leafValues>
            -8.3881653845310211e-02 1.5251334011554718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -1.5757855027914047e-02</internalNodes>
          <leafValues>
            -5.9703892469406128e-01 2.1167643368244171e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -4.8869615420699120e-03</internalNodes>
          <leafValues>
            1.4472891390323639e-01 -8.2562662661075592e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 2.7225920557975769e-01</internalNodes>
          <leafValues>
            -4.6287868171930313e-02 2.6832926273345947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 4.7732722014188766e-02</internalNodes>
          <leafValues>
            -1.9816301763057709e-02 5.3957509994506836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 -5.4366344213485718e-01</internalNodes>
          <leafValues>
            3.7173548340797424e-01 -3.1982041895389557e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 1.5680890646763146e-04</internalNodes>
          <leafValues>
            -1.3364729285240173e-01 9.3425825238227844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 1.2979598715901375e-02</internalNodes>
          <leafValues>
            7.1198843419551849e-02 -1.9175429642200470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -4.3407948687672615e-03</internalNodes>
          <leafValues>
            -3.0372589826583862e-01 4.1020099073648453e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 6.4935013651847839e-03</internalNodes>
          <leafValues>
            -5.8528319001197815e-02 1.8905925750732422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 -8.8160661980509758e-03</internalNodes>
          <leafValues>
            2.0014812052249908e-01 -6.8024419248104095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -2.4723068345338106e-03</internalNodes>
          <leafValues>
            1.9471503794193268e-01 -5.8137822896242142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -8.6790740489959717e-02</internalNodes>
          <leafValues>
            1.8805773556232452e-01 -6.6624127328395844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 -3.3637516025919467e-05</internalNodes>
          <leafValues>
            9.6258945763111115e-02 -1.2558662891387939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -1.0004289215430617e-03</internalNodes>
          <leafValues>
            -1.9265894591808319e-01 5.9277281165122986e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -9.1817826032638550e-03</internalNodes>
          <leafValues>
            1.7150239646434784e-01 -6.8403616547584534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 5.8540457393974066e-04</internalNodes>
          <leafValues>
            5.2948795258998871e-02 -2.0863357186317444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -8.7035484611988068e-03</internalNodes>
          <leafValues>
            -4.0136727690696716e-01 2.6291603222489357e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 6.6216474806424230e-05</internalNodes>
          <leafValues>
            -1.1531628668308258e-01 9.1164454817771912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -8.0225914716720581e-03</internalNodes>
          <leafValues>
            2.2162635624408722e-01 -5.5216960608959198e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 8.7964981794357300e-03</internalNodes>
          <leafValues>
            2.3339610546827316e-02 -5.1409918069839478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 1.7523621208965778e-03</internalNodes>
          <leafValues>
            -7.2786211967468262e-02 1.5970101952552795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -8.9895026758313179e-03</internalNodes>
          <leafValues>
            1.5953443944454193e-01 -7.3455981910228729e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 4.5714247971773148e-03</internalNodes>
          <leafValues>
            2.5914750993251801e-02 -4.2099124193191528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 7.3808262823149562e-04</internalNodes>
          <leafValues>
            -8.8457122445106506e-02 1.3341674208641052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -3.2888595014810562e-02</internalNodes>
          <leafValues>
            1.8506538867950439e-01 -6.1778809875249863e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 -3.6648232489824295e-03</internalNodes>
          <leafValues>
            2.3118066787719727e-01 -4.6904973685741425e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 3.1433247495442629e-03</internalNodes>
          <leafValues>
            -7.6231561601161957e-02 1.3949370384216309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 -1.0122691746801138e-03</internalNodes>
          <leafValues>
            -2.6197490096092224e-01 4.2731661349534988e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 3.3615685999393463e-02</internalNodes>
          <leafValues>
            -5.7264015078544617e-02 1.9367563724517822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -7.6716940384358168e-04</internalNodes>
          <leafValues>
            -2.3693598806858063e-01 4.8280250281095505e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 -1.8309707520529628e-03</internalNodes>
          <leafValues>
            1.2972187995910645e-01 -8.5806123912334442e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 3.3716962207108736e-04</internalNodes>
          <leafValues>
            -1.1954025179147720e-01 1.2107988446950912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -1.4935737848281860e-01</internalNodes>
          <leafValues>
            2.4201771616935730e-01 -5.0437536090612411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -1.2997386511415243e-03</internalNodes>
          <leafValues>
            -2.1543003618717194e-01 5.2114393562078476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 1.5580125618726015e-03</internalNodes>
          <leafValues>
            -7.2192288935184479e-02 1.4720824360847473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -3.9558444404974580e-04</internalNodes>
          <leafValues>
            -1.7770607769489288e-01 5.8554723858833313e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -1.5072587411850691e-03</internalNodes>
          <leafValues>
            1.3059066236019135e-01 -8.5686944425106049e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -1.7083578277379274e-03</internalNodes>
          <leafValues>
            1.6197039186954498e-01 -6.0912065207958221e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 1.1931708082556725e-02</internalNodes>
          <leafValues>
            3.4889649599790573e-02 -2.9273065924644470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -2.0920448005199432e-03</internalNodes>
          <leafValues>
            1.0841631144285202e-01 -1.0085938125848770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 3.6501442082226276e-04</internalNodes>
          <leafValues>
            -8.9174613356590271e-02 1.2668856978416443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 -3.2802028581500053e-03</internalNodes>
          <leafValues>
            1.0973160713911057e-01 -9.5317050814628601e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -1.0688886046409607e-02</internalNodes>
          <leafValues>
            -5.2995765209197998e-01 1.8679585307836533e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -4.7302143648266792e-03</internalNodes>
          <leafValues>
            1.8657113611698151e-01 -5.0221104174852371e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -9.3721393495798111e-03</internalNodes>
          <leafValues>
            1.9665420055389404e-01 -6.5036810934543610e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -1.6591270267963409e-01</internalNodes>
          <leafValues>
            -7.8730005025863647e-01 1.2444001622498035e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2400978701189160e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 16 -7.7814068645238876e-03</internalNodes>
          <leafValues>
            2.4027994275093079e-01 -1.1385408788919449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -1.4842734672129154e-02</internalNodes>
          <leafValues>
            2.8581801056861877e-01 -8.2983031868934631e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -3.4441993921063840e-04</internalNodes>
          <leafValues>
            9.0477846562862396e-02 -2.0335057377815247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 1.6610722988843918e-02</internalNodes>
          <leafValues>
            -4.8906147480010986e-02 3.2059422135353088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 6.6766198724508286e-03</internalNodes>
          <leafValues>
            -9.4577834010124207e-02 2.1593923866748810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -1.9709259504452348e-05</internalNodes>
          <leafValues>
            1.3739083707332611e-01 -1.4768883585929871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 5.4004238918423653e-03</internalNodes>
          <leafValues>
            6.8043492734432220e-02 -2.8857311606407166e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 7.3876101523637772e-03</internalNodes>
          <leafValues>
            -1.5052744746208191e-01 1.5095107257366180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -3.0931809917092323e-02</internalNodes>
          <leafValues>
            3.3649289608001709e-01 -4.5934803783893585e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 4.3349280022084713e-03</internalNodes>
          <leafValues>
            3.6370653659105301e-02 -3.6244451999664307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 9.7842728719115257e-03</internalNodes>
          <leafValues>
            5.1128603518009186e-02 -3.1300374865531921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -1.5005567111074924e-02</internalNodes>
          <leafValues>
            2.8818252682685852e-01 -4.2428236454725266e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 1.8056576373055577e-03</internalNodes>
          <leafValues>
            -8.7893269956111908e-02 1.7089873552322388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 1.7219907022081316e-05</internalNodes>
          <leafValues>
            -1.2807391583919525e-01 1.1212164908647537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 4.7748570796102285e-04</internalNodes>
          <leafValues>
            5.0905711948871613e-02 -2.8853228688240051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 2.1209039259701967e-03</internalNodes>
          <leafValues>
            4.8032298684120178e-02 -2.7947309613227844e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -5.1728435792028904e-03</internalNodes>
          <leafValues>
            1.6867560148239136e-01 -7.1895696222782135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 4.9179745838046074e-03</internalNodes>
          <leafValues>
            -8.3201467990875244e-02 1.6020803153514862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -5.2715295169036835e-05</internalNodes>
          <leafValues>
            1.0917453467845917e-01 -1.1524539440870285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 8.0220215022563934e-03</internalNodes>
          <leafValues>
            2.6423776522278786e-02 -4.0576064586639404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 4.4514341279864311e-03</internalNodes>
          <leafValues>
            3.6620836704969406e-02 -3.5331702232360840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 7.1848207153379917e-03</internalNodes>
          <leafValues>
            -7.2583094239234924e-02 1.7306910455226898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 5.3262766450643539e-03</internalNodes>
          <leafValues>
            -1.0437482595443726e-01 1.5690904855728149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -8.1397248432040215e-03</internalNodes>
          <leafValues>
            -3.0103442072868347e-01 3.7882547825574875e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 8.1328563392162323e-03</internalNodes>
          <leafValues>
            4.4542711228132248e-02 -2.8156745433807373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 -3.0527681112289429e-01</internalNodes>
          <leafValues>
            3.0720651149749756e-01 -3.8788106292486191e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 -8.3934534341096878e-03</internalNodes>
          <leafValues>
            1.2908433377742767e-01 -1.2717111408710480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -9.3186914455145597e-04</internalNodes>
          <leafValues>
            1.8332873284816742e-01 -8.3563812077045441e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 2.8371240478008986e-03</internalNodes>
          <leafValues>
            2.9583781957626343e-02 -3.9209192991256714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 -4.4964384869672358e-05</internalNodes>
          <leafValues>
            9.2433981597423553e-02 -1.3076220452785492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -2.0382853690534830e-03</internalNodes>
          <leafValues>
            1.6721576452255249e-01 -7.5599297881126404e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -4.0954946598503739e-05</internalNodes>
          <leafValues>
            9.4731926918029785e-02 -1.3941146433353424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 -2.3791138082742691e-03</internalNodes>
          <leafValues>
            1.2555253505706787e-01 -1.0072594881057739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -5.6951548904180527e-03</internalNodes>
          <leafValues>
            -2.7176412940025330e-01 4.0989719331264496e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 4.5951893553137779e-03</internalNodes>
          <leafValues>
            2.8917774558067322e-02 -3.5181716084480286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 1.8089674413204193e-03</internalNodes>
          <leafValues>
            -6.0079839080572128e-02 1.9577965140342712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 1.7622243613004684e-03</internalNodes>
          <leafValues>
            -7.2600618004798889e-02 1.5405341982841492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 -1.9085847306996584e-03</internalNodes>
          <leafValues>
            2.0621734857559204e-01 -5.2136231213808060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 3.4405319020152092e-03</internalNodes>
          <leafValues>
            3.5962041467428207e-02 -3.0210995674133301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 5.9967103879898787e-04</internalNodes>
          <leafValues>
            -8.7606936693191528e-02 1.3591328263282776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -5.0204747822135687e-04</internalNodes>
          <leafValues>
            -2.1007440984249115e-01 5.7735621929168701e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 6.9855060428380966e-03</internalNodes>
          <leafValues>
            -6.4840570092201233e-02 1.7910231649875641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 -5.8330245316028595e-02</internalNodes>
          <leafValues>
            -5.5656909942626953e-01 2.0271193236112595e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 2.9755833745002747e-01</internalNodes>
          <leafValues>
            -3.5309698432683945e-02 3.1281206011772156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -2.2414140403270721e-03</internalNodes>
          <leafValues>
            1.1702135205268860e-01 -8.4497369825839996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 1.6672810539603233e-02</internalNodes>
          <leafValues>
            4.1110120713710785e-02 -2.3589968681335449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 5.5195290769916028e-05</internalNodes>
          <leafValues>
            -1.1673150211572647e-01 8.8582590222358704e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -3.4409511834383011e-02</internalNodes>
          <leafValues>
            1.8406338989734650e-01 -6.6378854215145111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -2.3965975269675255e-03</internalNodes>
          <leafValues>
            1.6401079297065735e-01 -8.2173295319080353e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 7.7744247391819954e-04</internalNodes>
          <leafValues>
            4.4167198240756989e-02 -2.1702492237091064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -7.2526009753346443e-03</internalNodes>
          <leafValues>
            2.1742950379848480e-01 -4.8296645283699036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 6.2144920229911804e-04</internalNodes>
          <leafValues>
            -9.2310927808284760e-02 1.2646663188934326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -1.5699790310463868e-05</internalNodes>
          <leafValues>
            1.0409026592969894e-01 -1.0207901895046234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -2.9951201286166906e-03</internalNodes>
          <leafValues>
            -2.2361661493778229e-01 4.5826584100723267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 3.2313358969986439e-03</internalNodes>
          <leafValues>
            -7.3485322296619415e-02 1.5544478595256805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -2.1266119802021421e-05</internalNodes>
          <leafValues>
            1.0723220556974411e-01 -1.0324361175298691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 3.4538972377777100e-01</internalNodes>
          <leafValues>
            1.5204985626041889e-02 -7.9732078313827515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 1.9031332340091467e-04</internalNodes>
          <leafValues>
            6.8057850003242493e-02 -1.3464030623435974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 5.1027014851570129e-03</internalNodes>
          <leafValues>
            -5.6376721709966660e-02 1.7056447267532349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -1.4803938101977110e-03</internalNodes>
          <leafValues>
            1.5602906048297882e-01 -9.0179115533828735e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -4.1589802131056786e-03</internalNodes>
          <leafValues>
            1.3932695984840393e-01 -6.7533604800701141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 2.0823662634938955e-03</internalNodes>
          <leafValues>
            4.8115298151969910e-02 -2.2529037296772003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 2.1867427974939346e-02</internalNodes>
          <leafValues>
            -3.4666318446397781e-02 2.8422766923904419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -1.9086878746747971e-02</internalNodes>
          <leafValues>
            2.5010779500007629e-01 -3.4552611410617828e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -4.2631742544472218e-03</internalNodes>
          <leafValues>
            1.6134993731975555e-01 -6.4155407249927521e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 1.8288068473339081e-02</internalNodes>
          <leafValues>
            4.7197762876749039e-02 -2.1623899042606354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -1.5401553362607956e-02</internalNodes>
          <leafValues>
            -2.9201424121856689e-01 3.5231616348028183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -3.3135809935629368e-03</internalNodes>
          <leafValues>
            -2.7999383211135864e-01 3.5255808383226395e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -1.7784941941499710e-02</internalNodes>
          <leafValues>
            -2.1110181510448456e-01 4.6035155653953552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -3.4020622260868549e-03</internalNodes>
          <leafValues>
            1.7052952945232391e-01 -6.3949763774871826e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 6.3012596219778061e-03</internalNodes>
          <leafValues>
            -5.1646817475557327e-02 1.8974447250366211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -5.8751893229782581e-03</internalNodes>
          <leafValues>
            1.4417074620723724e-01 -8.3134114742279053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -8.1472899764776230e-03</internalNodes>
          <leafValues>
            -3.1318321824073792e-01 3.1086608767509460e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 1.8773738294839859e-02</internalNodes>
          <leafValues>
            1.6623908653855324e-02 -5.6816029548645020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 1.3230396434664726e-02</internalNodes>
          <leafValues>
            -3.1487349420785904e-02 3.1761354207992554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 1.6599688678979874e-03</internalNodes>
          <leafValues>
            3.9187364280223846e-02 -2.5675091147422791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -2.8280951082706451e-03</internalNodes>
          <leafValues>
            1.5446585416793823e-01 -6.1786767095327377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 7.1755073964595795e-02</internalNodes>
          <leafValues>
            1.4524247497320175e-02 -6.7761886119842529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -2.9034697217866778e-04</internalNodes>
          <leafValues>
            9.9164403975009918e-02 -9.7194872796535492e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 1.7582484360900708e-05</internalNodes>
          <leafValues>
            -9.0593181550502777e-02 1.1240130662918091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -7.3362980037927628e-03</internalNodes>
          <leafValues>
            9.9935613572597504e-02 -1.1414720118045807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -1.5276349149644375e-02</internalNodes>
          <leafValues>
            -4.5372936129570007e-01 2.5572968646883965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -1.8181322515010834e-01</internalNodes>
          <leafValues>
            -4.7104632854461670e-01 2.1118996664881706e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 1.5428858809173107e-02</internalNodes>
          <leafValues>
            -7.8188776969909668e-02 1.3744607567787170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 2.1281163208186626e-03</internalNodes>
          <leafValues>
            -6.5867960453033447e-02 1.5068793296813965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -6.6894595511257648e-04</internalNodes>
          <leafValues>
            1.4408178627490997e-01 -7.4675887823104858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 -2.3262752220034599e-03</internalNodes>
          <leafValues>
            -2.6865997910499573e-01 4.1134238243103027e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -1.9578156061470509e-03</internalNodes>
          <leafValues>
            -2.5679072737693787e-01 3.6860473453998566e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -3.6954775452613831e-02</internalNodes>
          <leafValues>
            -1.5005213022232056e-01 6.6064298152923584e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 4.6258885413408279e-03</internalNodes>
          <leafValues>
            -8.7867505848407745e-02 1.1726808547973633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -1.1938704177737236e-02</internalNodes>
          <leafValues>
            -3.2225364446640015e-01 3.0896453186869621e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -2.2158611565828323e-02</internalNodes>
          <leafValues>
            -6.2350964546203613e-01 1.4320111833512783e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 -8.2685993984341621e-03</internalNodes>
          <leafValues>
            -5.1570397615432739e-01 1.5826068818569183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 9.0629328042268753e-03</internalNodes>
          <leafValues>
            -5.0825040787458420e-02 1.7501264810562134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -3.5793725401163101e-03</internalNodes>
          <leafValues>
            1.3574628531932831e-01 -7.2004698216915131e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -5.2821338176727295e-03</internalNodes>
          <leafValues>
            -3.0052042007446289e-01 3.2862812280654907e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -6.9167956709861755e-02</internalNodes>
          <leafValues>
            -4.2632022500038147e-01 2.0651355385780334e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 1.8422568682581186e-03</internalNodes>
          <leafValues>
            -6.6334821283817291e-02 1.3884247839450836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -4.2855581268668175e-03</internalNodes>
          <leafValues>
            -3.9841774106025696e-01 2.3376386612653732e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 5.8205379173159599e-04</internalNodes>
          <leafValues>
            -8.1670716404914856e-02 1.0577700287103653e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1443356918171048e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 704 -1.1080122552812099e-02</internalNodes>
          <leafValues>
            2.9535397887229919e-01 -8.6240306496620178e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -4.2272012797184289e-04</internalNodes>
          <leafValues>
            9.7907774150371552e-02 -2.1622645854949951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -8.3482516929507256e-03</internalNodes>
          <leafValues>
            2.1600994467735291e-01 -1.0981850326061249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -2.9466734267771244e-03</internalNodes>
          <leafValues>
            -4.1571652889251709e-01 1.5123372897505760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 6.7500541917979717e-03</internalNodes>
          <leafValues>
            -4.4231444597244263e-02 2.3549287021160126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 1.5293451724573970e-05</internalNodes>
          <leafValues>
            -1.2846150994300842e-01 1.0769136995077133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 1.6862064599990845e-02</internalNodes>
          <leafValues>
            -7.9374477267265320e-02 1.7217606306076050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -5.0770929083228111e-03</internalNodes>
          <leafValues>
            -3.3653205633163452e-01 2.9871903359889984e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 5.7334557641297579e-04</internalNodes>
          <leafValues>
            -9.5964945852756500e-02 1.4595223963260651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 -7.4064619839191437e-03</internalNodes>
          <leafValues>
            1.3209630548954010e-01 -1.1666301637887955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 8.0921588232740760e-04</internalNodes>
          <leafValues>
            -9.6484236419200897e-02 1.5435267984867096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 3.9426557486876845e-04</internalNodes>
          <leafValues>
            -1.1994688957929611e-01 1.2993112206459045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 4.7047911211848259e-03</internalNodes>
          <leafValues>
            3.1559407711029053e-02 -3.8959249854087830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -4.7113485634326935e-03</internalNodes>
          <leafValues>
            -3.7176510691642761e-01 3.0087266117334366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -1.6414974816143513e-03</internalNodes>
          <leafValues>
            1.3331763446331024e-01 -8.7163887917995453e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 1.9098637858405709e-04</internalNodes>
          <leafValues>
            -1.1004229635000229e-01 1.1204458773136139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 1.3839334249496460e-02</internalNodes>
          <leafValues>
            -3.9745058864355087e-02 3.0634331703186035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 -4.8707481473684311e-03</internalNodes>
          <leafValues>
            1.1865042895078659e-01 -9.8041266202926636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -1.6410163044929504e-01</internalNodes>
          <leafValues>
            2.1587127447128296e-01 -6.3495658338069916e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 1.0153974872082472e-03</internalNodes>
          <leafValues>
            -8.8449485599994659e-02 1.5235410630702972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 -2.9496431816369295e-03</internalNodes>
          <leafValues>
            -2.7831560373306274e-01 4.2188830673694611e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -8.3692772313952446e-03</internalNodes>
          <leafValues>
            1.2193748354911804e-01 -9.1876938939094543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 1.3175993226468563e-02</internalNodes>
          <leafValues>
            -4.3750304728746414e-02 2.8417846560478210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 1.6675486695021391e-03</internalNodes>
          <leafValues>
            4.9939703196287155e-02 -2.3836989700794220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 7.5104333460330963e-02</internalNodes>
          <leafValues>
            1.3173520565032959e-02 -8.1933772563934326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 7.8709460794925690e-03</internalNodes>
          <leafValues>
            -9.7587227821350098e-02 1.0661990940570831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 -4.6074361307546496e-05</internalNodes>
          <leafValues>
            8.3140708506107330e-02 -1.3401739299297333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -5.6889783591032028e-02</internalNodes>
          <leafValues>
            -6.0730248689651489e-01 1.7240667715668678e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 2.7886973693966866e-03</internalNodes>
          <leafValues>
            -6.1651483178138733e-02 1.6944387555122375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -2.1712458692491055e-03</internalNodes>
          <leafValues>
            1.2061331421136856e-01 -9.2591263353824615e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 3.3004698343575001e-03</internalNodes>
          <leafValues>
            -9.1159187257289886e-02 1.4593787491321564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 -4.8244954086840153e-04</internalNodes>
          <leafValues>
            -1.8324096500873566e-01 5.7041704654693604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 4.2232223786413670e-03</internalNodes>
          <leafValues>
            4.7838035970926285e-02 -2.1064165234565735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 1.0804672492668033e-03</internalNodes>
          <leafValues>
            -6.5358534455299377e-02 1.4130344986915588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -1.2570392573252320e-03</internalNodes>
          <leafValues>
            1.3298846781253815e-01 -8.1733196973800659e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 2.0313989371061325e-03</internalNodes>
          <leafValues>
            4.9845710396766663e-02 -2.6382187008857727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 2.8086113743484020e-03</internalNodes>
          <leafValues>
            -6.5325826406478882e-02 1.4784371852874756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -9.6948177088052034e-05</internalNodes>
          <leafValues>
            1.0673898458480835e-01 -1.0360359400510788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 1.1236327700316906e-03</internalNodes>
          <leafValues>
            3.6651182919740677e-02 -2.8663638234138489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 7.4765260796993971e-04</internalNodes>
          <leafValues>
            -9.0518809854984283e-02 1.0863037407398224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -3.0111128091812134e-01</internalNodes>
          <leafValues>
            -7.2359448671340942e-01 1.1670142412185669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 2.9792324639856815e-03</internalNodes>
          <leafValues>
            2.6838732883334160e-02 -3.3106917142868042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 2.0666848868131638e-03</internalNodes>
          <leafValues>
            -7.5385265052318573e-02 1.2554207444190979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -5.1533039659261703e-03</internalNodes>
          <leafValues>
            -2.5958889722824097e-01 3.4293226897716522e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 4.2641088366508484e-03</internalNodes>
          <leafValues>
            -5.7136986404657364e-02 1.5892326831817627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 1.3929441338405013e-03</internalNodes>
          <leafValues>
            4.4271942228078842e-02 -2.3310585319995880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 -4.3467753566801548e-03</internalNodes>
          <leafValues>
            1.1178211122751236e-01 -8.1469349563121796e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 -1.0442906059324741e-03</internalNodes>
          <leafValues>
            1.5367938578128815e-01 -6.1923995614051819e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 2.0339998882263899e-03</internalNodes>
          <leafValues>
            4.7969728708267212e-02 -2.0750889182090759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -7.9215451842173934e-04</internalNodes>
          <leafValues>
            -1.9108547270298004e-01 4.7840274870395660e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -1.6435932368040085e-02</internalNodes>
          <leafValues>
            2.4249123036861420e-01 -4.1516132652759552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 1.3592964969575405e-03</internalNodes>
          <leafValues>
            -8.4169059991836548e-02 1.2627492845058441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -6.9891922175884247e-03</internalNodes>
          <leafValues>
            -3.4205308556556702e-01 2.6892846450209618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -6.4220529748126864e-04</internalNodes>
          <leafValues>
            1.7277644574642181e-01 -5.6246265769004822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 1.3206119649112225e-02</internalNodes>
          <leafValues>
            -2.2214170545339584e-02 4.5681348443031311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -2.3042443208396435e-03</internalNodes>
          <leafValues>
            1.2593054771423340e-01 -7.1513198316097260e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -2.0332135260105133e-02</internalNodes>
          <leafValues>
            -5.0491589307785034e-01 1.7687223851680756e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 4.2378548532724380e-03</internalNodes>
          <leafValues>
            2.2501124069094658e-02 -3.7069651484489441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 6.3551617786288261e-03</internalNodes>
          <leafValues>
            -3.2548241317272186e-02 2.8670290112495422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 2.5522284209728241e-02</internalNodes>
          <leafValues>
            3.6291796714067459e-02 -2.6745620369911194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -1.9326196706970222e-05</internalNodes>
          <leafValues>
            6.7655973136425018e-02 -1.5590049326419830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -1.2657865881919861e-02</internalNodes>
          <leafValues>
            -4.6235522627830505e-01 2.0282547920942307e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 3.0946594779379666e-04</internalNodes>
          <leafValues>
            -7.6420724391937256e-02 1.2851507961750031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -1.1014759074896574e-03</internalNodes>
          <leafValues>
            1.5040926635265350e-01 -6.6789492964744568e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -3.4661654382944107e-02</internalNodes>
          <leafValues>
            -2.2435751557350159e-01 3.8848586380481720e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -1.9195817410945892e-02</internalNodes>
          <leafValues>
            2.5741448998451233e-01 -4.2096775025129318e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 3.9908565580844879e-02</internalNodes>
          <leafValues>
            -1.0091288946568966e-02 7.4133652448654175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -1.9705343991518021e-02</internalNodes>
          <leafValues>
            -5.9683746099472046e-01 1.6578594222664833e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 2.9792863875627518e-02</internalNodes>
          <leafValues>
            -4.8444870859384537e-02 1.9269581139087677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 -7.5221164152026176e-03</internalNodes>
          <leafValues>
            -2.4906326830387115e-01 3.7045929580926895e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -1.2289207428693771e-01</internalNodes>
          <leafValues>
            -5.2012181282043457e-01 1.6875656321644783e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 5.3457622416317463e-03</internalNodes>
          <leafValues>
            -6.9375194609165192e-02 1.2839940190315247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 8.0956574529409409e-03</internalNodes>
          <leafValues>
            -6.3091330230236053e-02 1.7590993642807007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -1.6739052534103394e-01</internalNodes>
          <leafValues>
            2.1697072684764862e-01 -3.7889312952756882e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 -2.9489030130207539e-03</internalNodes>
          <leafValues>
            -2.2382263839244843e-01 3.8071397691965103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 9.3667535111308098e-04</internalNodes>
          <leafValues>
            -6.7080721259117126e-02 1.2555482983589172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 -7.5317740440368652e-02</internalNodes>
          <leafValues>
            1.5582884848117828e-01 -5.7528961449861526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 3.1263992190361023e-02</internalNodes>
          <leafValues>
            -6.0657568275928497e-02 1.8074572086334229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -1.3798602158203721e-03</internalNodes>
          <leafValues>
            -2.3452176153659821e-01 3.6278940737247467e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 1.1945744976401329e-02</internalNodes>
          <leafValues>
            2.1354144439101219e-02 -3.5579812526702881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 2.5129646528512239e-03</internalNodes>
          <leafValues>
            -4.0013555437326431e-02 1.9188669323921204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 2.0655742846429348e-03</internalNodes>
          <leafValues>
            2.1302489563822746e-02 -3.5470700263977051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 6.7956954240798950e-02</internalNodes>
          <leafValues>
            1.6940398141741753e-02 -4.1892433166503906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 1.5293451724573970e-05</internalNodes>
          <leafValues>
            -1.0130728036165237e-01 8.3206608891487122e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 1.1902620317414403e-03</internalNodes>
          <leafValues>
            -7.3981419205665588e-02 1.1552065610885620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -2.5748945772647858e-03</internalNodes>
          <leafValues>
            1.3844335079193115e-01 -6.5252818167209625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 8.2296179607510567e-04</internalNodes>
          <leafValues>
            -6.5991304814815521e-02 1.2638929486274719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -7.8084721462801099e-04</internalNodes>
          <leafValues>
            -1.8240073323249817e-01 4.5661304146051407e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 8.3351216744631529e-04</internalNodes>
          <leafValues>
            4.2221464216709137e-02 -1.8893939256668091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 3.4132292494177818e-03</internalNodes>
          <leafValues>
            -3.9469234645366669e-02 1.9088459014892578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 2.8030461072921753e-01</internalNodes>
          <leafValues>
            -1.6137076541781425e-02 4.7097480297088623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 1.6920655965805054e-02</internalNodes>
          <leafValues>
            1.8419940024614334e-02 -4.3492740392684937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -3.6051299422979355e-02</internalNodes>
          <leafValues>
            -4.9236035346984863e-01 1.4451461844146252e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -2.1883507724851370e-03</internalNodes>
          <leafValues>
            8.8118650019168854e-02 -9.1863363981246948e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 1.9702734425663948e-03</internalNodes>
          <leafValues>
            -5.4843921214342117e-02 1.5074253082275391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -1.0185535997152328e-01</internalNodes>
          <leafValues>
            -4.1383916139602661e-01 2.2370016202330589e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -1.0459888726472855e-03</internalNodes>
          <leafValues>
            1.1591999977827072e-01 -7.4675701558589935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 6.4808504248503596e-05</internalNodes>
          <leafValues>
            -1.0995472967624664e-01 8.2664951682090759e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 -9.3936212360858917e-03</internalNodes>
          <leafValues>
            1.2979477643966675e-01 -6.2290109694004059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -4.5541748404502869e-02</internalNodes>
          <leafValues>
            -5.0262826681137085e-01 1.4518215321004391e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1373631181195378e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 801 -5.2210157737135887e-03</internalNodes>
          <leafValues>
            2.3981520533561707e-01 -1.0161950439214706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -5.3980993106961250e-03</internalNodes>
          <leafValues>
            2.0278082787990570e-01 -1.0846488177776337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -1.8408192772767507e-05</internalNodes>
          <leafValues>
            1.1199355125427246e-01 -1.9532382488250732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 -5.7514170184731483e-03</internalNodes>
          <leafValues>
            1.0886257886886597e-01 -1.5471275150775909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 -3.8800157199148089e-05</internalNodes>
          <leafValues>
            1.7025189101696014e-01 -1.0654489696025848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 -4.5387474528979510e-05</internalNodes>
          <leafValues>
            6.9121867418289185e-02 -1.9155141711235046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 1.2544809142127633e-03</internalNodes>
          <leafValues>
            -8.9685149490833282e-02 1.6549536585807800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 9.0663263108581305e-04</internalNodes>
          <leafValues>
            5.9830311685800552e-02 -2.7771013975143433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -8.0441348254680634e-03</internalNodes>
          <leafValues>
            2.2096724808216095e-01 -6.3052035868167877e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 3.1272871419787407e-03</internalNodes>
          <leafValues>
            -1.0154132544994354e-01 1.4970730245113373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 7.2026839479804039e-03</internalNodes>
          <leafValues>
            -4.9356218427419662e-02 2.4639968574047089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 5.1823689136654139e-04</internalNodes>
          <leafValues>
            4.4241733849048615e-02 -2.7722048759460449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 1.7422224118490703e-05</internalNodes>
          <leafValues>
            -1.5470306575298309e-01 8.2329243421554565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 -7.1333348751068115e-03</internalNodes>
          <leafValues>
            1.2427661567926407e-01 -1.1028361320495605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -1.9917765166610479e-03</internalNodes>
          <leafValues>
            -2.6848885416984558e-01 5.7941563427448273e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 4.0308469906449318e-03</internalNodes>
          <leafValues>
            -4.8836659640073776e-02 2.2766236960887909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 1.4858226059004664e-03</internalNodes>
          <leafValues>
            -8.9713513851165771e-02 1.6465245187282562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -3.2945914426818490e-05</internalNodes>
          <leafValues>
            9.8200045526027679e-02 -1.1384853720664978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 1.9560537111829035e-05</internalNodes>
          <leafValues>
            -1.1976175755262375e-01 9.2809155583381653e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -7.9247206449508667e-02</internalNodes>
          <leafValues>
            2.0549410581588745e-01 -5.5719919502735138e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 3.2292138785123825e-03</internalNodes>
          <leafValues>
            -5.4133523255586624e-02 2.2255326807498932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 8.1958342343568802e-03</internalNodes>
          <leafValues>
            6.5094195306301117e-02 -1.6171723604202271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 3.4595886245369911e-03</internalNodes>
          <leafValues>
            4.7530986368656158e-02 -2.7743837237358093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 -4.0059550665318966e-03</internalNodes>
          <leafValues>
            1.8460263311862946e-01 -4.9056146293878555e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 -5.1727816462516785e-02</internalNodes>
          <leafValues>
            -8.2283562421798706e-01 5.4880939424037933e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 8.5158087313175201e-03</internalNodes>
          <leafValues>
            2.3683190345764160e-02 -3.7352791428565979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 4.0943247079849243e-01</internalNodes>
          <leafValues>
            1.9138162955641747e-02 -5.0142806768417358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 -6.2376715242862701e-02</internalNodes>
          <leafValues>
            -8.0215471982955933e-01 1.0185998864471912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 2.7573935221880674e-04</internalNodes>
          <leafValues>
            -9.2191100120544434e-02 1.0864958912134171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 -1.3599710538983345e-02</internalNodes>
          <leafValues>
            1.4892043173313141e-01 -7.2139248251914978e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 5.9245212469249964e-04</internalNodes>
          <leafValues>
            -1.3836172223091125e-01 8.5598662495613098e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -3.0483998125419021e-04</internalNodes>
          <leafValues>
            -1.6767969727516174e-01 5.9859830886125565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 9.6366778016090393e-03</internalNodes>
          <leafValues>
            -5.3776599466800690e-02 1.8817356228828430e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 -3.5120132379233837e-03</internalNodes>
          <leafValues>
            1.3412724435329437e-01 -8.8748149573802948e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 4.6827364712953568e-03</internalNodes>
          <leafValues>
            3.0332328751683235e-02 -3.3425015211105347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -1.2992745265364647e-02</internalNodes>
          <leafValues>
            1.7672730982303619e-01 -5.6932128965854645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 2.9839042690582573e-04</internalNodes>
          <leafValues>
            6.1088081449270248e-02 -1.5841168165206909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 3.7641059607267380e-03</internalNodes>
          <leafValues>
            -6.2209285795688629e-02 1.5283553302288055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 -3.0686672776937485e-02</internalNodes>
          <leafValues>
            -5.8634573221206665e-01 2.0415153354406357e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -1.8382585039944388e-05</internalNodes>
          <leafValues>
            7.1399413049221039e-02 -1.2956616282463074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 -6.6904420964419842e-03</internalNodes>
          <leafValues>
            -4.3744537234306335e-01 2.0572237670421600e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 6.1766756698489189e-03</internalNodes>
          <leafValues>
            -5.3939621895551682e-02 1.6703745722770691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 -2.8532997239381075e-03</internalNodes>
          <leafValues>
            1.4835661649703979e-01 -6.5964296460151672e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 -5.6046582758426666e-02</internalNodes>
          <leafValues>
            -2.7483487129211426e-01 4.0399830788373947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 5.8686421252787113e-03</internalNodes>
          <leafValues>
            1.7925368621945381e-02 -4.8863488435745239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 1.7692001536488533e-02</internalNodes>
          <leafValues>
            8.8360570371150970e-03 -8.8813263177871704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 -2.4302157107740641e-03</internalNodes>
          <leafValues>
            -3.0666741728782654e-01 2.4067858234047890e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 4.7946535050868988e-03</internalNodes>
          <leafValues>
            -6.9463498890399933e-02 1.3355173170566559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 2.6931036263704300e-03</internalNodes>
          <leafValues>
            -7.6889283955097198e-02 1.5221944451332092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 2.1304299589246511e-03</internalNodes>
          <leafValues>
            -6.8672172725200653e-02 1.3356019556522369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 -7.1142595261335373e-03</internalNodes>
          <leafValues>
            1.2052965909242630e-01 -8.1961564719676971e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 5.9910374693572521e-04</internalNodes>
          <leafValues>
            -8.0946624279022217e-02 1.1523397266864777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 1.6274565458297729e-01</internalNodes>
          <leafValues>
            -2.6490308344364166e-02 3.5195040702819824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 2.6454938575625420e-02</internalNodes>
          <leafValues>
            2.5821013376116753e-02 -3.7383243441581726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 5.0748386420309544e-03</internalNodes>
          <leafValues>
            4.4088032096624374e-02 -2.0908732712268829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 5.8829545741900802e-04</internalNodes>
          <leafValues>
            -7.5838439166545868e-02 1.2077030539512634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 4.3480335734784603e-03</internalNodes>
          <leafValues>
            -5.8298889547586441e-02 1.4572745561599731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 -5.2863350138068199e-03</internalNodes>
          <leafValues>
            1.1289786547422409e-01 -7.9996317625045776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 4.6078399755060673e-03</internalNodes>
          <leafValues>
            2.9273364692926407e-02 -2.9413348436355591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 -4.6676564961671829e-03</internalNodes>
          <leafValues>
            -2.9987025260925293e-01 2.6397086679935455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 2.1739124786108732e-03</internalNodes>
          <leafValues>
            -6.5602190792560577e-02 1.2055831402540207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -1.8841964192688465e-03</internalNodes>
          <leafValues>
            1.4312914013862610e-01 -7.7651582658290863e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 5.5655166506767273e-02</internalNodes>
          <leafValues>
            -1.1047868058085442e-02 7.0050632953643799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 -2.9591512866318226e-03</internalNodes>
          <leafValues>
            -2.4727840721607208e-01 3.4495148807764053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 1.5568999573588371e-02</internalNodes>
          <leafValues>
            -1.5570614486932755e-02 5.5726861953735352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -1.9663138315081596e-02</internalNodes>
          <leafValues>
            -7.4059408903121948e-01 1.3326440937817097e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 -3.5581777337938547e-03</internalNodes>
          <leafValues>
            -2.2487245500087738e-01 3.0274666845798492e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 3.6758999340236187e-03</internalNodes>
          <leafValues>
            -6.9250822067260742e-02 1.3008254766464233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 8.0377084668725729e-04</internalNodes>
          <leafValues>
            3.6632493138313293e-02 -2.0227363705635071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -4.7665521502494812e-02</internalNodes>
          <leafValues>
            -2.9746478796005249e-01 2.6184905320405960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 1.5223281225189567e-03</internalNodes>
          <leafValues>
            -6.7053146660327911e-02 1.2772503495216370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 6.5191276371479034e-04</internalNodes>
          <leafValues>
            4.4413361698389053e-02 -1.8362519145011902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 6.8824551999568939e-04</internalNodes>
          <leafValues>
            -8.6893767118453979e-02 1.0552623122930527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 2.7314561884850264e-03</internalNodes>
          <leafValues>
            -3.1774006783962250e-02 2.9585501551628113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 4.7317571938037872e-02</internalNodes>
          <leafValues>
            -1.5007561072707176e-02 5.4548460245132446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 -6.1845016898587346e-04</internalNodes>
          <leafValues>
            -1.9012711942195892e-01 4.4216856360435486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 -1.8256409020978026e-05</internalNodes>
          <leafValues>
            7.7762186527252197e-02 -1.1672945320606232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 5.7978574186563492e-03</internalNodes>
          <leafValues>
            3.0666477978229523e-02 -2.8156292438507080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 -4.4833952561020851e-03</internalNodes>
          <leafValues>
            2.2722539305686951e-01 -4.5248668640851974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 9.1244920622557402e-04</internalNodes>
          <leafValues>
            -7.5406037271022797e-02 1.1148846894502640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 -2.4099733680486679e-02</internalNodes>
          <leafValues>
            2.0169557631015778e-01 -4.1694704443216324e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 4.1488255374133587e-04</internalNodes>
          <leafValues>
            -1.0680161416530609e-01 7.5909458100795746e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 1.2833084911108017e-03</internalNodes>
          <leafValues>
            -8.0044105648994446e-02 1.0852872580289841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 9.3469989951699972e-04</internalNodes>
          <leafValues>
            -6.8919941782951355e-02 1.2144948542118073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 877 -6.0348338447511196e-03</internalNodes>
          <leafValues>
            -2.8113207221031189e-01 2.7085179463028908e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 9.8937060683965683e-03</internalNodes>
          <leafValues>
            -5.0286866724491119e-02 1.8797257542610168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 878 4.5658750459551811e-03</internalNodes>
          <leafValues>
            3.6596342921257019e-02 -2.2034382820129395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 -5.0272755324840546e-02</internalNodes>
          <leafValues>
            -3.6614066362380981e-01 2.0796922966837883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 -1.0223250137642026e-03</internalNodes>
          <leafValues>
            -1.5778359770774841e-01 4.8197645694017410e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 1.1264046188443899e-03</internalNodes>
          <leafValues>
            -6.4013577997684479e-02 1.2666778266429901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 -4.7089322470128536e-04</internalNodes>
          <leafValues>
            -1.7862556874752045e-01 4.3482780456542969e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 883 4.5681698247790337e-03</internalNodes>
          <leafValues>
            -3.5086233168840408e-02 2.2841523587703705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 -1.0409583337605000e-03</internalNodes>
          <leafValues>
            9.7131311893463135e-02 -9.9248468875885010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 -2.6432834565639496e-03</internalNodes>
          <leafValues>
            1.1729080229997635e-01 -7.3492594063282013e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 7.1209087967872620e-02</internalNodes>
          <leafValues>
            2.4374602362513542e-02 -3.5727936029434204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 -9.1136783361434937e-02</internalNodes>
          <leafValues>
            -6.6436702013015747e-01 1.2595206499099731e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 -1.0255428403615952e-01</internalNodes>
          <leafValues>
            -6.7972236871719360e-01 8.8130366057157516e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 -2.7493048459291458e-02</internalNodes>
          <leafValues>
            -5.7257521152496338e-01 1.0922185145318508e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 3.3278960734605789e-02</internalNodes>
          <leafValues>
            4.6578988432884216e-02 -1.5575869381427765e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 -1.9536111503839493e-02</internalNodes>
          <leafValues>
            1.3050670921802521e-01 -6.3009515404701233e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1414820440113544e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 267 -1.3116300106048584e-02</internalNodes>
          <leafValues>
            2.3628509044647217e-01 -9.6218116581439972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 -1.5600001439452171e-02</internalNodes>
          <leafValues>
            1.3664515316486359e-01 -1.0895935446023941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -4.9742251576390117e-05</internalNodes>
          <leafValues>
            8.2225516438484192e-02 -1.7839993536472321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 -7.6370467431843281e-03</internalNodes>
          <leafValues>
            2.1665790677070618e-01 -6.5320037305355072e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 894 4.3379189446568489e-04</internalNodes>
          <leafValues>
            -1.1209835857152939e-01 1.4767576754093170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 895 6.8305637687444687e-03</internalNodes>
          <leafValues>
            -3.4420751035213470e-02 2.4590700864791870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 896 -1.2708227150142193e-03</internalNodes>
          <leafValues>
            1.6436119377613068e-01 -8.2749791443347931e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 897 1.9714755471795797e-03</internalNodes>
          <leafValues>
            4.3691713362932205e-02 -2.7494263648986816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 898 -1.4262845070334151e-05</internalNodes>
          <leafValues>
            1.0416071861982346e-01 -1.3519912958145142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 899 -1.1249879002571106e-01</internalNodes>
          <leafValues>
            2.3641192913055420e-01 -6.1064962297677994e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 900 8.5696438327431679e-03</internalNodes>
          <leafValues>
            5.5739481002092361e-02 -3.8123288750648499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 901 3.5778932273387909e-02</internalNodes>
          <leafValues>
            -4.7302190214395523e-03 -4.1322994232177734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 902 8.0168327258434147e-05</internalNodes>
          <leafValues>
            -9.7859203815460205e-02 1.1951945722103119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 903 -7.7598378062248230e-02</internalNodes>
          <leafValues>
            1.0683492571115494e-01 -1.1079573631286621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 904 -5.0910958088934422e-04</internalNodes>
          <leafValues>
            -1.8194530904293060e-01 7.2203047573566437e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 905 -1.5835713595151901e-02</internalNodes>
          <leafValues>
            1.2777569890022278e-01 -8.6435519158840179e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 906 3.2337507582269609e-04</internalNodes>
          <leafValues>
            -9.8971001803874969e-02 1.3268689811229706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 2.0726909860968590e-03</internalNodes>
          <leafValues>
            5.1283072680234909e-02 -2.5354123115539551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 907 8.6979009211063385e-04</internalNodes>
          <leafValues>
            -7.3637127876281738e-02 1.4609697461128235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 908 -4.7209667973220348e-03</internalNodes>
          <leafValues>
            1.5849764645099640e-01 -6.2122669070959091e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 909 2.6497785001993179e-03</internalNodes>
          <leafValues>
            -7.7069938182830811e-02 1.4751045405864716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 910 -2.0552620117086917e-04</internalNodes>
          <leafValues>
            1.0319583863019943e-01 -1.1811663210391998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 911 -1.2248713523149490e-02</internalNodes>
          <leafValues>
            1.7224243283271790e-01 -7.4888199567794800e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -4.2867963202297688e-05</internalNodes>
          <leafValues>
            8.9888505637645721e-02 -1.2125213444232941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 912 2.5339785497635603e-03</internalNodes>
          <leafValues>
            -9.0189956128597260e-02 1.2531517446041107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 913 8.3213803009130061e-05</internalNodes>
          <leafValues>
            -9.1830834746360779e-02 1.2308894842863083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 914 3.5764321219176054e-03</internalNodes>
          <leafValues>
            3.5870045423507690e-02 -2.4523925781250000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 915 1.1281145270913839e-03</internalNodes>
          <leafValues>
            -9.4546310603618622e-02 1.0447053611278534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 916 2.7686716057360172e-03</internalNodes>
          <leafValues>
            4.0393270552158356e-02 -2.5166383385658264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 917 8.4734812378883362e-02</internalNodes>
          <leafValues>
            3.7185858935117722e-02 -2.4622017145156860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 918 -2.2504648193717003e-02</internalNodes>
          <leafValues>
            1.6145391762256622e-01 -6.3131578266620636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 919 -6.1054818332195282e-02</internalNodes>
          <leafValues>
            -6.1726975440979004e-01 1.7312658950686455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 920 -1.0901114437729120e-03</internalNodes>
          <leafValues>
            1.2598636746406555e-01 -7.8271687030792236e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 921 2.4142377078533173e-03</internalNodes>
          <leafValues>
            -8.3775654435157776e-02 1.4124077558517456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 922 2.1954725962132215e-03</internalNodes>
          <leafValues>
            4.0764782577753067e-02 -2.6066297292709351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 923 -1.0322563350200653e-02</internalNodes>
          <leafValues>
            -1.9394373893737793e-01 4.5956946909427643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 924 -2.1881028078496456e-03</internalNodes>
          <leafValues>
            1.5075372159481049e-01 -6.2832929193973541e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 -3.9568491047248244e-04</internalNodes>
          <leafValues>
            -1.8421860039234161e-01 5.2390117198228836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 1.4712353004142642e-04</internalNodes>
          <leafValues>
            6.5605722367763519e-02 -1.4289602637290955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 926 6.3021760433912277e-03</internalNodes>
          <leafValues>
            2.4645756930112839e-02 -3.0229416489601135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 927 1.5058834105730057e-03</internalNodes>
          <leafValues>
            -5.1970113068819046e-02 1.6573052108287811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 928 -1.4790028799325228e-03</internalNodes>
          <leafValues>
            1.8206325173377991e-01 -5.3362347185611725e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 929 1.7264967784285545e-02</internalNodes>
          <leafValues>
            -9.3943933025002480e-03 7.1962612867355347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 930 -1.7900741659104824e-03</internalNodes>
          <leafValues>
            -2.0615290105342865e-01 4.0901698172092438e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 931 -4.1054743342101574e-03</internalNodes>
          <leafValues>
            1.5325847268104553e-01 -5.5849947035312653e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 932 6.0261145234107971e-02</internalNodes>
          <leafValues>
            -1.4702342450618744e-02 4.9053880572319031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 933 -6.6495612263679504e-02</internalNodes>
          <leafValues>
            1.9842244684696198e-01 -4.0927771478891373e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 934 2.9469816945493221e-03</internalNodes>
          <leafValues>
            -7.9897984862327576e-02 1.2112125009298325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 935 -4.6458318829536438e-03</internalNodes>
          <leafValues>
            1.1249930411577225e-01 -8.9636512100696564e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 9.5746980514377356e-04</internalNodes>
          <leafValues>
            3.8829628378152847e-02 -2.2299416363239288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 936 -3.5106334835290909e-02</internalNodes>
          <leafValues>
            -6.5544688701629639e-01 1.2925090268254280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 937 9.3513604952022433e-04</internalNodes>
          <leafValues>
            -9.1957382857799530e-02 8.6306743323802948e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 938 5.9117013588547707e-03</internalNodes>
          <leafValues>
            -4.5589469373226166e-02 1.9868765771389008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 939 -1.7887782305479050e-02</internalNodes>
          <leafValues>
            -3.3102658390998840e-01 2.7535766363143921e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 940 -8.8342688977718353e-03</internalNodes>
          <leafValues>
            1.2736959755420685e-01 -6.4836710691452026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 941 1.1064724624156952e-01</internalNodes>
          <leafValues>
            -2.9992377385497093e-02 3.0735942721366882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 942 -3.8358450401574373e-03</internalNodes>
          <leafValues>
            9.5895208418369293e-02 -8.2582995295524597e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 943 1.6379060689359903e-03</internalNodes>
          <leafValues>
            -6.8033702671527863e-02 1.3330605626106262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 944 1.5794560313224792e-02</internalNodes>
          <leafValues>
            -3.3813655376434326e-02 2.4849663674831390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 945 9.3041062355041504e-03</internalNodes>
          <leafValues>
            2.6910411193966866e-02 -3.1353387236595154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 946 -4.4198315590620041e-03</internalNodes>
          <leafValues>
            -2.2272409498691559e-01 3.5766232758760452e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 947 -1.8302970565855503e-03</internalNodes>
          <leafValues>
            1.1292060464620590e-01 -7.2791658341884613e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -1.8942555470857769e-05</internalNodes>
          <leafValues>
            6.5743610262870789e-02 -1.1663935333490372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 948 9.5939333550632000e-04</internalNodes>
          <leafValues>
            -4.9775339663028717e-02 1.8950834870338440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 949 2.0143075380474329e-03</internalNodes>
          <leafValues>
            4.5548167079687119e-02 -1.8305142223834991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 950 7.0100382436066866e-04</internalNodes>
          <leafValues>
            -7.1370527148246765e-02 1.0553752630949020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 951 4.1070999577641487e-03</internalNodes>
          <leafValues>
            -4.4414244592189789e-02 1.7601475119590759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 952 -1.7422224118490703e-05</internalNodes>
          <leafValues>
            5.8546777814626694e-02 -1.2554705142974854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 953 -1.9348824862390757e-03</internalNodes>
          <leafValues>
            9.9829249083995819e-02 -8.5801780223846436e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 954 2.8894381830468774e-04</internalNodes>
          <leafValues>
            -8.7196081876754761e-02 1.0513146221637726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 955 9.4647699734196067e-04</internalNodes>
          <leafValues>
            -8.9964359998703003e-02 9.1230779886245728e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 956 2.0291019231081009e-02</internalNodes>
          <leafValues>
            4.1223008185625076e-02 -1.9958980381488800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 957 5.6684976443648338e-03</internalNodes>
          <leafValues>
            -5.8448553085327148e-02 1.4778360724449158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 958 -3.4677281510084867e-03</internalNodes>
          <leafValues>
            -2.4853762984275818e-01 3.0626730993390083e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 959 1.7262158216908574e-03</internalNodes>
          <leafValues>
            2.4860365316271782e-02 -3.1239584088325500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 960 2.3108612746000290e-02</internalNodes>
          <leafValues>
            1.2893002480268478e-02 -5.7638961076736450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 961 4.7310219088103622e-05</internalNodes>
          <leafValues>
            -7.5257159769535065e-02 9.7743354737758636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 962 7.0151372347027063e-04</internalNodes>
          <leafValues>
            -6.8539619445800781e-02 1.0543783009052277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 963 1.2840157141909003e-03</internalNodes>
          <leafValues>
            -5.0316795706748962e-02 1.3462629914283752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 964 3.2035824842751026e-03</internalNodes>
          <leafValues>
            2.7281651273369789e-02 -2.6330915093421936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 965 -4.6006513002794236e-05</internalNodes>
          <leafValues>
            7.6622113585472107e-02 -9.2647440731525421e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 966 5.4358714260160923e-04</internalNodes>
          <leafValues>
            4.8219855874776840e-02 -1.6042338311672211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 967 5.3502595983445644e-04</internalNodes>
          <leafValues>
            -6.1174359172582626e-02 1.1449142545461655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 968 2.8827212750911713e-02</internalNodes>
          <leafValues>
            2.6540851220488548e-02 -3.0824440717697144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 969 1.1650819797068834e-03</internalNodes>
          <leafValues>
            4.7369211912155151e-02 -1.4715585112571716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 970 2.4640654027462006e-01</internalNodes>
          <leafValues>
            2.9042521491646767e-02 -2.5601306557655334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 971 -7.3469737544655800e-03</internalNodes>
          <leafValues>
            2.1128250658512115e-01 -3.4905105829238892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 972 -3.4536056220531464e-02</internalNodes>
          <leafValues>
            -4.3073633313179016e-01 2.0583393052220345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 973 -2.3831299040466547e-03</internalNodes>
          <leafValues>
            1.1757850646972656e-01 -6.4015164971351624e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -1.9983474630862474e-03</internalNodes>
          <leafValues>
            1.1898963153362274e-01 -5.8405932039022446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 974 -2.3882936220616102e-03</internalNodes>
          <leafValues>
            -2.0041605830192566e-01 3.6955211311578751e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 975 3.4693504858296365e-05</internalNodes>
          <leafValues>
            -8.2192964851856232e-02 8.9370459318161011e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 976 1.9290681928396225e-02</internalNodes>
          <leafValues>
            -2.8991524130105972e-02 3.0286222696304321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 977 1.0998521745204926e-01</internalNodes>
          <leafValues>
            -1.4721496962010860e-02 4.9781501293182373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 978 -3.1859528273344040e-02</internalNodes>
          <leafValues>
            -6.2500250339508057e-01 1.3886680826544762e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 979 2.3149424232542515e-03</internalNodes>
          <leafValues>
            -4.7258749604225159e-02 1.5381242334842682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 980 3.7322513526305556e-04</internalNodes>
          <leafValues>
            -5.5669941008090973e-02 1.1892798542976379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -1.8942555470857769e-05</internalNodes>
          <leafValues>
            6.0198079794645309e-02 -1.1781281977891922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 981 7.4449181556701660e-03</internalNodes>
          <leafValues>
            2.1756395697593689e-02 -3.0187183618545532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 982 -1.2605095282196999e-02</internalNodes>
          <leafValues>
            1.1913728713989258e-01 -6.2947966158390045e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0928189530968666e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 290 -1.1113319545984268e-02</internalNodes>
          <leafValues>
            2.3888313770294189e-01 -7.6162219047546387e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 983 -3.4245126880705357e-03</internalNodes>
          <leafValues>
            2.0876196026802063e-01 -7.4720129370689392e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 984 -1.5293451724573970e-05</internalNodes>
          <leafValues>
            6.1895698308944702e-02 -2.0349170267581940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -4.1526928544044495e-03</internalNodes>
          <leafValues>
            1.5427380800247192e-01 -8.3118267357349396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 985 -7.7116051688790321e-03</internalNodes>
          <leafValues>
            1.8121893703937531e-01 -6.2865771353244781e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 986 1.6825699713081121e-03</internalNodes>
          <leafValues>
            -1.0021541267633438e-01 1.4338316023349762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 987 -6.5765474573709071e-05</internalNodes>
          <leafValues>
            1.1977327615022659e-01 -1.2522031366825104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 988 2.8723687864840031e-03</internalNodes>
          <leafValues>
            -7.7625691890716553e-02 1.5455627441406250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 989 -2.0486710127443075e-04</internalNodes>
          <leafValues>
            -9.7594715654850006e-02 1.1348320543766022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 990 -4.7767059877514839e-03</internalNodes>
          <leafValues>
            1.1039851605892181e-01 -1.1030811071395874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 991 -4.3691492464859039e-05</internalNodes>
          <leafValues>
            1.1674949526786804e-01 -1.2717448174953461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 992 1.3279701815918088e-03</internalNodes>
          <leafValues>
            -8.6661480367183685e-02 1.4325574040412903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 993 2.6179458945989609e-03</internalNodes>
          <leafValues>
            5.6966505944728851e-02 -2.5805911421775818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 994 -1.4573383377864957e-03</internalNodes>
          <leafValues>
            1.2233337014913559e-01 -8.3320975303649902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 4.3568275868892670e-03</internalNodes>
          <leafValues>
            -7.7839866280555725e-02 1.6067074239253998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 995 -1.2203026562929153e-03</internalNodes>
          <leafValues>
            1.2995950877666473e-01 -8.0834709107875824e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 996 -8.5974432528018951e-02</internalNodes>
          <leafValues>
            -5.6487631797790527e-01 1.8954684957861900e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 997 7.3854380752891302e-04</internalNodes>
          <leafValues>
            5.0310671329498291e-02 -2.0578727126121521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -4.9954156565945596e-05</internalNodes>
          <leafValues>
            7.8607589006423950e-02 -1.2964649498462677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 998 3.7079011090099812e-03</internalNodes>
          <leafValues>
            4.2710877954959869e-02 -1.9156675040721893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 999 1.8228354165330529e-03</internalNodes>
          <leafValues>
            -4.5083787292242050e-02 1.8816068768501282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1000 2.2223221603780985e-03</internalNodes>
          <leafValues>
            -5.3686473518610001e-02 1.7570881545543671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1001 8.0784305464476347e-04</internalNodes>
          <leafValues>
            -1.0253407061100006e-01 1.0372816026210785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1002 -4.5415811473503709e-04</internalNodes>
          <leafValues>
            1.0901689529418945e-01 -9.0675532817840576e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1003 -7.8397244215011597e-03</internalNodes>
          <leafValues>
            1.0575116425752640e-01 -8.8014483451843262e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -7.4093863368034363e-03</internalNodes>
          <leafValues>
            1.5260486304759979e-01 -6.5038703382015228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1004 3.8608596660196781e-03</internalNodes>
          <leafValues>
            2.8300249949097633e-02 -3.4280389547348022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 1.2758406810462475e-02</internalNodes>
          <leafValues>
            -4.8457339406013489e-02 2.1855211257934570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1005 5.8764829300343990e-03</internalNodes>
          <leafValues>
            3.4526180475950241e-02 -2.6415565609931946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1006 3.0655728187412024e-04</internalNodes>
          <leafValues>
            -1.1109063029289246e-01 8.4611110389232635e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1007 -4.9687493592500687e-03</internalNodes>
          <leafValues>
            1.8069423735141754e-01 -6.6073603928089142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1008 -5.8625712990760803e-03</internalNodes>
          <leafValues>
            1.7398901283740997e-01 -5.5225163698196411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 2.4142565671354532e-03</internalNodes>
          <leafValues>
            -7.7313564717769623e-02 1.3423259556293488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 966 -7.2713429108262062e-04</internalNodes>
          <leafValues>
            -2.0999540388584137e-01 4.8664271831512451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1009 -1.6501344362040982e-05</internalNodes>
          <leafValues>
            7.5530104339122772e-02 -1.1196502298116684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1010 1.1335798772051930e-03</internalNodes>
          <leafValues>
            3.9166312664747238e-02 -2.3251855373382568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1011 1.6969013959169388e-03</internalNodes>
          <leafValues>
            -5.9672489762306213e-02 1.5063573420047760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1012 -2.5170536246150732e-03</internalNodes>
          <leafValues>
            -2.4158339202404022e-01 3.4383151680231094e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1013 8.0381259322166443e-03</internalNodes>
          <leafValues>
            -4.7089677304029465e-02 1.7595827579498291e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1014 -1.4446640852838755e-03</internalNodes>
          <leafValues>
            1.2322755903005600e-01 -7.2816580533981323e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1015 -2.3908406496047974e-01</internalNodes>
          <leafValues>
            1.8100161850452423e-01 -5.4041109979152679e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1016 1.6171432798728347e-04</internalNodes>
          <leafValues>
            -1.2159003317356110e-01 8.6024478077888489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1017 -2.3460427764803171e-03</internalNodes>
          <leafValues>
            1.7177876830101013e-01 -4.8808265477418900e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1018 3.5827142000198364e-01</internalNodes>
          <leafValues>
            -2.0977867767214775e-02 4.3243834376335144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1019 -3.7317042006179690e-04</internalNodes>
          <leafValues>
            -1.5815262496471405e-01 5.5309571325778961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1020 -1.6382624162361026e-03</internalNodes>
          <leafValues>
            1.2428266555070877e-01 -6.4742639660835266e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -8.8531225919723511e-02</internalNodes>
          <leafValues>
            -2.9339933395385742e-01 2.6724698022007942e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1021 -3.3141620457172394e-02</internalNodes>
          <leafValues>
            -6.5176117420196533e-01 1.0543875396251678e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -1.2304450501687825e-04</internalNodes>
          <leafValues>
            6.9805413484573364e-02 -1.1532223224639893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1022 -9.8248403519392014e-03</internalNodes>
          <leafValues>
            -1.3507080078125000e-01 6.0685466974973679e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1023 -4.7887384891510010e-02</internalNodes>
          <leafValues>
            -1.9955545663833618e-01 4.4324889779090881e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1024 -2.4484274908900261e-03</internalNodes>
          <leafValues>
            1.5337724983692169e-01 -6.7250676453113556e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1025 2.8077838942408562e-03</internalNodes>
          <leafValues>
            -4.9866031855344772e-02 1.7609085142612457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1026 -2.5038691237568855e-03</internalNodes>
          <leafValues>
            -1.7035631835460663e-01 5.0975494086742401e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1027 3.5695279948413372e-03</internalNodes>
          <leafValues>
            -4.8959840089082718e-02 1.9106373190879822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1028 -1.9548516720533371e-03</internalNodes>
          <leafValues>
            1.4156039059162140e-01 -6.0861643403768539e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1029 -4.7656716778874397e-03</internalNodes>
          <leafValues>
            1.8967768549919128e-01 -4.3135263025760651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -2.0084509742446244e-05</internalNodes>
          <leafValues>
            6.8730197846889496e-02 -1.2609274685382843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1030 -2.6258109137415886e-03</internalNodes>
          <leafValues>
            1.0761516541242599e-01 -8.0257929861545563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -3.4224917180836201e-03</internalNodes>
          <leafValues>
            -2.4358560144901276e-01 3.7219718098640442e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1031 3.1213648617267609e-02</internalNodes>
          <leafValues>
            2.2068077698349953e-02 -3.3195799589157104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1032 -4.2150285094976425e-02</internalNodes>
          <leafValues>
            -5.0727444887161255e-01 1.3500223867595196e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1033 8.2823773846030235e-04</internalNodes>
          <leafValues>
            -6.2590472400188446e-02 1.2593765556812286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1034 2.5481381453573704e-03</internalNodes>
          <leafValues>
            3.2485753297805786e-02 -2.5674435496330261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1035 -3.1055649742484093e-04</internalNodes>
          <leafValues>
            -1.6164623200893402e-01 4.8182740807533264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1036 -2.9299049638211727e-03</internalNodes>
          <leafValues>
            1.9529211521148682e-01 -4.0781404823064804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -2.5570631027221680e-02</internalNodes>
          <leafValues>
            -1.7999443411827087e-01 5.0870075821876526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1037 -2.2379315923899412e-03</internalNodes>
          <leafValues>
            1.8319088220596313e-01 -5.3791388869285583e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1038 -6.7573767155408859e-03</internalNodes>
          <leafValues>
            -3.0159297585487366e-01 2.7783343568444252e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1039 2.4364304263144732e-03</internalNodes>
          <leafValues>
            -6.7642688751220703e-02 1.3836461305618286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1040 -9.8441564477980137e-04</internalNodes>
          <leafValues>
            1.0625402629375458e-01 -7.7968597412109375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1041 -6.0649923980236053e-02</internalNodes>
          <leafValues>
            -5.2945953607559204e-01 1.5342380851507187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1042 -7.0833375502843410e-05</internalNodes>
          <leafValues>
            7.7233470976352692e-02 -9.3870334327220917e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1043 3.5477557685226202e-04</internalNodes>
          <leafValues>
            -7.6890364289283752e-02 1.0495322197675705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1044 7.5959321111440659e-04</internalNodes>
          <leafValues>
            4.1173107922077179e-02 -2.0159861445426941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1045 -5.4484419524669647e-02</internalNodes>
          <leafValues>
            -5.0638723373413086e-01 1.5682812780141830e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1046 3.5024252720177174e-03</internalNodes>
          <leafValues>
            2.0656011998653412e-02 -3.3748024702072144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1047 -2.3278747685253620e-03</internalNodes>
          <leafValues>
            9.6278958022594452e-02 -7.7190719544887543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 9.8313689231872559e-03</internalNodes>
          <leafValues>
            4.0019188076257706e-02 -1.9048567116260529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1048 6.4376190304756165e-02</internalNodes>
          <leafValues>
            -1.4510697685182095e-02 5.4207921028137207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1049 -4.1077338159084320e-02</internalNodes>
          <leafValues>
            -4.5705834031105042e-01 1.7329815775156021e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1050 3.7424801848828793e-03</internalNodes>
          <leafValues>
            1.7060689628124237e-02 -3.9302051067352295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1051 8.8970300566870719e-05</internalNodes>
          <leafValues>
            -7.2047486901283264e-02 9.5627903938293457e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1052 6.2417786102741957e-04</internalNodes>
          <leafValues>
            -6.6990986466407776e-02 1.1943391710519791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1053 2.2349428036250174e-04</internalNodes>
          <leafValues>
            5.7602103799581528e-02 -1.1828923225402832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1054 -5.2317734807729721e-03</internalNodes>
          <leafValues>
            9.8853021860122681e-02 -7.2627827525138855e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1055 1.7775436863303185e-03</internalNodes>
          <leafValues>
            2.5042572990059853e-02 -2.7169311046600342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1056 3.2847239635884762e-03</internalNodes>
          <leafValues>
            -4.2953111231327057e-02 1.7329378426074982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1057 8.8458787649869919e-03</internalNodes>
          <leafValues>
            -4.9987226724624634e-02 1.3346867263317108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1058 1.8874792658607475e-05</internalNodes>
          <leafValues>
            -9.4849959015846252e-02 7.2641544044017792e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1059 4.5837471261620522e-03</internalNodes>
          <leafValues>
            8.5019081830978394e-02 -8.1611298024654388e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1060 1.6273071523755789e-03</internalNodes>
          <leafValues>
            -7.6701536774635315e-02 1.0001900792121887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1061 3.6117411218583584e-03</internalNodes>
          <leafValues>
            3.3873207867145538e-02 -2.0430327951908112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1062 -2.7190428227186203e-04</internalNodes>
          <leafValues>
            8.3364672958850861e-02 -8.3753667771816254e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1063 5.2672496531158686e-04</internalNodes>
          <leafValues>
            -7.4058182537555695e-02 1.0149129480123520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 2.7301013469696045e-03</internalNodes>
          <leafValues>
            -6.1933748424053192e-02 1.3589480519294739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1064 2.5223856791853905e-03</internalNodes>
          <leafValues>
            4.0849655866622925e-02 -1.9612336158752441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1065 2.0823250524699688e-03</internalNodes>
          <leafValues>
            2.8521893545985222e-02 -2.4362054467201233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 951 1.6470052069053054e-03</internalNodes>
          <leafValues>
            -6.1740048229694366e-02 1.1884173750877380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1066 -8.5153058171272278e-03</internalNodes>
          <leafValues>
            -1.1389029026031494e-01 6.4056061208248138e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1048023598268628e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1067 -9.3902070075273514e-03</internalNodes>
          <leafValues>
            2.2199591994285583e-01 -9.8286747932434082e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1068 -1.3404423370957375e-03</internalNodes>
          <leafValues>
            8.1962458789348602e-02 -1.7684741318225861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1069 -6.2682898715138435e-03</internalNodes>
          <leafValues>
            1.8141964077949524e-01 -7.9714596271514893e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1070 5.4524745792150497e-03</internalNodes>
          <leafValues>
            -9.4589583575725555e-02 1.7680996656417847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1071 2.4823516141623259e-03</internalNodes>
          <leafValues>
            -2.9980111867189407e-02 1.9488254189491272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1072 7.1813911199569702e-04</internalNodes>
          <leafValues>
            -1.6216376423835754e-01 6.2514953315258026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1073 -9.3355387449264526e-02</internalNodes>
          <leafValues>
            2.1152463555335999e-01 -4.5187294483184814e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1074 1.7572443466633558e-03</internalNodes>
          <leafValues>
            -4.3962799012660980e-02 1.9093465805053711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1075 3.0468695331364870e-04</internalNodes>
          <leafValues>
            -1.2346582859754562e-01 1.0136484354734421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1076 6.7490222863852978e-04</internalNodes>
          <leafValues>
            7.2372704744338989e-02 -1.8287503719329834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1077 -3.9702514186501503e-03</internalNodes>
          <leafValues>
            1.3126741349697113e-01 -7.2597190737724304e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 9.6393302083015442e-03</internalNodes>
          <leafValues>
            -6.8356104195117950e-02 1.5805599093437195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1078 -2.7182302437722683e-03</internalNodes>
          <leafValues>
            -2.9010677337646484e-01 2.7526611462235451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1079 -7.9877108335494995e-02</internalNodes>
          <leafValues>
            1.9352062046527863e-01 -3.9217710494995117e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1080 3.1426886562258005e-04</internalNodes>
          <leafValues>
            -1.0381073504686356e-01 1.1026001721620560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1081 -1.5595097793266177e-03</internalNodes>
          <leafValues>
            -2.1707615256309509e-01 4.7827940434217453e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1082 -2.9769511893391609e-02</internalNodes>
          <leafValues>
            -6.7928409576416016e-01 1.4067000709474087e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1083 -1.5293451724573970e-05</internalNodes>
          <leafValues>
            6.4890474081039429e-02 -1.3144485652446747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -4.1630998253822327e-02</internalNodes>
          <leafValues>
            2.1396712958812714e-01 -3.7428125739097595e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1084 -3.4732395410537720e-01</internalNodes>
          <leafValues>
            7.4295389652252197e-01 -2.2456686943769455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1085 -9.1624502092599869e-03</internalNodes>
          <leafValues>
            1.4305821061134338e-01 -5.9892620891332626e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1086 -1.3724374771118164e-01</internalNodes>
          <leafValues>
            6.1889493465423584e-01 -1.6073897480964661e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1087 2.9620481655001640e-03</internalNodes>
          <leafValues>
            4.0059238672256470e-02 -2.2093665599822998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1088 4.5113749802112579e-03</internalNodes>
          <leafValues>
            4.4462494552135468e-02 -1.9093216955661774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1089 3.6002914421260357e-03</internalNodes>
          <leafValues>
            -6.7030742764472961e-02 1.3977557420730591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1090 -9.7619276493787766e-03</internalNodes>
          <leafValues>
            1.0411258786916733e-01 -7.8361667692661285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1091 -1.7147686332464218e-02</internalNodes>
          <leafValues>
            -4.2087867856025696e-01 1.1795424856245518e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1092 7.5517914956435561e-04</internalNodes>
          <leafValues>
            -6.2702819705009460e-02 1.2109921872615814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1093 1.2708848807960749e-03</internalNodes>
          <leafValues>
            5.3527675569057465e-02 -1.5366792678833008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1094 -3.0848417431116104e-02</internalNodes>
          <leafValues>
            -5.9663015604019165e-01 9.5291938632726669e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1095 -7.1103489026427269e-03</internalNodes>
          <leafValues>
            -4.9096253514289856e-01 1.6013484448194504e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1096 2.6872698217630386e-02</internalNodes>
          <leafValues>
            -1.7108378931879997e-02 4.8707023262977600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1097 7.6073885429650545e-04</internalNodes>
          <leafValues>
            -6.1300214380025864e-02 1.1551296710968018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1098 4.5918682590126991e-03</internalNodes>
          <leafValues>
            -6.4420618116855621e-02 1.4617075026035309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1099 -9.8681021481752396e-03</internalNodes>
          <leafValues>
            -3.6083278059959412e-01 2.3392282426357269e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1100 -5.7999219279736280e-04</internalNodes>
          <leafValues>
            7.8002676367759705e-02 -1.0531787574291229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1101 -3.0419014394283295e-02</internalNodes>
          <leafValues>
            2.3291118443012238e-01 -4.0372490882873535e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1102 -1.4316376764327288e-03</internalNodes>
          <leafValues>
            8.8494427502155304e-02 -9.1923795640468597e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 8.0548739060759544e-04</internalNodes>
          <leafValues>
            4.4216051697731018e-02 -2.0153902471065521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -6.4374369685538113e-05</internalNodes>
          <leafValues>
            6.9367520511150360e-02 -1.1124484986066818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1103 2.2069509141147137e-03</internalNodes>
          <leafValues>
            -6.1452358961105347e-02 1.3253143429756165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1104 -8.5049960762262344e-03</internalNodes>
          <leafValues>
            1.3476020097732544e-01 -6.6644929349422455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1105 3.3426461741328239e-03</internalNodes>
          <leafValues>
            -4.9746632575988770e-02 1.5536445379257202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -4.2931176722049713e-03</internalNodes>
          <leafValues>
            1.2827332317829132e-01 -7.1115359663963318e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1106 3.3630296820774674e-04</internalNodes>
          <leafValues>
            -6.7873775959014893e-02 1.2752969563007355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1107 -1.3327752240002155e-02</internalNodes>
          <leafValues>
            -2.3262953758239746e-01 3.7208605557680130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1108 -7.2568063624203205e-03</internalNodes>
          <leafValues>
            -3.0826044082641602e-01 2.4991735816001892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -3.1374243553727865e-03</internalNodes>
          <leafValues>
            -3.7691292166709900e-01 1.9829364493489265e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1109 -1.1367195844650269e-01</internalNodes>
          <leafValues>
            -2.8643947839736938e-01 2.4085745215415955e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1110 4.9486644566059113e-02</internalNodes>
          <leafValues>
            -2.5953255593776703e-02 3.1641638278961182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1111 -7.0142084732651711e-03</internalNodes>
          <leafValues>
            1.2310811877250671e-01 -5.9856548905372620e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1112 1.4759562909603119e-02</internalNodes>
          <leafValues>
            2.6053095236420631e-02 -2.6604661345481873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1113 3.6757001653313637e-03</internalNodes>
          <leafValues>
            -7.5132884085178375e-02 1.1030527204275131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1114 -1.0490056592971087e-03</internalNodes>
          <leafValues>
            1.0478424280881882e-01 -6.7559428513050079e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1115 7.0219412446022034e-02</internalNodes>
          <leafValues>
            9.6407607197761536e-03 -7.5228035449981689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -5.6536169722676277e-04</internalNodes>
          <leafValues>
            -1.6998332738876343e-01 4.0185339748859406e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1116 -2.2306665778160095e-01</internalNodes>
          <leafValues>
            -2.4148558080196381e-01 3.0639696866273880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1117 -2.2388678044080734e-03</internalNodes>
          <leafValues>
            1.0535559058189392e-01 -6.7072607576847076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1118 -1.5389719046652317e-03</internalNodes>
          <leafValues>
            -2.0452912151813507e-01 3.8441948592662811e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1119 6.5756980329751968e-03</internalNodes>
          <leafValues>
            -4.9659993499517441e-02 1.4872494339942932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -1.8915488908533007e-05</internalNodes>
          <leafValues>
            6.0885600745677948e-02 -1.2308555841445923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1120 -6.1997324228286743e-03</internalNodes>
          <leafValues>
            -3.0817884206771851e-01 2.2504307329654694e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1121 -2.7052341029047966e-03</internalNodes>
          <leafValues>
            1.1930813640356064e-01 -6.2635242938995361e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 950 6.3497899100184441e-04</internalNodes>
          <leafValues>
            -7.9178757965564728e-02 1.0629876703023911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1122 1.3093224260956049e-03</internalNodes>
          <leafValues>
            -5.7371504604816437e-02 1.2579911947250366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -5.0723121967166662e-04</internalNodes>
          <leafValues>
            -1.6215227544307709e-01 4.4133163988590240e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1123 9.0500876307487488e-02</internalNodes>
          <leafValues>
            -1.2535267509520054e-02 5.9203964471817017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1124 7.5436517363414168e-05</internalNodes>
          <leafValues>
            -7.1758873760700226e-02 9.5891967415809631e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1125 -6.4946166239678860e-03</internalNodes>
          <leafValues>
            1.2302508205175400e-01 -6.7146971821784973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 964 5.5213766172528267e-03</internalNodes>
          <leafValues>
            1.6703234985470772e-02 -4.3387278914451599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1126 5.0473213195800781e-03</internalNodes>
          <leafValues>
            -4.7882735729217529e-02 1.4974504709243774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1127 -6.3277198933064938e-05</internalNodes>
          <leafValues>
            7.3167271912097931e-02 -9.9788576364517212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1128 3.0214577913284302e-01</internalNodes>
          <leafValues>
            -2.0279252901673317e-02 3.5982871055603027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1129 4.7142725088633597e-04</internalNodes>
          <leafValues>
            4.7480106353759766e-02 -1.5798807144165039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1130 -1.4770589768886566e-02</internalNodes>
          <leafValues>
            3.7887984514236450e-01 -1.9296459853649139e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1131 -7.9950809478759766e-02</internalNodes>
          <leafValues>
            -2.4354591965675354e-01 3.0081912875175476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1132 4.3903699406655505e-05</internalNodes>
          <leafValues>
            -1.0777632892131805e-01 6.8724557757377625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1133 1.6491604037582874e-03</internalNodes>
          <leafValues>
            -4.6170759946107864e-02 1.4737731218338013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 3.8815721869468689e-02</internalNodes>
          <leafValues>
            2.0447520539164543e-02 -3.7592500448226929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1134 1.8721062224358320e-03</internalNodes>
          <leafValues>
            2.0713465288281441e-02 -3.2702881097793579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1135 -2.2906977683305740e-03</internalNodes>
          <leafValues>
            1.2811635434627533e-01 -5.7879101485013962e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1136 -3.0918868258595467e-02</internalNodes>
          <leafValues>
            6.9260507822036743e-01 -8.4082167595624924e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1137 -2.1152929402887821e-03</internalNodes>
          <leafValues>
            -2.2183096408843994e-01 3.3697929233312607e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1138 4.4837210327386856e-02</internalNodes>
          <leafValues>
            -9.2165591195225716e-03 7.2674965858459473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1139 -1.2509411573410034e-01</internalNodes>
          <leafValues>
            1.3220256567001343e-01 -4.6356797218322754e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1140 1.1562649160623550e-03</internalNodes>
          <leafValues>
            -5.2395250648260117e-02 1.2114763259887695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1141 1.9131893059238791e-03</internalNodes>
          <leafValues>
            3.4603752195835114e-02 -1.9780591130256653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1142 3.3006065059453249e-03</internalNodes>
          <leafValues>
            -5.0259970128536224e-02 1.2604220211505890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1143 -2.0834621973335743e-03</internalNodes>
          <leafValues>
            1.1094137281179428e-01 -7.3724225163459778e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1144 5.3101097000762820e-04</internalNodes>
          <leafValues>
            -6.3776277005672455e-02 1.0578174889087677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1145 -7.1657553315162659e-02</internalNodes>
          <leafValues>
            1.6585837304592133e-01 -4.1468076407909393e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1146 -5.7250865211244673e-05</internalNodes>
          <leafValues>
            6.9558322429656982e-02 -1.2489212304353714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1147 -2.1030959486961365e-01</internalNodes>
          <leafValues>
            5.2481585741043091e-01 -1.2220065109431744e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1148 -4.2500747367739677e-03</internalNodes>
          <leafValues>
            1.2610594928264618e-01 -5.5672232061624527e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1149 -3.7834069225937128e-03</internalNodes>
          <leafValues>
            1.6815087199211121e-01 -4.5593790709972382e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1150 -2.0938798785209656e-01</internalNodes>
          <leafValues>
            2.3643614351749420e-01 -3.0674196779727936e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1151 -1.9702862948179245e-02</internalNodes>
          <leafValues>
            -4.4184389710426331e-01 2.1009329706430435e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1152 -5.9653520584106445e-03</internalNodes>
          <leafValues>
            1.1388982832431793e-01 -6.4138531684875488e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1153 5.6408336386084557e-03</internalNodes>
          <leafValues>
            -7.6241798698902130e-02 9.1514050960540771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1154 1.1402938980609179e-03</internalNodes>
          <leafValues>
            -8.5388228297233582e-02 9.3727439641952515e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1582874692976475e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1155 1.4429071918129921e-02</internalNodes>
          <leafValues>
            -5.7211682200431824e-02 2.7982327342033386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1156 -1.0503172874450684e-02</internalNodes>
          <leafValues>
            1.7370320856571198e-01 -7.5293205678462982e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1157 1.5951439272612333e-03</internalNodes>
          <leafValues>
            -2.0299825072288513e-01 4.2107440531253815e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1158 -9.5073468983173370e-03</internalNodes>
          <leafValues>
            2.0332631468772888e-01 -5.2787277847528458e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1159 3.0964373145252466e-03</internalNodes>
          <leafValues>
            -7.9853512346744537e-02 1.6165784001350403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1160 3.0055092647671700e-03</internalNodes>
          <leafValues>
            -5.0678465515375137e-02 1.7507481575012207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1161 2.8965570963919163e-03</internalNodes>
          <leafValues>
            -3.9366722106933594e-02 2.2258077561855316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1162 -1.0452406853437424e-01</internalNodes>
          <leafValues>
            -4.2022946476936340e-01 1.6738425940275192e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -2.3324703797698021e-03</internalNodes>
          <leafValues>
            -2.5195041298866272e-01 5.5757362395524979e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1163 -1.6541691496968269e-02</internalNodes>
          <leafValues>
            -3.3417516946792603e-01 1.4234154485166073e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1164 -3.6491765058599412e-05</internalNodes>
          <leafValues>
            1.0613874346017838e-01 -1.0408096760511398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -1.3293385505676270e-01</internalNodes>
          <leafValues>
            -2.5337064266204834e-01 3.6809138953685760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1165 -4.4840486953034997e-04</internalNodes>
          <leafValues>
            8.8063694536685944e-02 -1.2049119174480438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1166 -7.4101306498050690e-02</internalNodes>
          <leafValues>
            1.2785369157791138e-01 -8.7624460458755493e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1167 3.9797630161046982e-03</internalNodes>
          <leafValues>
            5.0932142883539200e-02 -1.9097779691219330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1168 -2.4412544444203377e-03</internalNodes>
          <leafValues>
            2.0524287223815918e-01 -4.0115870535373688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1169 4.4332933612167835e-03</internalNodes>
          <leafValues>
            1.4774693176150322e-02 -3.2372722029685974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1170 -5.5065102875232697e-02</internalNodes>
          <leafValues>
            2.8017875552177429e-01 -3.0399989336729050e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1171 -2.1977640688419342e-02</internalNodes>
          <leafValues>
            -4.4599905610084534e-01 2.0086966454982758e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1172 6.5330341458320618e-03</internalNodes>
          <leafValues>
            -4.9154095351696014e-02 2.0466594398021698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1172 -2.3724718485027552e-03</internalNodes>
          <leafValues>
            1.3112385571002960e-01 -6.2527969479560852e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1173 2.9162786086089909e-04</internalNodes>
          <leafValues>
            -8.7070055305957794e-02 9.8492331802845001e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1174 9.9189747124910355e-03</internalNodes>
          <leafValues>
            3.2699178904294968e-02 -2.9898229241371155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 971 2.1137408912181854e-03</internalNodes>
          <leafValues>
            -6.5700948238372803e-02 1.2792626023292542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1175 7.7198401093482971e-02</internalNodes>
          <leafValues>
            2.5918245315551758e-02 -3.4061169624328613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1176 -3.8586673326790333e-05</internalNodes>
          <leafValues>
            7.7260941267013550e-02 -1.0593259334564209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1177 -5.7680485770106316e-04</internalNodes>
          <leafValues>
            -2.5310784578323364e-01 3.0994530767202377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -2.4917055270634592e-04</internalNodes>
          <leafValues>
            -1.5420034527778625e-01 5.7200394570827484e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1178 -7.2710029780864716e-03</internalNodes>
          <leafValues>
            -2.2609023749828339e-01 3.1272042542695999e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1179 1.3016087934374809e-02</internalNodes>
          <leafValues>
            -4.9830228090286255e-02 1.5599802136421204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1180 -9.3739375472068787e-02</internalNodes>
          <leafValues>
            2.6629108190536499e-01 -3.1170733273029327e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1181 -5.8022523298859596e-03</internalNodes>
          <leafValues>
            1.1349602043628693e-01 -6.7139834165573120e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1182 9.3089381698518991e-04</internalNodes>
          <leafValues>
            -7.2847783565521240e-02 1.1219510436058044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1183 -1.7422224118490703e-05</internalNodes>
          <leafValues>
            8.7549358606338501e-02 -1.0327870398759842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1184 -3.9730468415655196e-04</internalNodes>
          <leafValues>
            1.0044043511152267e-01 -8.0449290573596954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -5.0507783889770508e-01</internalNodes>
          <leafValues>
            2.4686478078365326e-01 -4.1277032345533371e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1185 3.0182641930878162e-03</internalNodes>
          <leafValues>
            -4.9524538218975067e-02 1.5138679742813110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1186 -7.0557650178670883e-03</internalNodes>
          <leafValues>
            -4.0645760297775269e-01 1.9298683851957321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1187 -1.8295649439096451e-02</internalNodes>
          <leafValues>
            2.2380526363849640e-01 -3.3648174256086349e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -4.3638829083647579e-05</internalNodes>
          <leafValues>
            6.5614946186542511e-02 -1.1941043287515640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1188 -3.7673637270927429e-02</internalNodes>
          <leafValues>
            2.1439498662948608e-01 -4.0262773633003235e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 4.7949124127626419e-03</internalNodes>
          <leafValues>
            -5.2305307239294052e-02 1.4233244955539703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1189 5.5213738232851028e-03</internalNodes>
          <leafValues>
            -6.5431758761405945e-02 1.6769419610500336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1190 -1.2189579429104924e-03</internalNodes>
          <leafValues>
            1.0016513615846634e-01 -8.9442141354084015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1191 1.2578709283843637e-03</internalNodes>
          <leafValues>
            3.9397388696670532e-02 -1.9904306530952454e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1192 -1.4096213504672050e-02</internalNodes>
          <leafValues>
            1.3993796706199646e-01 -6.1689842492341995e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1193 -1.6299177706241608e-01</internalNodes>
          <leafValues>
            -2.9591730237007141e-01 3.0130274593830109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1194 -1.5293451724573970e-05</internalNodes>
          <leafValues>
            6.4077191054821014e-02 -1.2942796945571899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1195 -1.5270013827830553e-03</internalNodes>
          <leafValues>
            9.3628004193305969e-02 -8.9822277426719666e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1196 7.2896087658591568e-05</internalNodes>
          <leafValues>
            -9.8264425992965698e-02 8.6680941283702850e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1197 3.1958399340510368e-03</internalNodes>
          <leafValues>
            -6.0457132756710052e-02 1.4619614183902740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1198 2.4582177866250277e-04</internalNodes>
          <leafValues>
            6.3663303852081299e-02 -1.3116322457790375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1199 -4.0694754570722580e-03</internalNodes>
          <leafValues>
            -2.0117558538913727e-01 3.5623472183942795e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1200 -6.3956738449633121e-04</internalNodes>
          <leafValues>
            1.0720849037170410e-01 -8.1824041903018951e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1201 1.1455492349341512e-03</internalNodes>
          <leafValues>
            3.1312350183725357e-02 -2.3459483683109283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1202 -2.7757999487221241e-03</internalNodes>
          <leafValues>
            1.2425334751605988e-01 -5.7862054556608200e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1203 -3.5933684557676315e-03</internalNodes>
          <leafValues>
            1.3915874063968658e-01 -5.0129108130931854e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1204 1.0643841233104467e-03</internalNodes>
          <leafValues>
            -7.3890753090381622e-02 1.1518281698226929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1205 -6.6997476096730679e-05</internalNodes>
          <leafValues>
            6.9133862853050232e-02 -9.7692802548408508e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1206 1.3610117603093386e-03</internalNodes>
          <leafValues>
            -5.2849747240543365e-02 1.2793366611003876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1053 2.2342332522384822e-04</internalNodes>
          <leafValues>
            5.9839483350515366e-02 -1.2199399620294571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1207 -4.1831466369330883e-03</internalNodes>
          <leafValues>
            -2.9373049736022949e-01 2.0042393356561661e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1208 -2.0880660042166710e-02</internalNodes>
          <leafValues>
            -6.3462090492248535e-01 8.7298015132546425e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1209 -7.4920910410583019e-03</internalNodes>
          <leafValues>
            1.1477600783109665e-01 -5.4808776825666428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1210 1.7253150872420520e-04</internalNodes>
          <leafValues>
            -8.7031506001949310e-02 1.0071978718042374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1211 5.4892864078283310e-02</internalNodes>
          <leafValues>
            -7.1926806122064590e-03 9.4785577058792114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1212 -1.5416604001075029e-03</internalNodes>
          <leafValues>
            9.4085149466991425e-02 -6.6750615835189819e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1207 3.1709007453173399e-03</internalNodes>
          <leafValues>
            2.3209042847156525e-02 -2.7909335494041443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1213 -4.2725345119833946e-03</internalNodes>
          <leafValues>
            -2.4176342785358429e-01 2.5435298681259155e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1214 3.1731259077787399e-02</internalNodes>
          <leafValues>
            -9.7446795552968979e-03 6.7618960142135620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1215 -1.7559718107804656e-03</internalNodes>
          <leafValues>
            1.7418804764747620e-01 -3.5243269056081772e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 9.9380547180771828e-04</internalNodes>
          <leafValues>
            -7.7892892062664032e-02 1.0807234793901443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1216 -3.2389912754297256e-02</internalNodes>
          <leafValues>
            -3.3092963695526123e-01 1.7408469691872597e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1217 1.0149869136512280e-02</internalNodes>
          <leafValues>
            2.7644790709018707e-02 -2.3116274178028107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1218 -1.8203500658273697e-03</internalNodes>
          <leafValues>
            -1.9444231688976288e-01 3.1592849642038345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1219 -1.8108855932950974e-02</internalNodes>
          <leafValues>
            4.8143109679222107e-01 -1.1708515696227551e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1220 -4.2450442910194397e-02</internalNodes>
          <leafValues>
            -3.6327007412910461e-01 1.7598357051610947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1221 1.0989995207637548e-03</internalNodes>
          <leafValues>
            -7.4601382017135620e-02 9.3693345785140991e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -6.7296496126800776e-05</internalNodes>
          <leafValues>
            6.3979886472225189e-02 -9.3772947788238525e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1222 -2.3571992293000221e-02</internalNodes>
          <leafValues>
            1.6024081408977509e-01 -4.7210399061441422e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1223 1.3193388003855944e-03</internalNodes>
          <leafValues>
            7.8086555004119873e-02 -8.9450024068355560e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1224 3.0089851468801498e-02</internalNodes>
          <leafValues>
            -1.4365142211318016e-02 4.4665852189064026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1225 -4.5582787133753300e-03</internalNodes>
          <leafValues>
            9.4929307699203491e-02 -6.8965710699558258e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1226 2.6544136926531792e-03</internalNodes>
          <leafValues>
            1.6060629859566689e-02 -4.0012422204017639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1227 4.5501330168917775e-04</internalNodes>
          <leafValues>
            -7.0525161921977997e-02 1.0184749960899353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1228 3.5071163438260555e-03</internalNodes>
          <leafValues>
            -5.3970735520124435e-02 1.4725369215011597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1229 -2.3501215036958456e-03</internalNodes>
          <leafValues>
            1.2539352476596832e-01 -6.9077558815479279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1230 -1.7828404903411865e-02</internalNodes>
          <leafValues>
            -4.1090235114097595e-01 1.5621551312506199e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1231 -4.7422498464584351e-03</internalNodes>
          <leafValues>
            3.1517156958580017e-01 -2.2449502721428871e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1232 -4.9232854507863522e-04</internalNodes>
          <leafValues>
            7.9803198575973511e-02 -8.2687318325042725e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1233 -6.4032841473817825e-03</internalNodes>
          <leafValues>
            -2.5241971015930176e-01 2.5843722745776176e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1234 2.6520974934101105e-03</internalNodes>
          <leafValues>
            4.5535285025835037e-02 -1.3172990083694458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 4.0722312405705452e-04</internalNodes>
          <leafValues>
            4.6230081468820572e-02 -1.4269416034221649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1235 -5.5527403950691223e-02</internalNodes>
          <leafValues>
            -3.4015566110610962e-01 1.7577191814780235e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1236 -7.1291979402303696e-03</internalNodes>
          <leafValues>
            2.4996715784072876e-01 -2.8334993869066238e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1237 1.4090478653088212e-03</internalNodes>
          <leafValues>
            2.4505499750375748e-02 -2.4501423537731171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1238 -2.0199472084641457e-02</internalNodes>
          <leafValues>
            3.7446573376655579e-01 -1.6791289672255516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1239 -1.2870675418525934e-03</internalNodes>
          <leafValues>
            7.7621884644031525e-02 -7.9504966735839844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1240 3.0137749854475260e-04</internalNodes>
          <leafValues>
            -6.9263599812984467e-02 9.2366762459278107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1241 -1.2148874998092651e-01</internalNodes>
          <leafValues>
            -4.0712571144104004e-01 1.4590779319405556e-02</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          0 9 12 10 -1.</_>
        <_>
          0 9 6 5 2.</_>
        <_>
          6 14 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 10 -1.</_>
        <_>
          9 0 5 5 2.</_>
        <_>
          14 5 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 17 4 -1.</_>
        <_>
          2 18 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 12 8 -1.</_>
        <_>
          6 4 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 13 6 -1.</_>
        <_>
          2 3 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 8 6 -1.</_>
        <_>
          5 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 9 8 -1.</_>
        <_>
          9 16 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 12 4 -1.</_>
        <_>
          5 14 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 8 -1.</_>
        <_>
          11 3 6 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 8 -1.</_>
        <_>
          0 0 4 4 2.</_>
        <_>
          4 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 10 -1.</_>
        <_>
          0 1 4 5 2.</_>
        <_>
          4 6 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 18 3 2 -1.</_>
        <_>
          15 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 8 12 -1.</_>
        <_>
          10 8 4 6 2.</_>
        <_>
          14 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 2 6 -1.</_>
        <_>
          6 12 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 7 4 3 -1.</_>
        <_>
          5 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 13 -1.</_>
        <_>
          17 5 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 10 -1.</_>
        <_>
          17 4 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 10 -1.</_>
        <_>
          2 4 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 1 2 -1.</_>
        <_>
          3 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 11 2 4 -1.</_>
        <_>
          15 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 16 -1.</_>
        <_>
          18 2 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 3 2 -1.</_>
        <_>
          3 16 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 1 11 4 -1.</_>
        <_>
          6 3 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 8 12 -1.</_>
        <_>
          14 4 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 15 -1.</_>
        <_>
          2 4 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 9 -1.</_>
        <_>
          17 5 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 10 -1.</_>
        <_>
          17 10 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 4 9 -1.</_>
        <_>
          3 4 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 17 4 -1.</_>
        <_>
          1 2 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 4 -1.</_>
        <_>
          8 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 16 5 -1.</_>
        <_>
          5 14 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 12 18 -1.</_>
        <_>
          8 7 4 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 17 10 -1.</_>
        <_>
          2 5 17 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 6 -1.</_>
        <_>
          7 1 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 14 -1.</_>
        <_>
          18 5 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 6 -1.</_>
        <_>
          0 1 4 3 2.</_>
        <_>
          4 4 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 15 -1.</_>
        <_>
          0 10 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 3 2 -1.</_>
        <_>
          6 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 2 2 -1.</_>
        <_>
          11 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 8 -1.</_>
        <_>
          14 0 3 4 2.</_>
        <_>
          17 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 6 -1.</_>
        <_>
          15 1 2 3 2.</_>
        <_>
          17 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 1 3 -1.</_>
        <_>
          15 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 17 -1.</_>
        <_>
          2 1 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 10 6 -1.</_>
        <_>
          5 13 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 11 -1.</_>
        <_>
          5 6 10 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 14 3 -1.</_>
        <_>
          3 12 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 20 3 -1.</_>
        <_>
          0 12 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 4 -1.</_>
        <_>
          1 2 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 5 16 -1.</_>
        <_>
          2 8 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 6 -1.</_>
        <_>
          4 3 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 3 -1.</_>
        <_>
          0 8 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 8 -1.</_>
        <_>
          12 4 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 10 6 -1.</_>
        <_>
          4 15 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 18 18 -1.</_>
        <_>
          7 7 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 18 3 -1.</_>
        <_>
          2 7 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 2 1 -1.</_>
        <_>
          14 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 8 17 3 -1.</_>
        <_>
          0 9 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 3 2 -1.</_>
        <_>
          13 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 4 3 -1.</_>
        <_>
          6 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 9 -1.</_>
        <_>
          6 0 6 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 4 -1.</_>
        <_>
          2 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 2 7 -1.</_>
        <_>
          1 5 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 3 3 -1.</_>
        <_>
          8 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 6 8 -1.</_>
        <_>
          14 12 3 4 2.</_>
        <_>
          17 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 6 1 -1.</_>
        <_>
          14 12 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 6 -1.</_>
        <_>
          17 5 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 16 1 3 -1.</_>
        <_>
          18 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 4 12 10 -1.</_>
        <_>
          12 4 4 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 7 10 -1.</_>
        <_>
          13 1 7 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 6 4 -1.</_>
        <_>
          3 11 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 9 2 3 -1.</_>
        <_>
          15 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 15 -1.</_>
        <_>
          18 2 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 5 3 -1.</_>
        <_>
          13 10 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 2 3 -1.</_>
        <_>
          3 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 19 6 -1.</_>
        <_>
          1 17 19 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 4 2 -1.</_>
        <_>
          8 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 3 -1.</_>
        <_>
          3 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 2 3 -1.</_>
        <_>
          4 15 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 16 12 4 -1.</_>
        <_>
          0 16 6 2 2.</_>
        <_>
          6 18 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 6 6 -1.</_>
        <_>
          0 12 3 3 2.</_>
        <_>
          3 15 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 3 2 -1.</_>
        <_>
          12 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 8 -1.</_>
        <_>
          1 1 3 4 2.</_>
        <_>
          4 5 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 8 -1.</_>
        <_>
          0 1 3 4 2.</_>
        <_>
          3 5 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 3 2 -1.</_>
        <_>
          6 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 19 2 -1.</_>
        <_>
          0 12 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 2 3 -1.</_>
        <_>
          3 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 6 -1.</_>
        <_>
          14 0 2 3 2.</_>
        <_>
          16 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 2 -1.</_>
        <_>
          15 1 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 4 6 -1.</_>
        <_>
          0 12 2 3 2.</_>
        <_>
          2 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 5 -1.</_>
        <_>
          5 13 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 8 15 10 -1.</_>
        <_>
          6 8 5 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 2 2 -1.</_>
        <_>
          9 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 4 3 -1.</_>
        <_>
          8 15 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 1 -1.</_>
        <_>
          16 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 5 4 -1.</_>
        <_>
          14 1 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 0 4 8 -1.</_>
        <_>
          12 0 2 4 2.</_>
        <_>
          14 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 5 3 -1.</_>
        <_>
          14 7 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 3 3 -1.</_>
        <_>
          15 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 13 16 -1.</_>
        <_>
          3 10 13 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 1 2 -1.</_>
        <_>
          5 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 19 18 -1.</_>
        <_>
          0 8 19 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 4 3 -1.</_>
        <_>
          15 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 14 9 -1.</_>
        <_>
          8 7 7 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 2 1 -1.</_>
        <_>
          18 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 19 -1.</_>
        <_>
          1 1 1 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 8 -1.</_>
        <_>
          14 10 3 4 2.</_>
        <_>
          17 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 6 8 -1.</_>
        <_>
          12 11 3 4 2.</_>
        <_>
          15 15 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 10 -1.</_>
        <_>
          0 1 6 5 2.</_>
        <_>
          6 6 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 4 2 -1.</_>
        <_>
          8 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 3 18 -1.</_>
        <_>
          11 8 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 10 4 -1.</_>
        <_>
          0 14 5 2 2.</_>
        <_>
          5 16 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 10 4 -1.</_>
        <_>
          8 1 5 2 2.</_>
        <_>
          13 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 18 3 -1.</_>
        <_>
          1 13 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 5 3 -1.</_>
        <_>
          2 13 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 13 19 3 -1.</_>
        <_>
          1 14 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 1 2 -1.</_>
        <_>
          11 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 20 4 -1.</_>
        <_>
          0 15 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 6 -1.</_>
        <_>
          10 0 5 3 2.</_>
        <_>
          15 3 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 6 -1.</_>
        <_>
          14 0 3 3 2.</_>
        <_>
          17 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 8 6 -1.</_>
        <_>
          11 8 4 3 2.</_>
        <_>
          15 11 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 10 4 -1.</_>
        <_>
          10 16 5 2 2.</_>
        <_>
          15 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 6 6 -1.</_>
        <_>
          13 14 3 3 2.</_>
        <_>
          16 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 6 6 -1.</_>
        <_>
          14 13 3 3 2.</_>
        <_>
          17 16 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 2 4 -1.</_>
        <_>
          16 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 15 2 3 -1.</_>
        <_>
          14 16 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 9 6 4 -1.</_>
        <_>
          3 10 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 9 15 3 -1.</_>
        <_>
          1 10 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 3 2 -1.</_>
        <_>
          2 0 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 12 2 2 -1.</_>
        <_>
          5 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 15 18 -1.</_>
        <_>
          5 7 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 14 4 -1.</_>
        <_>
          3 6 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 19 3 -1.</_>
        <_>
          0 5 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 4 4 -1.</_>
        <_>
          17 13 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 6 -1.</_>
        <_>
          7 1 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 12 2 2 -1.</_>
        <_>
          7 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 3 -1.</_>
        <_>
          3 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 4 3 -1.</_>
        <_>
          1 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 19 -1.</_>
        <_>
          2 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 12 -1.</_>
        <_>
          3 3 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 5 2 -1.</_>
        <_>
          15 0 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 11 1 2 -1.</_>
        <_>
          14 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 12 -1.</_>
        <_>
          17 5 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 7 -1.</_>
        <_>
          18 11 1 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 19 20 1 -1.</_>
        <_>
          10 19 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 18 -1.</_>
        <_>
          8 6 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 8 -1.</_>
        <_>
          10 2 4 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 11 1 3 -1.</_>
        <_>
          8 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 1 2 -1.</_>
        <_>
          7 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 15 2 -1.</_>
        <_>
          4 14 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 12 -1.</_>
        <_>
          17 4 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 16 2 2 -1.</_>
        <_>
          17 16 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 16 3 2 -1.</_>
        <_>
          7 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 16 -1.</_>
        <_>
          0 8 20 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 1 2 -1.</_>
        <_>
          7 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 2 1 -1.</_>
        <_>
          1 17 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 5 -1.</_>
        <_>
          6 1 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 17 14 2 -1.</_>
        <_>
          4 18 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 19 4 -1.</_>
        <_>
          0 18 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 2 1 -1.</_>
        <_>
          4 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 3 -1.</_>
        <_>
          16 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 3 -1.</_>
        <_>
          3 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 15 3 2 -1.</_>
        <_>
          16 15 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 13 3 4 -1.</_>
        <_>
          4 14 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 14 4 1 -1.</_>
        <_>
          4 15 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 4 18 6 -1.</_>
        <_>
          2 6 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 1 2 -1.</_>
        <_>
          7 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 3 12 -1.</_>
        <_>
          8 10 1 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 2 2 -1.</_>
        <_>
          12 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 7 8 -1.</_>
        <_>
          11 2 7 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 1 1 3 -1.</_>
        <_>
          5 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 6 2 5 -1.</_>
        <_>
          16 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 6 -1.</_>
        <_>
          17 11 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 1 -1.</_>
        <_>
          1 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 17 -1.</_>
        <_>
          19 2 1 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 1 -1.</_>
        <_>
          1 0 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 4 4 -1.</_>
        <_>
          2 1 2 2 2.</_>
        <_>
          4 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 5 3 -1.</_>
        <_>
          14 9 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 19 -1.</_>
        <_>
          18 0 1 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 2 2 -1.</_>
        <_>
          18 4 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 13 1 2 -1.</_>
        <_>
          8 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 4 -1.</_>
        <_>
          4 12 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 12 1 2 -1.</_>
        <_>
          13 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 10 4 -1.</_>
        <_>
          10 14 5 2 2.</_>
        <_>
          15 16 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 8 -1.</_>
        <_>
          18 3 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 5 4 -1.</_>
        <_>
          4 11 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 14 1 3 -1.</_>
        <_>
          15 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 11 -1.</_>
        <_>
          2 2 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 3 -1.</_>
        <_>
          18 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 1 3 -1.</_>
        <_>
          8 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 3 -1.</_>
        <_>
          16 13 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 14 3 3 -1.</_>
        <_>
          5 15 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 15 3 1 -1.</_>
        <_>
          4 16 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 14 1 6 -1.</_>
        <_>
          15 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 3 -1.</_>
        <_>
          2 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 3 4 -1.</_>
        <_>
          12 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 9 6 -1.</_>
        <_>
          1 3 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 8 4 -1.</_>
        <_>
          3 3 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 8 3 -1.</_>
        <_>
          12 9 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 11 -1.</_>
        <_>
          1 5 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 12 12 -1.</_>
        <_>
          3 8 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 19 3 1 -1.</_>
        <_>
          18 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 6 -1.</_>
        <_>
          16 2 2 3 2.</_>
        <_>
          18 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 3 2 -1.</_>
        <_>
          10 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 15 12 -1.</_>
        <_>
          9 10 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 2 -1.</_>
        <_>
          5 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 6 -1.</_>
        <_>
          14 2 3 3 2.</_>
        <_>
          17 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 16 3 -1.</_>
        <_>
          3 9 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 4 -1.</_>
        <_>
          5 1 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 3 -1.</_>
        <_>
          0 7 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 1 3 -1.</_>
        <_>
          4 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 8 -1.</_>
        <_>
          16 11 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 4 -1.</_>
        <_>
          17 13 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 15 7 4 -1.</_>
        <_>
          0 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 14 3 -1.</_>
        <_>
          4 8 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 5 4 -1.</_>
        <_>
          11 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 6 4 -1.</_>
        <_>
          14 14 3 2 2.</_>
        <_>
          17 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 5 3 -1.</_>
        <_>
          14 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 4 2 -1.</_>
        <_>
          8 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 9 12 -1.</_>
        <_>
          7 10 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 1 15 -1.</_>
        <_>
          11 7 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 4 -1.</_>
        <_>
          4 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 5 3 -1.</_>
        <_>
          13 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 4 -1.</_>
        <_>
          11 2 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 15 6 -1.</_>
        <_>
          4 11 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 6 -1.</_>
        <_>
          0 6 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 1 2 -1.</_>
        <_>
          10 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 2 11 -1.</_>
        <_>
          19 5 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 6 3 -1.</_>
        <_>
          2 12 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 17 1 2 -1.</_>
        <_>
          19 17 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 18 -1.</_>
        <_>
          5 1 10 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 2 1 -1.</_>
        <_>
          15 12 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 2 -1.</_>
        <_>
          3 1 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 2 -1.</_>
        <_>
          8 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 1 3 -1.</_>
        <_>
          4 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 14 -1.</_>
        <_>
          1 4 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 11 -1.</_>
        <_>
          1 4 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 3 2 -1.</_>
        <_>
          5 16 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 14 3 3 -1.</_>
        <_>
          6 15 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 9 4 2 -1.</_>
        <_>
          13 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 18 18 -1.</_>
        <_>
          7 8 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 4 2 -1.</_>
        <_>
          5 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 4 -1.</_>
        <_>
          6 1 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 5 -1.</_>
        <_>
          18 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 19 20 -1.</_>
        <_>
          1 5 19 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 2 1 -1.</_>
        <_>
          15 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 13 3 3 -1.</_>
        <_>
          4 14 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 2 -1.</_>
        <_>
          4 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 18 10 -1.</_>
        <_>
          11 5 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 14 -1.</_>
        <_>
          11 0 6 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 1 2 -1.</_>
        <_>
          11 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 2 3 -1.</_>
        <_>
          7 14 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 1 -1.</_>
        <_>
          18 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 3 -1.</_>
        <_>
          15 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 2 -1.</_>
        <_>
          17 1 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 10 8 6 -1.</_>
        <_>
          2 13 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 16 2 -1.</_>
        <_>
          4 19 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 15 4 -1.</_>
        <_>
          2 18 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 3 1 -1.</_>
        <_>
          9 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 6 1 -1.</_>
        <_>
          12 13 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 1 4 6 -1.</_>
        <_>
          8 4 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 2 6 -1.</_>
        <_>
          6 1 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 19 3 1 -1.</_>
        <_>
          1 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 1 2 -1.</_>
        <_>
          15 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 3 -1.</_>
        <_>
          4 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 8 -1.</_>
        <_>
          0 6 20 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 1 -1.</_>
        <_>
          14 8 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 13 1 6 -1.</_>
        <_>
          16 15 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 4 -1.</_>
        <_>
          16 13 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 14 6 6 -1.</_>
        <_>
          12 14 3 3 2.</_>
        <_>
          15 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 3 -1.</_>
        <_>
          17 1 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 3 -1.</_>
        <_>
          15 2 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 19 -1.</_>
        <_>
          2 0 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 14 7 -1.</_>
        <_>
          9 5 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 5 3 -1.</_>
        <_>
          14 1 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 11 1 3 -1.</_>
        <_>
          15 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 8 -1.</_>
        <_>
          7 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 4 2 -1.</_>
        <_>
          15 13 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 4 -1.</_>
        <_>
          18 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 9 4 7 -1.</_>
        <_>
          16 9 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 8 4 -1.</_>
        <_>
          8 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 3 7 -1.</_>
        <_>
          14 11 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 6 4 -1.</_>
        <_>
          13 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 8 4 -1.</_>
        <_>
          0 15 4 2 2.</_>
        <_>
          4 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 12 4 -1.</_>
        <_>
          2 3 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 14 2 -1.</_>
        <_>
          3 13 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 3 5 -1.</_>
        <_>
          18 13 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 14 1 2 -1.</_>
        <_>
          10 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 14 -1.</_>
        <_>
          1 2 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 1 2 -1.</_>
        <_>
          10 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 10 -1.</_>
        <_>
          19 1 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 3 4 -1.</_>
        <_>
          17 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 4 -1.</_>
        <_>
          4 13 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 6 4 -1.</_>
        <_>
          0 13 3 2 2.</_>
        <_>
          3 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 3 -1.</_>
        <_>
          2 13 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 13 5 3 -1.</_>
        <_>
          1 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 3 -1.</_>
        <_>
          15 14 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 8 -1.</_>
        <_>
          17 5 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 4 10 -1.</_>
        <_>
          15 9 2 5 2.</_>
        <_>
          17 14 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 7 -1.</_>
        <_>
          8 1 1 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 2 6 -1.</_>
        <_>
          6 0 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 7 3 3 -1.</_>
        <_>
          2 8 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 9 3 -1.</_>
        <_>
          2 8 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 1 2 -1.</_>
        <_>
          5 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 18 -1.</_>
        <_>
          6 7 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 1 2 -1.</_>
        <_>
          7 11 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 5 3 1 -1.</_>
        <_>
          15 6 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 5 8 4 -1.</_>
        <_>
          8 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 8 -1.</_>
        <_>
          8 10 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 2 -1.</_>
        <_>
          4 13 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 16 3 1 -1.</_>
        <_>
          2 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 3 -1.</_>
        <_>
          14 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 19 -1.</_>
        <_>
          18 1 1 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 4 1 -1.</_>
        <_>
          16 12 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 1 3 3 -1.</_>
        <_>
          18 2 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 2 4 4 -1.</_>
        <_>
          15 2 2 2 2.</_>
        <_>
          17 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 4 -1.</_>
        <_>
          13 1 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 6 -1.</_>
        <_>
          13 0 2 3 2.</_>
        <_>
          15 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 3 2 -1.</_>
        <_>
          18 4 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 14 4 6 -1.</_>
        <_>
          3 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 2 2 -1.</_>
        <_>
          14 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 1 16 -1.</_>
        <_>
          11 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 4 2 -1.</_>
        <_>
          16 12 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 15 1 2 -1.</_>
        <_>
          10 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 6 1 -1.</_>
        <_>
          14 13 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 14 19 6 -1.</_>
        <_>
          1 16 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 6 3 -1.</_>
        <_>
          5 7 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 18 4 -1.</_>
        <_>
          1 7 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 2 -1.</_>
        <_>
          0 3 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 2 3 -1.</_>
        <_>
          4 2 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 1 4 -1.</_>
        <_>
          5 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 16 12 4 -1.</_>
        <_>
          8 18 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 7 2 -1.</_>
        <_>
          7 17 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 1 3 -1.</_>
        <_>
          16 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 3 3 -1.</_>
        <_>
          15 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 2 -1.</_>
        <_>
          3 1 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 19 4 -1.</_>
        <_>
          1 1 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 6 -1.</_>
        <_>
          16 10 2 3 2.</_>
        <_>
          18 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 10 6 -1.</_>
        <_>
          0 12 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 12 2 -1.</_>
        <_>
          6 9 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 4 4 4 -1.</_>
        <_>
          8 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 12 12 -1.</_>
        <_>
          8 6 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 6 -1.</_>
        <_>
          7 7 2 3 2.</_>
        <_>
          9 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 1 3 -1.</_>
        <_>
          5 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 4 2 -1.</_>
        <_>
          5 14 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 17 3 3 -1.</_>
        <_>
          10 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 2 2 -1.</_>
        <_>
          3 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 6 12 2 -1.</_>
        <_>
          9 9 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 10 4 1 -1.</_>
        <_>
          7 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 20 -1.</_>
        <_>
          15 5 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 1 2 -1.</_>
        <_>
          12 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 1 2 -1.</_>
        <_>
          13 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 2 5 -1.</_>
        <_>
          6 0 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 1 3 4 -1.</_>
        <_>
          6 2 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 1 6 4 -1.</_>
        <_>
          2 1 3 2 2.</_>
        <_>
          5 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 4 1 -1.</_>
        <_>
          15 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 12 1 -1.</_>
        <_>
          12 10 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 13 2 2 -1.</_>
        <_>
          7 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 7 3 -1.</_>
        <_>
          2 11 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 13 2 5 -1.</_>
        <_>
          6 13 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 13 4 3 -1.</_>
        <_>
          2 14 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 13 3 4 -1.</_>
        <_>
          7 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 16 1 3 -1.</_>
        <_>
          17 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 3 -1.</_>
        <_>
          14 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 4 -1.</_>
        <_>
          16 0 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 2 15 18 -1.</_>
        <_>
          6 8 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 1 2 -1.</_>
        <_>
          9 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 2 1 -1.</_>
        <_>
          5 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 20 3 -1.</_>
        <_>
          0 15 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 17 -1.</_>
        <_>
          17 2 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 9 -1.</_>
        <_>
          17 5 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 3 3 -1.</_>
        <_>
          2 12 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 6 -1.</_>
        <_>
          8 8 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 8 -1.</_>
        <_>
          8 0 6 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 1 1 18 -1.</_>
        <_>
          8 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 1 -1.</_>
        <_>
          17 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 1 3 -1.</_>
        <_>
          15 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 5 2 -1.</_>
        <_>
          3 0 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 11 -1.</_>
        <_>
          1 2 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 4 -1.</_>
        <_>
          4 4 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 13 1 2 -1.</_>
        <_>
          13 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 20 -1.</_>
        <_>
          17 10 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 19 16 -1.</_>
        <_>
          0 4 19 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 1 4 -1.</_>
        <_>
          11 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 13 6 -1.</_>
        <_>
          6 3 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 2 3 -1.</_>
        <_>
          2 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 2 -1.</_>
        <_>
          4 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 3 1 -1.</_>
        <_>
          10 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 15 -1.</_>
        <_>
          1 4 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 17 4 -1.</_>
        <_>
          2 13 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 3 2 -1.</_>
        <_>
          15 13 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 11 3 3 -1.</_>
        <_>
          18 12 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 2 7 10 -1.</_>
        <_>
          13 2 7 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 9 4 2 -1.</_>
        <_>
          12 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 2 3 -1.</_>
        <_>
          15 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 5 4 -1.</_>
        <_>
          3 12 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 3 17 3 -1.</_>
        <_>
          1 4 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 2 1 -1.</_>
        <_>
          4 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 10 -1.</_>
        <_>
          18 1 1 5 2.</_>
        <_>
          19 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 2 4 -1.</_>
        <_>
          18 4 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 20 -1.</_>
        <_>
          0 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 1 -1.</_>
        <_>
          19 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 6 -1.</_>
        <_>
          18 3 1 3 2.</_>
        <_>
          19 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 14 16 -1.</_>
        <_>
          3 9 14 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 4 12 -1.</_>
        <_>
          6 7 2 6 2.</_>
        <_>
          8 13 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 3 4 -1.</_>
        <_>
          6 2 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 2 4 8 -1.</_>
        <_>
          5 2 2 4 2.</_>
        <_>
          7 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 20 6 -1.</_>
        <_>
          0 12 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 14 3 3 -1.</_>
        <_>
          18 15 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 17 3 3 -1.</_>
        <_>
          15 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 6 6 -1.</_>
        <_>
          13 16 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 18 3 -1.</_>
        <_>
          1 16 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 2 2 -1.</_>
        <_>
          5 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 8 -1.</_>
        <_>
          0 8 3 4 2.</_>
        <_>
          3 12 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 12 -1.</_>
        <_>
          12 8 2 6 2.</_>
        <_>
          14 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 9 3 -1.</_>
        <_>
          9 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 6 6 -1.</_>
        <_>
          0 14 3 3 2.</_>
        <_>
          3 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 4 2 -1.</_>
        <_>
          11 18 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 16 9 -1.</_>
        <_>
          7 10 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 1 -1.</_>
        <_>
          4 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 5 3 -1.</_>
        <_>
          13 2 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 2 -1.</_>
        <_>
          0 2 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 2 1 -1.</_>
        <_>
          15 8 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 1 3 6 -1.</_>
        <_>
          10 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 19 3 1 -1.</_>
        <_>
          15 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 2 3 -1.</_>
        <_>
          3 12 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 13 4 -1.</_>
        <_>
          4 2 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 2 3 -1.</_>
        <_>
          15 0 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 5 -1.</_>
        <_>
          7 3 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 4 3 12 -1.</_>
        <_>
          10 8 1 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 14 4 -1.</_>
        <_>
          0 9 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 2 10 -1.</_>
        <_>
          1 1 1 5 2.</_>
        <_>
          2 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 2 2 -1.</_>
        <_>
          8 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 17 6 -1.</_>
        <_>
          2 17 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 3 5 -1.</_>
        <_>
          1 8 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 4 1 -1.</_>
        <_>
          15 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 1 2 -1.</_>
        <_>
          9 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 8 -1.</_>
        <_>
          18 1 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 1 3 -1.</_>
        <_>
          8 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 3 -1.</_>
        <_>
          18 1 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 8 3 6 -1.</_>
        <_>
          1 8 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 5 3 -1.</_>
        <_>
          1 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 5 3 -1.</_>
        <_>
          2 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 17 4 -1.</_>
        <_>
          1 1 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 18 1 -1.</_>
        <_>
          9 19 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 5 4 -1.</_>
        <_>
          4 1 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 1 3 -1.</_>
        <_>
          2 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 3 -1.</_>
        <_>
          2 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 20 -1.</_>
        <_>
          0 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 6 -1.</_>
        <_>
          1 1 2 3 2.</_>
        <_>
          3 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 2 -1.</_>
        <_>
          14 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 1 3 -1.</_>
        <_>
          14 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 4 -1.</_>
        <_>
          14 2 3 2 2.</_>
        <_>
          17 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 1 2 -1.</_>
        <_>
          5 8 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 20 17 -1.</_>
        <_>
          5 3 10 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 4 1 -1.</_>
        <_>
          6 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 3 3 -1.</_>
        <_>
          18 4 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 9 6 8 -1.</_>
        <_>
          14 9 3 4 2.</_>
        <_>
          17 13 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 4 -1.</_>
        <_>
          16 13 2 2 2.</_>
        <_>
          18 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 13 1 6 -1.</_>
        <_>
          17 15 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 16 10 4 -1.</_>
        <_>
          2 16 5 2 2.</_>
        <_>
          7 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 2 2 -1.</_>
        <_>
          3 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 15 2 3 -1.</_>
        <_>
          3 15 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 3 -1.</_>
        <_>
          14 11 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 4 3 -1.</_>
        <_>
          14 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 6 -1.</_>
        <_>
          7 10 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 16 1 -1.</_>
        <_>
          7 7 8 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 9 1 2 -1.</_>
        <_>
          4 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 4 18 10 -1.</_>
        <_>
          10 4 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 1 2 -1.</_>
        <_>
          6 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 3 1 -1.</_>
        <_>
          10 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 4 -1.</_>
        <_>
          14 3 3 2 2.</_>
        <_>
          17 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 14 4 -1.</_>
        <_>
          1 5 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 6 -1.</_>
        <_>
          16 4 2 3 2.</_>
        <_>
          18 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 4 8 -1.</_>
        <_>
          0 12 2 4 2.</_>
        <_>
          2 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 6 2 -1.</_>
        <_>
          13 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 2 6 -1.</_>
        <_>
          4 5 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 1 -1.</_>
        <_>
          7 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 3 3 -1.</_>
        <_>
          15 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 2 1 -1.</_>
        <_>
          16 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 16 6 4 -1.</_>
        <_>
          13 16 3 2 2.</_>
        <_>
          16 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 15 16 -1.</_>
        <_>
          2 11 15 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 2 6 -1.</_>
        <_>
          16 14 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 5 3 2 -1.</_>
        <_>
          8 6 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 14 15 -1.</_>
        <_>
          0 8 14 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 4 -1.</_>
        <_>
          4 11 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 12 7 3 -1.</_>
        <_>
          1 13 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 2 -1.</_>
        <_>
          5 13 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 4 -1.</_>
        <_>
          7 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 14 4 -1.</_>
        <_>
          4 17 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 9 6 -1.</_>
        <_>
          4 16 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 8 -1.</_>
        <_>
          0 7 6 4 2.</_>
        <_>
          6 11 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 2 -1.</_>
        <_>
          0 0 1 1 2.</_>
        <_>
          1 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 3 5 -1.</_>
        <_>
          6 2 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 8 12 3 -1.</_>
        <_>
          8 9 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 6 3 -1.</_>
        <_>
          10 8 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 1 3 -1.</_>
        <_>
          13 16 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 10 -1.</_>
        <_>
          7 8 2 5 2.</_>
        <_>
          9 13 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 9 3 -1.</_>
        <_>
          1 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 18 6 -1.</_>
        <_>
          2 8 9 3 2.</_>
        <_>
          11 11 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 6 8 -1.</_>
        <_>
          0 13 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 3 -1.</_>
        <_>
          2 12 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 6 17 3 -1.</_>
        <_>
          0 7 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 18 -1.</_>
        <_>
          1 0 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 9 6 -1.</_>
        <_>
          11 16 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 6 1 -1.</_>
        <_>
          16 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 6 -1.</_>
        <_>
          15 12 2 3 2.</_>
        <_>
          17 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 1 6 -1.</_>
        <_>
          16 11 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 3 1 -1.</_>
        <_>
          8 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 6 4 -1.</_>
        <_>
          6 18 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 3 -1.</_>
        <_>
          8 15 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 15 1 2 -1.</_>
        <_>
          6 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 10 -1.</_>
        <_>
          1 1 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 3 3 -1.</_>
        <_>
          15 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 4 -1.</_>
        <_>
          16 1 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 19 2 1 -1.</_>
        <_>
          18 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 16 4 4 -1.</_>
        <_>
          15 16 2 2 2.</_>
        <_>
          17 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 16 3 -1.</_>
        <_>
          7 14 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 7 2 -1.</_>
        <_>
          12 6 7 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 4 2 2 -1.</_>
        <_>
          6 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 3 -1.</_>
        <_>
          13 1 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 9 1 3 -1.</_>
        <_>
          18 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 3 10 -1.</_>
        <_>
          18 5 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 1 2 -1.</_>
        <_>
          9 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 17 4 -1.</_>
        <_>
          2 2 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 1 3 -1.</_>
        <_>
          3 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 3 6 -1.</_>
        <_>
          18 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 1 2 -1.</_>
        <_>
          14 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 14 6 -1.</_>
        <_>
          6 12 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 2 -1.</_>
        <_>
          4 0 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 14 1 2 -1.</_>
        <_>
          14 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 4 4 -1.</_>
        <_>
          16 12 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 12 3 3 -1.</_>
        <_>
          17 13 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 13 4 7 -1.</_>
        <_>
          17 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 1 2 -1.</_>
        <_>
          9 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 3 -1.</_>
        <_>
          1 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 5 -1.</_>
        <_>
          1 7 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 2 2 -1.</_>
        <_>
          5 12 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 1 2 -1.</_>
        <_>
          6 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 12 7 -1.</_>
        <_>
          5 9 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 1 3 -1.</_>
        <_>
          6 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 20 -1.</_>
        <_>
          0 0 10 10 2.</_>
        <_>
          10 10 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 2 1 -1.</_>
        <_>
          3 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 3 16 -1.</_>
        <_>
          17 3 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 3 -1.</_>
        <_>
          17 4 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 17 3 3 -1.</_>
        <_>
          7 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 2 -1.</_>
        <_>
          12 11 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 4 -1.</_>
        <_>
          9 8 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 18 18 -1.</_>
        <_>
          8 7 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 2 2 -1.</_>
        <_>
          17 11 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 4 4 -1.</_>
        <_>
          0 13 2 2 2.</_>
        <_>
          2 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 1 4 -1.</_>
        <_>
          9 13 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 14 2 6 -1.</_>
        <_>
          11 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 11 -1.</_>
        <_>
          1 0 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 1 4 -1.</_>
        <_>
          11 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 3 1 -1.</_>
        <_>
          1 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 2 1 -1.</_>
        <_>
          3 17 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 3 11 4 -1.</_>
        <_>
          9 5 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 4 2 -1.</_>
        <_>
          9 6 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 3 3 -1.</_>
        <_>
          4 2 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 8 2 12 -1.</_>
        <_>
          3 8 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 14 2 -1.</_>
        <_>
          3 12 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 1 -1.</_>
        <_>
          13 11 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 12 10 4 -1.</_>
        <_>
          7 14 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 1 -1.</_>
        <_>
          16 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 6 -1.</_>
        <_>
          8 9 2 3 2.</_>
        <_>
          10 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 5 -1.</_>
        <_>
          8 14 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 2 -1.</_>
        <_>
          17 0 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 4 -1.</_>
        <_>
          14 0 3 2 2.</_>
        <_>
          17 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 3 -1.</_>
        <_>
          17 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 4 16 15 -1.</_>
        <_>
          12 4 8 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 1 2 -1.</_>
        <_>
          9 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 8 2 -1.</_>
        <_>
          3 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 6 3 -1.</_>
        <_>
          0 17 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 8 3 -1.</_>
        <_>
          3 15 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 7 -1.</_>
        <_>
          7 0 6 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 15 -1.</_>
        <_>
          19 5 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 17 20 -1.</_>
        <_>
          2 5 17 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 4 1 -1.</_>
        <_>
          5 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 3 4 -1.</_>
        <_>
          5 3 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 12 2 2 -1.</_>
        <_>
          18 12 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 5 -1.</_>
        <_>
          7 2 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 4 -1.</_>
        <_>
          8 1 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 14 4 2 -1.</_>
        <_>
          18 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 12 -1.</_>
        <_>
          0 8 20 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 1 2 -1.</_>
        <_>
          4 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 3 3 -1.</_>
        <_>
          12 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 1 -1.</_>
        <_>
          18 0 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 1 -1.</_>
        <_>
          7 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 8 4 -1.</_>
        <_>
          6 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 6 -1.</_>
        <_>
          9 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 5 4 -1.</_>
        <_>
          11 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 15 4 -1.</_>
        <_>
          1 17 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 3 1 -1.</_>
        <_>
          5 13 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 3 -1.</_>
        <_>
          5 15 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 14 8 -1.</_>
        <_>
          4 5 7 4 2.</_>
        <_>
          11 9 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 2 6 -1.</_>
        <_>
          17 2 1 3 2.</_>
        <_>
          18 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 6 -1.</_>
        <_>
          16 3 2 3 2.</_>
        <_>
          18 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 1 3 -1.</_>
        <_>
          14 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 10 10 -1.</_>
        <_>
          5 4 5 5 2.</_>
        <_>
          10 9 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 1 3 -1.</_>
        <_>
          5 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 4 9 -1.</_>
        <_>
          14 7 2 9 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 1 2 -1.</_>
        <_>
          7 14 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 1 5 18 -1.</_>
        <_>
          2 7 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 3 -1.</_>
        <_>
          14 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 5 3 -1.</_>
        <_>
          9 1 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 2 3 -1.</_>
        <_>
          5 5 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 4 -1.</_>
        <_>
          3 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 3 -1.</_>
        <_>
          0 7 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 16 2 -1.</_>
        <_>
          1 10 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 4 -1.</_>
        <_>
          7 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 6 13 -1.</_>
        <_>
          5 6 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 3 3 -1.</_>
        <_>
          0 4 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 4 -1.</_>
        <_>
          0 4 2 2 2.</_>
        <_>
          2 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 3 4 -1.</_>
        <_>
          5 3 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 17 -1.</_>
        <_>
          2 1 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 5 3 -1.</_>
        <_>
          2 12 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 2 2 4 -1.</_>
        <_>
          4 2 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 14 1 2 -1.</_>
        <_>
          11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 15 1 4 -1.</_>
        <_>
          19 15 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 12 4 7 -1.</_>
        <_>
          18 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 16 4 -1.</_>
        <_>
          2 18 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 3 2 -1.</_>
        <_>
          7 16 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 13 4 -1.</_>
        <_>
          5 12 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 11 2 -1.</_>
        <_>
          5 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 1 4 -1.</_>
        <_>
          7 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 1 -1.</_>
        <_>
          5 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 2 1 -1.</_>
        <_>
          6 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 3 1 -1.</_>
        <_>
          6 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 15 6 4 -1.</_>
        <_>
          1 15 3 2 2.</_>
        <_>
          4 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 8 4 -1.</_>
        <_>
          1 16 4 2 2.</_>
        <_>
          5 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 1 2 -1.</_>
        <_>
          8 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 2 2 -1.</_>
        <_>
          4 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 4 -1.</_>
        <_>
          0 2 4 2 2.</_>
        <_>
          4 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 4 2 -1.</_>
        <_>
          2 1 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 15 -1.</_>
        <_>
          0 6 20 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 16 4 -1.</_>
        <_>
          2 10 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 2 3 -1.</_>
        <_>
          18 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 2 3 -1.</_>
        <_>
          16 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 1 -1.</_>
        <_>
          15 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 6 6 -1.</_>
        <_>
          11 9 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 1 -1.</_>
        <_>
          14 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 6 16 -1.</_>
        <_>
          6 0 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 4 -1.</_>
        <_>
          7 5 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 2 -1.</_>
        <_>
          7 8 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 13 2 4 -1.</_>
        <_>
          16 13 1 2 2.</_>
        <_>
          17 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 2 8 -1.</_>
        <_>
          17 3 1 4 2.</_>
        <_>
          18 7 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 2 4 -1.</_>
        <_>
          16 3 1 2 2.</_>
        <_>
          17 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 3 1 -1.</_>
        <_>
          18 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 2 -1.</_>
        <_>
          7 2 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 19 3 1 -1.</_>
        <_>
          16 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 16 3 -1.</_>
        <_>
          0 1 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 4 6 -1.</_>
        <_>
          11 16 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 16 13 -1.</_>
        <_>
          11 4 8 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 12 2 -1.</_>
        <_>
          8 3 6 1 2.</_>
        <_>
          14 4 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 2 1 -1.</_>
        <_>
          6 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 1 3 -1.</_>
        <_>
          3 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 14 3 2 -1.</_>
        <_>
          18 15 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 15 3 2 -1.</_>
        <_>
          17 16 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 15 1 2 -1.</_>
        <_>
          16 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 5 3 -1.</_>
        <_>
          0 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 3 3 -1.</_>
        <_>
          2 13 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 16 4 4 -1.</_>
        <_>
          3 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 15 6 -1.</_>
        <_>
          8 5 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 2 2 -1.</_>
        <_>
          15 10 1 1 2.</_>
        <_>
          16 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 3 -1.</_>
        <_>
          5 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 1 -1.</_>
        <_>
          3 1 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 13 2 -1.</_>
        <_>
          0 4 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 2 1 -1.</_>
        <_>
          16 2 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 16 -1.</_>
        <_>
          0 4 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 5 3 -1.</_>
        <_>
          14 3 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 2 2 6 -1.</_>
        <_>
          17 4 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 1 -1.</_>
        <_>
          11 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 1 6 -1.</_>
        <_>
          5 3 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 16 3 4 -1.</_>
        <_>
          17 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 14 1 -1.</_>
        <_>
          9 2 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 2 -1.</_>
        <_>
          11 1 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 10 -1.</_>
        <_>
          1 2 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 16 -1.</_>
        <_>
          1 4 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 3 3 -1.</_>
        <_>
          4 14 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 15 1 4 -1.</_>
        <_>
          12 15 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 6 -1.</_>
        <_>
          8 6 2 3 2.</_>
        <_>
          10 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 2 3 -1.</_>
        <_>
          16 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 18 4 -1.</_>
        <_>
          0 4 9 2 2.</_>
        <_>
          9 6 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 2 2 -1.</_>
        <_>
          15 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 1 4 -1.</_>
        <_>
          15 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 9 8 -1.</_>
        <_>
          11 12 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 8 3 -1.</_>
        <_>
          10 15 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 12 8 -1.</_>
        <_>
          2 12 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 20 6 -1.</_>
        <_>
          0 8 10 3 2.</_>
        <_>
          10 11 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 3 2 -1.</_>
        <_>
          17 15 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 15 4 1 -1.</_>
        <_>
          16 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 1 2 -1.</_>
        <_>
          18 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 20 -1.</_>
        <_>
          0 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 10 4 -1.</_>
        <_>
          1 5 5 2 2.</_>
        <_>
          6 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 12 1 -1.</_>
        <_>
          14 19 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 10 3 -1.</_>
        <_>
          9 14 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 3 1 -1.</_>
        <_>
          15 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 0 4 4 -1.</_>
        <_>
          12 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 7 -1.</_>
        <_>
          14 1 2 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 3 2 2 -1.</_>
        <_>
          15 3 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 4 16 6 -1.</_>
        <_>
          0 6 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 2 -1.</_>
        <_>
          4 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 18 4 2 -1.</_>
        <_>
          5 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 2 -1.</_>
        <_>
          8 4 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 4 8 -1.</_>
        <_>
          17 7 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 2 4 -1.</_>
        <_>
          10 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 15 -1.</_>
        <_>
          1 2 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 3 3 -1.</_>
        <_>
          2 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 17 -1.</_>
        <_>
          1 2 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 2 1 -1.</_>
        <_>
          3 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 10 4 -1.</_>
        <_>
          6 18 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 15 3 2 -1.</_>
        <_>
          17 15 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 1 -1.</_>
        <_>
          9 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 2 8 -1.</_>
        <_>
          15 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 4 4 -1.</_>
        <_>
          17 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 2 1 -1.</_>
        <_>
          17 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 2 1 3 -1.</_>
        <_>
          3 3 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 2 3 1 -1.</_>
        <_>
          16 3 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 1 2 8 -1.</_>
        <_>
          3 1 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 2 2 -1.</_>
        <_>
          3 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 5 3 -1.</_>
        <_>
          3 13 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 8 -1.</_>
        <_>
          3 12 2 4 2.</_>
        <_>
          5 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 9 18 -1.</_>
        <_>
          10 7 3 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 1 4 -1.</_>
        <_>
          6 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 2 2 -1.</_>
        <_>
          2 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 0 9 6 -1.</_>
        <_>
          9 2 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 14 2 -1.</_>
        <_>
          3 1 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 3 1 -1.</_>
        <_>
          6 13 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 13 9 3 -1.</_>
        <_>
          8 14 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 13 -1.</_>
        <_>
          18 0 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 1 2 -1.</_>
        <_>
          8 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 8 6 -1.</_>
        <_>
          14 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 8 2 -1.</_>
        <_>
          9 17 4 1 2.</_>
        <_>
          13 18 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 4 9 -1.</_>
        <_>
          14 8 2 9 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 4 4 9 -1.</_>
        <_>
          10 4 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 1 3 -1.</_>
        <_>
          5 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 4 -1.</_>
        <_>
          4 14 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 15 3 1 -1.</_>
        <_>
          16 16 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 14 4 2 -1.</_>
        <_>
          16 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 14 1 3 -1.</_>
        <_>
          16 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 13 2 3 -1.</_>
        <_>
          2 14 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 14 1 2 -1.</_>
        <_>
          3 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 1 3 -1.</_>
        <_>
          16 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 4 1 -1.</_>
        <_>
          5 1 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 5 20 -1.</_>
        <_>
          0 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 3 3 -1.</_>
        <_>
          14 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 6 4 -1.</_>
        <_>
          4 6 3 2 2.</_>
        <_>
          7 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 2 3 -1.</_>
        <_>
          6 3 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 12 3 4 -1.</_>
        <_>
          18 13 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 17 3 3 -1.</_>
        <_>
          13 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 6 7 -1.</_>
        <_>
          15 13 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 1 2 -1.</_>
        <_>
          19 6 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 7 4 3 -1.</_>
        <_>
          15 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 1 3 -1.</_>
        <_>
          18 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 3 -1.</_>
        <_>
          15 3 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 3 -1.</_>
        <_>
          14 2 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 2 -1.</_>
        <_>
          18 0 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 5 1 2 -1.</_>
        <_>
          19 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 1 8 -1.</_>
        <_>
          19 6 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 3 -1.</_>
        <_>
          9 1 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 3 -1.</_>
        <_>
          13 1 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 3 1 -1.</_>
        <_>
          6 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 4 -1.</_>
        <_>
          8 8 2 2 2.</_>
        <_>
          10 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 6 1 -1.</_>
        <_>
          12 10 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 13 2 2 -1.</_>
        <_>
          11 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 3 -1.</_>
        <_>
          14 5 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 1 4 -1.</_>
        <_>
          18 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 4 -1.</_>
        <_>
          18 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 20 -1.</_>
        <_>
          19 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 8 2 -1.</_>
        <_>
          10 2 8 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 13 11 2 -1.</_>
        <_>
          2 14 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 3 12 -1.</_>
        <_>
          0 7 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 2 -1.</_>
        <_>
          5 0 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 20 6 -1.</_>
        <_>
          0 3 10 3 2.</_>
        <_>
          10 6 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 4 6 -1.</_>
        <_>
          2 1 2 3 2.</_>
        <_>
          4 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 18 7 -1.</_>
        <_>
          10 7 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 3 5 -1.</_>
        <_>
          13 15 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 16 3 1 -1.</_>
        <_>
          16 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 12 -1.</_>
        <_>
          0 6 10 6 2.</_>
        <_>
          10 12 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 16 8 -1.</_>
        <_>
          1 7 8 4 2.</_>
        <_>
          9 11 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 1 2 -1.</_>
        <_>
          6 6 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 3 -1.</_>
        <_>
          9 4 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 4 2 -1.</_>
        <_>
          14 16 2 1 2.</_>
        <_>
          16 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 1 3 -1.</_>
        <_>
          16 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 9 2 9 -1.</_>
        <_>
          15 12 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 11 3 3 -1.</_>
        <_>
          2 12 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 4 -1.</_>
        <_>
          3 13 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 13 1 3 -1.</_>
        <_>
          3 14 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 12 1 3 -1.</_>
        <_>
          3 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 2 -1.</_>
        <_>
          1 0 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 6 2 -1.</_>
        <_>
          13 1 3 1 2.</_>
        <_>
          16 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 10 17 -1.</_>
        <_>
          10 2 5 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 14 2 -1.</_>
        <_>
          2 4 7 1 2.</_>
        <_>
          9 5 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 8 4 -1.</_>
        <_>
          4 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 1 12 -1.</_>
        <_>
          2 12 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 2 3 -1.</_>
        <_>
          6 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 20 6 -1.</_>
        <_>
          0 14 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 2 4 -1.</_>
        <_>
          3 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 2 1 -1.</_>
        <_>
          6 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 12 6 -1.</_>
        <_>
          4 6 6 3 2.</_>
        <_>
          10 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 9 4 -1.</_>
        <_>
          8 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 9 -1.</_>
        <_>
          1 5 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 8 -1.</_>
        <_>
          17 4 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 1 6 -1.</_>
        <_>
          7 12 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 13 1 2 -1.</_>
        <_>
          15 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 2 1 -1.</_>
        <_>
          13 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 9 -1.</_>
        <_>
          17 0 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 3 -1.</_>
        <_>
          14 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 3 -1.</_>
        <_>
          6 1 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 10 3 -1.</_>
        <_>
          7 1 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 4 2 -1.</_>
        <_>
          2 12 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 19 2 1 -1.</_>
        <_>
          1 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 2 2 -1.</_>
        <_>
          5 8 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 1 8 11 -1.</_>
        <_>
          4 1 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 1 -1.</_>
        <_>
          17 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 11 2 6 -1.</_>
        <_>
          17 11 1 3 2.</_>
        <_>
          18 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 1 -1.</_>
        <_>
          18 14 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 11 1 2 -1.</_>
        <_>
          18 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 2 1 -1.</_>
        <_>
          4 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 15 7 -1.</_>
        <_>
          8 12 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 5 2 -1.</_>
        <_>
          13 2 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 3 4 -1.</_>
        <_>
          17 11 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 15 2 3 -1.</_>
        <_>
          15 16 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 17 4 3 -1.</_>
        <_>
          7 18 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 19 3 -1.</_>
        <_>
          1 18 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 2 2 -1.</_>
        <_>
          16 6 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 3 18 4 -1.</_>
        <_>
          2 4 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 3 2 -1.</_>
        <_>
          12 6 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 3 15 -1.</_>
        <_>
          12 8 1 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 2 -1.</_>
        <_>
          12 11 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 4 -1.</_>
        <_>
          5 2 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 3 -1.</_>
        <_>
          2 3 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 1 3 -1.</_>
        <_>
          2 5 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 12 -1.</_>
        <_>
          1 5 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 3 14 -1.</_>
        <_>
          3 6 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 3 2 -1.</_>
        <_>
          3 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 2 -1.</_>
        <_>
          3 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 3 3 -1.</_>
        <_>
          16 2 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 1 1 4 -1.</_>
        <_>
          18 2 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 6 -1.</_>
        <_>
          9 0 5 3 2.</_>
        <_>
          14 3 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 2 1 -1.</_>
        <_>
          18 5 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 9 6 3 -1.</_>
        <_>
          2 10 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 2 3 -1.</_>
        <_>
          11 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 6 4 -1.</_>
        <_>
          12 15 3 2 2.</_>
        <_>
          15 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 3 3 -1.</_>
        <_>
          17 15 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 13 2 2 -1.</_>
        <_>
          16 13 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 6 -1.</_>
        <_>
          16 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 3 12 -1.</_>
        <_>
          16 1 3 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 6 -1.</_>
        <_>
          16 13 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 3 2 3 -1.</_>
        <_>
          16 3 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 2 -1.</_>
        <_>
          9 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 8 -1.</_>
        <_>
          7 7 2 4 2.</_>
        <_>
          9 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 12 2 -1.</_>
        <_>
          10 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 2 -1.</_>
        <_>
          7 15 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 15 3 5 -1.</_>
        <_>
          14 15 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 2 10 -1.</_>
        <_>
          1 2 1 5 2.</_>
        <_>
          2 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 1 15 -1.</_>
        <_>
          0 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 4 1 -1.</_>
        <_>
          2 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 4 -1.</_>
        <_>
          7 6 2 2 2.</_>
        <_>
          9 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 10 3 -1.</_>
        <_>
          6 11 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 3 4 -1.</_>
        <_>
          6 1 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 4 -1.</_>
        <_>
          5 0 3 2 2.</_>
        <_>
          8 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 3 1 -1.</_>
        <_>
          10 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 8 -1.</_>
        <_>
          0 2 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 2 -1.</_>
        <_>
          2 0 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 1 -1.</_>
        <_>
          5 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 1 4 -1.</_>
        <_>
          9 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 15 -1.</_>
        <_>
          0 5 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 1 3 -1.</_>
        <_>
          14 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 2 1 -1.</_>
        <_>
          14 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 2 -1.</_>
        <_>
          5 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 16 4 4 -1.</_>
        <_>
          1 16 2 2 2.</_>
        <_>
          3 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 4 4 -1.</_>
        <_>
          1 15 2 2 2.</_>
        <_>
          3 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 12 4 -1.</_>
        <_>
          8 7 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 4 3 -1.</_>
        <_>
          7 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 2 6 -1.</_>
        <_>
          18 13 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 2 6 -1.</_>
        <_>
          3 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 2 -1.</_>
        <_>
          17 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 5 4 -1.</_>
        <_>
          0 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 11 4 -1.</_>
        <_>
          9 13 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 3 3 -1.</_>
        <_>
          12 4 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 3 4 -1.</_>
        <_>
          10 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 2 2 -1.</_>
        <_>
          8 12 1 1 2.</_>
        <_>
          9 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 14 2 -1.</_>
        <_>
          6 12 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 1 12 -1.</_>
        <_>
          18 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 9 -1.</_>
        <_>
          17 0 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 12 6 -1.</_>
        <_>
          7 14 6 3 2.</_>
        <_>
          13 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 9 -1.</_>
        <_>
          1 6 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 2 18 -1.</_>
        <_>
          10 8 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 3 4 -1.</_>
        <_>
          8 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 3 -1.</_>
        <_>
          11 0 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 18 6 -1.</_>
        <_>
          2 5 9 3 2.</_>
        <_>
          11 8 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 17 -1.</_>
        <_>
          16 3 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 3 8 -1.</_>
        <_>
          1 7 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 3 1 -1.</_>
        <_>
          16 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 3 13 -1.</_>
        <_>
          1 2 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 2 3 -1.</_>
        <_>
          18 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 3 3 -1.</_>
        <_>
          3 12 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 1 2 -1.</_>
        <_>
          5 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 15 -1.</_>
        <_>
          0 5 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 8 1 -1.</_>
        <_>
          5 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 4 -1.</_>
        <_>
          6 0 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 9 2 1 -1.</_>
        <_>
          7 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 17 12 -1.</_>
        <_>
          0 11 17 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 1 3 -1.</_>
        <_>
          5 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 12 11 -1.</_>
        <_>
          10 0 4 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 2 2 -1.</_>
        <_>
          13 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 2 4 -1.</_>
        <_>
          13 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 2 6 -1.</_>
        <_>
          15 3 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 4 -1.</_>
        <_>
          5 13 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 4 -1.</_>
        <_>
          4 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 2 15 -1.</_>
        <_>
          7 7 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 6 4 -1.</_>
        <_>
          1 16 3 2 2.</_>
        <_>
          4 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 1 4 -1.</_>
        <_>
          14 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 2 2 -1.</_>
        <_>
          15 14 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 4 -1.</_>
        <_>
          7 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 4 3 -1.</_>
        <_>
          2 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 11 9 -1.</_>
        <_>
          5 6 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 12 4 -1.</_>
        <_>
          5 11 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 10 4 -1.</_>
        <_>
          5 12 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 1 6 -1.</_>
        <_>
          2 3 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 2 6 -1.</_>
        <_>
          2 2 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 1 2 -1.</_>
        <_>
          2 2 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 19 18 1 -1.</_>
        <_>
          10 19 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 8 -1.</_>
        <_>
          0 3 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 1 -1.</_>
        <_>
          2 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 2 -1.</_>
        <_>
          16 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 2 -1.</_>
        <_>
          16 3 2 1 2.</_>
        <_>
          18 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 2 4 -1.</_>
        <_>
          17 2 1 2 2.</_>
        <_>
          18 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 6 1 -1.</_>
        <_>
          12 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 2 1 -1.</_>
        <_>
          17 3 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 17 10 2 -1.</_>
        <_>
          2 17 5 1 2.</_>
        <_>
          7 18 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 18 -1.</_>
        <_>
          19 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 9 12 -1.</_>
        <_>
          11 7 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 6 4 -1.</_>
        <_>
          10 7 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 16 1 -1.</_>
        <_>
          7 16 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 12 -1.</_>
        <_>
          17 2 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 2 -1.</_>
        <_>
          4 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 12 -1.</_>
        <_>
          2 1 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 4 2 -1.</_>
        <_>
          2 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 5 1 12 -1.</_>
        <_>
          16 8 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 9 18 3 -1.</_>
        <_>
          9 9 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 9 4 -1.</_>
        <_>
          14 15 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 8 2 -1.</_>
        <_>
          13 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 2 -1.</_>
        <_>
          0 1 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 3 2 -1.</_>
        <_>
          2 5 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 8 -1.</_>
        <_>
          5 11 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 8 3 -1.</_>
        <_>
          4 1 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 4 -1.</_>
        <_>
          10 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 15 2 3 -1.</_>
        <_>
          16 16 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 8 -1.</_>
        <_>
          0 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 4 4 -1.</_>
        <_>
          0 11 2 2 2.</_>
        <_>
          2 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 1 2 -1.</_>
        <_>
          11 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 13 2 -1.</_>
        <_>
          7 3 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 2 -1.</_>
        <_>
          9 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 1 12 -1.</_>
        <_>
          0 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 1 -1.</_>
        <_>
          12 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 6 -1.</_>
        <_>
          1 0 2 3 2.</_>
        <_>
          3 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 4 3 -1.</_>
        <_>
          0 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 1 3 -1.</_>
        <_>
          1 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 4 6 -1.</_>
        <_>
          10 13 2 3 2.</_>
        <_>
          12 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 2 2 -1.</_>
        <_>
          3 13 1 1 2.</_>
        <_>
          4 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 1 2 -1.</_>
        <_>
          19 3 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 2 -1.</_>
        <_>
          17 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 1 -1.</_>
        <_>
          18 3 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 8 2 1 -1.</_>
        <_>
          17 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 1 3 -1.</_>
        <_>
          14 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 1 4 -1.</_>
        <_>
          3 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 8 2 -1.</_>
        <_>
          4 12 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 16 1 4 -1.</_>
        <_>
          19 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 10 16 -1.</_>
        <_>
          7 6 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 15 3 2 -1.</_>
        <_>
          18 16 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 14 6 5 -1.</_>
        <_>
          16 14 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 6 -1.</_>
        <_>
          16 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 1 3 -1.</_>
        <_>
          6 3 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 5 1 2 -1.</_>
        <_>
          6 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 8 4 -1.</_>
        <_>
          5 4 4 2 2.</_>
        <_>
          9 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 8 4 -1.</_>
        <_>
          12 1 8 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 4 11 4 -1.</_>
        <_>
          1 5 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 8 2 -1.</_>
        <_>
          5 18 4 1 2.</_>
        <_>
          9 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 1 4 -1.</_>
        <_>
          12 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 8 3 -1.</_>
        <_>
          11 9 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 6 9 -1.</_>
        <_>
          10 11 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 3 4 -1.</_>
        <_>
          1 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 1 2 -1.</_>
        <_>
          6 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 17 -1.</_>
        <_>
          3 2 1 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 6 2 -1.</_>
        <_>
          15 15 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 2 1 -1.</_>
        <_>
          15 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 6 -1.</_>
        <_>
          17 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 1 3 -1.</_>
        <_>
          6 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 19 4 -1.</_>
        <_>
          1 13 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 1 2 -1.</_>
        <_>
          12 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 4 4 -1.</_>
        <_>
          11 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 14 2 3 -1.</_>
        <_>
          16 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 2 -1.</_>
        <_>
          0 4 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 1 -1.</_>
        <_>
          4 2 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 5 -1.</_>
        <_>
          3 0 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 1 3 -1.</_>
        <_>
          1 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 2 -1.</_>
        <_>
          16 13 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 4 2 4 -1.</_>
        <_>
          18 4 1 2 2.</_>
        <_>
          19 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 2 8 -1.</_>
        <_>
          15 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 4 -1.</_>
        <_>
          8 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 1 4 -1.</_>
        <_>
          19 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 13 4 -1.</_>
        <_>
          4 10 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 2 1 -1.</_>
        <_>
          17 5 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 6 2 2 -1.</_>
        <_>
          5 6 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 10 4 1 -1.</_>
        <_>
          5 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 2 12 -1.</_>
        <_>
          6 7 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 2 3 -1.</_>
        <_>
          2 13 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 7 2 1 -1.</_>
        <_>
          16 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 3 2 -1.</_>
        <_>
          9 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 4 -1.</_>
        <_>
          7 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 1 -1.</_>
        <_>
          16 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 0 17 2 -1.</_>
        <_>
          1 1 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 2 6 -1.</_>
        <_>
          15 1 1 3 2.</_>
        <_>
          16 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 20 15 -1.</_>
        <_>
          5 3 10 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 4 2 -1.</_>
        <_>
          4 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 1 4 -1.</_>
        <_>
          0 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 14 16 -1.</_>
        <_>
          11 2 7 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 3 1 -1.</_>
        <_>
          2 0 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 1 8 -1.</_>
        <_>
          0 7 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 17 3 -1.</_>
        <_>
          2 15 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 20 1 -1.</_>
        <_>
          5 19 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 10 3 -1.</_>
        <_>
          15 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 8 2 -1.</_>
        <_>
          0 16 4 1 2.</_>
        <_>
          4 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 3 4 -1.</_>
        <_>
          1 7 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 2 -1.</_>
        <_>
          18 3 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 3 1 3 -1.</_>
        <_>
          18 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 2 -1.</_>
        <_>
          17 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 6 -1.</_>
        <_>
          9 9 2 3 2.</_>
        <_>
          11 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 11 2 -1.</_>
        <_>
          9 2 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 10 4 -1.</_>
        <_>
          4 6 10 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 18 -1.</_>
        <_>
          18 0 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 2 2 -1.</_>
        <_>
          7 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 3 3 -1.</_>
        <_>
          16 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 1 -1.</_>
        <_>
          18 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 10 1 4 -1.</_>
        <_>
          19 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 7 1 4 -1.</_>
        <_>
          19 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 2 -1.</_>
        <_>
          7 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 2 -1.</_>
        <_>
          5 2 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 6 -1.</_>
        <_>
          2 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 11 4 -1.</_>
        <_>
          7 12 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 1 2 -1.</_>
        <_>
          3 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 2 -1.</_>
        <_>
          7 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 1 3 -1.</_>
        <_>
          3 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 1 16 -1.</_>
        <_>
          19 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 2 1 -1.</_>
        <_>
          7 15 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 4 12 1 -1.</_>
        <_>
          11 4 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 1 10 -1.</_>
        <_>
          15 6 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 15 8 4 -1.</_>
        <_>
          2 15 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 1 3 -1.</_>
        <_>
          3 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 4 3 -1.</_>
        <_>
          10 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 2 4 -1.</_>
        <_>
          14 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 2 -1.</_>
        <_>
          13 12 1 1 2.</_>
        <_>
          14 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 17 -1.</_>
        <_>
          1 1 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 18 3 2 -1.</_>
        <_>
          11 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 2 6 -1.</_>
        <_>
          18 5 1 3 2.</_>
        <_>
          19 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 17 -1.</_>
        <_>
          2 0 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 2 1 -1.</_>
        <_>
          6 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 18 1 -1.</_>
        <_>
          6 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 3 8 -1.</_>
        <_>
          3 8 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 3 -1.</_>
        <_>
          14 8 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 1 4 -1.</_>
        <_>
          0 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 2 6 -1.</_>
        <_>
          3 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 3 5 -1.</_>
        <_>
          2 15 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 2 3 -1.</_>
        <_>
          3 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 1 16 -1.</_>
        <_>
          0 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 15 -1.</_>
        <_>
          17 5 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 4 -1.</_>
        <_>
          9 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 8 -1.</_>
        <_>
          1 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 3 12 -1.</_>
        <_>
          18 5 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 14 2 -1.</_>
        <_>
          6 15 7 1 2.</_>
        <_>
          13 16 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 2 1 -1.</_>
        <_>
          18 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 15 -1.</_>
        <_>
          14 6 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 4 3 -1.</_>
        <_>
          1 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 2 2 -1.</_>
        <_>
          3 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 1 3 -1.</_>
        <_>
          17 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 2 -1.</_>
        <_>
          3 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 3 3 -1.</_>
        <_>
          1 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 12 12 -1.</_>
        <_>
          0 9 12 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 2 2 -1.</_>
        <_>
          10 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 2 3 -1.</_>
        <_>
          1 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 9 3 -1.</_>
        <_>
          11 17 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 1 2 -1.</_>
        <_>
          7 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 10 8 -1.</_>
        <_>
          10 1 5 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 16 17 4 -1.</_>
        <_>
          2 17 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 14 4 -1.</_>
        <_>
          8 7 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 5 3 -1.</_>
        <_>
          11 12 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 4 -1.</_>
        <_>
          5 13 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 6 -1.</_>
        <_>
          7 3 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 8 -1.</_>
        <_>
          0 3 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 6 4 -1.</_>
        <_>
          2 4 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 2 4 -1.</_>
        <_>
          10 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 1 4 -1.</_>
        <_>
          0 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 20 3 -1.</_>
        <_>
          0 14 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 2 -1.</_>
        <_>
          2 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 12 -1.</_>
        <_>
          0 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 4 3 -1.</_>
        <_>
          9 17 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 6 2 -1.</_>
        <_>
          11 18 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 6 2 -1.</_>
        <_>
          10 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 4 2 -1.</_>
        <_>
          14 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 15 3 -1.</_>
        <_>
          8 11 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 2 -1.</_>
        <_>
          2 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 3 4 -1.</_>
        <_>
          17 13 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 11 3 6 -1.</_>
        <_>
          18 12 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 3 -1.</_>
        <_>
          11 1 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 2 -1.</_>
        <_>
          0 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 2 4 -1.</_>
        <_>
          4 0 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 13 3 3 -1.</_>
        <_>
          14 14 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 13 13 6 -1.</_>
        <_>
          4 16 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 16 -1.</_>
        <_>
          18 6 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 10 4 -1.</_>
        <_>
          3 16 5 2 2.</_>
        <_>
          8 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 8 1 -1.</_>
        <_>
          6 5 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 8 3 -1.</_>
        <_>
          8 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 1 4 -1.</_>
        <_>
          18 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 17 2 -1.</_>
        <_>
          0 19 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 20 -1.</_>
        <_>
          0 10 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 1 9 -1.</_>
        <_>
          18 3 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 2 1 -1.</_>
        <_>
          16 4 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 4 -1.</_>
        <_>
          13 2 3 2 2.</_>
        <_>
          16 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 3 -1.</_>
        <_>
          16 6 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 9 -1.</_>
        <_>
          0 5 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 1 3 -1.</_>
        <_>
          18 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 4 4 5 -1.</_>
        <_>
          6 4 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 14 2 3 -1.</_>
        <_>
          12 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 8 4 -1.</_>
        <_>
          11 14 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 3 -1.</_>
        <_>
          15 4 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 7 2 1 -1.</_>
        <_>
          15 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 20 -1.</_>
        <_>
          5 10 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 3 1 -1.</_>
        <_>
          9 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 3 4 -1.</_>
        <_>
          14 8 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 11 -1.</_>
        <_>
          13 0 2 11 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 8 2 1 -1.</_>
        <_>
          5 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 2 4 -1.</_>
        <_>
          16 14 1 2 2.</_>
        <_>
          17 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 1 3 -1.</_>
        <_>
          13 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 4 6 -1.</_>
        <_>
          11 7 2 3 2.</_>
        <_>
          13 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 6 3 -1.</_>
        <_>
          7 6 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 15 3 3 -1.</_>
        <_>
          12 15 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 1 12 -1.</_>
        <_>
          0 10 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 18 7 -1.</_>
        <_>
          6 13 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 1 8 -1.</_>
        <_>
          15 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 3 3 -1.</_>
        <_>
          14 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 3 -1.</_>
        <_>
          17 3 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 10 -1.</_>
        <_>
          16 0 1 5 2.</_>
        <_>
          17 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 3 -1.</_>
        <_>
          17 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 9 12 -1.</_>
        <_>
          10 9 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 1 2 -1.</_>
        <_>
          12 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 8 15 -1.</_>
        <_>
          11 4 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 4 -1.</_>
        <_>
          1 1 3 2 2.</_>
        <_>
          4 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 3 1 -1.</_>
        <_>
          4 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 3 8 14 -1.</_>
        <_>
          3 10 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 19 2 -1.</_>
        <_>
          1 9 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 18 4 -1.</_>
        <_>
          2 8 9 2 2.</_>
        <_>
          11 10 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 16 6 -1.</_>
        <_>
          0 6 8 3 2.</_>
        <_>
          8 9 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 2 8 -1.</_>
        <_>
          8 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 9 2 -1.</_>
        <_>
          6 19 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 13 -1.</_>
        <_>
          17 4 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 3 4 -1.</_>
        <_>
          8 8 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 3 -1.</_>
        <_>
          4 4 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 17 8 3 -1.</_>
        <_>
          6 18 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 3 2 -1.</_>
        <_>
          3 5 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 9 3 4 -1.</_>
        <_>
          18 9 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 20 6 -1.</_>
        <_>
          0 15 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 16 1 -1.</_>
        <_>
          12 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 2 1 -1.</_>
        <_>
          14 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 2 4 -1.</_>
        <_>
          14 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 17 6 -1.</_>
        <_>
          1 3 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 2 -1.</_>
        <_>
          18 11 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 16 4 2 -1.</_>
        <_>
          3 16 2 1 2.</_>
        <_>
          5 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 3 4 -1.</_>
        <_>
          8 1 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 6 9 -1.</_>
        <_>
          11 8 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 4 -1.</_>
        <_>
          1 3 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 4 -1.</_>
        <_>
          0 3 2 2 2.</_>
        <_>
          2 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 1 4 -1.</_>
        <_>
          6 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 15 3 -1.</_>
        <_>
          3 7 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 12 6 -1.</_>
        <_>
          8 13 6 3 2.</_>
        <_>
          14 16 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 2 1 -1.</_>
        <_>
          13 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 19 2 1 -1.</_>
        <_>
          19 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 3 2 -1.</_>
        <_>
          7 1 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 5 6 8 -1.</_>
        <_>
          14 7 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 18 3 -1.</_>
        <_>
          9 6 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 2 13 -1.</_>
        <_>
          1 6 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 3 3 -1.</_>
        <_>
          2 11 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 11 1 2 -1.</_>
        <_>
          3 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 1 -1.</_>
        <_>
          9 6 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 17 8 2 -1.</_>
        <_>
          11 17 4 1 2.</_>
        <_>
          15 18 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 6 -1.</_>
        <_>
          4 14 1 3 2.</_>
        <_>
          5 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 6 -1.</_>
        <_>
          10 1 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 9 9 6 -1.</_>
        <_>
          8 11 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 5 3 -1.</_>
        <_>
          14 2 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 1 6 4 -1.</_>
        <_>
          14 1 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 2 3 -1.</_>
        <_>
          2 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 10 8 -1.</_>
        <_>
          6 6 5 4 2.</_>
        <_>
          11 10 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 20 -1.</_>
        <_>
          16 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 1 2 -1.</_>
        <_>
          12 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 8 5 -1.</_>
        <_>
          9 0 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 2 1 -1.</_>
        <_>
          5 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 3 -1.</_>
        <_>
          5 4 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 13 2 2 -1.</_>
        <_>
          13 13 1 1 2.</_>
        <_>
          14 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 2 -1.</_>
        <_>
          4 4 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 3 8 1 -1.</_>
        <_>
          4 3 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 3 1 -1.</_>
        <_>
          11 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 3 -1.</_>
        <_>
          1 1 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 4 -1.</_>
        <_>
          14 11 3 2 2.</_>
        <_>
          17 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 11 1 9 -1.</_>
        <_>
          19 14 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 1 2 -1.</_>
        <_>
          3 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 4 -1.</_>
        <_>
          7 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 3 4 -1.</_>
        <_>
          14 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 15 3 -1.</_>
        <_>
          3 11 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 2 12 -1.</_>
        <_>
          6 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 1 4 -1.</_>
        <_>
          9 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 12 2 -1.</_>
        <_>
          6 2 12 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 1 8 3 -1.</_>
        <_>
          2 2 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 1 3 -1.</_>
        <_>
          7 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 6 6 2 -1.</_>
        <_>
          13 6 6 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 17 4 2 -1.</_>
        <_>
          2 17 2 1 2.</_>
        <_>
          4 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 3 -1.</_>
        <_>
          6 13 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 7 16 3 -1.</_>
        <_>
          2 8 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 3 3 -1.</_>
        <_>
          11 8 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 3 4 -1.</_>
        <_>
          11 8 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 11 2 8 -1.</_>
        <_>
          9 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 6 2 -1.</_>
        <_>
          8 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 3 12 -1.</_>
        <_>
          14 8 1 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 4 4 -1.</_>
        <_>
          16 7 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 6 1 12 -1.</_>
        <_>
          19 10 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 8 10 -1.</_>
        <_>
          6 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 1 3 -1.</_>
        <_>
          17 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 3 3 -1.</_>
        <_>
          18 11 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 2 -1.</_>
        <_>
          18 14 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 1 -1.</_>
        <_>
          17 14 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 18 2 -1.</_>
        <_>
          0 13 9 1 2.</_>
        <_>
          9 14 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 3 3 -1.</_>
        <_>
          12 8 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 3 2 -1.</_>
        <_>
          13 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 2 2 -1.</_>
        <_>
          13 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 2 3 -1.</_>
        <_>
          5 11 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 5 15 6 -1.</_>
        <_>
          1 7 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 10 2 -1.</_>
        <_>
          1 4 5 1 2.</_>
        <_>
          6 5 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 1 3 -1.</_>
        <_>
          17 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 8 1 8 -1.</_>
        <_>
          19 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 14 2 -1.</_>
        <_>
          6 4 7 1 2.</_>
        <_>
          13 5 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 2 4 -1.</_>
        <_>
          12 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 16 -1.</_>
        <_>
          16 3 2 16 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
