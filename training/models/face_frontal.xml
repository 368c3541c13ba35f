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
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.3961398750543594e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -3.8569174706935883e-02</internalNodes>
          <leafValues>
            6.3021993637084961e-01 -4.0653917193412781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -5.5777668952941895e-02</internalNodes>
          <leafValues>
            6.8127745389938354e-01 -3.2114991545677185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.6048788093030453e-03</internalNodes>
          <leafValues>
            3.6471539735794067e-01 -4.5118057727813721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 6.2484487891197205e-02</internalNodes>
          <leafValues>
            -2.8881567716598511e-01 5.5334371328353882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 5.6047946214675903e-02</internalNodes>
          <leafValues>
            -2.1345371007919312e-01 7.1323764324188232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 8.5505440831184387e-02</internalNodes>
          <leafValues>
            -1.7909370362758636e-01 4.6384006738662720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -6.9812558591365814e-02</internalNodes>
          <leafValues>
            4.9251270294189453e-01 -2.0328295230865479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -2.0496834069490433e-02</internalNodes>
          <leafValues>
            6.7598438262939453e-01 -1.1830992996692657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.1032996699213982e-02</internalNodes>
          <leafValues>
            -1.3742952048778534e-01 7.0930570363998413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -6.4164265990257263e-02</internalNodes>
          <leafValues>
            4.7770887613296509e-01 -1.3764613866806030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.0446652770042419e-01</internalNodes>
          <leafValues>
            4.0477836132049561e-01 -2.4638676643371582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -5.6172918993979692e-04</internalNodes>
          <leafValues>
            -5.5401432514190674e-01 1.4214439690113068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -9.4386301934719086e-03</internalNodes>
          <leafValues>
            5.2655649185180664e-01 -1.5792119503021240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 2.2015022113919258e-02</internalNodes>
          <leafValues>
            -1.9037248194217682e-01 5.6906503438949585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 4.5796975609846413e-04</internalNodes>
          <leafValues>
            1.6940122842788696e-01 -4.8233088850975037e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.2627567648887634e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 15 2.2328391671180725e-02</internalNodes>
          <leafValues>
            -4.1104829311370850e-01 5.5555558204650879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 5.7557327672839165e-03</internalNodes>
          <leafValues>
            -3.6185774207115173e-01 4.3752583861351013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.6034609079360962e-01</internalNodes>
          <leafValues>
            6.4875406026840210e-01 -2.3566627502441406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 2.2828942164778709e-03</internalNodes>
          <leafValues>
            -2.8376147150993347e-01 5.2131098508834839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 8.8906325399875641e-03</internalNodes>
          <leafValues>
            -3.0394709110260010e-01 4.2480695247650146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.6997911036014557e-02</internalNodes>
          <leafValues>
            4.1312044858932495e-01 -1.7667290568351746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 4.3278448283672333e-03</internalNodes>
          <leafValues>
            -2.2765834629535675e-01 5.6632828712463379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 2.6723226532340050e-02</internalNodes>
          <leafValues>
            -1.1700735986232758e-01 5.2170854806900024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.4611275494098663e-01</internalNodes>
          <leafValues>
            5.4609972238540649e-01 -1.6338966786861420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -6.5844953060150146e-02</internalNodes>
          <leafValues>
            4.2290619015693665e-01 -2.0632381737232208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 1.1059366166591644e-02</internalNodes>
          <leafValues>
            1.1007879674434662e-01 -7.3476964235305786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -1.4198051067069173e-03</internalNodes>
          <leafValues>
            2.6620098948478699e-01 -2.8528448939323425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.8562565091997385e-03</internalNodes>
          <leafValues>
            3.3427277207374573e-01 -1.8609488010406494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -6.9158826954662800e-04</internalNodes>
          <leafValues>
            2.3500771820545197e-01 -2.9628047347068787e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.4140415489673615e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 29 -7.3787525296211243e-02</internalNodes>
          <leafValues>
            7.6123875379562378e-01 -2.5408470630645752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 1.4518992975354195e-02</internalNodes>
          <leafValues>
            -2.4359190464019775e-01 5.0794678926467896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -1.2451522052288055e-02</internalNodes>
          <leafValues>
            3.9910402894020081e-01 -3.2835179567337036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.8405333161354065e-01</internalNodes>
          <leafValues>
            7.2543168067932129e-01 -9.5644347369670868e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 2.5116421282291412e-02</internalNodes>
          <leafValues>
            -2.2016920149326324e-01 4.9286642670631409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -1.0824190452694893e-02</internalNodes>
          <leafValues>
            4.5974522829055786e-01 -2.0537278056144714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.6709008961915970e-03</internalNodes>
          <leafValues>
            -1.9949224591255188e-01 3.7233012914657593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -9.4938799738883972e-02</internalNodes>
          <leafValues>
            4.1652271151542664e-01 -1.9561395049095154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.8484081849455833e-03</internalNodes>
          <leafValues>
            3.1345611810684204e-01 -2.1679252386093140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -6.7971289157867432e-02</internalNodes>
          <leafValues>
            6.8417507410049438e-01 -1.1186522990465164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 9.8703339695930481e-02</internalNodes>
          <leafValues>
            -1.4748457074165344e-01 4.3608528375625610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.1761681176722050e-02</internalNodes>
          <leafValues>
            4.5419943332672119e-01 -2.0733562111854553e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -2.4377722293138504e-02</internalNodes>
          <leafValues>
            4.1755270957946777e-01 -1.5861706435680389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 3.5930082201957703e-02</internalNodes>
          <leafValues>
            -1.3186126947402954e-01 5.0043582916259766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 3.9779180660843849e-03</internalNodes>
          <leafValues>
            1.2655772268772125e-01 -5.2950179576873779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -9.9168866872787476e-03</internalNodes>
          <leafValues>
            3.3431676030158997e-01 -1.8894204497337341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -5.5765770375728607e-03</internalNodes>
          <leafValues>
            -7.3205339908599854e-01 8.7598785758018494e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1.0525449179112911e-03</internalNodes>
          <leafValues>
            -2.4581646919250488e-01 2.2481532394886017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -8.6672872304916382e-02</internalNodes>
          <leafValues>
            3.9714637398719788e-01 -1.6223195195198059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 1.1664745211601257e-01</internalNodes>
          <leafValues>
            -1.3560429215431213e-01 4.2915925383567810e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>25</maxWeakCount>
      <stageThreshold>-1.3614828661084175e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 49 -7.0139586925506592e-02</internalNodes>
          <leafValues>
            4.0347239375114441e-01 -3.7599614262580872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -3.7176765501499176e-02</internalNodes>
          <leafValues>
            4.2772442102432251e-01 -2.5813019275665283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 4.6519720926880836e-03</internalNodes>
          <leafValues>
            -2.5248077511787415e-01 3.6925923824310303e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.6463252902030945e-01</internalNodes>
          <leafValues>
            6.1618804931640625e-01 -1.7353737354278564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -3.8332428783178329e-02</internalNodes>
          <leafValues>
            5.7743066549301147e-01 -1.3851749897003174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.5246363356709480e-02</internalNodes>
          <leafValues>
            4.5286738872528076e-01 -1.7491795122623444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 1.8519598990678787e-02</internalNodes>
          <leafValues>
            -1.9098606705665588e-01 4.4191506505012512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -8.6112476885318756e-02</internalNodes>
          <leafValues>
            4.0533688664436340e-01 -1.5042880177497864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -7.3669282719492912e-03</internalNodes>
          <leafValues>
            -6.0310065746307373e-01 8.8903903961181641e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1.7671678506303579e-05</internalNodes>
          <leafValues>
            1.8624323606491089e-01 -2.9803788661956787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -3.7819251883774996e-04</internalNodes>
          <leafValues>
            2.5550624728202820e-01 -2.2637411952018738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 2.2847853600978851e-02</internalNodes>
          <leafValues>
            -1.3832804560661316e-01 4.2440074682235718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 3.8880491629242897e-03</internalNodes>
          <leafValues>
            1.1504444479942322e-01 -6.1979317665100098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 2.5355815887451172e-02</internalNodes>
          <leafValues>
            -1.3157254457473755e-01 4.6275684237480164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 2.0046237856149673e-02</internalNodes>
          <leafValues>
            -1.7860428988933563e-01 3.3449855446815491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -2.4216859601438046e-03</internalNodes>
          <leafValues>
            -5.3201502561569214e-01 1.0020405799150467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 4.5511480420827866e-03</internalNodes>
          <leafValues>
            8.0587200820446014e-02 -6.6410887241363525e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 8.8432733900845051e-04</internalNodes>
          <leafValues>
            -2.0475955307483673e-01 2.9066288471221924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -2.8079848736524582e-02</internalNodes>
          <leafValues>
            6.1398720741271973e-01 -7.9619213938713074e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 1.7902370542287827e-02</internalNodes>
          <leafValues>
            -9.2861190438270569e-02 5.3440159559249878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -7.2970315814018250e-02</internalNodes>
          <leafValues>
            6.7026174068450928e-01 -7.5828894972801208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -9.6834860742092133e-03</internalNodes>
          <leafValues>
            3.1680428981781006e-01 -1.4946250617504120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -1.7203459143638611e-01</internalNodes>
          <leafValues>
            5.8692413568496704e-01 -8.8029019534587860e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -4.4859992340207100e-03</internalNodes>
          <leafValues>
            2.7550411224365234e-01 -1.8271705508232117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -5.6553422473371029e-04</internalNodes>
          <leafValues>
            1.8822525441646576e-01 -2.6842382550239563e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.3481939807534218e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 74 -1.3048806786537170e-01</internalNodes>
          <leafValues>
            6.6159421205520630e-01 -3.4847328066825867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 3.5546109080314636e-01</internalNodes>
          <leafValues>
            -1.4042729139328003e-01 6.4560586214065552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.2193056941032410e-01</internalNodes>
          <leafValues>
            5.8573549985885620e-01 -2.5678992271423340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 7.6226046076044440e-04</internalNodes>
          <leafValues>
            1.7084607481956482e-01 -5.7510143518447876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -2.8648661449551582e-02</internalNodes>
          <leafValues>
            5.3491663932800293e-01 -1.3429869711399078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 5.8553531765937805e-02</internalNodes>
          <leafValues>
            -2.7399471402168274e-01 3.0389305949211121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -1.5784952556714416e-03</internalNodes>
          <leafValues>
            -4.9653801321983337e-01 1.9373868405818939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -2.4863138794898987e-01</internalNodes>
          <leafValues>
            5.1909744739532471e-01 -1.5900315344333649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 6.2506601214408875e-02</internalNodes>
          <leafValues>
            -5.4424442350864410e-02 5.6096321344375610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.8047157675027847e-02</internalNodes>
          <leafValues>
            5.9808182716369629e-01 -1.2138354033231735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -1.8611908672028221e-05</internalNodes>
          <leafValues>
            1.9560033082962036e-01 -2.9262948036193848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 6.0732485726475716e-03</internalNodes>
          <leafValues>
            8.0165579915046692e-02 -7.2516310214996338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 1.1746326461434364e-02</internalNodes>
          <leafValues>
            -1.6169686615467072e-01 3.4931284189224243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -4.7556865029036999e-03</internalNodes>
          <leafValues>
            -6.0388451814651489e-01 9.0214572846889496e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.5309814363718033e-02</internalNodes>
          <leafValues>
            -1.3450214266777039e-01 4.2419791221618652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -6.6522024571895599e-03</internalNodes>
          <leafValues>
            -6.1786729097366333e-01 8.7679244577884674e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 3.2583606662228703e-04</internalNodes>
          <leafValues>
            -2.7142277359962463e-01 1.9294545054435730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 6.0034310445189476e-03</internalNodes>
          <leafValues>
            1.0378096997737885e-01 -5.2033430337905884e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>31</maxWeakCount>
      <stageThreshold>-1.3522703498601913e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 91 8.4541819989681244e-02</internalNodes>
          <leafValues>
            -2.7044269442558289e-01 4.9487090110778809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -2.1522060036659241e-02</internalNodes>
          <leafValues>
            5.4742586612701416e-01 -1.8998716771602631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -6.2022563070058823e-03</internalNodes>
          <leafValues>
            3.5329481959342957e-01 -2.1618096530437469e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 1.9222993403673172e-02</internalNodes>
          <leafValues>
            -1.4387294650077820e-01 6.5899175405502319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -5.6380177848041058e-03</internalNodes>
          <leafValues>
            3.2319596409797668e-01 -1.9229461252689362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -7.1531817317008972e-02</internalNodes>
          <leafValues>
            6.4746999740600586e-01 -1.0522179305553436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.9522333517670631e-02</internalNodes>
          <leafValues>
            5.6425243616104126e-01 -8.7051361799240112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 1.3896470889449120e-02</internalNodes>
          <leafValues>
            -1.1505173146724701e-01 6.3779729604721069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.7085611820220947e-02</internalNodes>
          <leafValues>
            -1.2444368749856949e-01 3.9396291971206665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -7.1348510682582855e-03</internalNodes>
          <leafValues>
            -6.7887258529663086e-01 1.1326126754283905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -5.0754986703395844e-02</internalNodes>
          <leafValues>
            5.7377457618713379e-01 -1.1132429540157318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 2.2168741561472416e-03</internalNodes>
          <leafValues>
            1.1996623873710632e-01 -4.7750413417816162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 4.1170328855514526e-02</internalNodes>
          <leafValues>
            -1.7955723404884338e-01 3.1548583507537842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 1.3015167787671089e-02</internalNodes>
          <leafValues>
            -8.2252860069274902e-02 5.2972412109375000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -3.3253930509090424e-02</internalNodes>
          <leafValues>
            3.6079913377761841e-01 -1.3915169239044189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -5.7888957671821117e-03</internalNodes>
          <leafValues>
            -6.8429398536682129e-01 8.8432066142559052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -1.7097961390390992e-03</internalNodes>
          <leafValues>
            -4.2393654584884644e-01 9.9544137716293335e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 1.4858590438961983e-02</internalNodes>
          <leafValues>
            -1.1602703481912613e-01 4.6772539615631104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -6.3400263898074627e-03</internalNodes>
          <leafValues>
            -5.4709249734878540e-01 1.0266042500734329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1.0614112019538879e-02</internalNodes>
          <leafValues>
            -1.9114591181278229e-01 2.7053239941596985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -3.3337928471155465e-04</internalNodes>
          <leafValues>
            1.7502970993518829e-01 -2.9617708921432495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.0293980594724417e-03</internalNodes>
          <leafValues>
            -4.8099404573440552e-01 9.8219022154808044e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -8.2597509026527405e-03</internalNodes>
          <leafValues>
            3.8339403271675110e-01 -1.2842170894145966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -4.2296134779462591e-05</internalNodes>
          <leafValues>
            1.6776229441165924e-01 -2.4371531605720520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.8443034589290619e-01</internalNodes>
          <leafValues>
            -7.2406435012817383e-01 5.8792091906070709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 9.3767819926142693e-03</internalNodes>
          <leafValues>
            -1.2910379469394684e-01 3.5301849246025085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 1.1120419949293137e-02</internalNodes>
          <leafValues>
            7.6600812375545502e-02 -5.6339293718338013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -5.3029898554086685e-03</internalNodes>
          <leafValues>
            -5.0775963068008423e-01 7.0454984903335571e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 9.4311963766813278e-04</internalNodes>
          <leafValues>
            -1.7995212972164154e-01 2.1840037405490875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 3.1859399750828743e-03</internalNodes>
          <leafValues>
            7.2833485901355743e-02 -5.5101293325424194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -8.4272003732621670e-05</internalNodes>
          <leafValues>
            1.9068524241447449e-01 -2.2175922989845276e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.3773588910698891e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 119 -8.6396172642707825e-02</internalNodes>
          <leafValues>
            5.0536864995956421e-01 -2.7122551202774048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.9722688943147659e-02</internalNodes>
          <leafValues>
            5.6086802482604980e-01 -1.6019289195537567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 1.3874435424804688e-01</internalNodes>
          <leafValues>
            -1.8272101879119873e-01 4.1281980276107788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 5.4008506238460541e-02</internalNodes>
          <leafValues>
            -1.7300245165824890e-01 4.2942580580711365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -5.6569688022136688e-03</internalNodes>
          <leafValues>
            3.3296337723731995e-01 -2.0283424854278564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 1.0829561389982700e-02</internalNodes>
          <leafValues>
            -1.2238165736198425e-01 5.0415748357772827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -3.6951438523828983e-03</internalNodes>
          <leafValues>
            2.7115973830223083e-01 -2.3300108313560486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -9.4654448330402374e-03</internalNodes>
          <leafValues>
            3.5936155915260315e-01 -1.5143927931785583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 1.9814758561551571e-03</internalNodes>
          <leafValues>
            7.5795128941535950e-02 -5.7069557905197144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 2.8643845580518246e-03</internalNodes>
          <leafValues>
            8.5593029856681824e-02 -5.2446049451828003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -2.8232041746377945e-02</internalNodes>
          <leafValues>
            -6.1221444606781006e-01 7.9949147999286652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 1.0079393163323402e-02</internalNodes>
          <leafValues>
            -1.5474508702754974e-01 3.0563533306121826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -3.1744365114718676e-03</internalNodes>
          <leafValues>
            -6.0791796445846558e-01 7.3946468532085419e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -8.0857109278440475e-03</internalNodes>
          <leafValues>
            3.6099833250045776e-01 -1.3808962702751160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 5.2128471434116364e-03</internalNodes>
          <leafValues>
            -1.1909640580415726e-01 3.7175917625427246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -1.2598934583365917e-02</internalNodes>
          <leafValues>
            4.7601401805877686e-01 -8.9696981012821198e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.0452471673488617e-02</internalNodes>
          <leafValues>
            2.7857407927513123e-01 -1.7203147709369659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -8.9532723650336266e-03</internalNodes>
          <leafValues>
            -3.5339632630348206e-01 1.3315260410308838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 1.5833807992748916e-04</internalNodes>
          <leafValues>
            -2.6584413647651672e-01 1.8104405701160431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.0101048275828362e-02</internalNodes>
          <leafValues>
            -1.2143789231777191e-01 3.8051983714103699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -3.0086288461461663e-04</internalNodes>
          <leafValues>
            1.9222095608711243e-01 -2.4157600104808807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -5.9302840381860733e-03</internalNodes>
          <leafValues>
            -5.1586717367172241e-01 9.2785336077213287e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 1.3943586964160204e-03</internalNodes>
          <leafValues>
            7.1188777685165405e-02 -5.4942220449447632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -1.9479279580991715e-04</internalNodes>
          <leafValues>
            1.5833115577697754e-01 -2.4051132798194885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -8.9145138859748840e-02</internalNodes>
          <leafValues>
            -6.2086683511734009e-01 6.7181721329689026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -1.5516434359597042e-05</internalNodes>
          <leafValues>
            1.5306448936462402e-01 -2.6452034711837769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 5.7762060314416885e-03</internalNodes>
          <leafValues>
            -1.9039033353328705e-01 2.2726775705814362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -7.7366754412651062e-02</internalNodes>
          <leafValues>
            3.7670153379440308e-01 -1.2265957891941071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -3.7173847667872906e-03</internalNodes>
          <leafValues>
            -5.6183463335037231e-01 7.6593503355979919e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 6.8679135292768478e-03</internalNodes>
          <leafValues>
            -1.2461823970079422e-01 3.9219078421592712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 9.2206080444157124e-04</internalNodes>
          <leafValues>
            -1.6140161454677582e-01 2.5596541166305542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 7.7268364839255810e-04</internalNodes>
          <leafValues>
            8.1357277929782867e-02 -4.9992030858993530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -4.5767061412334442e-02</internalNodes>
          <leafValues>
            3.3930307626724243e-01 -1.2547016143798828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.0829629376530647e-02</internalNodes>
          <leafValues>
            -8.5580237209796906e-02 4.6798878908157349e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>38</maxWeakCount>
      <stageThreshold>-1.3533055819571018e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 152 -5.0084662437438965e-01</internalNodes>
          <leafValues>
            6.3627731800079346e-01 -2.2734984755516052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -1.9579321146011353e-02</internalNodes>
          <leafValues>
            6.8281167745590210e-01 -1.1188552528619766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -5.1735253073275089e-03</internalNodes>
          <leafValues>
            3.6064687371253967e-01 -1.9183635711669922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 2.0378162153065205e-03</internalNodes>
          <leafValues>
            -2.1755310893058777e-01 2.7243238687515259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 2.7825072407722473e-02</internalNodes>
          <leafValues>
            -1.0206407308578491e-01 6.4256638288497925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -1.1644648388028145e-02</internalNodes>
          <leafValues>
            -6.6552811861038208e-01 8.3294041454792023e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -6.7719826474785805e-03</internalNodes>
          <leafValues>
            -3.2882994413375854e-01 1.3476918637752533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 4.8237591981887817e-03</internalNodes>
          <leafValues>
            1.3857534527778625e-01 -3.9284694194793701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 4.4564949348568916e-03</internalNodes>
          <leafValues>
            -1.7482505738735199e-01 2.5275602936744690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 5.1063101273030043e-04</internalNodes>
          <leafValues>
            1.0500032454729080e-01 -4.3166324496269226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -1.2415545061230659e-03</internalNodes>
          <leafValues>
            1.8004617094993591e-01 -2.4024157226085663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 1.5699863433837891e-02</internalNodes>
          <leafValues>
            -1.1049409955739975e-01 4.0946975350379944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -4.7534173063468188e-05</internalNodes>
          <leafValues>
            1.8260779976844788e-01 -2.6657909154891968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -9.7438448574393988e-04</internalNodes>
          <leafValues>
            -4.8432153463363647e-01 7.0802912116050720e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -3.9834645576775074e-03</internalNodes>
          <leafValues>
            3.4531754255294800e-01 -1.0986304283142090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 7.8219436109066010e-03</internalNodes>
          <leafValues>
            8.5315339267253876e-02 -5.7468050718307495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -2.8528647962957621e-03</internalNodes>
          <leafValues>
            -4.8889559507369995e-01 6.7570857703685760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 1.1693872511386871e-02</internalNodes>
          <leafValues>
            8.1251770257949829e-02 -5.3031069040298462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -1.5252636745572090e-02</internalNodes>
          <leafValues>
            2.9561403393745422e-01 -1.5369540452957153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 2.7785538695752621e-03</internalNodes>
          <leafValues>
            -1.5594980120658875e-01 2.7548184990882874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -2.1479906514286995e-02</internalNodes>
          <leafValues>
            3.3306536078453064e-01 -1.1748516559600830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -1.8248278647661209e-02</internalNodes>
          <leafValues>
            -4.7777509689331055e-01 7.8761957585811615e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -3.6144163459539413e-04</internalNodes>
          <leafValues>
            -3.5748624801635742e-01 9.3926317989826202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -2.0333845168352127e-02</internalNodes>
          <leafValues>
            4.7291916608810425e-01 -7.6527483761310577e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 6.0682939365506172e-03</internalNodes>
          <leafValues>
            -1.0852727293968201e-01 3.0948647856712341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 1.1559584736824036e-01</internalNodes>
          <leafValues>
            -1.3172765076160431e-01 2.7751293778419495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -1.9636390788946301e-05</internalNodes>
          <leafValues>
            1.3580441474914551e-01 -2.6784878969192505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 2.3129899054765701e-02</internalNodes>
          <leafValues>
            -5.9474762529134750e-02 6.0268127918243408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -1.7308808863162994e-02</internalNodes>
          <leafValues>
            2.6790153980255127e-01 -1.4898186922073364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -8.9181549847126007e-03</internalNodes>
          <leafValues>
            -6.6309672594070435e-01 5.9950262308120728e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 1.3568917289376259e-02</internalNodes>
          <leafValues>
            5.9205308556556702e-02 -5.2122682332992554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -2.6117518544197083e-02</internalNodes>
          <leafValues>
            7.1752387285232544e-01 -5.5392727255821228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -4.6481247991323471e-03</internalNodes>
          <leafValues>
            3.1839308142662048e-01 -1.0249521583318710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 6.5806433558464050e-03</internalNodes>
          <leafValues>
            6.9122120738029480e-02 -5.1713252067565918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -3.0430633574724197e-02</internalNodes>
          <leafValues>
            2.4983030557632446e-01 -1.3895119726657867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 1.8256239127367735e-03</internalNodes>
          <leafValues>
            -1.6790397465229034e-01 2.1727088093757629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 8.0792471766471863e-02</internalNodes>
          <leafValues>
            -5.9846252202987671e-02 5.9620493650436401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 1.6432141885161400e-02</internalNodes>
          <leafValues>
            -8.3150036633014679e-02 3.7853896617889404e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>43</maxWeakCount>
      <stageThreshold>-1.2890619542449713e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 187 4.1155569255352020e-02</internalNodes>
          <leafValues>
            -3.3448192477226257e-01 3.4518668055534363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -2.0072846114635468e-01</internalNodes>
          <leafValues>
            5.5972236394882202e-01 -1.2967972457408905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -1.9311553332954645e-03</internalNodes>
          <leafValues>
            2.4731589853763580e-01 -2.3632550239562988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.5483694151043892e-02</internalNodes>
          <leafValues>
            4.0206831693649292e-01 -1.4447794854640961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 1.0490356013178825e-02</internalNodes>
          <leafValues>
            -1.3299421966075897e-01 3.9523714780807495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 4.3519614264369011e-03</internalNodes>
          <leafValues>
            -1.6021792590618134e-01 2.6356646418571472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -1.3248115777969360e-02</internalNodes>
          <leafValues>
            4.0147489309310913e-01 -1.4615897834300995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 3.0615697614848614e-03</internalNodes>
          <leafValues>
            1.2171538919210434e-01 -4.9863886833190918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -8.7799448519945145e-03</internalNodes>
          <leafValues>
            -6.7572629451751709e-01 6.6015422344207764e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.4993998920544982e-03</internalNodes>
          <leafValues>
            2.0289060473442078e-01 -1.9694612920284271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 1.0094678029417992e-02</internalNodes>
          <leafValues>
            -1.3996252417564392e-01 3.0782416462898254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 2.2106533870100975e-02</internalNodes>
          <leafValues>
            -1.2519660592079163e-01 3.4560075402259827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 4.3370276689529419e-03</internalNodes>
          <leafValues>
            9.4719439744949341e-02 -4.9514672160148621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 3.4232765901833773e-03</internalNodes>
          <leafValues>
            6.2969133257865906e-02 -5.4480880498886108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -3.0357278883457184e-03</internalNodes>
          <leafValues>
            -4.4574677944183350e-01 7.3390357196331024e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 5.5010635405778885e-03</internalNodes>
          <leafValues>
            -1.2315300852060318e-01 3.0513146519660950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -4.6458044089376926e-03</internalNodes>
          <leafValues>
            -5.5195689201354980e-01 8.8031098246574402e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 4.0683401748538017e-03</internalNodes>
          <leafValues>
            -1.6343769431114197e-01 2.4190190434455872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -1.8232777714729309e-02</internalNodes>
          <leafValues>
            3.4262380003929138e-01 -1.2770047783851624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 6.3374638557434082e-03</internalNodes>
          <leafValues>
            -1.2951160967350006e-01 2.9896944761276245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 8.3499252796173096e-02</internalNodes>
          <leafValues>
            8.6973384022712708e-02 -4.9539130926132202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -9.6835970878601074e-02</internalNodes>
          <leafValues>
            -5.6777942180633545e-01 4.8556402325630188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -1.9143519923090935e-02</internalNodes>
          <leafValues>
            4.4894686341285706e-01 -8.7061159312725067e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 6.4450618810951710e-04</internalNodes>
          <leafValues>
            8.5856519639492035e-02 -4.1379323601722717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 9.8657067865133286e-03</internalNodes>
          <leafValues>
            4.1739095002412796e-02 -6.3495641946792603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -2.7876212261617184e-03</internalNodes>
          <leafValues>
            1.6229079663753510e-01 -1.9220288097858429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 5.8111669495701790e-03</internalNodes>
          <leafValues>
            -1.2621732056140900e-01 3.2967296242713928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -6.8311952054500580e-03</internalNodes>
          <leafValues>
            -3.1587496399879456e-01 1.1029998213052750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 3.2318592071533203e-01</internalNodes>
          <leafValues>
            2.3979978635907173e-02 -9.0244174003601074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 4.2454176582396030e-03</internalNodes>
          <leafValues>
            5.7431701570749283e-02 -4.7023132443428040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 1.0402833111584187e-02</internalNodes>
          <leafValues>
            -9.8791852593421936e-02 3.2745563983917236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -6.2714326195418835e-03</internalNodes>
          <leafValues>
            2.5437000393867493e-01 -1.2578167021274567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.0631360113620758e-02</internalNodes>
          <leafValues>
            -9.8047249019145966e-02 3.4890192747116089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 4.5853024348616600e-03</internalNodes>
          <leafValues>
            7.3781035840511322e-02 -5.1913917064666748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 5.1502336282283068e-04</internalNodes>
          <leafValues>
            -1.9901943206787109e-01 1.5919077396392822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -2.6153186336159706e-02</internalNodes>
          <leafValues>
            -5.2795302867889404e-01 6.3328869640827179e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -2.1719697862863541e-02</internalNodes>
          <leafValues>
            2.7484893798828125e-01 -1.2002131342887878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 1.4940155670046806e-02</internalNodes>
          <leafValues>
            -1.1543273180723190e-01 2.9418194293975830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 8.3219502121210098e-03</internalNodes>
          <leafValues>
            6.9235794246196747e-02 -4.4169703125953674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -1.8929209327325225e-03</internalNodes>
          <leafValues>
            2.1795471012592316e-01 -1.4611591398715973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -5.0237640738487244e-02</internalNodes>
          <leafValues>
            2.6241639256477356e-01 -1.2408839166164398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 5.4232594557106495e-03</internalNodes>
          <leafValues>
            -1.3300676643848419e-01 3.0785021185874939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 4.6164328232407570e-03</internalNodes>
          <leafValues>
            -1.0040612518787384e-01 2.9905259609222412e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.2919549196958542e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 227 -1.7200677096843719e-01</internalNodes>
          <leafValues>
            5.1024043560028076e-01 -1.9916579127311707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -2.3046856746077538e-02</internalNodes>
          <leafValues>
            5.6826323270797729e-01 -1.0337924212217331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -1.2316534994170070e-03</internalNodes>
          <leafValues>
            3.2570359110832214e-01 -1.8486644327640533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -4.0045469999313354e-02</internalNodes>
          <leafValues>
            2.7205616235733032e-01 -1.7952059209346771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -1.8284939229488373e-02</internalNodes>
          <leafValues>
            4.3122321367263794e-01 -1.1059411615133286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -1.9351207811268978e-05</internalNodes>
          <leafValues>
            1.6183653473854065e-01 -2.4952380359172821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -3.1343400478363037e-02</internalNodes>
          <leafValues>
            2.9077494144439697e-01 -1.4538241922855377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 2.2512154653668404e-02</internalNodes>
          <leafValues>
            -1.0165320336818695e-01 3.7478682398796082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -1.8739528954029083e-02</internalNodes>
          <leafValues>
            5.3194397687911987e-01 -8.2282014191150665e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 3.8038976490497589e-03</internalNodes>
          <leafValues>
            -1.8170504271984100e-01 2.6817426085472107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -3.5416064783930779e-03</internalNodes>
          <leafValues>
            -4.3531191349029541e-01 1.0418438911437988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 2.4348362348973751e-03</internalNodes>
          <leafValues>
            6.3032150268554688e-02 -4.9301639199256897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -2.2609746083617210e-02</internalNodes>
          <leafValues>
            2.8609153628349304e-01 -1.2003364413976669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 7.2930953465402126e-03</internalNodes>
          <leafValues>
            -8.3755508065223694e-02 4.0399461984634399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -4.2100460268557072e-04</internalNodes>
          <leafValues>
            1.8249197304248810e-01 -2.3596543073654175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -4.5738806948065758e-03</internalNodes>
          <leafValues>
            -5.1608425378799438e-01 6.7812129855155945e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 1.0978664271533489e-02</internalNodes>
          <leafValues>
            4.4928297400474548e-02 -5.6652200222015381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -1.7292179167270660e-02</internalNodes>
          <leafValues>
            2.1072109043598175e-01 -1.6491580009460449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 2.0313854329288006e-03</internalNodes>
          <leafValues>
            -1.2310974299907684e-01 2.8533005714416504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -4.2726732790470123e-03</internalNodes>
          <leafValues>
            2.5061216950416565e-01 -1.2944732606410980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -6.1943195760250092e-03</internalNodes>
          <leafValues>
            -5.6156671047210693e-01 5.3663313388824463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 4.9279527738690376e-03</internalNodes>
          <leafValues>
            7.0295907557010651e-02 -4.0749603509902954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 2.7384273707866669e-02</internalNodes>
          <leafValues>
            -7.6869241893291473e-02 4.2508068680763245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 8.7014976888895035e-03</internalNodes>
          <leafValues>
            -7.7961347997188568e-02 4.3167707324028015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -5.7303480803966522e-02</internalNodes>
          <leafValues>
            2.4821352958679199e-01 -1.5071919560432434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 9.4832095783203840e-04</internalNodes>
          <leafValues>
            -1.8294382095336914e-01 1.9710446894168854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -8.8666528463363647e-03</internalNodes>
          <leafValues>
            2.2530888020992279e-01 -1.3513356447219849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 7.6186601072549820e-03</internalNodes>
          <leafValues>
            -1.4067347347736359e-01 2.5235250592231750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -1.9351207811268978e-05</internalNodes>
          <leafValues>
            1.3864837586879730e-01 -2.3406474292278290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -5.6377671658992767e-02</internalNodes>
          <leafValues>
            -5.9954935312271118e-01 6.0452893376350403e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -9.2717295046895742e-04</internalNodes>
          <leafValues>
            2.4640791118144989e-01 -1.4654640853404999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 5.9534446336328983e-03</internalNodes>
          <leafValues>
            7.2008565068244934e-02 -4.3570008873939514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 4.2239697650074959e-03</internalNodes>
          <leafValues>
            -1.7957654595375061e-01 1.6643235087394714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -7.3187414091080427e-04</internalNodes>
          <leafValues>
            -3.4208664298057556e-01 8.2794614136219025e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -3.2992482185363770e-02</internalNodes>
          <leafValues>
            -5.5375206470489502e-01 4.7022834420204163e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -1.4602903276681900e-02</internalNodes>
          <leafValues>
            3.8269624114036560e-01 -8.1424064934253693e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -7.8671909868717194e-03</internalNodes>
          <leafValues>
            2.6354837417602539e-01 -1.1669071763753891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 4.7403452917933464e-03</internalNodes>
          <leafValues>
            -8.3147935569286346e-02 3.4900024533271790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -2.0814350247383118e-01</internalNodes>
          <leafValues>
            3.3820444345474243e-01 -1.0012813657522202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 2.0319227129220963e-02</internalNodes>
          <leafValues>
            -1.5951384603977203e-01 2.1800935268402100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -5.5608421098440886e-04</internalNodes>
          <leafValues>
            1.6941574215888977e-01 -1.6861292719841003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 8.2626305520534515e-03</internalNodes>
          <leafValues>
            5.0159342586994171e-02 -5.2574563026428223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -4.6483830374199897e-05</internalNodes>
          <leafValues>
            1.5126772224903107e-01 -1.6561502218246460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 6.1619104817509651e-03</internalNodes>
          <leafValues>
            -1.1581566184759140e-01 2.1812145411968231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 6.2094959430396557e-03</internalNodes>
          <leafValues>
            -9.4676643610000610e-02 2.8278845548629761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 5.7401265949010849e-03</internalNodes>
          <leafValues>
            -8.9387252926826477e-02 3.1408506631851196e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>52</maxWeakCount>
      <stageThreshold>-1.3092257268726826e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 273 7.7855080366134644e-02</internalNodes>
          <leafValues>
            -2.6006528735160828e-01 3.5095447301864624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -2.5971390306949615e-02</internalNodes>
          <leafValues>
            5.0186294317245483e-01 -1.1711139231920242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 1.8846249580383301e-01</internalNodes>
          <leafValues>
            -1.6155417263507843e-01 3.3290341496467590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -1.0499220341444016e-02</internalNodes>
          <leafValues>
            3.7834215164184570e-01 -1.2823535501956940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.5525628007017076e-04</internalNodes>
          <leafValues>
            1.2377789616584778e-01 -2.7575352787971497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -1.0688262991607189e-02</internalNodes>
          <leafValues>
            -3.0279585719108582e-01 1.6344334185123444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 7.5478116050362587e-03</internalNodes>
          <leafValues>
            2.8345476835966110e-02 -5.6314361095428467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -5.4153581004356965e-05</internalNodes>
          <leafValues>
            1.6586403548717499e-01 -2.1748287975788116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 1.3618035241961479e-02</internalNodes>
          <leafValues>
            -7.4855424463748932e-02 4.6148782968521118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -2.2661365568637848e-02</internalNodes>
          <leafValues>
            3.8244810700416565e-01 -8.7977245450019836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 1.3285253196954727e-02</internalNodes>
          <leafValues>
            -9.5466092228889465e-02 3.9024585485458374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 2.9991443734616041e-03</internalNodes>
          <leafValues>
            8.0891922116279602e-02 -4.2555129528045654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 5.2731935866177082e-03</internalNodes>
          <leafValues>
            -1.0156391561031342e-01 3.4040206670761108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 1.1873846873641014e-02</internalNodes>
          <leafValues>
            7.3323734104633331e-02 -5.7335281372070312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 5.6383879855275154e-03</internalNodes>
          <leafValues>
            4.6484008431434631e-02 -4.9721714854240417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 6.1999540776014328e-03</internalNodes>
          <leafValues>
            -1.4584004878997803e-01 1.9280520081520081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 6.1908166389912367e-04</internalNodes>
          <leafValues>
            -1.6373343765735626e-01 1.9955931603908539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 1.2014943640679121e-03</internalNodes>
          <leafValues>
            6.2458004802465439e-02 -4.5105236768722534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -9.5516955479979515e-03</internalNodes>
          <leafValues>
            -5.3656172752380371e-01 5.7159587740898132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -2.8959801420569420e-04</internalNodes>
          <leafValues>
            1.3816651701927185e-01 -2.0575220882892609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 7.8191887587308884e-03</internalNodes>
          <leafValues>
            -9.3139305710792542e-02 3.1239491701126099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -5.5420547723770142e-03</internalNodes>
          <leafValues>
            -5.1480233669281006e-01 6.6240601241588593e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 1.0663375258445740e-02</internalNodes>
          <leafValues>
            4.3654099106788635e-02 -5.7275438308715820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -5.0891466438770294e-02</internalNodes>
          <leafValues>
            -4.8952850699424744e-01 5.7808481156826019e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -3.3979647560045123e-04</internalNodes>
          <leafValues>
            1.6458244621753693e-01 -1.7162960767745972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -1.7090877518057823e-02</internalNodes>
          <leafValues>
            2.0424325764179230e-01 -1.4254422485828400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 7.9135986743494868e-04</internalNodes>
          <leafValues>
            -1.3483373820781708e-01 2.2153584659099579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -1.1965072713792324e-02</internalNodes>
          <leafValues>
            2.1119876205921173e-01 -1.4791615307331085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 7.0831486955285072e-03</internalNodes>
          <leafValues>
            -1.4202255010604858e-01 2.2850760817527771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -4.9208709970116615e-03</internalNodes>
          <leafValues>
            -3.8593178987503052e-01 7.9208791255950928e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 1.1213900288566947e-03</internalNodes>
          <leafValues>
            -1.4510124921798706e-01 1.8735446035861969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -2.8435713611543179e-03</internalNodes>
          <leafValues>
            2.8320074081420898e-01 -1.1210193485021591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 1.1483087437227368e-03</internalNodes>
          <leafValues>
            7.1522548794746399e-02 -4.1373482346534729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 5.0238586962223053e-02</internalNodes>
          <leafValues>
            4.5587830245494843e-02 -5.8585923910140991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -2.1511521190404892e-03</internalNodes>
          <leafValues>
            2.5978842377662659e-01 -9.9749967455863953e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -2.1759108640253544e-03</internalNodes>
          <leafValues>
            2.1868753433227539e-01 -1.6265666484832764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 1.2428654357790947e-02</internalNodes>
          <leafValues>
            8.8715620338916779e-02 -2.7505311369895935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 2.3166511673480272e-03</internalNodes>
          <leafValues>
            -1.6300903260707855e-01 1.7076349258422852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -1.1533532291650772e-02</internalNodes>
          <leafValues>
            2.9213315248489380e-01 -8.8367871940135956e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 9.6505815163254738e-03</internalNodes>
          <leafValues>
            -9.8769806325435638e-02 2.7766662836074829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 3.7761307321488857e-03</internalNodes>
          <leafValues>
            6.4623005688190460e-02 -4.7258704900741577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -3.6468026228249073e-03</internalNodes>
          <leafValues>
            -4.0767642855644226e-01 5.9983190149068832e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 7.2401985526084900e-03</internalNodes>
          <leafValues>
            2.7801338583230972e-02 -7.7521187067031860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 2.7073239907622337e-03</internalNodes>
          <leafValues>
            6.9921471178531647e-02 -3.2118320465087891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -5.8723671827465296e-05</internalNodes>
          <leafValues>
            1.2520371377468109e-01 -1.9734205305576324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -1.1660223826766014e-02</internalNodes>
          <leafValues>
            3.8040181994438171e-01 -8.6156509816646576e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 6.9888224825263023e-03</internalNodes>
          <leafValues>
            -8.5165187716484070e-02 2.7110567688941956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 1.7838028725236654e-05</internalNodes>
          <leafValues>
            -1.6823412477970123e-01 1.5172722935676575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 5.5438298732042313e-03</internalNodes>
          <leafValues>
            -1.5363915264606476e-01 1.6649320721626282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -2.9992913827300072e-02</internalNodes>
          <leafValues>
            -7.4675536155700684e-01 3.3963408321142197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 2.4138267617672682e-03</internalNodes>
          <leafValues>
            3.9339780807495117e-02 -5.1651477813720703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 1.0808520019054413e-02</internalNodes>
          <leafValues>
            -7.7096544206142426e-02 3.2320839166641235e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.2421051952987909e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 321 1.3517399132251740e-01</internalNodes>
          <leafValues>
            -1.7496152222156525e-01 4.7515094280242920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -1.3583227992057800e-02</internalNodes>
          <leafValues>
            3.7889674305915833e-01 -1.4800432324409485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -1.0010156780481339e-02</internalNodes>
          <leafValues>
            2.8255927562713623e-01 -1.8037016689777374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 1.1202390305697918e-03</internalNodes>
          <leafValues>
            -2.1552559733390808e-01 2.2562092542648315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -1.5385948121547699e-02</internalNodes>
          <leafValues>
            -4.9759802222251892e-01 7.5562939047813416e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 2.4036856368184090e-02</internalNodes>
          <leafValues>
            6.8773619830608368e-02 -4.9915239214897156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -5.1327482651686296e-05</internalNodes>
          <leafValues>
            1.6237062215805054e-01 -2.0689770579338074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -1.0725881904363632e-02</internalNodes>
          <leafValues>
            -5.2999526262283325e-01 5.9792540967464447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -1.8319334834814072e-02</internalNodes>
          <leafValues>
            -5.3159654140472412e-01 5.8180727064609528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -6.7588333040475845e-03</internalNodes>
          <leafValues>
            -2.8598734736442566e-01 9.0386539697647095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 1.0079201310873032e-02</internalNodes>
          <leafValues>
            8.6781412363052368e-02 -3.7975600361824036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 4.6802591532468796e-02</internalNodes>
          <leafValues>
            5.0315342843532562e-02 -5.5942523479461670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 2.8013135306537151e-03</internalNodes>
          <leafValues>
            3.2464295625686646e-02 -6.0975533723831177e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -9.3919625505805016e-03</internalNodes>
          <leafValues>
            2.1746905148029327e-01 -1.3228742778301239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 5.7219676673412323e-03</internalNodes>
          <leafValues>
            -1.1007595807313919e-01 3.1062400341033936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 6.1425585299730301e-03</internalNodes>
          <leafValues>
            -1.0126848518848419e-01 2.8227633237838745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -3.2287061214447021e-02</internalNodes>
          <leafValues>
            3.0412456393241882e-01 -1.2572859227657318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -6.6372761502861977e-03</internalNodes>
          <leafValues>
            3.0475130677223206e-01 -8.4751069545745850e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 7.2034336626529694e-03</internalNodes>
          <leafValues>
            -1.2097889930009842e-01 2.0541092753410339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -3.1660363078117371e-01</internalNodes>
          <leafValues>
            3.4485486149787903e-01 -8.6084090173244476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 4.1878581978380680e-03</internalNodes>
          <leafValues>
            4.5119088143110275e-02 -6.0598140954971313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -4.6723301056772470e-04</internalNodes>
          <leafValues>
            2.0636625587940216e-01 -1.3489103317260742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 6.0558663681149483e-03</internalNodes>
          <leafValues>
            -8.0946519970893860e-02 3.1684207916259766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 9.7384331747889519e-03</internalNodes>
          <leafValues>
            4.9166936427354813e-02 -5.6751126050949097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -1.1257061269134283e-03</internalNodes>
          <leafValues>
            -5.1246511936187744e-01 4.0018588304519653e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -5.8598176110535860e-04</internalNodes>
          <leafValues>
            1.3849253952503204e-01 -1.6255958378314972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 5.1497616805136204e-03</internalNodes>
          <leafValues>
            -9.8534010350704193e-02 2.7879467606544495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 7.1194618940353394e-03</internalNodes>
          <leafValues>
            -1.0362800955772400e-01 2.4189299345016479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 8.1270076334476471e-03</internalNodes>
          <leafValues>
            -8.2725435495376587e-02 3.1123805046081543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -4.6126672532409430e-04</internalNodes>
          <leafValues>
            -3.5076749324798584e-01 7.7830120921134949e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -5.3189205937087536e-03</internalNodes>
          <leafValues>
            2.8824797272682190e-01 -9.5207393169403076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 3.4546910319477320e-04</internalNodes>
          <leafValues>
            -1.7166639864444733e-01 1.4097954332828522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -1.5919588506221771e-02</internalNodes>
          <leafValues>
            -6.2313729524612427e-01 4.0066711604595184e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -8.6171028669923544e-05</internalNodes>
          <leafValues>
            1.1765731871128082e-01 -2.2436943650245667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 1.0849719401448965e-03</internalNodes>
          <leafValues>
            6.4568243920803070e-02 -3.9297655224800110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -7.0868674665689468e-03</internalNodes>
          <leafValues>
            -7.4382060766220093e-01 2.7884358540177345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -1.0526581900194287e-03</internalNodes>
          <leafValues>
            -2.0910859107971191e-01 9.8220348358154297e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -3.6761616356670856e-03</internalNodes>
          <leafValues>
            1.8408183753490448e-01 -1.1930181086063385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 2.4113454855978489e-03</internalNodes>
          <leafValues>
            -1.1516275256872177e-01 2.8339442610740662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -2.6959294453263283e-02</internalNodes>
          <leafValues>
            -7.2144591808319092e-01 3.7408236414194107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 1.4586643374059349e-04</internalNodes>
          <leafValues>
            9.4692721962928772e-02 -2.2549575567245483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -2.9615822131745517e-04</internalNodes>
          <leafValues>
            1.3832162320613861e-01 -1.5092030167579651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 1.6511577414348722e-03</internalNodes>
          <leafValues>
            -1.0714958608150482e-01 1.9695666432380676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -8.6341530084609985e-02</internalNodes>
          <leafValues>
            2.4106149375438690e-01 -9.8618753254413605e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 8.3360925782471895e-04</internalNodes>
          <leafValues>
            5.6324779987335205e-02 -4.2380779981613159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 9.1927973553538322e-03</internalNodes>
          <leafValues>
            3.5498920828104019e-02 -5.8470863103866577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -8.8452212512493134e-03</internalNodes>
          <leafValues>
            -5.7615023851394653e-01 3.5216487944126129e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 2.3691500537097454e-03</internalNodes>
          <leafValues>
            -9.6411205828189850e-02 2.3926794528961182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -2.2097837924957275e-01</internalNodes>
          <leafValues>
            -6.7788082361221313e-01 3.2903552055358887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -1.0321924462914467e-02</internalNodes>
          <leafValues>
            1.9906689226627350e-01 -1.1666911095380783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 1.6120071709156036e-01</internalNodes>
          <leafValues>
            -7.2801738977432251e-02 3.0552950501441956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -5.1550194621086121e-03</internalNodes>
          <leafValues>
            2.0299144089221954e-01 -1.3428656756877899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -1.5200426802039146e-02</internalNodes>
          <leafValues>
            3.1654176115989685e-01 -6.8811595439910889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 2.6826573535799980e-02</internalNodes>
          <leafValues>
            4.2718812823295593e-02 -5.5967283248901367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -2.5099050253629684e-02</internalNodes>
          <leafValues>
            -5.3762686252593994e-01 3.3823441714048386e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 1.4689804520457983e-03</internalNodes>
          <leafValues>
            4.7003630548715591e-02 -3.9571452140808105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 3.0079083517193794e-03</internalNodes>
          <leafValues>
            -1.0695123672485352e-01 2.0459981262683868e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-1.2705171108245850e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 376 3.7253417074680328e-02</internalNodes>
          <leafValues>
            -1.9494929909706116e-01 3.6747205257415771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -1.0043820366263390e-02</internalNodes>
          <leafValues>
            2.9089754819869995e-01 -1.6971315443515778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -7.3633906431496143e-03</internalNodes>
          <leafValues>
            2.8606596589088440e-01 -1.5515756607055664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -8.3945160731673241e-03</internalNodes>
          <leafValues>
            -4.0053436160087585e-01 8.4124967455863953e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 2.1127360014361329e-05</internalNodes>
          <leafValues>
            -2.2943298518657684e-01 1.4972186088562012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 5.2564730867743492e-03</internalNodes>
          <leafValues>
            9.7666166722774506e-02 -3.7021121382713318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -1.9569521100493148e-05</internalNodes>
          <leafValues>
            1.5755382180213928e-01 -2.0525212585926056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 5.5621480569243431e-03</internalNodes>
          <leafValues>
            -1.3470907509326935e-01 3.0472180247306824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -4.8551028594374657e-03</internalNodes>
          <leafValues>
            2.0018364489078522e-01 -1.5013578534126282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -6.7930724471807480e-03</internalNodes>
          <leafValues>
            -5.1460647583007812e-01 3.5354934632778168e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -1.6035180538892746e-02</internalNodes>
          <leafValues>
            4.5405545830726624e-01 -6.8782821297645569e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -1.1288421601057053e-01</internalNodes>
          <leafValues>
            -4.9432197213172913e-01 6.5546728670597076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -3.4417442977428436e-02</internalNodes>
          <leafValues>
            2.1232770383358002e-01 -1.2590658664703369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -3.1632715836167336e-03</internalNodes>
          <leafValues>
            -2.3556859791278839e-01 1.1641436070203781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 5.2097206935286522e-03</internalNodes>
          <leafValues>
            -7.7967159450054169e-02 3.3426961302757263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -1.8722832202911377e-02</internalNodes>
          <leafValues>
            1.7755250632762909e-01 -1.6496458649635315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -9.5209732535295188e-05</internalNodes>
          <leafValues>
            1.5007176995277405e-01 -1.8116526305675507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -7.9497888684272766e-02</internalNodes>
          <leafValues>
            -3.4122234582901001e-01 9.0815939009189606e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -1.8251244910061359e-04</internalNodes>
          <leafValues>
            1.3973256945610046e-01 -2.0208570361137390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 1.2839546427130699e-02</internalNodes>
          <leafValues>
            -6.7676804959774017e-02 4.2569512128829956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 1.3379420340061188e-01</internalNodes>
          <leafValues>
            5.1598638296127319e-02 -6.4030450582504272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 3.4958147443830967e-03</internalNodes>
          <leafValues>
            5.1527932286262512e-02 -4.4430652260780334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 3.1151515431702137e-03</internalNodes>
          <leafValues>
            -1.2163896113634109e-01 2.2960700094699860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 8.6371635552495718e-04</internalNodes>
          <leafValues>
            -1.8807315826416016e-01 1.2940654158592224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -6.3769500702619553e-03</internalNodes>
          <leafValues>
            -4.3162402510643005e-01 5.3781766444444656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 4.6796761453151703e-03</internalNodes>
          <leafValues>
            -1.0546430945396423e-01 2.6031917333602905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -7.5476742349565029e-03</internalNodes>
          <leafValues>
            -4.1445311903953552e-01 5.4474070668220520e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 -1.0539453476667404e-02</internalNodes>
          <leafValues>
            2.4270501732826233e-01 -1.0611599683761597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -3.2150410115718842e-02</internalNodes>
          <leafValues>
            -7.4890112876892090e-01 3.2833050936460495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 5.7866536080837250e-03</internalNodes>
          <leafValues>
            -8.3530582487583160e-02 2.7611634135246277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -1.9556630402803421e-02</internalNodes>
          <leafValues>
            -6.9526666402816772e-01 3.8885045796632767e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 -2.5499439798295498e-03</internalNodes>
          <leafValues>
            2.1202847361564636e-01 -1.2859323620796204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 2.1595899015665054e-03</internalNodes>
          <leafValues>
            -9.9011316895484924e-02 2.3677727580070496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -3.4229638986289501e-03</internalNodes>
          <leafValues>
            -5.1782459020614624e-01 4.1466467082500458e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -4.2299920320510864e-01</internalNodes>
          <leafValues>
            4.8376694321632385e-01 -4.6145349740982056e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 9.9499765783548355e-03</internalNodes>
          <leafValues>
            -1.2226328998804092e-01 2.1028812229633331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -3.7759197875857353e-03</internalNodes>
          <leafValues>
            2.6164180040359497e-01 -9.2013612389564514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -9.8182377405464649e-04</internalNodes>
          <leafValues>
            1.8854802846908569e-01 -1.1003296077251434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -2.7941364049911499e-01</internalNodes>
          <leafValues>
            4.9179744720458984e-01 -4.7944501042366028e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -7.5919572263956070e-03</internalNodes>
          <leafValues>
            -5.2434307336807251e-01 4.0317129343748093e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 3.1542172655463219e-03</internalNodes>
          <leafValues>
            -8.8044203817844391e-02 2.5808343291282654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -7.2399759665131569e-03</internalNodes>
          <leafValues>
            2.1572622656822205e-01 -8.8314898312091827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -9.5251621678471565e-04</internalNodes>
          <leafValues>
            1.6980096697807312e-01 -1.3368691504001617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -3.0931518413126469e-03</internalNodes>
          <leafValues>
            1.8124987185001373e-01 -1.0845451056957245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -3.3453918993473053e-02</internalNodes>
          <leafValues>
            -6.7795276641845703e-01 2.9490496963262558e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -1.2935562990605831e-03</internalNodes>
          <leafValues>
            2.1200519800186157e-01 -9.9755987524986267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 2.1237167529761791e-03</internalNodes>
          <leafValues>
            -8.5213795304298401e-02 2.5167369842529297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 2.3713069094810635e-04</internalNodes>
          <leafValues>
            7.6342992484569550e-02 -2.7087640762329102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 6.5945545211434364e-03</internalNodes>
          <leafValues>
            2.9631894081830978e-02 -6.6818183660507202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -5.0209844112396240e-01</internalNodes>
          <leafValues>
            5.0960475206375122e-01 -4.3755859136581421e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -9.6613615751266479e-03</internalNodes>
          <leafValues>
            2.0966100692749023e-01 -1.0391219705343246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -2.6179784908890724e-03</internalNodes>
          <leafValues>
            -4.7584354877471924e-01 4.2978849261999130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -1.5874195378273726e-03</internalNodes>
          <leafValues>
            -3.1198331713676453e-01 6.3432253897190094e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 6.9721811451017857e-03</internalNodes>
          <leafValues>
            -5.2178256213665009e-02 3.9782074093818665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 4.5799114741384983e-03</internalNodes>
          <leafValues>
            -8.2818090915679932e-02 2.4348711967468262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -9.4502102583646774e-03</internalNodes>
          <leafValues>
            2.2074060142040253e-01 -1.2144341319799423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -2.6819180697202682e-02</internalNodes>
          <leafValues>
            -8.2468169927597046e-01 2.5815915316343307e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -3.5256043076515198e-02</internalNodes>
          <leafValues>
            -9.8516184091567993e-01 1.3064526021480560e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 5.9592956677079201e-03</internalNodes>
          <leafValues>
            -9.6385546028614044e-02 2.1057778596878052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -6.8732275394722819e-05</internalNodes>
          <leafValues>
            1.4609101414680481e-01 -1.8024486303329468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 1.4542537974193692e-03</internalNodes>
          <leafValues>
            -1.1450874805450439e-01 1.8318220973014832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 1.9050078699365258e-03</internalNodes>
          <leafValues>
            -1.0413937270641327e-01 1.8952319025993347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 3.3539794385433197e-02</internalNodes>
          <leafValues>
            7.9065695405006409e-02 -2.9353669285774231e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>79</maxWeakCount>
      <stageThreshold>-1.2841872759163380e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 437 2.2155784070491791e-02</internalNodes>
          <leafValues>
            -1.2115117162466049e-01 5.0943398475646973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -4.5385912060737610e-02</internalNodes>
          <leafValues>
            3.8207948207855225e-01 -1.2239512056112289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -1.0961100459098816e-02</internalNodes>
          <leafValues>
            -4.0057817101478577e-01 7.8526988625526428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -2.4262416991405189e-04</internalNodes>
          <leafValues>
            1.3378685712814331e-01 -2.3832359910011292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 1.6867830709088594e-05</internalNodes>
          <leafValues>
            -1.8557825684547424e-01 1.5801881253719330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -1.9257072359323502e-02</internalNodes>
          <leafValues>
            4.3384668231010437e-01 -9.5987319946289062e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 -2.8522687498480082e-03</internalNodes>
          <leafValues>
            -3.2672253251075745e-01 1.1037658154964447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -1.9370321751921438e-05</internalNodes>
          <leafValues>
            1.3316179811954498e-01 -2.0759014785289764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -2.1677844226360321e-02</internalNodes>
          <leafValues>
            1.3694520294666290e-01 -1.9235041737556458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 1.9368286011740565e-03</internalNodes>
          <leafValues>
            -8.8633224368095398e-02 2.7531522512435913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -7.6343333348631859e-03</internalNodes>
          <leafValues>
            2.7902647852897644e-01 -9.0192779898643494e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 7.1469722315669060e-03</internalNodes>
          <leafValues>
            -1.1353616416454315e-01 2.4826772511005402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 7.0284157991409302e-03</internalNodes>
          <leafValues>
            -1.1947003751993179e-01 2.1512021124362946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 6.6269915550947189e-03</internalNodes>
          <leafValues>
            -1.0452926903963089e-01 2.5858566164970398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -1.4007219113409519e-02</internalNodes>
          <leafValues>
            2.2924561798572540e-01 -1.2143137305974960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -9.6773449331521988e-03</internalNodes>
          <leafValues>
            3.7432613968849182e-01 -6.6820442676544189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -3.8696103729307652e-03</internalNodes>
          <leafValues>
            -3.3283001184463501e-01 8.4934063255786896e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 9.9922725930809975e-03</internalNodes>
          <leafValues>
            4.3382830917835236e-02 -4.6423399448394775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -4.7317664138972759e-03</internalNodes>
          <leafValues>
            -6.7230403423309326e-01 3.5418681800365448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -1.9364202395081520e-02</internalNodes>
          <leafValues>
            2.3830425739288330e-01 -9.9255152046680450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 9.9824164062738419e-03</internalNodes>
          <leafValues>
            -7.9042837023735046e-02 2.9142883419990540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -5.6461757048964500e-04</internalNodes>
          <leafValues>
            1.3153122365474701e-01 -1.7014597356319427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 5.6420780718326569e-02</internalNodes>
          <leafValues>
            4.6759098768234253e-02 -5.3007167577743530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 4.0801502764225006e-03</internalNodes>
          <leafValues>
            4.1859474033117294e-02 -4.7927156090736389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 7.2726099751889706e-03</internalNodes>
          <leafValues>
            3.6969710141420364e-02 -4.8927006125450134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 9.7168432548642159e-03</internalNodes>
          <leafValues>
            -7.9723671078681946e-02 2.6493513584136963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -7.8258715802803636e-05</internalNodes>
          <leafValues>
            1.3312967121601105e-01 -1.5689620375633240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 3.3721050713211298e-03</internalNodes>
          <leafValues>
            8.1509813666343689e-02 -2.7933228015899658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 4.3757651001214981e-03</internalNodes>
          <leafValues>
            -1.4274623990058899e-01 1.3387976586818695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -6.3346344977617264e-03</internalNodes>
          <leafValues>
            2.1884456276893616e-01 -9.3096666038036346e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.3067945837974548e-02</internalNodes>
          <leafValues>
            -6.8741947412490845e-02 3.1794217228889465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -2.6407271623611450e-02</internalNodes>
          <leafValues>
            -2.7686062455177307e-01 7.2872787714004517e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 -1.9267021343694068e-05</internalNodes>
          <leafValues>
            1.2137818336486816e-01 -2.0564170181751251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 2.3234793916344643e-03</internalNodes>
          <leafValues>
            -7.3570877313613892e-02 2.6555952429771423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -5.5937971919775009e-03</internalNodes>
          <leafValues>
            2.0373028516769409e-01 -1.1133502423763275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 3.1119135674089193e-03</internalNodes>
          <leafValues>
            -1.1207757890224457e-01 2.0255771279335022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -5.4968758486211300e-03</internalNodes>
          <leafValues>
            2.4479679763317108e-01 -1.0413613170385361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 7.9625725746154785e-02</internalNodes>
          <leafValues>
            3.3023416996002197e-02 -6.7346346378326416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -7.3608994483947754e-02</internalNodes>
          <leafValues>
            -5.6578928232192993e-01 3.0633861199021339e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -1.3173772022128105e-03</internalNodes>
          <leafValues>
            -3.6460280418395996e-01 4.6735621988773346e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -8.8117457926273346e-04</internalNodes>
          <leafValues>
            1.5364205837249756e-01 -1.1765697598457336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 1.1470660567283630e-01</internalNodes>
          <leafValues>
            3.5225655883550644e-02 -5.4487407207489014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 2.7227338403463364e-02</internalNodes>
          <leafValues>
            1.7050014808773994e-02 -9.0558719635009766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 2.1373221650719643e-02</internalNodes>
          <leafValues>
            3.8163717836141586e-02 -4.1018584370613098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 5.6926852464675903e-01</internalNodes>
          <leafValues>
            2.4083811789751053e-02 -6.9383215904235840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -3.6634370917454362e-04</internalNodes>
          <leafValues>
            -2.1833333373069763e-01 7.7877864241600037e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 5.3325998596847057e-03</internalNodes>
          <leafValues>
            -9.4949468970298767e-02 2.0564866065979004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -1.3787898235023022e-02</internalNodes>
          <leafValues>
            2.3627111315727234e-01 -9.4837300479412079e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -3.3301243092864752e-04</internalNodes>
          <leafValues>
            1.4833772182464600e-01 -1.5508893132209778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 5.2165817469358444e-03</internalNodes>
          <leafValues>
            -9.7068518400192261e-02 2.0916947722434998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 6.7358007654547691e-03</internalNodes>
          <leafValues>
            2.6723934337496758e-02 -6.7620187997817993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -8.4169413894414902e-03</internalNodes>
          <leafValues>
            1.5442726016044617e-01 -1.1958801001310349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 3.3111050724983215e-03</internalNodes>
          <leafValues>
            -1.0162606835365295e-01 2.0537181198596954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -1.5923488535918295e-04</internalNodes>
          <leafValues>
            1.0792798548936844e-01 -1.7529286444187164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -3.1941663473844528e-02</internalNodes>
          <leafValues>
            -2.9694131016731262e-01 6.8937525153160095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 8.9489202946424484e-03</internalNodes>
          <leafValues>
            2.4089548736810684e-02 -6.7990368604660034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 4.6347081661224365e-03</internalNodes>
          <leafValues>
            -1.0099612921476364e-01 1.9032566249370575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 7.4590095318853855e-03</internalNodes>
          <leafValues>
            2.8597455471754074e-02 -6.9604629278182983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -1.3896066695451736e-02</internalNodes>
          <leafValues>
            1.7317236959934235e-01 -1.0268480330705643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -2.3143894504755735e-03</internalNodes>
          <leafValues>
            1.6800589859485626e-01 -1.0983446985483170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 1.3250693446025252e-03</internalNodes>
          <leafValues>
            -1.0032308101654053e-01 1.8587428331375122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 3.8975622737780213e-04</internalNodes>
          <leafValues>
            7.1550257503986359e-02 -2.8062978386878967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -2.1602712513413280e-04</internalNodes>
          <leafValues>
            -2.1060098707675934e-01 8.7612658739089966e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -4.6971939504146576e-02</internalNodes>
          <leafValues>
            -8.1210237741470337e-01 1.8904326483607292e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -5.4404363036155701e-02</internalNodes>
          <leafValues>
            -5.7293701171875000e-01 2.5622319430112839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -1.1079525947570801e-01</internalNodes>
          <leafValues>
            -4.5269319415092468e-01 3.4283358603715897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -8.3469383418560028e-02</internalNodes>
          <leafValues>
            -3.0546426773071289e-01 5.3649943321943283e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -6.5577041823416948e-04</internalNodes>
          <leafValues>
            -1.8153937160968781e-01 9.6565179526805878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -7.5893476605415344e-03</internalNodes>
          <leafValues>
            1.4937654137611389e-01 -1.1807710677385330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -3.9346184348687530e-04</internalNodes>
          <leafValues>
            1.5499936044216156e-01 -1.2792225182056427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -7.0936483098194003e-05</internalNodes>
          <leafValues>
            1.2865853309631348e-01 -1.3428048789501190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 1.1020121164619923e-03</internalNodes>
          <leafValues>
            5.2464764565229416e-02 -3.1914317607879639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -9.1808810830116272e-03</internalNodes>
          <leafValues>
            1.8406254053115845e-01 -8.7074913084506989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -2.7811960317194462e-03</internalNodes>
          <leafValues>
            -4.0905472636222839e-01 3.9894443005323410e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -2.9472957248799503e-04</internalNodes>
          <leafValues>
            1.2268334627151489e-01 -1.3417679071426392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 1.0383469052612782e-03</internalNodes>
          <leafValues>
            -7.5064234435558319e-02 2.5517678260803223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -1.4776249881833792e-03</internalNodes>
          <leafValues>
            -2.1853208541870117e-01 8.6901165544986725e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 1.2469771318137646e-03</internalNodes>
          <leafValues>
            -9.2178568243980408e-02 1.8513806164264679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -9.2004227917641401e-04</internalNodes>
          <leafValues>
            -2.8780478239059448e-01 5.5390723049640656e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>83</maxWeakCount>
      <stageThreshold>-1.2234379556030035e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 509 -1.8797041475772858e-01</internalNodes>
          <leafValues>
            5.0821918249130249e-01 -1.1345566064119339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -2.9568392783403397e-02</internalNodes>
          <leafValues>
            4.7061848640441895e-01 -1.0345114022493362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -5.3899053484201431e-02</internalNodes>
          <leafValues>
            -4.5858606696128845e-01 5.9523746371269226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 -5.8881146833300591e-03</internalNodes>
          <leafValues>
            3.0382436513900757e-01 -1.1393678188323975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -1.9211699254810810e-03</internalNodes>
          <leafValues>
            3.0143746733665466e-01 -8.2860335707664490e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -1.8964558839797974e-02</internalNodes>
          <leafValues>
            3.1670928001403809e-01 -9.1154150664806366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 1.6519008204340935e-02</internalNodes>
          <leafValues>
            -9.1344222426414490e-02 3.6237716674804688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 2.4993186816573143e-03</internalNodes>
          <leafValues>
            -1.1190264672040939e-01 2.0208916068077087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 3.0581890605390072e-03</internalNodes>
          <leafValues>
            -1.0587452352046967e-01 2.4897702038288116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -3.5849951673299074e-03</internalNodes>
          <leafValues>
            -4.2054453492164612e-01 5.7793289422988892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 2.4552352260798216e-03</internalNodes>
          <leafValues>
            7.8373134136199951e-02 -3.3001238107681274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -2.9274073895066977e-03</internalNodes>
          <leafValues>
            1.8216484785079956e-01 -1.1872640252113342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 5.5992486886680126e-03</internalNodes>
          <leafValues>
            3.4899365156888962e-02 -5.8359903097152710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 6.0145324096083641e-03</internalNodes>
          <leafValues>
            4.7877639532089233e-02 -4.1646185517311096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -6.6314801573753357e-02</internalNodes>
          <leafValues>
            -5.6396847963333130e-01 4.3104156851768494e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 3.0130296945571899e-02</internalNodes>
          <leafValues>
            5.5652812123298645e-02 -3.7505069375038147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 6.1757452785968781e-03</internalNodes>
          <leafValues>
            -1.6349335014820099e-01 1.4925475418567657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 1.5691885724663734e-02</internalNodes>
          <leafValues>
            -7.2770990431308746e-02 3.2346707582473755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -7.6323922257870436e-04</internalNodes>
          <leafValues>
            1.7492112517356873e-01 -1.1733654141426086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 -6.2112294137477875e-02</internalNodes>
          <leafValues>
            2.8963235020637512e-01 -6.6809177398681641e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 6.1323819682002068e-04</internalNodes>
          <leafValues>
            -1.1677870154380798e-01 2.0120368897914886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 1.1894634226337075e-03</internalNodes>
          <leafValues>
            5.9067919850349426e-02 -3.1841292977333069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 -2.7303062961436808e-04</internalNodes>
          <leafValues>
            1.2505145370960236e-01 -1.5050387382507324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -9.3764094635844231e-03</internalNodes>
          <leafValues>
            1.7536148428916931e-01 -1.2074317783117294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 5.2435860037803650e-02</internalNodes>
          <leafValues>
            4.3934769928455353e-02 -4.2908126115798950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 1.6227567102760077e-03</internalNodes>
          <leafValues>
            -1.4812494814395905e-01 1.3612490892410278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -5.5036810226738453e-04</internalNodes>
          <leafValues>
            1.5707328915596008e-01 -1.3323158025741577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -2.5959135964512825e-03</internalNodes>
          <leafValues>
            2.4090325832366943e-01 -7.6260402798652649e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 6.5377308055758476e-03</internalNodes>
          <leafValues>
            4.6273786574602127e-02 -4.5655688643455505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -5.1655277609825134e-02</internalNodes>
          <leafValues>
            -5.0712174177169800e-01 2.9589056968688965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 2.3788679391145706e-03</internalNodes>
          <leafValues>
            -8.0701075494289398e-02 2.3278152942657471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 2.9687331989407539e-03</internalNodes>
          <leafValues>
            4.0180541574954987e-02 -4.9749121069908142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 3.7706932052969933e-03</internalNodes>
          <leafValues>
            -9.0773314237594604e-02 2.0938611030578613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -4.2978366836905479e-03</internalNodes>
          <leafValues>
            1.9088736176490784e-01 -1.1263196170330048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 1.3848008820787072e-03</internalNodes>
          <leafValues>
            -1.2708722054958344e-01 1.4909072220325470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 3.5243346355855465e-03</internalNodes>
          <leafValues>
            4.6872127801179886e-02 -4.0275877714157104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 4.7178780660033226e-03</internalNodes>
          <leafValues>
            4.6264640986919403e-02 -3.5354098677635193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -7.2213574312627316e-03</internalNodes>
          <leafValues>
            1.4831833541393280e-01 -1.2301817536354065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -6.6719192545861006e-05</internalNodes>
          <leafValues>
            9.9584758281707764e-02 -1.7218735814094543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -3.1796935200691223e-01</internalNodes>
          <leafValues>
            -8.1007254123687744e-01 1.8704926595091820e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 1.3052305206656456e-02</internalNodes>
          <leafValues>
            2.1510951220989227e-02 -6.6749674081802368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -8.3361174911260605e-03</internalNodes>
          <leafValues>
            2.8706997632980347e-01 -6.2434524297714233e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -4.7468085540458560e-05</internalNodes>
          <leafValues>
            1.0558278113603592e-01 -1.5696237981319427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -2.4123834446072578e-03</internalNodes>
          <leafValues>
            -3.2539340853691101e-01 5.0300437957048416e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 3.2991515472531319e-03</internalNodes>
          <leafValues>
            -8.6192272603511810e-02 2.1823598444461823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 2.1521220915019512e-03</internalNodes>
          <leafValues>
            -1.0082683712244034e-01 1.8531258404254913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 8.5122749209403992e-02</internalNodes>
          <leafValues>
            1.4258946478366852e-01 -1.6467590630054474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -1.7992115317611024e-05</internalNodes>
          <leafValues>
            1.1353109031915665e-01 -1.5492849051952362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 7.2415443137288094e-03</internalNodes>
          <leafValues>
            -7.9865097999572754e-02 2.3104521632194519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 2.4017956107854843e-02</internalNodes>
          <leafValues>
            3.6615781486034393e-02 -4.9996069073677063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -8.6789401248097420e-03</internalNodes>
          <leafValues>
            1.2218397110700607e-01 -1.3278540968894958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 1.5177289023995399e-02</internalNodes>
          <leafValues>
            2.4479428306221962e-02 -6.5060055255889893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 4.0125194936990738e-03</internalNodes>
          <leafValues>
            -7.1770258247852325e-02 2.2907729446887970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 -2.0268484950065613e-02</internalNodes>
          <leafValues>
            -8.3208185434341431e-01 2.3928698152303696e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -4.4149626046419144e-03</internalNodes>
          <leafValues>
            -2.9532143473625183e-01 4.9756754189729691e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -1.3873836398124695e-01</internalNodes>
          <leafValues>
            -9.1846412420272827e-01 1.4905622228980064e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -1.8495328724384308e-02</internalNodes>
          <leafValues>
            2.4190914630889893e-01 -8.5216656327247620e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 8.1041321391239762e-04</internalNodes>
          <leafValues>
            -1.0940971970558167e-01 1.8043784797191620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -8.0081045627593994e-02</internalNodes>
          <leafValues>
            -3.1230702996253967e-01 5.3317740559577942e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -8.1189237534999847e-03</internalNodes>
          <leafValues>
            2.7430880069732666e-01 -6.5183334052562714e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 7.4826338095590472e-04</internalNodes>
          <leafValues>
            -1.0449393093585968e-01 1.5965172648429871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -3.6253739381209016e-04</internalNodes>
          <leafValues>
            -2.2535610198974609e-01 8.0803252756595612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 7.9151149839162827e-03</internalNodes>
          <leafValues>
            3.6969590932130814e-02 -4.1204509139060974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -1.0419604368507862e-03</internalNodes>
          <leafValues>
            1.3113577663898468e-01 -1.1959628760814667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 5.3408071398735046e-03</internalNodes>
          <leafValues>
            4.0078025311231613e-02 -3.9785695075988770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 -5.6041151285171509e-02</internalNodes>
          <leafValues>
            -5.4833626747131348e-01 2.5944381952285767e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -6.5087946131825447e-04</internalNodes>
          <leafValues>
            1.4075034856796265e-01 -1.1101460456848145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -3.5883043892681599e-04</internalNodes>
          <leafValues>
            -1.4917680621147156e-01 1.1671438068151474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 9.9544301629066467e-02</internalNodes>
          <leafValues>
            3.4514896571636200e-02 -5.0133949518203735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 5.1322416402399540e-03</internalNodes>
          <leafValues>
            -7.5958319008350372e-02 2.2344987094402313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -1.5688037965446711e-03</internalNodes>
          <leafValues>
            -3.0672758817672729e-01 5.8894906193017960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 5.5632734438404441e-04</internalNodes>
          <leafValues>
            -1.2212106585502625e-01 1.5097463130950928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -2.0153613877482712e-04</internalNodes>
          <leafValues>
            -2.0073816180229187e-01 7.7751643955707550e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -3.1428027898073196e-02</internalNodes>
          <leafValues>
            -8.6779940128326416e-01 1.6597399488091469e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 3.9525004103779793e-03</internalNodes>
          <leafValues>
            4.1050788015127182e-02 -3.2517105340957642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 5.5445171892642975e-03</internalNodes>
          <leafValues>
            -4.3641228228807449e-02 3.3592543005943298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -2.9601033776998520e-02</internalNodes>
          <leafValues>
            -7.5027012825012207e-01 1.9268350675702095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 1.2104403227567673e-02</internalNodes>
          <leafValues>
            -5.7829637080430984e-02 2.5411918759346008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -2.3823332041501999e-02</internalNodes>
          <leafValues>
            1.4534427225589752e-01 -1.3478738069534302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 4.6373242512345314e-03</internalNodes>
          <leafValues>
            -8.4502220153808594e-02 1.7600412666797638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 3.6442600190639496e-02</internalNodes>
          <leafValues>
            4.2442876845598221e-02 -3.4172478318214417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -1.5625515580177307e-01</internalNodes>
          <leafValues>
            -6.5657478570938110e-01 2.3535376414656639e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 3.4658960998058319e-02</internalNodes>
          <leafValues>
            1.4599071815609932e-02 -8.2984930276870728e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>89</maxWeakCount>
      <stageThreshold>-1.1759623922407627e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 574 -5.2991905249655247e-03</internalNodes>
          <leafValues>
            4.3365696072578430e-01 -1.3081678748130798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -1.5743711963295937e-02</internalNodes>
          <leafValues>
            3.5096958279609680e-01 -1.2506894767284393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -4.3024960905313492e-03</internalNodes>
          <leafValues>
            -3.4020361304283142e-01 5.9854272753000259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 3.2631289213895798e-03</internalNodes>
          <leafValues>
            -1.2292016297578812e-01 2.2043906152248383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -1.9935214368160814e-05</internalNodes>
          <leafValues>
            1.2300924956798553e-01 -2.0336343348026276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 5.6072371080517769e-03</internalNodes>
          <leafValues>
            1.1125811189413071e-01 -2.5349944829940796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -6.7170793190598488e-03</internalNodes>
          <leafValues>
            1.6712008416652679e-01 -1.5557931363582611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 6.9197965785861015e-03</internalNodes>
          <leafValues>
            -8.9061066508293152e-02 2.5230726599693298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.2621371075510979e-02</internalNodes>
          <leafValues>
            2.2333113849163055e-01 -1.0506566613912582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -2.4377549998462200e-03</internalNodes>
          <leafValues>
            -3.8725191354751587e-01 6.0287680476903915e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 2.2277114912867546e-03</internalNodes>
          <leafValues>
            -1.8298788368701935e-01 1.3295519351959229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -6.6127002355642617e-05</internalNodes>
          <leafValues>
            1.2418415397405624e-01 -1.7592443525791168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -8.8472083210945129e-02</internalNodes>
          <leafValues>
            -3.6248812079429626e-01 5.3225409239530563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -3.1039636814966798e-04</internalNodes>
          <leafValues>
            1.4626680314540863e-01 -1.7023175954818726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 1.5951529145240784e-02</internalNodes>
          <leafValues>
            -1.2342811375856400e-01 1.7140886187553406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 3.3083627931773663e-03</internalNodes>
          <leafValues>
            -1.2406793236732483e-01 2.6729789376258850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 2.2739511914551258e-03</internalNodes>
          <leafValues>
            3.8830246776342392e-02 -5.0757098197937012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -4.9064627091865987e-05</internalNodes>
          <leafValues>
            1.2406962364912033e-01 -1.7227055132389069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 2.3764718789607286e-03</internalNodes>
          <leafValues>
            -1.1859291046857834e-01 1.7740744352340698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -6.6044008731842041e-01</internalNodes>
          <leafValues>
            3.2774475216865540e-01 -7.0181541144847870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 3.5747517831623554e-03</internalNodes>
          <leafValues>
            -9.6229262650012970e-02 2.3015160858631134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 8.8524364400655031e-05</internalNodes>
          <leafValues>
            -1.2935166060924530e-01 1.5821318328380585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 2.2041290067136288e-03</internalNodes>
          <leafValues>
            5.7794995605945587e-02 -2.9696932435035706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -1.0196307674050331e-02</internalNodes>
          <leafValues>
            3.5036805272102356e-01 -5.4603129625320435e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 4.1436153696849942e-04</internalNodes>
          <leafValues>
            -1.2751989066600800e-01 1.3468089699745178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -6.6296947188675404e-03</internalNodes>
          <leafValues>
            2.6517671346664429e-01 -6.8855024874210358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 1.4438590034842491e-02</internalNodes>
          <leafValues>
            -1.0708140581846237e-01 2.3658315837383270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -3.7672994658350945e-03</internalNodes>
          <leafValues>
            -3.0799332261085510e-01 5.7982511818408966e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 -1.1341691948473454e-02</internalNodes>
          <leafValues>
            2.0003607869148254e-01 -8.7107539176940918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -5.2085900679230690e-03</internalNodes>
          <leafValues>
            -4.9124974012374878e-01 3.1964324414730072e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 7.9893313348293304e-02</internalNodes>
          <leafValues>
            3.7629660218954086e-02 -4.5100623369216919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 5.1934495568275452e-03</internalNodes>
          <leafValues>
            -8.0744653940200806e-02 2.1686480939388275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 1.0101562365889549e-02</internalNodes>
          <leafValues>
            -6.6319838166236877e-02 2.6496148109436035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -4.9880822189152241e-05</internalNodes>
          <leafValues>
            1.1276189982891083e-01 -1.6183787584304810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.6728665679693222e-02</internalNodes>
          <leafValues>
            -7.8734886646270752e-01 1.9467839971184731e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 4.4804010540246964e-02</internalNodes>
          <leafValues>
            -1.3428863883018494e-01 1.3434654474258423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -1.0750247165560722e-03</internalNodes>
          <leafValues>
            1.7200748622417450e-01 -1.0792673379182816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 8.9995581656694412e-03</internalNodes>
          <leafValues>
            3.1261950731277466e-02 -6.3809508085250854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -3.5675697028636932e-02</internalNodes>
          <leafValues>
            -6.6175311803817749e-01 1.8783520907163620e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 2.2734126541763544e-03</internalNodes>
          <leafValues>
            -8.1956230103969574e-02 2.0635417103767395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -1.9693109206855297e-03</internalNodes>
          <leafValues>
            2.2892026603221893e-01 -7.0259422063827515e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 1.7683152109384537e-02</internalNodes>
          <leafValues>
            2.3693047463893890e-02 -7.2781413793563843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 2.1999226883053780e-03</internalNodes>
          <leafValues>
            -8.6075589060783386e-02 1.8830354511737823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -1.2860478460788727e-01</internalNodes>
          <leafValues>
            -6.3644093275070190e-01 2.9899422079324722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 3.0397837981581688e-03</internalNodes>
          <leafValues>
            -9.6962727606296539e-02 1.8490467965602875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -2.9226426035165787e-02</internalNodes>
          <leafValues>
            -5.5713647603988647e-01 3.2606568187475204e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -6.3096568919718266e-04</internalNodes>
          <leafValues>
            -3.4111890196800232e-01 4.4101592153310776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -6.3231326639652252e-02</internalNodes>
          <leafValues>
            -5.2789664268493652e-01 2.9614923521876335e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -2.2132168523967266e-03</internalNodes>
          <leafValues>
            1.8193532526493073e-01 -8.4849134087562561e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -2.2049557417631149e-02</internalNodes>
          <leafValues>
            -6.9669562578201294e-01 2.5732023641467094e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -3.8968417793512344e-03</internalNodes>
          <leafValues>
            3.1658965349197388e-01 -5.7639416307210922e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 -4.2332084849476814e-03</internalNodes>
          <leafValues>
            -2.5456634163856506e-01 6.5454557538032532e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 2.9971253126859665e-02</internalNodes>
          <leafValues>
            3.4324128180742264e-02 -4.4086033105850220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -1.0974081233143806e-02</internalNodes>
          <leafValues>
            1.6773843765258789e-01 -9.4518452882766724e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 6.1697401106357574e-03</internalNodes>
          <leafValues>
            -9.2599369585514069e-02 2.0226734876632690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 1.2969104573130608e-03</internalNodes>
          <leafValues>
            -1.0611952096223831e-01 1.4820162951946259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.7483937554061413e-03</internalNodes>
          <leafValues>
            -2.2383798658847809e-01 7.7329300343990326e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 4.4770628213882446e-02</internalNodes>
          <leafValues>
            6.3600473105907440e-02 -2.6321926712989807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 3.4556753234937787e-04</internalNodes>
          <leafValues>
            -1.1571203917264938e-01 1.6084878146648407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 4.0424317121505737e-03</internalNodes>
          <leafValues>
            3.7478350102901459e-02 -4.3941023945808411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 6.1473139794543386e-04</internalNodes>
          <leafValues>
            7.2306275367736816e-02 -1.9762288033962250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -1.2738617137074471e-02</internalNodes>
          <leafValues>
            2.2430241107940674e-01 -6.6911026835441589e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 -3.4915655851364136e-02</internalNodes>
          <leafValues>
            -3.5770478844642639e-01 4.4399406760931015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 -7.7548171393573284e-03</internalNodes>
          <leafValues>
            2.1078155934810638e-01 -7.7299945056438446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 5.4880725219845772e-03</internalNodes>
          <leafValues>
            -8.7693564593791962e-02 1.9257675111293793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -1.9223768264055252e-02</internalNodes>
          <leafValues>
            -5.8746629953384399e-01 2.3909388110041618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 -2.8400621376931667e-03</internalNodes>
          <leafValues>
            2.5386428833007812e-01 -7.7663853764533997e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -1.6710886266082525e-03</internalNodes>
          <leafValues>
            1.8754845857620239e-01 -8.4757953882217407e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -2.3151667846832424e-04</internalNodes>
          <leafValues>
            -1.5864671766757965e-01 8.9667521417140961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 1.2440242804586887e-02</internalNodes>
          <leafValues>
            -7.5050294399261475e-02 1.7879362404346466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -1.4343649148941040e-02</internalNodes>
          <leafValues>
            2.6221883296966553e-01 -6.2352966517210007e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 5.2399868145585060e-03</internalNodes>
          <leafValues>
            3.0696205794811249e-02 -4.8787081241607666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 3.2601491548120975e-03</internalNodes>
          <leafValues>
            -9.5888681709766388e-02 1.5487149357795715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 2.9190901666879654e-02</internalNodes>
          <leafValues>
            -9.5775894820690155e-02 1.5456223487854004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 2.7464151382446289e-02</internalNodes>
          <leafValues>
            3.2201394438743591e-02 -4.8123624920845032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 3.6190906539559364e-03</internalNodes>
          <leafValues>
            -8.8313005864620209e-02 1.5918019413948059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 -1.3190667331218719e-01</internalNodes>
          <leafValues>
            -4.1788086295127869e-01 3.5999774932861328e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -2.0963549613952637e-03</internalNodes>
          <leafValues>
            1.3463658094406128e-01 -1.0910976678133011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -3.0306228436529636e-03</internalNodes>
          <leafValues>
            1.5451517701148987e-01 -9.5848925411701202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 5.2796867676079273e-03</internalNodes>
          <leafValues>
            -1.0101791471242905e-01 1.8101944029331207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -3.1391719821840525e-03</internalNodes>
          <leafValues>
            -2.6654517650604248e-01 6.2949366867542267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -4.9383610486984253e-02</internalNodes>
          <leafValues>
            -7.7562272548675537e-01 1.6942799091339111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 -3.9048463106155396e-02</internalNodes>
          <leafValues>
            -6.4804816246032715e-01 1.7221396788954735e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 4.1923344135284424e-02</internalNodes>
          <leafValues>
            2.2442813962697983e-02 -5.6267189979553223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 6.0733556747436523e-03</internalNodes>
          <leafValues>
            -4.5973483473062515e-02 3.3004370331764221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -1.9260294735431671e-02</internalNodes>
          <leafValues>
            -6.5120446681976318e-01 2.4707952514290810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -2.9091391479596496e-04</internalNodes>
          <leafValues>
            9.6036769449710846e-02 -1.4080344140529633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -5.1998082548379898e-02</internalNodes>
          <leafValues>
            -4.8470774292945862e-01 3.2081969082355499e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 5.9086563996970654e-03</internalNodes>
          <leafValues>
            5.1438767462968826e-02 -2.7868604660034180e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1971854306757450e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 658 -4.1370514780282974e-02</internalNodes>
          <leafValues>
            3.6742585897445679e-01 -1.5071390569210052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -1.2973898090422153e-02</internalNodes>
          <leafValues>
            3.2011562585830688e-01 -1.2393581122159958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 -5.6225629523396492e-03</internalNodes>
          <leafValues>
            -2.9244768619537354e-01 1.1416912823915482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -5.9975835029035807e-05</internalNodes>
          <leafValues>
            9.3014940619468689e-02 -2.4848194420337677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -1.0576497763395309e-02</internalNodes>
          <leafValues>
            2.5374802947044373e-01 -7.9657077789306641e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 -8.2139642909169197e-03</internalNodes>
          <leafValues>
            3.1814143061637878e-01 -8.5980631411075592e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 6.3148757908493280e-04</internalNodes>
          <leafValues>
            -1.3761579990386963e-01 2.0244415104389191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -2.3297630250453949e-03</internalNodes>
          <leafValues>
            -3.5328775644302368e-01 7.8133091330528259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -9.1645140200853348e-03</internalNodes>
          <leafValues>
            2.4957476556301117e-01 -7.5241483747959137e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 4.6007893979549408e-03</internalNodes>
          <leafValues>
            -1.2714928388595581e-01 2.0658659934997559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -6.0978889465332031e-01</internalNodes>
          <leafValues>
            3.0398336052894592e-01 -5.7418890297412872e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -2.4559552548453212e-04</internalNodes>
          <leafValues>
            1.0736744105815887e-01 -2.0492687821388245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 1.0348357260227203e-02</internalNodes>
          <leafValues>
            -6.1660949140787125e-02 3.4941878914833069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 1.1546330526471138e-02</internalNodes>
          <leafValues>
            5.0394944846630096e-02 -4.9312016367912292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 1.0604324191808701e-01</internalNodes>
          <leafValues>
            3.2703477889299393e-02 -4.1401159763336182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 2.2193822078406811e-03</internalNodes>
          <leafValues>
            -8.0874837934970856e-02 2.0736441016197205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -2.5772878434509039e-03</internalNodes>
          <leafValues>
            1.6729950904846191e-01 -1.0897881537675858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 2.1439041011035442e-03</internalNodes>
          <leafValues>
            -8.4661833941936493e-02 2.0281633734703064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 1.4344954397529364e-03</internalNodes>
          <leafValues>
            6.1235364526510239e-02 -2.9265719652175903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 2.2243093699216843e-03</internalNodes>
          <leafValues>
            -9.6675269305706024e-02 2.0018430054187775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -2.7725700056180358e-04</internalNodes>
          <leafValues>
            1.4164125919342041e-01 -1.2859973311424255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -7.9840421676635742e-02</internalNodes>
          <leafValues>
            1.6867528855800629e-01 -1.1396510154008865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -1.4765509404242039e-03</internalNodes>
          <leafValues>
            2.1016284823417664e-01 -1.1288053542375565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 -5.7763527147471905e-03</internalNodes>
          <leafValues>
            -4.5219531655311584e-01 3.8639374077320099e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -1.0687075555324554e-02</internalNodes>
          <leafValues>
            2.0544698834419250e-01 -1.0534346848726273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 1.9844952039420605e-03</internalNodes>
          <leafValues>
            -9.1665327548980713e-02 2.1963508427143097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -5.8775104116648436e-04</internalNodes>
          <leafValues>
            9.1240882873535156e-02 -1.9845370948314667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 1.6770251095294952e-02</internalNodes>
          <leafValues>
            -1.4092807471752167e-01 1.2185378372669220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 2.6615913957357407e-03</internalNodes>
          <leafValues>
            -9.4828359782695770e-02 1.8642812967300415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -3.3032171428203583e-02</internalNodes>
          <leafValues>
            -5.7964885234832764e-01 3.4084793180227280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 9.1201318427920341e-03</internalNodes>
          <leafValues>
            2.6664391160011292e-02 -5.3973400592803955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -6.2370987143367529e-04</internalNodes>
          <leafValues>
            1.1258917301893234e-01 -1.5867526829242706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 2.6780240237712860e-02</internalNodes>
          <leafValues>
            8.8996313512325287e-02 -2.1404193341732025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -2.7958748862147331e-02</internalNodes>
          <leafValues>
            -8.0809164047241211e-01 1.9717469811439514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -1.1959721148014069e-01</internalNodes>
          <leafValues>
            -4.8265087604522705e-01 3.0562782660126686e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -1.8201384227722883e-03</internalNodes>
          <leafValues>
            -3.9526510238647461e-01 3.8351744413375854e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 3.8330717943608761e-03</internalNodes>
          <leafValues>
            -7.4451141059398651e-02 2.2845989465713501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 2.3978492245078087e-03</internalNodes>
          <leafValues>
            -8.0627761781215668e-02 2.0153570175170898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -1.0785587131977081e-02</internalNodes>
          <leafValues>
            1.7543350160121918e-01 -8.8342547416687012e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 1.0438578901812434e-03</internalNodes>
          <leafValues>
            -1.0724485665559769e-01 1.6368991136550903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -1.1104095727205276e-02</internalNodes>
          <leafValues>
            1.6172775626182556e-01 -9.4619654119014740e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -4.6136397123336792e-01</internalNodes>
          <leafValues>
            4.9662265181541443e-01 -3.7057697772979736e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 -3.2481335103511810e-02</internalNodes>
          <leafValues>
            -8.5319209098815918e-01 2.3589545860886574e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -2.1279878637869842e-05</internalNodes>
          <leafValues>
            1.1622343212366104e-01 -1.3434901833534241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -4.4847056269645691e-02</internalNodes>
          <leafValues>
            -7.4216490983963013e-01 2.2572951391339302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 2.4828929454088211e-03</internalNodes>
          <leafValues>
            -1.1109750717878342e-01 1.4332807064056396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -3.0980971641838551e-03</internalNodes>
          <leafValues>
            -4.4405859708786011e-01 3.7973318248987198e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -3.5148963797837496e-03</internalNodes>
          <leafValues>
            -2.8369250893592834e-01 4.7747891396284103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 -9.7409905865788460e-03</internalNodes>
          <leafValues>
            2.7558717131614685e-01 -5.4428007453680038e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -9.3754930421710014e-03</internalNodes>
          <leafValues>
            -4.8671630024909973e-01 3.1879622489213943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 2.9404261149466038e-03</internalNodes>
          <leafValues>
            -7.8925117850303650e-02 1.8549852073192596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 2.7176733128726482e-03</internalNodes>
          <leafValues>
            -9.4548873603343964e-02 1.7760601639747620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -4.4965013861656189e-02</internalNodes>
          <leafValues>
            -8.3373093605041504e-01 1.7945365980267525e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 3.2913422910496593e-04</internalNodes>
          <leafValues>
            -1.0937749594449997e-01 1.3970640301704407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -3.8321157917380333e-03</internalNodes>
          <leafValues>
            -2.4874860048294067e-01 5.9684865176677704e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -2.3110328242182732e-02</internalNodes>
          <leafValues>
            -7.5992137193679810e-01 2.2314399480819702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -3.0336263589560986e-03</internalNodes>
          <leafValues>
            1.9472759962081909e-01 -8.7028287351131439e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -3.4225436393171549e-03</internalNodes>
          <leafValues>
            -3.4087702631950378e-01 4.8864040523767471e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 1.5493905544281006e-01</internalNodes>
          <leafValues>
            -3.6069486290216446e-02 4.0565794706344604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 1.4406261965632439e-02</internalNodes>
          <leafValues>
            -9.7598560154438019e-02 1.6533152759075165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 -2.0989432232454419e-04</internalNodes>
          <leafValues>
            1.1571120470762253e-01 -1.7024376988410950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 4.1524232365190983e-03</internalNodes>
          <leafValues>
            -7.2046630084514618e-02 2.3355612158775330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 1.3264839071780443e-03</internalNodes>
          <leafValues>
            4.7032665461301804e-02 -3.2480958104133606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -8.4510166198015213e-03</internalNodes>
          <leafValues>
            3.0137464404106140e-01 -5.2595376968383789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -2.8332551941275597e-02</internalNodes>
          <leafValues>
            -6.2285619974136353e-01 2.6052314788103104e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -7.9805334098637104e-04</internalNodes>
          <leafValues>
            -1.7505075037479401e-01 7.6184988021850586e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -4.3505519628524780e-02</internalNodes>
          <leafValues>
            -4.9603417515754700e-01 3.0451189726591110e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -4.1081253439188004e-03</internalNodes>
          <leafValues>
            2.3181861639022827e-01 -6.6018164157867432e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -1.9217162844142877e-05</internalNodes>
          <leafValues>
            1.1050928384065628e-01 -1.2517501413822174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 9.7619332373142242e-03</internalNodes>
          <leafValues>
            -5.5871766060590744e-02 2.6092916727066040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 2.2161697968840599e-02</internalNodes>
          <leafValues>
            4.3712981045246124e-02 -3.4517279267311096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 1.3139490038156509e-02</internalNodes>
          <leafValues>
            2.0938064903020859e-02 -5.7756686210632324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 1.4166878536343575e-03</internalNodes>
          <leafValues>
            -8.9378096163272858e-02 1.5968583524227142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 8.2457158714532852e-04</internalNodes>
          <leafValues>
            6.1554878950119019e-02 -2.4894896149635315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 8.9271962642669678e-03</internalNodes>
          <leafValues>
            2.6474451646208763e-02 -5.3580379486083984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -3.6220005131326616e-04</internalNodes>
          <leafValues>
            1.1652823537588120e-01 -1.1741606146097183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 7.2712317109107971e-02</internalNodes>
          <leafValues>
            3.5227183252573013e-02 -4.7962385416030884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -4.2266950011253357e-02</internalNodes>
          <leafValues>
            -5.2300494909286499e-01 2.8269324451684952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 -8.0301582813262939e-02</internalNodes>
          <leafValues>
            -4.4087025523185730e-01 2.9140539467334747e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -1.2887679040431976e-02</internalNodes>
          <leafValues>
            3.6494350433349609e-01 -4.2127668857574463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -1.6003262251615524e-02</internalNodes>
          <leafValues>
            -5.3890764713287354e-01 2.9316311702132225e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -9.5451567322015762e-03</internalNodes>
          <leafValues>
            1.7140124738216400e-01 -9.4422906637191772e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 1.2492243200540543e-02</internalNodes>
          <leafValues>
            -5.5466093122959137e-02 2.7022916078567505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -5.2788350731134415e-03</internalNodes>
          <leafValues>
            1.4491797983646393e-01 -1.0729514062404633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 4.2430275678634644e-01</internalNodes>
          <leafValues>
            -3.6793343722820282e-02 3.9660623669624329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 -4.7688939957879484e-04</internalNodes>
          <leafValues>
            -2.2209176421165466e-01 6.6009864211082458e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 5.8605303056538105e-03</internalNodes>
          <leafValues>
            2.1043721586465836e-02 -6.0062551498413086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 9.9029522389173508e-03</internalNodes>
          <leafValues>
            2.5130461901426315e-02 -4.7541624307632446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -5.6575337657704949e-04</internalNodes>
          <leafValues>
            1.0735854506492615e-01 -1.2116781622171402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 -1.4285676181316376e-02</internalNodes>
          <leafValues>
            -1.5156671404838562e-01 8.8230021297931671e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 2.6163770235143602e-04</internalNodes>
          <leafValues>
            -1.1920480430126190e-01 1.2871479988098145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -3.8703426980646327e-05</internalNodes>
          <leafValues>
            8.9343473315238953e-02 -1.5011805295944214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -6.2230262905359268e-02</internalNodes>
          <leafValues>
            -5.5824720859527588e-01 2.2325251251459122e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -1.3454055786132812e-01</internalNodes>
          <leafValues>
            3.6489391326904297e-01 -3.7245515733957291e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -1.0307347774505615e-01</internalNodes>
          <leafValues>
            -4.0137922763824463e-01 4.4125869870185852e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 3.6223200149834156e-03</internalNodes>
          <leafValues>
            -6.7983552813529968e-02 1.9854559004306793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 4.7397799789905548e-03</internalNodes>
          <leafValues>
            -6.8296983838081360e-02 1.9105747342109680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -5.0559015944600105e-03</internalNodes>
          <leafValues>
            1.6711306571960449e-01 -8.9665859937667847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -8.5654333233833313e-02</internalNodes>
          <leafValues>
            -6.2561613321304321e-01 2.2540446370840073e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 1.7636807169765234e-03</internalNodes>
          <leafValues>
            -8.2076594233512878e-02 1.6603529453277588e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>66</maxWeakCount>
      <stageThreshold>-1.2615667413920164e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 750 -1.5278550982475281e-01</internalNodes>
          <leafValues>
            4.5331397652626038e-01 -1.5793022513389587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 5.6819844990968704e-02</internalNodes>
          <leafValues>
            -1.9009099900722504e-01 3.0831912159919739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 4.7970484592951834e-04</internalNodes>
          <leafValues>
            1.0574972629547119e-01 -3.8561183214187622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 -9.5744235441088676e-03</internalNodes>
          <leafValues>
            3.7706199288368225e-01 -1.0915160179138184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -5.7913865020964295e-05</internalNodes>
          <leafValues>
            1.4386244118213654e-01 -2.6586320996284485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 9.9763292819261551e-03</internalNodes>
          <leafValues>
            7.1607105433940887e-02 -4.8748037219047546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -1.0300176218152046e-02</internalNodes>
          <leafValues>
            -3.1765511631965637e-01 1.1737474799156189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -1.7641844227910042e-02</internalNodes>
          <leafValues>
            3.7188690900802612e-01 -1.0119059681892395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 3.7737607955932617e-02</internalNodes>
          <leafValues>
            -5.9679720550775528e-02 3.9879503846168518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 2.9848234262317419e-03</internalNodes>
          <leafValues>
            6.7278586328029633e-02 -4.7248011827468872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -2.0242858226993121e-05</internalNodes>
          <leafValues>
            1.2807306647300720e-01 -2.2769498825073242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 2.2131954319775105e-03</internalNodes>
          <leafValues>
            4.9160245805978775e-02 -4.5580896735191345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -2.7645628433674574e-03</internalNodes>
          <leafValues>
            -3.9841103553771973e-01 6.8831354379653931e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 5.8310935273766518e-03</internalNodes>
          <leafValues>
            -1.6544657945632935e-01 1.4927910268306732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 7.7905491925776005e-03</internalNodes>
          <leafValues>
            6.7475147545337677e-02 -3.4834054112434387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -3.5791349364444613e-04</internalNodes>
          <leafValues>
            1.5882672369480133e-01 -1.5723800659179688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 2.7126257773488760e-03</internalNodes>
          <leafValues>
            6.9445274770259857e-02 -3.1781935691833496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 5.6963935494422913e-03</internalNodes>
          <leafValues>
            9.4408094882965088e-02 -2.6374068856239319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -3.7771166535094380e-04</internalNodes>
          <leafValues>
            1.0661315172910690e-01 -1.9855383038520813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 1.9473452121019363e-02</internalNodes>
          <leafValues>
            -6.2107514590024948e-02 3.9281642436981201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 1.4595224056392908e-03</internalNodes>
          <leafValues>
            7.5901441276073456e-02 -2.8991332650184631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 9.7468178719282150e-03</internalNodes>
          <leafValues>
            -9.5330864191055298e-02 2.0834316313266754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 1.1674952693283558e-03</internalNodes>
          <leafValues>
            -1.1917288601398468e-01 2.2561661899089813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 3.0821175314486027e-03</internalNodes>
          <leafValues>
            -1.4590287208557129e-01 1.4616952836513519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -5.4189572110772133e-03</internalNodes>
          <leafValues>
            -3.5667288303375244e-01 6.0815405100584030e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 3.2164915464818478e-03</internalNodes>
          <leafValues>
            4.7567881643772125e-02 -4.1652518510818481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 1.1671402491629124e-02</internalNodes>
          <leafValues>
            -6.4171239733695984e-02 3.4445133805274963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 1.7184045165777206e-02</internalNodes>
          <leafValues>
            -5.9767730534076691e-02 3.1133258342742920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 1.5439339913427830e-02</internalNodes>
          <leafValues>
            -4.8663783818483353e-02 4.0625098347663879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -1.4328514225780964e-03</internalNodes>
          <leafValues>
            -5.2924293279647827e-01 3.8486097007989883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -1.1439254740253091e-03</internalNodes>
          <leafValues>
            -1.9602245092391968e-01 9.5015488564968109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 1.6019780188798904e-02</internalNodes>
          <leafValues>
            -7.1231245994567871e-02 3.1620910763740540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -3.0941870063543320e-02</internalNodes>
          <leafValues>
            6.2099236249923706e-01 -2.7160897850990295e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -1.8611583072924986e-05</internalNodes>
          <leafValues>
            1.1850091069936752e-01 -1.8020480871200562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -2.3674796102568507e-04</internalNodes>
          <leafValues>
            -2.1639426052570343e-01 1.1062202602624893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -2.5688734604045749e-04</internalNodes>
          <leafValues>
            -1.9384473562240601e-01 1.0295423120260239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 2.2121279034763575e-03</internalNodes>
          <leafValues>
            6.0677263885736465e-02 -3.1812930107116699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 1.2682195520028472e-03</internalNodes>
          <leafValues>
            -1.2811146676540375e-01 1.6384206712245941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 7.7641927637159824e-03</internalNodes>
          <leafValues>
            -9.0351954102516174e-02 2.3812602460384369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -1.7094306647777557e-02</internalNodes>
          <leafValues>
            2.3858121037483215e-01 -7.4791811406612396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 5.8079650625586510e-03</internalNodes>
          <leafValues>
            -4.7020442783832550e-02 3.9325347542762756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 2.1168967708945274e-02</internalNodes>
          <leafValues>
            4.6877320855855942e-02 -4.3155720829963684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 1.2449600547552109e-01</internalNodes>
          <leafValues>
            1.8761284649372101e-02 -8.3923268318176270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 9.8520312458276749e-03</internalNodes>
          <leafValues>
            -5.0552669912576675e-02 4.0102955698966980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 1.1979006230831146e-03</internalNodes>
          <leafValues>
            -1.0972788184881210e-01 2.0785205066204071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 -1.2766406871378422e-03</internalNodes>
          <leafValues>
            1.3690473139286041e-01 -1.3451236486434937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -1.6243755817413330e-02</internalNodes>
          <leafValues>
            2.0089209079742432e-01 -1.1558298021554947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 -5.4959349334239960e-02</internalNodes>
          <leafValues>
            -4.5425796508789062e-01 4.4565133750438690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 1.1946750432252884e-01</internalNodes>
          <leafValues>
            4.3121639639139175e-02 -3.8333648443222046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 1.6345854382961988e-03</internalNodes>
          <leafValues>
            4.6069461852312088e-02 -3.8306018710136414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 2.9067903757095337e-02</internalNodes>
          <leafValues>
            -4.4257208704948425e-02 4.3469110131263733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 4.5762350782752037e-03</internalNodes>
          <leafValues>
            4.0583398193120956e-02 -4.8257836699485779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 1.0264661163091660e-02</internalNodes>
          <leafValues>
            -6.0253098607063293e-02 2.9372140765190125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 2.5401303544640541e-02</internalNodes>
          <leafValues>
            4.1143190115690231e-02 -4.2789661884307861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 2.5504184886813164e-02</internalNodes>
          <leafValues>
            -6.3454739749431610e-02 2.9001060128211975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 3.0347318388521671e-03</internalNodes>
          <leafValues>
            6.9406129419803619e-02 -2.7669766545295715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 1.2290272861719131e-02</internalNodes>
          <leafValues>
            -6.0056407004594803e-02 3.1667754054069519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 1.5229098498821259e-01</internalNodes>
          <leafValues>
            2.9303006827831268e-02 -7.3453199863433838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -5.9947976842522621e-04</internalNodes>
          <leafValues>
            -3.2166290283203125e-01 5.2154261618852615e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 -2.8810231015086174e-04</internalNodes>
          <leafValues>
            1.3380947709083557e-01 -1.3861207664012909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 -4.6908813528716564e-03</internalNodes>
          <leafValues>
            1.6445542871952057e-01 -1.2152805179357529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 6.1903474852442741e-03</internalNodes>
          <leafValues>
            -8.4902189671993256e-02 2.3988276720046997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -3.8156383670866489e-03</internalNodes>
          <leafValues>
            1.7296856641769409e-01 -1.0238298773765564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 3.9438325911760330e-03</internalNodes>
          <leafValues>
            3.1234113499522209e-02 -4.8725706338882446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 -4.1789732873439789e-02</internalNodes>
          <leafValues>
            -7.1286362409591675e-01 2.2184129804372787e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 -3.9643622934818268e-02</internalNodes>
          <leafValues>
            -5.5553108453750610e-01 2.6677273213863373e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.1517372317612171e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 805 -8.9609120041131973e-03</internalNodes>
          <leafValues>
            5.2636283636093140e-01 -2.0444290339946747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 -2.5415956974029541e-02</internalNodes>
          <leafValues>
            2.8147989511489868e-01 -2.7162402868270874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 9.7490131156519055e-04</internalNodes>
          <leafValues>
            -2.1937182545661926e-01 3.7737464904785156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 1.7899117665365338e-03</internalNodes>
          <leafValues>
            -1.6081371903419495e-01 3.2173424959182739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 -5.7139381766319275e-02</internalNodes>
          <leafValues>
            2.8199747204780579e-01 -1.9576886296272278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 -1.3207176234573126e-03</internalNodes>
          <leafValues>
            3.8109457492828369e-01 -1.3644729554653168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 2.4694965686649084e-03</internalNodes>
          <leafValues>
            -9.3261964619159698e-02 4.2968666553497314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -6.2546528875827789e-02</internalNodes>
          <leafValues>
            3.8230311870574951e-01 -1.1948872357606888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 1.1280300095677376e-02</internalNodes>
          <leafValues>
            -8.4380999207496643e-02 4.6130612492561340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 8.2648299634456635e-02</internalNodes>
          <leafValues>
            7.4272982776165009e-02 -5.1331853866577148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 1.2461746484041214e-01</internalNodes>
          <leafValues>
            7.3416680097579956e-02 -5.6750142574310303e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 8.5330046713352203e-03</internalNodes>
          <leafValues>
            -1.2016516178846359e-01 3.6894494295120239e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 1.5633644070476294e-03</internalNodes>
          <leafValues>
            -9.1219842433929443e-02 3.6552128195762634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 -1.2642253935337067e-01</internalNodes>
          <leafValues>
            -7.0068573951721191e-01 4.6499338001012802e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -6.6521009430289268e-03</internalNodes>
          <leafValues>
            1.6621978580951691e-01 -1.9930078089237213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 2.4047899059951305e-03</internalNodes>
          <leafValues>
            -1.2418223172426224e-01 2.8549683094024658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 9.5087327063083649e-03</internalNodes>
          <leafValues>
            -7.4707821011543274e-02 3.3630102872848511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 5.5299624800682068e-03</internalNodes>
          <leafValues>
            -1.0305780917406082e-01 3.2791507244110107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 -4.5417465269565582e-02</internalNodes>
          <leafValues>
            -5.0526517629623413e-01 5.7747084647417068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 2.9627170879393816e-03</internalNodes>
          <leafValues>
            -1.1310795694589615e-01 2.3901115357875824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 -1.5650883316993713e-02</internalNodes>
          <leafValues>
            2.8294214606285095e-01 -1.3545382022857666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 9.5568560063838959e-02</internalNodes>
          <leafValues>
            6.6313572227954865e-02 -3.9676558971405029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 -1.7883008718490601e-01</internalNodes>
          <leafValues>
            -8.1831783056259155e-01 3.8853291422128677e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 6.5873172134160995e-03</internalNodes>
          <leafValues>
            3.9223138242959976e-02 -5.4849630594253540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -1.3030152022838593e-01</internalNodes>
          <leafValues>
            -7.0726305246353149e-01 3.2435081899166107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 -3.7817177362740040e-03</internalNodes>
          <leafValues>
            4.2191049456596375e-01 -6.8393394351005554e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 -8.3003547042608261e-03</internalNodes>
          <leafValues>
            -5.2232313156127930e-01 5.1297735422849655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 4.4052214361727238e-03</internalNodes>
          <leafValues>
            -6.2777429819107056e-02 3.8901856541633606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -1.9208274316042662e-03</internalNodes>
          <leafValues>
            1.5465742349624634e-01 -2.0326530933380127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 2.7972022071480751e-03</internalNodes>
          <leafValues>
            -9.2752702534198761e-02 2.8452172875404358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -8.3962172269821167e-02</internalNodes>
          <leafValues>
            2.3846539855003357e-01 -1.1896831542253494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 -3.5311850905418396e-01</internalNodes>
          <leafValues>
            -7.4639278650283813e-01 4.4123120605945587e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 5.2835666574537754e-03</internalNodes>
          <leafValues>
            -6.9032810628414154e-02 4.1617792844772339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 -1.5902963280677795e-01</internalNodes>
          <leafValues>
            -4.9639028310775757e-01 4.7413397580385208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 9.2887826031073928e-04</internalNodes>
          <leafValues>
            -1.5136624872684479e-01 1.8138790130615234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -1.4671003445982933e-02</internalNodes>
          <leafValues>
            4.4995057582855225e-01 -5.2983880043029785e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 -6.5759308636188507e-03</internalNodes>
          <leafValues>
            5.3029954433441162e-01 -3.8274660706520081e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>62</maxWeakCount>
      <stageThreshold>-1.2043032776564360e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 842 1.4105274342000484e-02</internalNodes>
          <leafValues>
            -2.4280378222465515e-01 3.2038271427154541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.7796404659748077e-02</internalNodes>
          <leafValues>
            4.0138044953346252e-01 -1.3422477245330811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 -8.5655301809310913e-03</internalNodes>
          <leafValues>
            3.9904573559761047e-01 -9.8347663879394531e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 8.0378688871860504e-03</internalNodes>
          <leafValues>
            -1.6596108675003052e-01 3.1389141082763672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.4765542000532150e-02</internalNodes>
          <leafValues>
            3.2545146346092224e-01 -9.2390008270740509e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 5.5390922352671623e-03</internalNodes>
          <leafValues>
            -1.0639821738004684e-01 3.5258525609970093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 -2.6288829743862152e-02</internalNodes>
          <leafValues>
            4.7390931844711304e-01 -4.3924655765295029e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 -2.9398846626281738e-01</internalNodes>
          <leafValues>
            4.9758130311965942e-01 -6.4584709703922272e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 7.0816446095705032e-03</internalNodes>
          <leafValues>
            -1.0323021560907364e-01 3.3104524016380310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 -2.9999621212482452e-02</internalNodes>
          <leafValues>
            4.4076064229011536e-01 -3.8133833557367325e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 -5.8543682098388672e-02</internalNodes>
          <leafValues>
            -5.0165885686874390e-01 9.0948842465877533e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 -1.1967715807259083e-02</internalNodes>
          <leafValues>
            3.1976395845413208e-01 -1.4261034131050110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 7.8379566548392177e-04</internalNodes>
          <leafValues>
            9.2798553407192230e-02 -3.1049892306327820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 -2.5975611060857773e-04</internalNodes>
          <leafValues>
            -2.7879208326339722e-01 1.0218539088964462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 1.0475272312760353e-02</internalNodes>
          <leafValues>
            -8.0562092363834381e-02 3.9371392130851746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 1.2084119021892548e-02</internalNodes>
          <leafValues>
            6.5672464668750763e-02 -4.5051142573356628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 6.2028747051954269e-03</internalNodes>
          <leafValues>
            -1.2187000364065170e-01 2.3934280872344971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 7.8505203127861023e-03</internalNodes>
          <leafValues>
            -8.8732264935970306e-02 3.2797178626060486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 9.3679726123809814e-03</internalNodes>
          <leafValues>
            -6.0406386852264404e-02 3.8728418946266174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 3.3817351795732975e-03</internalNodes>
          <leafValues>
            1.0111935436725616e-01 -2.5579106807708740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -2.2500322302221321e-05</internalNodes>
          <leafValues>
            1.1450819671154022e-01 -2.1753032505512238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 -7.0073083043098450e-02</internalNodes>
          <leafValues>
            -5.0694584846496582e-01 4.6802833676338196e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 -4.4276140630245209e-02</internalNodes>
          <leafValues>
            -6.5362942218780518e-01 2.8795069083571434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 2.5812628865242004e-01</internalNodes>
          <leafValues>
            -5.3437877446413040e-02 4.7397285699844360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 6.8415021523833275e-03</internalNodes>
          <leafValues>
            5.5864900350570679e-02 -4.2317610979080200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 -1.3896317221224308e-02</internalNodes>
          <leafValues>
            3.5358813405036926e-01 -7.6762393116950989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 6.7872200161218643e-03</internalNodes>
          <leafValues>
            -8.7905950844287872e-02 3.1145396828651428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 2.6168391108512878e-02</internalNodes>
          <leafValues>
            -1.3084004819393158e-01 1.5303935110569000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 -4.8395735211670399e-03</internalNodes>
          <leafValues>
            2.6989489793777466e-01 -9.8668545484542847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 -3.3573522232472897e-03</internalNodes>
          <leafValues>
            1.3010333478450775e-01 -1.6693398356437683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 8.1280723214149475e-02</internalNodes>
          <leafValues>
            -3.5060424357652664e-02 6.6187417507171631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 -1.0115135461091995e-02</internalNodes>
          <leafValues>
            -3.5043779015541077e-01 7.5521945953369141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 -2.4184015273931436e-05</internalNodes>
          <leafValues>
            1.0606613755226135e-01 -1.9278876483440399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 -3.1490541994571686e-02</internalNodes>
          <leafValues>
            -3.7021756172180176e-01 5.6898176670074463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 -5.2766455337405205e-04</internalNodes>
          <leafValues>
            -2.6262882351875305e-01 7.9445205628871918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 -4.5214124023914337e-02</internalNodes>
          <leafValues>
            2.0752772688865662e-01 -1.0603624582290649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 -5.2347197197377682e-03</internalNodes>
          <leafValues>
            -4.1351726651191711e-01 5.3290903568267822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 7.4157062917947769e-03</internalNodes>
          <leafValues>
            -5.8240205049514771e-02 3.9305517077445984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 -2.4059027782641351e-04</internalNodes>
          <leafValues>
            -1.6709816455841064e-01 1.2058768421411514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 877 9.7224721685051918e-03</internalNodes>
          <leafValues>
            -6.4639970660209656e-02 3.1772881746292114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 878 -7.2012692689895630e-03</internalNodes>
          <leafValues>
            -3.9753356575965881e-01 5.2135687321424484e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 1.2064939364790916e-03</internalNodes>
          <leafValues>
            6.4255505800247192e-02 -2.8374984860420227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 1.2055037077516317e-03</internalNodes>
          <leafValues>
            -9.0256772935390472e-02 2.1697053313255310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 -8.3453757688403130e-03</internalNodes>
          <leafValues>
            -4.3800279498100281e-01 4.8686049878597260e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 1.4621479436755180e-02</internalNodes>
          <leafValues>
            -5.8118011802434921e-02 3.5921543836593628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 -1.4151698909699917e-02</internalNodes>
          <leafValues>
            2.3074178397655487e-01 -8.7629012763500214e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 8.3824144676327705e-03</internalNodes>
          <leafValues>
            5.9775769710540771e-02 -3.8526985049247742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 883 6.3347518444061279e-03</internalNodes>
          <leafValues>
            -7.5332142412662506e-02 3.0312702059745789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 -1.9331166986376047e-03</internalNodes>
          <leafValues>
            -3.8610178232192993e-01 5.9269741177558899e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 -1.3078510761260986e-01</internalNodes>
          <leafValues>
            -5.4761660099029541e-01 2.9307235032320023e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 6.4647113904356956e-03</internalNodes>
          <leafValues>
            1.8599173054099083e-02 -7.6992678642272949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 1.1024573817849159e-02</internalNodes>
          <leafValues>
            -5.3781051188707352e-02 3.6011534929275513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 -1.5005823969841003e-01</internalNodes>
          <leafValues>
            1.8049871921539307e-01 -1.1400489509105682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 8.1410584971308708e-03</internalNodes>
          <leafValues>
            -2.1703495085239410e-01 1.0446622967720032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 2.9349705576896667e-01</internalNodes>
          <leafValues>
            -3.4153539687395096e-02 5.7654607295989990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 1.5603562816977501e-02</internalNodes>
          <leafValues>
            -3.8410671055316925e-02 4.3207544088363647e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 1.9797112327069044e-04</internalNodes>
          <leafValues>
            8.9207269251346588e-02 -2.2072482109069824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1.0611768084345385e-04</internalNodes>
          <leafValues>
            -1.7673741281032562e-01 1.0757990181446075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 -4.9676760099828243e-03</internalNodes>
          <leafValues>
            4.0695130825042725e-01 -4.4594854116439819e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 5.0697582773864269e-03</internalNodes>
          <leafValues>
            4.1755843907594681e-02 -4.6479937434196472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 5.1872327923774719e-02</internalNodes>
          <leafValues>
            5.4495900869369507e-02 -3.0457329750061035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 7.4258390814065933e-03</internalNodes>
          <leafValues>
            -7.0361636579036713e-02 3.0320405960083008e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          9 0 10 12 -1.</_>
        <_>
          9 0 5 6 2.</_>
        <_>
          14 6 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 15 -1.</_>
        <_>
          3 2 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 5 6 -1.</_>
        <_>
          8 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 8 12 -1.</_>
        <_>
          5 5 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 13 -1.</_>
        <_>
          17 4 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 16 10 -1.</_>
        <_>
          8 5 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 16 7 -1.</_>
        <_>
          6 13 8 7 2.</_></rects>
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
          14 0 4 3 -1.</_>
        <_>
          13 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 20 -1.</_>
        <_>
          2 5 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 12 17 -1.</_>
        <_>
          14 3 6 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 1 -1.</_>
        <_>
          19 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 8 -1.</_>
        <_>
          3 1 2 4 2.</_>
        <_>
          5 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 10 -1.</_>
        <_>
          2 0 3 5 2.</_>
        <_>
          5 5 3 5 2.</_></rects>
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
          12 1 8 5 -1.</_>
        <_>
          16 1 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 6 5 -1.</_>
        <_>
          7 10 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 19 -1.</_>
        <_>
          4 1 4 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 7 -1.</_>
        <_>
          4 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 10 6 -1.</_>
        <_>
          10 12 5 3 2.</_>
        <_>
          15 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 4 -1.</_>
        <_>
          4 2 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 4 -1.</_>
        <_>
          10 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 16 -1.</_>
        <_>
          13 0 3 8 2.</_>
        <_>
          16 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 10 15 -1.</_>
        <_>
          15 5 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 16 8 -1.</_>
        <_>
          6 12 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 3 4 -1.</_>
        <_>
          16 12 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 4 -1.</_>
        <_>
          7 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 7 2 -1.</_>
        <_>
          10 2 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 2 6 -1.</_>
        <_>
          8 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 2 -1.</_>
        <_>
          5 2 10 2 2.</_></rects>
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
          11 6 4 12 -1.</_>
        <_>
          13 6 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 20 5 -1.</_>
        <_>
          5 14 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 10 -1.</_>
        <_>
          8 5 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 10 4 -1.</_>
        <_>
          4 5 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 4 3 -1.</_>
        <_>
          6 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 17 -1.</_>
        <_>
          4 1 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 5 4 -1.</_>
        <_>
          8 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 7 -1.</_>
        <_>
          7 0 2 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 2 8 16 -1.</_>
        <_>
          16 2 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 4 8 -1.</_>
        <_>
          16 6 2 8 2.</_></rects>
      <tilted>0</tilted></_>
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
          5 0 10 6 -1.</_>
        <_>
          5 2 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 3 2 -1.</_>
        <_>
          17 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 13 4 -1.</_>
        <_>
          4 7 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 3 1 -1.</_>
        <_>
          17 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          1 15 18 4 -1.</_>
        <_>
          7 15 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 14 -1.</_>
        <_>
          6 7 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 5 -1.</_>
        <_>
          5 0 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 8 13 -1.</_>
        <_>
          14 4 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 5 -1.</_>
        <_>
          5 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 18 4 -1.</_>
        <_>
          7 16 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 6 9 -1.</_>
        <_>
          17 6 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 5 6 -1.</_>
        <_>
          3 3 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 5 6 -1.</_>
        <_>
          5 3 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 12 15 -1.</_>
        <_>
          3 5 6 15 2.</_></rects>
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
          13 14 1 2 -1.</_>
        <_>
          13 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 4 1 -1.</_>
        <_>
          12 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 8 -1.</_>
        <_>
          12 0 4 4 2.</_>
        <_>
          16 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 2 -1.</_>
        <_>
          3 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 13 -1.</_>
        <_>
          3 2 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 16 6 -1.</_>
        <_>
          3 17 16 3 2.</_></rects>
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
          1 12 4 3 -1.</_>
        <_>
          1 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 2 1 -1.</_>
        <_>
          14 15 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 4 -1.</_>
        <_>
          7 1 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 5 -1.</_>
        <_>
          7 1 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 6 -1.</_>
        <_>
          16 10 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 1 10 4 -1.</_>
        <_>
          9 1 5 2 2.</_>
        <_>
          14 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 7 16 -1.</_>
        <_>
          6 9 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 4 -1.</_>
        <_>
          2 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 2 4 -1.</_>
        <_>
          7 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 6 -1.</_>
        <_>
          5 0 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 18 15 -1.</_>
        <_>
          7 5 6 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 2 -1.</_>
        <_>
          19 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 8 -1.</_>
        <_>
          11 0 3 4 2.</_>
        <_>
          14 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 8 13 -1.</_>
        <_>
          6 3 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 3 -1.</_>
        <_>
          18 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 11 18 -1.</_>
        <_>
          5 9 11 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 6 -1.</_>
        <_>
          6 0 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 2 -1.</_>
        <_>
          13 0 6 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          16 13 2 3 -1.</_>
        <_>
          15 14 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 4 -1.</_>
        <_>
          10 0 5 2 2.</_>
        <_>
          15 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 4 3 -1.</_>
        <_>
          0 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 4 -1.</_>
        <_>
          2 0 4 2 2.</_>
        <_>
          6 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 2 3 -1.</_>
        <_>
          15 13 2 1 3.</_></rects>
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
          4 0 1 4 -1.</_>
        <_>
          4 0 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 16 -1.</_>
        <_>
          17 1 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 10 4 -1.</_>
        <_>
          1 15 5 2 2.</_>
        <_>
          6 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 4 -1.</_>
        <_>
          7 1 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 11 4 4 -1.</_>
        <_>
          15 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 6 4 -1.</_>
        <_>
          4 10 6 2 2.</_></rects>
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
          0 19 20 1 -1.</_>
        <_>
          5 19 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 2 3 -1.</_>
        <_>
          6 13 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 4 -1.</_>
        <_>
          15 12 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 1 -1.</_>
        <_>
          18 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 0 5 10 -1.</_>
        <_>
          9 5 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 4 10 -1.</_>
        <_>
          3 10 2 5 2.</_>
        <_>
          5 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 14 -1.</_>
        <_>
          2 3 2 14 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 0 4 6 -1.</_>
        <_>
          8 1 2 6 2.</_></rects>
      <tilted>1</tilted></_>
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
          13 12 7 8 -1.</_>
        <_>
          13 16 7 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          15 11 1 3 -1.</_>
        <_>
          15 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 4 12 -1.</_>
        <_>
          13 8 2 6 2.</_>
        <_>
          15 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 1 4 -1.</_>
        <_>
          13 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 14 -1.</_>
        <_>
          0 4 10 7 2.</_>
        <_>
          10 11 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 4 10 -1.</_>
        <_>
          1 9 2 5 2.</_>
        <_>
          3 14 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 5 2 -1.</_>
        <_>
          15 13 5 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 12 1 2 -1.</_>
        <_>
          6 12 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 14 1 3 -1.</_>
        <_>
          14 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 16 1 2 -1.</_>
        <_>
          12 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 16 -1.</_>
        <_>
          3 2 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 5 3 -1.</_>
        <_>
          13 1 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 7 10 13 -1.</_>
        <_>
          5 7 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 6 14 -1.</_>
        <_>
          17 6 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 4 3 -1.</_>
        <_>
          16 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 12 4 -1.</_>
        <_>
          1 14 6 2 2.</_>
        <_>
          7 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 19 2 -1.</_>
        <_>
          1 1 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 1 2 -1.</_>
        <_>
          5 0 1 1 2.</_></rects>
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
          0 14 20 4 -1.</_>
        <_>
          0 14 10 2 2.</_>
        <_>
          10 16 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 6 -1.</_>
        <_>
          7 8 6 2 3.</_></rects>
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
          8 6 6 4 -1.</_>
        <_>
          8 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 5 4 -1.</_>
        <_>
          7 1 5 2 2.</_></rects>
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
          2 0 7 4 -1.</_>
        <_>
          2 2 7 2 2.</_></rects>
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
          13 10 2 1 -1.</_>
        <_>
          13 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 6 -1.</_>
        <_>
          3 8 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 1 4 -1.</_>
        <_>
          6 15 1 2 2.</_></rects>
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
          9 1 3 1 -1.</_>
        <_>
          10 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 1 4 -1.</_>
        <_>
          7 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 5 10 -1.</_>
        <_>
          6 15 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 2 2 -1.</_>
        <_>
          12 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 8 -1.</_>
        <_>
          4 0 2 4 2.</_>
        <_>
          6 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 20 -1.</_>
        <_>
          11 5 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 3 -1.</_>
        <_>
          10 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 3 -1.</_>
        <_>
          7 2 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 15 1 2 -1.</_>
        <_>
          7 15 1 1 2.</_></rects>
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
          7 9 5 6 -1.</_>
        <_>
          5 11 5 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 5 4 -1.</_>
        <_>
          4 12 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 20 -1.</_>
        <_>
          5 0 10 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 3 -1.</_>
        <_>
          7 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 2 12 -1.</_>
        <_>
          15 0 1 6 2.</_>
        <_>
          16 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 4 2 -1.</_>
        <_>
          6 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 5 -1.</_>
        <_>
          8 0 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 3 -1.</_>
        <_>
          5 12 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 1 1 18 -1.</_>
        <_>
          19 10 1 9 2.</_></rects>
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
          4 18 13 2 -1.</_>
        <_>
          4 19 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 2 -1.</_>
        <_>
          0 1 1 1 2.</_>
        <_>
          1 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 4 2 -1.</_>
        <_>
          14 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 8 -1.</_>
        <_>
          16 7 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 4 -1.</_>
        <_>
          14 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 3 -1.</_>
        <_>
          0 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 4 6 -1.</_>
        <_>
          12 14 2 3 2.</_>
        <_>
          14 17 2 3 2.</_></rects>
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
          6 12 2 6 -1.</_>
        <_>
          6 12 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 2 -1.</_>
        <_>
          4 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 2 2 -1.</_>
        <_>
          15 14 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 14 8 6 -1.</_>
        <_>
          11 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 2 -1.</_>
        <_>
          16 0 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 3 -1.</_>
        <_>
          14 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          5 0 12 18 -1.</_>
        <_>
          5 9 12 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 1 4 -1.</_>
        <_>
          7 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          14 2 6 9 -1.</_>
        <_>
          16 2 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 3 3 -1.</_>
        <_>
          16 13 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 9 1 6 -1.</_>
        <_>
          15 11 1 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          1 5 4 4 -1.</_>
        <_>
          2 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 19 4 -1.</_>
        <_>
          0 2 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 4 2 -1.</_>
        <_>
          7 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 4 6 -1.</_>
        <_>
          8 0 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 17 9 3 -1.</_>
        <_>
          13 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 5 -1.</_>
        <_>
          14 0 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 20 5 -1.</_>
        <_>
          5 15 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 4 2 -1.</_>
        <_>
          14 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 5 -1.</_>
        <_>
          7 1 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 16 8 4 -1.</_>
        <_>
          1 18 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 4 5 -1.</_>
        <_>
          16 12 2 5 2.</_></rects>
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
          15 12 4 2 -1.</_>
        <_>
          15 12 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 15 2 4 -1.</_>
        <_>
          6 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 4 8 -1.</_>
        <_>
          14 15 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 4 -1.</_>
        <_>
          6 2 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 8 -1.</_>
        <_>
          0 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 1 -1.</_>
        <_>
          7 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 10 4 3 -1.</_>
        <_>
          14 11 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 7 4 -1.</_>
        <_>
          7 9 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 4 -1.</_>
        <_>
          15 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 10 4 -1.</_>
        <_>
          5 7 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 10 -1.</_>
        <_>
          0 0 3 5 2.</_>
        <_>
          3 5 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 9 4 -1.</_>
        <_>
          5 5 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 8 -1.</_>
        <_>
          0 0 10 4 2.</_>
        <_>
          10 4 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 8 -1.</_>
        <_>
          0 2 10 4 2.</_>
        <_>
          10 6 10 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 2 2 -1.</_>
        <_>
          0 0 1 1 2.</_>
        <_>
          1 1 1 1 2.</_></rects>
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
          1 12 10 4 -1.</_>
        <_>
          1 12 5 2 2.</_>
        <_>
          6 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 4 12 -1.</_>
        <_>
          4 8 2 6 2.</_>
        <_>
          6 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 4 -1.</_>
        <_>
          6 13 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 18 -1.</_>
        <_>
          0 0 10 9 2.</_>
        <_>
          10 9 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 1 -1.</_>
        <_>
          17 1 2 1 2.</_></rects>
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
          14 1 3 1 -1.</_>
        <_>
          15 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 9 1 2 -1.</_>
        <_>
          7 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 9 6 8 -1.</_>
        <_>
          0 11 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 12 3 -1.</_>
        <_>
          7 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 7 6 -1.</_>
        <_>
          8 10 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 5 2 -1.</_>
        <_>
          12 13 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 15 2 4 -1.</_>
        <_>
          11 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 3 -1.</_>
        <_>
          7 4 8 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 18 8 2 -1.</_>
        <_>
          8 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 4 -1.</_>
        <_>
          8 8 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 5 -1.</_>
        <_>
          5 1 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 5 2 -1.</_>
        <_>
          3 13 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 14 2 2 -1.</_>
        <_>
          15 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 12 7 -1.</_>
        <_>
          11 13 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 7 2 -1.</_>
        <_>
          12 0 7 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 0 17 4 -1.</_>
        <_>
          0 2 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 9 6 -1.</_>
        <_>
          7 2 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 5 2 -1.</_>
        <_>
          4 11 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 3 -1.</_>
        <_>
          5 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 5 3 -1.</_>
        <_>
          14 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 3 3 -1.</_>
        <_>
          14 14 3 1 3.</_></rects>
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
          16 11 4 4 -1.</_>
        <_>
          17 12 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 10 1 6 -1.</_>
        <_>
          14 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 4 3 -1.</_>
        <_>
          2 15 4 1 3.</_></rects>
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
          12 7 6 13 -1.</_>
        <_>
          14 7 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 3 -1.</_>
        <_>
          16 12 2 3 2.</_></rects>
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
          3 0 2 3 -1.</_>
        <_>
          2 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 3 -1.</_>
        <_>
          2 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 6 -1.</_>
        <_>
          7 0 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 6 2 9 -1.</_>
        <_>
          3 6 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 15 9 -1.</_>
        <_>
          5 11 5 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 4 1 -1.</_>
        <_>
          6 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 12 8 -1.</_>
        <_>
          5 6 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 5 6 -1.</_>
        <_>
          8 7 5 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 12 4 8 -1.</_>
        <_>
          7 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 3 2 -1.</_>
        <_>
          9 18 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 3 4 -1.</_>
        <_>
          15 13 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 12 10 4 -1.</_>
        <_>
          10 12 5 2 2.</_>
        <_>
          15 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 1 4 -1.</_>
        <_>
          0 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 6 -1.</_>
        <_>
          5 2 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 3 -1.</_>
        <_>
          6 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 4 -1.</_>
        <_>
          0 1 5 2 2.</_>
        <_>
          5 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 2 2 -1.</_>
        <_>
          17 12 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 16 18 -1.</_>
        <_>
          6 0 8 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 6 -1.</_>
        <_>
          0 0 6 3 2.</_>
        <_>
          6 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 4 1 -1.</_>
        <_>
          12 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 4 2 -1.</_>
        <_>
          6 12 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 16 1 2 -1.</_>
        <_>
          13 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 5 4 -1.</_>
        <_>
          7 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 8 -1.</_>
        <_>
          1 5 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 3 2 -1.</_>
        <_>
          4 12 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 18 -1.</_>
        <_>
          17 2 3 18 2.</_></rects>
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
          0 11 20 9 -1.</_>
        <_>
          5 11 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 10 1 -1.</_>
        <_>
          6 18 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 1 4 -1.</_>
        <_>
          13 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 2 16 -1.</_>
        <_>
          18 12 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 3 -1.</_>
        <_>
          5 13 2 3 2.</_></rects>
      <tilted>1</tilted></_>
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
          7 0 3 3 -1.</_>
        <_>
          8 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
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
          17 0 2 2 -1.</_>
        <_>
          17 0 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 13 3 4 -1.</_>
        <_>
          16 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          5 0 2 3 -1.</_>
        <_>
          4 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 1 -1.</_>
        <_>
          4 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 2 -1.</_>
        <_>
          5 10 1 2 2.</_></rects>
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
          5 0 3 3 -1.</_>
        <_>
          4 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 3 -1.</_>
        <_>
          6 14 1 3 2.</_></rects>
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
          11 10 3 10 -1.</_>
        <_>
          11 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 2 2 -1.</_>
        <_>
          11 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 6 11 -1.</_>
        <_>
          4 9 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 2 2 -1.</_>
        <_>
          4 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 14 12 -1.</_>
        <_>
          5 10 14 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 6 -1.</_>
        <_>
          7 10 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 3 2 -1.</_>
        <_>
          14 14 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 7 3 4 -1.</_>
        <_>
          9 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 3 4 -1.</_>
        <_>
          9 8 3 2 2.</_></rects>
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
          0 9 20 6 -1.</_>
        <_>
          0 9 10 3 2.</_>
        <_>
          10 12 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 19 4 1 -1.</_>
        <_>
          13 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 12 1 -1.</_>
        <_>
          7 19 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 6 2 -1.</_>
        <_>
          6 12 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 6 -1.</_>
        <_>
          8 12 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 3 -1.</_>
        <_>
          6 1 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 4 -1.</_>
        <_>
          6 1 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 1 -1.</_>
        <_>
          14 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 13 4 3 -1.</_>
        <_>
          2 14 4 1 3.</_></rects>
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
          13 13 2 1 -1.</_>
        <_>
          14 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 4 10 -1.</_>
        <_>
          13 10 2 5 2.</_>
        <_>
          15 15 2 5 2.</_></rects>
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
          5 16 2 1 -1.</_>
        <_>
          6 16 1 1 2.</_></rects>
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
          10 12 6 2 -1.</_>
        <_>
          13 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 1 4 -1.</_>
        <_>
          16 8 1 2 2.</_></rects>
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
          14 3 6 16 -1.</_>
        <_>
          17 3 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 13 2 -1.</_>
        <_>
          4 1 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 10 4 -1.</_>
        <_>
          1 14 5 2 2.</_>
        <_>
          6 16 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 4 1 -1.</_>
        <_>
          7 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 5 6 -1.</_>
        <_>
          15 14 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 1 -1.</_>
        <_>
          9 0 9 1 2.</_></rects>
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
          18 0 2 4 -1.</_>
        <_>
          18 0 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 11 4 2 -1.</_>
        <_>
          6 11 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 18 -1.</_>
        <_>
          0 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 4 6 -1.</_>
        <_>
          6 10 2 6 2.</_></rects>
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
          7 0 12 4 -1.</_>
        <_>
          7 0 6 2 2.</_>
        <_>
          13 2 6 2 2.</_></rects>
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
          2 12 4 8 -1.</_>
        <_>
          2 12 2 4 2.</_>
        <_>
          4 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 10 -1.</_>
        <_>
          2 6 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 4 4 -1.</_>
        <_>
          9 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 6 4 -1.</_>
        <_>
          7 7 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 16 20 -1.</_>
        <_>
          6 0 8 20 2.</_></rects>
      <tilted>0</tilted></_>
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
          14 14 2 1 -1.</_>
        <_>
          15 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          16 14 3 2 -1.</_>
        <_>
          16 14 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 14 1 2 -1.</_>
        <_>
          18 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 1 6 -1.</_>
        <_>
          6 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 5 4 -1.</_>
        <_>
          4 11 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 4 -1.</_>
        <_>
          12 0 3 2 2.</_>
        <_>
          15 2 3 2 2.</_></rects>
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
          18 19 2 1 -1.</_>
        <_>
          19 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 2 8 -1.</_>
        <_>
          15 1 1 4 2.</_>
        <_>
          16 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 2 -1.</_>
        <_>
          7 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 1 8 -1.</_>
        <_>
          12 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 2 2 -1.</_>
        <_>
          11 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 1 -1.</_>
        <_>
          2 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 4 1 -1.</_>
        <_>
          11 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 3 3 -1.</_>
        <_>
          6 13 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 8 2 -1.</_>
        <_>
          11 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 6 1 -1.</_>
        <_>
          12 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 18 -1.</_>
        <_>
          13 0 1 18 3.</_></rects>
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
          12 5 2 2 -1.</_>
        <_>
          13 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 3 -1.</_>
        <_>
          7 9 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 12 9 -1.</_>
        <_>
          5 11 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 3 3 -1.</_>
        <_>
          4 13 1 3 3.</_></rects>
      <tilted>1</tilted></_>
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
          5 19 6 1 -1.</_>
        <_>
          7 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 8 18 -1.</_>
        <_>
          1 8 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 8 6 -1.</_>
        <_>
          2 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 8 20 -1.</_>
        <_>
          4 10 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 12 1 -1.</_>
        <_>
          5 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 19 -1.</_>
        <_>
          1 1 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 2 6 -1.</_>
        <_>
          14 12 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 3 4 -1.</_>
        <_>
          15 12 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 10 1 4 -1.</_>
        <_>
          17 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 6 4 -1.</_>
        <_>
          7 10 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 13 -1.</_>
        <_>
          18 2 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 6 -1.</_>
        <_>
          0 0 3 3 2.</_>
        <_>
          3 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 4 -1.</_>
        <_>
          10 0 3 2 2.</_>
        <_>
          13 2 3 2 2.</_></rects>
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
          5 14 2 1 -1.</_>
        <_>
          6 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 16 -1.</_>
        <_>
          19 8 1 8 2.</_></rects>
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
          15 0 2 3 -1.</_>
        <_>
          14 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 14 4 -1.</_>
        <_>
          0 12 7 2 2.</_>
        <_>
          7 14 7 2 2.</_></rects>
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
          4 0 3 4 -1.</_>
        <_>
          5 1 1 4 3.</_></rects>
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
          4 0 14 6 -1.</_>
        <_>
          4 2 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 16 -1.</_>
        <_>
          0 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 2 2 -1.</_>
        <_>
          15 15 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 8 18 12 -1.</_>
        <_>
          0 11 18 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 1 2 -1.</_>
        <_>
          7 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 12 -1.</_>
        <_>
          7 14 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 1 4 -1.</_>
        <_>
          6 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 4 4 -1.</_>
        <_>
          4 11 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 10 13 10 -1.</_>
        <_>
          7 15 13 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 5 3 -1.</_>
        <_>
          2 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 4 4 -1.</_>
        <_>
          8 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 2 3 -1.</_>
        <_>
          5 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 1 2 8 -1.</_>
        <_>
          3 1 1 4 2.</_>
        <_>
          4 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 3 4 -1.</_>
        <_>
          6 12 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 6 -1.</_>
        <_>
          1 1 3 3 2.</_>
        <_>
          4 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 20 -1.</_>
        <_>
          6 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 4 7 -1.</_>
        <_>
          15 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 3 8 -1.</_>
        <_>
          14 11 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 8 1 -1.</_>
        <_>
          12 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 19 6 1 -1.</_>
        <_>
          13 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 3 2 -1.</_>
        <_>
          9 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 6 -1.</_>
        <_>
          7 2 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 4 -1.</_>
        <_>
          0 0 6 2 2.</_>
        <_>
          6 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 6 2 -1.</_>
        <_>
          7 3 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 4 1 -1.</_>
        <_>
          13 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 20 6 -1.</_>
        <_>
          5 13 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 6 1 -1.</_>
        <_>
          6 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 4 10 -1.</_>
        <_>
          15 10 2 5 2.</_>
        <_>
          17 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 1 6 -1.</_>
        <_>
          15 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 9 1 -1.</_>
        <_>
          6 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 20 -1.</_>
        <_>
          5 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 5 -1.</_>
        <_>
          9 8 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 2 -1.</_>
        <_>
          9 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 2 1 -1.</_>
        <_>
          3 0 1 1 2.</_></rects>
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
          1 0 16 20 -1.</_>
        <_>
          1 10 16 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 16 4 -1.</_>
        <_>
          2 1 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 3 2 -1.</_>
        <_>
          15 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 2 3 -1.</_>
        <_>
          18 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 4 -1.</_>
        <_>
          7 8 2 2 2.</_>
        <_>
          9 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 4 8 -1.</_>
        <_>
          3 6 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 4 14 -1.</_>
        <_>
          3 5 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 18 -1.</_>
        <_>
          12 0 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 4 18 -1.</_>
        <_>
          9 0 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 4 -1.</_>
        <_>
          3 13 4 2 2.</_></rects>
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
          8 7 4 3 -1.</_>
        <_>
          8 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 6 2 -1.</_>
        <_>
          7 9 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 3 6 -1.</_>
        <_>
          12 11 3 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 12 4 8 -1.</_>
        <_>
          13 12 2 4 2.</_>
        <_>
          15 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 1 -1.</_>
        <_>
          5 2 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 1 4 -1.</_>
        <_>
          7 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 2 1 -1.</_>
        <_>
          7 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 2 5 -1.</_>
        <_>
          17 11 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 15 4 3 -1.</_>
        <_>
          3 16 4 1 3.</_></rects>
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
          0 0 10 5 -1.</_>
        <_>
          5 0 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 4 1 -1.</_>
        <_>
          6 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 10 -1.</_>
        <_>
          5 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 6 6 -1.</_>
        <_>
          13 15 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 8 4 -1.</_>
        <_>
          6 6 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 13 6 -1.</_>
        <_>
          4 6 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 2 12 -1.</_>
        <_>
          2 8 1 6 2.</_>
        <_>
          3 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 3 -1.</_>
        <_>
          0 15 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 2 4 -1.</_>
        <_>
          5 14 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 11 1 2 -1.</_>
        <_>
          16 11 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 15 8 5 -1.</_>
        <_>
          14 15 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 8 -1.</_>
        <_>
          7 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 7 6 -1.</_>
        <_>
          13 17 7 3 2.</_></rects>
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
          19 0 1 8 -1.</_>
        <_>
          19 4 1 4 2.</_></rects>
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
          4 0 2 4 -1.</_>
        <_>
          4 0 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 15 10 4 -1.</_>
        <_>
          8 15 5 2 2.</_>
        <_>
          13 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 4 4 -1.</_>
        <_>
          13 1 2 2 2.</_>
        <_>
          15 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 3 8 -1.</_>
        <_>
          8 16 3 4 2.</_></rects>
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
          7 16 1 2 -1.</_>
        <_>
          7 16 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 13 12 1 -1.</_>
        <_>
          4 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 5 4 -1.</_>
        <_>
          8 9 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 9 6 -1.</_>
        <_>
          7 9 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 10 10 -1.</_>
        <_>
          4 5 5 5 2.</_>
        <_>
          9 10 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 13 6 -1.</_>
        <_>
          5 2 13 2 3.</_></rects>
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
          13 12 2 2 -1.</_>
        <_>
          14 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 6 -1.</_>
        <_>
          7 5 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 3 12 -1.</_>
        <_>
          7 7 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 8 -1.</_>
        <_>
          0 2 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 18 -1.</_>
        <_>
          0 8 20 6 3.</_></rects>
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
          4 7 9 4 -1.</_>
        <_>
          4 8 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 11 8 -1.</_>
        <_>
          5 7 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 1 6 -1.</_>
        <_>
          13 11 1 3 2.</_></rects>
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
          0 15 12 4 -1.</_>
        <_>
          0 15 6 2 2.</_>
        <_>
          6 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 12 1 4 -1.</_>
        <_>
          6 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 7 9 -1.</_>
        <_>
          0 14 7 3 3.</_></rects>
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
          5 9 8 4 -1.</_>
        <_>
          5 10 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 6 -1.</_>
        <_>
          2 4 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 9 1 -1.</_>
        <_>
          8 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 6 1 -1.</_>
        <_>
          8 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 17 2 2 -1.</_>
        <_>
          18 17 1 1 2.</_>
        <_>
          19 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 17 1 2 -1.</_>
        <_>
          19 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 20 -1.</_>
        <_>
          16 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 6 9 -1.</_>
        <_>
          13 6 2 9 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 4 7 16 -1.</_>
        <_>
          13 8 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 20 12 -1.</_>
        <_>
          0 8 10 6 2.</_>
        <_>
          10 14 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 3 3 -1.</_>
        <_>
          13 12 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 8 12 -1.</_>
        <_>
          2 10 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 2 -1.</_>
        <_>
          8 11 1 2 2.</_></rects>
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
          8 3 3 1 -1.</_>
        <_>
          9 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 4 4 -1.</_>
        <_>
          16 10 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 12 2 3 -1.</_>
        <_>
          14 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 1 4 -1.</_>
        <_>
          15 13 1 2 2.</_></rects>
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
          6 11 3 3 -1.</_>
        <_>
          7 12 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 4 3 -1.</_>
        <_>
          8 13 4 1 3.</_></rects>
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
          0 16 20 4 -1.</_>
        <_>
          5 16 10 4 2.</_></rects>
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
          2 0 4 4 -1.</_>
        <_>
          2 0 2 2 2.</_>
        <_>
          4 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 2 3 -1.</_>
        <_>
          16 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 5 4 -1.</_>
        <_>
          7 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 4 4 -1.</_>
        <_>
          8 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 4 3 -1.</_>
        <_>
          14 15 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 7 3 -1.</_>
        <_>
          13 15 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 5 8 -1.</_>
        <_>
          8 5 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 6 -1.</_>
        <_>
          19 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          14 0 6 12 -1.</_>
        <_>
          16 2 2 12 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 10 4 6 -1.</_>
        <_>
          9 10 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 13 12 4 -1.</_>
        <_>
          7 13 6 2 2.</_>
        <_>
          13 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 2 2 1 -1.</_>
        <_>
          8 2 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 14 12 6 -1.</_>
        <_>
          7 14 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 2 2 -1.</_>
        <_>
          7 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 4 -1.</_>
        <_>
          0 1 1 2 2.</_>
        <_>
          1 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 1 4 -1.</_>
        <_>
          14 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 9 -1.</_>
        <_>
          12 0 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 6 -1.</_>
        <_>
          0 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 6 4 -1.</_>
        <_>
          1 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 2 2 -1.</_>
        <_>
          8 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 7 -1.</_>
        <_>
          9 5 2 7 2.</_></rects>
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
          5 7 12 8 -1.</_>
        <_>
          5 7 6 4 2.</_>
        <_>
          11 11 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 4 3 -1.</_>
        <_>
          6 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 9 2 -1.</_>
        <_>
          11 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 6 2 -1.</_>
        <_>
          9 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 2 1 -1.</_>
        <_>
          15 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 7 -1.</_>
        <_>
          5 0 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 3 3 -1.</_>
        <_>
          14 11 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 4 8 -1.</_>
        <_>
          12 12 2 4 2.</_>
        <_>
          14 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 3 2 -1.</_>
        <_>
          14 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 5 4 -1.</_>
        <_>
          8 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 4 -1.</_>
        <_>
          8 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 9 15 -1.</_>
        <_>
          9 10 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 2 1 -1.</_>
        <_>
          13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 6 5 -1.</_>
        <_>
          14 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 9 -1.</_>
        <_>
          0 3 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 8 6 -1.</_>
        <_>
          13 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 3 3 -1.</_>
        <_>
          5 8 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 3 3 -1.</_>
        <_>
          17 12 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 10 3 9 -1.</_>
        <_>
          13 10 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 2 3 -1.</_>
        <_>
          8 14 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 1 12 7 -1.</_>
        <_>
          7 1 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 6 -1.</_>
        <_>
          8 0 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 2 -1.</_>
        <_>
          4 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 14 -1.</_>
        <_>
          7 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 10 -1.</_>
        <_>
          4 10 1 5 2.</_>
        <_>
          5 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 2 4 -1.</_>
        <_>
          11 8 2 2 2.</_></rects>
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
          6 13 3 3 -1.</_>
        <_>
          7 14 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 4 2 -1.</_>
        <_>
          12 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 2 2 -1.</_>
        <_>
          5 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 6 5 12 -1.</_>
        <_>
          2 9 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 1 6 -1.</_>
        <_>
          14 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 3 3 -1.</_>
        <_>
          14 12 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 6 -1.</_>
        <_>
          8 2 10 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 10 6 4 -1.</_>
        <_>
          6 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 2 2 -1.</_>
        <_>
          4 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 2 4 -1.</_>
        <_>
          10 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 2 -1.</_>
        <_>
          18 2 1 1 2.</_>
        <_>
          19 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 3 10 -1.</_>
        <_>
          15 10 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 2 -1.</_>
        <_>
          2 0 3 1 2.</_>
        <_>
          5 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 3 10 -1.</_>
        <_>
          16 10 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 6 4 -1.</_>
        <_>
          5 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 12 7 -1.</_>
        <_>
          3 13 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 11 4 -1.</_>
        <_>
          2 6 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 3 9 -1.</_>
        <_>
          14 6 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 9 -1.</_>
        <_>
          3 0 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 4 14 -1.</_>
        <_>
          5 6 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 2 5 -1.</_>
        <_>
          18 12 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 16 -1.</_>
        <_>
          0 11 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 8 4 -1.</_>
        <_>
          7 6 8 2 2.</_></rects>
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
          0 4 1 16 -1.</_>
        <_>
          0 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 9 2 -1.</_>
        <_>
          14 3 3 2 3.</_></rects>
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
          2 18 18 2 -1.</_>
        <_>
          2 19 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 1 -1.</_>
        <_>
          13 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 5 14 -1.</_>
        <_>
          6 13 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 1 6 -1.</_>
        <_>
          5 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 7 10 -1.</_>
        <_>
          1 14 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 4 2 -1.</_>
        <_>
          5 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 1 2 -1.</_>
        <_>
          2 1 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          7 7 5 4 -1.</_>
        <_>
          7 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 7 3 -1.</_>
        <_>
          6 10 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 3 6 -1.</_>
        <_>
          14 14 1 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 4 3 -1.</_>
        <_>
          3 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 2 12 -1.</_>
        <_>
          6 8 1 6 2.</_>
        <_>
          7 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 4 1 -1.</_>
        <_>
          8 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 5 2 -1.</_>
        <_>
          7 2 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 10 4 -1.</_>
        <_>
          1 0 5 2 2.</_>
        <_>
          6 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 16 5 4 -1.</_>
        <_>
          15 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 1 3 -1.</_>
        <_>
          6 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 12 8 8 -1.</_>
        <_>
          1 16 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 6 3 -1.</_>
        <_>
          5 17 2 3 3.</_></rects>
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
          14 3 6 15 -1.</_>
        <_>
          17 3 3 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 3 4 -1.</_>
        <_>
          10 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 19 -1.</_>
        <_>
          6 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 6 1 -1.</_>
        <_>
          14 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 4 2 -1.</_>
        <_>
          4 1 2 1 2.</_>
        <_>
          6 2 2 1 2.</_></rects>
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
          6 3 3 2 -1.</_>
        <_>
          7 4 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 6 5 4 -1.</_>
        <_>
          8 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 19 -1.</_>
        <_>
          14 0 1 19 3.</_></rects>
      <tilted>0</tilted></_>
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
          13 7 6 12 -1.</_>
        <_>
          13 10 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 8 -1.</_>
        <_>
          10 2 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 20 -1.</_>
        <_>
          10 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 6 -1.</_>
        <_>
          9 6 1 3 2.</_>
        <_>
          10 9 1 3 2.</_></rects>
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
          17 8 3 6 -1.</_>
        <_>
          15 10 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 17 2 -1.</_>
        <_>
          0 1 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 6 4 -1.</_>
        <_>
          8 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 3 -1.</_>
        <_>
          8 14 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 8 4 -1.</_>
        <_>
          8 9 4 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 5 2 1 -1.</_>
        <_>
          6 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 1 2 -1.</_>
        <_>
          7 1 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 12 2 6 -1.</_>
        <_>
          18 12 1 3 2.</_>
        <_>
          19 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 19 -1.</_>
        <_>
          17 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 6 4 -1.</_>
        <_>
          6 11 2 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          1 10 4 8 -1.</_>
        <_>
          1 10 2 4 2.</_>
        <_>
          3 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 3 17 -1.</_>
        <_>
          9 2 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 4 8 -1.</_>
        <_>
          8 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 4 1 -1.</_>
        <_>
          11 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 3 1 -1.</_>
        <_>
          13 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 11 -1.</_>
        <_>
          16 4 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 3 1 -1.</_>
        <_>
          17 2 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 8 8 12 -1.</_>
        <_>
          12 8 4 6 2.</_>
        <_>
          16 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 8 4 -1.</_>
        <_>
          10 15 4 2 2.</_>
        <_>
          14 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 8 -1.</_>
        <_>
          9 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 14 8 -1.</_>
        <_>
          4 16 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 9 1 -1.</_>
        <_>
          4 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 3 6 -1.</_>
        <_>
          8 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 3 -1.</_>
        <_>
          8 13 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 13 -1.</_>
        <_>
          14 1 2 13 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 4 3 16 -1.</_>
        <_>
          4 4 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 8 8 -1.</_>
        <_>
          6 9 4 4 2.</_>
        <_>
          10 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 2 10 -1.</_>
        <_>
          10 5 1 5 2.</_>
        <_>
          11 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 3 15 -1.</_>
        <_>
          11 2 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 2 2 -1.</_>
        <_>
          13 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 8 3 -1.</_>
        <_>
          12 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 20 -1.</_>
        <_>
          18 0 1 10 2.</_>
        <_>
          19 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 1 -1.</_>
        <_>
          5 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 5 3 -1.</_>
        <_>
          3 12 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 18 -1.</_>
        <_>
          19 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 2 1 -1.</_>
        <_>
          15 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 4 -1.</_>
        <_>
          1 0 4 2 2.</_>
        <_>
          5 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 2 6 -1.</_>
        <_>
          6 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 4 1 -1.</_>
        <_>
          7 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 8 4 -1.</_>
        <_>
          6 6 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 11 4 -1.</_>
        <_>
          3 6 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 2 2 -1.</_>
        <_>
          10 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 3 3 -1.</_>
        <_>
          12 7 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 5 2 -1.</_>
        <_>
          15 12 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 10 -1.</_>
        <_>
          0 0 10 5 2.</_>
        <_>
          10 5 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 19 6 1 -1.</_>
        <_>
          11 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 19 8 1 -1.</_>
        <_>
          11 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 4 6 -1.</_>
        <_>
          15 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 2 3 -1.</_>
        <_>
          4 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 6 3 -1.</_>
        <_>
          7 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 1 4 -1.</_>
        <_>
          13 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 20 -1.</_>
        <_>
          0 5 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 1 4 -1.</_>
        <_>
          17 12 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 0 1 3 -1.</_>
        <_>
          7 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 4 -1.</_>
        <_>
          5 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 2 4 -1.</_>
        <_>
          11 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 6 -1.</_>
        <_>
          12 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 3 -1.</_>
        <_>
          14 0 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 9 3 -1.</_>
        <_>
          5 13 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 3 18 -1.</_>
        <_>
          15 2 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 4 -1.</_>
        <_>
          0 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 2 6 -1.</_>
        <_>
          6 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 4 6 -1.</_>
        <_>
          12 9 4 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 5 7 15 -1.</_>
        <_>
          13 10 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 4 -1.</_>
        <_>
          19 0 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 5 3 -1.</_>
        <_>
          8 11 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 14 4 -1.</_>
        <_>
          5 7 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 3 4 -1.</_>
        <_>
          6 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 19 -1.</_>
        <_>
          3 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 14 18 -1.</_>
        <_>
          8 2 7 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 16 1 -1.</_>
        <_>
          7 8 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 17 1 2 -1.</_>
        <_>
          12 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 3 19 -1.</_>
        <_>
          3 1 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 3 2 -1.</_>
        <_>
          1 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 8 2 -1.</_>
        <_>
          0 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 2 -1.</_>
        <_>
          5 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 6 -1.</_>
        <_>
          13 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 4 6 -1.</_>
        <_>
          3 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 7 -1.</_>
        <_>
          1 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 3 18 -1.</_>
        <_>
          5 2 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 2 1 -1.</_>
        <_>
          7 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 6 4 -1.</_>
        <_>
          14 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 18 -1.</_>
        <_>
          9 0 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 8 -1.</_>
        <_>
          8 0 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 4 -1.</_>
        <_>
          8 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 12 8 -1.</_>
        <_>
          10 12 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 18 4 -1.</_>
        <_>
          0 17 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 1 4 -1.</_>
        <_>
          6 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 3 3 -1.</_>
        <_>
          5 14 3 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 6 4 6 -1.</_>
        <_>
          7 6 2 3 2.</_>
        <_>
          9 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 3 -1.</_>
        <_>
          7 13 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 8 -1.</_>
        <_>
          6 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 2 -1.</_>
        <_>
          8 0 3 1 2.</_>
        <_>
          11 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 1 2 -1.</_>
        <_>
          8 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 9 4 -1.</_>
        <_>
          6 11 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 6 -1.</_>
        <_>
          14 12 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 18 6 2 -1.</_>
        <_>
          0 19 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 6 3 -1.</_>
        <_>
          8 14 6 1 3.</_></rects>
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
          16 5 2 2 -1.</_>
        <_>
          16 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 5 2 2 -1.</_>
        <_>
          14 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 12 3 -1.</_>
        <_>
          8 4 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 4 -1.</_>
        <_>
          14 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 6 9 -1.</_>
        <_>
          11 4 2 9 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 3 3 5 -1.</_>
        <_>
          14 4 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 13 -1.</_>
        <_>
          8 4 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 8 -1.</_>
        <_>
          7 0 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 6 3 -1.</_>
        <_>
          6 4 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 20 -1.</_>
        <_>
          5 0 8 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 3 1 -1.</_>
        <_>
          3 0 1 1 3.</_></rects>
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
          7 7 1 8 -1.</_>
        <_>
          7 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 2 12 -1.</_>
        <_>
          7 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 4 -1.</_>
        <_>
          8 12 2 2 2.</_></rects>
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
          12 2 6 9 -1.</_>
        <_>
          14 4 2 9 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 5 16 -1.</_>
        <_>
          7 8 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 7 16 -1.</_>
        <_>
          11 8 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 18 2 -1.</_>
        <_>
          0 14 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 12 3 -1.</_>
        <_>
          3 5 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 15 2 -1.</_>
        <_>
          0 4 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 12 6 -1.</_>
        <_>
          4 2 12 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 6 -1.</_>
        <_>
          4 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 3 -1.</_>
        <_>
          7 1 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 10 6 -1.</_>
        <_>
          15 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 2 12 -1.</_>
        <_>
          3 8 1 6 2.</_>
        <_>
          4 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 2 1 -1.</_>
        <_>
          14 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 14 -1.</_>
        <_>
          0 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 6 4 -1.</_>
        <_>
          7 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 11 6 -1.</_>
        <_>
          4 2 11 2 3.</_></rects>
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
          8 12 12 4 -1.</_>
        <_>
          8 12 6 2 2.</_>
        <_>
          14 14 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 6 1 -1.</_>
        <_>
          5 11 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 14 3 2 -1.</_>
        <_>
          3 15 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 2 4 -1.</_>
        <_>
          6 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 4 12 -1.</_>
        <_>
          3 8 2 6 2.</_>
        <_>
          5 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          11 0 8 4 -1.</_>
        <_>
          11 0 4 2 2.</_>
        <_>
          15 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 6 1 -1.</_>
        <_>
          7 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 19 2 -1.</_>
        <_>
          1 19 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 4 -1.</_>
        <_>
          5 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 19 9 1 -1.</_>
        <_>
          10 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 3 4 -1.</_>
        <_>
          12 7 1 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          5 13 3 3 -1.</_>
        <_>
          6 14 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 6 5 -1.</_>
        <_>
          4 15 2 5 3.</_></rects>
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
          13 13 1 3 -1.</_>
        <_>
          13 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 1 3 -1.</_>
        <_>
          5 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 3 1 -1.</_>
        <_>
          7 14 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 8 2 3 -1.</_>
        <_>
          5 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 7 -1.</_>
        <_>
          3 3 2 7 3.</_></rects>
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
          8 7 2 8 -1.</_>
        <_>
          8 7 1 4 2.</_>
        <_>
          9 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 10 3 6 -1.</_>
        <_>
          15 12 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 3 8 14 -1.</_>
        <_>
          10 3 4 14 2.</_></rects>
      <tilted>0</tilted></_>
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
          14 11 4 4 -1.</_>
        <_>
          15 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 4 2 -1.</_>
        <_>
          15 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 12 -1.</_>
        <_>
          14 7 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 6 -1.</_>
        <_>
          14 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 14 -1.</_>
        <_>
          0 6 10 7 2.</_>
        <_>
          10 13 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 1 -1.</_>
        <_>
          8 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 14 4 -1.</_>
        <_>
          5 1 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 8 4 -1.</_>
        <_>
          8 3 8 2 2.</_></rects>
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
          12 9 4 10 -1.</_>
        <_>
          12 9 2 5 2.</_>
        <_>
          14 14 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 3 -1.</_>
        <_>
          17 12 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 6 4 10 -1.</_>
        <_>
          9 6 2 5 2.</_>
        <_>
          11 11 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 5 -1.</_>
        <_>
          8 5 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 2 -1.</_>
        <_>
          0 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 3 2 -1.</_>
        <_>
          8 18 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 12 1 -1.</_>
        <_>
          12 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 6 3 -1.</_>
        <_>
          12 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 4 17 -1.</_>
        <_>
          12 3 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 1 3 -1.</_>
        <_>
          15 14 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 8 20 1 -1.</_>
        <_>
          10 8 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 6 2 -1.</_>
        <_>
          3 11 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 5 3 13 -1.</_>
        <_>
          16 5 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 5 -1.</_>
        <_>
          4 1 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 4 1 -1.</_>
        <_>
          7 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 3 5 -1.</_>
        <_>
          16 8 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 20 -1.</_>
        <_>
          13 5 6 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 2 2 -1.</_>
        <_>
          16 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 4 5 -1.</_>
        <_>
          4 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 2 -1.</_>
        <_>
          8 0 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 2 12 -1.</_>
        <_>
          4 3 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 20 10 -1.</_>
        <_>
          0 10 10 5 2.</_>
        <_>
          10 15 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 4 15 -1.</_>
        <_>
          9 9 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 12 -1.</_>
        <_>
          14 8 1 6 2.</_>
        <_>
          15 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 4 3 -1.</_>
        <_>
          13 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 7 16 -1.</_>
        <_>
          0 8 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 8 6 -1.</_>
        <_>
          1 12 4 3 2.</_>
        <_>
          5 15 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 4 5 -1.</_>
        <_>
          6 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 3 -1.</_>
        <_>
          5 2 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 3 3 3 -1.</_>
        <_>
          6 4 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 6 10 10 -1.</_>
        <_>
          5 6 5 5 2.</_>
        <_>
          10 11 5 5 2.</_></rects>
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
          15 0 4 4 -1.</_>
        <_>
          14 1 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 15 -1.</_>
        <_>
          6 5 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 8 12 -1.</_>
        <_>
          7 6 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 9 2 -1.</_>
        <_>
          0 15 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 18 3 -1.</_>
        <_>
          8 9 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 3 -1.</_>
        <_>
          9 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          18 11 2 2 -1.</_>
        <_>
          18 11 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 14 12 1 -1.</_>
        <_>
          11 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 4 7 -1.</_>
        <_>
          14 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 11 20 -1.</_>
        <_>
          1 5 11 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 14 20 -1.</_>
        <_>
          6 5 14 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 2 2 -1.</_>
        <_>
          5 15 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 8 18 12 -1.</_>
        <_>
          0 8 9 6 2.</_>
        <_>
          9 14 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 6 2 -1.</_>
        <_>
          0 16 6 1 2.</_></rects>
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
          9 7 2 8 -1.</_>
        <_>
          9 7 1 4 2.</_>
        <_>
          10 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 5 8 -1.</_>
        <_>
          14 16 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 10 -1.</_>
        <_>
          3 9 1 5 2.</_>
        <_>
          4 14 1 5 2.</_></rects>
      <tilted>0</tilted></_>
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
          14 1 4 3 -1.</_>
        <_>
          13 2 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 13 18 7 -1.</_>
        <_>
          7 13 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 7 3 -1.</_>
        <_>
          12 1 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 5 -1.</_>
        <_>
          9 1 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 5 8 -1.</_>
        <_>
          0 7 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 13 -1.</_>
        <_>
          1 2 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 4 -1.</_>
        <_>
          19 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 1 2 -1.</_>
        <_>
          19 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 5 3 -1.</_>
        <_>
          12 4 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 6 -1.</_>
        <_>
          6 11 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 15 -1.</_>
        <_>
          1 2 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 3 3 -1.</_>
        <_>
          10 5 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 8 2 12 -1.</_>
        <_>
          16 8 1 6 2.</_>
        <_>
          17 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 1 10 -1.</_>
        <_>
          19 14 1 5 2.</_></rects>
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
          0 0 20 6 -1.</_>
        <_>
          0 0 10 3 2.</_>
        <_>
          10 3 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 7 -1.</_>
        <_>
          8 0 4 7 2.</_></rects>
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
          1 12 4 8 -1.</_>
        <_>
          1 12 2 4 2.</_>
        <_>
          3 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 3 4 -1.</_>
        <_>
          4 13 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 1 5 12 -1.</_>
        <_>
          8 7 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 5 4 -1.</_>
        <_>
          8 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 7 4 -1.</_>
        <_>
          13 3 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 2 -1.</_>
        <_>
          8 0 6 2 3.</_></rects>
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
          11 14 1 2 -1.</_>
        <_>
          11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 8 -1.</_>
        <_>
          9 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 3 1 -1.</_>
        <_>
          11 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 16 -1.</_>
        <_>
          3 2 2 16 3.</_></rects>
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
          17 10 2 10 -1.</_>
        <_>
          17 10 1 5 2.</_>
        <_>
          18 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 3 3 -1.</_>
        <_>
          8 12 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 3 3 -1.</_>
        <_>
          9 6 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 3 2 3 -1.</_>
        <_>
          4 4 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 11 2 3 -1.</_>
        <_>
          15 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 4 2 -1.</_>
        <_>
          3 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 3 -1.</_>
        <_>
          7 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 4 4 12 -1.</_>
        <_>
          15 4 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 4 8 -1.</_>
        <_>
          15 8 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 8 18 -1.</_>
        <_>
          10 2 4 9 2.</_>
        <_>
          14 11 4 9 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 2 3 4 -1.</_>
        <_>
          9 3 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 7 -1.</_>
        <_>
          6 0 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 12 5 -1.</_>
        <_>
          7 8 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 14 -1.</_>
        <_>
          14 0 6 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 3 3 5 -1.</_>
        <_>
          10 4 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 3 -1.</_>
        <_>
          10 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 3 3 -1.</_>
        <_>
          14 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 8 16 -1.</_>
        <_>
          7 4 4 8 2.</_>
        <_>
          11 12 4 8 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
