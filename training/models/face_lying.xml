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
  <stageNum>14</stageNum>
  <stages>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.4557775408029556e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -1.2986430898308754e-02</internalNodes>
          <leafValues>
            6.1921966075897217e-01 -3.2759937644004822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 2.3668210953474045e-02</internalNodes>
          <leafValues>
            -3.6533525586128235e-01 5.2518194913864136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 7.6366392895579338e-03</internalNodes>
          <leafValues>
            -2.1900288760662079e-01 5.6137859821319580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 1.7571084201335907e-02</internalNodes>
          <leafValues>
            -2.2791008651256561e-01 5.9367191791534424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -1.9808383658528328e-02</internalNodes>
          <leafValues>
            5.6856656074523926e-01 -2.6449313759803772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 2.7385953813791275e-02</internalNodes>
          <leafValues>
            -1.6370585560798645e-01 5.1819354295730591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -4.2357698082923889e-02</internalNodes>
          <leafValues>
            5.5859768390655518e-01 -1.6424840688705444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.3047074675559998e-02</internalNodes>
          <leafValues>
            -1.5020583570003510e-01 5.2390563488006592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -7.0228367112576962e-03</internalNodes>
          <leafValues>
            3.8407000899314880e-01 -2.1359188854694366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.9313242062926292e-02</internalNodes>
          <leafValues>
            5.0443476438522339e-01 -1.3899239897727966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 1.2807860970497131e-02</internalNodes>
          <leafValues>
            -1.6236974298954010e-01 4.4072663784027100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.9449701309204102e-02</internalNodes>
          <leafValues>
            3.6965906620025635e-01 -2.0196725428104401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.4682807028293610e-02</internalNodes>
          <leafValues>
            3.9734807610511780e-01 -1.7669188976287842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -3.2145794481039047e-02</internalNodes>
          <leafValues>
            4.4770509004592896e-01 -1.8314492702484131e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.4261800721287727e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 14 -1.3309529051184654e-02</internalNodes>
          <leafValues>
            4.1863861680030823e-01 -3.1308716535568237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.9038664177060127e-02</internalNodes>
          <leafValues>
            4.6302837133407593e-01 -2.6720139384269714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 8.5274422168731689e-01</internalNodes>
          <leafValues>
            -1.0004025697708130e-01 8.0605983734130859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.2060707062482834e-01</internalNodes>
          <leafValues>
            4.9947401881217957e-01 -2.0091468095779419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -4.3422393500804901e-02</internalNodes>
          <leafValues>
            3.5578310489654541e-01 -1.9001896679401398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -1.5796102583408356e-02</internalNodes>
          <leafValues>
            5.0464534759521484e-01 -1.4221689105033875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -9.7533371299505234e-03</internalNodes>
          <leafValues>
            4.6368324756622314e-01 -1.2828220427036285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -4.3198890984058380e-02</internalNodes>
          <leafValues>
            3.7869149446487427e-01 -1.9532184302806854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -2.7810859680175781e-01</internalNodes>
          <leafValues>
            5.2805101871490479e-01 -1.0134321451187134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 5.9477891772985458e-03</internalNodes>
          <leafValues>
            -1.6668210923671722e-01 4.5655640959739685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 2.0067114382982254e-03</internalNodes>
          <leafValues>
            1.0705220699310303e-01 -5.1017254590988159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -6.0183275490999222e-03</internalNodes>
          <leafValues>
            4.1810467839241028e-01 -1.3713391125202179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 1.8858877941966057e-02</internalNodes>
          <leafValues>
            -9.1423891484737396e-02 6.7059224843978882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 7.6344399712979794e-04</internalNodes>
          <leafValues>
            1.3151977956295013e-01 -3.9886119961738586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -2.0201652660034597e-05</internalNodes>
          <leafValues>
            2.2204057872295380e-01 -2.4146585166454315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 1.1111013591289520e-03</internalNodes>
          <leafValues>
            8.8644713163375854e-02 -5.1635128259658813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -2.0898394286632538e-02</internalNodes>
          <leafValues>
            3.4945568442344666e-01 -1.2434625625610352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.2827433645725250e-02</internalNodes>
          <leafValues>
            -1.7082037031650543e-01 3.6639890074729919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -2.8969869017601013e-02</internalNodes>
          <leafValues>
            3.2200697064399719e-01 -1.3855366408824921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.4513557543978095e-03</internalNodes>
          <leafValues>
            8.0978877842426300e-02 -5.8407104015350342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 2.5306339375674725e-03</internalNodes>
          <leafValues>
            -1.7355394363403320e-01 2.7897891402244568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 8.6923368507996202e-04</internalNodes>
          <leafValues>
            1.1501882225275040e-01 -4.2632952332496643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 5.5047858040779829e-04</internalNodes>
          <leafValues>
            1.0934379696846008e-01 -3.7925693392753601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -1.6030451282858849e-02</internalNodes>
          <leafValues>
            3.1747046113014221e-01 -1.4814072847366333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -1.0280398651957512e-02</internalNodes>
          <leafValues>
            3.6790615320205688e-01 -1.2755247950553894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -9.1063678264617920e-03</internalNodes>
          <leafValues>
            2.5508356094360352e-01 -1.9008275866508484e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.2993178777396679e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 40 -3.5027872771024704e-02</internalNodes>
          <leafValues>
            5.0652742385864258e-01 -2.0413890480995178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -1.8385048955678940e-02</internalNodes>
          <leafValues>
            4.4043514132499695e-01 -1.9808852672576904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 8.8741409778594971e-01</internalNodes>
          <leafValues>
            -1.4329691231250763e-01 6.8234491348266602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 1.3984927907586098e-02</internalNodes>
          <leafValues>
            -1.5242040157318115e-01 4.6508601307868958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -7.9796221107244492e-03</internalNodes>
          <leafValues>
            2.8886339068412781e-01 -1.8777677416801453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -3.2838289625942707e-03</internalNodes>
          <leafValues>
            3.2148694992065430e-01 -1.8123519420623779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.0605182033032179e-03</internalNodes>
          <leafValues>
            1.1906988918781281e-01 -4.5275390148162842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 9.6927154809236526e-03</internalNodes>
          <leafValues>
            8.3797059953212738e-02 -6.4787894487380981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -4.6386918984353542e-04</internalNodes>
          <leafValues>
            1.7366664111614227e-01 -2.6914077997207642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 2.2222660481929779e-02</internalNodes>
          <leafValues>
            -1.3106432557106018e-01 4.0583556890487671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 2.0688798278570175e-02</internalNodes>
          <leafValues>
            -1.0694104433059692e-01 4.5516076683998108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 1.1394847184419632e-02</internalNodes>
          <leafValues>
            8.2946129143238068e-02 -6.1034154891967773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 1.5293664764612913e-03</internalNodes>
          <leafValues>
            6.7146107554435730e-02 -5.3617644309997559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.0103806853294373e-03</internalNodes>
          <leafValues>
            -4.5563453435897827e-01 9.4000041484832764e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 6.1307568103075027e-03</internalNodes>
          <leafValues>
            -9.2880502343177795e-02 3.9219105243682861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 3.7104692310094833e-03</internalNodes>
          <leafValues>
            -1.4043545722961426e-01 2.9771885275840759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -5.6205312721431255e-03</internalNodes>
          <leafValues>
            3.1778225302696228e-01 -1.1339028924703598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -7.8124701976776123e-03</internalNodes>
          <leafValues>
            2.2165744006633759e-01 -1.6473086178302765e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 4.1887778788805008e-03</internalNodes>
          <leafValues>
            7.6593190431594849e-02 -5.4109710454940796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 7.1443903446197510e-01</internalNodes>
          <leafValues>
            -6.3752554357051849e-02 6.3164377212524414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -5.3375035524368286e-02</internalNodes>
          <leafValues>
            3.0876055359840393e-01 -1.2688566744327545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 2.8206936549395323e-03</internalNodes>
          <leafValues>
            7.4080452322959900e-02 -5.0648689270019531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.7899817321449518e-03</internalNodes>
          <leafValues>
            -4.1351750493049622e-01 7.8792326152324677e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -3.3094410318881273e-03</internalNodes>
          <leafValues>
            -5.4195278882980347e-01 5.5363591760396957e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 1.0931813158094883e-03</internalNodes>
          <leafValues>
            6.3939943909645081e-02 -4.6139696240425110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -2.5606609415262938e-03</internalNodes>
          <leafValues>
            2.3030377924442291e-01 -1.5535716712474823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -4.5202795416116714e-02</internalNodes>
          <leafValues>
            2.5726500153541565e-01 -1.3817813992500305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 1.5008734539151192e-02</internalNodes>
          <leafValues>
            -1.4163775742053986e-01 2.7927836775779724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.9035823643207550e-03</internalNodes>
          <leafValues>
            -4.6799790859222412e-01 7.7632226049900055e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 3.1263530254364014e-02</internalNodes>
          <leafValues>
            -1.2421979755163193e-01 2.4005086719989777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -2.0429177675396204e-03</internalNodes>
          <leafValues>
            2.3144295811653137e-01 -1.6169194877147675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 5.1435776054859161e-02</internalNodes>
          <leafValues>
            7.1747414767742157e-02 -4.4127073884010315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -7.3975928127765656e-02</internalNodes>
          <leafValues>
            2.7673342823982239e-01 -1.0755314677953720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.5619413461536169e-03</internalNodes>
          <leafValues>
            -1.6417923569679260e-01 2.0793735980987549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -3.4053551498800516e-03</internalNodes>
          <leafValues>
            2.3602724075317383e-01 -1.2959358096122742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 1.7614454030990601e-02</internalNodes>
          <leafValues>
            -7.1461424231529236e-02 4.9855861067771912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -1.0165390558540821e-03</internalNodes>
          <leafValues>
            -3.7770679593086243e-01 9.2196032404899597e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.2796748764812946e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 76 6.7676991224288940e-02</internalNodes>
          <leafValues>
            -2.0947901904582977e-01 4.6844661235809326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -2.3953067138791084e-03</internalNodes>
          <leafValues>
            2.8608277440071106e-01 -2.9882439970970154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -8.9210094884037971e-03</internalNodes>
          <leafValues>
            4.3974933028221130e-01 -1.5297912061214447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -2.0866215229034424e-02</internalNodes>
          <leafValues>
            4.2309841513633728e-01 -1.2986555695533752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 1.2657991610467434e-02</internalNodes>
          <leafValues>
            -1.0253030806779861e-01 4.8523357510566711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 4.2754822061397135e-05</internalNodes>
          <leafValues>
            -2.5651973485946655e-01 1.5774676203727722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.7527183517813683e-02</internalNodes>
          <leafValues>
            -8.7542623281478882e-02 3.4885564446449280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 1.0396310687065125e-01</internalNodes>
          <leafValues>
            -1.4720739424228668e-01 3.4800261259078979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -5.8261258527636528e-03</internalNodes>
          <leafValues>
            2.8639787435531616e-01 -1.4770847558975220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 1.6242153942584991e-02</internalNodes>
          <leafValues>
            5.0753515213727951e-02 -6.3779264688491821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -2.0546888932585716e-02</internalNodes>
          <leafValues>
            -4.3582087755203247e-01 8.1155948340892792e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.3149079866707325e-02</internalNodes>
          <leafValues>
            1.0365353524684906e-01 -4.2769965529441833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 5.5898521095514297e-03</internalNodes>
          <leafValues>
            6.2868326902389526e-02 -5.3699636459350586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.4466242864727974e-02</internalNodes>
          <leafValues>
            2.7749276161193848e-01 -1.1812514066696167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 6.3689993694424629e-03</internalNodes>
          <leafValues>
            -1.0524149984121323e-01 3.1321889162063599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 1.4667623327113688e-04</internalNodes>
          <leafValues>
            -2.2238525748252869e-01 1.6380372643470764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -4.7295492887496948e-01</internalNodes>
          <leafValues>
            3.7904042005538940e-01 -1.0610729455947876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -5.1372546295169741e-05</internalNodes>
          <leafValues>
            1.9118058681488037e-01 -1.9179894030094147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -9.0605318546295166e-03</internalNodes>
          <leafValues>
            -6.6133010387420654e-01 5.4262712597846985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -9.6689648926258087e-03</internalNodes>
          <leafValues>
            -6.7773902416229248e-01 3.9406180381774902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 3.0611469410359859e-03</internalNodes>
          <leafValues>
            5.9129357337951660e-02 -4.7461119294166565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 5.4041882976889610e-03</internalNodes>
          <leafValues>
            -9.4737343490123749e-02 3.1348669528961182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 2.1599553292617202e-04</internalNodes>
          <leafValues>
            -1.7934271693229675e-01 1.7868068814277649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 2.1145775914192200e-02</internalNodes>
          <leafValues>
            -5.3410504013299942e-02 5.6042814254760742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -3.3725565299391747e-03</internalNodes>
          <leafValues>
            -4.4545596837997437e-01 6.5427139401435852e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 9.6974903717637062e-03</internalNodes>
          <leafValues>
            -7.6784916222095490e-02 3.7775096297264099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 5.9469100960996002e-05</internalNodes>
          <leafValues>
            -1.9261507689952850e-01 1.4976502954959869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 1.1531439609825611e-02</internalNodes>
          <leafValues>
            -7.2360761463642120e-02 3.9209908246994019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 7.4453335255384445e-03</internalNodes>
          <leafValues>
            -9.7494788467884064e-02 2.7714768052101135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -8.3538182079792023e-03</internalNodes>
          <leafValues>
            -4.3182542920112610e-01 8.3596013486385345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 7.9580061137676239e-03</internalNodes>
          <leafValues>
            -1.3946999609470367e-01 2.0231804251670837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -5.0615267828106880e-03</internalNodes>
          <leafValues>
            -4.3952792882919312e-01 6.0590013861656189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 1.4155266107991338e-03</internalNodes>
          <leafValues>
            8.6653865873813629e-02 -3.1190788745880127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 3.2730370294302702e-03</internalNodes>
          <leafValues>
            -9.2678569257259369e-02 3.2697507739067078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -5.8244375395588577e-05</internalNodes>
          <leafValues>
            1.6154348850250244e-01 -1.8788449466228485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 1.0871203616261482e-02</internalNodes>
          <leafValues>
            -6.9862522184848785e-02 3.4972244501113892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.3419371098279953e-02</internalNodes>
          <leafValues>
            3.5601127147674561e-01 -6.8750739097595215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -1.1795345693826675e-02</internalNodes>
          <leafValues>
            -5.3731811046600342e-01 5.0367098301649094e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 1.5830878168344498e-02</internalNodes>
          <leafValues>
            4.0120385587215424e-02 -5.6565237045288086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 9.4312429428100586e-03</internalNodes>
          <leafValues>
            3.9657626301050186e-02 -5.4902064800262451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -2.3191895335912704e-02</internalNodes>
          <leafValues>
            2.6677739620208740e-01 -8.8005863130092621e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -5.7447038125246763e-04</internalNodes>
          <leafValues>
            1.5963895618915558e-01 -1.5494929254055023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 2.1317803859710693e-01</internalNodes>
          <leafValues>
            -5.6245818734169006e-02 4.4165420532226562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -8.8792890310287476e-03</internalNodes>
          <leafValues>
            1.6866797208786011e-01 -1.4348576962947845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -8.3991345018148422e-03</internalNodes>
          <leafValues>
            1.9109474122524261e-01 -1.3352200388908386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -2.1178912371397018e-02</internalNodes>
          <leafValues>
            -7.4103111028671265e-01 3.1324360519647598e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>44</maxWeakCount>
      <stageThreshold>-1.2433875631541014e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 122 -4.0226089768111706e-03</internalNodes>
          <leafValues>
            2.2857142984867096e-01 -2.7103826403617859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1.6689186915755272e-02</internalNodes>
          <leafValues>
            -6.5246862173080444e-01 8.4957912564277649e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -5.1832124590873718e-03</internalNodes>
          <leafValues>
            3.6418795585632324e-01 -1.8075439333915710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -1.6178190708160400e-02</internalNodes>
          <leafValues>
            -7.3393845558166504e-01 6.9081857800483704e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.4578027185052633e-03</internalNodes>
          <leafValues>
            2.5716760754585266e-01 -1.9207866489887238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -2.1193021908402443e-02</internalNodes>
          <leafValues>
            -6.8069636821746826e-01 2.7797309681773186e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 6.8666324950754642e-03</internalNodes>
          <leafValues>
            -1.0291506350040436e-01 3.9258050918579102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 2.9786169528961182e-01</internalNodes>
          <leafValues>
            -1.2639525532722473e-01 4.3864920735359192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -8.7666548788547516e-03</internalNodes>
          <leafValues>
            3.5478499531745911e-01 -1.1601499468088150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -8.6757563985884190e-04</internalNodes>
          <leafValues>
            2.3090641200542450e-01 -1.9359013438224792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 1.6660138964653015e-02</internalNodes>
          <leafValues>
            8.6462803184986115e-02 -6.5558797121047974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 6.7323939874768257e-03</internalNodes>
          <leafValues>
            -1.2467961013317108e-01 3.3101034164428711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 2.5020912289619446e-03</internalNodes>
          <leafValues>
            -1.5242074429988861e-01 2.7607500553131104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -1.0980073362588882e-02</internalNodes>
          <leafValues>
            -5.2228134870529175e-01 8.2825355231761932e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 7.8445076942443848e-03</internalNodes>
          <leafValues>
            6.5143905580043793e-02 -5.1455152034759521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -7.5245718471705914e-03</internalNodes>
          <leafValues>
            -5.4304212331771851e-01 6.3633181154727936e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 6.1323097907006741e-04</internalNodes>
          <leafValues>
            -1.9158019125461578e-01 1.9894289970397949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -2.3396437987685204e-02</internalNodes>
          <leafValues>
            2.7802994847297668e-01 -1.7998965084552765e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -1.0975957848131657e-03</internalNodes>
          <leafValues>
            1.9982838630676270e-01 -1.8547379970550537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -5.4649049416184425e-03</internalNodes>
          <leafValues>
            2.4843104183673859e-01 -1.3632650673389435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 4.4642221182584763e-03</internalNodes>
          <leafValues>
            -9.6931949257850647e-02 3.8460591435432434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 7.1181948296725750e-03</internalNodes>
          <leafValues>
            9.2553429305553436e-02 -4.3052291870117188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -6.8135261535644531e-02</internalNodes>
          <leafValues>
            2.7013990283012390e-01 -1.3925771415233612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 6.4691825537011027e-04</internalNodes>
          <leafValues>
            -1.6698171198368073e-01 2.3192974925041199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -4.0251955389976501e-01</internalNodes>
          <leafValues>
            4.3441891670227051e-01 -7.1753337979316711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -3.8498537614941597e-03</internalNodes>
          <leafValues>
            2.3331508040428162e-01 -1.3664481043815613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 3.0642603524029255e-03</internalNodes>
          <leafValues>
            -1.1657294631004333e-01 3.5358121991157532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -1.5365532040596008e-01</internalNodes>
          <leafValues>
            2.5275149941444397e-01 -1.3723230361938477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 7.2912136092782021e-03</internalNodes>
          <leafValues>
            -9.6581049263477325e-02 3.1165969371795654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -1.3349136337637901e-02</internalNodes>
          <leafValues>
            -6.1164009571075439e-01 5.1829978823661804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -1.3666842132806778e-02</internalNodes>
          <leafValues>
            -6.0090929269790649e-01 4.1212063282728195e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 5.9289294295012951e-03</internalNodes>
          <leafValues>
            -1.3247211277484894e-01 2.4317908287048340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 1.0778887197375298e-02</internalNodes>
          <leafValues>
            -7.3997236788272858e-02 3.6196374893188477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -1.6170631349086761e-01</internalNodes>
          <leafValues>
            4.1023826599121094e-01 -6.4635902643203735e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -1.9550384022295475e-03</internalNodes>
          <leafValues>
            2.0006644725799561e-01 -2.0099380612373352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 1.9128349423408508e-01</internalNodes>
          <leafValues>
            -9.2534013092517853e-02 3.4344232082366943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 1.3646896928548813e-02</internalNodes>
          <leafValues>
            6.3165850937366486e-02 -4.2971295118331909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 9.8695140331983566e-04</internalNodes>
          <leafValues>
            -1.5817949175834656e-01 2.0375154912471771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -2.9573444277048111e-02</internalNodes>
          <leafValues>
            2.7755239605903625e-01 -1.1957414448261261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 1.8580789401312359e-05</internalNodes>
          <leafValues>
            -1.7690123617649078e-01 1.7174787819385529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -1.6506202518939972e-02</internalNodes>
          <leafValues>
            1.6762825846672058e-01 -1.5143881738185883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 2.2782073356211185e-03</internalNodes>
          <leafValues>
            -1.0495108366012573e-01 3.0320644378662109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -1.5709675848484039e-02</internalNodes>
          <leafValues>
            2.1772573888301849e-01 -1.3132780790328979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -8.2525350153446198e-03</internalNodes>
          <leafValues>
            2.6018267869949341e-01 -1.0791824012994766e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-1.2838770896196365e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 166 -2.9166731983423233e-02</internalNodes>
          <leafValues>
            3.2134434580802917e-01 -2.3654514551162720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -4.3897118419408798e-02</internalNodes>
          <leafValues>
            4.4973093271255493e-01 -1.2911003828048706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 1.0161706450162455e-04</internalNodes>
          <leafValues>
            -3.5170608758926392e-01 1.2790204584598541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -1.0719131678342819e-03</internalNodes>
          <leafValues>
            -5.2454376220703125e-01 1.1096807569265366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 8.4056018386036158e-04</internalNodes>
          <leafValues>
            1.3963522017002106e-01 -5.0916314125061035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -2.5844277115538716e-04</internalNodes>
          <leafValues>
            1.6229826211929321e-01 -2.4314272403717041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -1.6942122951149940e-02</internalNodes>
          <leafValues>
            3.6389568448066711e-01 -1.0734438896179199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -7.1392059326171875e-03</internalNodes>
          <leafValues>
            3.0671292543411255e-01 -1.6986560821533203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 6.1695408076047897e-03</internalNodes>
          <leafValues>
            1.4738827943801880e-01 -4.4527491927146912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 2.1291293203830719e-02</internalNodes>
          <leafValues>
            -2.0022536814212799e-01 2.1381577849388123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 3.8805156946182251e-03</internalNodes>
          <leafValues>
            6.5665431320667267e-02 -5.9640824794769287e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -6.7057767882943153e-03</internalNodes>
          <leafValues>
            3.4308692812919617e-01 -1.1037422716617584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -1.0522477095946670e-03</internalNodes>
          <leafValues>
            -3.7408587336540222e-01 1.0659571737051010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.1850631237030029e+00</internalNodes>
          <leafValues>
            -7.1832969784736633e-02 6.5117555856704712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -1.7478435765951872e-03</internalNodes>
          <leafValues>
            -5.1213937997817993e-01 8.3788111805915833e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 7.1702158311381936e-04</internalNodes>
          <leafValues>
            8.4704183042049408e-02 -3.6342582106590271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -7.7812224626541138e-03</internalNodes>
          <leafValues>
            3.0338934063911438e-01 -9.6658140420913696e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 4.3776370584964752e-03</internalNodes>
          <leafValues>
            6.2598794698715210e-02 -4.8292368650436401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -8.7827201932668686e-03</internalNodes>
          <leafValues>
            3.1487587094306946e-01 -9.7284287214279175e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 9.2435833066701889e-03</internalNodes>
          <leafValues>
            -8.8349901139736176e-02 4.2115917801856995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -5.0717201083898544e-03</internalNodes>
          <leafValues>
            -5.9262782335281372e-01 5.6824870407581329e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 -4.1789198294281960e-03</internalNodes>
          <leafValues>
            -6.6866302490234375e-01 3.7242472171783447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 7.8915562480688095e-03</internalNodes>
          <leafValues>
            5.3045701235532761e-02 -4.4689351320266724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -1.1780260503292084e-01</internalNodes>
          <leafValues>
            3.7270608544349670e-01 -6.7187331616878510e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -1.5058460121508688e-04</internalNodes>
          <leafValues>
            1.6492179036140442e-01 -1.9925908744335175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -6.9293426349759102e-03</internalNodes>
          <leafValues>
            2.4420812726020813e-01 -1.0719939321279526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -2.9307734966278076e-01</internalNodes>
          <leafValues>
            4.0702286362648010e-01 -7.5262911617755890e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 7.6863826252520084e-03</internalNodes>
          <leafValues>
            -8.3485744893550873e-02 3.2481652498245239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -1.4250567182898521e-02</internalNodes>
          <leafValues>
            1.6919907927513123e-01 -1.5213292837142944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -3.7360630813054740e-05</internalNodes>
          <leafValues>
            1.4247636497020721e-01 -1.8293286859989166e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -5.6969104334712029e-03</internalNodes>
          <leafValues>
            -5.8269947767257690e-01 4.3175056576728821e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 4.0160701610147953e-03</internalNodes>
          <leafValues>
            -1.1867602914571762e-01 2.1356798708438873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.9473830237984657e-02</internalNodes>
          <leafValues>
            2.4552775919437408e-01 -9.8880119621753693e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -4.4285017065703869e-04</internalNodes>
          <leafValues>
            1.6269597411155701e-01 -1.7510634660720825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 7.2919856756925583e-03</internalNodes>
          <leafValues>
            -8.6889982223510742e-02 2.9728788137435913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -7.4099535122513771e-03</internalNodes>
          <leafValues>
            -5.6164532899856567e-01 4.8055607825517654e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 5.2889101207256317e-03</internalNodes>
          <leafValues>
            6.7653194069862366e-02 -3.2341685891151428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 2.7886137831956148e-03</internalNodes>
          <leafValues>
            -1.0751594603061676e-01 2.2393018007278442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 2.6968779275193810e-04</internalNodes>
          <leafValues>
            9.4696067273616791e-02 -2.5612437725067139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -4.1476947069168091e-01</internalNodes>
          <leafValues>
            -6.7742711305618286e-01 3.3506672829389572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 9.7940385341644287e-02</internalNodes>
          <leafValues>
            -4.5292977243661880e-02 6.4446038007736206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 2.1980814635753632e-03</internalNodes>
          <leafValues>
            -1.2025310099124908e-01 2.0426827669143677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.4283541589975357e-02</internalNodes>
          <leafValues>
            2.1512931585311890e-01 -1.1457387357950211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 1.7412445231457241e-05</internalNodes>
          <leafValues>
            -1.8671758472919464e-01 1.3196194171905518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -6.5338546410202980e-03</internalNodes>
          <leafValues>
            -6.1848104000091553e-01 3.6391317844390869e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -6.4915800467133522e-03</internalNodes>
          <leafValues>
            2.1403393149375916e-01 -1.0789427906274796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 1.0418203892186284e-03</internalNodes>
          <leafValues>
            6.9877237081527710e-02 -3.3446300029754639e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>60</maxWeakCount>
      <stageThreshold>-1.1710030436515808e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 210 1.3801985420286655e-02</internalNodes>
          <leafValues>
            -2.1604561805725098e-01 3.4347686171531677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.1648428626358509e-02</internalNodes>
          <leafValues>
            4.5431339740753174e-01 -1.4329628646373749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -1.3935113325715065e-02</internalNodes>
          <leafValues>
            3.3561316132545471e-01 -1.3320799171924591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -1.0291251353919506e-02</internalNodes>
          <leafValues>
            3.2602849602699280e-01 -1.2097945064306259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 8.2100015133619308e-03</internalNodes>
          <leafValues>
            -1.3439591228961945e-01 3.6773815751075745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 1.0093439370393753e-02</internalNodes>
          <leafValues>
            -8.7883740663528442e-02 3.8733211159706116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -1.2420062907040119e-02</internalNodes>
          <leafValues>
            4.4933375716209412e-01 -4.5148339122533798e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -1.2456804513931274e-02</internalNodes>
          <leafValues>
            -6.2537145614624023e-01 4.4290654361248016e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 1.2037515640258789e-02</internalNodes>
          <leafValues>
            -6.9813445210456848e-02 4.0904176235198975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 9.0090874582529068e-03</internalNodes>
          <leafValues>
            -1.0949654132127762e-01 2.7716204524040222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -1.8855860616895370e-05</internalNodes>
          <leafValues>
            1.3964842259883881e-01 -2.0070226490497589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 1.4256960712373257e-02</internalNodes>
          <leafValues>
            -6.6310077905654907e-02 4.5169007778167725e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -7.9874712973833084e-03</internalNodes>
          <leafValues>
            -5.6566029787063599e-01 4.9459736794233322e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 2.3000277578830719e-03</internalNodes>
          <leafValues>
            -1.1356361210346222e-01 2.2833050787448883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -1.0436503589153290e-01</internalNodes>
          <leafValues>
            2.7031880617141724e-01 -1.1878968030214310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -1.7886974092107266e-05</internalNodes>
          <leafValues>
            1.2864710390567780e-01 -2.2276432812213898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -1.1287147179245949e-02</internalNodes>
          <leafValues>
            1.8485984206199646e-01 -1.3486383855342865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 7.1571748703718185e-03</internalNodes>
          <leafValues>
            4.3866556137800217e-02 -4.3802794814109802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 1.1694453656673431e-02</internalNodes>
          <leafValues>
            -6.9535531103610992e-02 3.4203198552131653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -2.0201652660034597e-05</internalNodes>
          <leafValues>
            1.2906146049499512e-01 -2.0052509009838104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -2.0040914416313171e-01</internalNodes>
          <leafValues>
            2.7274215221405029e-01 -9.8431415855884552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -1.0345645248889923e-02</internalNodes>
          <leafValues>
            2.3338247835636139e-01 -1.3616375625133514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 7.3468685150146484e-03</internalNodes>
          <leafValues>
            6.0714684426784515e-02 -4.0798899531364441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 3.4412154927849770e-03</internalNodes>
          <leafValues>
            -8.8597677648067474e-02 2.5209155678749084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 5.3821009350940585e-04</internalNodes>
          <leafValues>
            -1.3373810052871704e-01 1.6562144458293915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 1.4439111575484276e-02</internalNodes>
          <leafValues>
            -5.1417157053947449e-02 4.0075498819351196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -6.4105559140443802e-03</internalNodes>
          <leafValues>
            2.2620964050292969e-01 -9.1639555990695953e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -7.2014830075204372e-03</internalNodes>
          <leafValues>
            -5.0288790464401245e-01 4.4345609843730927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 6.4453138038516045e-03</internalNodes>
          <leafValues>
            -8.7748333811759949e-02 2.4661304056644440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -6.2476969324052334e-03</internalNodes>
          <leafValues>
            -4.1097670793533325e-01 6.2853932380676270e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -4.0614001452922821e-02</internalNodes>
          <leafValues>
            -6.9618833065032959e-01 2.9660811647772789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 5.6177307851612568e-03</internalNodes>
          <leafValues>
            3.8836389780044556e-02 -5.1575678586959839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -5.6055122986435890e-03</internalNodes>
          <leafValues>
            -3.5260331630706787e-01 5.7658877223730087e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 1.1405226774513721e-02</internalNodes>
          <leafValues>
            5.1582630723714828e-02 -4.2917418479919434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -1.5529207885265350e-02</internalNodes>
          <leafValues>
            2.0240615308284760e-01 -1.0785520076751709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -2.7597865462303162e-01</internalNodes>
          <leafValues>
            6.9085794687271118e-01 -3.2393466681241989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 6.9955340586602688e-03</internalNodes>
          <leafValues>
            -8.9077837765216827e-02 2.5543466210365295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 3.5452321171760559e-02</internalNodes>
          <leafValues>
            3.7778019905090332e-02 -5.7420343160629272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 3.4862712491303682e-03</internalNodes>
          <leafValues>
            4.0055025368928909e-02 -4.0994194149971008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -4.1260393336415291e-03</internalNodes>
          <leafValues>
            1.9387669861316681e-01 -1.0127883404493332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 1.2850993312895298e-02</internalNodes>
          <leafValues>
            -4.9318872392177582e-02 3.8174927234649658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -2.7274773456156254e-03</internalNodes>
          <leafValues>
            2.5327447056770325e-01 -9.0420164167881012e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -2.3881600797176361e-01</internalNodes>
          <leafValues>
            3.2405456900596619e-01 -5.9509836137294769e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -2.0075284410268068e-03</internalNodes>
          <leafValues>
            1.7245766520500183e-01 -1.4300586283206940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -7.0164317730814219e-04</internalNodes>
          <leafValues>
            1.4423534274101257e-01 -1.7216797173023224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -1.6304057836532593e-01</internalNodes>
          <leafValues>
            2.5137180089950562e-01 -9.8384320735931396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 4.3674896005541086e-05</internalNodes>
          <leafValues>
            -1.8341693282127380e-01 1.3672132790088654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -3.1787820160388947e-02</internalNodes>
          <leafValues>
            -5.4546219110488892e-01 3.7993505597114563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -3.9150059223175049e-02</internalNodes>
          <leafValues>
            1.7529287934303284e-01 -1.1049982905387878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -3.3652734011411667e-02</internalNodes>
          <leafValues>
            -7.9709511995315552e-01 2.5839813053607941e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 3.7520234473049641e-03</internalNodes>
          <leafValues>
            2.7065092697739601e-02 -5.9228056669235229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -1.4051336329430342e-03</internalNodes>
          <leafValues>
            1.1808606237173080e-01 -1.7570982873439789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -2.6464453339576721e-01</internalNodes>
          <leafValues>
            5.6475818157196045e-01 -4.6156425029039383e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 3.9906660094857216e-03</internalNodes>
          <leafValues>
            -7.3581285774707794e-02 2.4039173126220703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 6.9826217368245125e-03</internalNodes>
          <leafValues>
            5.6763887405395508e-02 -3.7400570511817932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -5.8039050782099366e-04</internalNodes>
          <leafValues>
            -2.7323043346405029e-01 6.4244225621223450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 1.6788162291049957e-02</internalNodes>
          <leafValues>
            6.9778129458427429e-02 -2.5375390052795410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 6.0218200087547302e-03</internalNodes>
          <leafValues>
            -8.1967309117317200e-02 2.2032488882541656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -9.0447319671511650e-03</internalNodes>
          <leafValues>
            1.9967901706695557e-01 -8.2961454987525940e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -2.7787374332547188e-02</internalNodes>
          <leafValues>
            1.8424978852272034e-01 -1.1135733872652054e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>74</maxWeakCount>
      <stageThreshold>-1.1684528999030590e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 265 -2.3927683010697365e-02</internalNodes>
          <leafValues>
            5.4616045951843262e-01 -9.2530332505702972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -8.1741660833358765e-03</internalNodes>
          <leafValues>
            4.5134097337722778e-01 -9.3108706176280975e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 3.8776673376560211e-02</internalNodes>
          <leafValues>
            4.0637053549289703e-02 -6.3076990842819214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 4.1955002234317362e-04</internalNodes>
          <leafValues>
            -1.9097173213958740e-01 1.5975987911224365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 2.3809846490621567e-02</internalNodes>
          <leafValues>
            -1.2599606812000275e-01 2.6163333654403687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 5.8383960276842117e-03</internalNodes>
          <leafValues>
            5.0749640911817551e-02 -4.5986086130142212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 5.6782858446240425e-03</internalNodes>
          <leafValues>
            -8.4101922810077667e-02 3.7819001078605652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -1.8580789401312359e-05</internalNodes>
          <leafValues>
            1.3948142528533936e-01 -2.2084176540374756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 7.4432613328099251e-03</internalNodes>
          <leafValues>
            5.7803932577371597e-02 -4.5451644062995911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -1.2339336797595024e-02</internalNodes>
          <leafValues>
            3.0634310841560364e-01 -8.9589789509773254e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -2.5293405633419752e-03</internalNodes>
          <leafValues>
            -4.3168005347251892e-01 5.4472707211971283e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 4.5490367338061333e-03</internalNodes>
          <leafValues>
            5.1823936402797699e-02 -5.0596177577972412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -1.2585524469614029e-02</internalNodes>
          <leafValues>
            3.5908806324005127e-01 -6.9982342422008514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 8.6928913369774818e-03</internalNodes>
          <leafValues>
            -7.4947908520698547e-02 3.8808813691139221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -1.7927235603565350e-05</internalNodes>
          <leafValues>
            1.1584043502807617e-01 -1.9569328427314758e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -1.8303925171494484e-03</internalNodes>
          <leafValues>
            -2.2968952357769012e-01 9.9609471857547760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -2.1159462630748749e-01</internalNodes>
          <leafValues>
            3.3750760555267334e-01 -6.9107607007026672e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -1.6299569979310036e-03</internalNodes>
          <leafValues>
            1.8826381862163544e-01 -1.1763916164636612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 6.3292756676673889e-03</internalNodes>
          <leafValues>
            7.0116624236106873e-02 -3.1650361418724060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 2.9658887069672346e-03</internalNodes>
          <leafValues>
            6.5976634621620178e-02 -3.0651110410690308e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -1.6088094562292099e-02</internalNodes>
          <leafValues>
            3.5296040773391724e-01 -5.9849884361028671e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 2.9695904813706875e-03</internalNodes>
          <leafValues>
            -9.9580146372318268e-02 2.1628703176975250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -5.0246277824044228e-03</internalNodes>
          <leafValues>
            -5.1685065031051636e-01 3.9811514317989349e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 4.2617470026016235e-03</internalNodes>
          <leafValues>
            -7.4685074388980865e-02 2.7150633931159973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -7.4188259895890951e-04</internalNodes>
          <leafValues>
            -2.9093134403228760e-01 6.3337646424770355e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -6.5580857917666435e-03</internalNodes>
          <leafValues>
            2.3202356696128845e-01 -8.0385856330394745e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 4.9632471927907318e-05</internalNodes>
          <leafValues>
            -1.9676886498928070e-01 9.9531151354312897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -3.1911462545394897e-02</internalNodes>
          <leafValues>
            2.8044143319129944e-01 -7.2945863008499146e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 1.8628708494361490e-04</internalNodes>
          <leafValues>
            -1.5912170708179474e-01 1.2500990927219391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -3.3776415511965752e-03</internalNodes>
          <leafValues>
            -3.5124707221984863e-01 5.8352995663881302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1.6467574983835220e-02</internalNodes>
          <leafValues>
            3.1699818372726440e-01 -5.9419207274913788e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 6.3658095896244049e-03</internalNodes>
          <leafValues>
            -6.0876797884702682e-02 3.0974012613296509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -2.7316743135452271e-01</internalNodes>
          <leafValues>
            3.2834628224372864e-01 -6.2642149627208710e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -3.9643365889787674e-03</internalNodes>
          <leafValues>
            2.3599085211753845e-01 -8.3059333264827728e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -1.3640526682138443e-02</internalNodes>
          <leafValues>
            -4.0347060561180115e-01 4.6399608254432678e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -6.5994774922728539e-03</internalNodes>
          <leafValues>
            -3.6322882771492004e-01 4.9542225897312164e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -2.3875847458839417e-02</internalNodes>
          <leafValues>
            -4.2111986875534058e-01 4.0687255561351776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 3.5678697749972343e-03</internalNodes>
          <leafValues>
            5.2990011870861053e-02 -3.4196740388870239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -1.3778063468635082e-02</internalNodes>
          <leafValues>
            -4.8118245601654053e-01 3.6950454115867615e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 1.4593839645385742e-02</internalNodes>
          <leafValues>
            -1.0052258521318436e-01 1.9177855551242828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 3.3031485509127378e-03</internalNodes>
          <leafValues>
            -1.0515653342008591e-01 1.8798983097076416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 8.6506027728319168e-03</internalNodes>
          <leafValues>
            4.8731479793787003e-02 -4.2302066087722778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 1.0975123383104801e-02</internalNodes>
          <leafValues>
            -5.8052159845829010e-02 3.1552842259407043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -3.4815244376659393e-02</internalNodes>
          <leafValues>
            1.8320593237876892e-01 -9.4554521143436432e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -5.4418260697275400e-04</internalNodes>
          <leafValues>
            1.3096116483211517e-01 -1.3149780035018921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -5.7666289806365967e-01</internalNodes>
          <leafValues>
            3.0477848649024963e-01 -5.1850177347660065e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 1.2094968697056174e-03</internalNodes>
          <leafValues>
            -1.1532051116228104e-01 1.4343291521072388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 1.7828787676990032e-03</internalNodes>
          <leafValues>
            -8.1563636660575867e-02 1.8453383445739746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -2.2934185341000557e-02</internalNodes>
          <leafValues>
            -6.3451933860778809e-01 2.4520305916666985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -3.5218201577663422e-02</internalNodes>
          <leafValues>
            -6.8340039253234863e-01 1.9932134076952934e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -1.2922929599881172e-02</internalNodes>
          <leafValues>
            -3.5726007819175720e-01 4.1151914745569229e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 2.6529014110565186e-02</internalNodes>
          <leafValues>
            -3.1892646104097366e-02 5.0836443901062012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -3.7659989175153896e-05</internalNodes>
          <leafValues>
            9.7864560782909393e-02 -1.6905380785465240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -6.4194984734058380e-03</internalNodes>
          <leafValues>
            1.7664599418640137e-01 -1.0111963003873825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 1.4853792963549495e-03</internalNodes>
          <leafValues>
            -8.3021931350231171e-02 2.1147964894771576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -4.9491028767079115e-04</internalNodes>
          <leafValues>
            1.0336031764745712e-01 -1.4510430395603180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 6.3335020095109940e-03</internalNodes>
          <leafValues>
            6.8427033722400665e-02 -2.4961748719215393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 1.1895825155079365e-02</internalNodes>
          <leafValues>
            -6.9796577095985413e-02 2.4392032623291016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 6.7529410123825073e-02</internalNodes>
          <leafValues>
            4.0834121406078339e-02 -3.7093836069107056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -4.6471813693642616e-03</internalNodes>
          <leafValues>
            1.4638312160968781e-01 -1.0475616157054901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -1.4241108670830727e-02</internalNodes>
          <leafValues>
            -4.0885183215141296e-01 3.4836199134588242e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.8628024263307452e-03</internalNodes>
          <leafValues>
            -2.9380834102630615e-01 4.8057388514280319e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 2.9563875868916512e-03</internalNodes>
          <leafValues>
            3.1840570271015167e-02 -4.0973371267318726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -3.2190056517720222e-03</internalNodes>
          <leafValues>
            -3.5862493515014648e-01 3.6171201616525650e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 1.2047490105032921e-02</internalNodes>
          <leafValues>
            -4.5133609324693680e-02 2.9776620864868164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -1.2210987508296967e-02</internalNodes>
          <leafValues>
            -3.9709120988845825e-01 3.6809202283620834e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -3.8290691375732422e-01</internalNodes>
          <leafValues>
            -5.9352642297744751e-01 2.1745968610048294e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 4.5816693454980850e-03</internalNodes>
          <leafValues>
            6.6580295562744141e-02 -2.0180901885032654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -4.9066945910453796e-02</internalNodes>
          <leafValues>
            -4.1641393303871155e-01 3.3923916518688202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 -9.2503800988197327e-03</internalNodes>
          <leafValues>
            1.2860207259654999e-01 -1.1566570401191711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 1.1974280932918191e-03</internalNodes>
          <leafValues>
            -1.0344897210597992e-01 1.5674661099910736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -6.2457442283630371e-02</internalNodes>
          <leafValues>
            4.7600704431533813e-01 -3.3281050622463226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 2.8920453041791916e-03</internalNodes>
          <leafValues>
            -5.2762318402528763e-02 2.6853042840957642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -6.0681980103254318e-03</internalNodes>
          <leafValues>
            -3.4467971324920654e-01 4.5200362801551819e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>98</maxWeakCount>
      <stageThreshold>-1.2508862800896168e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 331 -9.7779035568237305e-03</internalNodes>
          <leafValues>
            3.4890511631965637e-01 -1.2060555070638657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 -2.0201652660034597e-05</internalNodes>
          <leafValues>
            1.3188131153583527e-01 -2.5723531842231750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 2.6575207710266113e-02</internalNodes>
          <leafValues>
            -1.4030030369758606e-01 2.5987553596496582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -2.1619275212287903e-03</internalNodes>
          <leafValues>
            2.3161080479621887e-01 -1.4356602728366852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 6.6018843790516257e-04</internalNodes>
          <leafValues>
            1.9670584797859192e-01 -2.7030384540557861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 1.9698180258274078e-03</internalNodes>
          <leafValues>
            -3.3227965235710144e-02 -5.1179164648056030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -1.9965265892096795e-05</internalNodes>
          <leafValues>
            1.3125723600387573e-01 -1.9480583071708679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -1.2800762057304382e-01</internalNodes>
          <leafValues>
            2.7165335416793823e-01 -8.9661039412021637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 1.1844774708151817e-03</internalNodes>
          <leafValues>
            -1.3355407118797302e-01 1.5873588621616364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 1.6166756395250559e-03</internalNodes>
          <leafValues>
            3.6662183701992035e-02 -4.4492387771606445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -8.3334762603044510e-03</internalNodes>
          <leafValues>
            2.8984484076499939e-01 -7.0348612964153290e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 3.6795628257095814e-03</internalNodes>
          <leafValues>
            6.1962459236383438e-02 -3.5241031646728516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -3.3124648034572601e-03</internalNodes>
          <leafValues>
            -2.9940003156661987e-01 7.1387611329555511e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 4.6770423650741577e-03</internalNodes>
          <leafValues>
            5.3723379969596863e-02 -3.3457401394844055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -1.1489349417388439e-02</internalNodes>
          <leafValues>
            2.3737651109695435e-01 -8.8440410792827606e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 1.8670104444026947e-02</internalNodes>
          <leafValues>
            -4.3346218764781952e-02 4.1377422213554382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -6.9185970351099968e-03</internalNodes>
          <leafValues>
            2.5004342198371887e-01 -7.7371388673782349e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -7.7589564025402069e-03</internalNodes>
          <leafValues>
            2.7037250995635986e-01 -7.4005477130413055e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -9.8232342861592770e-04</internalNodes>
          <leafValues>
            -3.2769253849983215e-01 5.7746730744838715e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 -1.9636438228189945e-03</internalNodes>
          <leafValues>
            -3.5230484604835510e-01 5.0177697092294693e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -8.6637781932950020e-03</internalNodes>
          <leafValues>
            2.6883167028427124e-01 -6.5509006381034851e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 6.1846338212490082e-03</internalNodes>
          <leafValues>
            -6.4391054213047028e-02 3.2802337408065796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 1.2627959251403809e-02</internalNodes>
          <leafValues>
            4.3221984058618546e-02 -4.7629484534263611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -1.0051908902823925e-02</internalNodes>
          <leafValues>
            1.3040778040885925e-01 -1.3510702550411224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 5.9732224326580763e-04</internalNodes>
          <leafValues>
            7.1302771568298340e-02 -2.5109392404556274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -4.4501419179141521e-03</internalNodes>
          <leafValues>
            -2.7380079030990601e-01 6.1584718525409698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 1.8583874407340772e-05</internalNodes>
          <leafValues>
            -1.9245634973049164e-01 8.0803975462913513e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -2.3753540217876434e-01</internalNodes>
          <leafValues>
            2.7182975411415100e-01 -7.2345152497291565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -1.8771292161545716e-05</internalNodes>
          <leafValues>
            1.1552316695451736e-01 -1.5908281505107880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 9.2370924539864063e-04</internalNodes>
          <leafValues>
            -8.7830297648906708e-02 1.7978346347808838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 5.7229846715927124e-03</internalNodes>
          <leafValues>
            -8.0620512366294861e-02 2.5221022963523865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -8.7423130869865417e-02</internalNodes>
          <leafValues>
            2.0999808609485626e-01 -8.1159755587577820e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -1.8580789401312359e-05</internalNodes>
          <leafValues>
            1.2107098847627640e-01 -1.9158524274826050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -1.6345161944627762e-02</internalNodes>
          <leafValues>
            1.8369954824447632e-01 -9.6875064074993134e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 1.3038713950663805e-03</internalNodes>
          <leafValues>
            7.4747048318386078e-02 -2.1961772441864014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 3.8199820555746555e-03</internalNodes>
          <leafValues>
            4.1813172399997711e-02 -3.7443748116493225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -1.0844429954886436e-02</internalNodes>
          <leafValues>
            -4.7356882691383362e-01 3.0350910499691963e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -1.3257646933197975e-02</internalNodes>
          <leafValues>
            4.2332860827445984e-01 -3.6755800247192383e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 7.9942233860492706e-03</internalNodes>
          <leafValues>
            4.9396663904190063e-02 -3.3320993185043335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 5.8516436256468296e-03</internalNodes>
          <leafValues>
            -6.7506551742553711e-02 2.5484868884086609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -4.4881263747811317e-03</internalNodes>
          <leafValues>
            1.7579522728919983e-01 -1.1350418627262115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -2.2832255810499191e-02</internalNodes>
          <leafValues>
            -6.8510895967483521e-01 1.8872654065489769e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 2.3590833880007267e-03</internalNodes>
          <leafValues>
            -7.7361479401588440e-02 1.8461787700653076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 5.0544003024697304e-03</internalNodes>
          <leafValues>
            6.2528707087039948e-02 -2.3709294199943542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -1.1140800081193447e-02</internalNodes>
          <leafValues>
            -2.2363145649433136e-01 5.9588555246591568e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.2032691389322281e-02</internalNodes>
          <leafValues>
            6.9077692925930023e-02 -2.3899824917316437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 1.0095139965415001e-02</internalNodes>
          <leafValues>
            -4.5389868319034576e-02 3.4232378005981445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -6.1960499733686447e-03</internalNodes>
          <leafValues>
            2.0865559577941895e-01 -7.6596602797508240e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 4.0077343583106995e-03</internalNodes>
          <leafValues>
            -8.1057302653789520e-02 1.9566501677036285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 3.1900950707495213e-03</internalNodes>
          <leafValues>
            4.3520268052816391e-02 -3.7523359060287476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -8.3097834140062332e-03</internalNodes>
          <leafValues>
            -3.2922822237014771e-01 4.4929809868335724e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 8.6385281756520271e-03</internalNodes>
          <leafValues>
            4.0944695472717285e-02 -3.5524430871009827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 4.2706698877736926e-04</internalNodes>
          <leafValues>
            6.6160768270492554e-02 -2.2279408574104309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -3.4244329435750842e-04</internalNodes>
          <leafValues>
            -2.3178948462009430e-01 7.8150637447834015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 8.3239870145916939e-03</internalNodes>
          <leafValues>
            -9.1720491647720337e-02 1.6744133830070496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -1.1319984681904316e-02</internalNodes>
          <leafValues>
            1.4858087897300720e-01 -1.0801120847463608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -5.0688162446022034e-02</internalNodes>
          <leafValues>
            -4.9249926209449768e-01 2.9799714684486389e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 3.1460807076655328e-04</internalNodes>
          <leafValues>
            -1.3097526133060455e-01 1.0888582468032837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -2.0603593438863754e-03</internalNodes>
          <leafValues>
            1.3063476979732513e-01 -1.0618954896926880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 7.2271842509508133e-03</internalNodes>
          <leafValues>
            -7.2431199252605438e-02 2.3080460727214813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -3.0967156635597348e-04</internalNodes>
          <leafValues>
            1.1360493302345276e-01 -1.1887606978416443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 1.9048715475946665e-03</internalNodes>
          <leafValues>
            -9.0952955186367035e-02 1.5791667997837067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 2.3241518065333366e-03</internalNodes>
          <leafValues>
            -8.8765986263751984e-02 2.1276161074638367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 1.9161495566368103e-01</internalNodes>
          <leafValues>
            2.4128645658493042e-02 -4.9816927313804626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 1.2455438263714314e-03</internalNodes>
          <leafValues>
            3.4856420010328293e-02 -3.4196755290031433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -2.2115088999271393e-02</internalNodes>
          <leafValues>
            -5.1453518867492676e-01 2.4530213326215744e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 1.4713190495967865e-02</internalNodes>
          <leafValues>
            -4.0898170322179794e-02 3.2011601328849792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 1.0786319617182016e-03</internalNodes>
          <leafValues>
            6.2324814498424530e-02 -2.0721285045146942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -1.8583874407340772e-05</internalNodes>
          <leafValues>
            9.5200031995773315e-02 -1.2977246940135956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -1.6616220772266388e-01</internalNodes>
          <leafValues>
            2.4745316803455353e-01 -5.2876323461532593e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 1.2058783322572708e-03</internalNodes>
          <leafValues>
            -1.2252040952444077e-01 1.2962710857391357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 4.1189688444137573e-01</internalNodes>
          <leafValues>
            -1.9444558769464493e-02 6.4123713970184326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 2.3908999282866716e-03</internalNodes>
          <leafValues>
            -9.3981876969337463e-02 1.5898461639881134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -1.9284248352050781e-02</internalNodes>
          <leafValues>
            2.9142671823501587e-01 -4.4989831745624542e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 2.3016754537820816e-02</internalNodes>
          <leafValues>
            -3.6608148366212845e-02 3.4833395481109619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -5.9158108197152615e-03</internalNodes>
          <leafValues>
            -2.7942824363708496e-01 4.7734316438436508e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 2.1915014367550611e-03</internalNodes>
          <leafValues>
            3.5464689135551453e-02 -3.2243779301643372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 2.4271678179502487e-02</internalNodes>
          <leafValues>
            -2.2140836343169212e-02 5.6600159406661987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 4.0559648186899722e-04</internalNodes>
          <leafValues>
            6.7068710923194885e-02 -1.7741842567920685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -4.1001243516802788e-03</internalNodes>
          <leafValues>
            1.4242587983608246e-01 -7.9295933246612549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 2.4393649771809578e-02</internalNodes>
          <leafValues>
            3.1321864575147629e-02 -4.1810005903244019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -1.2955997139215469e-02</internalNodes>
          <leafValues>
            -3.3199590444564819e-01 3.1208714470267296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 8.3729363977909088e-03</internalNodes>
          <leafValues>
            -4.7892961651086807e-02 2.4159952998161316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -3.2266448251903057e-03</internalNodes>
          <leafValues>
            1.3679349422454834e-01 -8.4473565220832825e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 -1.9481289200484753e-03</internalNodes>
          <leafValues>
            -2.4342785775661469e-01 4.7816388309001923e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -1.6405284404754639e-03</internalNodes>
          <leafValues>
            1.6972222924232483e-01 -6.9089874625205994e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -6.3902210968080908e-05</internalNodes>
          <leafValues>
            7.9140096902847290e-02 -1.5214039385318756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 3.3067330718040466e-02</internalNodes>
          <leafValues>
            3.0104855075478554e-02 -4.2471772432327271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 -7.0513211190700531e-02</internalNodes>
          <leafValues>
            -3.4929868578910828e-01 3.3642236143350601e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 1.7627351917326450e-03</internalNodes>
          <leafValues>
            5.9146650135517120e-02 -2.0712631940841675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 1.4818299561738968e-02</internalNodes>
          <leafValues>
            -4.9147408455610275e-02 2.8857889771461487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -3.2044015824794769e-02</internalNodes>
          <leafValues>
            1.4789417386054993e-01 -1.0072575509548187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -1.3661199808120728e-01</internalNodes>
          <leafValues>
            5.2111756801605225e-01 -2.4424383416771889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 2.2597346454858780e-02</internalNodes>
          <leafValues>
            2.2349530830979347e-02 -5.8151727914810181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 4.7691939398646355e-03</internalNodes>
          <leafValues>
            1.0566776618361473e-02 -8.4688520431518555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 4.9925940111279488e-03</internalNodes>
          <leafValues>
            -8.1397734582424164e-02 1.3894219696521759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 1.2907030060887337e-02</internalNodes>
          <leafValues>
            -9.4041265547275543e-02 1.4129543304443359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 2.5957594625651836e-03</internalNodes>
          <leafValues>
            3.4454070031642914e-02 -3.0698838829994202e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2901264727115631e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 416 3.8670051842927933e-02</internalNodes>
          <leafValues>
            -1.2846347689628601e-01 2.9238328337669373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -4.9251475138589740e-04</internalNodes>
          <leafValues>
            1.4658339321613312e-01 -2.0773892104625702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -1.1802814900875092e-02</internalNodes>
          <leafValues>
            3.5735413432121277e-01 -8.0128051340579987e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -1.1520145460963249e-02</internalNodes>
          <leafValues>
            -4.9151983857154846e-01 2.2973204031586647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 2.9688869835808873e-04</internalNodes>
          <leafValues>
            -1.6559717059135437e-01 1.5866231918334961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -2.6742994785308838e-01</internalNodes>
          <leafValues>
            3.0774533748626709e-01 -1.0359679907560349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 8.8345777476206422e-04</internalNodes>
          <leafValues>
            -1.5693694353103638e-01 1.3927960395812988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.3340193778276443e-02</internalNodes>
          <leafValues>
            2.9928243160247803e-01 -5.8493919670581818e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 4.7562299296259880e-03</internalNodes>
          <leafValues>
            -7.8090310096740723e-02 2.6376259326934814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -3.0189999379217625e-03</internalNodes>
          <leafValues>
            1.8501743674278259e-01 -1.0487791895866394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -5.5679105571471155e-05</internalNodes>
          <leafValues>
            1.2150173634290695e-01 -1.5414498746395111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -5.4539138078689575e-01</internalNodes>
          <leafValues>
            4.6010723710060120e-01 -4.6002626419067383e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -6.3131935894489288e-03</internalNodes>
          <leafValues>
            -3.9452704787254333e-01 4.7754030674695969e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 7.8033739700913429e-03</internalNodes>
          <leafValues>
            -7.6719492673873901e-02 2.0993350446224213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 1.9077642355114222e-03</internalNodes>
          <leafValues>
            -1.0655781626701355e-01 2.0342209935188293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -1.0176699608564377e-02</internalNodes>
          <leafValues>
            2.4098554253578186e-01 -8.4385395050048828e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -5.3981486707925797e-03</internalNodes>
          <leafValues>
            -3.9065191149711609e-01 4.6679787337779999e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -7.0894611999392509e-03</internalNodes>
          <leafValues>
            -3.4930133819580078e-01 4.9951903522014618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 2.6339511387050152e-03</internalNodes>
          <leafValues>
            -8.0336496233940125e-02 2.1773296594619751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -7.4503305368125439e-03</internalNodes>
          <leafValues>
            1.5030200779438019e-01 -1.1967507749795914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -2.0201652660034597e-05</internalNodes>
          <leafValues>
            1.1236852407455444e-01 -1.6469112038612366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 5.7547800242900848e-03</internalNodes>
          <leafValues>
            5.3442686796188354e-02 -3.4121841192245483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -2.0505834370851517e-02</internalNodes>
          <leafValues>
            -3.5870051383972168e-01 4.8129308968782425e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -1.9275939464569092e-01</internalNodes>
          <leafValues>
            2.1707396209239960e-01 -8.3130784332752228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 1.9545495510101318e-01</internalNodes>
          <leafValues>
            -7.4462510645389557e-02 2.5291860103607178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -9.6415979787707329e-03</internalNodes>
          <leafValues>
            2.4325861036777496e-01 -6.7466326057910919e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 4.7686696052551270e-03</internalNodes>
          <leafValues>
            -8.6935311555862427e-02 2.3508070409297943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 2.5418854784220457e-03</internalNodes>
          <leafValues>
            -5.2330728620290756e-02 3.2437303662300110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -5.4069375619292259e-03</internalNodes>
          <leafValues>
            1.6610462963581085e-01 -9.9080801010131836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -1.0916769970208406e-03</internalNodes>
          <leafValues>
            1.5956099331378937e-01 -1.2355594336986542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 -4.7503868700005114e-04</internalNodes>
          <leafValues>
            -2.6398336887359619e-01 6.3430488109588623e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -2.9472816735506058e-02</internalNodes>
          <leafValues>
            -5.7608407735824585e-01 2.6805432513356209e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 3.3044209703803062e-03</internalNodes>
          <leafValues>
            3.7164848297834396e-02 -3.8708001375198364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 2.2697793319821358e-03</internalNodes>
          <leafValues>
            -8.0533072352409363e-02 1.9143879413604736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -2.4205464869737625e-02</internalNodes>
          <leafValues>
            -4.9314048886299133e-01 2.9957000166177750e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 2.7435529045760632e-03</internalNodes>
          <leafValues>
            -7.1742035448551178e-02 2.0845897495746613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 4.8377579078078270e-03</internalNodes>
          <leafValues>
            5.1441226154565811e-02 -2.9665094614028931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -3.5810489207506180e-03</internalNodes>
          <leafValues>
            1.8118418753147125e-01 -7.7957436442375183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -1.5853241086006165e-02</internalNodes>
          <leafValues>
            -5.8506280183792114e-01 2.8917085379362106e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -1.6529791057109833e-02</internalNodes>
          <leafValues>
            -5.0304049253463745e-01 2.6760216802358627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 4.9900770187377930e-01</internalNodes>
          <leafValues>
            1.3751156628131866e-02 -8.0435228347778320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 4.0304092690348625e-03</internalNodes>
          <leafValues>
            -8.0149859189987183e-02 1.6314119100570679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -7.2471499443054199e-03</internalNodes>
          <leafValues>
            -3.4505537152290344e-01 3.9965011179447174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -5.7247676886618137e-03</internalNodes>
          <leafValues>
            1.6586746275424957e-01 -8.0784112215042114e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 6.9706658832728863e-03</internalNodes>
          <leafValues>
            -7.4222035706043243e-02 2.4476902186870575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -9.7297262400388718e-03</internalNodes>
          <leafValues>
            -3.5646060109138489e-01 4.1657697409391403e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 2.8109867125749588e-03</internalNodes>
          <leafValues>
            4.8273198306560516e-02 -2.9375591874122620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.0592371691018343e-03</internalNodes>
          <leafValues>
            5.3419675678014755e-02 -2.4922402203083038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -5.8401925489306450e-03</internalNodes>
          <leafValues>
            -2.7548936009407043e-01 4.7346558421850204e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 4.2882330715656281e-02</internalNodes>
          <leafValues>
            3.7395637482404709e-02 -3.1515699625015259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 5.1834778860211372e-03</internalNodes>
          <leafValues>
            4.1013550013303757e-02 -2.9717659950256348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 2.8713014908134937e-03</internalNodes>
          <leafValues>
            -7.1243762969970703e-02 1.8907596170902252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 1.5354270581156015e-03</internalNodes>
          <leafValues>
            -8.4740228950977325e-02 1.7345400154590607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -8.0481208860874176e-03</internalNodes>
          <leafValues>
            -3.2354551553726196e-01 4.1083887219429016e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 1.9378785509616137e-03</internalNodes>
          <leafValues>
            -6.5269805490970612e-02 1.9804257154464722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 1.3468714896589518e-03</internalNodes>
          <leafValues>
            -9.9409542977809906e-02 1.5531423687934875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -3.5018788184970617e-04</internalNodes>
          <leafValues>
            9.2936962842941284e-02 -1.5953420102596283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 4.4430280104279518e-03</internalNodes>
          <leafValues>
            -6.9675132632255554e-02 2.0007847249507904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 1.0170100256800652e-02</internalNodes>
          <leafValues>
            3.9900548756122589e-02 -4.2952752113342285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 1.9698184914886951e-03</internalNodes>
          <leafValues>
            4.7409076243638992e-02 -2.6218542456626892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 2.1715485490858555e-03</internalNodes>
          <leafValues>
            -9.9296383559703827e-02 1.3932204246520996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -6.4065158367156982e-03</internalNodes>
          <leafValues>
            1.9718109071254730e-01 -7.9458966851234436e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -7.0579187013208866e-03</internalNodes>
          <leafValues>
            1.2673947215080261e-01 -9.6248097717761993e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 1.0071599856019020e-02</internalNodes>
          <leafValues>
            -5.3099237382411957e-02 2.7642041444778442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 4.6535804867744446e-03</internalNodes>
          <leafValues>
            3.5985074937343597e-02 -3.9268639683723450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -8.2940049469470978e-03</internalNodes>
          <leafValues>
            -2.9744240641593933e-01 4.0770027786493301e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -5.1055803894996643e-02</internalNodes>
          <leafValues>
            -4.5032146573066711e-01 2.5490371510386467e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 8.5323239909484982e-04</internalNodes>
          <leafValues>
            5.6305453181266785e-02 -2.1310892701148987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -4.0197880007326603e-03</internalNodes>
          <leafValues>
            1.7960004508495331e-01 -6.4910300076007843e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 4.0647163987159729e-03</internalNodes>
          <leafValues>
            -7.4151784181594849e-02 1.7920991778373718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -1.8506398191675544e-05</internalNodes>
          <leafValues>
            1.0264746844768524e-01 -1.2298204749822617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 -1.0500915348529816e-02</internalNodes>
          <leafValues>
            -3.1978312134742737e-01 3.8006965070962906e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 1.6720673302188516e-03</internalNodes>
          <leafValues>
            4.3162643909454346e-02 -2.6577374339103699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 6.4355414360761642e-03</internalNodes>
          <leafValues>
            -5.1862951368093491e-02 2.2585462033748627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1.5404491568915546e-04</internalNodes>
          <leafValues>
            -1.7101238667964935e-01 6.9235786795616150e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 3.9336895570158958e-03</internalNodes>
          <leafValues>
            -6.0457009822130203e-02 2.0149868726730347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 -5.0950637087225914e-03</internalNodes>
          <leafValues>
            1.7403444647789001e-01 -1.1525539308786392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 3.6908578476868570e-04</internalNodes>
          <leafValues>
            -9.7071334719657898e-02 1.2525755167007446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -1.2655100785195827e-02</internalNodes>
          <leafValues>
            1.5372174978256226e-01 -9.2828541994094849e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -2.6802200078964233e-01</internalNodes>
          <leafValues>
            3.8609769940376282e-01 -3.6305192857980728e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -2.5364453904330730e-03</internalNodes>
          <leafValues>
            1.3896138966083527e-01 -8.3639532327651978e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -1.5940111130475998e-02</internalNodes>
          <leafValues>
            -4.6185922622680664e-01 2.5889443233609200e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 2.1387382876127958e-03</internalNodes>
          <leafValues>
            -6.9225423038005829e-02 1.7555308341979980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -6.0220016166567802e-05</internalNodes>
          <leafValues>
            7.7323876321315765e-02 -1.4125730097293854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -5.1532372832298279e-02</internalNodes>
          <leafValues>
            1.8955419957637787e-01 -6.6784814000129700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -1.4276797883212566e-03</internalNodes>
          <leafValues>
            1.3459299504756927e-01 -9.6598707139492035e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -7.6583204790949821e-03</internalNodes>
          <leafValues>
            9.4827704131603241e-02 -1.2578417360782623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -3.1112888827919960e-03</internalNodes>
          <leafValues>
            -2.4794150888919830e-01 4.9807805567979813e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 2.9491424560546875e-02</internalNodes>
          <leafValues>
            1.7218511551618576e-02 -6.8939518928527832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 -6.3428230350837111e-04</internalNodes>
          <leafValues>
            1.4097855985164642e-01 -7.8799799084663391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 1.9463334465399384e-03</internalNodes>
          <leafValues>
            3.4722108393907547e-02 -3.2683604955673218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 3.2058160752058029e-02</internalNodes>
          <leafValues>
            -2.7745332568883896e-02 4.0263718366622925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.6579900402575731e-03</internalNodes>
          <leafValues>
            -2.3109550774097443e-01 5.1074009388685226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -4.5530479401350021e-03</internalNodes>
          <leafValues>
            1.2915115058422089e-01 -8.0347299575805664e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -4.8464667052030563e-03</internalNodes>
          <leafValues>
            1.0163777321577072e-01 -1.0488548129796982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 3.9325237274169922e-02</internalNodes>
          <leafValues>
            2.8899196535348892e-02 -3.9656507968902588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 1.3189595192670822e-03</internalNodes>
          <leafValues>
            -5.1641169935464859e-02 2.1911369264125824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -5.0518638454377651e-03</internalNodes>
          <leafValues>
            -2.7219477295875549e-01 4.3022628873586655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -2.9496001079678535e-03</internalNodes>
          <leafValues>
            1.4474026858806610e-01 -8.5674785077571869e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -3.7303351564332843e-04</internalNodes>
          <leafValues>
            9.5180779695510864e-02 -1.3038769364356995e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1520565617829561e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 501 4.5470036566257477e-02</internalNodes>
          <leafValues>
            -1.3925418257713318e-01 3.1563904881477356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -9.0704578906297684e-03</internalNodes>
          <leafValues>
            2.6994225382804871e-01 -9.9846109747886658e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -6.9068279117345810e-03</internalNodes>
          <leafValues>
            2.5789225101470947e-01 -9.6164390444755554e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 6.8161054514348507e-04</internalNodes>
          <leafValues>
            -2.0610158145427704e-01 1.0259672999382019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -2.4849113076925278e-02</internalNodes>
          <leafValues>
            -4.2048844695091248e-01 2.2066265344619751e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 1.0655005462467670e-03</internalNodes>
          <leafValues>
            7.7739879488945007e-02 -2.8996548056602478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 1.5929036308079958e-03</internalNodes>
          <leafValues>
            -7.9745911061763763e-02 2.2797256708145142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -5.6735286489129066e-03</internalNodes>
          <leafValues>
            2.3163186013698578e-01 -8.2175247371196747e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 2.4663060903549194e-03</internalNodes>
          <leafValues>
            5.0783701241016388e-02 -3.3978962898254395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -6.4925006881821901e-05</internalNodes>
          <leafValues>
            9.9664270877838135e-02 -1.7362636327743530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 6.2962761148810387e-03</internalNodes>
          <leafValues>
            -5.6281197816133499e-02 2.7446773648262024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -4.5934699475765228e-02</internalNodes>
          <leafValues>
            2.2007870674133301e-01 -7.1929827332496643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 1.3888080604374409e-02</internalNodes>
          <leafValues>
            -5.6802511215209961e-02 3.0529868602752686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 2.1100612357258797e-03</internalNodes>
          <leafValues>
            -9.5540165901184082e-02 1.7506599426269531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -4.4948402792215347e-03</internalNodes>
          <leafValues>
            -3.0457076430320740e-01 5.8517202734947205e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 4.4607641175389290e-03</internalNodes>
          <leafValues>
            5.2765380591154099e-02 -3.1564238667488098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 3.2516397535800934e-02</internalNodes>
          <leafValues>
            3.3428736031055450e-02 -5.2012348175048828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -1.1733080260455608e-02</internalNodes>
          <leafValues>
            -2.4093790352344513e-01 5.7384625077247620e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 7.3082774179056287e-05</internalNodes>
          <leafValues>
            -1.3246709108352661e-01 1.0159198939800262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -4.6765011548995972e-01</internalNodes>
          <leafValues>
            2.7105027437210083e-01 -5.6064397096633911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -5.8448837080504745e-05</internalNodes>
          <leafValues>
            1.0972987115383148e-01 -1.4265672862529755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 6.5719750709831715e-03</internalNodes>
          <leafValues>
            -1.0838074237108231e-01 1.3873279094696045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 1.9965265892096795e-05</internalNodes>
          <leafValues>
            -1.5194509923458099e-01 1.0075227171182632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -3.7045702338218689e-03</internalNodes>
          <leafValues>
            1.6200971603393555e-01 -9.0394824743270874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 5.4696127772331238e-03</internalNodes>
          <leafValues>
            -6.4985223114490509e-02 2.1663498878479004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -1.7012896933010779e-05</internalNodes>
          <leafValues>
            8.9034125208854675e-02 -1.4540766179561615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -1.6226962208747864e-01</internalNodes>
          <leafValues>
            3.4940129518508911e-01 -3.8562584668397903e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 1.9756508991122246e-03</internalNodes>
          <leafValues>
            5.7324223220348358e-02 -2.4870827794075012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 1.1018933728337288e-02</internalNodes>
          <leafValues>
            -5.5278547108173370e-02 2.1996995806694031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 3.3388226293027401e-03</internalNodes>
          <leafValues>
            -7.9958692193031311e-02 1.4586861431598663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -1.8022736907005310e-01</internalNodes>
          <leafValues>
            2.0899088680744171e-01 -6.0319613665342331e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 4.9742509145289660e-04</internalNodes>
          <leafValues>
            -1.8311119079589844e-01 9.1030247509479523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 -2.2531745955348015e-02</internalNodes>
          <leafValues>
            -5.9084469079971313e-01 2.1501740440726280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 9.1448724269866943e-03</internalNodes>
          <leafValues>
            -3.1497996300458908e-02 4.1704636812210083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -5.1472196355462074e-03</internalNodes>
          <leafValues>
            1.6539379954338074e-01 -7.4949264526367188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 2.8996425680816174e-03</internalNodes>
          <leafValues>
            -1.0240047425031662e-01 1.5689280629158020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -5.0419401377439499e-03</internalNodes>
          <leafValues>
            1.2642891705036163e-01 -1.0310626029968262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -1.9454877474345267e-05</internalNodes>
          <leafValues>
            9.4791620969772339e-02 -1.4591813087463379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 2.7690893039107323e-03</internalNodes>
          <leafValues>
            3.2491568475961685e-02 -4.3596944212913513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 5.0884522497653961e-03</internalNodes>
          <leafValues>
            -6.7640744149684906e-02 1.8855458498001099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -2.3633507080376148e-03</internalNodes>
          <leafValues>
            1.4428627490997314e-01 -1.0977390408515930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 2.9595224186778069e-03</internalNodes>
          <leafValues>
            3.8936983793973923e-02 -3.2094168663024902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -8.9965923689305782e-04</internalNodes>
          <leafValues>
            -2.2213137149810791e-01 5.3731344640254974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 5.1179155707359314e-04</internalNodes>
          <leafValues>
            5.3349968045949936e-02 -2.3784664273262024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -4.9037054181098938e-02</internalNodes>
          <leafValues>
            -7.6379001140594482e-01 1.3379227370023727e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 9.1786878183484077e-03</internalNodes>
          <leafValues>
            -6.8364366888999939e-02 1.7579124867916107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 5.2510062232613564e-04</internalNodes>
          <leafValues>
            -1.1427415907382965e-01 1.0756895691156387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 1.6104055568575859e-02</internalNodes>
          <leafValues>
            -4.8405349254608154e-02 3.0239963531494141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.7616007244214416e-03</internalNodes>
          <leafValues>
            -2.1040864288806915e-01 5.9669602662324905e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -1.1302435770630836e-02</internalNodes>
          <leafValues>
            -4.3605661392211914e-01 2.2142924368381500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -1.4376236125826836e-02</internalNodes>
          <leafValues>
            3.6850875616073608e-01 -3.1810667365789413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -1.0965308174490929e-02</internalNodes>
          <leafValues>
            -3.0669489502906799e-01 3.7406634539365768e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -3.8235422689467669e-03</internalNodes>
          <leafValues>
            1.6120830178260803e-01 -7.8047975897789001e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 -7.0545105263590813e-03</internalNodes>
          <leafValues>
            -4.0489017963409424e-01 2.5413369759917259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -5.2540637552738190e-03</internalNodes>
          <leafValues>
            1.6211172938346863e-01 -6.9513991475105286e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -4.6133701689541340e-03</internalNodes>
          <leafValues>
            1.4479231834411621e-01 -7.1213789284229279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -4.1538942605257034e-04</internalNodes>
          <leafValues>
            -1.9345904886722565e-01 5.6044142693281174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -1.5874817967414856e-02</internalNodes>
          <leafValues>
            1.8553778529167175e-01 -5.9115473181009293e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 2.4174288846552372e-03</internalNodes>
          <leafValues>
            -4.3195389211177826e-02 2.7573463320732117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 5.7846708223223686e-03</internalNodes>
          <leafValues>
            -5.5588480085134506e-02 2.1356709301471710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -5.2397432737052441e-03</internalNodes>
          <leafValues>
            -5.0139969587326050e-01 1.8312394618988037e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 1.8343654274940491e-01</internalNodes>
          <leafValues>
            -3.2817326486110687e-02 3.2169315218925476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 2.4915896356105804e-03</internalNodes>
          <leafValues>
            4.9408659338951111e-02 -2.0701920986175537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 5.4881749674677849e-03</internalNodes>
          <leafValues>
            -5.2362903952598572e-02 1.8773587048053741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -8.2558463327586651e-04</internalNodes>
          <leafValues>
            1.1378615349531174e-01 -8.5131436586380005e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 3.9681624621152878e-03</internalNodes>
          <leafValues>
            4.9860339611768723e-02 -2.2435534000396729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -8.3927027881145477e-03</internalNodes>
          <leafValues>
            -2.9864966869354248e-01 3.2703250646591187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -4.0325012058019638e-02</internalNodes>
          <leafValues>
            -3.0784487724304199e-01 3.4048140048980713e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 6.3565424643456936e-03</internalNodes>
          <leafValues>
            -5.7268224656581879e-02 1.9614940881729126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -4.3132929131388664e-03</internalNodes>
          <leafValues>
            1.1745493859052658e-01 -1.0578259825706482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 -4.5404247939586639e-03</internalNodes>
          <leafValues>
            -3.1573933362960815e-01 3.8099132478237152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 4.9606832908466458e-04</internalNodes>
          <leafValues>
            -1.2644186615943909e-01 8.5528448224067688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 6.7095863632857800e-03</internalNodes>
          <leafValues>
            -3.9206750690937042e-02 2.6089134812355042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -5.4897065274417400e-03</internalNodes>
          <leafValues>
            1.4044296741485596e-01 -6.9386713206768036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -1.8578430172055960e-05</internalNodes>
          <leafValues>
            8.0229587852954865e-02 -1.1957308650016785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 -3.8271429948508739e-03</internalNodes>
          <leafValues>
            1.0816733539104462e-01 -9.8567962646484375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -3.4449409693479538e-02</internalNodes>
          <leafValues>
            -5.0353908538818359e-01 2.3063607513904572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 -3.4529503434896469e-02</internalNodes>
          <leafValues>
            -4.5439213514328003e-01 2.1936807781457901e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -3.5730771720409393e-02</internalNodes>
          <leafValues>
            -3.6021652817726135e-01 2.5284660980105400e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 1.8038859125226736e-03</internalNodes>
          <leafValues>
            -5.3812157362699509e-02 1.8203367292881012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 1.3083624653518200e-03</internalNodes>
          <leafValues>
            5.8001127094030380e-02 -1.6958293318748474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -8.2002766430377960e-04</internalNodes>
          <leafValues>
            9.0818069875240326e-02 -1.1620977520942688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 4.8768757842481136e-03</internalNodes>
          <leafValues>
            -7.0991292595863342e-02 1.4206339418888092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -8.8109932839870453e-03</internalNodes>
          <leafValues>
            1.6892109811306000e-01 -6.1593081802129745e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 4.5820017112419009e-04</internalNodes>
          <leafValues>
            5.4614581167697906e-02 -1.8289498984813690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 1.6318748239427805e-03</internalNodes>
          <leafValues>
            4.7886200249195099e-02 -1.8199025094509125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -2.3029850423336029e-01</internalNodes>
          <leafValues>
            -5.3617608547210693e-01 1.4960629865527153e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 1.4665144681930542e-01</internalNodes>
          <leafValues>
            -1.6583824530243874e-02 5.8624070882797241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 -8.7073994800448418e-03</internalNodes>
          <leafValues>
            1.4060118794441223e-01 -6.8060748279094696e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -4.5559024438261986e-03</internalNodes>
          <leafValues>
            1.9027666747570038e-01 -5.1546733826398849e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -5.2273813635110855e-03</internalNodes>
          <leafValues>
            1.5809285640716553e-01 -6.4510941505432129e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 4.8806230188347399e-04</internalNodes>
          <leafValues>
            5.9081554412841797e-02 -1.7708328366279602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -7.9708117991685867e-03</internalNodes>
          <leafValues>
            -3.1596127152442932e-01 3.2755136489868164e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 6.8214227212592959e-04</internalNodes>
          <leafValues>
            -9.1823279857635498e-02 1.0080521553754807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -5.5267242714762688e-03</internalNodes>
          <leafValues>
            1.0663235932588577e-01 -1.0124704241752625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -1.1363357305526733e-02</internalNodes>
          <leafValues>
            -2.8692343831062317e-01 3.4616246819496155e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -1.5917561948299408e-02</internalNodes>
          <leafValues>
            -4.8983067274093628e-01 1.8703373149037361e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 3.9263879880309105e-03</internalNodes>
          <leafValues>
            -5.0799604505300522e-02 1.9453804194927216e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 2.2919939365237951e-03</internalNodes>
          <leafValues>
            -2.9840292409062386e-02 3.1924790143966675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 3.1196034979075193e-03</internalNodes>
          <leafValues>
            -4.8992928117513657e-02 1.8770785629749298e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1493304902687669e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 593 1.2537949718534946e-02</internalNodes>
          <leafValues>
            -1.6301703453063965e-01 2.6205998659133911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.8314063549041748e-02</internalNodes>
          <leafValues>
            2.9678323864936829e-01 -7.5456060469150543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 2.8263735584914684e-03</internalNodes>
          <leafValues>
            -1.1536229401826859e-01 1.8393687903881073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 9.7228479385375977e-01</internalNodes>
          <leafValues>
            -8.3279490470886230e-02 3.0451411008834839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 3.1314790248870850e-03</internalNodes>
          <leafValues>
            -9.4824053347110748e-02 1.9401946663856506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 -6.2584700062870979e-03</internalNodes>
          <leafValues>
            2.3524232208728790e-01 -7.5269542634487152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 -6.6558113321661949e-03</internalNodes>
          <leafValues>
            1.9298744201660156e-01 -8.9070558547973633e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 6.3041727989912033e-03</internalNodes>
          <leafValues>
            7.8060954809188843e-02 -4.2130649089813232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 2.0533953793346882e-03</internalNodes>
          <leafValues>
            -1.5059158205986023e-01 1.3111327588558197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -8.7990704923868179e-03</internalNodes>
          <leafValues>
            2.1555350720882416e-01 -5.8510113507509232e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -4.3119393289089203e-02</internalNodes>
          <leafValues>
            -4.9408343434333801e-01 1.1416906490921974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -5.0317347049713135e-03</internalNodes>
          <leafValues>
            -3.2182544469833374e-01 5.0054837018251419e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -2.0982306450605392e-02</internalNodes>
          <leafValues>
            -2.2308844327926636e-01 5.4979894310235977e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -1.9897759557352401e-05</internalNodes>
          <leafValues>
            1.0252700001001358e-01 -1.4515225589275360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 1.2283813208341599e-02</internalNodes>
          <leafValues>
            -4.7735899686813354e-02 2.5927364826202393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -9.9457334727048874e-03</internalNodes>
          <leafValues>
            2.1601559221744537e-01 -6.3138946890830994e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 3.3941357396543026e-03</internalNodes>
          <leafValues>
            -9.0161204338073730e-02 1.7946100234985352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -6.5649561583995819e-03</internalNodes>
          <leafValues>
            -3.4236764907836914e-01 4.0260571986436844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -2.3108744062483311e-03</internalNodes>
          <leafValues>
            -2.6564565300941467e-01 4.8518519848585129e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 6.6455663181841373e-03</internalNodes>
          <leafValues>
            5.0455797463655472e-02 -2.3928344249725342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -1.2671916047111154e-03</internalNodes>
          <leafValues>
            1.5210287272930145e-01 -8.1092000007629395e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 3.6892637144774199e-03</internalNodes>
          <leafValues>
            -6.6920787096023560e-02 1.7816695570945740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -6.7030275240540504e-03</internalNodes>
          <leafValues>
            1.9113409519195557e-01 -6.5603636205196381e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 3.7567061372101307e-03</internalNodes>
          <leafValues>
            -7.6736204326152802e-02 2.1371415257453918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -3.5147182643413544e-05</internalNodes>
          <leafValues>
            1.0883387178182602e-01 -1.1978851258754730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -2.4937209673225880e-03</internalNodes>
          <leafValues>
            1.6134518384933472e-01 -7.4876219034194946e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 2.5500421179458499e-04</internalNodes>
          <leafValues>
            -1.4783038198947906e-01 9.9830754101276398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 1.9897934980690479e-03</internalNodes>
          <leafValues>
            5.3696468472480774e-02 -2.2687068581581116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -6.6004291176795959e-02</internalNodes>
          <leafValues>
            -6.3363367319107056e-01 1.6593601554632187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 -2.6303166523575783e-03</internalNodes>
          <leafValues>
            1.7936125397682190e-01 -6.3054330646991730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 2.2482013702392578e-01</internalNodes>
          <leafValues>
            -2.6041507720947266e-02 3.9750036597251892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -2.5185063481330872e-01</internalNodes>
          <leafValues>
            3.8136807084083557e-01 -2.7970716357231140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -2.7640915941447020e-03</internalNodes>
          <leafValues>
            -2.9282477498054504e-01 3.7300899624824524e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -9.5496349968016148e-04</internalNodes>
          <leafValues>
            1.1927973479032516e-01 -9.2453666031360626e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 4.3623056262731552e-03</internalNodes>
          <leafValues>
            -6.1078317463397980e-02 1.7232161760330200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 1.7869460862129927e-05</internalNodes>
          <leafValues>
            -1.2133552134037018e-01 8.5906229913234711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -5.3027737140655518e-01</internalNodes>
          <leafValues>
            3.2431754469871521e-01 -3.6037009209394455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 -1.9661683836602606e-05</internalNodes>
          <leafValues>
            7.7647462487220764e-02 -1.4461964368820190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 -2.0525553263723850e-03</internalNodes>
          <leafValues>
            1.0964269936084747e-01 -1.0464668273925781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -4.2870931327342987e-02</internalNodes>
          <leafValues>
            -2.5794702768325806e-01 4.2523715645074844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 1.2252188753336668e-03</internalNodes>
          <leafValues>
            -9.3582108616828918e-02 1.1122224479913712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 1.6145104309543967e-03</internalNodes>
          <leafValues>
            -5.9941928833723068e-02 1.7495228350162506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -4.5422144234180450e-02</internalNodes>
          <leafValues>
            -5.8651602268218994e-01 1.7211364582180977e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -5.6423600763082504e-03</internalNodes>
          <leafValues>
            -3.5560104250907898e-01 2.5355126708745956e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 -2.6827365159988403e-02</internalNodes>
          <leafValues>
            -7.7992498874664307e-01 1.0619740001857281e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -1.4559500850737095e-02</internalNodes>
          <leafValues>
            -2.9889282584190369e-01 3.0127795413136482e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 2.5702961720526218e-03</internalNodes>
          <leafValues>
            2.8648607432842255e-02 -3.3967101573944092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 1.8586108926683664e-03</internalNodes>
          <leafValues>
            -5.1352173089981079e-02 2.0055164396762848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -9.2359567061066628e-03</internalNodes>
          <leafValues>
            1.5816627442836761e-01 -7.1549117565155029e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 3.9494880475103855e-03</internalNodes>
          <leafValues>
            -6.7832782864570618e-02 1.5425422787666321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 1.0630469024181366e-01</internalNodes>
          <leafValues>
            2.6759883388876915e-02 -4.3304687738418579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 1.9542467780411243e-03</internalNodes>
          <leafValues>
            4.1294068098068237e-02 -2.4058647453784943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 2.7417469769716263e-02</internalNodes>
          <leafValues>
            3.1719662249088287e-02 -3.2157567143440247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 2.7283108793199062e-03</internalNodes>
          <leafValues>
            -6.3836172223091125e-02 1.6243344545364380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 -2.4000328266993165e-04</internalNodes>
          <leafValues>
            9.7047567367553711e-02 -1.1400768160820007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -2.1011349745094776e-03</internalNodes>
          <leafValues>
            1.2548413872718811e-01 -8.1538207828998566e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -2.1521713584661484e-02</internalNodes>
          <leafValues>
            -7.2318488359451294e-01 1.6796814277768135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 1.2370982440188527e-03</internalNodes>
          <leafValues>
            6.0610666871070862e-02 -1.4400769770145416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -1.4692898839712143e-02</internalNodes>
          <leafValues>
            -6.4183127880096436e-01 1.4952610246837139e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 -7.2160363197326660e-03</internalNodes>
          <leafValues>
            1.6463252902030945e-01 -5.5621236562728882e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -3.9739636704325676e-03</internalNodes>
          <leafValues>
            2.0145235955715179e-01 -6.3335277140140533e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 -5.3751445375382900e-03</internalNodes>
          <leafValues>
            -3.0275043845176697e-01 3.6315735429525375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 8.3755259402096272e-04</internalNodes>
          <leafValues>
            -8.6231999099254608e-02 1.0982181876897812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -1.1456599459052086e-02</internalNodes>
          <leafValues>
            2.7653628587722778e-01 -3.5614669322967529e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -3.7943078204989433e-03</internalNodes>
          <leafValues>
            -2.2719767689704895e-01 4.1964665055274963e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -2.8451289981603622e-03</internalNodes>
          <leafValues>
            1.6500583291053772e-01 -6.2233019620180130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -1.0851396247744560e-02</internalNodes>
          <leafValues>
            -3.4369722008705139e-01 2.8751490637660027e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 5.0546685233712196e-03</internalNodes>
          <leafValues>
            4.3326281011104584e-02 -2.1157829463481903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -2.0698080770671368e-03</internalNodes>
          <leafValues>
            1.1942996829748154e-01 -7.1640364825725555e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -5.9696505777537823e-03</internalNodes>
          <leafValues>
            1.3697879016399384e-01 -8.5460618138313293e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 4.1924545168876648e-01</internalNodes>
          <leafValues>
            1.4424348250031471e-02 -5.3021508455276489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 2.7897683903574944e-03</internalNodes>
          <leafValues>
            -7.2366341948509216e-02 1.2685835361480713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -2.5449533131904900e-04</internalNodes>
          <leafValues>
            -1.4359918236732483e-01 6.6263481974601746e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 1.3947864063084126e-03</internalNodes>
          <leafValues>
            -6.3334859907627106e-02 1.3920721411705017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -4.6966900117695332e-03</internalNodes>
          <leafValues>
            -2.0332638919353485e-01 4.4568926095962524e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 4.0494184941053391e-03</internalNodes>
          <leafValues>
            4.0355809032917023e-02 -2.4069708585739136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -2.0135375857353210e-01</internalNodes>
          <leafValues>
            2.8090080618858337e-01 -3.2522037625312805e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 -8.7860564235597849e-04</internalNodes>
          <leafValues>
            1.1651781946420670e-01 -9.0799696743488312e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -1.1354940012097359e-02</internalNodes>
          <leafValues>
            1.4335490763187408e-01 -7.3741264641284943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 6.1396295204758644e-03</internalNodes>
          <leafValues>
            2.2373845800757408e-02 -4.5146259665489197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 -6.5577775239944458e-03</internalNodes>
          <leafValues>
            1.1249991506338120e-01 -8.3317928016185760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 5.3858291357755661e-03</internalNodes>
          <leafValues>
            -5.2603922784328461e-02 1.8133127689361572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -1.7805616153054871e-05</internalNodes>
          <leafValues>
            7.7310547232627869e-02 -1.3333095610141754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -1.0915061458945274e-02</internalNodes>
          <leafValues>
            1.0427661240100861e-01 -8.7074950337409973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -1.8877157708629966e-04</internalNodes>
          <leafValues>
            -1.4863067865371704e-01 6.6801667213439941e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -5.1860874518752098e-03</internalNodes>
          <leafValues>
            -3.8240313529968262e-01 2.3915359750390053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 1.0793048422783613e-03</internalNodes>
          <leafValues>
            -6.9885976612567902e-02 1.1960396915674210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -2.0383329683681950e-05</internalNodes>
          <leafValues>
            7.3766261339187622e-02 -1.2012488394975662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 -1.5183226205408573e-02</internalNodes>
          <leafValues>
            3.1996622681617737e-01 -3.3443555235862732e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -3.7302167620509863e-03</internalNodes>
          <leafValues>
            9.7650326788425446e-02 -9.7940914332866669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 5.7151477085426450e-04</internalNodes>
          <leafValues>
            -1.0420771688222885e-01 8.4393098950386047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 8.9922556653618813e-03</internalNodes>
          <leafValues>
            3.6975946277379990e-02 -2.2785420715808868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 2.5808545760810375e-03</internalNodes>
          <leafValues>
            -4.0180731564760208e-02 2.1413171291351318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 2.0861395169049501e-03</internalNodes>
          <leafValues>
            4.2256936430931091e-02 -2.2902329266071320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -2.8416607528924942e-03</internalNodes>
          <leafValues>
            2.9751613736152649e-01 -3.1130939722061157e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -1.4258243143558502e-01</internalNodes>
          <leafValues>
            3.9771458506584167e-01 -1.8304934725165367e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 -1.2467635795474052e-02</internalNodes>
          <leafValues>
            -7.2248923778533936e-01 1.2543161399662495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -8.1125512719154358e-02</internalNodes>
          <leafValues>
            -2.7288919687271118e-01 2.6086248457431793e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -6.9504240527749062e-03</internalNodes>
          <leafValues>
            1.0597163438796997e-01 -7.0217981934547424e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 2.0452016033232212e-03</internalNodes>
          <leafValues>
            -7.0888184010982513e-02 1.3036300241947174e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1400054129771888e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 416 5.7581543922424316e-02</internalNodes>
          <leafValues>
            -9.5299422740936279e-02 3.3109620213508606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -1.6774419695138931e-02</internalNodes>
          <leafValues>
            3.1780433654785156e-01 -6.6873662173748016e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -4.3339594412827864e-05</internalNodes>
          <leafValues>
            8.3888493478298187e-02 -2.0641808211803436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -1.1955544352531433e-02</internalNodes>
          <leafValues>
            -4.2596802115440369e-01 3.8248870521783829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 1.8577217124402523e-03</internalNodes>
          <leafValues>
            -6.3581354916095734e-02 2.2200842201709747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -4.2246079829055816e-05</internalNodes>
          <leafValues>
            8.4274739027023315e-02 -1.7782163619995117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -1.0026445379480720e-03</internalNodes>
          <leafValues>
            -2.5627309083938599e-01 5.0002772361040115e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 3.6059808917343616e-03</internalNodes>
          <leafValues>
            -4.3874554336071014e-02 2.7664393186569214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -4.6928068622946739e-03</internalNodes>
          <leafValues>
            1.9868959486484528e-01 -7.4193224310874939e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 -7.0221656933426857e-03</internalNodes>
          <leafValues>
            -4.6686300635337830e-01 4.0529143065214157e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 3.6099525168538094e-03</internalNodes>
          <leafValues>
            -8.3604924380779266e-02 1.8478679656982422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -7.0399567484855652e-03</internalNodes>
          <leafValues>
            2.1537247300148010e-01 -5.2978582680225372e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 4.1048252023756504e-03</internalNodes>
          <leafValues>
            -7.6950207352638245e-02 2.4060726165771484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 -1.2906820513308048e-02</internalNodes>
          <leafValues>
            -5.3312826156616211e-01 4.0161795914173126e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 1.6051407437771559e-03</internalNodes>
          <leafValues>
            4.0302582085132599e-02 -2.7530500292778015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 1.6618429071968421e-05</internalNodes>
          <leafValues>
            -1.4020082354545593e-01 8.4244810044765472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 4.9995211884379387e-03</internalNodes>
          <leafValues>
            4.0909219533205032e-02 -3.1464773416519165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -2.9422915540635586e-03</internalNodes>
          <leafValues>
            1.3283444941043854e-01 -1.0915376991033554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -1.2810654006898403e-02</internalNodes>
          <leafValues>
            2.2752219438552856e-01 -6.3366919755935669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -3.8201753050088882e-03</internalNodes>
          <leafValues>
            1.6595274209976196e-01 -7.6938271522521973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -7.7224255073815584e-04</internalNodes>
          <leafValues>
            -2.5097686052322388e-01 4.5067455619573593e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.8580789401312359e-05</internalNodes>
          <leafValues>
            -1.6182164847850800e-01 7.8333698213100433e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 -4.2146193981170654e-01</internalNodes>
          <leafValues>
            2.1428379416465759e-01 -6.4728222787380219e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -1.9967823391198181e-05</internalNodes>
          <leafValues>
            9.4845466315746307e-02 -1.4083911478519440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 6.9943275302648544e-03</internalNodes>
          <leafValues>
            4.5463435351848602e-02 -2.6856559514999390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -9.4067621976137161e-03</internalNodes>
          <leafValues>
            -3.6383244395256042e-01 2.5914719328284264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -1.5488784993067384e-03</internalNodes>
          <leafValues>
            9.8841093480587006e-02 -1.0126259177923203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 4.0314416401088238e-03</internalNodes>
          <leafValues>
            -6.0652907937765121e-02 1.8431973457336426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -4.8033863306045532e-02</internalNodes>
          <leafValues>
            1.8765653669834137e-01 -6.1443019658327103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 5.7972723152488470e-04</internalNodes>
          <leafValues>
            4.7697015106678009e-02 -2.1967764198780060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 7.5814072042703629e-03</internalNodes>
          <leafValues>
            -5.7108107954263687e-02 1.7833893001079559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 7.1079668123275042e-04</internalNodes>
          <leafValues>
            7.0497170090675354e-02 -1.5244661271572113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -9.0576214715838432e-03</internalNodes>
          <leafValues>
            -3.0242902040481567e-01 3.5779319703578949e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 1.5568357706069946e-01</internalNodes>
          <leafValues>
            2.1792603656649590e-02 -4.9310183525085449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -5.2143512293696404e-03</internalNodes>
          <leafValues>
            1.8395265936851501e-01 -5.5728115141391754e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -5.8939610607922077e-03</internalNodes>
          <leafValues>
            1.5738122165203094e-01 -6.5700262784957886e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 2.1864019799977541e-03</internalNodes>
          <leafValues>
            -6.2365032732486725e-02 1.5664492547512054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 2.7159482124261558e-04</internalNodes>
          <leafValues>
            6.0473356395959854e-02 -1.6405469179153442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 3.0629016691818833e-04</internalNodes>
          <leafValues>
            5.9036791324615479e-02 -1.7897495627403259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 1.1190578341484070e-02</internalNodes>
          <leafValues>
            -4.6708460897207260e-02 2.3616059124469757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -1.2813480570912361e-03</internalNodes>
          <leafValues>
            1.4126147329807281e-01 -7.3006071150302887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -7.3272855952382088e-03</internalNodes>
          <leafValues>
            -3.1797519326210022e-01 3.1325675547122955e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 1.2736836215481162e-03</internalNodes>
          <leafValues>
            -7.2886772453784943e-02 1.3069474697113037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 7.7668209560215473e-03</internalNodes>
          <leafValues>
            -8.2444950938224792e-02 1.3333930075168610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 1.1351153953000903e-03</internalNodes>
          <leafValues>
            3.9894241839647293e-02 -2.5852337479591370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 -1.7723389901220798e-03</internalNodes>
          <leafValues>
            1.1088650673627853e-01 -9.1504044830799103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -4.7249328345060349e-03</internalNodes>
          <leafValues>
            1.2604744732379913e-01 -8.0777198076248169e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -2.1234522137092426e-05</internalNodes>
          <leafValues>
            7.9144023358821869e-02 -1.3512152433395386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 -1.0112350573763251e-03</internalNodes>
          <leafValues>
            1.4399522542953491e-01 -7.4940823018550873e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -2.5858134031295776e-02</internalNodes>
          <leafValues>
            -5.1578235626220703e-01 1.9645780324935913e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 -1.7453301697969437e-03</internalNodes>
          <leafValues>
            1.6192732751369476e-01 -6.3937887549400330e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -1.5415959933307022e-04</internalNodes>
          <leafValues>
            -1.3213388621807098e-01 7.3425211012363434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 -3.3780115190893412e-03</internalNodes>
          <leafValues>
            1.5018367767333984e-01 -6.5778188407421112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -3.9102818846004084e-05</internalNodes>
          <leafValues>
            9.2076033353805542e-02 -1.3258779048919678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 3.2746931537985802e-03</internalNodes>
          <leafValues>
            -5.9597283601760864e-02 1.6443666815757751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 1.5266533009707928e-03</internalNodes>
          <leafValues>
            6.2688909471035004e-02 -1.6665917634963989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 2.8493993449956179e-03</internalNodes>
          <leafValues>
            3.2998178154230118e-02 -2.6962807774543762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 4.5423191040754318e-03</internalNodes>
          <leafValues>
            -5.1949478685855865e-02 1.8651233613491058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -1.0471665300428867e-03</internalNodes>
          <leafValues>
            1.1067240685224533e-01 -8.1328883767127991e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 7.6021932065486908e-02</internalNodes>
          <leafValues>
            1.0642806068062782e-02 -7.5972539186477661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 -1.4751695562154055e-03</internalNodes>
          <leafValues>
            -1.7960026860237122e-01 4.5293197035789490e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 -2.9559307731688023e-03</internalNodes>
          <leafValues>
            -1.9576890766620636e-01 4.2923096567392349e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 1.5780730172991753e-03</internalNodes>
          <leafValues>
            -5.7469353079795837e-02 1.4638273417949677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 4.6056313440203667e-03</internalNodes>
          <leafValues>
            2.6038261130452156e-02 -3.6301159858703613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 1.0425634682178497e-03</internalNodes>
          <leafValues>
            -7.1949198842048645e-02 1.4899060130119324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 2.0218198187649250e-03</internalNodes>
          <leafValues>
            4.2445797473192215e-02 -2.0503443479537964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 4.1368035599589348e-03</internalNodes>
          <leafValues>
            -5.6135963648557663e-02 1.8075926601886749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -2.0126861054450274e-03</internalNodes>
          <leafValues>
            1.4382317662239075e-01 -6.5123341977596283e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -3.4224886447191238e-02</internalNodes>
          <leafValues>
            -1.4801573753356934e-01 6.1828073114156723e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -3.1466368585824966e-02</internalNodes>
          <leafValues>
            -4.8917305469512939e-01 1.6471661627292633e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -4.5108697377145290e-03</internalNodes>
          <leafValues>
            1.3131776452064514e-01 -6.4057283103466034e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 -4.0409527719020844e-02</internalNodes>
          <leafValues>
            -4.8609960079193115e-01 2.2400828078389168e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 8.9345138985663652e-04</internalNodes>
          <leafValues>
            3.2881628721952438e-02 -2.6750582456588745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -8.8137583807110786e-03</internalNodes>
          <leafValues>
            -3.0892500281333923e-01 2.7464069426059723e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -2.7834895998239517e-02</internalNodes>
          <leafValues>
            -5.3465008735656738e-01 1.4452509582042694e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -7.0760026574134827e-02</internalNodes>
          <leafValues>
            -4.9042344093322754e-01 1.5475846827030182e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 2.9548141174018383e-03</internalNodes>
          <leafValues>
            -7.0673331618309021e-02 1.2811525166034698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 -5.1827090792357922e-03</internalNodes>
          <leafValues>
            1.5354605019092560e-01 -7.1238882839679718e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 -1.3284181058406830e-01</internalNodes>
          <leafValues>
            -4.6520769596099854e-01 2.1070746704936028e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 -1.0125112719833851e-02</internalNodes>
          <leafValues>
            1.7197774350643158e-01 -4.4341526925563812e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 2.0534470677375793e-03</internalNodes>
          <leafValues>
            -6.8327628076076508e-02 1.3760559260845184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -1.7107000574469566e-02</internalNodes>
          <leafValues>
            -2.2747695446014404e-01 3.6259092390537262e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -2.1779020316898823e-03</internalNodes>
          <leafValues>
            1.0413925349712372e-01 -7.4978962540626526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -2.3327218368649483e-02</internalNodes>
          <leafValues>
            -4.9531188607215881e-01 2.0105423405766487e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 1.8046989571303129e-03</internalNodes>
          <leafValues>
            3.4173436462879181e-02 -2.2598923742771149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 -9.4856627285480499e-02</internalNodes>
          <leafValues>
            -4.0687543153762817e-01 2.0570892840623856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 5.6683871662244201e-04</internalNodes>
          <leafValues>
            -7.7001132071018219e-02 1.0915721952915192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -1.8917687702924013e-04</internalNodes>
          <leafValues>
            -1.1820477247238159e-01 6.8294659256935120e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -3.4355837851762772e-03</internalNodes>
          <leafValues>
            1.4113610982894897e-01 -6.0601640492677689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 -4.0972311981022358e-03</internalNodes>
          <leafValues>
            1.9576208293437958e-01 -4.6773612499237061e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 2.9188808053731918e-02</internalNodes>
          <leafValues>
            1.9430350512266159e-02 -3.7358599901199341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 3.4275222569704056e-03</internalNodes>
          <leafValues>
            -6.8713799118995667e-02 1.6894245147705078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 1.2876356486231089e-03</internalNodes>
          <leafValues>
            6.6797100007534027e-02 -1.5042547881603241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -3.1941425986588001e-03</internalNodes>
          <leafValues>
            1.1484819650650024e-01 -6.8144954741001129e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 1.9046817906200886e-03</internalNodes>
          <leafValues>
            -6.5733499825000763e-02 1.8616122007369995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -3.5919530782848597e-03</internalNodes>
          <leafValues>
            -2.3714603483676910e-01 3.8292389363050461e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 6.3700415194034576e-03</internalNodes>
          <leafValues>
            2.6823705062270164e-02 -2.9863682389259338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 1.5675645321607590e-02</internalNodes>
          <leafValues>
            6.6747409291565418e-03 -9.6394050121307373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 5.2169207483530045e-03</internalNodes>
          <leafValues>
            3.5412959754467010e-02 -1.9470083713531494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 3.0214185826480389e-03</internalNodes>
          <leafValues>
            3.3996652811765671e-02 -2.2651107609272003e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2470117406919599e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 771 -4.9395058304071426e-03</internalNodes>
          <leafValues>
            2.6080247759819031e-01 -1.2500000000000000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 2.5457446463406086e-03</internalNodes>
          <leafValues>
            -1.3617320358753204e-01 1.6127754747867584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -1.4234684407711029e-02</internalNodes>
          <leafValues>
            3.0713811516761780e-01 -6.0172278434038162e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 3.7015907582826912e-04</internalNodes>
          <leafValues>
            -2.3487980663776398e-01 5.7146426290273666e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -8.3019249141216278e-03</internalNodes>
          <leafValues>
            1.8126159906387329e-01 -7.6564200222492218e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 7.2861784137785435e-03</internalNodes>
          <leafValues>
            -3.3793643116950989e-02 2.8075739741325378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 1.8916022963821888e-03</internalNodes>
          <leafValues>
            -1.2098517268896103e-01 1.1575845628976822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 1.6399206360802054e-03</internalNodes>
          <leafValues>
            2.8837120160460472e-02 -2.6384100317955017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 4.1328044608235359e-03</internalNodes>
          <leafValues>
            -4.7320842742919922e-02 2.1688178181648254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 2.2850422188639641e-02</internalNodes>
          <leafValues>
            2.3943239822983742e-02 -3.2111847400665283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.5644810628145933e-03</internalNodes>
          <leafValues>
            -2.4818268418312073e-01 5.8640129864215851e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -4.9045935156755149e-05</internalNodes>
          <leafValues>
            8.1645593047142029e-02 -1.5011742711067200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 -1.2180319428443909e-01</internalNodes>
          <leafValues>
            -3.0939599871635437e-01 4.0109328925609589e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -7.6330581214278936e-04</internalNodes>
          <leafValues>
            1.2720443308353424e-01 -9.7197368741035461e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 7.2233974933624268e-03</internalNodes>
          <leafValues>
            -6.6580824553966522e-02 1.9664917886257172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -2.1939282305538654e-03</internalNodes>
          <leafValues>
            1.7355796694755554e-01 -6.5260991454124451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 1.2810686603188515e-03</internalNodes>
          <leafValues>
            3.1026490032672882e-02 -3.2288208603858948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 6.3619958236813545e-03</internalNodes>
          <leafValues>
            -5.9282638132572174e-02 1.8803563714027405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 -3.3096619881689548e-03</internalNodes>
          <leafValues>
            -2.5453802943229675e-01 3.7752773612737656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -4.1442597284913063e-03</internalNodes>
          <leafValues>
            1.1852321773767471e-01 -9.3226395547389984e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -2.1680802106857300e-02</internalNodes>
          <leafValues>
            -3.1177031993865967e-01 3.5489641129970551e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 2.8975417371839285e-03</internalNodes>
          <leafValues>
            4.7002807259559631e-02 -2.4555701017379761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 -5.7341693900525570e-03</internalNodes>
          <leafValues>
            -3.0424547195434570e-01 3.2919321209192276e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 1.2389440089464188e-03</internalNodes>
          <leafValues>
            -7.5631193816661835e-02 1.4421299099922180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 5.7045355788432062e-05</internalNodes>
          <leafValues>
            -1.1468328535556793e-01 1.0278101265430450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -8.7716514244675636e-03</internalNodes>
          <leafValues>
            1.4131347835063934e-01 -7.7850483357906342e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 -1.4321645721793175e-03</internalNodes>
          <leafValues>
            1.1501079797744751e-01 -8.8330090045928955e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -5.5990526452660561e-03</internalNodes>
          <leafValues>
            1.4050523936748505e-01 -6.6768474876880646e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -1.5571900803479366e-05</internalNodes>
          <leafValues>
            7.1122303605079651e-02 -1.4358907938003540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.2184793595224619e-03</internalNodes>
          <leafValues>
            3.3494468778371811e-02 -2.7433204650878906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 4.1639506816864014e-02</internalNodes>
          <leafValues>
            3.2448880374431610e-02 -2.8887218236923218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 3.4074531868100166e-03</internalNodes>
          <leafValues>
            -7.8065231442451477e-02 1.3611356914043427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 -2.1134000271558762e-03</internalNodes>
          <leafValues>
            1.4225983619689941e-01 -7.7260255813598633e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 3.7845065817236900e-03</internalNodes>
          <leafValues>
            4.5358233153820038e-02 -2.3487441241741180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -5.3181401453912258e-03</internalNodes>
          <leafValues>
            1.5581819415092468e-01 -6.4027212560176849e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -9.0093657374382019e-02</internalNodes>
          <leafValues>
            1.8166263401508331e-01 -5.4315678775310516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 -1.8225407984573394e-05</internalNodes>
          <leafValues>
            7.1375437080860138e-02 -1.3913373649120331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 1.4038978843018413e-03</internalNodes>
          <leafValues>
            -6.0015831142663956e-02 1.6466805338859558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 2.1479497849941254e-01</internalNodes>
          <leafValues>
            -3.3103447407484055e-02 2.7526545524597168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -6.9652344100177288e-03</internalNodes>
          <leafValues>
            1.1417628079652786e-01 -8.3357110619544983e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 1.0714764357544482e-04</internalNodes>
          <leafValues>
            6.9061338901519775e-02 -1.5470300614833832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 6.4208405092358589e-04</internalNodes>
          <leafValues>
            -1.1389642953872681e-01 8.3268508315086365e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 -3.8265772163867950e-03</internalNodes>
          <leafValues>
            -2.0935288071632385e-01 4.5383617281913757e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 5.4275663569569588e-03</internalNodes>
          <leafValues>
            -4.8619348555803299e-02 1.9343963265419006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 -3.1140027567744255e-03</internalNodes>
          <leafValues>
            2.7114906907081604e-01 -4.1842192411422729e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 -1.4845537021756172e-02</internalNodes>
          <leafValues>
            -5.0347626209259033e-01 1.9293861463665962e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -1.7228682991117239e-03</internalNodes>
          <leafValues>
            1.4520049095153809e-01 -6.2873750925064087e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 8.9429551735520363e-04</internalNodes>
          <leafValues>
            3.9446417242288589e-02 -2.3526225984096527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 3.9857871830463409e-02</internalNodes>
          <leafValues>
            -2.2762019187211990e-02 3.8432490825653076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 3.1146262772381306e-03</internalNodes>
          <leafValues>
            3.1306274235248566e-02 -2.7360829710960388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 -1.7624171450734138e-03</internalNodes>
          <leafValues>
            8.6415424942970276e-02 -1.0117631405591965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -1.0862622410058975e-02</internalNodes>
          <leafValues>
            -4.1337808966636658e-01 2.3538781329989433e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 8.2282209768891335e-03</internalNodes>
          <leafValues>
            -5.3031932562589645e-02 1.6688330471515656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -7.5533399358391762e-03</internalNodes>
          <leafValues>
            -2.9116448760032654e-01 3.0732346698641777e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 -2.5267894379794598e-03</internalNodes>
          <leafValues>
            1.6085672378540039e-01 -5.5263124406337738e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 1.0107832495123148e-03</internalNodes>
          <leafValues>
            -8.5102260112762451e-02 9.2379607260227203e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -1.8415581434965134e-02</internalNodes>
          <leafValues>
            -4.4574171304702759e-01 1.7843909561634064e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 -4.8487130552530289e-02</internalNodes>
          <leafValues>
            -8.4937483072280884e-01 9.0116467326879501e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -1.7037684097886086e-02</internalNodes>
          <leafValues>
            1.3699001073837280e-01 -5.8336280286312103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 2.9994675423949957e-04</internalNodes>
          <leafValues>
            -9.0686671435832977e-02 1.0070031881332397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 1.0430833790451288e-03</internalNodes>
          <leafValues>
            3.5826977342367172e-02 -2.2861485183238983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 -3.9749657735228539e-03</internalNodes>
          <leafValues>
            2.0568040013313293e-01 -3.9383307099342346e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.4474773779511452e-03</internalNodes>
          <leafValues>
            -2.1019394695758820e-01 4.1616305708885193e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 4.6255126595497131e-02</internalNodes>
          <leafValues>
            -1.6675904393196106e-02 4.8433685302734375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 3.3206529915332794e-02</internalNodes>
          <leafValues>
            1.9846845418214798e-02 -4.2349404096603394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 1.8639268819242716e-03</internalNodes>
          <leafValues>
            -4.0511019527912140e-02 2.1543133258819580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 -6.5722323954105377e-02</internalNodes>
          <leafValues>
            -4.8540139198303223e-01 1.8274597823619843e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 -7.6072737574577332e-03</internalNodes>
          <leafValues>
            1.6278935968875885e-01 -5.0104204565286636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 2.2718934342265129e-03</internalNodes>
          <leafValues>
            -5.9236578643321991e-02 1.4265908300876617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -1.4566995669156313e-03</internalNodes>
          <leafValues>
            1.3104961812496185e-01 -5.9211991727352142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 1.9381105899810791e-02</internalNodes>
          <leafValues>
            2.3425064980983734e-02 -3.7604400515556335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 -7.9358369112014771e-04</internalNodes>
          <leafValues>
            -1.9856147468090057e-01 3.6315150558948517e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 -9.4927260652184486e-03</internalNodes>
          <leafValues>
            1.2121215462684631e-01 -6.2377031892538071e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 2.5739595293998718e-03</internalNodes>
          <leafValues>
            -6.0069575905799866e-02 1.3464684784412384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 -5.0648018717765808e-02</internalNodes>
          <leafValues>
            -9.4061255455017090e-01 9.2359576374292374e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -1.8580789401312359e-05</internalNodes>
          <leafValues>
            7.3059372603893280e-02 -9.4870835542678833e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 -3.5655745305120945e-03</internalNodes>
          <leafValues>
            1.2362294644117355e-01 -6.0903232544660568e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 2.5406465865671635e-03</internalNodes>
          <leafValues>
            3.1254012137651443e-02 -2.5695544481277466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 -6.0165584087371826e-01</internalNodes>
          <leafValues>
            8.1723523139953613e-01 -1.0245805606245995e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 -5.8409124612808228e-03</internalNodes>
          <leafValues>
            8.6538225412368774e-02 -9.0252161026000977e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -4.6432575583457947e-01</internalNodes>
          <leafValues>
            2.7206027507781982e-01 -3.2034706324338913e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 1.6267960891127586e-03</internalNodes>
          <leafValues>
            -5.7672940194606781e-02 1.3950666785240173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 -1.9221319234929979e-05</internalNodes>
          <leafValues>
            1.0494206100702286e-01 -9.7213506698608398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 -2.6893468573689461e-02</internalNodes>
          <leafValues>
            -6.6596919298171997e-01 1.1105611920356750e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 2.5485837832093239e-03</internalNodes>
          <leafValues>
            -5.2074629813432693e-02 1.5444827079772949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 -3.2163646072149277e-02</internalNodes>
          <leafValues>
            -3.9726620912551880e-01 2.2193877026438713e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 2.5555281899869442e-03</internalNodes>
          <leafValues>
            3.1829223036766052e-02 -2.1981289982795715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 -5.7102693244814873e-03</internalNodes>
          <leafValues>
            1.2628909945487976e-01 -5.9927567839622498e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 -7.4174255132675171e-05</internalNodes>
          <leafValues>
            7.5155444443225861e-02 -1.3141284883022308e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -5.3398553282022476e-02</internalNodes>
          <leafValues>
            3.7712603807449341e-01 -2.0730691030621529e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 -1.4641282614320517e-03</internalNodes>
          <leafValues>
            1.0152147710323334e-01 -7.0416279137134552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 -5.8558834716677666e-03</internalNodes>
          <leafValues>
            -3.1409853696823120e-01 2.5053968653082848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 7.0058535784482956e-03</internalNodes>
          <leafValues>
            -4.2393926531076431e-02 1.7918331921100616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 -1.1505888402462006e-01</internalNodes>
          <leafValues>
            -3.1839045882225037e-01 2.3454457521438599e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 3.6539230495691299e-03</internalNodes>
          <leafValues>
            -5.0709351897239685e-02 1.4386066794395447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 -2.1485267207026482e-03</internalNodes>
          <leafValues>
            8.8712856173515320e-02 -8.5840262472629547e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -5.4336902685463428e-03</internalNodes>
          <leafValues>
            2.5350403785705566e-01 -3.2239604741334915e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 -3.5172640345990658e-03</internalNodes>
          <leafValues>
            -1.4272415637969971e-01 5.5036265403032303e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 -6.5908012911677361e-03</internalNodes>
          <leafValues>
            1.2201002985239029e-01 -6.0980882495641708e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 -4.6395808458328247e-03</internalNodes>
          <leafValues>
            -7.2347182035446167e-01 9.8228147253394127e-03</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          0 1 4 18 -1.</_>
        <_>
          2 1 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 10 12 -1.</_>
        <_>
          9 8 5 6 2.</_>
        <_>
          14 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 4 7 -1.</_>
        <_>
          3 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 17 -1.</_>
        <_>
          18 1 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 12 -1.</_>
        <_>
          17 4 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 7 8 -1.</_>
        <_>
          0 16 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 6 -1.</_>
        <_>
          8 2 2 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 10 6 -1.</_>
        <_>
          2 3 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 6 8 -1.</_>
        <_>
          13 14 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 9 6 -1.</_>
        <_>
          9 3 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 15 -1.</_>
        <_>
          2 1 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 14 -1.</_>
        <_>
          3 2 6 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 12 7 -1.</_>
        <_>
          10 10 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 14 6 -1.</_>
        <_>
          5 17 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 6 12 -1.</_>
        <_>
          2 8 3 6 2.</_>
        <_>
          5 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 8 13 -1.</_>
        <_>
          14 3 4 13 2.</_></rects>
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
          0 1 16 19 -1.</_>
        <_>
          4 1 8 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 20 9 -1.</_>
        <_>
          0 14 20 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 5 -1.</_>
        <_>
          6 1 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 7 -1.</_>
        <_>
          18 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 19 -1.</_>
        <_>
          11 1 6 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 16 14 -1.</_>
        <_>
          2 7 16 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 6 4 -1.</_>
        <_>
          4 13 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 3 1 -1.</_>
        <_>
          3 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          6 0 3 6 -1.</_>
        <_>
          7 1 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 1 3 -1.</_>
        <_>
          5 12 1 1 3.</_></rects>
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
          5 10 1 3 -1.</_>
        <_>
          5 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 15 4 -1.</_>
        <_>
          0 2 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 14 4 -1.</_>
        <_>
          3 2 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 12 6 -1.</_>
        <_>
          4 9 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 3 1 -1.</_>
        <_>
          7 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 4 3 -1.</_>
        <_>
          3 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 3 1 -1.</_>
        <_>
          8 19 1 1 3.</_></rects>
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
          10 1 10 6 -1.</_>
        <_>
          10 1 5 3 2.</_>
        <_>
          15 4 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 12 4 -1.</_>
        <_>
          7 11 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 9 11 -1.</_>
        <_>
          3 9 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 4 -1.</_>
        <_>
          16 12 2 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 12 -1.</_>
        <_>
          2 3 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 18 -1.</_>
        <_>
          7 6 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 9 -1.</_>
        <_>
          18 2 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 1 6 -1.</_>
        <_>
          7 13 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 8 4 4 -1.</_>
        <_>
          17 8 2 4 2.</_></rects>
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
          5 12 11 3 -1.</_>
        <_>
          5 13 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 7 2 -1.</_>
        <_>
          6 14 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 3 -1.</_>
        <_>
          5 0 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 14 -1.</_>
        <_>
          2 2 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 15 3 -1.</_>
        <_>
          3 12 15 1 3.</_></rects>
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
          16 6 4 7 -1.</_>
        <_>
          17 6 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 2 11 -1.</_>
        <_>
          19 8 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 6 3 -1.</_>
        <_>
          17 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 13 -1.</_>
        <_>
          2 7 2 13 2.</_></rects>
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
          0 5 18 15 -1.</_>
        <_>
          6 10 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 12 4 -1.</_>
        <_>
          12 7 4 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 16 3 1 -1.</_>
        <_>
          4 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          18 14 1 2 -1.</_>
        <_>
          18 14 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 19 3 1 -1.</_>
        <_>
          12 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 3 -1.</_>
        <_>
          14 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 16 10 -1.</_>
        <_>
          4 0 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 8 6 -1.</_>
        <_>
          5 2 4 6 2.</_></rects>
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
          8 14 12 6 -1.</_>
        <_>
          8 17 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 4 -1.</_>
        <_>
          6 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 20 2 -1.</_>
        <_>
          10 17 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 15 11 -1.</_>
        <_>
          6 6 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 3 -1.</_>
        <_>
          5 9 2 3 2.</_></rects>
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
          16 0 4 4 -1.</_>
        <_>
          15 1 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 7 1 3 -1.</_>
        <_>
          15 8 1 1 3.</_></rects>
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
          8 13 4 4 -1.</_>
        <_>
          8 15 4 2 2.</_></rects>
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
          6 0 4 6 -1.</_>
        <_>
          7 1 2 6 2.</_></rects>
      <tilted>1</tilted></_>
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
          14 10 2 1 -1.</_>
        <_>
          14 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 19 -1.</_>
        <_>
          17 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 11 10 -1.</_>
        <_>
          6 5 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 18 -1.</_>
        <_>
          1 2 1 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 14 4 -1.</_>
        <_>
          3 13 14 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 19 18 1 -1.</_>
        <_>
          9 19 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 6 3 -1.</_>
        <_>
          2 11 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 8 6 -1.</_>
        <_>
          1 13 4 3 2.</_>
        <_>
          5 16 4 3 2.</_></rects>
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
          5 11 1 2 -1.</_>
        <_>
          5 11 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          11 16 1 2 -1.</_>
        <_>
          11 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 3 -1.</_>
        <_>
          4 13 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 8 7 3 -1.</_>
        <_>
          13 9 7 1 3.</_></rects>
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
          17 13 3 4 -1.</_>
        <_>
          18 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 13 2 1 -1.</_>
        <_>
          16 13 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 2 -1.</_>
        <_>
          15 0 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 6 3 3 -1.</_>
        <_>
          2 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 5 -1.</_>
        <_>
          8 1 1 5 3.</_></rects>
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
          4 0 3 4 -1.</_>
        <_>
          5 1 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 8 -1.</_>
        <_>
          0 1 2 4 2.</_>
        <_>
          2 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 5 2 -1.</_>
        <_>
          2 0 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 12 -1.</_>
        <_>
          16 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 14 2 3 -1.</_>
        <_>
          17 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 15 1 3 -1.</_>
        <_>
          18 16 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 4 -1.</_>
        <_>
          17 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 2 2 -1.</_>
        <_>
          17 10 1 2 2.</_></rects>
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
          16 0 4 3 -1.</_>
        <_>
          15 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 2 -1.</_>
        <_>
          16 1 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 6 16 3 -1.</_>
        <_>
          0 7 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 2 3 -1.</_>
        <_>
          4 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 6 1 12 -1.</_>
        <_>
          11 9 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 11 2 4 -1.</_>
        <_>
          2 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 11 16 -1.</_>
        <_>
          5 10 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 17 4 -1.</_>
        <_>
          0 10 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 9 2 -1.</_>
        <_>
          5 6 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 10 18 3 -1.</_>
        <_>
          1 11 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 1 -1.</_>
        <_>
          14 12 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 12 19 3 -1.</_>
        <_>
          1 13 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 4 -1.</_>
        <_>
          4 12 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 11 18 3 -1.</_>
        <_>
          1 12 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 4 2 -1.</_>
        <_>
          14 7 2 2 2.</_></rects>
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
          17 0 1 4 -1.</_>
        <_>
          17 0 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 20 -1.</_>
        <_>
          4 5 16 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 1 -1.</_>
        <_>
          14 11 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 12 4 1 -1.</_>
        <_>
          16 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 14 3 -1.</_>
        <_>
          5 8 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 4 1 -1.</_>
        <_>
          2 2 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 0 2 4 -1.</_>
        <_>
          12 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 17 3 -1.</_>
        <_>
          3 8 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 4 2 -1.</_>
        <_>
          16 14 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 14 3 2 -1.</_>
        <_>
          17 14 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 4 1 -1.</_>
        <_>
          6 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 15 2 -1.</_>
        <_>
          10 8 5 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 15 6 2 -1.</_>
        <_>
          7 16 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 19 -1.</_>
        <_>
          1 0 2 19 2.</_></rects>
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
          5 13 2 5 -1.</_>
        <_>
          5 13 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 11 18 7 -1.</_>
        <_>
          6 11 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 4 1 -1.</_>
        <_>
          3 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 12 -1.</_>
        <_>
          7 4 6 4 9.</_></rects>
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
          16 9 4 4 -1.</_>
        <_>
          17 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 14 -1.</_>
        <_>
          0 12 20 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 5 6 -1.</_>
        <_>
          7 16 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 9 3 -1.</_>
        <_>
          0 6 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 16 3 -1.</_>
        <_>
          0 11 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 8 4 -1.</_>
        <_>
          2 1 4 2 2.</_>
        <_>
          6 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          13 0 6 10 -1.</_>
        <_>
          13 0 6 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 9 8 11 -1.</_>
        <_>
          4 9 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 6 -1.</_>
        <_>
          7 0 6 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 18 3 -1.</_>
        <_>
          0 6 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 3 4 -1.</_>
        <_>
          8 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 2 12 -1.</_>
        <_>
          9 7 2 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 12 2 1 -1.</_>
        <_>
          5 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 16 -1.</_>
        <_>
          16 8 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 2 2 -1.</_>
        <_>
          18 13 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 15 -1.</_>
        <_>
          16 1 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 9 4 -1.</_>
        <_>
          11 6 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 12 8 -1.</_>
        <_>
          4 14 12 4 2.</_></rects>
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
          16 9 2 2 -1.</_>
        <_>
          16 9 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          8 12 4 2 -1.</_>
        <_>
          8 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 2 4 -1.</_>
        <_>
          4 11 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 16 5 4 -1.</_>
        <_>
          8 18 5 2 2.</_></rects>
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
          12 12 8 8 -1.</_>
        <_>
          16 12 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 3 1 -1.</_>
        <_>
          5 17 1 1 3.</_></rects>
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
          11 12 1 3 -1.</_>
        <_>
          11 13 1 1 3.</_></rects>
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
          0 6 4 7 -1.</_>
        <_>
          1 6 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 3 -1.</_>
        <_>
          2 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 6 4 -1.</_>
        <_>
          12 1 3 2 2.</_>
        <_>
          15 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 6 4 -1.</_>
        <_>
          13 1 3 2 2.</_>
        <_>
          16 3 3 2 2.</_></rects>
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
          12 18 3 2 -1.</_>
        <_>
          13 18 1 2 3.</_></rects>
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
          12 0 5 18 -1.</_>
        <_>
          12 6 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 2 2 -1.</_>
        <_>
          13 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 8 -1.</_>
        <_>
          15 0 2 4 2.</_>
        <_>
          17 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 18 13 -1.</_>
        <_>
          9 4 9 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 4 5 -1.</_>
        <_>
          17 12 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 14 -1.</_>
        <_>
          3 0 3 14 3.</_></rects>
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
          3 16 3 4 -1.</_>
        <_>
          4 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 8 -1.</_>
        <_>
          16 1 2 4 2.</_>
        <_>
          18 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 1 12 -1.</_>
        <_>
          11 10 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 12 2 4 -1.</_>
        <_>
          3 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 7 4 -1.</_>
        <_>
          3 10 7 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 7 5 3 -1.</_>
        <_>
          0 8 5 1 3.</_></rects>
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
          3 12 3 3 -1.</_>
        <_>
          2 13 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 1 2 -1.</_>
        <_>
          15 13 1 1 2.</_></rects>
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
          11 0 9 4 -1.</_>
        <_>
          11 0 9 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 2 2 4 -1.</_>
        <_>
          9 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 5 12 -1.</_>
        <_>
          7 3 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 1 2 -1.</_>
        <_>
          5 7 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 8 4 3 -1.</_>
        <_>
          2 9 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 7 8 -1.</_>
        <_>
          8 10 7 4 2.</_></rects>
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
          11 12 8 6 -1.</_>
        <_>
          11 12 4 3 2.</_>
        <_>
          15 15 4 3 2.</_></rects>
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
          3 12 5 3 -1.</_>
        <_>
          2 13 5 1 3.</_></rects>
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
          2 14 4 2 -1.</_>
        <_>
          3 15 2 2 2.</_></rects>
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
          18 1 2 19 -1.</_>
        <_>
          19 1 1 19 2.</_></rects>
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
          17 12 3 2 -1.</_>
        <_>
          17 12 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 6 9 2 -1.</_>
        <_>
          6 7 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 12 16 -1.</_>
        <_>
          4 8 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 1 2 -1.</_>
        <_>
          8 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 12 11 3 -1.</_>
        <_>
          0 13 11 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          2 0 15 15 -1.</_>
        <_>
          7 5 5 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 8 6 -1.</_>
        <_>
          10 0 4 3 2.</_>
        <_>
          14 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 3 -1.</_>
        <_>
          16 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 7 -1.</_>
        <_>
          17 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 5 2 -1.</_>
        <_>
          6 5 5 1 2.</_></rects>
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
          6 16 10 4 -1.</_>
        <_>
          6 17 10 2 2.</_></rects>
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
          1 1 4 6 -1.</_>
        <_>
          1 1 2 3 2.</_>
        <_>
          3 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 2 -1.</_>
        <_>
          3 0 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 17 9 3 -1.</_>
        <_>
          10 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 2 2 -1.</_>
        <_>
          7 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 3 -1.</_>
        <_>
          18 3 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 3 -1.</_>
        <_>
          17 2 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 7 8 9 -1.</_>
        <_>
          12 10 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 10 7 -1.</_>
        <_>
          10 1 5 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 0 7 4 -1.</_>
        <_>
          1 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 2 6 -1.</_>
        <_>
          5 3 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 12 3 3 -1.</_>
        <_>
          16 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 9 -1.</_>
        <_>
          17 3 2 9 2.</_></rects>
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
          18 0 1 4 -1.</_>
        <_>
          17 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 3 18 15 -1.</_>
        <_>
          7 3 6 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 4 5 -1.</_>
        <_>
          12 7 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 7 2 -1.</_>
        <_>
          11 14 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 13 20 -1.</_>
        <_>
          3 5 13 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 1 -1.</_>
        <_>
          4 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 18 1 -1.</_>
        <_>
          11 19 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 11 -1.</_>
        <_>
          3 7 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 16 3 -1.</_>
        <_>
          2 15 16 1 3.</_></rects>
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
          3 11 17 2 -1.</_>
        <_>
          3 12 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 7 12 -1.</_>
        <_>
          13 1 7 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 2 4 4 -1.</_>
        <_>
          2 2 2 2 2.</_>
        <_>
          4 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 3 2 -1.</_>
        <_>
          2 1 3 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          2 12 6 2 -1.</_>
        <_>
          2 12 3 2 2.</_></rects>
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
          0 16 12 4 -1.</_>
        <_>
          0 16 6 2 2.</_>
        <_>
          6 18 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 16 5 -1.</_>
        <_>
          7 13 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 13 2 5 -1.</_>
        <_>
          18 13 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 6 3 8 -1.</_>
        <_>
          1 6 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 2 2 -1.</_>
        <_>
          8 13 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 14 -1.</_>
        <_>
          18 4 2 14 2.</_></rects>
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
          0 6 3 9 -1.</_>
        <_>
          1 6 1 9 3.</_></rects>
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
          6 11 10 3 -1.</_>
        <_>
          6 12 10 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          2 17 2 1 -1.</_>
        <_>
          2 17 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          17 12 3 4 -1.</_>
        <_>
          18 13 1 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          11 13 3 3 -1.</_>
        <_>
          12 14 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 16 -1.</_>
        <_>
          1 4 18 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 4 2 -1.</_>
        <_>
          16 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 4 -1.</_>
        <_>
          18 2 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 10 5 3 -1.</_>
        <_>
          13 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 3 -1.</_>
        <_>
          4 3 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 17 4 3 -1.</_>
        <_>
          11 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 3 -1.</_>
        <_>
          3 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 4 3 13 -1.</_>
        <_>
          18 4 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 1 2 -1.</_>
        <_>
          6 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 10 16 4 -1.</_>
        <_>
          6 10 8 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 9 5 3 -1.</_>
        <_>
          1 10 5 1 3.</_></rects>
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
          1 3 18 13 -1.</_>
        <_>
          10 3 9 13 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 1 6 2 -1.</_>
        <_>
          11 1 3 2 2.</_></rects>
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
          17 15 2 3 -1.</_>
        <_>
          16 16 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 4 -1.</_>
        <_>
          16 14 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 12 3 8 -1.</_>
        <_>
          4 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 2 4 -1.</_>
        <_>
          15 13 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 13 11 3 -1.</_>
        <_>
          8 14 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 3 -1.</_>
        <_>
          4 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 12 15 5 -1.</_>
        <_>
          10 12 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 4 2 -1.</_>
        <_>
          15 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 4 -1.</_>
        <_>
          5 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 6 -1.</_>
        <_>
          17 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 16 2 -1.</_>
        <_>
          3 14 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 8 4 -1.</_>
        <_>
          7 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 2 -1.</_>
        <_>
          0 4 10 1 2.</_>
        <_>
          10 5 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 5 -1.</_>
        <_>
          6 3 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 12 1 2 -1.</_>
        <_>
          8 13 1 1 2.</_></rects>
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
          0 11 4 3 -1.</_>
        <_>
          1 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 2 -1.</_>
        <_>
          14 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 19 3 -1.</_>
        <_>
          0 10 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 5 6 -1.</_>
        <_>
          8 10 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 20 -1.</_>
        <_>
          18 10 2 10 2.</_></rects>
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
          19 16 1 2 -1.</_>
        <_>
          19 16 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 19 4 1 -1.</_>
        <_>
          6 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 3 -1.</_>
        <_>
          16 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 6 -1.</_>
        <_>
          16 13 2 3 2.</_>
        <_>
          18 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 17 3 -1.</_>
        <_>
          2 7 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 20 -1.</_>
        <_>
          0 0 9 10 2.</_>
        <_>
          9 10 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 15 3 -1.</_>
        <_>
          1 7 15 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 1 12 9 -1.</_>
        <_>
          3 1 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 4 2 -1.</_>
        <_>
          3 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 6 6 -1.</_>
        <_>
          12 6 2 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 16 2 4 -1.</_>
        <_>
          9 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 2 3 -1.</_>
        <_>
          3 13 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 2 12 -1.</_>
        <_>
          1 5 1 12 2.</_></rects>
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
          16 1 4 16 -1.</_>
        <_>
          18 1 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 2 6 -1.</_>
        <_>
          18 7 1 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          11 14 1 2 -1.</_>
        <_>
          11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 7 20 -1.</_>
        <_>
          12 5 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 4 2 -1.</_>
        <_>
          6 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 1 3 -1.</_>
        <_>
          18 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 11 3 -1.</_>
        <_>
          4 18 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 2 2 -1.</_>
        <_>
          2 15 1 2 2.</_></rects>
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
          5 4 2 2 -1.</_>
        <_>
          5 4 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 3 -1.</_>
        <_>
          3 12 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 13 4 6 -1.</_>
        <_>
          1 13 2 3 2.</_>
        <_>
          3 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 2 9 -1.</_>
        <_>
          10 10 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 8 3 -1.</_>
        <_>
          7 1 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 4 -1.</_>
        <_>
          6 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 4 -1.</_>
        <_>
          17 0 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 17 -1.</_>
        <_>
          16 2 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 3 1 -1.</_>
        <_>
          4 19 1 1 3.</_></rects>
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
          8 11 2 2 -1.</_>
        <_>
          8 11 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 17 -1.</_>
        <_>
          6 1 6 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 1 -1.</_>
        <_>
          13 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 2 1 -1.</_>
        <_>
          17 13 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          5 2 6 18 -1.</_>
        <_>
          7 8 2 6 9.</_></rects>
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
          3 0 8 6 -1.</_>
        <_>
          3 2 8 2 3.</_></rects>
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
          17 15 1 4 -1.</_>
        <_>
          16 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 18 6 2 -1.</_>
        <_>
          8 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 4 3 -1.</_>
        <_>
          9 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 7 4 6 -1.</_>
        <_>
          1 7 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 18 -1.</_>
        <_>
          1 1 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 13 4 -1.</_>
        <_>
          3 9 13 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 13 17 3 -1.</_>
        <_>
          0 14 17 1 3.</_></rects>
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
          14 1 6 4 -1.</_>
        <_>
          14 1 3 2 2.</_>
        <_>
          17 3 3 2 2.</_></rects>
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
          15 12 3 3 -1.</_>
        <_>
          15 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 4 -1.</_>
        <_>
          16 0 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 2 -1.</_>
        <_>
          18 0 1 1 2.</_>
        <_>
          19 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 4 11 -1.</_>
        <_>
          9 5 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 13 -1.</_>
        <_>
          11 0 4 13 3.</_></rects>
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
          17 9 2 1 -1.</_>
        <_>
          17 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 5 -1.</_>
        <_>
          2 1 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 3 2 -1.</_>
        <_>
          5 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 3 4 -1.</_>
        <_>
          3 13 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 16 4 4 -1.</_>
        <_>
          0 16 2 2 2.</_>
        <_>
          2 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 7 -1.</_>
        <_>
          8 0 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 10 4 -1.</_>
        <_>
          10 13 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 7 3 -1.</_>
        <_>
          3 11 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 11 2 3 -1.</_>
        <_>
          1 12 2 1 3.</_></rects>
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
          7 0 8 14 -1.</_>
        <_>
          7 7 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 3 4 -1.</_>
        <_>
          11 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 18 10 -1.</_>
        <_>
          10 2 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 10 -1.</_>
        <_>
          18 1 1 10 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 0 3 2 -1.</_>
        <_>
          8 0 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 5 3 -1.</_>
        <_>
          8 6 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 19 3 1 -1.</_>
        <_>
          3 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 2 -1.</_>
        <_>
          16 4 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 4 -1.</_>
        <_>
          9 1 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          16 7 4 10 -1.</_>
        <_>
          17 7 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 1 3 -1.</_>
        <_>
          6 5 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 3 2 4 -1.</_>
        <_>
          3 3 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 2 2 -1.</_>
        <_>
          6 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 12 2 -1.</_>
        <_>
          2 6 12 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 18 -1.</_>
        <_>
          0 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 5 3 -1.</_>
        <_>
          1 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 7 2 -1.</_>
        <_>
          2 11 7 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 3 12 10 -1.</_>
        <_>
          4 8 12 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 8 -1.</_>
        <_>
          14 3 3 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 19 16 1 -1.</_>
        <_>
          7 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 1 3 -1.</_>
        <_>
          16 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 7 4 -1.</_>
        <_>
          6 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 13 4 -1.</_>
        <_>
          5 18 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 2 3 -1.</_>
        <_>
          17 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 13 4 -1.</_>
        <_>
          4 18 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 4 2 -1.</_>
        <_>
          15 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          16 13 3 4 -1.</_>
        <_>
          15 14 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 9 4 3 -1.</_>
        <_>
          6 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 17 -1.</_>
        <_>
          5 2 10 17 2.</_></rects>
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
          3 9 8 4 -1.</_>
        <_>
          5 9 4 4 2.</_></rects>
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
          1 0 18 20 -1.</_>
        <_>
          1 5 18 10 2.</_></rects>
      <tilted>0</tilted></_>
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
          16 11 4 8 -1.</_>
        <_>
          16 11 2 4 2.</_>
        <_>
          18 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 3 -1.</_>
        <_>
          18 14 1 3 3.</_></rects>
      <tilted>1</tilted></_>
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
          15 10 5 3 -1.</_>
        <_>
          15 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 4 -1.</_>
        <_>
          5 13 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 11 4 8 -1.</_>
        <_>
          2 11 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 1 2 -1.</_>
        <_>
          5 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 4 1 -1.</_>
        <_>
          1 15 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 2 18 18 -1.</_>
        <_>
          10 2 9 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 12 -1.</_>
        <_>
          14 1 6 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 15 2 1 -1.</_>
        <_>
          16 15 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 11 1 6 -1.</_>
        <_>
          7 11 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 5 2 2 -1.</_>
        <_>
          6 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          4 16 8 4 -1.</_>
        <_>
          6 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 3 3 -1.</_>
        <_>
          2 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 2 4 -1.</_>
        <_>
          19 8 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 18 4 -1.</_>
        <_>
          0 12 18 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 16 10 2 -1.</_>
        <_>
          0 16 5 1 2.</_>
        <_>
          5 17 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 8 3 -1.</_>
        <_>
          0 16 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 15 3 -1.</_>
        <_>
          5 7 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 3 6 -1.</_>
        <_>
          15 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 6 3 -1.</_>
        <_>
          14 14 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 11 4 -1.</_>
        <_>
          8 1 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 9 4 -1.</_>
        <_>
          7 1 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 2 4 -1.</_>
        <_>
          5 1 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 1 1 3 -1.</_>
        <_>
          6 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 14 2 -1.</_>
        <_>
          9 0 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 2 -1.</_>
        <_>
          2 2 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 11 -1.</_>
        <_>
          2 3 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 2 6 -1.</_>
        <_>
          3 1 1 3 2.</_>
        <_>
          4 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 4 3 -1.</_>
        <_>
          16 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 6 -1.</_>
        <_>
          18 1 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 4 2 -1.</_>
        <_>
          10 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          12 14 4 2 -1.</_>
        <_>
          12 14 4 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          12 2 4 4 -1.</_>
        <_>
          12 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 1 8 -1.</_>
        <_>
          13 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 12 2 -1.</_>
        <_>
          4 15 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 6 3 -1.</_>
        <_>
          2 10 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 15 4 1 -1.</_>
        <_>
          2 16 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 5 -1.</_>
        <_>
          7 13 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 17 3 2 -1.</_>
        <_>
          9 17 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 4 -1.</_>
        <_>
          1 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 12 -1.</_>
        <_>
          1 5 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 2 1 -1.</_>
        <_>
          16 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 16 3 -1.</_>
        <_>
          2 6 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 3 3 -1.</_>
        <_>
          11 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 5 4 -1.</_>
        <_>
          5 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 19 4 -1.</_>
        <_>
          0 17 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 3 2 -1.</_>
        <_>
          7 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 2 -1.</_>
        <_>
          14 11 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 9 -1.</_>
        <_>
          10 0 5 9 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 9 -1.</_>
        <_>
          1 1 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 2 4 -1.</_>
        <_>
          3 2 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 1 -1.</_>
        <_>
          5 1 2 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 4 9 12 -1.</_>
        <_>
          9 8 3 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 3 -1.</_>
        <_>
          9 5 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 6 9 14 -1.</_>
        <_>
          14 6 3 14 3.</_></rects>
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
          11 0 6 1 -1.</_>
        <_>
          13 2 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 10 2 2 -1.</_>
        <_>
          18 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 3 2 -1.</_>
        <_>
          8 17 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 2 -1.</_>
        <_>
          10 0 10 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 3 -1.</_>
        <_>
          16 7 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 12 5 -1.</_>
        <_>
          4 15 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 20 1 -1.</_>
        <_>
          10 18 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 1 2 -1.</_>
        <_>
          8 17 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 12 2 3 -1.</_>
        <_>
          5 12 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 9 8 6 -1.</_>
        <_>
          4 11 8 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 16 18 4 -1.</_>
        <_>
          0 18 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 2 16 -1.</_>
        <_>
          2 2 1 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 6 -1.</_>
        <_>
          17 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 2 2 -1.</_>
        <_>
          13 10 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 12 6 2 -1.</_>
        <_>
          4 14 2 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          16 8 4 3 -1.</_>
        <_>
          17 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 8 -1.</_>
        <_>
          1 5 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 3 1 -1.</_>
        <_>
          4 14 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 2 -1.</_>
        <_>
          6 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 8 -1.</_>
        <_>
          1 7 2 8 2.</_></rects>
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
          18 12 2 6 -1.</_>
        <_>
          18 12 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 2 -1.</_>
        <_>
          17 13 3 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 1 15 18 -1.</_>
        <_>
          5 7 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 1 2 -1.</_>
        <_>
          13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 8 -1.</_>
        <_>
          17 12 2 8 2.</_></rects>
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
          3 0 12 3 -1.</_>
        <_>
          3 1 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 4 3 -1.</_>
        <_>
          16 14 2 3 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 8 20 4 -1.</_>
        <_>
          10 8 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 3 3 -1.</_>
        <_>
          3 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 4 6 -1.</_>
        <_>
          14 14 2 3 2.</_>
        <_>
          16 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 12 15 -1.</_>
        <_>
          9 9 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 3 2 -1.</_>
        <_>
          8 11 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 4 -1.</_>
        <_>
          0 14 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 4 -1.</_>
        <_>
          9 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 1 8 -1.</_>
        <_>
          11 10 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 12 5 2 -1.</_>
        <_>
          4 12 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 1 6 -1.</_>
        <_>
          6 12 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 13 2 1 -1.</_>
        <_>
          14 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 2 1 -1.</_>
        <_>
          4 17 1 1 2.</_></rects>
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
          18 0 2 1 -1.</_>
        <_>
          18 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 2 -1.</_>
        <_>
          1 0 1 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 14 6 4 -1.</_>
        <_>
          7 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 8 -1.</_>
        <_>
          16 0 2 4 2.</_>
        <_>
          18 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 6 1 -1.</_>
        <_>
          7 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 6 -1.</_>
        <_>
          7 2 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 8 4 3 -1.</_>
        <_>
          1 9 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 6 4 -1.</_>
        <_>
          2 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 8 2 -1.</_>
        <_>
          8 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 3 4 -1.</_>
        <_>
          4 2 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 6 -1.</_>
        <_>
          0 0 2 3 2.</_>
        <_>
          2 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 4 1 -1.</_>
        <_>
          15 2 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 9 -1.</_>
        <_>
          14 1 2 9 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 19 -1.</_>
        <_>
          18 0 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 7 4 -1.</_>
        <_>
          5 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 2 3 -1.</_>
        <_>
          2 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 3 3 -1.</_>
        <_>
          2 15 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 17 3 3 -1.</_>
        <_>
          6 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 9 14 -1.</_>
        <_>
          6 10 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 2 3 -1.</_>
        <_>
          15 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 3 3 3 -1.</_>
        <_>
          16 4 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 6 2 3 -1.</_>
        <_>
          16 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 2 2 -1.</_>
        <_>
          17 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 2 3 2 -1.</_>
        <_>
          7 2 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 18 4 -1.</_>
        <_>
          0 13 9 2 2.</_>
        <_>
          9 15 9 2 2.</_></rects>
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
          0 11 6 7 -1.</_>
        <_>
          2 11 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 2 -1.</_>
        <_>
          6 10 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 13 2 2 -1.</_>
        <_>
          12 13 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 13 2 4 -1.</_>
        <_>
          12 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 6 -1.</_>
        <_>
          1 3 4 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 15 9 5 -1.</_>
        <_>
          10 15 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 9 3 -1.</_>
        <_>
          8 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 8 5 -1.</_>
        <_>
          11 15 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 3 8 -1.</_>
        <_>
          7 13 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 2 -1.</_>
        <_>
          17 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 3 3 -1.</_>
        <_>
          16 8 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 2 12 -1.</_>
        <_>
          4 7 1 6 2.</_>
        <_>
          5 13 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 10 4 -1.</_>
        <_>
          3 8 5 2 2.</_>
        <_>
          8 10 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 14 4 -1.</_>
        <_>
          3 8 7 2 2.</_>
        <_>
          10 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 3 3 -1.</_>
        <_>
          14 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 12 -1.</_>
        <_>
          1 0 8 6 2.</_>
        <_>
          9 6 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 5 6 -1.</_>
        <_>
          14 1 5 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 3 8 4 -1.</_>
        <_>
          12 3 4 2 2.</_>
        <_>
          16 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 2 -1.</_>
        <_>
          10 0 5 1 2.</_>
        <_>
          15 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 6 10 -1.</_>
        <_>
          12 4 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 1 -1.</_>
        <_>
          16 0 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 3 -1.</_>
        <_>
          18 0 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 2 -1.</_>
        <_>
          18 11 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 9 6 11 -1.</_>
        <_>
          16 9 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 17 6 3 -1.</_>
        <_>
          15 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 9 2 -1.</_>
        <_>
          7 14 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 4 4 -1.</_>
        <_>
          11 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 2 2 -1.</_>
        <_>
          10 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 3 5 -1.</_>
        <_>
          18 6 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 7 4 -1.</_>
        <_>
          9 18 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 8 -1.</_>
        <_>
          19 3 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 18 18 -1.</_>
        <_>
          8 8 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 3 -1.</_>
        <_>
          3 14 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 15 6 4 -1.</_>
        <_>
          0 15 3 2 2.</_>
        <_>
          3 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 7 -1.</_>
        <_>
          2 1 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 2 3 -1.</_>
        <_>
          5 15 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 1 2 4 -1.</_>
        <_>
          6 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 4 -1.</_>
        <_>
          3 3 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 6 -1.</_>
        <_>
          4 2 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 3 -1.</_>
        <_>
          4 14 1 3 2.</_></rects>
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
          5 1 3 5 -1.</_>
        <_>
          6 2 1 5 3.</_></rects>
      <tilted>1</tilted></_>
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
          16 0 3 3 -1.</_>
        <_>
          15 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 12 5 2 -1.</_>
        <_>
          14 12 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 1 3 -1.</_>
        <_>
          15 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          15 14 1 2 -1.</_>
        <_>
          15 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 2 6 -1.</_>
        <_>
          3 3 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 1 2 -1.</_>
        <_>
          5 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 3 -1.</_>
        <_>
          15 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 7 -1.</_>
        <_>
          2 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 3 1 -1.</_>
        <_>
          2 7 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 8 16 7 -1.</_>
        <_>
          11 8 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 6 -1.</_>
        <_>
          10 7 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 3 4 -1.</_>
        <_>
          8 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 8 4 -1.</_>
        <_>
          4 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 4 -1.</_>
        <_>
          1 2 2 2 2.</_>
        <_>
          3 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 2 1 -1.</_>
        <_>
          6 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 18 -1.</_>
        <_>
          9 6 5 6 9.</_></rects>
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
          16 0 4 12 -1.</_>
        <_>
          17 0 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 8 3 -1.</_>
        <_>
          15 10 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 3 4 -1.</_>
        <_>
          10 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 2 4 -1.</_>
        <_>
          3 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 18 4 -1.</_>
        <_>
          1 4 18 2 2.</_></rects>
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
          3 14 14 2 -1.</_>
        <_>
          3 15 14 1 2.</_></rects>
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
          5 17 2 1 -1.</_>
        <_>
          5 17 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 2 16 6 -1.</_>
        <_>
          0 2 8 3 2.</_>
        <_>
          8 5 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 1 3 -1.</_>
        <_>
          16 14 1 1 3.</_></rects>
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
          13 13 4 1 -1.</_>
        <_>
          15 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 10 6 -1.</_>
        <_>
          5 11 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 16 3 -1.</_>
        <_>
          4 11 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 8 3 -1.</_>
        <_>
          11 14 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 6 3 -1.</_>
        <_>
          13 14 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 3 -1.</_>
        <_>
          14 2 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 4 -1.</_>
        <_>
          14 0 2 2 2.</_>
        <_>
          16 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 4 -1.</_>
        <_>
          12 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 6 -1.</_>
        <_>
          15 0 2 3 2.</_>
        <_>
          17 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 6 4 -1.</_>
        <_>
          0 16 3 2 2.</_>
        <_>
          3 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 7 3 -1.</_>
        <_>
          0 8 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 5 6 -1.</_>
        <_>
          9 8 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 3 -1.</_>
        <_>
          18 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 3 -1.</_>
        <_>
          18 2 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 2 -1.</_>
        <_>
          16 2 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 12 -1.</_>
        <_>
          18 6 2 4 3.</_></rects>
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
          1 19 3 1 -1.</_>
        <_>
          2 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 3 1 -1.</_>
        <_>
          2 6 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 2 -1.</_>
        <_>
          3 0 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 2 2 -1.</_>
        <_>
          2 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 12 -1.</_>
        <_>
          1 3 18 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 2 2 -1.</_>
        <_>
          11 2 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 9 9 -1.</_>
        <_>
          7 0 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 4 3 -1.</_>
        <_>
          15 11 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 12 3 -1.</_>
        <_>
          6 16 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 4 4 -1.</_>
        <_>
          6 13 4 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 9 12 8 -1.</_>
        <_>
          0 11 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 2 1 -1.</_>
        <_>
          7 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 3 5 -1.</_>
        <_>
          10 15 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 3 3 -1.</_>
        <_>
          4 13 3 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          17 10 2 5 -1.</_>
        <_>
          17 10 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 5 1 15 -1.</_>
        <_>
          18 10 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 2 2 -1.</_>
        <_>
          5 12 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 5 4 1 -1.</_>
        <_>
          13 5 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 2 -1.</_>
        <_>
          1 2 2 1 2.</_>
        <_>
          3 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 3 4 -1.</_>
        <_>
          14 15 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 2 4 -1.</_>
        <_>
          8 8 1 2 2.</_>
        <_>
          9 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 14 -1.</_>
        <_>
          5 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 5 3 -1.</_>
        <_>
          4 12 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 20 -1.</_>
        <_>
          16 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 10 6 -1.</_>
        <_>
          4 10 5 3 2.</_>
        <_>
          9 13 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 8 4 -1.</_>
        <_>
          5 10 4 2 2.</_>
        <_>
          9 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 14 -1.</_>
        <_>
          1 3 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 2 1 -1.</_>
        <_>
          15 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 3 -1.</_>
        <_>
          7 14 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 4 1 2 -1.</_>
        <_>
          19 4 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 18 3 2 -1.</_>
        <_>
          1 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 3 3 -1.</_>
        <_>
          1 10 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 2 -1.</_>
        <_>
          6 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 16 2 2 -1.</_>
        <_>
          18 16 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 6 -1.</_>
        <_>
          18 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 3 2 -1.</_>
        <_>
          3 12 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 3 -1.</_>
        <_>
          13 12 2 1 3.</_></rects>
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
          17 15 3 2 -1.</_>
        <_>
          17 15 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 9 6 11 -1.</_>
        <_>
          13 9 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 9 4 -1.</_>
        <_>
          7 9 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 4 10 -1.</_>
        <_>
          1 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 1 3 -1.</_>
        <_>
          4 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 18 15 -1.</_>
        <_>
          7 10 6 5 9.</_></rects>
      <tilted>0</tilted></_>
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
          4 2 3 2 -1.</_>
        <_>
          4 2 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 14 3 3 -1.</_>
        <_>
          13 15 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 5 4 3 -1.</_>
        <_>
          14 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 4 -1.</_>
        <_>
          0 2 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 9 -1.</_>
        <_>
          2 7 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 2 1 -1.</_>
        <_>
          4 12 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 4 -1.</_>
        <_>
          7 1 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 20 -1.</_>
        <_>
          1 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 2 12 -1.</_>
        <_>
          18 8 1 6 2.</_>
        <_>
          19 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 12 3 -1.</_>
        <_>
          6 18 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 6 3 -1.</_>
        <_>
          7 18 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 2 -1.</_>
        <_>
          1 0 1 1 2.</_>
        <_>
          2 1 1 1 2.</_></rects>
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
          3 3 2 2 -1.</_>
        <_>
          3 3 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          17 12 3 2 -1.</_>
        <_>
          18 13 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 12 -1.</_>
        <_>
          16 8 2 6 2.</_>
        <_>
          18 14 2 6 2.</_></rects>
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
          1 2 2 9 -1.</_>
        <_>
          1 5 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 10 -1.</_>
        <_>
          0 0 2 5 2.</_>
        <_>
          2 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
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
          5 7 4 7 -1.</_>
        <_>
          6 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 6 4 -1.</_>
        <_>
          14 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 2 6 -1.</_>
        <_>
          17 13 1 3 2.</_>
        <_>
          18 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 4 1 -1.</_>
        <_>
          6 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 8 7 -1.</_>
        <_>
          10 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 1 -1.</_>
        <_>
          14 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 2 4 -1.</_>
        <_>
          3 12 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 4 3 -1.</_>
        <_>
          0 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 1 2 -1.</_>
        <_>
          3 3 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 4 -1.</_>
        <_>
          0 2 2 2 2.</_>
        <_>
          2 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 9 3 -1.</_>
        <_>
          7 9 9 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 4 -1.</_>
        <_>
          0 5 10 2 2.</_>
        <_>
          10 7 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 3 3 -1.</_>
        <_>
          14 12 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 14 1 6 -1.</_>
        <_>
          19 17 1 3 2.</_></rects>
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
          17 3 3 1 -1.</_>
        <_>
          18 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 2 1 4 -1.</_>
        <_>
          16 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 1 -1.</_>
        <_>
          17 3 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 2 -1.</_>
        <_>
          14 4 3 1 2.</_>
        <_>
          17 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 8 4 -1.</_>
        <_>
          10 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 6 4 -1.</_>
        <_>
          3 16 3 2 2.</_>
        <_>
          6 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 6 -1.</_>
        <_>
          6 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 3 1 -1.</_>
        <_>
          12 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 4 4 -1.</_>
        <_>
          13 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 10 6 -1.</_>
        <_>
          0 13 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 4 -1.</_>
        <_>
          3 14 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 14 6 4 -1.</_>
        <_>
          0 14 3 2 2.</_>
        <_>
          3 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 12 8 -1.</_>
        <_>
          0 12 6 4 2.</_>
        <_>
          6 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 14 3 -1.</_>
        <_>
          3 1 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 3 -1.</_>
        <_>
          6 1 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 14 1 -1.</_>
        <_>
          12 0 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 6 5 -1.</_>
        <_>
          15 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 6 4 -1.</_>
        <_>
          16 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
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
          3 1 6 3 -1.</_>
        <_>
          3 1 3 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 7 2 2 -1.</_>
        <_>
          3 7 1 2 2.</_></rects>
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
          15 12 4 6 -1.</_>
        <_>
          15 12 2 3 2.</_>
        <_>
          17 15 2 3 2.</_></rects>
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
          14 14 4 1 -1.</_>
        <_>
          14 14 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 12 3 7 -1.</_>
        <_>
          13 12 1 7 3.</_></rects>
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
          0 7 4 3 -1.</_>
        <_>
          1 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 19 8 1 -1.</_>
        <_>
          4 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 4 3 -1.</_>
        <_>
          2 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 3 -1.</_>
        <_>
          9 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 2 8 -1.</_>
        <_>
          1 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 12 2 -1.</_>
        <_>
          7 15 6 1 2.</_>
        <_>
          13 16 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 11 2 -1.</_>
        <_>
          4 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 2 -1.</_>
        <_>
          14 11 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 14 2 4 -1.</_>
        <_>
          8 14 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 13 2 4 -1.</_>
        <_>
          18 13 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 9 -1.</_>
        <_>
          19 2 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 7 -1.</_>
        <_>
          17 4 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 16 -1.</_>
        <_>
          0 10 1 8 2.</_></rects>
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
          2 10 18 6 -1.</_>
        <_>
          2 13 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 2 1 -1.</_>
        <_>
          5 4 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 1 -1.</_>
        <_>
          3 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 14 1 6 -1.</_>
        <_>
          0 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          12 6 7 3 -1.</_>
        <_>
          12 7 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 4 5 -1.</_>
        <_>
          1 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 2 1 -1.</_>
        <_>
          3 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 1 12 -1.</_>
        <_>
          9 5 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 6 2 5 -1.</_>
        <_>
          6 6 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 8 -1.</_>
        <_>
          9 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          18 2 1 4 -1.</_>
        <_>
          18 2 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 2 2 2 -1.</_>
        <_>
          16 2 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 14 3 3 -1.</_>
        <_>
          4 15 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 4 12 12 -1.</_>
        <_>
          7 8 4 4 9.</_></rects>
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
          8 0 2 3 -1.</_>
        <_>
          8 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 9 18 -1.</_>
        <_>
          7 10 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 9 6 -1.</_>
        <_>
          10 14 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 2 1 -1.</_>
        <_>
          14 14 1 1 2.</_></rects>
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
          17 1 2 3 -1.</_>
        <_>
          17 1 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 3 -1.</_>
        <_>
          17 2 2 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          17 1 3 6 -1.</_>
        <_>
          18 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 4 9 -1.</_>
        <_>
          12 5 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 3 1 -1.</_>
        <_>
          5 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 15 -1.</_>
        <_>
          0 7 1 5 3.</_></rects>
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
          2 12 8 3 -1.</_>
        <_>
          2 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 5 6 -1.</_>
        <_>
          9 16 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 3 -1.</_>
        <_>
          2 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 1 -1.</_>
        <_>
          5 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 12 2 8 -1.</_>
        <_>
          14 12 1 4 2.</_>
        <_>
          15 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 8 2 -1.</_>
        <_>
          10 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 18 3 -1.</_>
        <_>
          2 5 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 12 6 -1.</_>
        <_>
          7 8 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 1 4 -1.</_>
        <_>
          9 7 1 2 2.</_></rects>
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
          12 18 6 2 -1.</_>
        <_>
          12 18 3 1 2.</_>
        <_>
          15 19 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 1 15 -1.</_>
        <_>
          19 7 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 2 4 -1.</_>
        <_>
          10 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 18 4 2 -1.</_>
        <_>
          13 18 2 1 2.</_>
        <_>
          15 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 9 5 -1.</_>
        <_>
          14 15 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 3 -1.</_>
        <_>
          6 15 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 14 2 4 -1.</_>
        <_>
          7 15 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 15 4 4 -1.</_>
        <_>
          2 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 6 2 -1.</_>
        <_>
          5 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 1 3 -1.</_>
        <_>
          14 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 4 4 -1.</_>
        <_>
          6 2 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 3 -1.</_>
        <_>
          6 3 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 2 3 17 -1.</_>
        <_>
          3 2 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 2 2 -1.</_>
        <_>
          13 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 6 6 -1.</_>
        <_>
          9 7 3 3 2.</_>
        <_>
          12 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 1 -1.</_>
        <_>
          6 14 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 20 12 -1.</_>
        <_>
          10 3 10 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 10 6 -1.</_>
        <_>
          1 16 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 20 -1.</_>
        <_>
          3 5 15 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 2 2 -1.</_>
        <_>
          17 9 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 4 -1.</_>
        <_>
          7 13 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 16 3 4 -1.</_>
        <_>
          8 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 17 4 -1.</_>
        <_>
          2 14 17 2 2.</_></rects>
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
          7 8 12 6 -1.</_>
        <_>
          7 10 12 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          16 0 1 4 -1.</_>
        <_>
          15 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          16 1 3 3 -1.</_>
        <_>
          15 2 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 3 9 6 -1.</_>
        <_>
          13 5 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 3 4 -1.</_>
        <_>
          18 11 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 6 -1.</_>
        <_>
          12 12 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 2 6 -1.</_>
        <_>
          6 12 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 8 -1.</_>
        <_>
          0 0 2 4 2.</_>
        <_>
          2 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 2 2 -1.</_>
        <_>
          1 5 1 1 2.</_>
        <_>
          2 6 1 1 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
