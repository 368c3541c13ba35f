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
    <mode>CORE</mode></featureParams>
  <stageNum>20</stageNum>
  <stages>
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-1.6089546680450439e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -4.1874229907989502e-02</internalNodes>
          <leafValues>
            7.5186568498611450e-01 -5.0543481111526489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 9.6069527789950371e-03</internalNodes>
          <leafValues>
            -3.2824385166168213e-01 6.4141905307769775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -2.2710377350449562e-02</internalNodes>
          <leafValues>
            6.0384023189544678e-01 -3.6571466922760010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -4.8060186207294464e-02</internalNodes>
          <leafValues>
            7.2073107957839966e-01 -3.4694713354110718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1.7560753971338272e-02</internalNodes>
          <leafValues>
            -3.1454351544380188e-01 6.0657089948654175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.7974901944398880e-02</internalNodes>
          <leafValues>
            6.0201668739318848e-01 -2.3450416326522827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.6755466349422932e-03</internalNodes>
          <leafValues>
            3.7441441416740417e-01 -4.1228365898132324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 2.4708766490221024e-02</internalNodes>
          <leafValues>
            -1.6896107792854309e-01 6.5128719806671143e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.5045978575944901e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 8 -5.0252970308065414e-02</internalNodes>
          <leafValues>
            6.1088263988494873e-01 -3.9904940128326416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.0243322700262070e-02</internalNodes>
          <leafValues>
            -2.7264511585235596e-01 5.3765106201171875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -8.9324917644262314e-04</internalNodes>
          <leafValues>
            2.7067202329635620e-01 -5.4105776548385620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 3.0842311680316925e-02</internalNodes>
          <leafValues>
            -2.1940842270851135e-01 5.6940251588821411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.0936774313449860e-02</internalNodes>
          <leafValues>
            4.3485599756240845e-01 -2.4067713320255280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 1.3591009192168713e-02</internalNodes>
          <leafValues>
            -2.6025265455245972e-01 4.5318430662155151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -2.2279929369688034e-02</internalNodes>
          <leafValues>
            5.3498488664627075e-01 -1.7984655499458313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 3.0957249924540520e-02</internalNodes>
          <leafValues>
            -1.5211109817028046e-01 5.7682436704635620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -8.6546421516686678e-04</internalNodes>
          <leafValues>
            -6.4304620027542114e-01 1.4965218305587769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -5.5148072540760040e-02</internalNodes>
          <leafValues>
            5.1109915971755981e-01 -1.6918216645717621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -9.4111524522304535e-03</internalNodes>
          <leafValues>
            2.7665910124778748e-01 -3.9809462428092957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 5.3456670138984919e-04</internalNodes>
          <leafValues>
            1.5209022164344788e-01 -5.7138621807098389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -5.2248046267777681e-04</internalNodes>
          <leafValues>
            -5.1766496896743774e-01 1.2456180155277252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 3.0032051727175713e-02</internalNodes>
          <leafValues>
            -1.6416151821613312e-01 4.6293279528617859e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.4903184399008751e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 22 1.3417218811810017e-02</internalNodes>
          <leafValues>
            -3.8410180807113647e-01 5.7405674457550049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 3.7838816642761230e-02</internalNodes>
          <leafValues>
            -2.8773599863052368e-01 4.8244953155517578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 4.3001282028853893e-03</internalNodes>
          <leafValues>
            -2.7317541837692261e-01 4.3816551566123962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.7516640582471155e-05</internalNodes>
          <leafValues>
            1.6598223149776459e-01 -5.2146297693252563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -5.5822920985519886e-03</internalNodes>
          <leafValues>
            2.5949636101722717e-01 -3.3929121494293213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -5.8495029807090759e-02</internalNodes>
          <leafValues>
            4.9864697456359863e-01 -2.3560154438018799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 4.1334293782711029e-03</internalNodes>
          <leafValues>
            -2.4561013281345367e-01 3.6106199026107788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.9110803306102753e-01</internalNodes>
          <leafValues>
            5.6213140487670898e-01 -1.6588464379310608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -9.8066926002502441e-03</internalNodes>
          <leafValues>
            3.8782462477684021e-01 -2.5425049662590027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -1.9003087072633207e-04</internalNodes>
          <leafValues>
            2.0654956996440887e-01 -3.5936769843101501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 2.5654340162873268e-02</internalNodes>
          <leafValues>
            -2.0692886412143707e-01 3.6132404208183289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.8264479876961559e-05</internalNodes>
          <leafValues>
            2.0593248307704926e-01 -3.2202276587486267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -3.5317507572472095e-03</internalNodes>
          <leafValues>
            -6.4027112722396851e-01 7.8223429620265961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 1.1254416313022375e-03</internalNodes>
          <leafValues>
            -2.1995732188224792e-01 2.4857009947299957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -4.3372198706492782e-04</internalNodes>
          <leafValues>
            2.2637276351451874e-01 -2.5620481371879578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -2.8721723705530167e-02</internalNodes>
          <leafValues>
            3.2274687290191650e-01 -2.1258918941020966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.4738021194934845e-02</internalNodes>
          <leafValues>
            -1.3760662078857422e-01 5.0786113739013672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 4.5903660356998444e-02</internalNodes>
          <leafValues>
            -1.4573703706264496e-01 4.2098522186279297e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.3166359215974808e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 40 -3.7521295249462128e-02</internalNodes>
          <leafValues>
            4.7979798913002014e-01 -3.8548243045806885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 3.0311863869428635e-02</internalNodes>
          <leafValues>
            -2.6786416769027710e-01 4.3462193012237549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -1.4749916270375252e-02</internalNodes>
          <leafValues>
            4.4143283367156982e-01 -1.9860243797302246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -2.3273044824600220e-01</internalNodes>
          <leafValues>
            5.5058360099792480e-01 -2.2477670013904572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -1.5644868835806847e-03</internalNodes>
          <leafValues>
            2.3233754932880402e-01 -3.8754639029502869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.4340091496706009e-02</internalNodes>
          <leafValues>
            3.0965045094490051e-01 -2.3638148605823517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -5.0848968327045441e-02</internalNodes>
          <leafValues>
            4.7728362679481506e-01 -1.7186313867568970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1.8883300945162773e-03</internalNodes>
          <leafValues>
            -1.7764745652675629e-01 4.6737718582153320e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 1.7045737477019429e-03</internalNodes>
          <leafValues>
            1.3130921125411987e-01 -5.4748040437698364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 7.4917990714311600e-03</internalNodes>
          <leafValues>
            -1.7086930572986603e-01 3.7208873033523560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.6447786241769791e-02</internalNodes>
          <leafValues>
            4.2975467443466187e-01 -1.5862062573432922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 9.9792778491973877e-03</internalNodes>
          <leafValues>
            -1.5892918407917023e-01 3.8023358583450317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -7.1127135306596756e-03</internalNodes>
          <leafValues>
            -6.5689760446548462e-01 1.1179566383361816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.7116004601120949e-02</internalNodes>
          <leafValues>
            -2.0675459504127502e-01 2.9196700453758240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 1.5377608360722661e-04</internalNodes>
          <leafValues>
            1.1976265907287598e-01 -4.8653423786163330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -4.2348941788077354e-03</internalNodes>
          <leafValues>
            2.9601046442985535e-01 -1.6928060352802277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 6.8947519175708294e-03</internalNodes>
          <leafValues>
            6.1977602541446686e-02 -7.9312366247177124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -4.9347933381795883e-02</internalNodes>
          <leafValues>
            2.5920531153678894e-01 -1.6973535716533661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1.6052868217229843e-02</internalNodes>
          <leafValues>
            3.6664628982543945e-01 -1.5187364816665649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -5.9034903533756733e-03</internalNodes>
          <leafValues>
            2.9676496982574463e-01 -1.5727952122688293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -5.7918122038245201e-03</internalNodes>
          <leafValues>
            3.9101406931877136e-01 -1.1895027011632919e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.3815296813845634e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 61 -8.8740475475788116e-02</internalNodes>
          <leafValues>
            5.6079733371734619e-01 -3.3827656507492065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -8.2306336844339967e-04</internalNodes>
          <leafValues>
            -6.9745808839797974e-01 1.5919733047485352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -4.1575174778699875e-02</internalNodes>
          <leafValues>
            2.8466111421585083e-01 -3.2853949069976807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -1.4314663410186768e-01</internalNodes>
          <leafValues>
            6.0488539934158325e-01 -1.4193095266819000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 4.5661008334718645e-04</internalNodes>
          <leafValues>
            1.6212709248065948e-01 -5.5865865945816040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 7.5026913546025753e-03</internalNodes>
          <leafValues>
            -1.7925384640693665e-01 3.8000959157943726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 5.0808780360966921e-04</internalNodes>
          <leafValues>
            9.6673235297203064e-02 -6.2746250629425049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.0689024347811937e-03</internalNodes>
          <leafValues>
            -5.8982574939727783e-01 8.2031510770320892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -4.1398787871003151e-03</internalNodes>
          <leafValues>
            -7.5150042772293091e-01 7.2706371545791626e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 2.9279440641403198e-03</internalNodes>
          <leafValues>
            1.1036435514688492e-01 -6.8297922611236572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 7.4313785880804062e-03</internalNodes>
          <leafValues>
            -1.3453914225101471e-01 4.9338126182556152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -3.0471093952655792e-02</internalNodes>
          <leafValues>
            3.0972799658775330e-01 -1.6424657404422760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -5.8182433713227510e-04</internalNodes>
          <leafValues>
            1.5633320808410645e-01 -3.2912829518318176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -9.5271859318017960e-03</internalNodes>
          <leafValues>
            -7.0116239786148071e-01 7.5746834278106689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 3.1027279328554869e-04</internalNodes>
          <leafValues>
            -2.8466922044754028e-01 1.5972492098808289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 9.1108004562556744e-04</internalNodes>
          <leafValues>
            9.7652383148670197e-02 -4.4575741887092590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -7.6253917068243027e-03</internalNodes>
          <leafValues>
            -8.1052464246749878e-01 4.8483662307262421e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -7.5652137398719788e-02</internalNodes>
          <leafValues>
            3.3855408430099487e-01 -1.2936262786388397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 2.6351395994424820e-02</internalNodes>
          <leafValues>
            -1.6049316525459290e-01 3.0947363376617432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -1.0896315798163414e-02</internalNodes>
          <leafValues>
            3.8456541299819946e-01 -1.3145135343074799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.1916631609201431e-02</internalNodes>
          <leafValues>
            -1.3444897532463074e-01 3.5257852077484131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -9.9872946739196777e-02</internalNodes>
          <leafValues>
            3.9339819550514221e-01 -1.1645457893610001e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.3866496905684471e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 82 1.6861801967024803e-02</internalNodes>
          <leafValues>
            -3.8119167089462280e-01 4.1690656542778015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 1.3295145705342293e-02</internalNodes>
          <leafValues>
            -2.9570519924163818e-01 3.7762895226478577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -4.8906868323683739e-04</internalNodes>
          <leafValues>
            2.0346325635910034e-01 -4.1983714699745178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -8.5089439526200294e-03</internalNodes>
          <leafValues>
            4.1770079731941223e-01 -1.4533106982707977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.4157608151435852e-01</internalNodes>
          <leafValues>
            -2.5766259431838989e-01 2.5624528527259827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.6659617540426552e-04</internalNodes>
          <leafValues>
            1.7792581021785736e-01 -3.9695301651954651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -1.5718881040811539e-02</internalNodes>
          <leafValues>
            -7.1845155954360962e-01 6.7048870027065277e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -3.9731858123559505e-05</internalNodes>
          <leafValues>
            1.6873270273208618e-01 -3.1723740696907043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -2.0866665989160538e-02</internalNodes>
          <leafValues>
            3.5979160666465759e-01 -1.5681500732898712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -5.8507807552814484e-03</internalNodes>
          <leafValues>
            2.6412028074264526e-01 -2.3744085431098938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -1.2705384194850922e-01</internalNodes>
          <leafValues>
            4.1459965705871582e-01 -1.5057885646820068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 1.5503058210015297e-02</internalNodes>
          <leafValues>
            -1.5408283472061157e-01 3.6896026134490967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -2.2811278540757485e-05</internalNodes>
          <leafValues>
            1.7642098665237427e-01 -2.7715426683425903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -4.4523035176098347e-03</internalNodes>
          <leafValues>
            -6.5605443716049194e-01 7.0794433355331421e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -7.5808688998222351e-03</internalNodes>
          <leafValues>
            3.3764511346817017e-01 -1.3560499250888824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.0190505417995155e-04</internalNodes>
          <leafValues>
            1.4559699594974518e-01 -3.3907151222229004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 5.1041767001152039e-03</internalNodes>
          <leafValues>
            -1.4135608077049255e-01 3.2136780023574829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -9.0098623186349869e-03</internalNodes>
          <leafValues>
            4.1948327422142029e-01 -1.2173239886760712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 5.4318411275744438e-03</internalNodes>
          <leafValues>
            -1.1056520044803619e-01 3.6205086112022400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -1.5841600543353707e-04</internalNodes>
          <leafValues>
            -2.5889754295349121e-01 1.7796446382999420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -9.2879524454474449e-03</internalNodes>
          <leafValues>
            4.0949904918670654e-01 -1.0661448538303375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -1.9017492377315648e-05</internalNodes>
          <leafValues>
            1.6327874362468719e-01 -2.5579410791397095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.3487563701346517e-03</internalNodes>
          <leafValues>
            1.8884766101837158e-01 -1.9906796514987946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -1.4732548594474792e-01</internalNodes>
          <leafValues>
            4.2790269851684570e-01 -1.2239812314510345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -6.1725560575723648e-02</internalNodes>
          <leafValues>
            4.2017182707786560e-01 -1.0561993718147278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 3.3605867624282837e-01</internalNodes>
          <leafValues>
            -9.5056392252445221e-02 4.0111851692199707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1.0164288803935051e-02</internalNodes>
          <leafValues>
            2.2568821907043457e-01 -1.9936183094978333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 1.7957773059606552e-02</internalNodes>
          <leafValues>
            -1.4896038174629211e-01 3.6851939558982849e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-1.3196784295141697e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 110 -7.0839375257492065e-02</internalNodes>
          <leafValues>
            4.3794491887092590e-01 -2.9670789837837219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -1.0582179529592395e-03</internalNodes>
          <leafValues>
            2.1240276098251343e-01 -3.5037958621978760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 1.1151378042995930e-02</internalNodes>
          <leafValues>
            -1.9223546981811523e-01 3.6977744102478027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 4.9767107702791691e-03</internalNodes>
          <leafValues>
            -1.8367350101470947e-01 3.2439902424812317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 1.2861410505138338e-04</internalNodes>
          <leafValues>
            9.7656793892383575e-02 -4.9670362472534180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 1.0076723992824554e-02</internalNodes>
          <leafValues>
            -1.5917518734931946e-01 3.0814918875694275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -1.2421252904459834e-03</internalNodes>
          <leafValues>
            1.6680637001991272e-01 -2.8691402077674866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -2.7644806541502476e-03</internalNodes>
          <leafValues>
            -4.7412583231925964e-01 1.3223762810230255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.9517228007316589e-02</internalNodes>
          <leafValues>
            9.2300288379192352e-02 -4.7742423415184021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.3232735693454742e-02</internalNodes>
          <leafValues>
            -4.4834724068641663e-01 1.0472085326910019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.6147691756486893e-02</internalNodes>
          <leafValues>
            3.0791047215461731e-01 -1.8190748989582062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 3.1110092531889677e-03</internalNodes>
          <leafValues>
            -1.9346791505813599e-01 2.9117569327354431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -1.1065804958343506e-01</internalNodes>
          <leafValues>
            3.4861898422241211e-01 -1.2698867917060852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1.9436415284872055e-02</internalNodes>
          <leafValues>
            3.6672124266624451e-01 -1.4774422347545624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 1.6582835814915597e-04</internalNodes>
          <leafValues>
            1.1002223938703537e-01 -4.0907323360443115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 3.5092554753646255e-04</internalNodes>
          <leafValues>
            1.0532103478908539e-01 -3.5479179024696350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -6.3057467341423035e-03</internalNodes>
          <leafValues>
            2.5098389387130737e-01 -1.4238026738166809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -8.9755479712039232e-04</internalNodes>
          <leafValues>
            1.8912495672702789e-01 -2.4133427441120148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -2.3289121687412262e-01</internalNodes>
          <leafValues>
            3.5035651922225952e-01 -1.2348070740699768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -9.7294570878148079e-04</internalNodes>
          <leafValues>
            1.9384220242500305e-01 -2.5586846470832825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -7.6873255893588066e-03</internalNodes>
          <leafValues>
            3.1828877329826355e-01 -1.0862176120281219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -2.2736967366654426e-05</internalNodes>
          <leafValues>
            1.3779798150062561e-01 -2.7151343226432800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -3.8049430586397648e-03</internalNodes>
          <leafValues>
            -6.5860152244567871e-01 5.6306429207324982e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 8.0651318421587348e-04</internalNodes>
          <leafValues>
            7.3638953268527985e-02 -4.4546207785606384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 1.9353197421878576e-03</internalNodes>
          <leafValues>
            -1.9838303327560425e-01 1.7203377187252045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 3.0554596334695816e-02</internalNodes>
          <leafValues>
            -9.3518503010272980e-02 4.1523024439811707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.4530442422255874e-03</internalNodes>
          <leafValues>
            -4.1413000226020813e-01 9.7598612308502197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -1.9600963220000267e-02</internalNodes>
          <leafValues>
            2.1428638696670532e-01 -1.5637640655040741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.0270293802022934e-02</internalNodes>
          <leafValues>
            -1.1676178127527237e-01 3.4635901451110840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 2.6958999224007130e-03</internalNodes>
          <leafValues>
            6.2628485262393951e-02 -6.9025576114654541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 5.0385883077979088e-03</internalNodes>
          <leafValues>
            5.2774950861930847e-02 -5.1517987251281738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -3.1998381018638611e-03</internalNodes>
          <leafValues>
            2.0793728530406952e-01 -1.5219211578369141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -4.5387625694274902e-02</internalNodes>
          <leafValues>
            -7.7193748950958252e-01 4.0512103587388992e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -5.3486824035644531e-03</internalNodes>
          <leafValues>
            2.3072090744972229e-01 -1.3482907414436340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 2.9676046688109636e-03</internalNodes>
          <leafValues>
            -1.2101436406373978e-01 2.8137353062629700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 6.8946527317166328e-03</internalNodes>
          <leafValues>
            4.3659530580043793e-02 -7.2785323858261108e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.3395079877227545e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 146 -2.1286141127347946e-02</internalNodes>
          <leafValues>
            3.0881017446517944e-01 -3.7819799780845642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -1.1662127450108528e-02</internalNodes>
          <leafValues>
            4.3823346495628357e-01 -1.5766943991184235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -1.1741925962269306e-02</internalNodes>
          <leafValues>
            4.5524901151657104e-01 -1.0931549221277237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 1.5801402332726866e-04</internalNodes>
          <leafValues>
            9.7135163843631744e-02 -4.5326155424118042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -5.5013075470924377e-03</internalNodes>
          <leafValues>
            -6.0602492094039917e-01 9.1102428734302521e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 9.6286712214350700e-03</internalNodes>
          <leafValues>
            -1.8727523088455200e-01 2.3435904085636139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -1.0698746889829636e-02</internalNodes>
          <leafValues>
            -7.6709967851638794e-01 6.0160592198371887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 1.6137667000293732e-02</internalNodes>
          <leafValues>
            -2.0435927808284760e-01 2.0835988223552704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -3.1144538894295692e-02</internalNodes>
          <leafValues>
            -8.2539129257202148e-01 2.0009471103549004e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -1.9607096910476685e-03</internalNodes>
          <leafValues>
            -4.7801530361175537e-01 6.8274006247520447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -1.2274596840143204e-01</internalNodes>
          <leafValues>
            4.0978544950485229e-01 -9.0742327272891998e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 8.2493416965007782e-02</internalNodes>
          <leafValues>
            -8.1478126347064972e-02 4.6094873547554016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -6.6621638834476471e-02</internalNodes>
          <leafValues>
            2.7046188712120056e-01 -1.3364015519618988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 6.7010370548814535e-04</internalNodes>
          <leafValues>
            -2.0733144879341125e-01 1.7798808217048645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 2.0543639548122883e-03</internalNodes>
          <leafValues>
            -1.1846048384904861e-01 2.8264546394348145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 1.7222770838998258e-04</internalNodes>
          <leafValues>
            1.0864387452602386e-01 -3.5204160213470459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -4.5353258028626442e-03</internalNodes>
          <leafValues>
            2.6899009943008423e-01 -1.4887678623199463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -4.4562225230038166e-04</internalNodes>
          <leafValues>
            1.2366129457950592e-01 -2.6721119880676270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -8.1740710884332657e-03</internalNodes>
          <leafValues>
            2.1921850740909576e-01 -1.6202132403850555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -9.6234108787029982e-04</internalNodes>
          <leafValues>
            1.7641983926296234e-01 -2.1794334053993225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -3.5870683193206787e-01</internalNodes>
          <leafValues>
            3.9692035317420959e-01 -9.2767223715782166e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -8.0302208662033081e-02</internalNodes>
          <leafValues>
            -7.6584857702255249e-01 4.6164907515048981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 1.3370662927627563e-01</internalNodes>
          <leafValues>
            -1.1203277856111526e-01 2.9458737373352051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 1.0949748009443283e-01</internalNodes>
          <leafValues>
            -5.6497562676668167e-02 6.1687952280044556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -3.0076193809509277e-01</internalNodes>
          <leafValues>
            5.4966664314270020e-01 -4.8815246671438217e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -4.9852747470140457e-03</internalNodes>
          <leafValues>
            2.9688763618469238e-01 -1.0887961834669113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -1.4157462865114212e-02</internalNodes>
          <leafValues>
            -7.4976801872253418e-01 3.8540251553058624e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -4.8767933622002602e-03</internalNodes>
          <leafValues>
            2.7826380729675293e-01 -1.1522687971591949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 1.3693848159164190e-03</internalNodes>
          <leafValues>
            5.9412106871604919e-02 -5.7755154371261597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -5.3907148540019989e-03</internalNodes>
          <leafValues>
            2.8389811515808105e-01 -1.1694040894508362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -4.8940780106931925e-04</internalNodes>
          <leafValues>
            -2.5924599170684814e-01 1.1662238091230392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -8.8475812226533890e-03</internalNodes>
          <leafValues>
            1.7975343763828278e-01 -1.6177770495414734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 1.4926613308489323e-02</internalNodes>
          <leafValues>
            -8.3256281912326813e-02 3.9898303151130676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -4.0773050859570503e-03</internalNodes>
          <leafValues>
            -4.4627836346626282e-01 6.7350737750530243e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 1.1681358516216278e-01</internalNodes>
          <leafValues>
            -5.7434774935245514e-02 5.0711750984191895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -1.7867125570774078e-02</internalNodes>
          <leafValues>
            1.9961905479431152e-01 -1.5576280653476715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -5.4062635172158480e-04</internalNodes>
          <leafValues>
            -2.7020910382270813e-01 9.1180562973022461e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 3.1593069434165955e-03</internalNodes>
          <leafValues>
            -9.2207431793212891e-02 2.7664420008659363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 3.9920285344123840e-03</internalNodes>
          <leafValues>
            5.3805235773324966e-02 -5.1091420650482178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 5.9806019999086857e-04</internalNodes>
          <leafValues>
            -1.9867062568664551e-01 1.3502298295497894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -3.5633321385830641e-03</internalNodes>
          <leafValues>
            2.3488101363182068e-01 -1.1074888706207275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.6056645438075066e-02</internalNodes>
          <leafValues>
            -3.7908434867858887e-01 8.0502077937126160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 5.1007838919758797e-03</internalNodes>
          <leafValues>
            5.5304754525423050e-02 -4.4586998224258423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -7.2669747169129550e-05</internalNodes>
          <leafValues>
            7.5961880385875702e-02 -2.9688689112663269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -1.6135084442794323e-03</internalNodes>
          <leafValues>
            2.5484615564346313e-01 -9.6996009349822998e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -4.1624909639358521e-01</internalNodes>
          <leafValues>
            3.9411365985870361e-01 -5.7856883853673935e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>50</maxWeakCount>
      <stageThreshold>-1.2603693194687366e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 190 -1.2704171240329742e-02</internalNodes>
          <leafValues>
            3.3147349953651428e-01 -3.2215923070907593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -7.5129996985197067e-03</internalNodes>
          <leafValues>
            3.9725071191787720e-01 -1.7648991942405701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.8329981714487076e-02</internalNodes>
          <leafValues>
            1.0969270020723343e-01 -4.7984865307807922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -2.2173218894749880e-04</internalNodes>
          <leafValues>
            1.4589199423789978e-01 -3.6081659793853760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -1.5257924795150757e-01</internalNodes>
          <leafValues>
            3.4034478664398193e-01 -1.7292019724845886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 2.8350442647933960e-01</internalNodes>
          <leafValues>
            -1.7691974341869354e-01 3.3486622571945190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.7108984757214785e-03</internalNodes>
          <leafValues>
            1.8954548239707947e-01 -2.2062464058399200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 4.5544747263193130e-02</internalNodes>
          <leafValues>
            -1.4101362228393555e-01 2.6385778188705444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 2.4646211415529251e-02</internalNodes>
          <leafValues>
            -1.2042837589979172e-01 3.7298923730850220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -6.6473901271820068e-02</internalNodes>
          <leafValues>
            3.7340986728668213e-01 -8.9020960032939911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 2.3088391870260239e-02</internalNodes>
          <leafValues>
            -8.6492575705051422e-02 5.6157582998275757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -4.0331404306925833e-04</internalNodes>
          <leafValues>
            1.7347323894500732e-01 -2.5647071003913879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -1.8388032913208008e-05</internalNodes>
          <leafValues>
            1.4938531816005707e-01 -2.7220115065574646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 1.3266521273180842e-03</internalNodes>
          <leafValues>
            8.2027912139892578e-02 -4.1243276000022888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 7.0261219516396523e-03</internalNodes>
          <leafValues>
            -1.3454276323318481e-01 2.5727641582489014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -6.3619483262300491e-03</internalNodes>
          <leafValues>
            3.2551950216293335e-01 -9.3605883419513702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.7825324321165681e-03</internalNodes>
          <leafValues>
            -4.4610068202018738e-01 6.7659571766853333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -2.6232737582176924e-04</internalNodes>
          <leafValues>
            1.1426786333322525e-01 -2.7445718646049500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 2.1293375641107559e-02</internalNodes>
          <leafValues>
            -1.7254038155078888e-01 1.8196278810501099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -7.0003713481128216e-03</internalNodes>
          <leafValues>
            3.4321117401123047e-01 -1.0080484300851822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 4.6239007497206330e-04</internalNodes>
          <leafValues>
            1.0354617983102798e-01 -3.1434208154678345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -4.2516421526670456e-03</internalNodes>
          <leafValues>
            -4.7808372974395752e-01 6.2454372644424438e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -8.2041416317224503e-03</internalNodes>
          <leafValues>
            2.4717892706394196e-01 -1.3217765092849731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 4.0701497346162796e-03</internalNodes>
          <leafValues>
            -1.0863748937845230e-01 2.9359412193298340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 7.5255101546645164e-03</internalNodes>
          <leafValues>
            4.7583974897861481e-02 -6.2545764446258545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 2.4740665685385466e-03</internalNodes>
          <leafValues>
            6.9940946996212006e-02 -3.5653835535049438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -2.4366740882396698e-01</internalNodes>
          <leafValues>
            3.9196905493736267e-01 -7.0001520216464996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -4.6954653225839138e-03</internalNodes>
          <leafValues>
            1.9663235545158386e-01 -1.5766981244087219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -5.7589467614889145e-03</internalNodes>
          <leafValues>
            2.7101635932922363e-01 -1.0402673482894897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.3615598902106285e-02</internalNodes>
          <leafValues>
            -2.8419339656829834e-01 9.8702624440193176e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 1.5650845598429441e-03</internalNodes>
          <leafValues>
            -1.6039907932281494e-01 1.7865397036075592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 6.8457480520009995e-03</internalNodes>
          <leafValues>
            -1.5488237142562866e-01 1.6963936388492584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -6.1271188315004110e-04</internalNodes>
          <leafValues>
            1.2393124401569366e-01 -2.1788825094699860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -6.9408747367560863e-03</internalNodes>
          <leafValues>
            -4.9199724197387695e-01 5.5415425449609756e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -4.8109376803040504e-03</internalNodes>
          <leafValues>
            3.5831084847450256e-01 -7.7356725931167603e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 2.5435122661292553e-03</internalNodes>
          <leafValues>
            6.6130496561527252e-02 -4.2622014880180359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -1.6069554258137941e-03</internalNodes>
          <leafValues>
            2.3550844192504883e-01 -1.0024876147508621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -3.9713823935016990e-04</internalNodes>
          <leafValues>
            -3.4627288579940796e-01 7.0581100881099701e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -4.4423937797546387e-03</internalNodes>
          <leafValues>
            2.0495671033859253e-01 -1.3150307536125183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -3.5362446215003729e-04</internalNodes>
          <leafValues>
            1.6616880893707275e-01 -1.6361783444881439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -4.0124773979187012e-02</internalNodes>
          <leafValues>
            2.3884426057338715e-01 -1.1153218895196915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -1.1629270762205124e-01</internalNodes>
          <leafValues>
            -6.8703234195709229e-01 3.9897147566080093e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -3.8724434562027454e-03</internalNodes>
          <leafValues>
            2.9260301589965820e-01 -9.0578742325305939e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -3.4199237823486328e-02</internalNodes>
          <leafValues>
            -7.8670006990432739e-01 3.8484778255224228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -2.3087305948138237e-02</internalNodes>
          <leafValues>
            -6.0032957792282104e-01 3.2385312020778656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -3.7095203995704651e-01</internalNodes>
          <leafValues>
            -6.4378696680068970e-01 3.5740844905376434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 5.7741594500839710e-03</internalNodes>
          <leafValues>
            1.0320086032152176e-01 -2.3220448195934296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -2.2267388179898262e-02</internalNodes>
          <leafValues>
            -7.2277444601058960e-01 3.5764731466770172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -2.0852214656770229e-03</internalNodes>
          <leafValues>
            1.4271132647991180e-01 -1.5688431262969971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 5.2803337574005127e-02</internalNodes>
          <leafValues>
            -1.1952006816864014e-01 3.1509986519813538e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-1.3195840064436197e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 238 2.0353060215711594e-02</internalNodes>
          <leafValues>
            -2.5516641139984131e-01 3.4469586610794067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 9.5076672732830048e-03</internalNodes>
          <leafValues>
            -1.2554359436035156e-01 3.8147139549255371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -1.1872219620272517e-03</internalNodes>
          <leafValues>
            1.7680558562278748e-01 -2.5826346874237061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -9.2904153279960155e-04</internalNodes>
          <leafValues>
            -3.8629075884819031e-01 6.2673181295394897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -7.3998887091875076e-03</internalNodes>
          <leafValues>
            -3.4150451421737671e-01 1.2289751321077347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -3.0089691281318665e-03</internalNodes>
          <leafValues>
            2.1687321364879608e-01 -1.6528043150901794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -1.7212087186635472e-05</internalNodes>
          <leafValues>
            1.7459391057491302e-01 -2.3482434451580048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -5.7201134040951729e-03</internalNodes>
          <leafValues>
            2.5501349568367004e-01 -1.5248885750770569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 3.2944798003882170e-03</internalNodes>
          <leafValues>
            1.0675250738859177e-01 -4.6424198150634766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -1.6576164853177033e-05</internalNodes>
          <leafValues>
            9.0865649282932281e-02 -3.0635556578636169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -7.4421707540750504e-03</internalNodes>
          <leafValues>
            2.7282735705375671e-01 -1.2118174880743027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -1.3928201515227556e-03</internalNodes>
          <leafValues>
            -3.2169190049171448e-01 1.0362721979618073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 1.7043827101588249e-03</internalNodes>
          <leafValues>
            8.5599161684513092e-02 -4.8007839918136597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -1.4214526116847992e-01</internalNodes>
          <leafValues>
            3.8586124777793884e-01 -7.7249586582183838e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -1.9991197623312473e-03</internalNodes>
          <leafValues>
            2.3596166074275970e-01 -1.2061133235692978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -1.1331534478813410e-03</internalNodes>
          <leafValues>
            1.3155819475650787e-01 -2.3536786437034607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -2.5129977148026228e-03</internalNodes>
          <leafValues>
            -3.3846136927604675e-01 9.5967300236225128e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -5.5544165661558509e-05</internalNodes>
          <leafValues>
            9.6687771379947662e-02 -2.6842024922370911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -4.1001979261636734e-03</internalNodes>
          <leafValues>
            2.0348343253135681e-01 -1.3002257049083710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 9.9476864561438560e-03</internalNodes>
          <leafValues>
            -9.0114377439022064e-02 3.5139194130897522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -1.5421168645843863e-03</internalNodes>
          <leafValues>
            2.5822064280509949e-01 -1.0468928515911102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -7.1302682161331177e-02</internalNodes>
          <leafValues>
            -5.9595900774002075e-01 5.7771250605583191e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -3.7574157118797302e-02</internalNodes>
          <leafValues>
            2.8510892391204834e-01 -1.0213133692741394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 2.2023756057024002e-02</internalNodes>
          <leafValues>
            -1.4498248696327209e-01 2.1506261825561523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -1.1706320568919182e-02</internalNodes>
          <leafValues>
            2.6225179433822632e-01 -1.0858032852411270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 2.7996138669550419e-04</internalNodes>
          <leafValues>
            -1.7895574867725372e-01 1.8276968598365784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 4.6376669779419899e-03</internalNodes>
          <leafValues>
            -1.1433192342519760e-01 2.6108539104461670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -4.9165366217494011e-03</internalNodes>
          <leafValues>
            -5.5519670248031616e-01 5.1029246300458908e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -3.9337210357189178e-02</internalNodes>
          <leafValues>
            -7.8516232967376709e-01 2.5523394346237183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 5.4338276386260986e-03</internalNodes>
          <leafValues>
            -1.2084241956472397e-01 1.9466686248779297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 2.0805629901587963e-03</internalNodes>
          <leafValues>
            -1.0597635805606842e-01 2.6799479126930237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 4.0972083806991577e-03</internalNodes>
          <leafValues>
            4.6690981835126877e-02 -6.3500040769577026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -3.9787301793694496e-03</internalNodes>
          <leafValues>
            1.7800273001194000e-01 -1.4092312753200531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 3.1151422299444675e-03</internalNodes>
          <leafValues>
            4.9396995455026627e-02 -4.8192870616912842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 1.1990450322628021e-02</internalNodes>
          <leafValues>
            -1.3290916383266449e-01 1.6865369677543640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -1.1628748849034309e-02</internalNodes>
          <leafValues>
            -6.8217545747756958e-01 3.5227295011281967e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 1.9512902945280075e-03</internalNodes>
          <leafValues>
            -1.0621303319931030e-01 2.2646166384220123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -1.3266912661492825e-02</internalNodes>
          <leafValues>
            -6.5825039148330688e-01 4.0409050881862640e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 2.4494065437465906e-03</internalNodes>
          <leafValues>
            -9.9631085991859436e-02 2.4530112743377686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -6.0828346759080887e-03</internalNodes>
          <leafValues>
            -4.5144498348236084e-01 5.3256668150424957e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -5.2365995943546295e-02</internalNodes>
          <leafValues>
            -7.1635389328002930e-01 3.0794948339462280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -2.1611064672470093e-02</internalNodes>
          <leafValues>
            -6.3052147626876831e-01 2.8397249057888985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.1863743662834167e-02</internalNodes>
          <leafValues>
            1.7456504702568054e-01 -1.3604392111301422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -6.0962268617004156e-04</internalNodes>
          <leafValues>
            -3.7174296379089355e-01 5.9529326856136322e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -3.7368009798228741e-03</internalNodes>
          <leafValues>
            2.5235879421234131e-01 -9.3667984008789062e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 8.5052410140633583e-03</internalNodes>
          <leafValues>
            -9.3303531408309937e-02 2.3557911813259125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -3.8419039919972420e-03</internalNodes>
          <leafValues>
            2.1592627465724945e-01 -1.0067508369684219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 2.1516277920454741e-03</internalNodes>
          <leafValues>
            -1.5945735573768616e-01 1.5053209662437439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -1.1566782742738724e-01</internalNodes>
          <leafValues>
            2.6091036200523376e-01 -9.0219691395759583e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -4.3404689058661461e-03</internalNodes>
          <leafValues>
            1.2269500643014908e-01 -1.6608759760856628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -2.2791877388954163e-02</internalNodes>
          <leafValues>
            1.8774604797363281e-01 -1.2476417422294617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 1.7805406969273463e-05</internalNodes>
          <leafValues>
            1.1721407622098923e-01 -2.1601122617721558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -7.6388614252209663e-04</internalNodes>
          <leafValues>
            -3.5359939932823181e-01 5.5793732404708862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -2.0013994799228385e-05</internalNodes>
          <leafValues>
            9.8941162228584290e-02 -2.0291951298713684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 5.8012850582599640e-02</internalNodes>
          <leafValues>
            -6.2101062387228012e-02 3.4210050106048584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -1.4891110360622406e-02</internalNodes>
          <leafValues>
            1.7015132308006287e-01 -1.2643907964229584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -8.6755186319351196e-02</internalNodes>
          <leafValues>
            -5.0623852014541626e-01 5.4575689136981964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -2.4333677720278502e-03</internalNodes>
          <leafValues>
            -3.0899801850318909e-01 6.7386068403720856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 3.4607875347137451e-01</internalNodes>
          <leafValues>
            2.9014311730861664e-02 -6.3937830924987793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 6.0552405193448067e-03</internalNodes>
          <leafValues>
            -1.5661893784999847e-01 1.3918879628181458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 4.3251737952232361e-02</internalNodes>
          <leafValues>
            -6.1022814363241196e-02 4.3308731913566589e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>70</maxWeakCount>
      <stageThreshold>-1.2730157002806664e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 296 -1.3269774615764618e-02</internalNodes>
          <leafValues>
            4.4230011105537415e-01 -2.0563998818397522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -4.4057168066501617e-02</internalNodes>
          <leafValues>
            3.5193827748298645e-01 -1.8171496689319611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 4.3759760446846485e-03</internalNodes>
          <leafValues>
            -1.8394979834556580e-01 2.3764280974864960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 3.2822644710540771e-01</internalNodes>
          <leafValues>
            -1.4202432334423065e-01 3.4770065546035767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 6.4960396848618984e-03</internalNodes>
          <leafValues>
            -1.1413858085870743e-01 3.1430098414421082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -6.7029386758804321e-02</internalNodes>
          <leafValues>
            3.0911234021186829e-01 -9.8958358168601990e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -1.7212087186635472e-05</internalNodes>
          <leafValues>
            7.3981113731861115e-02 -3.8324603438377380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -5.8986037038266659e-03</internalNodes>
          <leafValues>
            -4.1812619566917419e-01 8.0372042953968048e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 7.0360517129302025e-03</internalNodes>
          <leafValues>
            -1.2030320614576340e-01 2.5464341044425964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 2.2924209013581276e-02</internalNodes>
          <leafValues>
            6.5656855702400208e-02 -4.4241192936897278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -1.4302404597401619e-02</internalNodes>
          <leafValues>
            3.1415003538131714e-01 -9.4121269881725311e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 7.5952312909066677e-04</internalNodes>
          <leafValues>
            6.6012457013130188e-02 -4.3462949991226196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -4.7480757348239422e-04</internalNodes>
          <leafValues>
            -3.1209385395050049e-01 8.9476384222507477e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 9.1258045285940170e-03</internalNodes>
          <leafValues>
            -9.1454446315765381e-02 2.6599007844924927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 3.3261054195463657e-03</internalNodes>
          <leafValues>
            -1.3138116896152496e-01 1.8844190239906311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 1.1289250687696040e-04</internalNodes>
          <leafValues>
            8.9312732219696045e-02 -2.7048376202583313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -1.6332022845745087e-02</internalNodes>
          <leafValues>
            1.8550422787666321e-01 -1.2964665889739990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 4.0189158171415329e-03</internalNodes>
          <leafValues>
            -9.0910464525222778e-02 2.6706457138061523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 -4.2653828859329224e-01</internalNodes>
          <leafValues>
            4.6063071489334106e-01 -4.4953558593988419e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -2.7989943046122789e-03</internalNodes>
          <leafValues>
            2.2871397435665131e-01 -1.2403218448162079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 -4.3512671254575253e-03</internalNodes>
          <leafValues>
            -5.6759840250015259e-01 4.5308541506528854e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 3.0493640899658203e-01</internalNodes>
          <leafValues>
            3.6638498306274414e-02 -5.0694972276687622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -6.1262835515663028e-05</internalNodes>
          <leafValues>
            9.4563722610473633e-02 -2.3467807471752167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 5.5641871877014637e-03</internalNodes>
          <leafValues>
            4.2548686265945435e-02 -5.3054630756378174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 1.6412052791565657e-03</internalNodes>
          <leafValues>
            6.0440730303525925e-02 -3.1870397925376892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 1.5336468350142241e-03</internalNodes>
          <leafValues>
            -1.5463043749332428e-01 1.4351955056190491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -9.8989950492978096e-04</internalNodes>
          <leafValues>
            -2.4386902153491974e-01 8.8503144681453705e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -1.0925038158893585e-01</internalNodes>
          <leafValues>
            2.8025102615356445e-01 -8.1792205572128296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -3.6226198077201843e-02</internalNodes>
          <leafValues>
            1.9292813539505005e-01 -1.2015103548765182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -2.0108185708522797e-03</internalNodes>
          <leafValues>
            1.5424616634845734e-01 -1.4271876215934753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -3.2008478883653879e-03</internalNodes>
          <leafValues>
            2.7812951803207397e-01 -9.3149460852146149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 1.2694206088781357e-03</internalNodes>
          <leafValues>
            -1.1766389012336731e-01 2.2207938134670258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -1.7982746660709381e-01</internalNodes>
          <leafValues>
            3.1765708327293396e-01 -7.6761163771152496e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -6.3014533370733261e-03</internalNodes>
          <leafValues>
            -6.9014233350753784e-01 3.4657787531614304e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 2.5822468101978302e-02</internalNodes>
          <leafValues>
            3.2246660441160202e-02 -5.3438544273376465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 1.8000587821006775e-02</internalNodes>
          <leafValues>
            -6.8130187690258026e-02 3.0407994985580444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 6.3189625740051270e-02</internalNodes>
          <leafValues>
            2.7748735621571541e-02 -7.6605105400085449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -7.1304533630609512e-03</internalNodes>
          <leafValues>
            2.2925768792629242e-01 -8.6214192211627960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -3.7859758595004678e-04</internalNodes>
          <leafValues>
            -2.9100319743156433e-01 6.8823292851448059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 6.1268687248229980e-02</internalNodes>
          <leafValues>
            2.6948809623718262e-02 -6.2254279851913452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 1.3250004500150681e-02</internalNodes>
          <leafValues>
            1.9647764042019844e-02 -7.5949388742446899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -2.2132543381303549e-04</internalNodes>
          <leafValues>
            1.5028055012226105e-01 -1.1637094616889954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -5.7735059410333633e-02</internalNodes>
          <leafValues>
            -3.1150415539741516e-01 6.2463354319334030e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 5.2788658067584038e-03</internalNodes>
          <leafValues>
            -8.2995630800724030e-02 2.2449249029159546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -4.3199309147894382e-03</internalNodes>
          <leafValues>
            2.4565610289573669e-01 -8.3968579769134521e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -4.9330238252878189e-03</internalNodes>
          <leafValues>
            1.7607058584690094e-01 -1.1891614645719528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -2.8475545346736908e-02</internalNodes>
          <leafValues>
            -5.2800446748733521e-01 3.4701500087976456e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -1.9572902470827103e-02</internalNodes>
          <leafValues>
            -6.0977548360824585e-01 2.8617661446332932e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 1.3702102936804295e-02</internalNodes>
          <leafValues>
            3.8523394614458084e-02 -4.7242927551269531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -3.5098142921924591e-02</internalNodes>
          <leafValues>
            -6.6968262195587158e-01 2.3508427664637566e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -3.8707065396010876e-03</internalNodes>
          <leafValues>
            2.0352089405059814e-01 -9.5087014138698578e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -6.1125151813030243e-02</internalNodes>
          <leafValues>
            -4.9737951159477234e-01 4.1362486779689789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 1.4369510114192963e-02</internalNodes>
          <leafValues>
            -9.4331122934818268e-02 2.0266267657279968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 2.8868645429611206e-02</internalNodes>
          <leafValues>
            2.7630902826786041e-02 -6.8939274549484253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -2.1488228812813759e-02</internalNodes>
          <leafValues>
            4.5049974322319031e-01 -4.4413086026906967e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 1.3970078434795141e-03</internalNodes>
          <leafValues>
            -1.3701415061950684e-01 1.5026973187923431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -3.6663109064102173e-01</internalNodes>
          <leafValues>
            3.8764905929565430e-01 -4.9656767398118973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 4.0714151691645384e-04</internalNodes>
          <leafValues>
            6.0184247791767120e-02 -2.8982624411582947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -4.0266994619742036e-04</internalNodes>
          <leafValues>
            8.6554229259490967e-02 -2.0412686467170715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -1.6287234611809254e-03</internalNodes>
          <leafValues>
            1.4842812716960907e-01 -1.1604107916355133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 3.5042919218540192e-02</internalNodes>
          <leafValues>
            -1.2296541035175323e-01 1.4484523236751556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 3.4847617149353027e-02</internalNodes>
          <leafValues>
            3.2376762479543686e-02 -5.1761239767074585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -5.3218238055706024e-02</internalNodes>
          <leafValues>
            3.4276229143142700e-01 -5.5314447730779648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -1.9511878490447998e-03</internalNodes>
          <leafValues>
            1.4696221053600311e-01 -1.2954960763454437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 4.9307737499475479e-03</internalNodes>
          <leafValues>
            -8.8090032339096069e-02 2.9922407865524292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -1.5644907951354980e-02</internalNodes>
          <leafValues>
            -7.7227908372879028e-01 2.3570025339722633e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -1.9377866387367249e-01</internalNodes>
          <leafValues>
            2.9483866691589355e-01 -6.1086315661668777e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -8.0375606194138527e-03</internalNodes>
          <leafValues>
            1.0764451324939728e-01 -2.0384256541728973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -8.0315228551626205e-03</internalNodes>
          <leafValues>
            2.4211814999580383e-01 -7.4272483587265015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -5.7016406208276749e-04</internalNodes>
          <leafValues>
            -2.9233562946319580e-01 5.8268487453460693e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.2535837274044752e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 361 -4.1945740580558777e-02</internalNodes>
          <leafValues>
            3.0898022651672363e-01 -3.0014786124229431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -1.2877991423010826e-02</internalNodes>
          <leafValues>
            3.3420965075492859e-01 -1.8383230268955231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -1.8995136488229036e-03</internalNodes>
          <leafValues>
            1.7268529534339905e-01 -2.3363189399242401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 9.1479066759347916e-03</internalNodes>
          <leafValues>
            -1.3606104254722595e-01 3.0122247338294983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -2.3582139983773232e-02</internalNodes>
          <leafValues>
            -3.9179596304893494e-01 5.7805541902780533e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 1.7944203864317387e-04</internalNodes>
          <leafValues>
            1.2480270117521286e-01 -3.2508245110511780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -3.8676959229633212e-04</internalNodes>
          <leafValues>
            -3.5787752270698547e-01 7.0922821760177612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -4.6090158820152283e-01</internalNodes>
          <leafValues>
            4.0979042649269104e-01 -6.1228848993778229e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -7.4083171784877777e-04</internalNodes>
          <leafValues>
            1.0728194564580917e-01 -3.0288141965866089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -1.0288463532924652e-01</internalNodes>
          <leafValues>
            3.0772387981414795e-01 -9.3927331268787384e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -7.0967283099889755e-03</internalNodes>
          <leafValues>
            1.7923530936241150e-01 -1.5149123966693878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 6.3922046683728695e-03</internalNodes>
          <leafValues>
            -7.1272075176239014e-02 3.2669541239738464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -1.5075010014697909e-03</internalNodes>
          <leafValues>
            -4.0600100159645081e-01 5.6297790259122849e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 1.6752704977989197e-01</internalNodes>
          <leafValues>
            4.5066621154546738e-02 -4.9080240726470947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -8.1261619925498962e-03</internalNodes>
          <leafValues>
            2.7497440576553345e-01 -8.9671090245246887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -1.6937110573053360e-02</internalNodes>
          <leafValues>
            1.7805443704128265e-01 -1.2560255825519562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -8.4485486149787903e-03</internalNodes>
          <leafValues>
            -2.3547542095184326e-01 9.4297140836715698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -2.8550658375024796e-02</internalNodes>
          <leafValues>
            1.9378733634948730e-01 -1.2977844476699829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -4.8587555065751076e-03</internalNodes>
          <leafValues>
            3.4738215804100037e-01 -8.1347122788429260e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -2.2098840418038890e-05</internalNodes>
          <leafValues>
            1.0256592184305191e-01 -2.4530670046806335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 2.3830129066482186e-04</internalNodes>
          <leafValues>
            7.6968081295490265e-02 -2.4847899377346039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 2.8076641261577606e-02</internalNodes>
          <leafValues>
            2.5384072214365005e-02 -6.7653316259384155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 1.6398303210735321e-02</internalNodes>
          <leafValues>
            -5.2034150809049606e-02 4.2108008265495300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 3.5850657150149345e-03</internalNodes>
          <leafValues>
            5.5181223899126053e-02 -3.8555768132209778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -9.8403422161936760e-03</internalNodes>
          <leafValues>
            2.2741690278053284e-01 -9.3989737331867218e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -5.8609791100025177e-02</internalNodes>
          <leafValues>
            -5.3432565927505493e-01 4.0401794016361237e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -1.0764843318611383e-04</internalNodes>
          <leafValues>
            -1.9480204582214355e-01 1.0189423710107803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -2.1808068268001080e-03</internalNodes>
          <leafValues>
            1.5837714076042175e-01 -1.3925923407077789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -4.8985453322529793e-03</internalNodes>
          <leafValues>
            1.5332549810409546e-01 -1.5194869041442871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 3.6497307009994984e-03</internalNodes>
          <leafValues>
            -8.0657161772251129e-02 2.6344561576843262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 5.0546792335808277e-03</internalNodes>
          <leafValues>
            4.8521280288696289e-02 -4.2375594377517700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -4.4866025447845459e-02</internalNodes>
          <leafValues>
            -5.3175747394561768e-01 3.2545678317546844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -2.6274267584085464e-02</internalNodes>
          <leafValues>
            -7.9301112890243530e-01 1.8977958709001541e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 7.9692341387271881e-03</internalNodes>
          <leafValues>
            -7.1936577558517456e-02 2.6344454288482666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -2.3967409506440163e-03</internalNodes>
          <leafValues>
            1.5561154484748840e-01 -1.3558295369148254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -2.1000225841999054e-01</internalNodes>
          <leafValues>
            2.1757452189922333e-01 -9.8457075655460358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -9.2325601726770401e-03</internalNodes>
          <leafValues>
            -5.7872444391250610e-01 3.0131179839372635e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -4.0991911664605141e-03</internalNodes>
          <leafValues>
            2.0413835346698761e-01 -9.3151874840259552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 2.5970400311052799e-03</internalNodes>
          <leafValues>
            3.7961475551128387e-02 -4.8963147401809692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -1.0182374535361305e-04</internalNodes>
          <leafValues>
            -1.5389181673526764e-01 1.0973771661520004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -5.2768220193684101e-03</internalNodes>
          <leafValues>
            2.9171517491340637e-01 -6.2588207423686981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 2.4508773349225521e-03</internalNodes>
          <leafValues>
            -8.8547825813293457e-02 2.2188557684421539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 2.2180045489221811e-03</internalNodes>
          <leafValues>
            3.3784385770559311e-02 -5.1837009191513062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 4.7741220332682133e-03</internalNodes>
          <leafValues>
            -1.1110859364271164e-01 1.7504663765430450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 -9.8351994529366493e-03</internalNodes>
          <leafValues>
            2.2389839589595795e-01 -8.8330551981925964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -1.8434364348649979e-02</internalNodes>
          <leafValues>
            -6.3069844245910645e-01 2.7145331725478172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -1.3108304142951965e-01</internalNodes>
          <leafValues>
            2.2245465219020844e-01 -7.7727429568767548e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -8.0785632133483887e-02</internalNodes>
          <leafValues>
            -2.5023454427719116e-01 9.3135580420494080e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 1.1061266064643860e-02</internalNodes>
          <leafValues>
            2.3926859721541405e-02 -6.4065366983413696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -2.9898004606366158e-02</internalNodes>
          <leafValues>
            1.9075013697147369e-01 -8.6310923099517822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -3.0461256392300129e-04</internalNodes>
          <leafValues>
            1.0141815990209579e-01 -2.0723095536231995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 2.9264669865369797e-03</internalNodes>
          <leafValues>
            -8.8453359901905060e-02 2.0318414270877838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 4.6798130497336388e-03</internalNodes>
          <leafValues>
            -7.2985254228115082e-02 2.1755981445312500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -4.6358592808246613e-02</internalNodes>
          <leafValues>
            -6.2383770942687988e-01 3.3208712935447693e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 1.6119811683893204e-02</internalNodes>
          <leafValues>
            2.0178873091936111e-02 -6.2054914236068726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 3.6647301167249680e-03</internalNodes>
          <leafValues>
            -1.0123756527900696e-01 1.7565490305423737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -6.4211396966129541e-04</internalNodes>
          <leafValues>
            -2.8907188773155212e-01 5.4275203496217728e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -3.2475031912326813e-03</internalNodes>
          <leafValues>
            1.7640466988086700e-01 -8.4972493350505829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 1.3282367959618568e-02</internalNodes>
          <leafValues>
            -9.4360180199146271e-02 2.0861466228961945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 1.0899445042014122e-03</internalNodes>
          <leafValues>
            -1.3855504989624023e-01 1.2680862843990326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 2.3516915738582611e-02</internalNodes>
          <leafValues>
            1.9071234390139580e-02 -8.3046424388885498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -7.1699498221278191e-05</internalNodes>
          <leafValues>
            9.8101347684860229e-02 -1.5853171050548553e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -2.7208741754293442e-02</internalNodes>
          <leafValues>
            -3.7666159868240356e-01 4.6536691486835480e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 6.4117774367332458e-02</internalNodes>
          <leafValues>
            3.0268231406807899e-02 -4.4092759490013123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 7.8757072333246469e-04</internalNodes>
          <leafValues>
            -7.1974329650402069e-02 2.1601013839244843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -1.0098185390233994e-02</internalNodes>
          <leafValues>
            -6.6337013244628906e-01 2.4761520326137543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -8.6142970249056816e-03</internalNodes>
          <leafValues>
            -5.5008941888809204e-01 2.4190692231059074e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -7.9529127106070518e-03</internalNodes>
          <leafValues>
            1.5444196760654449e-01 -9.8117597401142120e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 3.4040855243802071e-03</internalNodes>
          <leafValues>
            -8.7749727070331573e-02 2.0579265058040619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.4155855178833008e-02</internalNodes>
          <leafValues>
            -2.6573744416236877e-01 5.4694604128599167e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 2.1045502275228500e-02</internalNodes>
          <leafValues>
            5.1325466483831406e-02 -3.1355220079421997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 4.7483626753091812e-02</internalNodes>
          <leafValues>
            2.3034598678350449e-02 -6.1087286472320557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -5.8175306767225266e-03</internalNodes>
          <leafValues>
            -3.4449610114097595e-01 3.9031591266393661e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -5.7440553791821003e-04</internalNodes>
          <leafValues>
            1.1830613762140274e-01 -1.1668214946985245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -5.2021201699972153e-02</internalNodes>
          <leafValues>
            2.0198337733745575e-01 -8.8982351124286652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 1.9654016941785812e-03</internalNodes>
          <leafValues>
            -1.0983657091856003e-01 1.3895906507968903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -1.3013976812362671e-01</internalNodes>
          <leafValues>
            3.6162430047988892e-01 -4.1622031480073929e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -1.0717104375362396e-01</internalNodes>
          <leafValues>
            -5.1742076873779297e-01 3.0858229845762253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -5.0475776195526123e-02</internalNodes>
          <leafValues>
            -7.0628130435943604e-01 1.6161790117621422e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 3.2753091305494308e-02</internalNodes>
          <leafValues>
            -5.9462610632181168e-02 2.5384426116943359e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>83</maxWeakCount>
      <stageThreshold>-1.1967715080827475e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 435 1.4129599556326866e-02</internalNodes>
          <leafValues>
            -2.7921092510223389e-01 2.7286207675933838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -1.1821843683719635e-02</internalNodes>
          <leafValues>
            3.0883577466011047e-01 -1.8924385309219360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -7.2451578453183174e-03</internalNodes>
          <leafValues>
            2.8577861189842224e-01 -1.4621287584304810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -1.7190093785757199e-05</internalNodes>
          <leafValues>
            5.6973397731781006e-02 -3.7093231081962585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 7.1132175624370575e-02</internalNodes>
          <leafValues>
            1.1436592042446136e-01 -5.5571544170379639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 -3.3223755657672882e-02</internalNodes>
          <leafValues>
            -3.0117323994636536e-01 7.0187002420425415e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -2.2705338778905571e-04</internalNodes>
          <leafValues>
            1.1195132136344910e-01 -2.7320745587348938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 3.6428000312298536e-03</internalNodes>
          <leafValues>
            -1.0461965948343277e-01 2.4141196906566620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 2.8828654903918505e-03</internalNodes>
          <leafValues>
            -1.1379782855510712e-01 2.2498044371604919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -1.2220421805977821e-02</internalNodes>
          <leafValues>
            -6.0702532529830933e-01 5.5566497147083282e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 2.1839356049895287e-03</internalNodes>
          <leafValues>
            4.5582957565784454e-02 -4.5196300745010376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -9.4181869644671679e-04</internalNodes>
          <leafValues>
            1.4977096021175385e-01 -1.5292738378047943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -9.0451560914516449e-02</internalNodes>
          <leafValues>
            -4.2135709524154663e-01 5.5576052516698837e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -1.1429775506258011e-02</internalNodes>
          <leafValues>
            2.7838626503944397e-01 -7.9977869987487793e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -7.8746713697910309e-03</internalNodes>
          <leafValues>
            -2.1288353204727173e-01 9.4199307262897491e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 3.3101942390203476e-03</internalNodes>
          <leafValues>
            6.1530925333499908e-02 -3.8287749886512756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -5.5286358110606670e-03</internalNodes>
          <leafValues>
            2.2504554688930511e-01 -9.5869615674018860e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -5.0027261022478342e-04</internalNodes>
          <leafValues>
            -3.1213280558586121e-01 6.2885113060474396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -8.9420285075902939e-04</internalNodes>
          <leafValues>
            1.3819622993469238e-01 -1.5642336010932922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -5.9846839867532253e-03</internalNodes>
          <leafValues>
            -4.8365053534507751e-01 4.1483148932456970e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 9.5207907725125551e-04</internalNodes>
          <leafValues>
            -9.9367059767246246e-02 1.9572691619396210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -6.7752301692962646e-01</internalNodes>
          <leafValues>
            5.4882699251174927e-01 -3.4187905490398407e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 4.4594696373678744e-04</internalNodes>
          <leafValues>
            -1.8308395147323608e-01 1.1927375942468643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -1.9208351659472100e-05</internalNodes>
          <leafValues>
            1.1072774231433868e-01 -1.7155656218528748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -6.6796089522540569e-03</internalNodes>
          <leafValues>
            1.9010567665100098e-01 -1.3020260632038116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 9.8320524557493627e-05</internalNodes>
          <leafValues>
            8.3850406110286713e-02 -2.7513056993484497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 -1.7569807171821594e-01</internalNodes>
          <leafValues>
            -8.3943456411361694e-01 1.7621940001845360e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -7.0890323258936405e-03</internalNodes>
          <leafValues>
            2.0833142101764679e-01 -7.9486414790153503e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 3.0366804450750351e-02</internalNodes>
          <leafValues>
            -6.5750218927860260e-02 2.7784600853919983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 5.0758058205246925e-03</internalNodes>
          <leafValues>
            -6.3875965774059296e-02 2.4302433431148529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -6.8508632481098175e-02</internalNodes>
          <leafValues>
            -6.3867568969726562e-01 2.5275863707065582e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -7.8946575522422791e-03</internalNodes>
          <leafValues>
            1.8055902421474457e-01 -9.2096038162708282e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 -1.0559276677668095e-02</internalNodes>
          <leafValues>
            -5.6932258605957031e-01 2.7818996459245682e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -2.6255983114242554e-01</internalNodes>
          <leafValues>
            3.1208255887031555e-01 -5.7088918983936310e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -3.9543345337733626e-05</internalNodes>
          <leafValues>
            1.2443201243877411e-01 -1.5660005807876587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 6.2336458358913660e-04</internalNodes>
          <leafValues>
            -9.0696401894092560e-02 1.8410682678222656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -1.7077135853469372e-03</internalNodes>
          <leafValues>
            1.3305817544460297e-01 -1.2535217404365540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 2.3651306983083487e-03</internalNodes>
          <leafValues>
            -8.1288039684295654e-02 2.4812956154346466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -1.2867966294288635e-01</internalNodes>
          <leafValues>
            -6.8339747190475464e-01 2.6668131351470947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -3.0131586827337742e-03</internalNodes>
          <leafValues>
            -4.0864911675453186e-01 3.6978255957365036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 1.1498698964715004e-02</internalNodes>
          <leafValues>
            2.0377177745103836e-02 -7.5410908460617065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 5.1244650967419147e-04</internalNodes>
          <leafValues>
            5.7577874511480331e-02 -2.5472310185432434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 1.2425867840647697e-02</internalNodes>
          <leafValues>
            -3.9092123508453369e-02 4.3311792612075806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 1.6064561903476715e-02</internalNodes>
          <leafValues>
            -6.0885742306709290e-02 2.4954169988632202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -4.1368962265551090e-03</internalNodes>
          <leafValues>
            -2.8768563270568848e-01 5.6772120296955109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 7.7609807252883911e-02</internalNodes>
          <leafValues>
            3.5607323050498962e-02 -4.4761836528778076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 3.5164265427738428e-03</internalNodes>
          <leafValues>
            -1.2195055931806564e-01 1.2444712966680527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -4.4580904068425298e-04</internalNodes>
          <leafValues>
            9.4436220824718475e-02 -1.7589397728443146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 2.7583092451095581e-02</internalNodes>
          <leafValues>
            -3.6181058734655380e-02 4.4632172584533691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -2.8648475185036659e-02</internalNodes>
          <leafValues>
            -7.1833008527755737e-01 2.2820495069026947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -7.1007362566888332e-03</internalNodes>
          <leafValues>
            1.4042785763740540e-01 -1.0149460285902023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 3.9125122129917145e-03</internalNodes>
          <leafValues>
            -7.1978829801082611e-02 2.4067236483097076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -2.9500463977456093e-02</internalNodes>
          <leafValues>
            -4.5517224073410034e-01 4.0088512003421783e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -1.8609554899740033e-05</internalNodes>
          <leafValues>
            -1.3127520680427551e-01 1.0642410069704056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -2.8733161743730307e-03</internalNodes>
          <leafValues>
            -8.5301870107650757e-01 1.6495937481522560e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 8.8103059679269791e-03</internalNodes>
          <leafValues>
            -9.0035781264305115e-02 1.6048823297023773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 7.0764340460300446e-02</internalNodes>
          <leafValues>
            5.7623997330665588e-02 -2.6469859480857849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -1.5284112305380404e-04</internalNodes>
          <leafValues>
            1.0668367892503738e-01 -1.4126704633235931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -1.1512964963912964e-02</internalNodes>
          <leafValues>
            4.1007521748542786e-01 -3.5580679774284363e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 5.9244025032967329e-04</internalNodes>
          <leafValues>
            -1.1437515169382095e-01 1.2490807473659515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 2.1594938635826111e-01</internalNodes>
          <leafValues>
            2.1096009761095047e-02 -6.8294841051101685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 1.3687040191143751e-03</internalNodes>
          <leafValues>
            -1.2084208428859711e-01 1.2290126830339432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 2.6648181676864624e-01</internalNodes>
          <leafValues>
            2.3281047120690346e-02 -7.0686143636703491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 1.2561022595036775e-04</internalNodes>
          <leafValues>
            7.8723400831222534e-02 -1.7722859978675842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 8.0966576933860779e-03</internalNodes>
          <leafValues>
            -5.4440636187791824e-02 2.7480694651603699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -4.9375844001770020e-01</internalNodes>
          <leafValues>
            5.7602095603942871e-01 -2.5276189669966698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 4.9151834100484848e-03</internalNodes>
          <leafValues>
            -1.0957732051610947e-01 1.4034157991409302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -9.8642951343208551e-05</internalNodes>
          <leafValues>
            8.7838515639305115e-02 -1.7064718902111053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 4.0413334965705872e-02</internalNodes>
          <leafValues>
            2.6336345821619034e-02 -6.0693728923797607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 9.0153738856315613e-03</internalNodes>
          <leafValues>
            2.0226992666721344e-02 -6.1319202184677124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -5.9352377429604530e-03</internalNodes>
          <leafValues>
            1.9884301722049713e-01 -7.9132817685604095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 3.6421262193471193e-03</internalNodes>
          <leafValues>
            -6.9866620004177094e-02 2.0095463097095490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -4.6481437981128693e-02</internalNodes>
          <leafValues>
            -5.0629055500030518e-01 3.3746033906936646e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -7.0069944486021996e-03</internalNodes>
          <leafValues>
            1.9647583365440369e-01 -7.2794981300830841e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -1.1888010427355766e-02</internalNodes>
          <leafValues>
            -4.7728201746940613e-01 2.8931070119142532e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -7.6644651591777802e-02</internalNodes>
          <leafValues>
            -7.1791762113571167e-01 1.7509056255221367e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -6.8581877276301384e-03</internalNodes>
          <leafValues>
            -6.0170018672943115e-01 1.9555140286684036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 6.5108784474432468e-03</internalNodes>
          <leafValues>
            -4.8382632434368134e-02 3.1236883997917175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -1.2792099732905626e-03</internalNodes>
          <leafValues>
            -3.8621798157691956e-01 3.5033609718084335e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -1.2106451392173767e-01</internalNodes>
          <leafValues>
            2.3078842461109161e-01 -5.6798014789819717e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -8.6768716573715210e-03</internalNodes>
          <leafValues>
            -4.3093010783195496e-01 3.3059127628803253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 1.7783868825063109e-03</internalNodes>
          <leafValues>
            -8.2612462341785431e-02 1.7513594031333923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 5.7362038642168045e-03</internalNodes>
          <leafValues>
            -7.7228046953678131e-02 1.9151365756988525e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2737446082755923e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 513 9.4126546755433083e-03</internalNodes>
          <leafValues>
            -1.7948718369007111e-01 4.0373679995536804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -1.8561701290309429e-03</internalNodes>
          <leafValues>
            1.9267676770687103e-01 -2.5027737021446228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -5.4118107073009014e-03</internalNodes>
          <leafValues>
            2.0010021328926086e-01 -1.8883809447288513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -4.6119140461087227e-03</internalNodes>
          <leafValues>
            2.6106807589530945e-01 -1.0834664106369019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -5.0350988749414682e-04</internalNodes>
          <leafValues>
            -3.6875817179679871e-01 5.3929917514324188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 1.1328132823109627e-02</internalNodes>
          <leafValues>
            -1.5792094171047211e-01 1.4886866509914398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 1.4652865938842297e-03</internalNodes>
          <leafValues>
            -1.2784937024116516e-01 2.0153051614761353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -1.7751246559782885e-05</internalNodes>
          <leafValues>
            1.9954197108745575e-01 -1.4580699801445007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 1.4850113540887833e-02</internalNodes>
          <leafValues>
            1.6152406111359596e-02 -4.9253782629966736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 -1.4324489166028798e-04</internalNodes>
          <leafValues>
            -2.1141466498374939e-01 1.0809005796909332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -3.9332886226475239e-03</internalNodes>
          <leafValues>
            2.9128989577293396e-01 -6.6241674125194550e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -4.2963217128999531e-04</internalNodes>
          <leafValues>
            1.2068659067153931e-01 -1.6520257294178009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -1.2158567551523447e-03</internalNodes>
          <leafValues>
            -3.3046793937683105e-01 6.1910554766654968e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 -5.0177099183201790e-04</internalNodes>
          <leafValues>
            1.0585936903953552e-01 -1.9793304800987244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 3.9401650428771973e-04</internalNodes>
          <leafValues>
            8.4184437990188599e-02 -2.6767465472221375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -8.4938863292336464e-03</internalNodes>
          <leafValues>
            2.1029408276081085e-01 -1.0783001780509949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 2.9749963432550430e-03</internalNodes>
          <leafValues>
            -8.3433054387569427e-02 2.3114354908466339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 2.1420790289994329e-04</internalNodes>
          <leafValues>
            -1.7005912959575653e-01 1.1650136113166809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 3.6929987836629152e-03</internalNodes>
          <leafValues>
            4.3960332870483398e-02 -4.4012778997421265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -6.7196246236562729e-03</internalNodes>
          <leafValues>
            -6.8905436992645264e-01 2.1756043657660484e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -1.9098515808582306e-01</internalNodes>
          <leafValues>
            2.2285170853137970e-01 -8.3332084119319916e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 1.5876214951276779e-02</internalNodes>
          <leafValues>
            -1.0562673211097717e-01 2.1701602637767792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 4.8718415200710297e-03</internalNodes>
          <leafValues>
            -1.4052422344684601e-01 1.4822961390018463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 1.9881911575794220e-03</internalNodes>
          <leafValues>
            5.1654987037181854e-02 -3.2916018366813660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 1.5632610768079758e-02</internalNodes>
          <leafValues>
            -8.7854884564876556e-02 2.0130589604377747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -1.4312607236206532e-02</internalNodes>
          <leafValues>
            2.2631485760211945e-01 -8.0511875450611115e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -2.2558167576789856e-02</internalNodes>
          <leafValues>
            -4.5518994331359863e-01 4.8030335456132889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -3.0344417318701744e-03</internalNodes>
          <leafValues>
            1.8350979685783386e-01 -9.8984248936176300e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -5.6651377235539258e-05</internalNodes>
          <leafValues>
            6.9433748722076416e-02 -2.2154113650321960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -9.3156527727842331e-03</internalNodes>
          <leafValues>
            -3.6196985840797424e-01 4.9194060266017914e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -2.9031629674136639e-03</internalNodes>
          <leafValues>
            2.0741891860961914e-01 -7.8772678971290588e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -3.1791470246389508e-04</internalNodes>
          <leafValues>
            1.1028880625963211e-01 -1.3973300158977509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 1.1758945882320404e-02</internalNodes>
          <leafValues>
            2.0881121978163719e-02 -6.9517654180526733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -1.2264878023415804e-03</internalNodes>
          <leafValues>
            1.7684641480445862e-01 -8.7022811174392700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.3796288985759020e-03</internalNodes>
          <leafValues>
            1.2585520744323730e-01 -1.3738211989402771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 6.0338145121932030e-03</internalNodes>
          <leafValues>
            -7.4306339025497437e-02 2.6047861576080322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -1.5543546396656893e-05</internalNodes>
          <leafValues>
            1.0489591211080551e-01 -1.5425293147563934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 2.4534324184060097e-02</internalNodes>
          <leafValues>
            2.5245118886232376e-02 -6.0794186592102051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -4.5101707801222801e-03</internalNodes>
          <leafValues>
            2.3519349098205566e-01 -6.8910531699657440e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 -1.0969039984047413e-02</internalNodes>
          <leafValues>
            1.4747782051563263e-01 -1.0284701734781265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -2.2282329155132174e-05</internalNodes>
          <leafValues>
            6.9044865667819977e-02 -2.1790175139904022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 2.7031721547245979e-03</internalNodes>
          <leafValues>
            3.4229688346385956e-02 -4.0824055671691895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 1.1818699538707733e-02</internalNodes>
          <leafValues>
            -5.0663862377405167e-02 3.3380681276321411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 3.6486086901277304e-04</internalNodes>
          <leafValues>
            9.0939112007617950e-02 -1.6839030385017395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 1.9905589520931244e-02</internalNodes>
          <leafValues>
            2.6583820581436157e-02 -4.5564126968383789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 1.5851436182856560e-03</internalNodes>
          <leafValues>
            -9.0657927095890045e-02 1.4528273046016693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 8.7866589426994324e-02</internalNodes>
          <leafValues>
            2.5177303701639175e-02 -6.6836220026016235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 3.6269664764404297e-01</internalNodes>
          <leafValues>
            -4.1492745280265808e-02 3.5938128829002380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -6.7424438893795013e-03</internalNodes>
          <leafValues>
            1.5401563048362732e-01 -9.4268076121807098e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 7.9209685325622559e-02</internalNodes>
          <leafValues>
            3.3346019685268402e-02 -4.8085278272628784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 1.1622698046267033e-02</internalNodes>
          <leafValues>
            -4.8433534801006317e-02 2.9915091395378113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -2.1198040340095758e-03</internalNodes>
          <leafValues>
            1.6912937164306641e-01 -9.4923116266727448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -4.2349189519882202e-02</internalNodes>
          <leafValues>
            -9.1712993383407593e-01 1.4578324742615223e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -1.6554037574678659e-04</internalNodes>
          <leafValues>
            -1.7553602159023285e-01 7.4602931737899780e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.6837132871150970e-02</internalNodes>
          <leafValues>
            1.3722699880599976e-01 -1.0326701402664185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 9.4343964010477066e-03</internalNodes>
          <leafValues>
            5.0413537770509720e-02 -2.7440741658210754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -1.4326736330986023e-02</internalNodes>
          <leafValues>
            -6.8832498788833618e-01 1.7913812771439552e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 4.7977147623896599e-03</internalNodes>
          <leafValues>
            -6.1468064785003662e-02 2.1413904428482056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 8.1561068072915077e-03</internalNodes>
          <leafValues>
            2.1945100277662277e-02 -6.0774087905883789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -1.8714992620516568e-05</internalNodes>
          <leafValues>
            7.5342431664466858e-02 -1.6480025649070740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -9.8667910788208246e-04</internalNodes>
          <leafValues>
            1.6872215270996094e-01 -7.5315713882446289e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -8.3921081386506557e-04</internalNodes>
          <leafValues>
            9.0562663972377777e-02 -1.4496606588363647e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 -2.1548384428024292e-01</internalNodes>
          <leafValues>
            2.0784437656402588e-01 -7.8275680541992188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 8.5217589512467384e-03</internalNodes>
          <leafValues>
            -1.1217892915010452e-01 1.3165324926376343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 1.3022532220929861e-03</internalNodes>
          <leafValues>
            -9.0058937668800354e-02 1.6695748269557953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -3.2348493114113808e-03</internalNodes>
          <leafValues>
            2.1858528256416321e-01 -6.1151485890150070e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -3.9352728053927422e-03</internalNodes>
          <leafValues>
            1.3030694425106049e-01 -9.8226904869079590e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -1.6848489642143250e-02</internalNodes>
          <leafValues>
            -5.1345300674438477e-01 2.5445006787776947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 3.6343596875667572e-02</internalNodes>
          <leafValues>
            -3.7748839706182480e-02 3.6267438530921936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 6.8274084478616714e-03</internalNodes>
          <leafValues>
            -9.8970584571361542e-02 1.5016369521617889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -6.5262978896498680e-03</internalNodes>
          <leafValues>
            1.8178252875804901e-01 -8.8251903653144836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 7.4152196757495403e-03</internalNodes>
          <leafValues>
            -8.1342548131942749e-02 1.5600162744522095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 5.8249495923519135e-03</internalNodes>
          <leafValues>
            -5.4445609450340271e-02 2.5662976503372192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 3.5824025981128216e-03</internalNodes>
          <leafValues>
            1.9906526431441307e-02 -7.6176488399505615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 1.1335321702063084e-02</internalNodes>
          <leafValues>
            -6.5826848149299622e-02 2.0376221835613251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 9.8142325878143311e-03</internalNodes>
          <leafValues>
            3.8616690784692764e-02 -3.4033226966857910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 1.0756777599453926e-02</internalNodes>
          <leafValues>
            1.9493203610181808e-02 -6.3845604658126831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 6.3389744609594345e-03</internalNodes>
          <leafValues>
            -7.0302829146385193e-02 1.8543013930320740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 -1.9817911088466644e-01</internalNodes>
          <leafValues>
            6.1149364709854126e-01 -2.2693131119012833e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -1.4857149124145508e-01</internalNodes>
          <leafValues>
            -5.7567584514617920e-01 2.5037229061126709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 1.4509903267025948e-03</internalNodes>
          <leafValues>
            -7.5947619974613190e-02 1.7505729198455811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -3.5313278436660767e-02</internalNodes>
          <leafValues>
            -5.7872861623764038e-01 2.5240315124392509e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -1.3578837970271707e-03</internalNodes>
          <leafValues>
            1.2547372281551361e-01 -1.0729735344648361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -1.0240087285637856e-03</internalNodes>
          <leafValues>
            -1.8471175432205200e-01 7.3880761861801147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -1.8174060387536883e-03</internalNodes>
          <leafValues>
            1.3369186222553253e-01 -8.9983619749546051e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -7.7787321060895920e-05</internalNodes>
          <leafValues>
            1.0179910063743591e-01 -1.6160069406032562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -2.1015040110796690e-03</internalNodes>
          <leafValues>
            -2.1098425984382629e-01 6.6547632217407227e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -2.0157173275947571e-02</internalNodes>
          <leafValues>
            -1.2612947821617126e-01 9.9779658019542694e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -1.8154426943510771e-03</internalNodes>
          <leafValues>
            2.0922765135765076e-01 -6.1275932937860489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -6.8125568330287933e-02</internalNodes>
          <leafValues>
            2.9251092672348022e-01 -4.1678197681903839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 4.6638338826596737e-03</internalNodes>
          <leafValues>
            3.9803311228752136e-02 -3.6316543817520142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -3.2191470265388489e-02</internalNodes>
          <leafValues>
            6.4981830120086670e-01 -2.2166637703776360e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 8.4897375199943781e-04</internalNodes>
          <leafValues>
            -1.2597949802875519e-01 1.1224172264337540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 -6.1667859554290771e-03</internalNodes>
          <leafValues>
            2.0418490469455719e-01 -6.3567221164703369e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 1.1541003186721355e-04</internalNodes>
          <leafValues>
            6.1148207634687424e-02 -2.0828802883625031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 1.0175828356295824e-03</internalNodes>
          <leafValues>
            -8.0867581069469452e-02 1.6000404953956604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -5.8375953813083470e-05</internalNodes>
          <leafValues>
            9.1484323143959045e-02 -1.3150532543659210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 6.4447462558746338e-02</internalNodes>
          <leafValues>
            -3.9743460714817047e-02 3.8529753684997559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -4.2879413813352585e-03</internalNodes>
          <leafValues>
            1.0511630773544312e-01 -1.2278130650520325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -8.0737121403217316e-02</internalNodes>
          <leafValues>
            1.5468131005764008e-01 -9.8323501646518707e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2896780725568533e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 605 -1.8429089337587357e-02</internalNodes>
          <leafValues>
            3.9683932065963745e-01 -1.5798671543598175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -7.8473970293998718e-02</internalNodes>
          <leafValues>
            2.0885321497917175e-01 -1.9057008624076843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 -4.6489168889820576e-03</internalNodes>
          <leafValues>
            2.1560014784336090e-01 -1.5104642510414124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -3.5008339909836650e-04</internalNodes>
          <leafValues>
            3.4390565007925034e-02 -3.8054439425468445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -1.4720270410180092e-02</internalNodes>
          <leafValues>
            -2.5509527325630188e-01 1.0519538819789886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -1.6955651808530092e-03</internalNodes>
          <leafValues>
            -2.6370611786842346e-01 9.4756603240966797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 1.8555986462160945e-03</internalNodes>
          <leafValues>
            6.1108876019716263e-02 -2.8409409523010254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 2.7326145209372044e-03</internalNodes>
          <leafValues>
            -6.6703669726848602e-02 2.8815415501594543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -5.3901353385299444e-04</internalNodes>
          <leafValues>
            1.8973039090633392e-01 -1.0879220813512802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -6.4279511570930481e-04</internalNodes>
          <leafValues>
            1.1075839400291443e-01 -1.7943562567234039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -4.9830327043309808e-04</internalNodes>
          <leafValues>
            -3.1413736939430237e-01 6.7162454128265381e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 4.3423919123597443e-04</internalNodes>
          <leafValues>
            7.0174135267734528e-02 -3.2579293847084045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 5.5516418069601059e-03</internalNodes>
          <leafValues>
            -8.9041955769062042e-02 2.3269230127334595e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -1.0244270786643028e-02</internalNodes>
          <leafValues>
            2.5067472457885742e-01 -7.4151083827018738e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -4.9706351011991501e-02</internalNodes>
          <leafValues>
            -2.7652063965797424e-01 7.4305020272731781e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -4.6508340165019035e-03</internalNodes>
          <leafValues>
            1.9181840121746063e-01 -1.0338184982538223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 3.4678336232900620e-03</internalNodes>
          <leafValues>
            1.0487054288387299e-01 -3.0784305930137634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -6.2324646860361099e-03</internalNodes>
          <leafValues>
            1.5234968066215515e-01 -1.2167212367057800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -9.0586772421374917e-04</internalNodes>
          <leafValues>
            2.5284436345100403e-01 -6.2795996665954590e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 3.8720730226486921e-03</internalNodes>
          <leafValues>
            -1.0256389528512955e-01 1.7874309420585632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -2.4451295030303299e-04</internalNodes>
          <leafValues>
            -2.2659696638584137e-01 7.8338421881198883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 -7.1379268774762750e-04</internalNodes>
          <leafValues>
            1.1391069740056992e-01 -1.7467053234577179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.8484449246898293e-03</internalNodes>
          <leafValues>
            -3.7822762131690979e-01 3.8417965173721313e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 -6.0108704492449760e-03</internalNodes>
          <leafValues>
            -3.0655622482299805e-01 5.3621605038642883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -1.8223562836647034e-01</internalNodes>
          <leafValues>
            4.6815097332000732e-01 -2.8607089072465897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -3.0967488419264555e-03</internalNodes>
          <leafValues>
            -6.3941866159439087e-01 2.2135855630040169e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -1.0434591677039862e-03</internalNodes>
          <leafValues>
            1.8569815158843994e-01 -7.6642237603664398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -6.2323987483978271e-02</internalNodes>
          <leafValues>
            -6.0804605484008789e-01 2.1990530192852020e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 9.0159848332405090e-03</internalNodes>
          <leafValues>
            -5.9175219386816025e-02 2.5336724519729614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 4.3677883222699165e-03</internalNodes>
          <leafValues>
            -6.9808363914489746e-02 2.0343291759490967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 -4.8264889046549797e-03</internalNodes>
          <leafValues>
            1.2529705464839935e-01 -1.1550863087177277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -2.1492868661880493e-02</internalNodes>
          <leafValues>
            1.7644305527210236e-01 -8.3449997007846832e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -2.1545046940445900e-02</internalNodes>
          <leafValues>
            1.8565090000629425e-01 -8.6268112063407898e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 8.4506552666425705e-03</internalNodes>
          <leafValues>
            -4.7060307115316391e-02 3.0576294660568237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 4.6930421143770218e-02</internalNodes>
          <leafValues>
            2.0559743046760559e-02 -7.3929381370544434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -5.8899135328829288e-03</internalNodes>
          <leafValues>
            -4.7130885720252991e-01 2.2986996918916702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -5.1385741680860519e-03</internalNodes>
          <leafValues>
            1.5630400180816650e-01 -8.3479054272174835e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 8.1526376307010651e-03</internalNodes>
          <leafValues>
            -7.3828294873237610e-02 2.0086431503295898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -4.2805424891412258e-03</internalNodes>
          <leafValues>
            9.5601275563240051e-02 -1.5818719565868378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -4.1399878263473511e-01</internalNodes>
          <leafValues>
            3.4669739007949829e-01 -4.2638905346393585e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 2.4209723051171750e-04</internalNodes>
          <leafValues>
            -1.2728184461593628e-01 1.2101978063583374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 8.8193025439977646e-03</internalNodes>
          <leafValues>
            -5.5077638477087021e-02 2.7909773588180542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 5.7153612375259399e-02</internalNodes>
          <leafValues>
            7.1185015141963959e-02 -2.4161432683467865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 8.4475409239530563e-03</internalNodes>
          <leafValues>
            4.2830772697925568e-02 -3.3506393432617188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 -6.7062769085168839e-03</internalNodes>
          <leafValues>
            2.0428231358528137e-01 -7.0070460438728333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 -4.6243885299190879e-04</internalNodes>
          <leafValues>
            -2.2791895270347595e-01 5.3744912147521973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 6.5161727368831635e-02</internalNodes>
          <leafValues>
            -6.2099330127239227e-02 2.0194216072559357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -4.5232108095660806e-04</internalNodes>
          <leafValues>
            9.5178693532943726e-02 -1.7200085520744324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -2.9117017984390259e-03</internalNodes>
          <leafValues>
            -2.7984184026718140e-01 4.8745550215244293e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -1.9364748150110245e-02</internalNodes>
          <leafValues>
            3.8993814587593079e-01 -3.2678317278623581e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 -5.3575313650071621e-03</internalNodes>
          <leafValues>
            1.3313470780849457e-01 -1.0199290513992310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 4.0474232286214828e-02</internalNodes>
          <leafValues>
            -2.8628734871745110e-02 5.9451770782470703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -2.2181071472004987e-05</internalNodes>
          <leafValues>
            7.9345524311065674e-02 -1.7529949545860291e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -1.2360822875052691e-03</internalNodes>
          <leafValues>
            1.7945235967636108e-01 -7.2379469871520996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 1.5512306708842516e-04</internalNodes>
          <leafValues>
            5.3287941962480545e-02 -2.5293061137199402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 1.7498608678579330e-02</internalNodes>
          <leafValues>
            -7.9225368797779083e-02 1.6991971433162689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 9.9718780256807804e-04</internalNodes>
          <leafValues>
            -8.7271712720394135e-02 1.5696649253368378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -1.3806816190481186e-02</internalNodes>
          <leafValues>
            -4.4101971387863159e-01 3.1428378075361252e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -2.9747402295470238e-02</internalNodes>
          <leafValues>
            1.3504783809185028e-01 -1.0501200705766678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 5.0413869321346283e-03</internalNodes>
          <leafValues>
            -8.7099246680736542e-02 1.7854037880897522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -1.9942887593060732e-04</internalNodes>
          <leafValues>
            -1.2102745473384857e-01 1.1033725738525391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 1.3420212082564831e-02</internalNodes>
          <leafValues>
            -3.9979524910449982e-02 3.3559033274650574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 1.1868011206388474e-03</internalNodes>
          <leafValues>
            -9.5793157815933228e-02 1.2782973051071167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -6.0856528580188751e-03</internalNodes>
          <leafValues>
            1.4552888274192810e-01 -9.8088659346103668e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -9.7332950681447983e-03</internalNodes>
          <leafValues>
            2.0578639209270477e-01 -6.4401678740978241e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 1.2695370241999626e-04</internalNodes>
          <leafValues>
            7.9339407384395599e-02 -1.6411688923835754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -6.0459747910499573e-03</internalNodes>
          <leafValues>
            -4.8832201957702637e-01 2.3134693503379822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -6.1692120507359505e-03</internalNodes>
          <leafValues>
            1.5466940402984619e-01 -8.4600523114204407e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 1.7765352968126535e-03</internalNodes>
          <leafValues>
            -8.1596352159976959e-02 1.8347151577472687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 1.0737862437963486e-02</internalNodes>
          <leafValues>
            2.5708464905619621e-02 -5.4896408319473267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -4.3524757027626038e-02</internalNodes>
          <leafValues>
            -6.9254350662231445e-01 1.4017662964761257e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -1.4980364590883255e-02</internalNodes>
          <leafValues>
            -5.9404456615447998e-01 1.5653675422072411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 -4.4285398907959461e-03</internalNodes>
          <leafValues>
            1.2185199558734894e-01 -9.7558885812759399e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -5.0475203897804022e-04</internalNodes>
          <leafValues>
            1.3444191217422485e-01 -8.7154887616634369e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -3.7197291851043701e-01</internalNodes>
          <leafValues>
            5.5678343772888184e-01 -2.2247873246669769e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -9.4264268409460783e-04</internalNodes>
          <leafValues>
            2.1311737596988678e-01 -5.4741568863391876e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -1.3529735803604126e-01</internalNodes>
          <leafValues>
            -7.1590417623519897e-01 1.6546657308936119e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -3.8232460618019104e-02</internalNodes>
          <leafValues>
            -3.4638482332229614e-01 3.0934697017073631e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 9.5254385471343994e-01</internalNodes>
          <leafValues>
            -3.3139605075120926e-02 5.0722754001617432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -3.0663085635751486e-04</internalNodes>
          <leafValues>
            -1.9388259947299957e-01 6.3619993627071381e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 -1.0180352255702019e-03</internalNodes>
          <leafValues>
            7.8914947807788849e-02 -1.4799809455871582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 2.4539949372410774e-03</internalNodes>
          <leafValues>
            -1.3590586185455322e-01 9.9440082907676697e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 2.6850843429565430e-01</internalNodes>
          <leafValues>
            1.2727519497275352e-02 -7.1841603517532349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 4.7556169331073761e-02</internalNodes>
          <leafValues>
            1.2624960392713547e-02 -7.9415768384933472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 4.4180881232023239e-03</internalNodes>
          <leafValues>
            -5.7771917432546616e-02 2.2561889886856079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 3.4014508128166199e-02</internalNodes>
          <leafValues>
            1.3615533709526062e-02 -9.2549079656600952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -1.1900530662387609e-03</internalNodes>
          <leafValues>
            1.6516678035259247e-01 -7.1636423468589783e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 6.7371092736721039e-03</internalNodes>
          <leafValues>
            2.2623371332883835e-02 -5.3462427854537964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 3.8175214082002640e-02</internalNodes>
          <leafValues>
            -3.6655090749263763e-02 3.3663922548294067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -7.1965735405683517e-03</internalNodes>
          <leafValues>
            -5.4746943712234497e-01 2.3647801950573921e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -1.7129194457083941e-03</internalNodes>
          <leafValues>
            1.1329042911529541e-01 -1.0204631835222244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -9.6462172223255038e-04</internalNodes>
          <leafValues>
            1.0075025260448456e-01 -1.2610140442848206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 9.3320049345493317e-03</internalNodes>
          <leafValues>
            -7.3632165789604187e-02 1.6465377807617188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -1.5607333625666797e-04</internalNodes>
          <leafValues>
            1.0440706461668015e-01 -1.2080229818820953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 4.5025553554296494e-03</internalNodes>
          <leafValues>
            -5.1584120839834213e-02 2.4233689904212952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -2.8956206515431404e-03</internalNodes>
          <leafValues>
            2.4511460959911346e-01 -5.0329919904470444e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 1.2964671850204468e-01</internalNodes>
          <leafValues>
            -2.7829119935631752e-02 4.3378490209579468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 4.4810667634010315e-02</internalNodes>
          <leafValues>
            3.7670288234949112e-02 -3.2468304038047791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -2.4691985454410315e-03</internalNodes>
          <leafValues>
            -3.1763288378715515e-01 3.3469360321760178e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 3.3250026172026992e-04</internalNodes>
          <leafValues>
            -1.1371642351150513e-01 9.4611398875713348e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2219632901251316e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 8 -1.0531452298164368e-01</internalNodes>
          <leafValues>
            3.7785151600837708e-01 -1.6299875080585480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 1.8633343279361725e-03</internalNodes>
          <leafValues>
            -2.0953786373138428e-01 2.1489125490188599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -5.7610208168625832e-03</internalNodes>
          <leafValues>
            1.6646964848041534e-01 -1.8568004667758942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -6.2964943936094642e-05</internalNodes>
          <leafValues>
            1.0994215309619904e-01 -2.4065236747264862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 -7.5770029798150063e-04</internalNodes>
          <leafValues>
            5.6188620626926422e-02 -2.7865153551101685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -9.6060248324647546e-04</internalNodes>
          <leafValues>
            -2.0509569346904755e-01 1.2121164798736572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -7.5409568846225739e-02</internalNodes>
          <leafValues>
            -4.7206482291221619e-01 4.0132116526365280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -3.0564419925212860e-02</internalNodes>
          <leafValues>
            -3.4186568856239319e-01 5.9676304459571838e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -7.6602473855018616e-03</internalNodes>
          <leafValues>
            1.5648025274276733e-01 -1.3062682747840881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -6.4993983507156372e-01</internalNodes>
          <leafValues>
            4.8786869645118713e-01 -7.2611145675182343e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -2.6065912097692490e-03</internalNodes>
          <leafValues>
            -4.4525501132011414e-01 4.7550413757562637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -1.9462595810182393e-04</internalNodes>
          <leafValues>
            -2.2687937319278717e-01 8.0830961465835571e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 1.2699789658654481e-04</internalNodes>
          <leafValues>
            5.3068473935127258e-02 -2.5671792030334473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -3.0818376690149307e-03</internalNodes>
          <leafValues>
            1.3669578731060028e-01 -1.0784556716680527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -1.6966781113296747e-03</internalNodes>
          <leafValues>
            1.7540881037712097e-01 -8.1170924007892609e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -7.7051082625985146e-03</internalNodes>
          <leafValues>
            1.5990833938121796e-01 -9.0427152812480927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 1.4749556779861450e-01</internalNodes>
          <leafValues>
            4.6062901616096497e-02 -3.5505738854408264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 -4.4301999878371134e-05</internalNodes>
          <leafValues>
            1.0315927118062973e-01 -1.8674100935459137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 2.6954398490488529e-03</internalNodes>
          <leafValues>
            -7.3927775025367737e-02 2.4636206030845642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -1.2419231235980988e-02</internalNodes>
          <leafValues>
            3.4812104701995850e-01 -4.5222364366054535e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -1.9080027937889099e-02</internalNodes>
          <leafValues>
            -4.6687793731689453e-01 3.1434666365385056e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 2.2673183120787144e-03</internalNodes>
          <leafValues>
            4.3902661651372910e-02 -2.6583698391914368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -2.1708062849938869e-03</internalNodes>
          <leafValues>
            -1.8721149861812592e-01 7.2379745543003082e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -2.8113652952015400e-03</internalNodes>
          <leafValues>
            1.3091260194778442e-01 -1.1408506333827972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 8.1328861415386200e-03</internalNodes>
          <leafValues>
            -6.4260952174663544e-02 3.3692383766174316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 6.3567995093762875e-03</internalNodes>
          <leafValues>
            -1.0933082550764084e-01 1.2441663444042206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 -1.7751246559782885e-05</internalNodes>
          <leafValues>
            9.3685641884803772e-02 -1.5288452804088593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -5.2536502480506897e-03</internalNodes>
          <leafValues>
            -3.8321933150291443e-01 3.3837664872407913e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -6.4868037588894367e-03</internalNodes>
          <leafValues>
            1.1394453048706055e-01 -1.1377853900194168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 -1.1094121634960175e-01</internalNodes>
          <leafValues>
            1.3148254156112671e-01 -1.0036093741655350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -7.9355115303769708e-05</internalNodes>
          <leafValues>
            8.7641023099422455e-02 -1.7527146637439728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 1.6030867397785187e-01</internalNodes>
          <leafValues>
            -2.2425578907132149e-02 6.0608589649200439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -1.3365629129111767e-03</internalNodes>
          <leafValues>
            1.6498351097106934e-01 -7.6904676854610443e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 -7.1345465257763863e-03</internalNodes>
          <leafValues>
            -4.3821749091148376e-01 2.8130818158388138e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 4.1069239377975464e-03</internalNodes>
          <leafValues>
            -4.9537152051925659e-02 2.4402844905853271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 1.5689444262534380e-03</internalNodes>
          <leafValues>
            -1.1375337839126587e-01 1.0738858580589294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -1.9157752394676208e-03</internalNodes>
          <leafValues>
            2.0506253838539124e-01 -7.3548905551433563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -1.0676353704184294e-03</internalNodes>
          <leafValues>
            -1.8584915995597839e-01 7.9933598637580872e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 8.9117593597620726e-04</internalNodes>
          <leafValues>
            -8.1926248967647552e-02 1.4739456772804260e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -4.6253381296992302e-03</internalNodes>
          <leafValues>
            -3.9795815944671631e-01 3.3656563609838486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 2.6443838141858578e-03</internalNodes>
          <leafValues>
            -6.7596182227134705e-02 1.9191280007362366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 -1.3252005446702242e-03</internalNodes>
          <leafValues>
            -4.3276527523994446e-01 3.2719425857067108e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -3.5616164095699787e-03</internalNodes>
          <leafValues>
            1.2844300270080566e-01 -9.0331509709358215e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 -9.9306867923587561e-04</internalNodes>
          <leafValues>
            1.0997696220874786e-01 -1.1906951665878296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 2.4798037484288216e-03</internalNodes>
          <leafValues>
            -6.9180414080619812e-02 1.7910103499889374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 -5.6895017623901367e-03</internalNodes>
          <leafValues>
            -4.2223227024078369e-01 3.0226783826947212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -1.5663188695907593e-01</internalNodes>
          <leafValues>
            2.3399905860424042e-01 -5.2235793322324753e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.0999385267496109e-02</internalNodes>
          <leafValues>
            6.0951523482799530e-02 -2.0823672413825989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -3.0503664165735245e-03</internalNodes>
          <leafValues>
            1.6911667585372925e-01 -7.2266966104507446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -4.8115703975781798e-04</internalNodes>
          <leafValues>
            -2.4881751835346222e-01 5.1521543413400650e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -2.9894139617681503e-02</internalNodes>
          <leafValues>
            5.3363835811614990e-01 -2.4051047861576080e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 4.4998947530984879e-02</internalNodes>
          <leafValues>
            2.2551067173480988e-02 -6.4782965183258057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -1.5903543680906296e-02</internalNodes>
          <leafValues>
            2.8767853975296021e-01 -5.1279257982969284e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 9.3578465748578310e-04</internalNodes>
          <leafValues>
            -7.8285373747348785e-02 1.5810944139957428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 -4.1374535067006946e-04</internalNodes>
          <leafValues>
            -1.4769981801509857e-01 8.8500902056694031e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 3.0852615833282471e-01</internalNodes>
          <leafValues>
            3.2529242336750031e-02 -3.8241890072822571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -3.2169015612453222e-03</internalNodes>
          <leafValues>
            -5.9040856361389160e-01 2.1485395729541779e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 1.6613454499747604e-04</internalNodes>
          <leafValues>
            3.9754539728164673e-02 -2.6887819170951843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -6.4592564012855291e-04</internalNodes>
          <leafValues>
            8.9357882738113403e-02 -1.3104164600372314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 1.0712812654674053e-03</internalNodes>
          <leafValues>
            -8.3615131676197052e-02 1.3658082485198975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -3.9616869762539864e-03</internalNodes>
          <leafValues>
            1.8327999114990234e-01 -6.5217636525630951e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 1.2611711281351745e-04</internalNodes>
          <leafValues>
            7.7565222978591919e-02 -1.5000420808792114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 -4.7798792365938425e-04</internalNodes>
          <leafValues>
            8.9967630803585052e-02 -1.2776236236095428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 3.6176167428493500e-02</internalNodes>
          <leafValues>
            -9.8811492323875427e-02 1.4599195122718811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -1.8955869600176811e-03</internalNodes>
          <leafValues>
            7.4944272637367249e-02 -1.7829343676567078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 1.0131910443305969e-01</internalNodes>
          <leafValues>
            1.0076121985912323e-01 -1.4874513447284698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -8.7754777632653713e-04</internalNodes>
          <leafValues>
            1.0807771235704422e-01 -1.5014979243278503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -2.2857161238789558e-03</internalNodes>
          <leafValues>
            1.5515170991420746e-01 -7.4585132300853729e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 2.2652018815279007e-02</internalNodes>
          <leafValues>
            2.8339920565485954e-02 -4.1463232040405273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 1.9286457682028413e-03</internalNodes>
          <leafValues>
            -5.5881213396787643e-02 2.1126466989517212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -1.1537697911262512e-01</internalNodes>
          <leafValues>
            -6.3381278514862061e-01 2.3366177454590797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 3.6433078348636627e-02</internalNodes>
          <leafValues>
            2.2147208452224731e-02 -4.3236881494522095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -4.2415148345753551e-04</internalNodes>
          <leafValues>
            -2.2430315613746643e-01 4.4716171920299530e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 -3.4250593744218349e-03</internalNodes>
          <leafValues>
            1.0830324888229370e-01 -1.0166283696889877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 2.8635410126298666e-03</internalNodes>
          <leafValues>
            -7.4784189462661743e-02 1.6241410374641418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 1.0360071901232004e-03</internalNodes>
          <leafValues>
            -4.6958498656749725e-02 2.3548801243305206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 1.4821854420006275e-02</internalNodes>
          <leafValues>
            2.1470231935381889e-02 -5.3037905693054199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 -4.9776170402765274e-02</internalNodes>
          <leafValues>
            -1.2084371596574783e-01 8.5176929831504822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -2.0155894162598997e-05</internalNodes>
          <leafValues>
            8.2514367997646332e-02 -1.3435311615467072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 2.2535980679094791e-03</internalNodes>
          <leafValues>
            -6.0397267341613770e-02 1.8663446605205536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 4.1950240731239319e-02</internalNodes>
          <leafValues>
            2.6251474395394325e-02 -4.5609739422798157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 -3.1537480652332306e-02</internalNodes>
          <leafValues>
            -2.6828658580780029e-01 3.6560211330652237e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 2.2474229335784912e-02</internalNodes>
          <leafValues>
            1.6950195655226707e-02 -5.8196109533309937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -1.5968045592308044e-01</internalNodes>
          <leafValues>
            -6.7869836091995239e-01 1.2443831190466881e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 -4.6513453125953674e-03</internalNodes>
          <leafValues>
            2.0067521929740906e-01 -5.2894216030836105e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -4.3320390395820141e-03</internalNodes>
          <leafValues>
            -3.8309338688850403e-01 2.9891932383179665e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -1.0109858587384224e-02</internalNodes>
          <leafValues>
            1.5886202454566956e-01 -6.7279823124408722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -1.8580114701762795e-03</internalNodes>
          <leafValues>
            -1.8845415115356445e-01 5.9238050132989883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 4.7517120838165283e-02</internalNodes>
          <leafValues>
            2.1602384746074677e-02 -5.0345927476882935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 -3.3109024167060852e-02</internalNodes>
          <leafValues>
            -5.7752406597137451e-01 1.6417216509580612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 8.6866736412048340e-02</internalNodes>
          <leafValues>
            2.4211695417761803e-02 -4.2473840713500977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -5.5079385638237000e-02</internalNodes>
          <leafValues>
            -7.0764201879501343e-01 1.3128889724612236e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -1.9281902350485325e-03</internalNodes>
          <leafValues>
            1.1815307289361954e-01 -9.1139376163482666e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 3.4890715032815933e-03</internalNodes>
          <leafValues>
            -4.2211450636386871e-02 2.3522280156612396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 4.1813077405095100e-03</internalNodes>
          <leafValues>
            -6.2948442995548248e-02 1.6757479310035706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -1.8214240670204163e-02</internalNodes>
          <leafValues>
            1.4604374766349792e-01 -9.8067633807659149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 1.7674596747383475e-03</internalNodes>
          <leafValues>
            -1.0999087989330292e-01 9.8178267478942871e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 5.6866640225052834e-03</internalNodes>
          <leafValues>
            -6.4536884427070618e-02 1.7578528821468353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -4.7734323889017105e-03</internalNodes>
          <leafValues>
            -3.4894782304763794e-01 2.9885321855545044e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -3.4458093345165253e-02</internalNodes>
          <leafValues>
            5.4235333204269409e-01 -2.0363520830869675e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1905244123190641e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 787 -7.3323488235473633e-02</internalNodes>
          <leafValues>
            2.6408076286315918e-01 -2.3465533554553986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -3.6913936492055655e-04</internalNodes>
          <leafValues>
            1.4396332204341888e-01 -2.8897574543952942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 -7.1487575769424438e-02</internalNodes>
          <leafValues>
            2.3417581617832184e-01 -1.4286527037620544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -8.7029915302991867e-03</internalNodes>
          <leafValues>
            2.7828565239906311e-01 -8.6993277072906494e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 5.6098170578479767e-02</internalNodes>
          <leafValues>
            -1.3891446590423584e-01 1.9878597557544708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -2.9014123138040304e-03</internalNodes>
          <leafValues>
            -2.1229140460491180e-01 1.3134193420410156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 2.7123636100441217e-03</internalNodes>
          <leafValues>
            1.6958968713879585e-02 -3.2735401391983032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -2.7940771542489529e-04</internalNodes>
          <leafValues>
            8.6909107863903046e-02 -2.4380049109458923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -1.9814081490039825e-02</internalNodes>
          <leafValues>
            -3.6123263835906982e-01 7.6580807566642761e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 -6.9331720471382141e-02</internalNodes>
          <leafValues>
            -3.0192881822586060e-01 6.1519980430603027e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -1.5724270269856788e-05</internalNodes>
          <leafValues>
            1.0730802267789841e-01 -1.6182218492031097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 6.1152866110205650e-03</internalNodes>
          <leafValues>
            4.0717847645282745e-02 -2.6563581824302673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.9969677552580833e-02</internalNodes>
          <leafValues>
            5.4156508296728134e-02 -3.2096159458160400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 8.1814508885145187e-03</internalNodes>
          <leafValues>
            -7.2889573872089386e-02 2.5894990563392639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 2.3587420582771301e-03</internalNodes>
          <leafValues>
            -4.0006432682275772e-02 2.4676436185836792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -3.0211769044399261e-02</internalNodes>
          <leafValues>
            1.4386203885078430e-01 -9.6893444657325745e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 1.7971601337194443e-03</internalNodes>
          <leafValues>
            -1.3085429370403290e-01 1.3283635675907135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -1.5266915783286095e-02</internalNodes>
          <leafValues>
            3.0455303192138672e-01 -3.5002838820219040e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 1.3151159510016441e-03</internalNodes>
          <leafValues>
            -9.9650807678699493e-02 1.5204063057899475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 -4.6704639680683613e-04</internalNodes>
          <leafValues>
            -2.6562544703483582e-01 5.0166275352239609e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 -9.0202753199264407e-04</internalNodes>
          <leafValues>
            9.7520411014556885e-02 -1.3712027668952942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 5.9762813150882721e-02</internalNodes>
          <leafValues>
            -9.9503643810749054e-02 1.7212907969951630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 9.3777514994144440e-02</internalNodes>
          <leafValues>
            2.6634955778717995e-02 -5.4047709703445435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 3.4883436746895313e-03</internalNodes>
          <leafValues>
            2.7006618678569794e-02 -4.4383367896080017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -2.3772686254233122e-03</internalNodes>
          <leafValues>
            1.5189267694950104e-01 -8.1032320857048035e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 -4.2401328682899475e-03</internalNodes>
          <leafValues>
            -3.3131942152976990e-01 4.1369955986738205e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 2.1164841949939728e-02</internalNodes>
          <leafValues>
            1.6830442473292351e-02 -6.4557784795761108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 -3.1082942150533199e-03</internalNodes>
          <leafValues>
            2.1349406242370605e-01 -5.6384865194559097e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -5.5837464332580566e-01</internalNodes>
          <leafValues>
            4.2064708471298218e-01 -2.8895979747176170e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -1.2772512435913086e-01</internalNodes>
          <leafValues>
            -5.3424018621444702e-01 2.0476989448070526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 4.8425896093249321e-03</internalNodes>
          <leafValues>
            -6.2321744859218597e-02 1.9781206548213959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 3.2050181180238724e-03</internalNodes>
          <leafValues>
            -7.6889850199222565e-02 1.7478655278682709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 1.1675455607473850e-03</internalNodes>
          <leafValues>
            3.1754583120346069e-02 -4.1129830479621887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 4.2649369686841965e-02</internalNodes>
          <leafValues>
            -6.5351687371730804e-02 1.7424978315830231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -2.8494899743236601e-04</internalNodes>
          <leafValues>
            8.8361695408821106e-02 -1.7688265442848206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 -6.6077715018764138e-04</internalNodes>
          <leafValues>
            1.1823855340480804e-01 -1.0641331970691681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -8.1811435520648956e-03</internalNodes>
          <leafValues>
            1.3910916447639465e-01 -1.1339765787124634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 5.8548366650938988e-03</internalNodes>
          <leafValues>
            -6.6122740507125854e-02 1.8317180871963501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 -3.4441365278325975e-04</internalNodes>
          <leafValues>
            1.2245698273181915e-01 -1.1245091259479523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -2.5794870452955365e-04</internalNodes>
          <leafValues>
            -1.7399142682552338e-01 6.8992197513580322e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 5.0948449643328786e-04</internalNodes>
          <leafValues>
            4.5318767428398132e-02 -2.6798161864280701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 1.8193990690633655e-03</internalNodes>
          <leafValues>
            -1.0112205147743225e-01 1.1951564252376556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 -1.3022486865520477e-01</internalNodes>
          <leafValues>
            -3.6736088991165161e-01 3.5144716501235962e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 -9.2758750542998314e-03</internalNodes>
          <leafValues>
            1.5952083468437195e-01 -7.3124527931213379e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 5.1276413723826408e-03</internalNodes>
          <leafValues>
            -6.5792433917522430e-02 2.0653241872787476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 4.0673688054084778e-03</internalNodes>
          <leafValues>
            3.5110954195261002e-02 -3.4255588054656982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 2.5123596191406250e-01</internalNodes>
          <leafValues>
            2.2718325257301331e-02 -4.4796252250671387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 1.2075511738657951e-02</internalNodes>
          <leafValues>
            -4.2079340666532516e-02 2.7897089719772339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 1.6325910110026598e-03</internalNodes>
          <leafValues>
            5.8633629232645035e-02 -2.0133674144744873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 -5.1771861035376787e-04</internalNodes>
          <leafValues>
            1.4374299347400665e-01 -7.7629186213016510e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -8.8534876704216003e-03</internalNodes>
          <leafValues>
            -3.7168577313423157e-01 2.9015691950917244e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 6.8530195858329535e-04</internalNodes>
          <leafValues>
            -6.6387377679347992e-02 1.6755408048629761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 -5.3266389295458794e-03</internalNodes>
          <leafValues>
            1.9882641732692719e-01 -5.3309552371501923e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -2.4119544774293900e-02</internalNodes>
          <leafValues>
            -2.8384670615196228e-01 4.7738630324602127e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 1.8051818013191223e-02</internalNodes>
          <leafValues>
            2.9298529028892517e-02 -3.7720879912376404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -5.2817468531429768e-04</internalNodes>
          <leafValues>
            8.6217194795608521e-02 -1.3872067630290985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 -1.5596655011177063e-01</internalNodes>
          <leafValues>
            -8.3300375938415527e-01 1.2201071716845036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 -1.3390238396823406e-02</internalNodes>
          <leafValues>
            -1.7331783473491669e-01 5.6941099464893341e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 2.8323691803961992e-03</internalNodes>
          <leafValues>
            -6.4074397087097168e-02 1.8653048574924469e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 -4.6720243990421295e-03</internalNodes>
          <leafValues>
            1.1480969935655594e-01 -9.3332096934318542e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -3.8652092218399048e-02</internalNodes>
          <leafValues>
            1.8496662378311157e-01 -7.4366778135299683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 1.5939873456954956e-01</internalNodes>
          <leafValues>
            3.3977389335632324e-02 -3.4116208553314209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 -2.5017872452735901e-01</internalNodes>
          <leafValues>
            2.7632820606231689e-01 -4.5923121273517609e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 -4.5328345149755478e-03</internalNodes>
          <leafValues>
            1.3601860404014587e-01 -8.4097355604171753e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 -2.9132742201909423e-04</internalNodes>
          <leafValues>
            8.8712893426418304e-02 -1.2120639532804489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 6.5202610567212105e-03</internalNodes>
          <leafValues>
            1.7350599169731140e-02 -5.8955872058868408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 -8.2861678674817085e-04</internalNodes>
          <leafValues>
            1.8304435908794403e-01 -6.6938966512680054e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 -2.5138710625469685e-03</internalNodes>
          <leafValues>
            1.2086548656225204e-01 -9.0565577149391174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 3.0508085619658232e-03</internalNodes>
          <leafValues>
            -6.7734643816947937e-02 1.9436527788639069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 8.5548711940646172e-03</internalNodes>
          <leafValues>
            1.7681291326880455e-02 -5.9544932842254639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 7.0723043754696846e-03</internalNodes>
          <leafValues>
            8.2762651145458221e-02 -1.2528027594089508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 -2.7433584909886122e-04</internalNodes>
          <leafValues>
            1.0292617231607437e-01 -1.0728885978460312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 -3.5898883361369371e-03</internalNodes>
          <leafValues>
            -3.0048197507858276e-01 3.3426798880100250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 4.6056788414716721e-03</internalNodes>
          <leafValues>
            1.3093618676066399e-02 -7.1087855100631714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 -1.8528648652136326e-03</internalNodes>
          <leafValues>
            1.6951476037502289e-01 -5.9422645717859268e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 -1.1023702099919319e-02</internalNodes>
          <leafValues>
            1.5082642436027527e-01 -6.6851913928985596e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 -1.6172537580132484e-03</internalNodes>
          <leafValues>
            -2.1249619126319885e-01 5.4769948124885559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 2.1132260560989380e-02</internalNodes>
          <leafValues>
            -3.0339445918798447e-02 3.2308399677276611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 1.5462185256183147e-03</internalNodes>
          <leafValues>
            -9.1640576720237732e-02 1.1690331995487213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 -8.1991285085678101e-02</internalNodes>
          <leafValues>
            -6.0639458894729614e-01 1.6006734222173691e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 4.0587492287158966e-02</internalNodes>
          <leafValues>
            1.8422648310661316e-02 -4.8650240898132324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 2.2664006799459457e-02</internalNodes>
          <leafValues>
            1.4148845337331295e-02 -6.1807090044021606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 7.6214508153498173e-03</internalNodes>
          <leafValues>
            -6.8586044013500214e-02 1.3692113757133484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 7.3705641552805901e-03</internalNodes>
          <leafValues>
            -4.9962494522333145e-02 2.0633468031883240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 5.8130654506385326e-03</internalNodes>
          <leafValues>
            5.8664508163928986e-02 -1.9398353993892670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 3.1968043185770512e-03</internalNodes>
          <leafValues>
            -7.1376502513885498e-02 1.3985201716423035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 -1.2487718835473061e-02</internalNodes>
          <leafValues>
            -6.1634844541549683e-01 1.5659913420677185e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 -3.8908543501747772e-05</internalNodes>
          <leafValues>
            6.5462626516819000e-02 -1.4263010025024414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 3.5406488459557295e-03</internalNodes>
          <leafValues>
            -4.4599033892154694e-02 2.4792225658893585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 -1.5724270269856788e-05</internalNodes>
          <leafValues>
            7.2085462510585785e-02 -1.5314064919948578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 3.7126983515918255e-03</internalNodes>
          <leafValues>
            2.5811884552240372e-02 -3.8386055827140808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 4.8184124752879143e-03</internalNodes>
          <leafValues>
            2.5187522172927856e-02 -3.8184347748756409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 -1.0989468544721603e-02</internalNodes>
          <leafValues>
            2.0949979126453400e-01 -5.0198763608932495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 4.9132423009723425e-04</internalNodes>
          <leafValues>
            -1.0445235669612885e-01 9.1521516442298889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 -2.4765648413449526e-03</internalNodes>
          <leafValues>
            1.8075802922248840e-01 -6.0844294726848602e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 -1.6431549738626927e-05</internalNodes>
          <leafValues>
            8.0710478127002716e-02 -1.2529946863651276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 1.6955754160881042e-01</internalNodes>
          <leafValues>
            2.0051252096891403e-02 -5.1099461317062378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 2.2576348856091499e-03</internalNodes>
          <leafValues>
            3.5028271377086639e-02 -2.6538547873497009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 -3.0644200742244720e-03</internalNodes>
          <leafValues>
            1.0362015664577484e-01 -1.0062190890312195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 877 1.4724475331604481e-03</internalNodes>
          <leafValues>
            -8.5471145808696747e-02 1.5781109035015106e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2997124185785651e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 878 -6.4341738820075989e-02</internalNodes>
          <leafValues>
            2.8675577044487000e-01 -2.0050977170467377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 4.7757290303707123e-03</internalNodes>
          <leafValues>
            -1.7223961651325226e-01 1.9759425520896912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 -4.2031295597553253e-03</internalNodes>
          <leafValues>
            1.6507737338542938e-01 -1.6578625142574310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 2.4778309743851423e-03</internalNodes>
          <leafValues>
            -1.1104124784469604e-01 1.9473071396350861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 -5.5854412494227290e-05</internalNodes>
          <leafValues>
            5.9351731091737747e-02 -2.5680580735206604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -1.1832941323518753e-02</internalNodes>
          <leafValues>
            -2.0314058661460876e-01 1.1721694469451904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 883 3.6503644660115242e-03</internalNodes>
          <leafValues>
            -6.1730470508337021e-02 3.0466035008430481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 -2.1792098777950741e-05</internalNodes>
          <leafValues>
            9.1927468776702881e-02 -1.9441793859004974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 -4.7702845185995102e-03</internalNodes>
          <leafValues>
            1.4782723784446716e-01 -1.3565768301486969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 1.7514250066597015e-04</internalNodes>
          <leafValues>
            4.6780280768871307e-02 -3.1093207001686096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -5.2207359112799168e-04</internalNodes>
          <leafValues>
            1.2833462655544281e-01 -1.1453338712453842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -5.7727134227752686e-01</internalNodes>
          <leafValues>
            4.7756698727607727e-01 -1.6511105000972748e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 -1.1876600980758667e-01</internalNodes>
          <leafValues>
            -5.8471941947937012e-01 2.0495127886533737e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -3.8159760879352689e-04</internalNodes>
          <leafValues>
            -2.4283805489540100e-01 5.6979298591613770e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 4.0219977498054504e-02</internalNodes>
          <leafValues>
            3.0527861788868904e-02 -4.0130326151847839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 6.5216392977163196e-04</internalNodes>
          <leafValues>
            -8.1890143454074860e-02 1.7409914731979370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 -8.4761586040258408e-03</internalNodes>
          <leafValues>
            -4.1011571884155273e-01 3.1678080558776855e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 -3.1909476965665817e-03</internalNodes>
          <leafValues>
            -3.7168669700622559e-01 3.5652395337820053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 2.0122369751334190e-03</internalNodes>
          <leafValues>
            -5.2379772067070007e-02 2.2477094829082489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 1.8269240856170654e-02</internalNodes>
          <leafValues>
            5.1193013787269592e-02 -2.8125482797622681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 894 -1.0977225378155708e-02</internalNodes>
          <leafValues>
            -5.6717664003372192e-01 1.8687093630433083e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 895 1.7295542638748884e-03</internalNodes>
          <leafValues>
            -6.9432891905307770e-02 1.8716546893119812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 896 -2.3264905903488398e-03</internalNodes>
          <leafValues>
            1.2817385792732239e-01 -1.0684452205896378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 897 -5.3537283092737198e-03</internalNodes>
          <leafValues>
            1.6590565443038940e-01 -8.0585472285747528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 898 2.5764431338757277e-03</internalNodes>
          <leafValues>
            -1.0422611236572266e-01 1.3072332739830017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 899 4.8568500205874443e-03</internalNodes>
          <leafValues>
            -5.8969035744667053e-02 2.0020055770874023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 900 6.2109483405947685e-04</internalNodes>
          <leafValues>
            -7.6796218752861023e-02 1.6756428778171539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 901 8.1613985821604729e-04</internalNodes>
          <leafValues>
            4.9140185117721558e-02 -2.7440240979194641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 902 -2.3836313630454242e-04</internalNodes>
          <leafValues>
            7.0003755390644073e-02 -1.6899876296520233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 903 -4.7152303159236908e-02</internalNodes>
          <leafValues>
            2.2073318064212799e-01 -6.7811183631420135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 904 4.6032917452976108e-05</internalNodes>
          <leafValues>
            -1.1330847442150116e-01 1.0598506778478622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 905 -6.5568019635975361e-04</internalNodes>
          <leafValues>
            8.4088116884231567e-02 -1.6098558902740479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 906 -3.6965659819543362e-03</internalNodes>
          <leafValues>
            1.2711744010448456e-01 -9.4375021755695343e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 1.8983802292495966e-03</internalNodes>
          <leafValues>
            -8.0579474568367004e-02 1.6313242912292480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 907 -8.8052898645401001e-02</internalNodes>
          <leafValues>
            -6.4031589031219482e-01 2.2233422845602036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 908 -7.4416687712073326e-03</internalNodes>
          <leafValues>
            -1.5671284496784210e-01 7.3628142476081848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 909 9.4438707828521729e-01</internalNodes>
          <leafValues>
            -3.6505658179521561e-02 4.1122886538505554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 910 1.2306380271911621e-01</internalNodes>
          <leafValues>
            2.4941207841038704e-02 -5.6475830078125000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -5.5194627493619919e-03</internalNodes>
          <leafValues>
            -4.5226401090621948e-01 2.0238732919096947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 911 -6.6943839192390442e-02</internalNodes>
          <leafValues>
            2.2568264603614807e-01 -4.8404891043901443e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 912 2.7062960434705019e-03</internalNodes>
          <leafValues>
            -5.9398725628852844e-02 2.0110407471656799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 913 2.9642218723893166e-03</internalNodes>
          <leafValues>
            -6.4534157514572144e-02 1.7497520148754120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 914 -1.2522205710411072e-01</internalNodes>
          <leafValues>
            -6.3581800460815430e-01 1.8737589940428734e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 915 -1.0573876090347767e-02</internalNodes>
          <leafValues>
            -5.3021597862243652e-01 1.7129734158515930e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 916 -5.0823623314499855e-04</internalNodes>
          <leafValues>
            -2.4181157350540161e-01 4.1745133697986603e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 917 3.2109711319208145e-02</internalNodes>
          <leafValues>
            1.9004248082637787e-02 -5.2847981452941895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 918 3.5035321488976479e-03</internalNodes>
          <leafValues>
            -6.0998722910881042e-02 1.8319118022918701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -5.7010393589735031e-02</internalNodes>
          <leafValues>
            1.3822786509990692e-01 -8.1255704164505005e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -6.6716864705085754e-02</internalNodes>
          <leafValues>
            -5.4015576839447021e-01 2.0347375422716141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 919 -1.5878564119338989e-01</internalNodes>
          <leafValues>
            -4.3055719137191772e-01 2.7220040559768677e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.5028806403279305e-02</internalNodes>
          <leafValues>
            -1.9289351999759674e-01 5.3201556205749512e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 5.1391096785664558e-03</internalNodes>
          <leafValues>
            7.2510294616222382e-02 -1.5945461392402649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 920 1.2219654396176338e-02</internalNodes>
          <leafValues>
            -4.6907838433980942e-02 2.2774872183799744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 921 -2.9875588370487094e-04</internalNodes>
          <leafValues>
            8.5365720093250275e-02 -1.5217557549476624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 922 -2.9050065204501152e-02</internalNodes>
          <leafValues>
            -3.4515208005905151e-01 3.5238463431596756e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 923 7.2317122248932719e-04</internalNodes>
          <leafValues>
            -1.5644647181034088e-01 7.5131140649318695e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 924 -2.8057578019797802e-03</internalNodes>
          <leafValues>
            1.6016589105129242e-01 -6.7276880145072937e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 1.9754995591938496e-03</internalNodes>
          <leafValues>
            -1.3518290221691132e-01 9.3132197856903076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 926 -5.0047028809785843e-02</internalNodes>
          <leafValues>
            -5.3787165880203247e-01 2.1073799580335617e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 927 -1.6263436526060104e-02</internalNodes>
          <leafValues>
            3.6619558930397034e-01 -3.3631436526775360e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 928 2.3607939481735229e-02</internalNodes>
          <leafValues>
            3.9592094719409943e-02 -2.8294774889945984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 929 8.7582212686538696e-01</internalNodes>
          <leafValues>
            -3.0383121222257614e-02 3.6020419001579285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 930 -1.0268035111948848e-03</internalNodes>
          <leafValues>
            1.3586941361427307e-01 -8.5878580808639526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 931 2.3564819246530533e-02</internalNodes>
          <leafValues>
            -1.0124195367097855e-01 1.3573621213436127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 932 1.1548291146755219e-01</internalNodes>
          <leafValues>
            4.1076932102441788e-02 -2.6028966903686523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 933 1.7062990227714181e-03</internalNodes>
          <leafValues>
            2.1305177360773087e-02 -4.8230585455894470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 934 1.8489516805857420e-03</internalNodes>
          <leafValues>
            -6.0751698911190033e-02 1.6533423960208893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 935 -1.3104384765028954e-02</internalNodes>
          <leafValues>
            -8.7833064794540405e-01 1.3455101288855076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 936 4.4711403548717499e-02</internalNodes>
          <leafValues>
            1.2172956019639969e-02 -6.0665410757064819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 937 1.7629337962716818e-03</internalNodes>
          <leafValues>
            -6.5943449735641479e-02 1.6069692373275757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 938 -7.7106724493205547e-03</internalNodes>
          <leafValues>
            -3.1938710808753967e-01 3.2644201070070267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 939 -2.6758457534015179e-04</internalNodes>
          <leafValues>
            6.8445838987827301e-02 -1.4060130715370178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 940 7.4989744462072849e-03</internalNodes>
          <leafValues>
            -9.8238751292228699e-02 1.1383770406246185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -6.1038993299007416e-03</internalNodes>
          <leafValues>
            2.2895926237106323e-01 -4.6941895037889481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 941 4.0457463264465332e-01</internalNodes>
          <leafValues>
            2.6196766644716263e-02 -4.2080983519554138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 942 8.6790966987609863e-01</internalNodes>
          <leafValues>
            -3.7419907748699188e-02 3.1137052178382874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 943 -1.3975879177451134e-02</internalNodes>
          <leafValues>
            -2.1275423467159271e-01 5.6961543858051300e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 944 6.5725543536245823e-03</internalNodes>
          <leafValues>
            1.4779679477214813e-02 -7.6240235567092896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -6.4231362193822861e-04</internalNodes>
          <leafValues>
            7.6460570096969604e-02 -1.3142386078834534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 945 -2.5626622140407562e-02</internalNodes>
          <leafValues>
            3.1141689419746399e-01 -3.8220029324293137e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 946 -1.0083839297294617e-02</internalNodes>
          <leafValues>
            -3.8612219691276550e-01 2.9000898823142052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 947 -3.9045739918947220e-02</internalNodes>
          <leafValues>
            -3.3439430594444275e-01 2.7427215129137039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 948 2.0764302462339401e-02</internalNodes>
          <leafValues>
            -5.8343615382909775e-02 2.3910515010356903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 1.2281208182685077e-04</internalNodes>
          <leafValues>
            5.9247665107250214e-02 -2.1768897771835327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 949 -3.0633015558123589e-03</internalNodes>
          <leafValues>
            9.5445416867733002e-02 -1.1146618425846100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 950 -6.6483207046985626e-02</internalNodes>
          <leafValues>
            -2.3329687118530273e-01 4.4938508421182632e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 951 -6.8753678351640701e-03</internalNodes>
          <leafValues>
            1.1170619726181030e-01 -8.9314237236976624e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 952 -2.3799808695912361e-03</internalNodes>
          <leafValues>
            1.4111779630184174e-01 -7.5573146343231201e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 953 -3.3695057034492493e-02</internalNodes>
          <leafValues>
            -3.3942168951034546e-01 3.4332558512687683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 954 4.1618891991674900e-03</internalNodes>
          <leafValues>
            3.5365842282772064e-02 -2.5920155644416809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 955 2.9757572337985039e-03</internalNodes>
          <leafValues>
            -6.7292742431163788e-02 1.4690314233303070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 956 -8.9517101645469666e-02</internalNodes>
          <leafValues>
            5.0214785337448120e-01 -1.8519945442676544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 957 -1.8583377823233604e-02</internalNodes>
          <leafValues>
            -3.5620051622390747e-01 2.8726905584335327e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 958 -7.8032193705439568e-03</internalNodes>
          <leafValues>
            2.5197502970695496e-01 -4.2250938713550568e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.9586808979511261e-02</internalNodes>
          <leafValues>
            -5.3768146783113480e-02 2.0382694900035858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 959 1.3013120740652084e-02</internalNodes>
          <leafValues>
            -5.9280350804328918e-02 1.7462073266506195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 960 6.8296883255243301e-03</internalNodes>
          <leafValues>
            -6.3472889363765717e-02 1.6075496375560760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 961 -4.7241424908861518e-05</internalNodes>
          <leafValues>
            8.4971912205219269e-02 -1.3526996970176697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 962 -3.1097780447453260e-03</internalNodes>
          <leafValues>
            1.0857429355382919e-01 -8.9254133403301239e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 963 -1.6346307238563895e-03</internalNodes>
          <leafValues>
            -2.0786327123641968e-01 4.8234552145004272e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2247368628159165e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 964 1.1369472369551659e-02</internalNodes>
          <leafValues>
            -1.7724458873271942e-01 3.2344633340835571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 965 -8.9893192052841187e-02</internalNodes>
          <leafValues>
            2.8604853153228760e-01 -1.1465094238519669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -4.8616758431307971e-04</internalNodes>
          <leafValues>
            1.2648555636405945e-01 -2.3684978485107422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 966 3.3674407750368118e-03</internalNodes>
          <leafValues>
            -1.6912169754505157e-01 1.2096492201089859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 967 -2.5169391185045242e-02</internalNodes>
          <leafValues>
            2.5413390994071960e-01 -1.1954828351736069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 968 1.5508743235841393e-03</internalNodes>
          <leafValues>
            -3.4590467810630798e-02 2.7993747591972351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 969 -1.6946924151852727e-03</internalNodes>
          <leafValues>
            1.3200195133686066e-01 -1.5758562088012695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 970 -2.3574866354465485e-03</internalNodes>
          <leafValues>
            -3.7619394063949585e-01 1.2087474577128887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -5.9856986626982689e-03</internalNodes>
          <leafValues>
            2.1866743266582489e-01 -6.7283295094966888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 971 -3.3250283449888229e-03</internalNodes>
          <leafValues>
            -4.2427653074264526e-01 4.8137363046407700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 972 -1.0431110113859177e-01</internalNodes>
          <leafValues>
            3.0576843023300171e-01 -5.5925190448760986e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 973 -2.2876893126522191e-05</internalNodes>
          <leafValues>
            9.6083819866180420e-02 -2.4303843080997467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 974 1.7115358263254166e-02</internalNodes>
          <leafValues>
            -8.6718283593654633e-02 2.4655763804912567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 975 -3.0758003704249859e-03</internalNodes>
          <leafValues>
            -2.9317271709442139e-01 7.1473546326160431e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 976 8.5707485675811768e-02</internalNodes>
          <leafValues>
            -3.4748472273349762e-02 5.5330866575241089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 977 -2.8471690602600574e-03</internalNodes>
          <leafValues>
            1.9399453699588776e-01 -7.3508799076080322e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -1.1781083419919014e-02</internalNodes>
          <leafValues>
            -3.4722796082496643e-01 4.2348962277173996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 978 -6.1236205510795116e-04</internalNodes>
          <leafValues>
            2.0952837169170380e-01 -6.3368178904056549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 979 -3.1289556063711643e-03</internalNodes>
          <leafValues>
            -4.1817831993103027e-01 3.1792674213647842e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 980 -5.9449155814945698e-03</internalNodes>
          <leafValues>
            1.6762055456638336e-01 -7.3901571333408356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 981 3.4440096933394670e-03</internalNodes>
          <leafValues>
            7.4161708354949951e-02 -1.8376281857490540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 982 -2.8294404037296772e-03</internalNodes>
          <leafValues>
            1.6626207530498505e-01 -7.8334964811801910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 983 9.0666092000901699e-04</internalNodes>
          <leafValues>
            -7.6644726097583771e-02 1.7848509550094604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 984 2.4669477716088295e-03</internalNodes>
          <leafValues>
            -6.7815430462360382e-02 1.7249815165996552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 985 -6.9084395654499531e-03</internalNodes>
          <leafValues>
            1.7707586288452148e-01 -6.3382834196090698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 986 -8.2584276795387268e-02</internalNodes>
          <leafValues>
            -2.5020807981491089e-01 5.0696242600679398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 987 1.4815542846918106e-02</internalNodes>
          <leafValues>
            -8.0583885312080383e-02 1.5806017816066742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -8.9506409130990505e-04</internalNodes>
          <leafValues>
            -1.8017096817493439e-01 6.0854122042655945e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 988 8.3399340510368347e-03</internalNodes>
          <leafValues>
            -8.8590756058692932e-02 1.5429933369159698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 989 -1.4901404082775116e-01</internalNodes>
          <leafValues>
            3.8462471961975098e-01 -3.7760872393846512e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 990 -8.2820223178714514e-04</internalNodes>
          <leafValues>
            1.0030382126569748e-01 -1.2898142635822296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 991 -1.7970280023291707e-03</internalNodes>
          <leafValues>
            1.7236319184303284e-01 -7.3266983032226562e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 992 1.5893978998064995e-02</internalNodes>
          <leafValues>
            -6.2333673238754272e-02 2.2621260583400726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 993 -2.4836479497025721e-05</internalNodes>
          <leafValues>
            7.7498219907283783e-02 -1.5794380009174347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 994 -1.1731702089309692e-01</internalNodes>
          <leafValues>
            2.2225630283355713e-01 -6.2347166240215302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 995 3.2242044107988477e-04</internalNodes>
          <leafValues>
            -7.8570395708084106e-02 1.5899389982223511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 996 -2.3189508356153965e-03</internalNodes>
          <leafValues>
            -2.7841427922248840e-01 4.5213397592306137e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 997 -3.2966223079711199e-03</internalNodes>
          <leafValues>
            -4.1145735979080200e-01 2.4362016469240189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 998 2.5376355275511742e-02</internalNodes>
          <leafValues>
            1.3314587064087391e-02 -7.2770792245864868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 999 -6.8455631844699383e-04</internalNodes>
          <leafValues>
            9.8241753876209259e-02 -1.0596296936273575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1000 2.4997167289257050e-02</internalNodes>
          <leafValues>
            -8.4541976451873779e-02 1.4449849724769592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1001 2.4111757520586252e-03</internalNodes>
          <leafValues>
            -8.1359148025512695e-02 1.4990834891796112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1002 -4.5347469858825207e-04</internalNodes>
          <leafValues>
            -2.4273908138275146e-01 4.5288071036338806e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1003 -1.1055791750550270e-02</internalNodes>
          <leafValues>
            2.3201516270637512e-01 -4.8542965203523636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1004 9.3281164765357971e-02</internalNodes>
          <leafValues>
            3.9500288665294647e-02 -2.7511453628540039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1005 4.7760688175912946e-05</internalNodes>
          <leafValues>
            -1.1199851334095001e-01 1.0495745390653610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1006 -5.7572736404836178e-03</internalNodes>
          <leafValues>
            1.6831129789352417e-01 -7.3888763785362244e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1007 -4.3904251651838422e-04</internalNodes>
          <leafValues>
            1.0264910757541656e-01 -1.2691265344619751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1008 6.0988459736108780e-02</internalNodes>
          <leafValues>
            -3.3858019858598709e-02 3.2274556159973145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1009 -1.3015244621783495e-03</internalNodes>
          <leafValues>
            6.9008767604827881e-02 -1.6836334764957428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1010 2.5758761912584305e-02</internalNodes>
          <leafValues>
            1.6047231853008270e-02 -5.6011784076690674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1011 -1.4401471614837646e-01</internalNodes>
          <leafValues>
            -7.4861991405487061e-01 1.2649745680391788e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1012 -1.1768346652388573e-02</internalNodes>
          <leafValues>
            -1.9130341708660126e-01 5.5692933499813080e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 1.1633031070232391e-02</internalNodes>
          <leafValues>
            5.6616701185703278e-02 -2.3773604631423950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1013 -9.9646627902984619e-02</internalNodes>
          <leafValues>
            -3.8055920600891113e-01 2.6109781116247177e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1014 5.6044701486825943e-03</internalNodes>
          <leafValues>
            -5.4363116621971130e-02 2.2141243517398834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1015 -3.8319537998177111e-04</internalNodes>
          <leafValues>
            1.0873614251613617e-01 -9.2269457876682281e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1016 -7.0480140857398510e-03</internalNodes>
          <leafValues>
            1.1991002410650253e-01 -9.3625046312808990e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1017 3.3398442901670933e-03</internalNodes>
          <leafValues>
            -6.3686236739158630e-02 1.8531711399555206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 2.8230744646862149e-04</internalNodes>
          <leafValues>
            4.7974415123462677e-02 -2.0320454239845276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1018 -6.4249038696289062e-03</internalNodes>
          <leafValues>
            1.4577218890190125e-01 -7.4658796191215515e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1019 3.7945467047393322e-03</internalNodes>
          <leafValues>
            -7.8367911279201508e-02 1.7965099215507507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1020 -2.2320696152746677e-03</internalNodes>
          <leafValues>
            1.1346539109945297e-01 -9.9867656826972961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1021 -1.9852785044349730e-04</internalNodes>
          <leafValues>
            7.4481084942817688e-02 -1.4582946896553040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1022 2.2514425218105316e-03</internalNodes>
          <leafValues>
            -5.4380092769861221e-02 2.0085676014423370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1023 -2.7390074683353305e-04</internalNodes>
          <leafValues>
            -2.0354335010051727e-01 5.9214323759078979e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1024 5.6389300152659416e-03</internalNodes>
          <leafValues>
            2.1574253216385841e-02 -4.2489984631538391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1025 -3.2914139330387115e-02</internalNodes>
          <leafValues>
            -1.1631584912538528e-01 7.6766751706600189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1026 -1.2812929926440120e-03</internalNodes>
          <leafValues>
            6.1753325164318085e-02 -1.8688894808292389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 7.6207742094993591e-02</internalNodes>
          <leafValues>
            4.6535450965166092e-02 -2.4155353009700775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1027 2.0423480309545994e-03</internalNodes>
          <leafValues>
            -7.0136219263076782e-02 1.5112379193305969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1028 4.5666185906156898e-04</internalNodes>
          <leafValues>
            -6.8584181368350983e-02 1.3832670450210571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1029 -9.9959652870893478e-03</internalNodes>
          <leafValues>
            -6.6583114862442017e-01 1.5378604643046856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1030 5.9396643191576004e-03</internalNodes>
          <leafValues>
            -4.2685508728027344e-02 2.2702619433403015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1031 9.3229347839951515e-05</internalNodes>
          <leafValues>
            5.4587498307228088e-02 -1.9562664628028870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1032 -2.0171749591827393e-01</internalNodes>
          <leafValues>
            -7.8548204898834229e-01 8.5364468395709991e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1033 2.9919988010078669e-03</internalNodes>
          <leafValues>
            -7.0138387382030487e-02 1.3347263634204865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1034 -1.4080233871936798e-01</internalNodes>
          <leafValues>
            1.7714853584766388e-01 -6.4404368400573730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1035 -1.8642379436641932e-03</internalNodes>
          <leafValues>
            -1.7490839958190918e-01 5.6834068149328232e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1036 1.1320464313030243e-02</internalNodes>
          <leafValues>
            5.3749561309814453e-02 -1.9630517065525055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1037 -1.5912611037492752e-02</internalNodes>
          <leafValues>
            2.1942254900932312e-01 -4.6410493552684784e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1038 -1.8835315713658929e-03</internalNodes>
          <leafValues>
            -1.8462197482585907e-01 5.7969462126493454e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1039 3.8621060550212860e-02</internalNodes>
          <leafValues>
            3.1366068869829178e-02 -3.1226518750190735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1040 -6.6940374672412872e-03</internalNodes>
          <leafValues>
            -1.2423077225685120e-01 7.6526835560798645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1041 -2.4686423130333424e-03</internalNodes>
          <leafValues>
            1.6225276887416840e-01 -7.2710298001766205e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1042 -2.1318853832781315e-03</internalNodes>
          <leafValues>
            1.4238975942134857e-01 -6.6603466868400574e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1043 -3.5230323672294617e-02</internalNodes>
          <leafValues>
            -4.8255875706672668e-01 2.1058486774563789e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1044 2.3528283927589655e-03</internalNodes>
          <leafValues>
            -6.6916227340698242e-02 1.6390256583690643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1045 -1.5321159735321999e-03</internalNodes>
          <leafValues>
            1.8980559706687927e-01 -5.2560389041900635e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1046 -2.2373236788553186e-05</internalNodes>
          <leafValues>
            -1.6851484775543213e-01 6.1764605343341827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1047 -4.5954845845699310e-03</internalNodes>
          <leafValues>
            2.3473964631557465e-01 -4.3608654290437698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1048 -2.3021392989903688e-03</internalNodes>
          <leafValues>
            -1.8236389756202698e-01 5.3828477859497070e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1049 6.1941161751747131e-02</internalNodes>
          <leafValues>
            -2.0692303776741028e-02 5.0735902786254883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1050 -7.9000450205057859e-04</internalNodes>
          <leafValues>
            6.5674602985382080e-02 -1.5387459099292755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1051 -2.4970681406557560e-03</internalNodes>
          <leafValues>
            1.0236528515815735e-01 -1.0700600594282150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1052 1.4679605141282082e-02</internalNodes>
          <leafValues>
            -8.7700925767421722e-02 1.1025775969028473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1053 -2.6859603822231293e-02</internalNodes>
          <leafValues>
            -6.4837974309921265e-01 1.4507189393043518e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1054 -1.7773328581824899e-03</internalNodes>
          <leafValues>
            1.1116767674684525e-01 -8.8617503643035889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1055 -3.1289584003388882e-03</internalNodes>
          <leafValues>
            1.5792264044284821e-01 -8.2392200827598572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -1.2995948782190681e-03</internalNodes>
          <leafValues>
            -3.1281167268753052e-01 3.0077058821916580e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.2365883048623800e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1056 -1.3645308092236519e-02</internalNodes>
          <leafValues>
            5.8992183208465576e-01 -2.3832923173904419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1057 3.6888227332383394e-03</internalNodes>
          <leafValues>
            -2.1094565093517303e-01 3.7229940295219421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -1.7460694070905447e-03</internalNodes>
          <leafValues>
            3.1307157874107361e-01 -2.0028369128704071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 1.4051271136850119e-03</internalNodes>
          <leafValues>
            -1.5010222792625427e-01 2.8843608498573303e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1058 -5.5333301424980164e-03</internalNodes>
          <leafValues>
            4.2834964394569397e-01 -8.6433760821819305e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1058 2.4535215925425291e-03</internalNodes>
          <leafValues>
            -1.3752739131450653e-01 3.3647578954696655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1059 3.7532074202317744e-05</internalNodes>
          <leafValues>
            -2.3173484206199646e-01 1.5851622819900513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1060 6.4787489175796509e-01</internalNodes>
          <leafValues>
            5.2593156695365906e-02 -8.1304734945297241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 3.2186121679842472e-03</internalNodes>
          <leafValues>
            -8.3500437438488007e-02 3.6934861540794373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1061 -1.9120994693366811e-05</internalNodes>
          <leafValues>
            1.5792311728000641e-01 -1.9858208298683167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1062 9.6226632595062256e-03</internalNodes>
          <leafValues>
            4.6931710094213486e-02 -4.0955358743667603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1063 5.7652749819681048e-04</internalNodes>
          <leafValues>
            -1.0686623305082321e-01 2.2047212719917297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1064 -1.3676608912646770e-02</internalNodes>
          <leafValues>
            -3.9330559968948364e-01 6.7478619515895844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1065 1.3845672830939293e-02</internalNodes>
          <leafValues>
            5.5413339287042618e-02 -3.7093472480773926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1066 -3.7262693047523499e-02</internalNodes>
          <leafValues>
            -3.5168391466140747e-01 6.4912416040897369e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1067 9.2794164083898067e-04</internalNodes>
          <leafValues>
            -9.2744439840316772e-02 2.2065693140029907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1068 2.5042140623554587e-04</internalNodes>
          <leafValues>
            -1.2806043028831482e-01 1.6630013287067413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1069 -1.2446868233382702e-02</internalNodes>
          <leafValues>
            -2.3732742667198181e-01 1.0173141956329346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1070 -1.9468801838229410e-05</internalNodes>
          <leafValues>
            9.1772794723510742e-02 -2.8550833463668823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1071 5.6654019281268120e-03</internalNodes>
          <leafValues>
            -5.8954764157533646e-02 3.5915800929069519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1072 -8.4028560668230057e-03</internalNodes>
          <leafValues>
            2.6967203617095947e-01 -6.9469906389713287e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1073 -1.1299664620310068e-03</internalNodes>
          <leafValues>
            1.0625415295362473e-01 -1.8846897780895233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -2.8997303452342749e-03</internalNodes>
          <leafValues>
            -3.4181132912635803e-01 4.6454630792140961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -2.7217594906687737e-03</internalNodes>
          <leafValues>
            2.5128397345542908e-01 -7.2476163506507874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1074 -2.9423024971038103e-03</internalNodes>
          <leafValues>
            2.8326651453971863e-01 -5.8365799486637115e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -4.1996234358521178e-05</internalNodes>
          <leafValues>
            8.9179500937461853e-02 -1.9605259597301483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1075 5.8220610022544861e-02</internalNodes>
          <leafValues>
            3.2261494547128677e-02 -4.6207201480865479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1076 -8.6247995495796204e-03</internalNodes>
          <leafValues>
            1.9536548852920532e-01 -8.7418273091316223e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1077 -1.6697986051440239e-02</internalNodes>
          <leafValues>
            -6.7698013782501221e-01 2.5320909917354584e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1078 7.5959777459502220e-03</internalNodes>
          <leafValues>
            -4.4084157794713974e-02 4.2959702014923096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1079 -1.8707065464695916e-05</internalNodes>
          <leafValues>
            1.1612696945667267e-01 -1.4267162978649139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1080 1.1781701818108559e-02</internalNodes>
          <leafValues>
            -1.0362038016319275e-01 1.7854508757591248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1081 -3.7661564419977367e-05</internalNodes>
          <leafValues>
            1.0377550125122070e-01 -1.7168474197387695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1082 6.3189421780407429e-04</internalNodes>
          <leafValues>
            -1.4051005244255066e-01 1.0635025054216385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1083 -2.0605932921171188e-02</internalNodes>
          <leafValues>
            -4.4234147667884827e-01 3.6867573857307434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1084 7.2493255138397217e-03</internalNodes>
          <leafValues>
            -6.8005926907062531e-02 2.5758358836174011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1085 -6.8147522397339344e-03</internalNodes>
          <leafValues>
            3.3315902948379517e-01 -4.5928984880447388e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.6837132871150970e-02</internalNodes>
          <leafValues>
            1.3502313196659088e-01 -1.1538214981555939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -1.9081908249063417e-05</internalNodes>
          <leafValues>
            8.6731813848018646e-02 -1.7012670636177063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1086 -1.1640165466815233e-03</internalNodes>
          <leafValues>
            1.8645073473453522e-01 -7.7259786427021027e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 3.1013118568807840e-03</internalNodes>
          <leafValues>
            4.5065205544233322e-02 -3.4397590160369873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1087 3.0372291803359985e-01</internalNodes>
          <leafValues>
            1.5093630179762840e-02 -8.5963827371597290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1088 2.2046724334359169e-03</internalNodes>
          <leafValues>
            -9.3039743602275848e-02 1.7062741518020630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1089 -1.0890541598200798e-03</internalNodes>
          <leafValues>
            1.9975033402442932e-01 -7.2933964431285858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1043 3.6875165998935699e-02</internalNodes>
          <leafValues>
            2.4978054687380791e-02 -6.0859191417694092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 -1.3003972172737122e-01</internalNodes>
          <leafValues>
            -3.8647720217704773e-01 3.0139485374093056e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1090 3.6335955373942852e-03</internalNodes>
          <leafValues>
            4.1196465492248535e-02 -3.0521908402442932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1091 8.0043962225317955e-04</internalNodes>
          <leafValues>
            -8.9469492435455322e-02 1.5618532896041870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1092 -4.4180747866630554e-01</internalNodes>
          <leafValues>
            4.2758658528327942e-01 -3.0711764469742775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1093 -6.4141571521759033e-02</internalNodes>
          <leafValues>
            -7.8464460372924805e-01 1.8892483785748482e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1094 -4.3447136878967285e-02</internalNodes>
          <leafValues>
            3.3671253919601440e-01 -4.4603895395994186e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1095 -2.4652436841279268e-03</internalNodes>
          <leafValues>
            -1.9501283764839172e-01 6.6395893692970276e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1096 -1.0781734017655253e-03</internalNodes>
          <leafValues>
            1.4205385744571686e-01 -9.3428485095500946e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1097 -4.0316322701983154e-04</internalNodes>
          <leafValues>
            9.2453122138977051e-02 -1.4580126106739044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1098 -6.2266527675092220e-03</internalNodes>
          <leafValues>
            1.9241297245025635e-01 -8.3304904401302338e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1099 -6.5920481574721634e-05</internalNodes>
          <leafValues>
            6.7741096019744873e-02 -2.0390725135803223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1100 -3.6049701273441315e-02</internalNodes>
          <leafValues>
            -1.7772352695465088e-01 9.0144313871860504e-02</leafValues></_></weakClassifiers></_></stages>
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
          8 16 12 4 -1.</_>
        <_>
          8 18 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 6 13 -1.</_>
        <_>
          14 4 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 19 -1.</_>
        <_>
          3 1 3 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 8 6 -1.</_>
        <_>
          4 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 14 4 -1.</_>
        <_>
          1 2 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 5 4 -1.</_>
        <_>
          8 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 8 10 -1.</_>
        <_>
          12 1 4 5 2.</_>
        <_>
          16 6 4 5 2.</_></rects>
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
          16 11 4 8 -1.</_>
        <_>
          18 11 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 6 4 -1.</_>
        <_>
          6 14 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 12 -1.</_>
        <_>
          1 0 3 6 2.</_>
        <_>
          4 6 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 4 10 -1.</_>
        <_>
          17 7 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 17 4 -1.</_>
        <_>
          0 18 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 10 4 -1.</_>
        <_>
          5 2 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 13 4 -1.</_>
        <_>
          2 2 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 1 -1.</_>
        <_>
          8 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 13 -1.</_>
        <_>
          3 2 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 6 9 -1.</_>
        <_>
          13 6 3 9 2.</_></rects>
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
          8 13 3 1 -1.</_>
        <_>
          9 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 9 -1.</_>
        <_>
          3 7 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 9 -1.</_>
        <_>
          18 1 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 8 10 -1.</_>
        <_>
          6 6 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 16 2 -1.</_>
        <_>
          2 19 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 4 2 -1.</_>
        <_>
          7 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 4 12 -1.</_>
        <_>
          14 6 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 17 -1.</_>
        <_>
          3 3 3 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 6 -1.</_>
        <_>
          3 6 2 6 2.</_></rects>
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
          15 5 4 9 -1.</_>
        <_>
          17 5 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 4 2 -1.</_>
        <_>
          7 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 12 8 -1.</_>
        <_>
          7 16 12 4 2.</_></rects>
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
          11 13 1 4 -1.</_>
        <_>
          11 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 6 3 -1.</_>
        <_>
          7 14 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 2 4 -1.</_>
        <_>
          7 12 2 2 2.</_></rects>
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
          4 0 12 4 -1.</_>
        <_>
          4 2 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 6 11 -1.</_>
        <_>
          17 9 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 8 18 -1.</_>
        <_>
          14 2 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 10 -1.</_>
        <_>
          2 0 4 5 2.</_>
        <_>
          6 5 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 4 10 -1.</_>
        <_>
          17 6 2 10 2.</_></rects>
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
          8 13 6 4 -1.</_>
        <_>
          8 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 16 -1.</_>
        <_>
          12 3 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 14 6 -1.</_>
        <_>
          1 3 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 4 1 -1.</_>
        <_>
          8 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 3 -1.</_>
        <_>
          7 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 3 6 -1.</_>
        <_>
          2 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 11 -1.</_>
        <_>
          2 7 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 7 -1.</_>
        <_>
          2 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 13 -1.</_>
        <_>
          13 0 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 7 6 -1.</_>
        <_>
          11 17 7 3 2.</_></rects>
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
          17 3 3 17 -1.</_>
        <_>
          18 3 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 7 -1.</_>
        <_>
          13 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 5 15 -1.</_>
        <_>
          13 5 5 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 11 -1.</_>
        <_>
          18 3 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 4 -1.</_>
        <_>
          2 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 4 -1.</_>
        <_>
          3 1 3 2 2.</_>
        <_>
          6 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 5 -1.</_>
        <_>
          8 0 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 2 2 -1.</_>
        <_>
          7 13 1 1 2.</_>
        <_>
          8 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 8 9 -1.</_>
        <_>
          14 5 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 20 6 -1.</_>
        <_>
          5 14 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 4 -1.</_>
        <_>
          1 2 3 2 2.</_>
        <_>
          4 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 2 1 -1.</_>
        <_>
          13 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 3 1 -1.</_>
        <_>
          13 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 3 4 -1.</_>
        <_>
          10 1 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 3 3 -1.</_>
        <_>
          10 1 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 8 1 -1.</_>
        <_>
          9 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 4 -1.</_>
        <_>
          2 2 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 3 4 -1.</_>
        <_>
          10 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 3 17 -1.</_>
        <_>
          8 1 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 4 2 -1.</_>
        <_>
          6 10 2 2 2.</_></rects>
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
          8 0 4 6 -1.</_>
        <_>
          9 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 7 16 -1.</_>
        <_>
          12 5 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 6 -1.</_>
        <_>
          6 3 9 3 2.</_></rects>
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
          1 4 4 13 -1.</_>
        <_>
          3 4 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 18 -1.</_>
        <_>
          4 2 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 7 -1.</_>
        <_>
          17 0 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 8 8 -1.</_>
        <_>
          12 11 4 4 2.</_>
        <_>
          16 15 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 3 4 -1.</_>
        <_>
          7 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 6 6 -1.</_>
        <_>
          1 13 3 3 2.</_>
        <_>
          4 16 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 17 18 -1.</_>
        <_>
          3 11 17 9 2.</_></rects>
      <tilted>0</tilted></_>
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
          9 12 4 4 -1.</_>
        <_>
          9 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 2 2 -1.</_>
        <_>
          7 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 11 12 -1.</_>
        <_>
          2 10 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 6 4 -1.</_>
        <_>
          14 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 17 8 -1.</_>
        <_>
          1 4 17 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 6 -1.</_>
        <_>
          1 0 4 3 2.</_>
        <_>
          5 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 4 2 -1.</_>
        <_>
          10 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 7 -1.</_>
        <_>
          11 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 4 8 -1.</_>
        <_>
          14 12 2 4 2.</_>
        <_>
          16 16 2 4 2.</_></rects>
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
          0 4 4 11 -1.</_>
        <_>
          1 4 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 10 -1.</_>
        <_>
          1 5 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 4 6 -1.</_>
        <_>
          4 14 2 3 2.</_>
        <_>
          6 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          5 19 12 1 -1.</_>
        <_>
          8 19 6 1 2.</_></rects>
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
          15 8 2 7 -1.</_>
        <_>
          16 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 6 -1.</_>
        <_>
          5 2 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 10 10 -1.</_>
        <_>
          5 8 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 15 -1.</_>
        <_>
          5 5 10 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 4 -1.</_>
        <_>
          8 2 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 5 6 -1.</_>
        <_>
          10 3 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 7 -1.</_>
        <_>
          8 0 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 2 9 -1.</_>
        <_>
          15 7 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 20 -1.</_>
        <_>
          19 0 1 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 13 2 -1.</_>
        <_>
          7 19 13 1 2.</_></rects>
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
          1 1 4 10 -1.</_>
        <_>
          1 1 2 5 2.</_>
        <_>
          3 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 4 4 -1.</_>
        <_>
          9 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 3 -1.</_>
        <_>
          10 13 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 1 -1.</_>
        <_>
          10 0 10 1 2.</_></rects>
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
          0 1 4 10 -1.</_>
        <_>
          2 1 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 6 3 -1.</_>
        <_>
          6 15 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 8 20 -1.</_>
        <_>
          11 5 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 10 -1.</_>
        <_>
          18 6 2 10 2.</_></rects>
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
          7 12 2 2 -1.</_>
        <_>
          7 12 1 1 2.</_>
        <_>
          8 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 3 12 -1.</_>
        <_>
          8 11 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 4 4 -1.</_>
        <_>
          13 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 20 -1.</_>
        <_>
          6 0 6 20 3.</_></rects>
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
          10 0 6 4 -1.</_>
        <_>
          10 0 3 2 2.</_>
        <_>
          13 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 3 2 -1.</_>
        <_>
          12 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 3 2 -1.</_>
        <_>
          13 14 3 1 2.</_></rects>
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
          5 9 4 5 -1.</_>
        <_>
          7 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 10 -1.</_>
        <_>
          14 0 3 5 2.</_>
        <_>
          17 5 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 1 -1.</_>
        <_>
          17 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 6 -1.</_>
        <_>
          1 2 16 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 6 -1.</_>
        <_>
          6 2 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 3 2 -1.</_>
        <_>
          11 3 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 5 3 -1.</_>
        <_>
          15 4 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 8 2 -1.</_>
        <_>
          13 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 20 -1.</_>
        <_>
          2 0 2 20 2.</_></rects>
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
          0 6 4 6 -1.</_>
        <_>
          1 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 5 -1.</_>
        <_>
          12 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 12 -1.</_>
        <_>
          12 3 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 7 -1.</_>
        <_>
          17 8 2 7 2.</_></rects>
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
          10 12 1 2 -1.</_>
        <_>
          10 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 9 3 -1.</_>
        <_>
          9 13 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 9 4 -1.</_>
        <_>
          8 18 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 9 6 -1.</_>
        <_>
          5 6 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 7 4 -1.</_>
        <_>
          8 15 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 8 1 -1.</_>
        <_>
          8 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 10 9 -1.</_>
        <_>
          5 11 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 14 6 -1.</_>
        <_>
          3 3 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 7 15 -1.</_>
        <_>
          13 7 7 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 4 4 -1.</_>
        <_>
          6 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 4 5 -1.</_>
        <_>
          17 9 2 5 2.</_></rects>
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
          3 0 9 2 -1.</_>
        <_>
          3 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 4 4 -1.</_>
        <_>
          14 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 12 -1.</_>
        <_>
          8 11 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 3 4 -1.</_>
        <_>
          11 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 19 -1.</_>
        <_>
          5 1 10 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 20 -1.</_>
        <_>
          5 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 17 14 -1.</_>
        <_>
          2 11 17 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 3 -1.</_>
        <_>
          5 1 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 18 12 -1.</_>
        <_>
          1 8 18 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 12 -1.</_>
        <_>
          17 0 1 6 2.</_>
        <_>
          18 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 3 7 -1.</_>
        <_>
          17 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 1 2 -1.</_>
        <_>
          0 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 8 2 -1.</_>
        <_>
          6 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 2 -1.</_>
        <_>
          0 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 4 12 -1.</_>
        <_>
          11 4 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 6 6 -1.</_>
        <_>
          2 14 3 3 2.</_>
        <_>
          5 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 7 -1.</_>
        <_>
          12 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 10 15 -1.</_>
        <_>
          13 2 5 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 20 -1.</_>
        <_>
          16 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 2 2 -1.</_>
        <_>
          7 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          11 0 3 6 -1.</_>
        <_>
          12 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 4 2 -1.</_>
        <_>
          5 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 9 -1.</_>
        <_>
          2 0 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 3 12 -1.</_>
        <_>
          15 0 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 1 4 -1.</_>
        <_>
          8 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 1 12 -1.</_>
        <_>
          10 9 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 9 -1.</_>
        <_>
          8 3 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 8 4 -1.</_>
        <_>
          11 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 6 -1.</_>
        <_>
          17 5 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 2 -1.</_>
        <_>
          7 15 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 7 -1.</_>
        <_>
          5 0 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 18 -1.</_>
        <_>
          6 2 6 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 2 12 -1.</_>
        <_>
          9 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 19 12 -1.</_>
        <_>
          0 12 19 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 11 4 -1.</_>
        <_>
          5 2 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 8 8 -1.</_>
        <_>
          4 12 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 8 -1.</_>
        <_>
          15 1 2 4 2.</_>
        <_>
          17 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 4 3 -1.</_>
        <_>
          14 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 3 2 -1.</_>
        <_>
          7 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 3 3 -1.</_>
        <_>
          8 14 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 4 -1.</_>
        <_>
          0 3 3 2 2.</_>
        <_>
          3 5 3 2 2.</_></rects>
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
          16 0 4 1 -1.</_>
        <_>
          18 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 4 -1.</_>
        <_>
          12 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 6 12 -1.</_>
        <_>
          14 14 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 2 12 -1.</_>
        <_>
          18 4 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 1 -1.</_>
        <_>
          18 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 4 -1.</_>
        <_>
          16 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 19 4 -1.</_>
        <_>
          1 17 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 11 4 -1.</_>
        <_>
          6 17 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 4 -1.</_>
        <_>
          16 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 1 -1.</_>
        <_>
          3 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 11 16 -1.</_>
        <_>
          5 9 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 8 -1.</_>
        <_>
          11 0 2 4 2.</_>
        <_>
          13 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 4 -1.</_>
        <_>
          2 0 3 2 2.</_>
        <_>
          5 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 4 4 -1.</_>
        <_>
          4 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 10 -1.</_>
        <_>
          18 0 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 4 4 -1.</_>
        <_>
          4 12 4 2 2.</_></rects>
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
          18 5 2 7 -1.</_>
        <_>
          19 5 1 7 2.</_></rects>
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
          12 18 6 2 -1.</_>
        <_>
          12 18 3 1 2.</_>
        <_>
          15 19 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 2 1 -1.</_>
        <_>
          7 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 12 1 -1.</_>
        <_>
          11 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 4 1 -1.</_>
        <_>
          15 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 11 -1.</_>
        <_>
          3 1 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 20 -1.</_>
        <_>
          3 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 8 2 -1.</_>
        <_>
          11 0 4 1 2.</_>
        <_>
          15 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 10 -1.</_>
        <_>
          7 0 2 10 3.</_></rects>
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
          0 0 20 20 -1.</_>
        <_>
          0 0 10 10 2.</_>
        <_>
          10 10 10 10 2.</_></rects>
      <tilted>0</tilted></_>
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
          14 0 4 8 -1.</_>
        <_>
          15 0 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 4 5 -1.</_>
        <_>
          16 4 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 6 12 -1.</_>
        <_>
          17 8 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 9 -1.</_>
        <_>
          18 0 2 9 2.</_></rects>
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
          10 12 2 8 -1.</_>
        <_>
          10 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 9 1 -1.</_>
        <_>
          9 15 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 1 12 -1.</_>
        <_>
          19 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 9 2 -1.</_>
        <_>
          1 2 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 1 2 -1.</_>
        <_>
          10 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 2 14 -1.</_>
        <_>
          17 5 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 8 -1.</_>
        <_>
          14 0 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 2 2 -1.</_>
        <_>
          9 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 16 -1.</_>
        <_>
          1 2 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 4 -1.</_>
        <_>
          0 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 18 4 -1.</_>
        <_>
          8 2 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 3 12 -1.</_>
        <_>
          10 10 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 2 9 -1.</_>
        <_>
          14 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 10 3 -1.</_>
        <_>
          9 12 10 1 3.</_></rects>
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
          2 0 17 3 -1.</_>
        <_>
          2 1 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 4 8 -1.</_>
        <_>
          14 1 2 4 2.</_>
        <_>
          16 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 2 4 -1.</_>
        <_>
          15 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 7 8 -1.</_>
        <_>
          9 16 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 10 3 -1.</_>
        <_>
          6 17 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 10 9 -1.</_>
        <_>
          7 8 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 11 12 -1.</_>
        <_>
          7 8 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 6 2 -1.</_>
        <_>
          6 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 4 -1.</_>
        <_>
          8 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 16 3 -1.</_>
        <_>
          2 3 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 4 -1.</_>
        <_>
          7 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 3 -1.</_>
        <_>
          8 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 4 6 -1.</_>
        <_>
          14 1 2 3 2.</_>
        <_>
          16 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 3 3 -1.</_>
        <_>
          16 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 10 -1.</_>
        <_>
          18 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 6 -1.</_>
        <_>
          16 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 4 4 -1.</_>
        <_>
          16 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 12 -1.</_>
        <_>
          14 0 1 12 3.</_></rects>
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
          14 12 5 4 -1.</_>
        <_>
          14 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 6 10 -1.</_>
        <_>
          5 10 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 7 4 -1.</_>
        <_>
          13 1 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 6 -1.</_>
        <_>
          0 2 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 1 -1.</_>
        <_>
          8 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 8 1 -1.</_>
        <_>
          6 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 2 9 -1.</_>
        <_>
          4 3 2 3 3.</_></rects>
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
          2 7 4 4 -1.</_>
        <_>
          4 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 16 -1.</_>
        <_>
          4 2 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 4 6 -1.</_>
        <_>
          12 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 12 -1.</_>
        <_>
          14 11 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 1 2 -1.</_>
        <_>
          14 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 3 1 -1.</_>
        <_>
          11 14 1 1 3.</_></rects>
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
          4 7 10 10 -1.</_>
        <_>
          4 12 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 7 12 -1.</_>
        <_>
          7 11 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 6 9 -1.</_>
        <_>
          9 14 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 9 3 -1.</_>
        <_>
          9 11 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 18 -1.</_>
        <_>
          0 1 9 9 2.</_>
        <_>
          9 10 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 12 4 -1.</_>
        <_>
          4 6 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 6 14 -1.</_>
        <_>
          14 6 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 2 -1.</_>
        <_>
          4 1 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 16 -1.</_>
        <_>
          16 4 2 16 3.</_></rects>
      <tilted>0</tilted></_>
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
          2 0 16 16 -1.</_>
        <_>
          2 8 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 11 4 -1.</_>
        <_>
          4 1 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 5 -1.</_>
        <_>
          7 0 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 5 2 -1.</_>
        <_>
          5 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 7 2 -1.</_>
        <_>
          5 14 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 4 -1.</_>
        <_>
          7 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 20 -1.</_>
        <_>
          1 0 1 20 2.</_></rects>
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
          0 6 6 7 -1.</_>
        <_>
          2 6 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 4 -1.</_>
        <_>
          16 15 4 2 2.</_></rects>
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
          0 8 6 12 -1.</_>
        <_>
          0 8 3 6 2.</_>
        <_>
          3 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 3 7 -1.</_>
        <_>
          1 7 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 9 18 -1.</_>
        <_>
          13 6 3 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 2 7 -1.</_>
        <_>
          18 7 1 7 2.</_></rects>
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
          2 0 18 20 -1.</_>
        <_>
          2 0 9 10 2.</_>
        <_>
          11 10 9 10 2.</_></rects>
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
          14 0 3 9 -1.</_>
        <_>
          15 0 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 5 -1.</_>
        <_>
          12 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 6 2 -1.</_>
        <_>
          8 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 10 -1.</_>
        <_>
          4 0 7 5 2.</_>
        <_>
          11 5 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 12 15 -1.</_>
        <_>
          1 10 12 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 4 3 -1.</_>
        <_>
          14 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 8 1 -1.</_>
        <_>
          10 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 4 1 -1.</_>
        <_>
          9 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 16 16 -1.</_>
        <_>
          2 4 16 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 5 6 -1.</_>
        <_>
          15 3 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 4 -1.</_>
        <_>
          0 0 4 2 2.</_>
        <_>
          4 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 6 9 -1.</_>
        <_>
          2 11 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 16 3 -1.</_>
        <_>
          4 18 16 1 3.</_></rects>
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
          1 0 4 20 -1.</_>
        <_>
          1 0 2 10 2.</_>
        <_>
          3 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 4 4 -1.</_>
        <_>
          14 8 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 2 4 -1.</_>
        <_>
          13 16 1 2 2.</_>
        <_>
          14 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 6 9 -1.</_>
        <_>
          10 14 2 3 9.</_></rects>
      <tilted>0</tilted></_>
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
          10 0 10 2 -1.</_>
        <_>
          10 0 5 1 2.</_>
        <_>
          15 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 10 4 -1.</_>
        <_>
          5 1 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 9 4 -1.</_>
        <_>
          1 1 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 8 -1.</_>
        <_>
          9 0 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 6 2 -1.</_>
        <_>
          8 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 6 9 -1.</_>
        <_>
          6 0 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 6 -1.</_>
        <_>
          0 3 2 3 2.</_>
        <_>
          2 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 6 10 -1.</_>
        <_>
          2 10 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 6 -1.</_>
        <_>
          0 2 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 8 3 -1.</_>
        <_>
          8 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 4 6 -1.</_>
        <_>
          7 13 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 14 20 -1.</_>
        <_>
          8 0 7 20 2.</_></rects>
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
          7 12 1 6 -1.</_>
        <_>
          7 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 1 9 -1.</_>
        <_>
          11 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 15 16 -1.</_>
        <_>
          5 12 15 8 2.</_></rects>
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
          13 4 4 10 -1.</_>
        <_>
          13 9 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 4 3 -1.</_>
        <_>
          16 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 2 7 -1.</_>
        <_>
          16 13 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 3 6 -1.</_>
        <_>
          17 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 16 17 -1.</_>
        <_>
          4 3 8 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 4 11 -1.</_>
        <_>
          13 4 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 3 15 -1.</_>
        <_>
          1 2 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 2 1 -1.</_>
        <_>
          10 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 5 -1.</_>
        <_>
          9 0 5 5 3.</_></rects>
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
          2 2 4 6 -1.</_>
        <_>
          2 2 2 3 2.</_>
        <_>
          4 5 2 3 2.</_></rects>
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
          14 14 2 1 -1.</_>
        <_>
          15 14 1 1 2.</_></rects>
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
          8 11 4 4 -1.</_>
        <_>
          8 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 7 16 -1.</_>
        <_>
          10 4 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 6 5 -1.</_>
        <_>
          14 2 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 2 8 -1.</_>
        <_>
          1 1 1 4 2.</_>
        <_>
          2 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 3 3 -1.</_>
        <_>
          11 14 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 16 10 -1.</_>
        <_>
          4 10 8 5 2.</_>
        <_>
          12 15 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 4 6 -1.</_>
        <_>
          2 14 2 3 2.</_>
        <_>
          4 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 5 12 -1.</_>
        <_>
          15 8 5 6 2.</_></rects>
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
          0 0 17 4 -1.</_>
        <_>
          0 2 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 7 2 7 -1.</_>
        <_>
          19 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 2 2 -1.</_>
        <_>
          7 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 2 1 -1.</_>
        <_>
          11 15 1 1 2.</_></rects>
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
          5 19 9 1 -1.</_>
        <_>
          8 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 2 -1.</_>
        <_>
          2 0 2 2 2.</_></rects>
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
          1 10 6 10 -1.</_>
        <_>
          3 10 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 2 1 -1.</_>
        <_>
          5 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 4 -1.</_>
        <_>
          8 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 7 -1.</_>
        <_>
          15 0 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 6 2 -1.</_>
        <_>
          5 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 9 -1.</_>
        <_>
          11 0 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 9 6 -1.</_>
        <_>
          0 14 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 6 -1.</_>
        <_>
          17 1 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 4 6 -1.</_>
        <_>
          15 3 2 3 2.</_>
        <_>
          17 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 6 2 -1.</_>
        <_>
          15 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 20 -1.</_>
        <_>
          0 5 20 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 3 -1.</_>
        <_>
          16 3 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 10 2 -1.</_>
        <_>
          10 1 5 1 2.</_>
        <_>
          15 2 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 4 2 -1.</_>
        <_>
          9 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 2 7 -1.</_>
        <_>
          8 12 1 7 2.</_></rects>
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
          18 11 1 3 -1.</_>
        <_>
          18 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 4 -1.</_>
        <_>
          12 10 4 2 2.</_>
        <_>
          16 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 6 -1.</_>
        <_>
          10 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 5 -1.</_>
        <_>
          9 0 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 20 -1.</_>
        <_>
          6 0 5 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 12 9 -1.</_>
        <_>
          9 14 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 4 9 -1.</_>
        <_>
          12 2 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 15 9 -1.</_>
        <_>
          0 12 15 3 3.</_></rects>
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
          14 0 4 4 -1.</_>
        <_>
          14 0 2 2 2.</_>
        <_>
          16 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 8 -1.</_>
        <_>
          2 6 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 10 -1.</_>
        <_>
          5 0 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 1 -1.</_>
        <_>
          3 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 6 5 -1.</_>
        <_>
          5 9 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 1 3 -1.</_>
        <_>
          7 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 2 12 -1.</_>
        <_>
          11 10 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 9 6 -1.</_>
        <_>
          8 11 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 6 2 -1.</_>
        <_>
          8 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 2 8 -1.</_>
        <_>
          16 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 2 2 -1.</_>
        <_>
          14 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 2 10 -1.</_>
        <_>
          13 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 6 7 -1.</_>
        <_>
          5 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 4 1 -1.</_>
        <_>
          7 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 1 8 -1.</_>
        <_>
          5 8 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 13 -1.</_>
        <_>
          7 1 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 17 4 -1.</_>
        <_>
          0 1 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 8 4 -1.</_>
        <_>
          8 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 12 6 8 -1.</_>
        <_>
          2 12 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 14 -1.</_>
        <_>
          13 0 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 1 4 -1.</_>
        <_>
          6 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 12 -1.</_>
        <_>
          3 2 3 12 2.</_></rects>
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
          13 0 4 20 -1.</_>
        <_>
          14 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 4 12 -1.</_>
        <_>
          16 8 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 8 3 -1.</_>
        <_>
          16 2 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 18 -1.</_>
        <_>
          17 1 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 10 4 -1.</_>
        <_>
          5 17 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 1 4 -1.</_>
        <_>
          11 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 2 -1.</_>
        <_>
          10 0 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 4 14 -1.</_>
        <_>
          9 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 3 4 -1.</_>
        <_>
          5 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 8 2 -1.</_>
        <_>
          2 1 4 1 2.</_>
        <_>
          6 2 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 4 7 -1.</_>
        <_>
          17 9 2 7 2.</_></rects>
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
          10 10 1 9 -1.</_>
        <_>
          10 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 9 9 -1.</_>
        <_>
          10 13 3 3 9.</_></rects>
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
          0 5 3 10 -1.</_>
        <_>
          1 5 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 3 1 -1.</_>
        <_>
          9 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 8 2 -1.</_>
        <_>
          11 5 4 1 2.</_>
        <_>
          15 6 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 4 6 -1.</_>
        <_>
          11 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 4 4 -1.</_>
        <_>
          3 14 2 2 2.</_>
        <_>
          5 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 18 -1.</_>
        <_>
          12 6 4 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 2 -1.</_>
        <_>
          7 9 2 2 2.</_></rects>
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
          0 8 11 9 -1.</_>
        <_>
          0 11 11 3 3.</_></rects>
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
          13 1 6 19 -1.</_>
        <_>
          15 1 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 2 10 -1.</_>
        <_>
          2 1 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 14 -1.</_>
        <_>
          2 3 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 6 4 -1.</_>
        <_>
          9 6 3 2 2.</_>
        <_>
          12 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 14 6 -1.</_>
        <_>
          1 11 7 3 2.</_>
        <_>
          8 14 7 3 2.</_></rects>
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
          12 0 4 6 -1.</_>
        <_>
          13 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 18 -1.</_>
        <_>
          15 8 2 6 9.</_></rects>
      <tilted>0</tilted></_>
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
          13 16 4 2 -1.</_>
        <_>
          14 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 12 1 -1.</_>
        <_>
          11 19 6 1 2.</_></rects>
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
          0 14 16 6 -1.</_>
        <_>
          0 16 16 2 3.</_></rects>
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
          13 7 3 8 -1.</_>
        <_>
          14 7 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 4 -1.</_>
        <_>
          9 0 5 2 2.</_>
        <_>
          14 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 6 3 -1.</_>
        <_>
          13 6 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 6 9 -1.</_>
        <_>
          4 11 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 8 4 -1.</_>
        <_>
          12 11 4 2 2.</_>
        <_>
          16 13 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 4 4 -1.</_>
        <_>
          15 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 4 14 -1.</_>
        <_>
          14 6 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 3 8 -1.</_>
        <_>
          17 12 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 19 4 -1.</_>
        <_>
          0 1 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 3 -1.</_>
        <_>
          6 1 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 17 3 -1.</_>
        <_>
          2 2 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 2 2 -1.</_>
        <_>
          0 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 12 6 8 -1.</_>
        <_>
          9 12 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 12 6 -1.</_>
        <_>
          9 16 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 2 2 -1.</_>
        <_>
          14 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 4 2 -1.</_>
        <_>
          8 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 6 2 -1.</_>
        <_>
          14 15 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 10 16 -1.</_>
        <_>
          10 4 5 8 2.</_>
        <_>
          15 12 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 11 4 -1.</_>
        <_>
          6 7 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 12 -1.</_>
        <_>
          0 6 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 1 -1.</_>
        <_>
          1 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 8 -1.</_>
        <_>
          5 14 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 15 16 -1.</_>
        <_>
          2 9 15 8 2.</_></rects>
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
          10 15 2 2 -1.</_>
        <_>
          10 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 8 7 -1.</_>
        <_>
          3 12 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 7 3 -1.</_>
        <_>
          11 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 3 9 -1.</_>
        <_>
          8 6 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 5 -1.</_>
        <_>
          1 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 9 -1.</_>
        <_>
          4 0 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 3 14 -1.</_>
        <_>
          2 2 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 7 2 -1.</_>
        <_>
          0 4 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 6 8 -1.</_>
        <_>
          3 12 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 5 2 -1.</_>
        <_>
          13 16 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 4 4 -1.</_>
        <_>
          5 15 2 2 2.</_>
        <_>
          7 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 1 2 -1.</_>
        <_>
          6 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 10 12 -1.</_>
        <_>
          8 0 5 6 2.</_>
        <_>
          13 6 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 4 12 -1.</_>
        <_>
          12 1 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 4 7 -1.</_>
        <_>
          16 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 2 8 -1.</_>
        <_>
          18 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 4 2 7 -1.</_>
        <_>
          19 4 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 2 8 -1.</_>
        <_>
          9 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 4 8 -1.</_>
        <_>
          10 0 2 4 2.</_>
        <_>
          12 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 8 1 -1.</_>
        <_>
          5 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 8 12 -1.</_>
        <_>
          12 11 8 6 2.</_></rects>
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
          15 15 1 2 -1.</_>
        <_>
          15 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 14 1 -1.</_>
        <_>
          10 15 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 2 1 -1.</_>
        <_>
          8 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 8 1 -1.</_>
        <_>
          8 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 2 6 -1.</_>
        <_>
          13 14 1 6 2.</_></rects>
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
          8 10 2 4 -1.</_>
        <_>
          8 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 15 -1.</_>
        <_>
          1 0 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 5 -1.</_>
        <_>
          1 8 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 3 3 -1.</_>
        <_>
          17 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 4 4 -1.</_>
        <_>
          10 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 9 -1.</_>
        <_>
          8 0 6 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 12 13 -1.</_>
        <_>
          11 3 6 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 4 6 -1.</_>
        <_>
          16 14 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 3 3 -1.</_>
        <_>
          14 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 4 8 -1.</_>
        <_>
          3 8 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 7 4 -1.</_>
        <_>
          3 4 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 1 14 -1.</_>
        <_>
          0 11 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 5 3 -1.</_>
        <_>
          5 1 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 2 2 -1.</_>
        <_>
          8 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 1 8 -1.</_>
        <_>
          10 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 6 1 -1.</_>
        <_>
          15 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 3 13 -1.</_>
        <_>
          15 0 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 6 2 -1.</_>
        <_>
          11 18 3 1 2.</_>
        <_>
          14 19 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 9 -1.</_>
        <_>
          16 0 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 3 -1.</_>
        <_>
          16 4 2 3 3.</_></rects>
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
          17 2 2 18 -1.</_>
        <_>
          17 2 1 9 2.</_>
        <_>
          18 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 12 -1.</_>
        <_>
          9 9 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 2 -1.</_>
        <_>
          4 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 3 2 -1.</_>
        <_>
          9 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 2 -1.</_>
        <_>
          1 1 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 7 -1.</_>
        <_>
          14 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 6 -1.</_>
        <_>
          1 8 3 3 2.</_>
        <_>
          4 11 3 3 2.</_></rects>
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
          5 7 11 8 -1.</_>
        <_>
          5 9 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 11 16 -1.</_>
        <_>
          4 9 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 5 12 -1.</_>
        <_>
          10 10 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 7 6 -1.</_>
        <_>
          7 17 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 16 3 -1.</_>
        <_>
          3 18 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 6 4 -1.</_>
        <_>
          13 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 13 3 -1.</_>
        <_>
          2 3 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 2 2 -1.</_>
        <_>
          8 14 1 1 2.</_>
        <_>
          9 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 2 -1.</_>
        <_>
          0 0 10 1 2.</_>
        <_>
          10 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 11 -1.</_>
        <_>
          6 0 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 7 3 -1.</_>
        <_>
          8 1 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 6 1 -1.</_>
        <_>
          7 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          8 7 8 3 -1.</_>
        <_>
          10 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 2 7 -1.</_>
        <_>
          15 4 1 7 2.</_></rects>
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
          1 14 15 2 -1.</_>
        <_>
          6 14 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 4 4 -1.</_>
        <_>
          3 16 2 2 2.</_>
        <_>
          5 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 2 6 -1.</_>
        <_>
          1 11 1 3 2.</_>
        <_>
          2 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 20 -1.</_>
        <_>
          18 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 7 -1.</_>
        <_>
          18 13 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 6 8 -1.</_>
        <_>
          13 1 3 4 2.</_>
        <_>
          16 5 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 14 4 -1.</_>
        <_>
          2 4 7 2 2.</_>
        <_>
          9 6 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 4 -1.</_>
        <_>
          4 5 6 2 2.</_>
        <_>
          10 7 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 7 4 -1.</_>
        <_>
          4 2 7 2 2.</_></rects>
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
          16 1 4 6 -1.</_>
        <_>
          16 1 2 3 2.</_>
        <_>
          18 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 2 -1.</_>
        <_>
          10 0 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 11 -1.</_>
        <_>
          6 0 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 6 -1.</_>
        <_>
          10 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 18 -1.</_>
        <_>
          16 7 1 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 20 10 -1.</_>
        <_>
          0 9 10 5 2.</_>
        <_>
          10 14 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 2 8 -1.</_>
        <_>
          1 11 1 4 2.</_>
        <_>
          2 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 3 20 -1.</_>
        <_>
          2 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 4 -1.</_>
        <_>
          0 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 2 9 -1.</_>
        <_>
          10 12 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 4 2 -1.</_>
        <_>
          7 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 11 3 -1.</_>
        <_>
          9 12 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 12 -1.</_>
        <_>
          8 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 2 4 -1.</_>
        <_>
          16 1 1 2 2.</_>
        <_>
          17 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 3 14 -1.</_>
        <_>
          13 9 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 5 3 -1.</_>
        <_>
          13 4 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 10 1 -1.</_>
        <_>
          13 12 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 9 4 -1.</_>
        <_>
          6 8 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 8 6 -1.</_>
        <_>
          3 8 8 2 3.</_></rects>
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
          3 14 4 3 -1.</_>
        <_>
          4 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 2 1 -1.</_>
        <_>
          15 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 8 10 -1.</_>
        <_>
          14 4 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 4 7 -1.</_>
        <_>
          11 3 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 15 20 -1.</_>
        <_>
          5 0 5 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 10 -1.</_>
        <_>
          17 6 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 5 -1.</_>
        <_>
          7 0 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 8 2 -1.</_>
        <_>
          4 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 4 4 -1.</_>
        <_>
          8 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 4 -1.</_>
        <_>
          0 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 4 -1.</_>
        <_>
          0 2 3 2 2.</_></rects>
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
          13 19 2 1 -1.</_>
        <_>
          14 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 8 -1.</_>
        <_>
          14 0 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 1 -1.</_>
        <_>
          7 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 2 -1.</_>
        <_>
          6 11 1 1 2.</_>
        <_>
          7 12 1 1 2.</_></rects>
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
          1 1 6 4 -1.</_>
        <_>
          1 1 3 2 2.</_>
        <_>
          4 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 2 11 -1.</_>
        <_>
          18 5 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 13 -1.</_>
        <_>
          16 1 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 4 6 -1.</_>
        <_>
          13 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 19 2 1 -1.</_>
        <_>
          12 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 19 4 -1.</_>
        <_>
          1 14 19 2 2.</_></rects>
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
          10 10 3 4 -1.</_>
        <_>
          10 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 8 3 -1.</_>
        <_>
          12 5 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 14 10 -1.</_>
        <_>
          4 1 7 5 2.</_>
        <_>
          11 6 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 4 -1.</_>
        <_>
          1 3 1 2 2.</_>
        <_>
          2 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 6 10 -1.</_>
        <_>
          4 10 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 4 -1.</_>
        <_>
          15 0 2 2 2.</_>
        <_>
          17 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 4 8 -1.</_>
        <_>
          2 4 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 8 -1.</_>
        <_>
          2 3 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 4 16 -1.</_>
        <_>
          17 2 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 4 12 -1.</_>
        <_>
          14 9 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 2 10 -1.</_>
        <_>
          18 10 1 5 2.</_>
        <_>
          19 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 8 -1.</_>
        <_>
          5 11 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 6 -1.</_>
        <_>
          8 1 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 6 6 -1.</_>
        <_>
          5 5 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 8 6 -1.</_>
        <_>
          8 5 4 3 2.</_>
        <_>
          12 8 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 9 -1.</_>
        <_>
          12 8 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 14 19 -1.</_>
        <_>
          7 1 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 4 3 -1.</_>
        <_>
          6 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 11 4 -1.</_>
        <_>
          8 17 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 12 6 -1.</_>
        <_>
          8 16 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 12 2 -1.</_>
        <_>
          8 15 6 1 2.</_>
        <_>
          14 16 6 1 2.</_></rects>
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
          8 16 3 1 -1.</_>
        <_>
          9 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 13 12 -1.</_>
        <_>
          0 12 13 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 1 8 -1.</_>
        <_>
          5 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 4 2 -1.</_>
        <_>
          4 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 8 -1.</_>
        <_>
          6 12 2 4 2.</_>
        <_>
          8 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 15 1 -1.</_>
        <_>
          5 19 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 9 2 -1.</_>
        <_>
          7 18 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 2 3 -1.</_>
        <_>
          14 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 1 12 -1.</_>
        <_>
          10 9 1 6 2.</_></rects>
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
          0 1 10 4 -1.</_>
        <_>
          0 1 5 2 2.</_>
        <_>
          5 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 3 -1.</_>
        <_>
          1 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 4 -1.</_>
        <_>
          14 1 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 15 4 -1.</_>
        <_>
          2 2 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 8 2 -1.</_>
        <_>
          4 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 1 4 -1.</_>
        <_>
          1 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 4 6 -1.</_>
        <_>
          14 3 2 3 2.</_>
        <_>
          16 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 4 -1.</_>
        <_>
          9 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 6 6 -1.</_>
        <_>
          9 5 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 4 6 -1.</_>
        <_>
          2 12 2 3 2.</_>
        <_>
          4 15 2 3 2.</_></rects>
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
          6 0 3 6 -1.</_>
        <_>
          7 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 3 -1.</_>
        <_>
          2 1 18 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          15 3 5 2 -1.</_>
        <_>
          15 4 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 2 -1.</_>
        <_>
          1 1 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 2 6 -1.</_>
        <_>
          12 14 1 3 2.</_>
        <_>
          13 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 8 18 -1.</_>
        <_>
          6 11 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 6 1 -1.</_>
        <_>
          8 6 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 12 -1.</_>
        <_>
          0 11 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 4 8 -1.</_>
        <_>
          11 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 18 15 -1.</_>
        <_>
          8 9 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 2 2 -1.</_>
        <_>
          9 15 1 1 2.</_>
        <_>
          10 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 4 4 -1.</_>
        <_>
          11 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 4 8 -1.</_>
        <_>
          16 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 12 -1.</_>
        <_>
          0 5 10 6 2.</_>
        <_>
          10 11 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 4 6 -1.</_>
        <_>
          3 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 3 9 -1.</_>
        <_>
          3 6 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 2 7 -1.</_>
        <_>
          17 12 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 2 6 -1.</_>
        <_>
          14 14 1 3 2.</_>
        <_>
          15 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 4 3 -1.</_>
        <_>
          14 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 3 12 -1.</_>
        <_>
          16 7 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 5 2 -1.</_>
        <_>
          10 12 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 12 1 -1.</_>
        <_>
          10 19 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 2 12 -1.</_>
        <_>
          16 7 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 5 4 -1.</_>
        <_>
          12 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 5 2 -1.</_>
        <_>
          11 17 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 6 -1.</_>
        <_>
          16 0 1 3 2.</_>
        <_>
          17 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 4 2 -1.</_>
        <_>
          14 1 2 1 2.</_>
        <_>
          16 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 10 12 -1.</_>
        <_>
          13 2 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 20 -1.</_>
        <_>
          0 0 2 10 2.</_>
        <_>
          2 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 4 4 -1.</_>
        <_>
          10 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 4 4 -1.</_>
        <_>
          9 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 10 1 -1.</_>
        <_>
          5 3 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 4 2 -1.</_>
        <_>
          14 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 3 4 -1.</_>
        <_>
          9 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 1 6 -1.</_>
        <_>
          0 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 6 9 -1.</_>
        <_>
          10 14 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 8 -1.</_>
        <_>
          16 0 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 12 -1.</_>
        <_>
          8 4 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 3 3 -1.</_>
        <_>
          9 1 1 3 3.</_></rects>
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
          6 13 1 2 -1.</_>
        <_>
          6 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 3 8 -1.</_>
        <_>
          16 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 4 4 -1.</_>
        <_>
          12 16 2 2 2.</_>
        <_>
          14 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 15 1 -1.</_>
        <_>
          7 19 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 12 12 -1.</_>
        <_>
          8 8 6 6 2.</_>
        <_>
          14 14 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 1 4 -1.</_>
        <_>
          5 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 4 4 -1.</_>
        <_>
          2 14 2 2 2.</_>
        <_>
          4 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 18 6 2 -1.</_>
        <_>
          12 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 7 4 -1.</_>
        <_>
          0 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 6 -1.</_>
        <_>
          0 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 2 -1.</_>
        <_>
          0 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 10 2 -1.</_>
        <_>
          6 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 2 14 -1.</_>
        <_>
          14 11 2 7 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 0 4 5 -1.</_>
        <_>
          7 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 8 4 -1.</_>
        <_>
          14 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 18 -1.</_>
        <_>
          12 6 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 3 2 -1.</_>
        <_>
          11 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 15 3 -1.</_>
        <_>
          10 18 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 9 -1.</_>
        <_>
          7 11 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 5 3 -1.</_>
        <_>
          15 6 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 2 6 -1.</_>
        <_>
          0 12 1 3 2.</_>
        <_>
          1 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 13 2 -1.</_>
        <_>
          5 6 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 8 -1.</_>
        <_>
          8 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 12 3 -1.</_>
        <_>
          6 10 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 3 4 -1.</_>
        <_>
          1 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 3 5 -1.</_>
        <_>
          13 1 1 5 3.</_></rects>
      <tilted>0</tilted></_>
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
          13 15 1 2 -1.</_>
        <_>
          13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 10 2 -1.</_>
        <_>
          8 5 5 1 2.</_>
        <_>
          13 6 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 1 6 -1.</_>
        <_>
          3 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 4 7 -1.</_>
        <_>
          10 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 15 7 -1.</_>
        <_>
          10 1 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 6 -1.</_>
        <_>
          1 1 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 3 1 -1.</_>
        <_>
          10 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 6 3 -1.</_>
        <_>
          6 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 2 6 -1.</_>
        <_>
          5 14 1 3 2.</_>
        <_>
          6 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 4 3 -1.</_>
        <_>
          6 14 2 3 2.</_></rects>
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
          10 0 3 6 -1.</_>
        <_>
          10 2 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 5 4 -1.</_>
        <_>
          0 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 2 1 2 -1.</_>
        <_>
          0 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 3 4 -1.</_>
        <_>
          6 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 16 12 -1.</_>
        <_>
          4 12 16 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 8 4 -1.</_>
        <_>
          7 15 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 9 15 -1.</_>
        <_>
          10 10 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 4 3 -1.</_>
        <_>
          15 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 5 3 -1.</_>
        <_>
          9 18 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 7 2 -1.</_>
        <_>
          6 19 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 8 1 -1.</_>
        <_>
          11 9 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 18 8 -1.</_>
        <_>
          1 11 9 4 2.</_>
        <_>
          10 15 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 6 15 -1.</_>
        <_>
          13 2 2 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 2 1 -1.</_>
        <_>
          8 16 1 1 2.</_></rects>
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
          13 16 6 3 -1.</_>
        <_>
          15 16 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 19 2 1 -1.</_>
        <_>
          10 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 17 -1.</_>
        <_>
          10 2 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 8 12 -1.</_>
        <_>
          4 14 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 1 2 -1.</_>
        <_>
          11 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 4 4 -1.</_>
        <_>
          1 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 3 9 -1.</_>
        <_>
          5 10 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 4 7 -1.</_>
        <_>
          1 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 12 12 -1.</_>
        <_>
          1 5 6 6 2.</_>
        <_>
          7 11 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 6 2 -1.</_>
        <_>
          12 1 3 1 2.</_>
        <_>
          15 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 3 -1.</_>
        <_>
          14 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 16 4 -1.</_>
        <_>
          2 6 8 2 2.</_>
        <_>
          10 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 8 3 -1.</_>
        <_>
          9 8 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 1 18 -1.</_>
        <_>
          3 8 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 8 8 -1.</_>
        <_>
          7 1 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 6 -1.</_>
        <_>
          7 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 13 -1.</_>
        <_>
          1 7 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 4 -1.</_>
        <_>
          7 0 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 3 6 -1.</_>
        <_>
          4 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 7 -1.</_>
        <_>
          2 6 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 18 -1.</_>
        <_>
          2 2 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 14 -1.</_>
        <_>
          8 5 2 7 2.</_>
        <_>
          10 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 9 -1.</_>
        <_>
          1 5 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 6 5 -1.</_>
        <_>
          11 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 15 -1.</_>
        <_>
          14 5 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 1 8 -1.</_>
        <_>
          10 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 8 17 -1.</_>
        <_>
          14 3 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 2 8 -1.</_>
        <_>
          1 5 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 19 6 -1.</_>
        <_>
          1 5 19 3 2.</_></rects>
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
          7 11 1 6 -1.</_>
        <_>
          7 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 8 4 -1.</_>
        <_>
          6 14 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 20 -1.</_>
        <_>
          0 10 3 10 2.</_></rects>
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
          19 0 1 16 -1.</_>
        <_>
          19 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 12 -1.</_>
        <_>
          0 0 1 6 2.</_>
        <_>
          1 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 3 -1.</_>
        <_>
          16 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 20 -1.</_>
        <_>
          3 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 4 6 -1.</_>
        <_>
          4 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 4 4 -1.</_>
        <_>
          5 16 2 2 2.</_>
        <_>
          7 18 2 2 2.</_></rects>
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
          9 10 2 4 -1.</_>
        <_>
          9 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 18 12 -1.</_>
        <_>
          2 13 18 6 2.</_></rects>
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
          13 13 4 3 -1.</_>
        <_>
          13 14 4 1 3.</_></rects>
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
          14 0 3 4 -1.</_>
        <_>
          15 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 18 -1.</_>
        <_>
          3 0 1 9 2.</_>
        <_>
          4 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 2 -1.</_>
        <_>
          14 1 3 1 2.</_>
        <_>
          17 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 18 6 -1.</_>
        <_>
          2 3 18 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 16 2 -1.</_>
        <_>
          2 6 8 1 2.</_>
        <_>
          10 7 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 4 -1.</_>
        <_>
          0 7 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 2 1 -1.</_>
        <_>
          9 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 17 6 -1.</_>
        <_>
          1 16 17 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 1 6 -1.</_>
        <_>
          5 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 2 4 -1.</_>
        <_>
          15 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 15 2 -1.</_>
        <_>
          10 18 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 2 8 -1.</_>
        <_>
          10 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 3 2 -1.</_>
        <_>
          10 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 6 3 -1.</_>
        <_>
          9 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 16 10 -1.</_>
        <_>
          0 9 8 5 2.</_>
        <_>
          8 14 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 13 4 -1.</_>
        <_>
          6 17 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 11 4 -1.</_>
        <_>
          9 17 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 3 8 -1.</_>
        <_>
          13 1 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 16 18 -1.</_>
        <_>
          3 1 8 9 2.</_>
        <_>
          11 10 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 6 6 -1.</_>
        <_>
          11 4 3 3 2.</_>
        <_>
          14 7 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 10 -1.</_>
        <_>
          14 0 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 2 4 -1.</_>
        <_>
          0 5 1 2 2.</_>
        <_>
          1 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 19 4 1 -1.</_>
        <_>
          15 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 18 2 -1.</_>
        <_>
          1 18 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 3 8 -1.</_>
        <_>
          11 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 12 -1.</_>
        <_>
          0 8 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 2 4 -1.</_>
        <_>
          10 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 12 -1.</_>
        <_>
          3 6 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 1 14 -1.</_>
        <_>
          10 13 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 4 -1.</_>
        <_>
          0 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 18 1 -1.</_>
        <_>
          6 19 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 4 19 -1.</_>
        <_>
          15 1 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 12 14 -1.</_>
        <_>
          12 4 4 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 3 12 -1.</_>
        <_>
          18 2 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 1 8 -1.</_>
        <_>
          10 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 2 -1.</_>
        <_>
          16 13 2 1 2.</_>
        <_>
          18 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 2 8 -1.</_>
        <_>
          12 8 1 4 2.</_>
        <_>
          13 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 8 4 -1.</_>
        <_>
          8 5 4 2 2.</_>
        <_>
          12 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 4 6 -1.</_>
        <_>
          9 4 2 3 2.</_>
        <_>
          11 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 2 -1.</_>
        <_>
          12 10 4 1 2.</_>
        <_>
          16 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 9 3 -1.</_>
        <_>
          9 18 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 2 2 -1.</_>
        <_>
          13 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 8 -1.</_>
        <_>
          9 0 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 6 1 4 -1.</_>
        <_>
          19 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 4 2 -1.</_>
        <_>
          12 1 2 1 2.</_>
        <_>
          14 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 4 9 -1.</_>
        <_>
          14 9 4 3 3.</_></rects>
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
          8 4 6 7 -1.</_>
        <_>
          11 4 3 7 2.</_></rects>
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
          12 12 6 8 -1.</_>
        <_>
          14 12 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 9 3 -1.</_>
        <_>
          6 15 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 2 -1.</_>
        <_>
          0 2 10 1 2.</_>
        <_>
          10 3 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 4 -1.</_>
        <_>
          8 0 6 2 2.</_>
        <_>
          14 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 4 -1.</_>
        <_>
          1 1 2 2 2.</_>
        <_>
          3 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 4 -1.</_>
        <_>
          5 0 2 2 2.</_>
        <_>
          7 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 4 9 -1.</_>
        <_>
          12 1 2 9 2.</_></rects>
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
          7 11 7 6 -1.</_>
        <_>
          7 14 7 3 2.</_></rects>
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
          0 17 2 3 -1.</_>
        <_>
          1 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 4 1 -1.</_>
        <_>
          8 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 5 6 -1.</_>
        <_>
          0 9 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 5 2 -1.</_>
        <_>
          8 5 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 8 3 -1.</_>
        <_>
          4 6 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 2 -1.</_>
        <_>
          6 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 16 9 -1.</_>
        <_>
          3 7 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 3 -1.</_>
        <_>
          15 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 12 1 -1.</_>
        <_>
          4 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 9 1 -1.</_>
        <_>
          5 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 8 -1.</_>
        <_>
          11 1 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 16 2 -1.</_>
        <_>
          1 19 16 1 2.</_></rects>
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
          2 2 6 2 -1.</_>
        <_>
          2 2 3 1 2.</_>
        <_>
          5 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 2 2 -1.</_>
        <_>
          12 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 4 -1.</_>
        <_>
          5 1 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 2 2 -1.</_>
        <_>
          14 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 10 2 -1.</_>
        <_>
          2 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 2 2 -1.</_>
        <_>
          8 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 1 20 4 -1.</_>
        <_>
          0 1 10 2 2.</_>
        <_>
          10 3 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 2 1 -1.</_>
        <_>
          8 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 1 6 -1.</_>
        <_>
          8 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 3 6 -1.</_>
        <_>
          11 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 4 2 -1.</_>
        <_>
          14 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 20 1 -1.</_>
        <_>
          10 16 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 5 -1.</_>
        <_>
          16 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 4 3 -1.</_>
        <_>
          17 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          5 4 10 4 -1.</_>
        <_>
          5 4 5 2 2.</_>
        <_>
          10 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 6 6 -1.</_>
        <_>
          6 3 3 3 2.</_>
        <_>
          9 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 4 4 -1.</_>
        <_>
          14 16 2 2 2.</_>
        <_>
          16 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 16 1 4 -1.</_>
        <_>
          16 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 11 1 3 -1.</_>
        <_>
          19 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 4 -1.</_>
        <_>
          5 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 12 16 -1.</_>
        <_>
          3 6 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 4 2 -1.</_>
        <_>
          16 12 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 2 4 -1.</_>
        <_>
          11 13 2 2 2.</_></rects>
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
          2 9 8 11 -1.</_>
        <_>
          4 9 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 1 12 -1.</_>
        <_>
          11 13 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 15 -1.</_>
        <_>
          6 5 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 10 6 -1.</_>
        <_>
          6 17 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 6 -1.</_>
        <_>
          9 0 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 8 2 -1.</_>
        <_>
          11 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 7 4 -1.</_>
        <_>
          0 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 9 6 -1.</_>
        <_>
          5 6 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 5 -1.</_>
        <_>
          18 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 3 1 -1.</_>
        <_>
          7 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 6 9 -1.</_>
        <_>
          14 4 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 4 -1.</_>
        <_>
          12 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 15 -1.</_>
        <_>
          0 10 6 5 3.</_></rects>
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
          9 15 5 2 -1.</_>
        <_>
          9 16 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 2 10 -1.</_>
        <_>
          12 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 6 2 -1.</_>
        <_>
          6 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 2 12 -1.</_>
        <_>
          11 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 8 6 -1.</_>
        <_>
          7 10 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 10 6 -1.</_>
        <_>
          1 9 5 3 2.</_>
        <_>
          6 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 6 1 -1.</_>
        <_>
          4 19 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 6 4 -1.</_>
        <_>
          7 12 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 18 15 -1.</_>
        <_>
          8 10 6 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 2 4 -1.</_>
        <_>
          9 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 10 10 -1.</_>
        <_>
          10 12 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 16 -1.</_>
        <_>
          7 4 5 8 2.</_>
        <_>
          12 12 5 8 2.</_></rects>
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
          3 19 6 1 -1.</_>
        <_>
          5 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 5 -1.</_>
        <_>
          6 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 4 8 -1.</_>
        <_>
          3 12 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 4 -1.</_>
        <_>
          3 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 17 3 -1.</_>
        <_>
          2 12 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 2 6 -1.</_>
        <_>
          5 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 16 -1.</_>
        <_>
          3 1 2 8 2.</_>
        <_>
          5 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 15 -1.</_>
        <_>
          0 7 18 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 15 18 -1.</_>
        <_>
          8 7 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 8 1 -1.</_>
        <_>
          15 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 4 -1.</_>
        <_>
          0 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 8 6 -1.</_>
        <_>
          10 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 5 4 -1.</_>
        <_>
          15 1 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 7 6 -1.</_>
        <_>
          9 17 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 16 8 -1.</_>
        <_>
          1 13 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 8 8 -1.</_>
        <_>
          0 13 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 9 6 -1.</_>
        <_>
          11 16 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 15 2 -1.</_>
        <_>
          1 2 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 4 4 -1.</_>
        <_>
          9 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 11 8 3 -1.</_>
        <_>
          8 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 9 4 -1.</_>
        <_>
          0 6 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 3 12 -1.</_>
        <_>
          15 8 1 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 5 4 -1.</_>
        <_>
          15 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 8 -1.</_>
        <_>
          18 11 1 4 2.</_>
        <_>
          19 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 4 8 -1.</_>
        <_>
          16 12 2 4 2.</_>
        <_>
          18 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 5 6 -1.</_>
        <_>
          10 16 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 2 2 -1.</_>
        <_>
          7 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 2 -1.</_>
        <_>
          12 1 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 9 1 -1.</_>
        <_>
          10 15 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 2 12 -1.</_>
        <_>
          19 6 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 8 12 -1.</_>
        <_>
          10 0 4 6 2.</_>
        <_>
          14 6 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 3 18 -1.</_>
        <_>
          10 11 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 14 1 -1.</_>
        <_>
          7 19 7 1 2.</_></rects>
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
          16 7 2 8 -1.</_>
        <_>
          17 7 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 3 2 -1.</_>
        <_>
          10 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 3 -1.</_>
        <_>
          13 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 12 6 -1.</_>
        <_>
          11 6 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 5 2 -1.</_>
        <_>
          8 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 12 4 -1.</_>
        <_>
          4 3 6 2 2.</_>
        <_>
          10 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 2 4 -1.</_>
        <_>
          18 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 2 -1.</_>
        <_>
          5 1 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 4 -1.</_>
        <_>
          13 1 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 2 1 -1.</_>
        <_>
          11 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 3 -1.</_>
        <_>
          12 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 2 -1.</_>
        <_>
          3 2 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 2 -1.</_>
        <_>
          2 0 9 1 2.</_>
        <_>
          11 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 4 6 -1.</_>
        <_>
          8 1 2 3 2.</_>
        <_>
          10 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 19 4 1 -1.</_>
        <_>
          11 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 3 5 -1.</_>
        <_>
          1 6 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 10 4 -1.</_>
        <_>
          4 9 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 9 9 -1.</_>
        <_>
          8 14 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 7 4 -1.</_>
        <_>
          13 18 7 2 2.</_></rects>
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
          6 2 12 14 -1.</_>
        <_>
          6 2 6 7 2.</_>
        <_>
          12 9 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 7 -1.</_>
        <_>
          15 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 16 2 4 -1.</_>
        <_>
          15 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 8 4 -1.</_>
        <_>
          6 17 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 2 2 -1.</_>
        <_>
          6 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 16 7 -1.</_>
        <_>
          7 1 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 1 4 -1.</_>
        <_>
          6 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 5 -1.</_>
        <_>
          11 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 3 -1.</_>
        <_>
          18 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 19 -1.</_>
        <_>
          4 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 2 4 -1.</_>
        <_>
          10 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 10 8 -1.</_>
        <_>
          9 11 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 6 4 -1.</_>
        <_>
          6 2 3 2 2.</_>
        <_>
          9 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 2 2 -1.</_>
        <_>
          10 14 1 1 2.</_>
        <_>
          11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 5 6 -1.</_>
        <_>
          0 11 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 12 6 -1.</_>
        <_>
          11 16 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 4 3 -1.</_>
        <_>
          6 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 12 1 -1.</_>
        <_>
          8 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 2 4 -1.</_>
        <_>
          14 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 10 5 -1.</_>
        <_>
          14 5 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 5 4 -1.</_>
        <_>
          6 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 12 4 -1.</_>
        <_>
          4 9 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 20 -1.</_>
        <_>
          14 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 18 -1.</_>
        <_>
          0 10 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 9 10 -1.</_>
        <_>
          11 15 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 1 9 -1.</_>
        <_>
          16 9 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 5 2 -1.</_>
        <_>
          9 18 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 3 12 -1.</_>
        <_>
          15 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 19 6 1 -1.</_>
        <_>
          9 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 2 -1.</_>
        <_>
          2 1 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 4 -1.</_>
        <_>
          3 1 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 3 -1.</_>
        <_>
          4 1 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 4 -1.</_>
        <_>
          13 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 6 -1.</_>
        <_>
          12 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 2 -1.</_>
        <_>
          12 12 1 1 2.</_>
        <_>
          13 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 3 3 -1.</_>
        <_>
          16 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 8 10 -1.</_>
        <_>
          7 15 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 4 8 -1.</_>
        <_>
          14 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 6 2 -1.</_>
        <_>
          5 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 1 -1.</_>
        <_>
          10 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 2 -1.</_>
        <_>
          1 4 3 1 2.</_>
        <_>
          4 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 3 6 -1.</_>
        <_>
          10 15 3 3 2.</_></rects>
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
          4 8 10 12 -1.</_>
        <_>
          4 11 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 8 4 -1.</_>
        <_>
          6 7 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 20 10 -1.</_>
        <_>
          5 8 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 6 1 -1.</_>
        <_>
          7 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 20 1 -1.</_>
        <_>
          10 15 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 8 6 -1.</_>
        <_>
          1 7 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 3 -1.</_>
        <_>
          6 9 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 9 -1.</_>
        <_>
          0 3 4 3 3.</_></rects>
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
          16 1 2 6 -1.</_>
        <_>
          16 1 1 3 2.</_>
        <_>
          17 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 10 -1.</_>
        <_>
          0 1 1 5 2.</_>
        <_>
          1 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 3 18 -1.</_>
        <_>
          1 1 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 3 5 -1.</_>
        <_>
          2 7 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 6 2 -1.</_>
        <_>
          10 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 12 2 -1.</_>
        <_>
          8 13 6 1 2.</_>
        <_>
          14 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 8 -1.</_>
        <_>
          18 0 1 4 2.</_>
        <_>
          19 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 1 1 4 -1.</_>
        <_>
          19 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 12 2 -1.</_>
        <_>
          12 18 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 2 14 -1.</_>
        <_>
          12 4 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 2 -1.</_>
        <_>
          0 2 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 8 18 -1.</_>
        <_>
          7 1 4 9 2.</_>
        <_>
          11 10 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 3 8 -1.</_>
        <_>
          16 12 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 8 1 -1.</_>
        <_>
          14 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 9 1 -1.</_>
        <_>
          11 19 3 1 3.</_></rects>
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
          16 2 2 18 -1.</_>
        <_>
          17 2 1 18 2.</_></rects>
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
          6 8 12 6 -1.</_>
        <_>
          6 10 12 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          14 16 1 2 -1.</_>
        <_>
          14 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 10 -1.</_>
        <_>
          0 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 15 4 2 -1.</_>
        <_>
          15 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 5 1 14 -1.</_>
        <_>
          19 12 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 6 6 -1.</_>
        <_>
          14 15 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 4 12 -1.</_>
        <_>
          6 6 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 2 -1.</_>
        <_>
          17 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 4 1 -1.</_>
        <_>
          9 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 2 10 -1.</_>
        <_>
          10 15 2 5 2.</_></rects>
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
          18 12 2 8 -1.</_>
        <_>
          18 12 1 4 2.</_>
        <_>
          19 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 5 -1.</_>
        <_>
          16 11 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 18 2 -1.</_>
        <_>
          11 12 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 3 3 -1.</_>
        <_>
          1 12 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 10 6 -1.</_>
        <_>
          10 13 5 3 2.</_>
        <_>
          15 16 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 2 3 18 -1.</_>
        <_>
          18 2 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 14 3 6 -1.</_>
        <_>
          18 14 1 6 3.</_></rects>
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
          15 13 1 2 -1.</_>
        <_>
          15 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 15 8 -1.</_>
        <_>
          5 14 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 2 2 -1.</_>
        <_>
          13 16 2 1 2.</_></rects>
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
          10 14 7 4 -1.</_>
        <_>
          10 16 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 12 -1.</_>
        <_>
          2 3 2 12 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 6 4 4 -1.</_>
        <_>
          7 6 2 2 2.</_>
        <_>
          9 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 17 12 -1.</_>
        <_>
          0 4 17 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 2 6 -1.</_>
        <_>
          4 4 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 2 4 -1.</_>
        <_>
          1 2 1 2 2.</_>
        <_>
          2 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 7 3 -1.</_>
        <_>
          10 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 6 2 -1.</_>
        <_>
          10 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 9 15 -1.</_>
        <_>
          14 6 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 17 -1.</_>
        <_>
          1 0 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 12 -1.</_>
        <_>
          16 2 2 6 2.</_>
        <_>
          18 8 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 8 3 -1.</_>
        <_>
          12 8 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 6 3 -1.</_>
        <_>
          12 6 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 4 2 -1.</_>
        <_>
          13 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 4 12 -1.</_>
        <_>
          10 10 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 2 -1.</_>
        <_>
          7 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 5 14 -1.</_>
        <_>
          8 13 5 7 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
