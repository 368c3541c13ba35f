<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>10</width>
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
  <stageNum>17</stageNum>
  <stages>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.5612712949514389e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 5.6349851191043854e-02</internalNodes>
          <leafValues>
            -4.7796022891998291e-01 6.5599048137664795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 5.0112321972846985e-02</internalNodes>
          <leafValues>
            -3.4760466217994690e-01 5.6333917379379272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.8519472796469927e-03</internalNodes>
          <leafValues>
            -7.2463876008987427e-01 1.9557170569896698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.4875923516228795e-03</internalNodes>
          <leafValues>
            -6.5020179748535156e-01 2.3700121045112610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 4.6402905136346817e-03</internalNodes>
          <leafValues>
            9.9059753119945526e-02 -7.8345751762390137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.3173301704227924e-03</internalNodes>
          <leafValues>
            -5.4463845491409302e-01 1.7356260120868683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -8.6361534893512726e-02</internalNodes>
          <leafValues>
            4.8010843992233276e-01 -2.2051605582237244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -4.9891784787178040e-02</internalNodes>
          <leafValues>
            5.3178173303604126e-01 -1.7366157472133636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.1696817819029093e-03</internalNodes>
          <leafValues>
            -5.1473861932754517e-01 1.8163090944290161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 2.9014409519731998e-03</internalNodes>
          <leafValues>
            1.0450614243745804e-01 -7.2406196594238281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 2.6347196102142334e-01</internalNodes>
          <leafValues>
            -1.9457416236400604e-01 4.0870302915573120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -1.2706038542091846e-02</internalNodes>
          <leafValues>
            2.7628365159034729e-01 -2.6738792657852173e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.3902287557721138e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 -5.8820694684982300e-02</internalNodes>
          <leafValues>
            6.2623953819274902e-01 -4.8608642816543579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -5.0992257893085480e-02</internalNodes>
          <leafValues>
            5.4498982429504395e-01 -3.7854224443435669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 4.9036458134651184e-02</internalNodes>
          <leafValues>
            -1.7070360481739044e-01 5.5970245599746704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.5723850578069687e-02</internalNodes>
          <leafValues>
            2.8454068303108215e-01 -3.2222422957420349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 3.4059308469295502e-02</internalNodes>
          <leafValues>
            -1.8451052904129028e-01 4.8307016491889954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1.9007354974746704e-02</internalNodes>
          <leafValues>
            -2.5059914588928223e-01 3.3405008912086487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -9.7763177473098040e-04</internalNodes>
          <leafValues>
            -5.3426742553710938e-01 1.7633152008056641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 2.4417380336672068e-03</internalNodes>
          <leafValues>
            9.3631081283092499e-02 -7.4573779106140137e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -1.4884511474519968e-03</internalNodes>
          <leafValues>
            -5.4538887739181519e-01 1.2821941077709198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -1.1446326039731503e-02</internalNodes>
          <leafValues>
            4.1590115427970886e-01 -1.8479709327220917e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 2.5558805465698242e-01</internalNodes>
          <leafValues>
            -1.4024646580219269e-01 5.2674728631973267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 1.4422072097659111e-02</internalNodes>
          <leafValues>
            -1.6191127896308899e-01 4.3071332573890686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.2370161712169647e-03</internalNodes>
          <leafValues>
            1.5640865266323090e-01 -5.7774853706359863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 1.3361908495426178e-02</internalNodes>
          <leafValues>
            -2.0588147640228271e-01 3.7465924024581909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 9.2321615666151047e-03</internalNodes>
          <leafValues>
            -1.2292174249887466e-01 4.6310222148895264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 7.9891276359558105e-01</internalNodes>
          <leafValues>
            7.3523178696632385e-02 -9.1276597976684570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 4.6582380309700966e-03</internalNodes>
          <leafValues>
            9.0202979743480682e-02 -6.1308270692825317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -2.0198743790388107e-02</internalNodes>
          <leafValues>
            -6.5620028972625732e-01 8.7604545056819916e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.4570326507091522e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 28 -7.4356265366077423e-02</internalNodes>
          <leafValues>
            5.6910568475723267e-01 -3.9548021554946899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.1031462810933590e-02</internalNodes>
          <leafValues>
            4.1520133614540100e-01 -4.8186442255973816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 1.2030292302370071e-02</internalNodes>
          <leafValues>
            -2.9277539253234863e-01 3.2058069109916687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.4169004559516907e-01</internalNodes>
          <leafValues>
            -1.4311495423316956e-01 5.2985101938247681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.0716184042394161e-02</internalNodes>
          <leafValues>
            3.9836260676383972e-01 -2.2034834325313568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 1.6336541622877121e-02</internalNodes>
          <leafValues>
            -2.0004762709140778e-01 4.5496106147766113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -2.4613803252577782e-03</internalNodes>
          <leafValues>
            -4.9961978197097778e-01 2.0504920184612274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -2.0228628069162369e-02</internalNodes>
          <leafValues>
            3.4612563252449036e-01 -2.2249825298786163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.8600821048021317e-02</internalNodes>
          <leafValues>
            5.4570764303207397e-01 -1.4224775135517120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -3.4337271004915237e-02</internalNodes>
          <leafValues>
            -5.6929230690002441e-01 1.5026773512363434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.3295309394598007e-02</internalNodes>
          <leafValues>
            -1.9553816318511963e-01 3.8959622383117676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -6.3262924551963806e-02</internalNodes>
          <leafValues>
            4.0918532013893127e-01 -1.3192272186279297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -3.5503488034009933e-03</internalNodes>
          <leafValues>
            2.6174172759056091e-01 -1.9731360673904419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -2.2006459534168243e-02</internalNodes>
          <leafValues>
            3.9864894747734070e-01 -1.3287454843521118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 2.2128038108348846e-02</internalNodes>
          <leafValues>
            8.2106322050094604e-02 -7.2474801540374756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 8.5487691685557365e-03</internalNodes>
          <leafValues>
            5.2376940846443176e-02 -7.1367257833480835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 6.7376540973782539e-03</internalNodes>
          <leafValues>
            -1.7198701202869415e-01 2.4876438081264496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -9.4744879752397537e-03</internalNodes>
          <leafValues>
            -4.3189007043838501e-01 9.3197450041770935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.3081710785627365e-02</internalNodes>
          <leafValues>
            3.2043695449829102e-01 -1.2284025549888611e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.4153868947178125e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 46 6.8090255372226238e-03</internalNodes>
          <leafValues>
            -4.8480001091957092e-01 3.4628570079803467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 0 6.0136131942272186e-02</internalNodes>
          <leafValues>
            -3.6751204729080200e-01 3.6344343423843384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 2.7944225072860718e-01</internalNodes>
          <leafValues>
            9.8555624485015869e-02 -7.5784999132156372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.1400703340768814e-02</internalNodes>
          <leafValues>
            4.4333952665328979e-01 -1.5191558003425598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 5.8157043531537056e-03</internalNodes>
          <leafValues>
            -2.3572376370429993e-01 3.5317263007164001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -2.8278341516852379e-02</internalNodes>
          <leafValues>
            4.5751348137855530e-01 -9.1947823762893677e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 1.9331660121679306e-02</internalNodes>
          <leafValues>
            -1.6476781666278839e-01 4.3902346491813660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -1.3837939128279686e-02</internalNodes>
          <leafValues>
            3.6976069211959839e-01 -1.5846721827983856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 2.4203862994909286e-03</internalNodes>
          <leafValues>
            -2.0116788148880005e-01 3.2193911075592041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 1.4481053221970797e-03</internalNodes>
          <leafValues>
            -9.1926865279674530e-02 4.6468454599380493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -4.7651706263422966e-03</internalNodes>
          <leafValues>
            2.6544970273971558e-01 -1.6462208330631256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.3567621819674969e-02</internalNodes>
          <leafValues>
            -5.3746706247329712e-01 8.3944298326969147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 1.0171158239245415e-02</internalNodes>
          <leafValues>
            -1.3256579637527466e-01 3.8477581739425659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 7.7740617096424103e-02</internalNodes>
          <leafValues>
            -7.4580259621143341e-02 4.8868152499198914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -2.5743041187524796e-03</internalNodes>
          <leafValues>
            1.8323522806167603e-01 -2.2035039961338043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -4.9674608744680882e-03</internalNodes>
          <leafValues>
            2.8823262453079224e-01 -1.3479493558406830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1.4428517315536737e-03</internalNodes>
          <leafValues>
            -1.1207658052444458e-01 3.1837499141693115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -4.2448669672012329e-02</internalNodes>
          <leafValues>
            3.0254390835762024e-01 -1.1486040800809860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.3256514444947243e-02</internalNodes>
          <leafValues>
            8.1909291446208954e-02 -4.5827117562294006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 4.2501064017415047e-03</internalNodes>
          <leafValues>
            -1.4367718994617462e-01 2.8968629240989685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 1.1048908345401287e-03</internalNodes>
          <leafValues>
            -1.4301246404647827e-01 2.7284878492355347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -1.3345050811767578e-01</internalNodes>
          <leafValues>
            -4.0508404374122620e-01 9.8291061818599701e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -1.7157789319753647e-02</internalNodes>
          <leafValues>
            -4.5740163326263428e-01 7.7431261539459229e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -1.4724296052008867e-03</internalNodes>
          <leafValues>
            3.3771452307701111e-01 -1.0242608934640884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.7021060921251774e-03</internalNodes>
          <leafValues>
            2.4044309556484222e-01 -1.4997759461402893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 1.4993543736636639e-02</internalNodes>
          <leafValues>
            -1.1915338784456253e-01 2.7365824580192566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 1.4196805655956268e-01</internalNodes>
          <leafValues>
            -3.0822524800896645e-02 7.7832448482513428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -1.5445877797901630e-03</internalNodes>
          <leafValues>
            1.6711354255676270e-01 -1.7802727222442627e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-1.1791493222117424e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 28 -9.0778797864913940e-02</internalNodes>
          <leafValues>
            4.1706538200378418e-01 -2.9954180121421814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -2.4617917835712433e-02</internalNodes>
          <leafValues>
            4.0496477484703064e-01 -3.3260640501976013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -1.3142540119588375e-03</internalNodes>
          <leafValues>
            -5.7762652635574341e-01 2.0508997142314911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -8.5957217961549759e-03</internalNodes>
          <leafValues>
            -6.1430537700653076e-01 1.9203792512416840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 7.7159246429800987e-03</internalNodes>
          <leafValues>
            8.7031394243240356e-02 -7.5558263063430786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -1.1360310018062592e-03</internalNodes>
          <leafValues>
            -6.4363449811935425e-01 1.1824352294206619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -9.1244373470544815e-03</internalNodes>
          <leafValues>
            4.4325932860374451e-01 -1.9256596267223358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.3165569398552179e-03</internalNodes>
          <leafValues>
            1.4549119770526886e-01 -5.2979320287704468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 1.0101913940161467e-03</internalNodes>
          <leafValues>
            1.8078923225402832e-01 -4.1112735867500305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 2.5762090459465981e-02</internalNodes>
          <leafValues>
            -2.9462364315986633e-01 2.2297033667564392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 6.7110151052474976e-02</internalNodes>
          <leafValues>
            -1.8277123570442200e-01 3.8178989291191101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -1.2980522587895393e-03</internalNodes>
          <leafValues>
            -5.3469479084014893e-01 1.3522392511367798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 9.0292701497673988e-04</internalNodes>
          <leafValues>
            1.6434074938297272e-01 -5.3024083375930786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -1.1247627437114716e-01</internalNodes>
          <leafValues>
            5.0952386856079102e-01 -1.6231368482112885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 1.2556615285575390e-02</internalNodes>
          <leafValues>
            -8.7721504271030426e-02 5.0308161973953247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 1.3410104438662529e-02</internalNodes>
          <leafValues>
            8.6120411753654480e-02 -5.9373354911804199e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.2801397964358330e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 84 6.8313300609588623e-02</internalNodes>
          <leafValues>
            -2.8522762656211853e-01 3.3237099647521973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 4.2738452553749084e-02</internalNodes>
          <leafValues>
            1.0104145109653473e-01 -6.7517608404159546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -5.7432346511632204e-04</internalNodes>
          <leafValues>
            -4.1012245416641235e-01 1.6565558314323425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 5.9344153851270676e-04</internalNodes>
          <leafValues>
            2.0257243514060974e-01 -4.2371699213981628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.1300601065158844e-02</internalNodes>
          <leafValues>
            3.0197706818580627e-01 -2.1284727752208710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.6359714791178703e-03</internalNodes>
          <leafValues>
            -5.6416612863540649e-01 9.7669430077075958e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 2.1746728569269180e-02</internalNodes>
          <leafValues>
            -2.7579507231712341e-01 2.3044452071189880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.3077926123514771e-03</internalNodes>
          <leafValues>
            -4.6153441071510315e-01 1.0032369941473007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -5.3447298705577850e-02</internalNodes>
          <leafValues>
            3.4970492124557495e-01 -1.4599715173244476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -2.3633135482668877e-02</internalNodes>
          <leafValues>
            3.5580441355705261e-01 -1.7940282821655273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.3953830348327756e-03</internalNodes>
          <leafValues>
            -5.0629854202270508e-01 1.3682213425636292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -4.1092101484537125e-02</internalNodes>
          <leafValues>
            2.4309526383876801e-01 -2.4316994845867157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -7.4308039620518684e-04</internalNodes>
          <leafValues>
            -3.2434177398681641e-01 1.3893906772136688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -8.5638102609664202e-04</internalNodes>
          <leafValues>
            -3.2023492455482483e-01 1.4872987568378448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -2.5705441832542419e-02</internalNodes>
          <leafValues>
            3.5285812616348267e-01 -1.2398164719343185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 2.8103049844503403e-02</internalNodes>
          <leafValues>
            -1.1588463932275772e-01 4.0874934196472168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 2.4752342142164707e-03</internalNodes>
          <leafValues>
            1.0717790573835373e-01 -4.4348463416099548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -3.0270521529018879e-03</internalNodes>
          <leafValues>
            -5.6345808506011963e-01 5.4175939410924911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -2.5845913216471672e-02</internalNodes>
          <leafValues>
            2.5894635915756226e-01 -1.4983147382736206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -2.6667371392250061e-02</internalNodes>
          <leafValues>
            4.5578452944755554e-01 -6.9212600588798523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -5.1844835979864001e-04</internalNodes>
          <leafValues>
            -2.9162448644638062e-01 1.3825352489948273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 2.2493031620979309e-01</internalNodes>
          <leafValues>
            -1.4903670549392700e-01 2.6012998819351196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -2.7164440602064133e-02</internalNodes>
          <leafValues>
            4.4428613781929016e-01 -8.8603518903255463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -3.7476581335067749e-01</internalNodes>
          <leafValues>
            -5.8680146932601929e-01 5.6093543767929077e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 2.3263591527938843e-01</internalNodes>
          <leafValues>
            9.0120047330856323e-02 -3.8141724467277527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 9.6994638442993164e-04</internalNodes>
          <leafValues>
            1.0172940045595169e-01 -3.3894515037536621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -5.0484057283028960e-04</internalNodes>
          <leafValues>
            -2.9050421714782715e-01 1.3967359066009521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -3.3385019749403000e-02</internalNodes>
          <leafValues>
            4.0145376324653625e-01 -8.0889753997325897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 7.4656829237937927e-02</internalNodes>
          <leafValues>
            -3.9704825729131699e-02 6.8797534704208374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -2.1749332547187805e-02</internalNodes>
          <leafValues>
            4.3532615900039673e-01 -6.9315247237682343e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 1.2471582740545273e-02</internalNodes>
          <leafValues>
            -1.2248056381940842e-01 2.7624291181564331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -9.5525605138391256e-04</internalNodes>
          <leafValues>
            -3.0257073044776917e-01 1.0537164658308029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -5.0707247108221054e-02</internalNodes>
          <leafValues>
            4.3679687380790710e-01 -7.1717813611030579e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 4.5896967640146613e-04</internalNodes>
          <leafValues>
            1.1898289620876312e-01 -2.5640204548835754e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>51</maxWeakCount>
      <stageThreshold>-1.4052642770111561e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 28 -5.9780981391668320e-02</internalNodes>
          <leafValues>
            3.0130192637443542e-01 -3.5039654374122620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -3.7547564134001732e-03</internalNodes>
          <leafValues>
            1.9422179460525513e-01 -3.1507438421249390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -1.4459264278411865e-01</internalNodes>
          <leafValues>
            -5.5816137790679932e-01 7.6562732458114624e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -1.0137258097529411e-02</internalNodes>
          <leafValues>
            3.7345576286315918e-01 -1.1986654251813889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 1.3050461187958717e-02</internalNodes>
          <leafValues>
            -2.2340252995491028e-01 3.7745893001556396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 4.3283877894282341e-03</internalNodes>
          <leafValues>
            1.4454010128974915e-01 -4.0214595198631287e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -1.7196163535118103e-02</internalNodes>
          <leafValues>
            2.4901242554187775e-01 -2.0787751674652100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -4.8249452374875546e-03</internalNodes>
          <leafValues>
            2.7495658397674561e-01 -1.3543806970119476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -8.9521696791052818e-03</internalNodes>
          <leafValues>
            4.0699341893196106e-01 -8.4098480641841888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 8.4796994924545288e-03</internalNodes>
          <leafValues>
            -1.3421778380870819e-01 3.7162131071090698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -1.7749540507793427e-02</internalNodes>
          <leafValues>
            3.5512259602546692e-01 -1.3245782256126404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.0702861472964287e-03</internalNodes>
          <leafValues>
            -4.4516938924789429e-01 1.0028539597988129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 6.6637560725212097e-02</internalNodes>
          <leafValues>
            -5.2841786295175552e-02 6.6389632225036621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 5.0317235291004181e-03</internalNodes>
          <leafValues>
            -1.5804468095302582e-01 1.9259379804134369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.2216542381793261e-03</internalNodes>
          <leafValues>
            6.6745616495609283e-02 -4.0319371223449707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 2.1130906417965889e-02</internalNodes>
          <leafValues>
            -2.0791509747505188e-01 1.6171407699584961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -8.6837597191333771e-03</internalNodes>
          <leafValues>
            2.8698861598968506e-01 -1.1330713331699371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 1.6644015908241272e-02</internalNodes>
          <leafValues>
            -1.2245184183120728e-01 3.0033493041992188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 9.0765266213566065e-04</internalNodes>
          <leafValues>
            8.0900184810161591e-02 -4.4201818108558655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -9.3120615929365158e-04</internalNodes>
          <leafValues>
            -3.4909838438034058e-01 8.1370979547500610e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 1.5700763463973999e-01</internalNodes>
          <leafValues>
            4.6019531786441803e-02 -5.9097099304199219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -4.3437473475933075e-02</internalNodes>
          <leafValues>
            -4.9067988991737366e-01 5.3349446505308151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -1.9659146666526794e-02</internalNodes>
          <leafValues>
            2.4264630675315857e-01 -1.1539801210165024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 3.5911919549107552e-03</internalNodes>
          <leafValues>
            -1.1732615530490875e-01 3.0971175432205200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 5.5155180394649506e-02</internalNodes>
          <leafValues>
            -1.5868900716304779e-01 1.6489692032337189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -9.3636196106672287e-04</internalNodes>
          <leafValues>
            -3.0428728461265564e-01 9.6573658287525177e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -2.4620439857244492e-02</internalNodes>
          <leafValues>
            2.4031287431716919e-01 -1.1745296418666840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 4.1611742926761508e-04</internalNodes>
          <leafValues>
            1.5063738822937012e-01 -2.0330999791622162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -4.6493142144754529e-04</internalNodes>
          <leafValues>
            -2.4213434755802155e-01 1.0565325617790222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 5.0218880642205477e-04</internalNodes>
          <leafValues>
            1.1210577934980392e-01 -2.5051966309547424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -5.8017857372760773e-03</internalNodes>
          <leafValues>
            2.2932155430316925e-01 -1.2032610177993774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 2.1148309111595154e-02</internalNodes>
          <leafValues>
            4.9699943512678146e-02 -5.4206532239913940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 9.7218431532382965e-02</internalNodes>
          <leafValues>
            -8.2208842039108276e-02 4.0706145763397217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.1457765474915504e-02</internalNodes>
          <leafValues>
            8.3643615245819092e-02 -3.4167316555976868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -4.5748138800263405e-03</internalNodes>
          <leafValues>
            1.5405344963073730e-01 -1.9438084959983826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -2.8294973075389862e-02</internalNodes>
          <leafValues>
            -3.4885406494140625e-01 7.5335480272769928e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -1.8404942005872726e-02</internalNodes>
          <leafValues>
            3.1733486056327820e-01 -8.0605305731296539e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -2.3841328918933868e-02</internalNodes>
          <leafValues>
            2.8927308320999146e-01 -8.1788972020149231e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -3.0989978462457657e-02</internalNodes>
          <leafValues>
            3.6838591098785400e-01 -6.1058510094881058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 8.4123259875923395e-04</internalNodes>
          <leafValues>
            9.3477867543697357e-02 -3.0546480417251587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -3.9118961431086063e-03</internalNodes>
          <leafValues>
            1.6865362226963043e-01 -1.4668516814708710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -6.7784897983074188e-03</internalNodes>
          <leafValues>
            2.4487732350826263e-01 -9.8573975265026093e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 1.5551039017736912e-02</internalNodes>
          <leafValues>
            -1.3190434873104095e-01 1.7219644784927368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -1.3275325763970613e-03</internalNodes>
          <leafValues>
            -3.5845026373863220e-01 6.1172068119049072e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 5.3677661344408989e-04</internalNodes>
          <leafValues>
            8.1180073320865631e-02 -2.6567524671554565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -4.8812314867973328e-02</internalNodes>
          <leafValues>
            -4.2578867077827454e-01 4.8985660076141357e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -5.6028697639703751e-02</internalNodes>
          <leafValues>
            5.6916826963424683e-01 -4.3406680226325989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 5.7316623628139496e-02</internalNodes>
          <leafValues>
            -5.0078991800546646e-02 4.2922517657279968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -5.2965590730309486e-03</internalNodes>
          <leafValues>
            1.7249566316604614e-01 -1.4591214060783386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 4.6978058526292443e-04</internalNodes>
          <leafValues>
            1.3527382910251617e-01 -1.7244496941566467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -8.6169373244047165e-03</internalNodes>
          <leafValues>
            1.6258937120437622e-01 -1.4501994848251343e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-1.2487201560288668e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 148 -2.4097650311887264e-03</internalNodes>
          <leafValues>
            -7.1788412332534790e-01 1.0948905348777771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -2.5154268369078636e-03</internalNodes>
          <leafValues>
            -7.2940462827682495e-01 7.5820297002792358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1.9202473340556026e-03</internalNodes>
          <leafValues>
            1.1062435060739517e-01 -4.7340631484985352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.3200354576110840e-01</internalNodes>
          <leafValues>
            3.3831164240837097e-01 -1.5625615417957306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -1.0742411017417908e-02</internalNodes>
          <leafValues>
            1.7238442599773407e-01 -2.6558017730712891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 9.7886566072702408e-04</internalNodes>
          <leafValues>
            1.1598549038171768e-01 -3.7639167904853821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -7.4147887062281370e-04</internalNodes>
          <leafValues>
            -3.5434958338737488e-01 1.0684225708246231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -1.3546211645007133e-02</internalNodes>
          <leafValues>
            3.5885882377624512e-01 -1.0566242039203644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -5.2667073905467987e-02</internalNodes>
          <leafValues>
            2.5978463888168335e-01 -2.0489393174648285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 5.0070863217115402e-02</internalNodes>
          <leafValues>
            -1.5666469931602478e-01 3.1012916564941406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 1.2842237949371338e-02</internalNodes>
          <leafValues>
            -1.9254566729068756e-01 1.9835011661052704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -2.1395143121480942e-03</internalNodes>
          <leafValues>
            -5.4726999998092651e-01 3.9195921272039413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 1.0183344129472971e-03</internalNodes>
          <leafValues>
            1.3379243016242981e-01 -3.8507586717605591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -2.7902452275156975e-03</internalNodes>
          <leafValues>
            1.4496113359928131e-01 -2.1473452448844910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 1.5129891689866781e-03</internalNodes>
          <leafValues>
            9.9454611539840698e-02 -3.3674609661102295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -4.7016367316246033e-02</internalNodes>
          <leafValues>
            3.6443883180618286e-01 -8.1709891557693481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 1.0339298844337463e-01</internalNodes>
          <leafValues>
            -5.6984353810548782e-02 6.1058473587036133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -1.9384286133572459e-03</internalNodes>
          <leafValues>
            -4.5104622840881348e-01 6.6349871456623077e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 1.5348517335951328e-03</internalNodes>
          <leafValues>
            7.0230945944786072e-02 -3.8086283206939697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 9.8500177264213562e-03</internalNodes>
          <leafValues>
            -9.1777652502059937e-02 2.7942180633544922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 1.1888334527611732e-02</internalNodes>
          <leafValues>
            -1.0348950326442719e-01 2.6543396711349487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 3.7211410701274872e-02</internalNodes>
          <leafValues>
            -8.5390530526638031e-02 3.0503430962562561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 5.9389080852270126e-03</internalNodes>
          <leafValues>
            4.2391274124383926e-02 -6.2810331583023071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 5.3451443091034889e-03</internalNodes>
          <leafValues>
            -1.5635208785533905e-01 1.6654573380947113e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -2.9389085248112679e-02</internalNodes>
          <leafValues>
            4.4612920284271240e-01 -5.2335459738969803e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 4.7946721315383911e-03</internalNodes>
          <leafValues>
            -1.3499568402767181e-01 1.9466191530227661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 3.0865497887134552e-02</internalNodes>
          <leafValues>
            -1.1723062396049500e-01 2.2635853290557861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 2.0334275905042887e-03</internalNodes>
          <leafValues>
            5.7760477066040039e-02 -4.3493202328681946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -1.0628756135702133e-03</internalNodes>
          <leafValues>
            -3.3636209368705750e-01 7.8262239694595337e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 1.3224146328866482e-02</internalNodes>
          <leafValues>
            -8.9934192597866058e-02 2.7169317007064819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 5.4184272885322571e-03</internalNodes>
          <leafValues>
            -1.0396450757980347e-01 2.1743661165237427e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 5.4921200498938560e-03</internalNodes>
          <leafValues>
            -1.0263406485319138e-01 2.0968452095985413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -9.3480788171291351e-02</internalNodes>
          <leafValues>
            -5.2018135786056519e-01 3.9484467357397079e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -1.4315609820187092e-02</internalNodes>
          <leafValues>
            -3.2298120856285095e-01 6.2872342765331268e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -2.8670810163021088e-02</internalNodes>
          <leafValues>
            1.5808576345443726e-01 -1.8281595408916473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 6.7530065774917603e-02</internalNodes>
          <leafValues>
            -5.4396934807300568e-02 5.0149595737457275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 1.4051059260964394e-02</internalNodes>
          <leafValues>
            7.5029596686363220e-02 -4.1063496470451355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 2.0791288465261459e-02</internalNodes>
          <leafValues>
            3.6645028740167618e-02 -5.6810247898101807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -2.1543309092521667e-02</internalNodes>
          <leafValues>
            -3.5653439164161682e-01 6.0199916362762451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 2.8262711130082607e-03</internalNodes>
          <leafValues>
            5.2468590438365936e-02 -4.4587841629981995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 1.4725462533533573e-03</internalNodes>
          <leafValues>
            -1.9753770530223846e-01 1.1301778256893158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 2.3748260736465454e-01</internalNodes>
          <leafValues>
            -5.1746293902397156e-02 4.9967166781425476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 3.2371366396546364e-03</internalNodes>
          <leafValues>
            5.5865380913019180e-02 -4.3840208649635315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 9.9307410418987274e-03</internalNodes>
          <leafValues>
            -9.5659479498863220e-02 2.2198830544948578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -6.2561100348830223e-03</internalNodes>
          <leafValues>
            1.4475083351135254e-01 -1.3915179669857025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -9.2417455743998289e-04</internalNodes>
          <leafValues>
            -2.4708016216754913e-01 8.1981413066387177e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 3.0516156926751137e-02</internalNodes>
          <leafValues>
            -6.9800026714801788e-02 2.8928112983703613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -4.6517290174961090e-02</internalNodes>
          <leafValues>
            7.6994353532791138e-01 -2.7184853330254555e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>52</maxWeakCount>
      <stageThreshold>-1.2533624470233917e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 193 -2.7079094201326370e-02</internalNodes>
          <leafValues>
            2.9054054617881775e-01 -2.8289473056793213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -5.4686618968844414e-03</internalNodes>
          <leafValues>
            2.7918052673339844e-01 -2.3720237612724304e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.6948619857430458e-02</internalNodes>
          <leafValues>
            1.9681763648986816e-01 -3.0045068264007568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 1.1159157380461693e-02</internalNodes>
          <leafValues>
            -8.7418876588344574e-02 3.9972653985023499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 2.4171140044927597e-02</internalNodes>
          <leafValues>
            -1.8161602318286896e-01 3.0636766552925110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -4.7806814312934875e-02</internalNodes>
          <leafValues>
            3.5386565327644348e-01 -1.6063141822814941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 1.8184993416070938e-02</internalNodes>
          <leafValues>
            -1.7051711678504944e-01 3.9655828475952148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -1.6352146863937378e-02</internalNodes>
          <leafValues>
            3.7848636507987976e-01 -9.2919088900089264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -9.7320731729269028e-03</internalNodes>
          <leafValues>
            2.7756080031394958e-01 -1.2381447851657867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -2.3370108008384705e-01</internalNodes>
          <leafValues>
            -5.4435867071151733e-01 1.1224819719791412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 6.5194871276617050e-03</internalNodes>
          <leafValues>
            -1.2777560949325562e-01 2.9877272248268127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 5.5495575070381165e-02</internalNodes>
          <leafValues>
            -5.8526340872049332e-02 4.1990610957145691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 6.0904119163751602e-02</internalNodes>
          <leafValues>
            8.0513842403888702e-02 -3.4614145755767822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -2.6160061359405518e-02</internalNodes>
          <leafValues>
            2.8362849354743958e-01 -1.2282968312501907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.8038358539342880e-02</internalNodes>
          <leafValues>
            2.5633522868156433e-01 -8.8819406926631927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 3.7814386188983917e-02</internalNodes>
          <leafValues>
            -3.7572957575321198e-02 6.4622145891189575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 6.3028549775481224e-03</internalNodes>
          <leafValues>
            -1.0603953152894974e-01 2.3716138303279877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 1.5021193772554398e-02</internalNodes>
          <leafValues>
            5.3735870867967606e-02 -4.6235871315002441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 8.4641113877296448e-02</internalNodes>
          <leafValues>
            3.2820120453834534e-02 -6.6036123037338257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -3.3364000264555216e-03</internalNodes>
          <leafValues>
            1.4779664576053619e-01 -1.7510181665420532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 5.4357219487428665e-03</internalNodes>
          <leafValues>
            -9.5620885491371155e-02 2.2579160332679749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1.8917810171842575e-02</internalNodes>
          <leafValues>
            2.2327110171318054e-01 -1.2659135460853577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 5.6112445890903473e-03</internalNodes>
          <leafValues>
            -1.1234338581562042e-01 2.0680125057697296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 1.5753416810184717e-03</internalNodes>
          <leafValues>
            5.8331977576017380e-02 -3.4485638141632080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 3.2205902040004730e-02</internalNodes>
          <leafValues>
            2.1254654973745346e-02 -7.9298043251037598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -3.8714081048965454e-01</internalNodes>
          <leafValues>
            -7.0785290002822876e-01 2.2593300789594650e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 3.7863947451114655e-02</internalNodes>
          <leafValues>
            2.5253044441342354e-02 -6.7052567005157471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 1.0521700978279114e-01</internalNodes>
          <leafValues>
            1.9955273717641830e-02 -8.6497575044631958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 1.9583452492952347e-02</internalNodes>
          <leafValues>
            -7.4067063629627228e-02 2.6932704448699951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -2.5089781265705824e-03</internalNodes>
          <leafValues>
            3.8108485937118530e-01 -5.1830105483531952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 3.4243718255311251e-04</internalNodes>
          <leafValues>
            1.0902406275272369e-01 -1.8951992690563202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -1.4399914070963860e-02</internalNodes>
          <leafValues>
            -3.4694039821624756e-01 5.2319116890430450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -2.2702656686306000e-02</internalNodes>
          <leafValues>
            2.3817270994186401e-01 -1.1952739953994751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 5.6567471474409103e-03</internalNodes>
          <leafValues>
            -7.6498985290527344e-02 2.5513586401939392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -3.4692957997322083e-02</internalNodes>
          <leafValues>
            2.6214149594306946e-01 -6.9316379725933075e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 5.7980403304100037e-02</internalNodes>
          <leafValues>
            -2.7196742594242096e-02 6.6594952344894409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 3.7865666672587395e-04</internalNodes>
          <leafValues>
            9.2414520680904388e-02 -2.1668484807014465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.0803647339344025e-02</internalNodes>
          <leafValues>
            -1.1336996406316757e-01 1.7297895252704620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -2.8913462301716208e-04</internalNodes>
          <leafValues>
            -1.8459449708461761e-01 9.7274295985698700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 6.8859006278216839e-03</internalNodes>
          <leafValues>
            -8.3663418889045715e-02 2.1069069206714630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -6.9087948650121689e-03</internalNodes>
          <leafValues>
            1.8522119522094727e-01 -1.4846542477607727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 9.7767692059278488e-03</internalNodes>
          <leafValues>
            -1.2035299092531204e-01 2.4156531691551208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 6.9918697699904442e-03</internalNodes>
          <leafValues>
            2.4995179846882820e-02 -8.5819190740585327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 2.9448359273374081e-03</internalNodes>
          <leafValues>
            -1.2745909392833710e-01 1.4975300431251526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -6.1652762815356255e-03</internalNodes>
          <leafValues>
            1.7193533480167389e-01 -1.1259958893060684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 2.1297723054885864e-01</internalNodes>
          <leafValues>
            4.4612083584070206e-02 -4.7318983078002930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -1.6564887017011642e-02</internalNodes>
          <leafValues>
            3.1960296630859375e-01 -5.8742556720972061e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -6.4192682504653931e-02</internalNodes>
          <leafValues>
            -5.0707483291625977e-01 3.6002893000841141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -3.3830013126134872e-04</internalNodes>
          <leafValues>
            -1.4053300023078918e-01 1.2562903761863708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 1.2391271069645882e-02</internalNodes>
          <leafValues>
            2.7874238789081573e-02 -6.4408600330352783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 2.7074408717453480e-04</internalNodes>
          <leafValues>
            1.1209703981876373e-01 -1.5645107626914978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 2.3207254707813263e-03</internalNodes>
          <leafValues>
            -1.3557443022727966e-01 1.3012462854385376e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>79</maxWeakCount>
      <stageThreshold>-1.1389221712015569e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 239 8.9584402740001678e-03</internalNodes>
          <leafValues>
            -3.0780559778213501e-01 1.5821348130702972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -1.3833183795213699e-02</internalNodes>
          <leafValues>
            2.4193683266639709e-01 -1.4628587663173676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 2.6166720781475306e-03</internalNodes>
          <leafValues>
            -1.9165605306625366e-01 1.8296153843402863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -2.6073660701513290e-02</internalNodes>
          <leafValues>
            2.8160244226455688e-01 -1.1115164309740067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -4.6726971864700317e-02</internalNodes>
          <leafValues>
            -6.8783253431320190e-01 -7.4186096899211407e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1.7158322036266327e-02</internalNodes>
          <leafValues>
            1.4765012264251709e-01 -2.1921399235725403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -3.6307941190898418e-03</internalNodes>
          <leafValues>
            1.6688156127929688e-01 -1.8636849522590637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 4.7798762097954750e-03</internalNodes>
          <leafValues>
            7.5372837483882904e-02 -4.2238134145736694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -7.7127604745328426e-03</internalNodes>
          <leafValues>
            -3.9371702075004578e-01 5.1922559738159180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 1.3342824531719089e-03</internalNodes>
          <leafValues>
            7.7395446598529816e-02 -3.4104433655738831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 2.5006510317325592e-02</internalNodes>
          <leafValues>
            -6.8876244127750397e-02 3.1429556012153625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -4.5580510050058365e-03</internalNodes>
          <leafValues>
            1.9056573510169983e-01 -1.7574782669544220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 1.2731957249343395e-02</internalNodes>
          <leafValues>
            6.7783840000629425e-02 -4.8314666748046875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -4.1232362855225801e-04</internalNodes>
          <leafValues>
            -2.2135479748249054e-01 9.3601614236831665e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 1.0372468829154968e-01</internalNodes>
          <leafValues>
            2.8719549998641014e-02 -6.3320899009704590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -1.3609498739242554e-01</internalNodes>
          <leafValues>
            -2.9300397634506226e-01 8.2636751234531403e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -7.0588346570730209e-03</internalNodes>
          <leafValues>
            -2.7838248014450073e-01 7.6386488974094391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 4.6903576701879501e-02</internalNodes>
          <leafValues>
            4.2517594993114471e-02 -5.8826959133148193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -3.5783597268164158e-03</internalNodes>
          <leafValues>
            1.7667990922927856e-01 -1.2790495157241821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 2.7806879952549934e-02</internalNodes>
          <leafValues>
            -8.7779097259044647e-02 3.3936348557472229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -5.0354368984699249e-02</internalNodes>
          <leafValues>
            1.5619319677352905e-01 -1.6322961449623108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -9.7953027579933405e-04</internalNodes>
          <leafValues>
            -3.3247694373130798e-01 7.4550017714500427e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -8.1404242664575577e-03</internalNodes>
          <leafValues>
            -2.7044156193733215e-01 6.3809432089328766e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -4.9505114555358887e-02</internalNodes>
          <leafValues>
            5.3101909160614014e-01 -4.0940191596746445e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -1.9811843521893024e-03</internalNodes>
          <leafValues>
            -4.3475529551506042e-01 5.4483730345964432e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -1.2311276979744434e-02</internalNodes>
          <leafValues>
            2.2389015555381775e-01 -9.2013031244277954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 2.7556191198527813e-03</internalNodes>
          <leafValues>
            -1.3535147905349731e-01 1.5754202008247375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 2.3973587900400162e-02</internalNodes>
          <leafValues>
            -8.3565481007099152e-02 2.7057498693466187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -1.4163114130496979e-02</internalNodes>
          <leafValues>
            2.4750547111034393e-01 -8.2631029188632965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 7.5108706951141357e-03</internalNodes>
          <leafValues>
            5.2867133170366287e-02 -3.6733973026275635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 9.7680032253265381e-02</internalNodes>
          <leafValues>
            -3.4178853034973145e-02 5.9084933996200562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.5536010265350342e-02</internalNodes>
          <leafValues>
            -8.4955565631389618e-02 2.2836515307426453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 6.8462312221527100e-02</internalNodes>
          <leafValues>
            2.0814433693885803e-02 -8.0577123165130615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 1.9252857891842723e-03</internalNodes>
          <leafValues>
            3.2945945858955383e-02 -4.6773430705070496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -1.1489393189549446e-02</internalNodes>
          <leafValues>
            -3.0247384309768677e-01 5.6401696056127548e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -3.1658135354518890e-02</internalNodes>
          <leafValues>
            -3.9042180776596069e-01 4.5470528304576874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -4.3191639706492424e-03</internalNodes>
          <leafValues>
            1.5637731552124023e-01 -1.1745664477348328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -4.4166896259412169e-04</internalNodes>
          <leafValues>
            -2.0079059898853302e-01 9.5211863517761230e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -2.5503141805529594e-03</internalNodes>
          <leafValues>
            1.3638477027416229e-01 -1.2349455058574677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 6.0530256479978561e-02</internalNodes>
          <leafValues>
            2.8672490268945694e-02 -5.6248772144317627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -1.1081496486440301e-03</internalNodes>
          <leafValues>
            -2.9741090536117554e-01 5.1788382232189178e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -3.8407496176660061e-03</internalNodes>
          <leafValues>
            1.5777154266834259e-01 -1.0676545649766922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 3.9114331593737006e-04</internalNodes>
          <leafValues>
            1.2274288386106491e-01 -1.3888555765151978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -2.2140379995107651e-02</internalNodes>
          <leafValues>
            1.8884854018688202e-01 -1.0428461432456970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 3.4712441265583038e-02</internalNodes>
          <leafValues>
            -8.2125410437583923e-02 2.1276934444904327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 6.9370209239423275e-03</internalNodes>
          <leafValues>
            4.1766665875911713e-02 -4.3247735500335693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 6.5243542194366455e-02</internalNodes>
          <leafValues>
            -4.4143453240394592e-02 4.2404937744140625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -3.0412613414227962e-03</internalNodes>
          <leafValues>
            1.1968190222978592e-01 -1.4744314551353455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 1.7689965665340424e-02</internalNodes>
          <leafValues>
            -9.3571893870830536e-02 1.9381119310855865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 1.2308731675148010e-03</internalNodes>
          <leafValues>
            6.5767630934715271e-02 -2.7180600166320801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -2.4900096468627453e-03</internalNodes>
          <leafValues>
            1.7085875570774078e-01 -1.0272759944200516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 6.6049268934875727e-04</internalNodes>
          <leafValues>
            9.8341338336467743e-02 -1.9518071413040161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 7.5628247577697039e-04</internalNodes>
          <leafValues>
            -1.0321304202079773e-01 1.7999255657196045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -4.0097057819366455e-02</internalNodes>
          <leafValues>
            -5.0417309999465942e-01 3.3346105366945267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -4.7143193660303950e-04</internalNodes>
          <leafValues>
            -1.9955232739448547e-01 7.8662142157554626e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 2.5945028755813837e-04</internalNodes>
          <leafValues>
            9.2269733548164368e-02 -1.5904265642166138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 8.2838227972388268e-03</internalNodes>
          <leafValues>
            -7.7862963080406189e-02 1.8320918083190918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -6.7351553589105606e-03</internalNodes>
          <leafValues>
            1.8069835007190704e-01 -1.1141722649335861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 6.5755695104598999e-02</internalNodes>
          <leafValues>
            -2.5186361744999886e-02 5.9328669309616089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -1.9618716090917587e-02</internalNodes>
          <leafValues>
            1.4194555580615997e-01 -1.0190008580684662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -7.1149514988064766e-03</internalNodes>
          <leafValues>
            1.9523194432258606e-01 -8.5217617452144623e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -5.0439289771020412e-04</internalNodes>
          <leafValues>
            -1.8391278386116028e-01 7.9203307628631592e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 1.4806432649493217e-02</internalNodes>
          <leafValues>
            1.8294062465429306e-02 -8.1158971786499023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -4.3674483895301819e-03</internalNodes>
          <leafValues>
            1.6276183724403381e-01 -9.2036269605159760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 2.1871115313842893e-04</internalNodes>
          <leafValues>
            1.0408587008714676e-01 -1.3320069015026093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 4.8580925795249641e-04</internalNodes>
          <leafValues>
            7.0798225700855255e-02 -1.9272221624851227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -1.1135537642985582e-03</internalNodes>
          <leafValues>
            -2.3910240828990936e-01 5.3671080619096756e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -1.6425682697445154e-03</internalNodes>
          <leafValues>
            -1.3140773773193359e-01 1.0309534519910812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -1.7358283512294292e-03</internalNodes>
          <leafValues>
            1.1002528667449951e-01 -1.1746855080127716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 2.5142135564237833e-04</internalNodes>
          <leafValues>
            1.2445961683988571e-01 -1.2973041832447052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -2.5245808064937592e-02</internalNodes>
          <leafValues>
            1.6147461533546448e-01 -8.6461476981639862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 4.5038007199764252e-02</internalNodes>
          <leafValues>
            4.1342578828334808e-02 -3.8805407285690308e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 7.3147341609001160e-02</internalNodes>
          <leafValues>
            -4.8780556768178940e-02 3.5415926575660706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 5.5202960968017578e-02</internalNodes>
          <leafValues>
            2.3164533078670502e-02 -6.5392231941223145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -3.2779686152935028e-02</internalNodes>
          <leafValues>
            1.5911282598972321e-01 -8.7934106588363647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -5.5525563657283783e-02</internalNodes>
          <leafValues>
            2.1864154934883118e-01 -7.0470519363880157e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 6.0342596843838692e-03</internalNodes>
          <leafValues>
            -6.7447051405906677e-02 2.4330741167068481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 6.2137069180607796e-03</internalNodes>
          <leafValues>
            -6.1093851923942566e-02 2.4363757669925690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -2.9348343610763550e-02</internalNodes>
          <leafValues>
            -4.3049094080924988e-01 3.9552859961986542e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>99</maxWeakCount>
      <stageThreshold>-1.1104677123948932e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 302 9.6927955746650696e-02</internalNodes>
          <leafValues>
            -2.0068728923797607e-01 1.8899676203727722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 3.6820368841290474e-03</internalNodes>
          <leafValues>
            -2.1374571323394775e-01 1.5592963993549347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 3.2945121638476849e-03</internalNodes>
          <leafValues>
            -1.7152778804302216e-01 1.5344695746898651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -9.0178119717165828e-04</internalNodes>
          <leafValues>
            -3.2960695028305054e-01 1.1989042907953262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 3.9345049299299717e-04</internalNodes>
          <leafValues>
            6.0756601393222809e-02 -2.8186261653900146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 2.0074873464182019e-04</internalNodes>
          <leafValues>
            1.1002337932586670e-01 -2.2295606136322021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 1.4289183914661407e-01</internalNodes>
          <leafValues>
            -8.7243266403675079e-02 4.8567071557044983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 2.6188241317868233e-03</internalNodes>
          <leafValues>
            -1.0301710665225983e-01 2.4456249177455902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 1.8791423738002777e-01</internalNodes>
          <leafValues>
            -7.7491916716098785e-02 6.2300330400466919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 1.1127505451440811e-02</internalNodes>
          <leafValues>
            5.4602812975645065e-02 -6.0502165555953979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 4.9146022647619247e-03</internalNodes>
          <leafValues>
            -1.6009987890720367e-01 1.7060545086860657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 1.9618988037109375e-02</internalNodes>
          <leafValues>
            7.8985042870044708e-02 -3.6269053816795349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 9.5761775970458984e-02</internalNodes>
          <leafValues>
            -6.1354357749223709e-02 3.6537525057792664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 4.7808059025555849e-04</internalNodes>
          <leafValues>
            1.0003172606229782e-01 -2.3863863945007324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 2.8684530407190323e-02</internalNodes>
          <leafValues>
            -1.0295630246400833e-01 2.1347913146018982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 1.9730599597096443e-02</internalNodes>
          <leafValues>
            -1.7467898130416870e-01 1.4349256455898285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 4.5063462108373642e-02</internalNodes>
          <leafValues>
            2.2098751738667488e-02 -6.0369980335235596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 7.0003553992137313e-04</internalNodes>
          <leafValues>
            1.0545166581869125e-01 -1.6224610805511475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 1.0996198281645775e-02</internalNodes>
          <leafValues>
            3.8270123302936554e-02 -4.2442715167999268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 8.9327819645404816e-02</internalNodes>
          <leafValues>
            2.1652894094586372e-02 -6.1830163002014160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 7.6829142868518829e-02</internalNodes>
          <leafValues>
            -2.6043400168418884e-02 7.6771450042724609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 7.5463294982910156e-02</internalNodes>
          <leafValues>
            4.1162282228469849e-02 -4.2439779639244080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -7.3784790001809597e-03</internalNodes>
          <leafValues>
            1.7779935896396637e-01 -9.6154175698757172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -3.3235657028853893e-03</internalNodes>
          <leafValues>
            2.0648929476737976e-01 -8.1041708588600159e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -8.8717200560495257e-04</internalNodes>
          <leafValues>
            -2.7322489023208618e-01 6.0792177915573120e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 1.2845419347286224e-02</internalNodes>
          <leafValues>
            -8.0619253218173981e-02 1.9914095103740692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -1.3823742046952248e-02</internalNodes>
          <leafValues>
            2.1052645146846771e-01 -9.4791658222675323e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 4.9322395352646708e-04</internalNodes>
          <leafValues>
            -1.3830325007438660e-01 1.1910361796617508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -7.2061433456838131e-04</internalNodes>
          <leafValues>
            -2.6853233575820923e-01 5.6814193725585938e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -4.8189121298491955e-04</internalNodes>
          <leafValues>
            -2.2516743838787079e-01 7.5468167662620544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 2.7802009135484695e-02</internalNodes>
          <leafValues>
            -5.1071565598249435e-02 2.9090139269828796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 -5.5815547704696655e-02</internalNodes>
          <leafValues>
            1.3969925045967102e-01 -1.2819953262805939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 4.0336513519287109e-01</internalNodes>
          <leafValues>
            -4.0422681719064713e-02 3.9767134189605713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -2.1962130442261696e-02</internalNodes>
          <leafValues>
            2.9475229978561401e-01 -5.7334236800670624e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -1.7120165750384331e-02</internalNodes>
          <leafValues>
            2.4896669387817383e-01 -6.8514384329319000e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -1.2522346805781126e-03</internalNodes>
          <leafValues>
            -2.9116672277450562e-01 6.0442853718996048e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -1.4021939039230347e-01</internalNodes>
          <leafValues>
            -4.0303790569305420e-01 3.7599381059408188e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 1.0042043402791023e-02</internalNodes>
          <leafValues>
            -1.6576528549194336e-01 9.7461417317390442e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 2.3567285388708115e-02</internalNodes>
          <leafValues>
            4.2201388627290726e-02 -3.9231601357460022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 1.7735727597028017e-03</internalNodes>
          <leafValues>
            -7.3065847158432007e-02 2.3261915147304535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -1.6077668406069279e-03</internalNodes>
          <leafValues>
            -3.2715326547622681e-01 4.8711117357015610e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 1.2841986492276192e-02</internalNodes>
          <leafValues>
            -8.2941159605979919e-02 1.9003914296627045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 3.7014501867815852e-04</internalNodes>
          <leafValues>
            7.7109910547733307e-02 -1.8574370443820953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -2.0682338625192642e-02</internalNodes>
          <leafValues>
            2.2261948883533478e-01 -6.1058510094881058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 2.6498902589082718e-03</internalNodes>
          <leafValues>
            -1.1768513917922974e-01 1.5124015510082245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 6.1786640435457230e-04</internalNodes>
          <leafValues>
            1.1630994081497192e-01 -1.6146008670330048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 2.2361772134900093e-03</internalNodes>
          <leafValues>
            -1.1384686827659607e-01 1.4065422117710114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 1.1229884810745716e-02</internalNodes>
          <leafValues>
            -5.2530989050865173e-02 2.8535482287406921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 2.9724158812314272e-03</internalNodes>
          <leafValues>
            3.7483502179384232e-02 -4.2880105972290039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -3.6850117612630129e-03</internalNodes>
          <leafValues>
            1.1297400295734406e-01 -1.3650566339492798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 3.1507038511335850e-03</internalNodes>
          <leafValues>
            4.0472537279129028e-02 -3.5547307133674622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 3.8511992897838354e-03</internalNodes>
          <leafValues>
            -8.2209154963493347e-02 1.7350038886070251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 4.3221431970596313e-01</internalNodes>
          <leafValues>
            -6.1190243810415268e-02 2.4985268712043762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 4.9979411065578461e-02</internalNodes>
          <leafValues>
            6.9988891482353210e-02 -2.0803132653236389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -3.2386910170316696e-02</internalNodes>
          <leafValues>
            1.8487046658992767e-01 -8.7440848350524902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -2.0714223384857178e-02</internalNodes>
          <leafValues>
            2.1849930286407471e-01 -6.2496960163116455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -1.4101481065154076e-03</internalNodes>
          <leafValues>
            8.8918589055538177e-02 -1.5191654860973358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 3.5723164677619934e-02</internalNodes>
          <leafValues>
            -8.2572177052497864e-02 2.0735575258731842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -8.9235799387097359e-03</internalNodes>
          <leafValues>
            1.4987668395042419e-01 -9.1320484876632690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -3.8058046251535416e-02</internalNodes>
          <leafValues>
            -2.0486067235469818e-01 6.7019931972026825e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -2.9932281468063593e-03</internalNodes>
          <leafValues>
            -4.0729987621307373e-01 3.3431999385356903e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 1.6001809388399124e-02</internalNodes>
          <leafValues>
            1.4422698877751827e-02 -8.9725613594055176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 1.3577528297901154e-01</internalNodes>
          <leafValues>
            2.7416342869400978e-02 -4.1486325860023499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 1.0298497974872589e-02</internalNodes>
          <leafValues>
            -7.0816904306411743e-02 2.1664798259735107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -9.2863775789737701e-03</internalNodes>
          <leafValues>
            1.5007458627223969e-01 -9.3693226575851440e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 4.3543018400669098e-02</internalNodes>
          <leafValues>
            -3.1684774905443192e-02 4.0783026814460754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 1.1303811334073544e-02</internalNodes>
          <leafValues>
            2.4241082370281219e-02 -5.6703680753707886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -4.6592688886448741e-04</internalNodes>
          <leafValues>
            -1.7531035840511322e-01 7.0784844458103180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -1.0860949754714966e-02</internalNodes>
          <leafValues>
            -2.7616956830024719e-01 4.7657284885644913e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -4.1857259348034859e-03</internalNodes>
          <leafValues>
            1.3389302790164948e-01 -9.8452419042587280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 3.2014869153499603e-02</internalNodes>
          <leafValues>
            3.4955773502588272e-02 -3.9535287022590637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 1.1977769900113344e-03</internalNodes>
          <leafValues>
            6.7724116146564484e-02 -1.8542964756488800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 3.5397101193666458e-02</internalNodes>
          <leafValues>
            5.0537507981061935e-02 -2.3878397047519684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 5.6547364220023155e-03</internalNodes>
          <leafValues>
            -6.1236716806888580e-02 2.6020389795303345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -6.8994909524917603e-02</internalNodes>
          <leafValues>
            -5.6793385744094849e-01 2.2430146113038063e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 5.1683358848094940e-02</internalNodes>
          <leafValues>
            1.4765130355954170e-02 -6.2568044662475586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 1.0415841639041901e-01</internalNodes>
          <leafValues>
            -1.9172603264451027e-02 7.2203314304351807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 1.0014610737562180e-01</internalNodes>
          <leafValues>
            4.1804540902376175e-02 -3.4882038831710815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -2.2868463397026062e-01</internalNodes>
          <leafValues>
            3.0174320936203003e-01 -5.6449308991432190e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -8.0799376964569092e-01</internalNodes>
          <leafValues>
            -7.2633975744247437e-01 2.0702999085187912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 4.8804067075252533e-02</internalNodes>
          <leafValues>
            1.2927178293466568e-02 -6.8888378143310547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 6.7645177245140076e-02</internalNodes>
          <leafValues>
            1.2557380832731724e-02 -7.5756794214248657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 2.0161691308021545e-01</internalNodes>
          <leafValues>
            1.6840910539031029e-02 -6.1723142862319946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -2.4573703110218048e-01</internalNodes>
          <leafValues>
            -5.1457339525222778e-01 2.1272871643304825e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 1.4049511402845383e-02</internalNodes>
          <leafValues>
            2.3551354184746742e-02 -5.1088523864746094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -5.7383133098483086e-03</internalNodes>
          <leafValues>
            2.1327064931392670e-01 -5.5350866168737411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 3.4485142678022385e-03</internalNodes>
          <leafValues>
            4.0582023561000824e-02 -3.0726644396781921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -2.0072592422366142e-02</internalNodes>
          <leafValues>
            -3.1143283843994141e-01 3.4764520823955536e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -2.8779575950466096e-04</internalNodes>
          <leafValues>
            -1.3755932450294495e-01 7.8433081507682800e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -3.0621874611824751e-03</internalNodes>
          <leafValues>
            2.6879283785820007e-01 -4.4547874480485916e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 6.2470745295286179e-02</internalNodes>
          <leafValues>
            1.4548133127391338e-02 -8.6394125223159790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 1.2412832677364349e-01</internalNodes>
          <leafValues>
            -3.5694453865289688e-02 3.7316715717315674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -1.2085741618648171e-03</internalNodes>
          <leafValues>
            8.7528832256793976e-02 -1.3744543492794037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -4.7818716848269105e-04</internalNodes>
          <leafValues>
            -1.3540925085544586e-01 8.7814219295978546e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 5.0818752497434616e-02</internalNodes>
          <leafValues>
            4.6447172760963440e-02 -2.4690179526805878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 4.8123281449079514e-03</internalNodes>
          <leafValues>
            -8.5670739412307739e-02 1.3893918693065643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 5.2665765397250652e-03</internalNodes>
          <leafValues>
            -2.7099918574094772e-02 3.7189501523971558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -1.5672754496335983e-02</internalNodes>
          <leafValues>
            -7.1191233396530151e-01 1.5396853908896446e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -9.2042973265051842e-03</internalNodes>
          <leafValues>
            2.7644082903862000e-01 -4.0731888264417648e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2002157419919968e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 -4.6899206936359406e-02</internalNodes>
          <leafValues>
            1.2380485236644745e-01 -2.6288390159606934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -3.8337102159857750e-03</internalNodes>
          <leafValues>
            1.7276455461978912e-01 -1.6986645758152008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 5.7967230677604675e-02</internalNodes>
          <leafValues>
            -1.0178904235363007e-01 2.4655279517173767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 3.8353293202817440e-03</internalNodes>
          <leafValues>
            -2.0859412848949432e-01 1.2275765091180801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 1.8770016729831696e-01</internalNodes>
          <leafValues>
            -3.3305084798485041e-03 4.1728943586349487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 2.2662708163261414e-01</internalNodes>
          <leafValues>
            -5.4914843291044235e-02 5.6660181283950806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 2.6580456644296646e-02</internalNodes>
          <leafValues>
            -9.3424499034881592e-02 2.1066229045391083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 6.8661025725305080e-03</internalNodes>
          <leafValues>
            -7.8414626419544220e-02 2.5692158937454224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -1.2925145030021667e-01</internalNodes>
          <leafValues>
            3.4234496951103210e-01 -8.1555634737014771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 1.9022505730390549e-02</internalNodes>
          <leafValues>
            -7.6795272529125214e-02 2.5907787680625916e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 7.6426914893090725e-03</internalNodes>
          <leafValues>
            7.2786629199981689e-02 -3.1302160024642944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -1.3333160430192947e-02</internalNodes>
          <leafValues>
            -2.6062974333763123e-01 5.3022246807813644e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -1.1755408486351371e-03</internalNodes>
          <leafValues>
            -2.9983365535736084e-01 6.0259848833084106e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 1.9232949707657099e-03</internalNodes>
          <leafValues>
            -1.3873861730098724e-01 1.2340658158063889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -1.5764998272061348e-02</internalNodes>
          <leafValues>
            2.2884608805179596e-01 -9.5242708921432495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 6.3112326897680759e-03</internalNodes>
          <leafValues>
            -6.6174030303955078e-02 2.7100443840026855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -9.7495154477655888e-04</internalNodes>
          <leafValues>
            -2.9710251092910767e-01 6.6834025084972382e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 3.5298080183565617e-03</internalNodes>
          <leafValues>
            -1.5127111971378326e-01 9.4751380383968353e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 1.1071100831031799e-02</internalNodes>
          <leafValues>
            6.0600001364946365e-02 -2.9628351330757141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 2.7842861600220203e-03</internalNodes>
          <leafValues>
            -8.7112985551357269e-02 1.8496251106262207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -1.1327732354402542e-02</internalNodes>
          <leafValues>
            1.5779265761375427e-01 -1.1650342494249344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -4.2403139173984528e-02</internalNodes>
          <leafValues>
            3.1076401472091675e-01 -5.3462330251932144e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -1.6471310518682003e-03</internalNodes>
          <leafValues>
            -3.9538604021072388e-01 4.2404834181070328e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 1.2775728246197104e-03</internalNodes>
          <leafValues>
            -1.1217214167118073e-01 1.2755823135375977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 1.2977117672562599e-02</internalNodes>
          <leafValues>
            4.8619464039802551e-02 -3.5324680805206299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 1.0202920436859131e-01</internalNodes>
          <leafValues>
            -3.5983957350254059e-02 4.4719144701957703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -5.3770886734127998e-03</internalNodes>
          <leafValues>
            1.2097564339637756e-01 -1.4783272147178650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -1.4279569499194622e-02</internalNodes>
          <leafValues>
            -2.7721247076988220e-01 5.4628282785415649e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -2.5916509330272675e-02</internalNodes>
          <leafValues>
            -3.0773636698722839e-01 4.7062523663043976e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -9.2008558567613363e-04</internalNodes>
          <leafValues>
            -2.9127463698387146e-01 4.6042189002037048e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -2.7420488186180592e-03</internalNodes>
          <leafValues>
            1.8507973849773407e-01 -7.6480604708194733e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -3.7543037906289101e-03</internalNodes>
          <leafValues>
            1.6885761916637421e-01 -7.8449428081512451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 3.5504051484167576e-03</internalNodes>
          <leafValues>
            -8.8611476123332977e-02 2.1300926804542542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -4.3375501409173012e-03</internalNodes>
          <leafValues>
            8.4267862141132355e-02 -2.2298724949359894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 4.4365022331476212e-03</internalNodes>
          <leafValues>
            -9.2997103929519653e-02 2.1355772018432617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -1.1080931872129440e-03</internalNodes>
          <leafValues>
            -3.3865550160408020e-01 4.1607480496168137e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 1.0539428330957890e-03</internalNodes>
          <leafValues>
            5.0743926316499710e-02 -2.8240254521369934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -3.7222780287265778e-02</internalNodes>
          <leafValues>
            -3.6776000261306763e-01 3.1852014362812042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 4.4197186827659607e-01</internalNodes>
          <leafValues>
            1.7806490883231163e-02 -6.9933241605758667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 4.2355611920356750e-02</internalNodes>
          <leafValues>
            -6.1986729502677917e-02 2.3816221952438354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -2.8952667489647865e-03</internalNodes>
          <leafValues>
            1.4567567408084869e-01 -9.5684215426445007e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 7.5103729963302612e-02</internalNodes>
          <leafValues>
            3.9288993924856186e-02 -3.6900845170021057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -1.3947181869298220e-03</internalNodes>
          <leafValues>
            -1.6911698877811432e-01 7.5256183743476868e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 1.3622767291963100e-03</internalNodes>
          <leafValues>
            -1.0598012059926987e-01 1.1759816110134125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 5.4926006123423576e-03</internalNodes>
          <leafValues>
            3.1793273985385895e-02 -3.6658981442451477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -6.3353246077895164e-03</internalNodes>
          <leafValues>
            1.0868900269269943e-01 -1.1349456012248993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 -1.2284046970307827e-02</internalNodes>
          <leafValues>
            2.0659653842449188e-01 -6.7058846354484558e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 3.9149314397946000e-04</internalNodes>
          <leafValues>
            6.3523188233375549e-02 -1.9239489734172821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -2.1778405061922967e-04</internalNodes>
          <leafValues>
            -1.7209526896476746e-01 1.0115339607000351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 4.3430916965007782e-02</internalNodes>
          <leafValues>
            2.2593360394239426e-02 -5.1671981811523438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -5.7536344975233078e-03</internalNodes>
          <leafValues>
            1.5222027897834778e-01 -8.2628816366195679e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 1.2361403554677963e-02</internalNodes>
          <leafValues>
            -6.9350615143775940e-02 1.9373427331447601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.0043636430054903e-03</internalNodes>
          <leafValues>
            -2.4068920314311981e-01 5.1411099731922150e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -3.8665845990180969e-02</internalNodes>
          <leafValues>
            -3.4747099876403809e-01 3.7342470139265060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -4.8589697107672691e-03</internalNodes>
          <leafValues>
            1.2455822527408600e-01 -1.0054741799831390e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 6.2907755374908447e-02</internalNodes>
          <leafValues>
            3.4101266413927078e-02 -3.4484750032424927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 3.2151505351066589e-02</internalNodes>
          <leafValues>
            -5.0151295959949493e-02 2.5686538219451904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -6.0108985751867294e-02</internalNodes>
          <leafValues>
            5.7089918851852417e-01 -2.3197282105684280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 4.8728782683610916e-02</internalNodes>
          <leafValues>
            3.0838763341307640e-02 -4.7780004143714905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 1.0639721527695656e-02</internalNodes>
          <leafValues>
            -9.3378007411956787e-02 1.3705231249332428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 1.4794404618442059e-02</internalNodes>
          <leafValues>
            -7.0247069001197815e-02 1.9626362621784210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 2.0681155845522881e-02</internalNodes>
          <leafValues>
            -5.6587804108858109e-02 2.2821554541587830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 2.9753003036603332e-04</internalNodes>
          <leafValues>
            1.1071209609508514e-01 -1.5580788254737854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 -1.5996087342500687e-02</internalNodes>
          <leafValues>
            -7.6680284738540649e-01 1.4968543313443661e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 3.7544090446317568e-05</internalNodes>
          <leafValues>
            -1.0523542761802673e-01 1.1181221157312393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 4.7377720475196838e-02</internalNodes>
          <leafValues>
            -1.6684930771589279e-02 6.5303581953048706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 3.1580343842506409e-02</internalNodes>
          <leafValues>
            -3.2211590558290482e-02 3.5818070173263550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -3.2121162861585617e-02</internalNodes>
          <leafValues>
            1.5049003064632416e-01 -8.5717640817165375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 3.9766249246895313e-03</internalNodes>
          <leafValues>
            -8.0098018050193787e-02 1.5795560181140900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -6.9243652978911996e-04</internalNodes>
          <leafValues>
            -2.1341677010059357e-01 6.0338802635669708e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 9.7133568488061428e-04</internalNodes>
          <leafValues>
            -1.5237604081630707e-01 8.4595754742622375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -1.1116825044155121e-03</internalNodes>
          <leafValues>
            -1.5494252741336823e-01 8.3365522325038910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 1.1739896610379219e-02</internalNodes>
          <leafValues>
            3.2154507935047150e-02 -4.0989470481872559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -1.9960929453372955e-01</internalNodes>
          <leafValues>
            -6.0428756475448608e-01 1.7805296927690506e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 -4.3867859058082104e-03</internalNodes>
          <leafValues>
            1.1866175383329391e-01 -1.0686504095792770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 5.0713224336504936e-03</internalNodes>
          <leafValues>
            -1.0777157545089722e-01 1.3524164259433746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 5.3528096759691834e-04</internalNodes>
          <leafValues>
            8.6138471961021423e-02 -1.5156538784503937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -1.3944345712661743e-01</internalNodes>
          <leafValues>
            -4.5884019136428833e-01 2.4205353111028671e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -3.0062706209719181e-03</internalNodes>
          <leafValues>
            -2.9072806239128113e-01 3.7273049354553223e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -2.3517743684351444e-03</internalNodes>
          <leafValues>
            1.0043965280056000e-01 -1.1104179173707962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 1.0656204819679260e-01</internalNodes>
          <leafValues>
            -1.3612707145512104e-02 7.7423095703125000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 9.5522252377122641e-04</internalNodes>
          <leafValues>
            -7.2271727025508881e-02 1.5841521322727203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 2.6731111574918032e-04</internalNodes>
          <leafValues>
            9.2401646077632904e-02 -1.3264524936676025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -1.9863543566316366e-03</internalNodes>
          <leafValues>
            1.0743778198957443e-01 -1.1435370892286301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 6.7796390503644943e-03</internalNodes>
          <leafValues>
            -8.2145750522613525e-02 1.4849688112735748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -3.8350380491465330e-03</internalNodes>
          <leafValues>
            1.1508756875991821e-01 -1.0745806246995926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 1.3626494910567999e-03</internalNodes>
          <leafValues>
            4.2011473327875137e-02 -2.7132019400596619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 2.4828272871673107e-03</internalNodes>
          <leafValues>
            -1.1036865413188934e-01 9.6390604972839355e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -1.9588398281484842e-03</internalNodes>
          <leafValues>
            1.1658471822738647e-01 -9.8118469119071960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -6.9159224629402161e-02</internalNodes>
          <leafValues>
            -4.9868127703666687e-01 2.2343439981341362e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -4.6877972781658173e-03</internalNodes>
          <leafValues>
            1.3476453721523285e-01 -9.8091349005699158e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 1.3428621459752321e-03</internalNodes>
          <leafValues>
            -6.4245410263538361e-02 1.9844424724578857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -3.4004028886556625e-02</internalNodes>
          <leafValues>
            -3.9193734526634216e-01 3.1427718698978424e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -1.2438090518116951e-02</internalNodes>
          <leafValues>
            -2.8263714909553528e-01 4.0107801556587219e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 2.3735013604164124e-01</internalNodes>
          <leafValues>
            1.5660159289836884e-02 -7.0305806398391724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -4.7938205301761627e-02</internalNodes>
          <leafValues>
            2.9674404859542847e-01 -4.0861863642930984e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 1.9306448101997375e-01</internalNodes>
          <leafValues>
            2.2492401301860809e-02 -5.3380340337753296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 3.6580971209332347e-04</internalNodes>
          <leafValues>
            6.7422606050968170e-02 -1.6149616241455078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 1.5238614752888680e-02</internalNodes>
          <leafValues>
            5.3133051842451096e-02 -2.0431610941886902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 1.4598706364631653e-01</internalNodes>
          <leafValues>
            -2.2504907101392746e-02 5.1598680019378662e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1975008696317673e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 474 -8.7995324283838272e-03</internalNodes>
          <leafValues>
            1.9769950211048126e-01 -1.7091360688209534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 -3.9219898171722889e-03</internalNodes>
          <leafValues>
            1.8164163827896118e-01 -1.5350477397441864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -3.0783731490373611e-03</internalNodes>
          <leafValues>
            1.2493754923343658e-01 -1.9704525172710419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 4.0154531598091125e-02</internalNodes>
          <leafValues>
            -1.4492838084697723e-01 1.6991354525089264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -1.3712639920413494e-02</internalNodes>
          <leafValues>
            1.5160967409610748e-01 -1.2775033712387085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 3.1669281423091888e-02</internalNodes>
          <leafValues>
            -2.2674834355711937e-02 2.8191536664962769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -1.1540399864315987e-02</internalNodes>
          <leafValues>
            1.7940907180309296e-01 -1.0825604945421219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -3.3276779577136040e-03</internalNodes>
          <leafValues>
            -3.6574691534042358e-01 1.7218900844454765e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -6.2038887292146683e-02</internalNodes>
          <leafValues>
            -4.3119966983795166e-01 4.3299745768308640e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 2.3712841793894768e-03</internalNodes>
          <leafValues>
            -6.9137968122959137e-02 2.0075368881225586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 6.9970771670341492e-02</internalNodes>
          <leafValues>
            -7.7473454177379608e-02 1.9360776245594025e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -3.6325752735137939e-03</internalNodes>
          <leafValues>
            1.4284034073352814e-01 -1.4225921034812927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -6.4220316708087921e-03</internalNodes>
          <leafValues>
            2.4379555881023407e-01 -9.1037318110466003e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -1.0127432644367218e-02</internalNodes>
          <leafValues>
            1.3278090953826904e-01 -1.2154309451580048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -1.2945535127073526e-03</internalNodes>
          <leafValues>
            -3.1839403510093689e-01 6.0760647058486938e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 5.5083748884499073e-04</internalNodes>
          <leafValues>
            9.0167962014675140e-02 -2.6015731692314148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 4.5684389770030975e-02</internalNodes>
          <leafValues>
            -3.2546564936637878e-02 5.0656121969223022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 3.3322547096759081e-04</internalNodes>
          <leafValues>
            1.0728339105844498e-01 -1.4156976342201233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -1.7309962213039398e-01</internalNodes>
          <leafValues>
            -5.4402637481689453e-01 3.7218235433101654e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 8.1270486116409302e-03</internalNodes>
          <leafValues>
            -7.5133740901947021e-02 1.8505080044269562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -8.2859175745397806e-04</internalNodes>
          <leafValues>
            1.8010950088500977e-01 -7.9989299178123474e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 3.0912182410247624e-04</internalNodes>
          <leafValues>
            7.3543280363082886e-02 -1.8530812859535217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -3.7907777004875243e-04</internalNodes>
          <leafValues>
            -1.7257766425609589e-01 9.4170644879341125e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 3.1510987319052219e-03</internalNodes>
          <leafValues>
            -1.0948613286018372e-01 1.1086542159318924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -3.4947194159030914e-02</internalNodes>
          <leafValues>
            -4.5238548517227173e-01 2.8894603252410889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 3.2977364026010036e-03</internalNodes>
          <leafValues>
            -7.0772081613540649e-02 1.7998985946178436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -1.4405730180442333e-02</internalNodes>
          <leafValues>
            -2.5928118824958801e-01 5.3917106240987778e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -9.3123856931924820e-03</internalNodes>
          <leafValues>
            2.1558977663516998e-01 -7.3485821485519409e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 1.3665524125099182e-01</internalNodes>
          <leafValues>
            2.2322760894894600e-02 -6.1681258678436279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -8.0922484397888184e-02</internalNodes>
          <leafValues>
            -8.6858874559402466e-01 1.5096434392035007e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 2.7154661715030670e-02</internalNodes>
          <leafValues>
            2.1907700225710869e-02 -4.9671930074691772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -9.7580663859844208e-03</internalNodes>
          <leafValues>
            2.4456357955932617e-01 -4.7827314585447311e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -4.6445056796073914e-02</internalNodes>
          <leafValues>
            -4.8333507776260376e-01 2.6020333170890808e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -1.3251306489109993e-02</internalNodes>
          <leafValues>
            -6.4500224590301514e-01 1.6265226528048515e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 3.4511024132370949e-03</internalNodes>
          <leafValues>
            -6.8558424711227417e-02 1.7177641391754150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -5.7449780404567719e-02</internalNodes>
          <leafValues>
            -1.9976787269115448e-01 6.5595380961894989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 1.0151429474353790e-01</internalNodes>
          <leafValues>
            -1.6096429899334908e-02 8.2046318054199219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -4.9184856470674276e-04</internalNodes>
          <leafValues>
            -1.5412735939025879e-01 7.8049600124359131e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -9.4458945095539093e-03</internalNodes>
          <leafValues>
            1.4980188012123108e-01 -8.0222606658935547e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 2.2407444193959236e-03</internalNodes>
          <leafValues>
            2.8984161093831062e-02 -4.2892119288444519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -9.5910555683076382e-04</internalNodes>
          <leafValues>
            -2.3271328210830688e-01 4.6014647930860519e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -1.6684994101524353e-02</internalNodes>
          <leafValues>
            2.6159092783927917e-01 -4.6987496316432953e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 -6.8865129724144936e-03</internalNodes>
          <leafValues>
            1.2616978585720062e-01 -1.0451203584671021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 3.0605792999267578e-03</internalNodes>
          <leafValues>
            -6.9826312363147736e-02 1.7310924828052521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 9.5307854935526848e-03</internalNodes>
          <leafValues>
            -7.5160101056098938e-02 1.9955982267856598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 3.2691307365894318e-02</internalNodes>
          <leafValues>
            4.0926773101091385e-02 -3.6250579357147217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -2.9892677068710327e-01</internalNodes>
          <leafValues>
            3.9509102702140808e-01 -3.4178461879491806e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 1.0140635073184967e-01</internalNodes>
          <leafValues>
            1.4236766844987869e-02 -8.0976837873458862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 3.5191271454095840e-03</internalNodes>
          <leafValues>
            -7.1399562060832977e-02 1.5405388176441193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -1.0739366989582777e-03</internalNodes>
          <leafValues>
            1.1962452530860901e-01 -1.0215784609317780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 9.4599924981594086e-02</internalNodes>
          <leafValues>
            -1.8586276099085808e-02 5.4865896701812744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 1.5882926061749458e-02</internalNodes>
          <leafValues>
            -6.8530201911926270e-02 1.7766170203685760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -1.6836026916280389e-03</internalNodes>
          <leafValues>
            1.0482855141162872e-01 -1.4077669382095337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 6.2757572159171104e-03</internalNodes>
          <leafValues>
            5.8288138359785080e-02 -2.2610822319984436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -2.4127256125211716e-02</internalNodes>
          <leafValues>
            -4.3465626239776611e-01 2.7193104848265648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 1.4162731822580099e-03</internalNodes>
          <leafValues>
            -1.0043215751647949e-01 1.1801121383905411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 3.9154282421804965e-04</internalNodes>
          <leafValues>
            8.2680575549602509e-02 -1.4291007816791534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 7.5002247467637062e-03</internalNodes>
          <leafValues>
            -1.1137896776199341e-01 1.0189232975244522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 7.4463769793510437e-02</internalNodes>
          <leafValues>
            -4.8982359468936920e-02 2.3588304221630096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 3.7797532975673676e-02</internalNodes>
          <leafValues>
            2.7507258579134941e-02 -4.2960041761398315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 2.9293365776538849e-02</internalNodes>
          <leafValues>
            2.2700991481542587e-02 -3.9329567551612854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 3.3151293173432350e-03</internalNodes>
          <leafValues>
            -7.8559547662734985e-02 1.4560337364673615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 3.2969403266906738e-01</internalNodes>
          <leafValues>
            1.5238196589052677e-02 -7.7493655681610107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 8.8882464915513992e-03</internalNodes>
          <leafValues>
            3.2636571675539017e-02 -2.9146480560302734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -6.3012924510985613e-04</internalNodes>
          <leafValues>
            -2.0772930979728699e-01 5.0603926181793213e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -1.2909993529319763e-02</internalNodes>
          <leafValues>
            1.8013286590576172e-01 -5.9936359524726868e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 2.2286336869001389e-02</internalNodes>
          <leafValues>
            -7.8691691160202026e-02 1.7501528561115265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 2.7370342286303639e-04</internalNodes>
          <leafValues>
            8.9528247714042664e-02 -1.3379448652267456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -9.8555572330951691e-03</internalNodes>
          <leafValues>
            1.5186533331871033e-01 -8.2891635596752167e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 -2.4932628497481346e-02</internalNodes>
          <leafValues>
            1.5084140002727509e-01 -7.7189750969409943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.1199682950973511e-02</internalNodes>
          <leafValues>
            -2.7857157588005066e-01 4.2384959757328033e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -2.5708498433232307e-03</internalNodes>
          <leafValues>
            6.4478769898414612e-02 -1.8283493816852570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 2.7846720069646835e-02</internalNodes>
          <leafValues>
            -7.5668126344680786e-02 1.5811584889888763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 3.8169679464772344e-04</internalNodes>
          <leafValues>
            9.3688510358333588e-02 -1.4084269106388092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -7.0044830441474915e-02</internalNodes>
          <leafValues>
            2.0104180276393890e-01 -5.7338014245033264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -4.1029769927263260e-02</internalNodes>
          <leafValues>
            3.4066563844680786e-01 -3.0228447169065475e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 9.4171590171754360e-04</internalNodes>
          <leafValues>
            5.0619568675756454e-02 -2.2052353620529175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -1.4034686610102654e-03</internalNodes>
          <leafValues>
            1.3931356370449066e-01 -7.8737810254096985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -2.2150964941829443e-03</internalNodes>
          <leafValues>
            -3.5863217711448669e-01 3.1995847821235657e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -1.4547463506460190e-03</internalNodes>
          <leafValues>
            1.1562117934226990e-01 -9.2739902436733246e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -2.5484669208526611e-01</internalNodes>
          <leafValues>
            5.9041798114776611e-01 -1.7623901367187500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 1.1300738155841827e-01</internalNodes>
          <leafValues>
            -2.7331080287694931e-02 3.9922052621841431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 2.0993300713598728e-03</internalNodes>
          <leafValues>
            -5.7867761701345444e-02 1.8596419692039490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -5.5322190746665001e-03</internalNodes>
          <leafValues>
            1.5831103920936584e-01 -6.5546765923500061e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -3.4828615025617182e-04</internalNodes>
          <leafValues>
            -1.6906946897506714e-01 7.9870842397212982e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 6.6959429532289505e-03</internalNodes>
          <leafValues>
            -6.3609533011913300e-02 1.5921819210052490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -2.1720919758081436e-02</internalNodes>
          <leafValues>
            -5.2828621864318848e-01 1.8538668751716614e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 5.6874577421694994e-04</internalNodes>
          <leafValues>
            -8.3278439939022064e-02 1.2153552472591400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -3.1907407101243734e-03</internalNodes>
          <leafValues>
            8.5979595780372620e-02 -1.1770223081111908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 1.1955617228522897e-03</internalNodes>
          <leafValues>
            7.4955329298973083e-02 -1.4069680869579315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 2.3516330868005753e-02</internalNodes>
          <leafValues>
            -7.6461158692836761e-02 1.6546338796615601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 5.4214568808674812e-03</internalNodes>
          <leafValues>
            1.9953863695263863e-02 -5.4057657718658447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 -5.9712958335876465e-01</internalNodes>
          <leafValues>
            -9.5528846979141235e-01 7.5112823396921158e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 2.7134483680129051e-03</internalNodes>
          <leafValues>
            -5.8312322944402695e-02 1.6441428661346436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 4.8185018822550774e-03</internalNodes>
          <leafValues>
            -5.2633978426456451e-02 1.7499767243862152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -1.8331999890506268e-03</internalNodes>
          <leafValues>
            1.4399355649948120e-01 -7.6339900493621826e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 1.0722616687417030e-02</internalNodes>
          <leafValues>
            6.0616035014390945e-02 -1.8615074455738068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 2.9080919921398163e-02</internalNodes>
          <leafValues>
            -3.0626498162746429e-02 3.1330719590187073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -1.5331612899899483e-02</internalNodes>
          <leafValues>
            -2.2532498836517334e-01 4.5162718743085861e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 1.1414482723921537e-03</internalNodes>
          <leafValues>
            5.2469484508037567e-02 -1.7560938000679016e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0469391322694719e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 556 2.2922437638044357e-02</internalNodes>
          <leafValues>
            -1.3684816658496857e-01 1.8782126903533936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -2.1781373769044876e-02</internalNodes>
          <leafValues>
            2.0909920334815979e-01 -1.2993289530277252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 2.0640231668949127e-03</internalNodes>
          <leafValues>
            -2.0083859562873840e-01 1.3160721957683563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 3.9727389812469482e-03</internalNodes>
          <leafValues>
            -1.5161021053791046e-01 1.4283296465873718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 1.1852000653743744e-01</internalNodes>
          <leafValues>
            1.2463011778891087e-02 6.6585958003997803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -6.8086665123701096e-03</internalNodes>
          <leafValues>
            1.4060711860656738e-01 -1.1562050133943558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -4.8839085502550006e-04</internalNodes>
          <leafValues>
            -2.3656673729419708e-01 4.8756651580333710e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 2.1742233366239816e-04</internalNodes>
          <leafValues>
            1.3783031702041626e-01 -1.1947339028120041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -1.1451606638729572e-02</internalNodes>
          <leafValues>
            1.5999953448772430e-01 -1.3235305249691010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 2.2373244166374207e-02</internalNodes>
          <leafValues>
            6.9334030151367188e-02 -2.9132393002510071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 5.2139163017272949e-02</internalNodes>
          <leafValues>
            -8.8205181062221527e-02 2.0835682749748230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -6.9306110963225365e-03</internalNodes>
          <leafValues>
            1.5195187926292419e-01 -1.5446949005126953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 9.5025017857551575e-02</internalNodes>
          <leafValues>
            3.2188229262828827e-02 -4.6969792246818542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 3.5067390650510788e-02</internalNodes>
          <leafValues>
            2.4501215666532516e-02 -4.4699323177337646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 6.6158070694655180e-04</internalNodes>
          <leafValues>
            6.1426468193531036e-02 -2.0656844973564148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -4.7461882233619690e-02</internalNodes>
          <leafValues>
            3.9994594454765320e-01 -3.3833619207143784e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -8.8114337995648384e-04</internalNodes>
          <leafValues>
            1.1127682775259018e-01 -1.1472735553979874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 2.1551214158535004e-02</internalNodes>
          <leafValues>
            -7.9746037721633911e-02 1.8911455571651459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -1.0049024131149054e-03</internalNodes>
          <leafValues>
            -2.2092929482460022e-01 6.6947191953659058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 -8.4624569863080978e-03</internalNodes>
          <leafValues>
            -4.8495498299598694e-01 2.4154983460903168e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -1.5019174665212631e-02</internalNodes>
          <leafValues>
            2.3548999428749084e-01 -5.3614307194948196e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 1.5429080231115222e-03</internalNodes>
          <leafValues>
            -6.6144883632659912e-02 2.1832114458084106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -2.4255227297544479e-02</internalNodes>
          <leafValues>
            2.1766071021556854e-01 -6.2943205237388611e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 6.7520223557949066e-02</internalNodes>
          <leafValues>
            -3.3458445221185684e-02 3.9330360293388367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 1.0803086915984750e-03</internalNodes>
          <leafValues>
            1.2736967206001282e-01 -1.0189814865589142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 2.0261622965335846e-02</internalNodes>
          <leafValues>
            5.0195764750242233e-02 -2.8696554899215698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 4.1232503950595856e-02</internalNodes>
          <leafValues>
            -4.6339519321918488e-02 3.3787643909454346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 -1.4487306587398052e-02</internalNodes>
          <leafValues>
            -3.0463322997093201e-01 4.8104535788297653e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -2.3734667338430882e-03</internalNodes>
          <leafValues>
            1.0198875516653061e-01 -1.1639760434627533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 -1.3032725453376770e-01</internalNodes>
          <leafValues>
            2.8166407346725464e-01 -4.4579084962606430e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -5.2777258679270744e-03</internalNodes>
          <leafValues>
            1.3365615904331207e-01 -8.5176475346088409e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -3.2082889229059219e-02</internalNodes>
          <leafValues>
            1.7231775820255280e-01 -7.6223418116569519e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 6.0762293636798859e-02</internalNodes>
          <leafValues>
            -1.6154533252120018e-02 6.5935188531875610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 3.7317123496904969e-04</internalNodes>
          <leafValues>
            7.4633345007896423e-02 -1.8059042096138000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -4.3265253771096468e-04</internalNodes>
          <leafValues>
            -1.8012931942939758e-01 7.0484198629856110e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -5.2701919339597225e-03</internalNodes>
          <leafValues>
            -3.1037685275077820e-01 3.6043591797351837e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 6.0874000191688538e-02</internalNodes>
          <leafValues>
            3.1795978546142578e-02 -3.8582101464271545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 1.4825198799371719e-02</internalNodes>
          <leafValues>
            3.7301857024431229e-02 -2.8987553715705872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 1.9620627164840698e-01</internalNodes>
          <leafValues>
            3.5879235714673996e-02 -2.9480746388435364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 3.7028775550425053e-03</internalNodes>
          <leafValues>
            -1.2885941565036774e-01 9.1380015015602112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 2.4669100530445576e-03</internalNodes>
          <leafValues>
            -7.8578822314739227e-02 1.6720117628574371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 2.6155491359531879e-03</internalNodes>
          <leafValues>
            -6.7818045616149902e-02 1.6669683158397675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 1.4489997178316116e-02</internalNodes>
          <leafValues>
            -6.5532937645912170e-02 1.7216809093952179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 2.6184692978858948e-03</internalNodes>
          <leafValues>
            -7.9782187938690186e-02 1.5172807872295380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -1.1659687152132392e-03</internalNodes>
          <leafValues>
            -2.1064101159572601e-01 5.4699707776308060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 3.0026352033019066e-04</internalNodes>
          <leafValues>
            6.8719752132892609e-02 -1.5920378267765045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -2.6847046683542430e-04</internalNodes>
          <leafValues>
            -1.4850391447544098e-01 8.6030118167400360e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 2.2139072418212891e-01</internalNodes>
          <leafValues>
            -2.1631928160786629e-02 5.5758738517761230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 1.0364468395709991e-01</internalNodes>
          <leafValues>
            -7.7196438796818256e-03 9.8270398378372192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -1.9301867578178644e-03</internalNodes>
          <leafValues>
            7.6008334755897522e-02 -1.4429733157157898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -6.8766862154006958e-02</internalNodes>
          <leafValues>
            -1.6102476418018341e-01 7.8232713043689728e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -1.5215715393424034e-03</internalNodes>
          <leafValues>
            1.1912231147289276e-01 -1.2299203872680664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 2.8136500623077154e-03</internalNodes>
          <leafValues>
            -8.0921716988086700e-02 1.3203287124633789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 6.9009453058242798e-02</internalNodes>
          <leafValues>
            5.1072202622890472e-02 -2.4580037593841553e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 7.3309801518917084e-03</internalNodes>
          <leafValues>
            -7.7689461410045624e-02 1.7898356914520264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -1.0579356923699379e-02</internalNodes>
          <leafValues>
            1.5590637922286987e-01 -7.8618399798870087e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.3815468177199364e-02</internalNodes>
          <leafValues>
            -3.5615414381027222e-01 3.2036516815423965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 -2.4458251893520355e-02</internalNodes>
          <leafValues>
            -4.0163630247116089e-01 2.6484502479434013e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 1.0890283156186342e-03</internalNodes>
          <leafValues>
            4.9333397299051285e-02 -2.2953137755393982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -6.1821546405553818e-02</internalNodes>
          <leafValues>
            1.2621732056140900e-01 -8.3499416708946228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 4.7504529356956482e-02</internalNodes>
          <leafValues>
            1.2875119224190712e-02 -7.3764514923095703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 1.6981168091297150e-01</internalNodes>
          <leafValues>
            -2.9433678835630417e-02 4.1659659147262573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 -4.7489199787378311e-03</internalNodes>
          <leafValues>
            2.8243443369865417e-01 -2.8468595817685127e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -8.7843507528305054e-02</internalNodes>
          <leafValues>
            4.4417423009872437e-01 -2.1952684968709946e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 -1.1220961809158325e-02</internalNodes>
          <leafValues>
            1.4399743080139160e-01 -6.5712064504623413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -1.1961564421653748e-02</internalNodes>
          <leafValues>
            1.2190349400043488e-01 -9.1294273734092712e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -5.5425530299544334e-03</internalNodes>
          <leafValues>
            8.9338429272174835e-02 -1.1576288193464279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -4.9161128699779510e-03</internalNodes>
          <leafValues>
            1.6543002426624298e-01 -6.2761865556240082e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -1.1857969220727682e-03</internalNodes>
          <leafValues>
            -2.0245556533336639e-01 5.5676888674497604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 4.6630553901195526e-02</internalNodes>
          <leafValues>
            4.5943297445774078e-02 -2.0736719667911530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 2.9913459438830614e-03</internalNodes>
          <leafValues>
            -6.0029935091733932e-02 1.6258828341960907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 1.7318541184067726e-02</internalNodes>
          <leafValues>
            4.4504206627607346e-02 -2.4104936420917511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -1.2394791701808572e-03</internalNodes>
          <leafValues>
            -2.7295556664466858e-01 3.8552016019821167e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 2.0520377904176712e-02</internalNodes>
          <leafValues>
            1.1514684185385704e-02 -7.4040073156356812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -2.4591933470219374e-03</internalNodes>
          <leafValues>
            1.0256327688694000e-01 -9.2590190470218658e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 5.3841304033994675e-03</internalNodes>
          <leafValues>
            -8.1582501530647278e-02 1.7084875702857971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -9.1991963563486934e-04</internalNodes>
          <leafValues>
            -1.3235054910182953e-01 7.5266405940055847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -1.7052032053470612e-02</internalNodes>
          <leafValues>
            -2.7179446816444397e-01 3.4591633826494217e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -1.0816394351422787e-02</internalNodes>
          <leafValues>
            -5.5763971805572510e-01 1.6383580863475800e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -8.5688933730125427e-02</internalNodes>
          <leafValues>
            -5.1959228515625000e-01 1.7251307144761086e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 5.1562404260039330e-03</internalNodes>
          <leafValues>
            -1.0147873312234879e-01 9.3933969736099243e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 4.4516481459140778e-02</internalNodes>
          <leafValues>
            1.6456235200166702e-02 -5.6839138269424438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -9.6428197622299194e-01</internalNodes>
          <leafValues>
            4.2433157563209534e-01 -2.2421205416321754e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 8.0522745847702026e-03</internalNodes>
          <leafValues>
            -3.1452652066946030e-02 2.8103858232498169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -1.1184601485729218e-01</internalNodes>
          <leafValues>
            5.6965291500091553e-01 -1.3939537107944489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 4.2106595356017351e-04</internalNodes>
          <leafValues>
            8.0178238451480865e-02 -1.1377488076686859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 2.8154463507235050e-03</internalNodes>
          <leafValues>
            -6.4706429839134216e-02 1.6127930581569672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -3.5309154540300369e-02</internalNodes>
          <leafValues>
            -1.8391735851764679e-01 6.4227096736431122e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -7.9892668873071671e-03</internalNodes>
          <leafValues>
            1.3360436260700226e-01 -6.5033070743083954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 -6.3970223069190979e-02</internalNodes>
          <leafValues>
            -5.4588234424591064e-01 1.8958939239382744e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 1.8963802140206099e-03</internalNodes>
          <leafValues>
            -6.1356388032436371e-02 1.5544472634792328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.7423480749130249e-02</internalNodes>
          <leafValues>
            2.8105435892939568e-02 -3.3060476183891296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -1.5344334766268730e-02</internalNodes>
          <leafValues>
            2.0071421563625336e-01 -4.5197974890470505e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 4.2699300684034824e-03</internalNodes>
          <leafValues>
            2.5898238644003868e-02 -4.3725213408470154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 3.3826129510998726e-03</internalNodes>
          <leafValues>
            1.6351666301488876e-02 -5.0630593299865723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -3.0082737794145942e-04</internalNodes>
          <leafValues>
            -1.3689424097537994e-01 7.0190161466598511e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 2.7819322422146797e-02</internalNodes>
          <leafValues>
            -4.4665217399597168e-02 2.1404883265495300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -4.9585807137191296e-03</internalNodes>
          <leafValues>
            -2.5820764899253845e-01 4.4389788061380386e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.8665464594960213e-03</internalNodes>
          <leafValues>
            1.3311898708343506e-01 -7.7757336199283600e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -1.6040018200874329e-01</internalNodes>
          <leafValues>
            2.0636038482189178e-01 -4.5962061733007431e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1009210804477334e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 67 -2.0359130576252937e-03</internalNodes>
          <leafValues>
            1.4739090204238892e-01 -1.7737789452075958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -3.3708442933857441e-03</internalNodes>
          <leafValues>
            1.2845742702484131e-01 -1.8772004544734955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 -2.5691330432891846e-02</internalNodes>
          <leafValues>
            2.1021145582199097e-01 -1.0725996643304825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 8.5598796606063843e-02</internalNodes>
          <leafValues>
            -1.4540247619152069e-01 1.2119843810796738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 5.7928465306758881e-02</internalNodes>
          <leafValues>
            -2.9861623421311378e-02 3.1572094559669495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 6.7001380957663059e-03</internalNodes>
          <leafValues>
            -1.4337532222270966e-01 1.7975103855133057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 2.6450224220752716e-02</internalNodes>
          <leafValues>
            -1.3069985806941986e-01 1.3857518136501312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -8.9899282902479172e-03</internalNodes>
          <leafValues>
            1.8079885840415955e-01 -9.7924381494522095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -3.6839423701167107e-03</internalNodes>
          <leafValues>
            6.6151417791843414e-02 -1.9088220596313477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 1.5795160084962845e-02</internalNodes>
          <leafValues>
            5.9047650545835495e-02 -3.3778962492942810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 4.8600953072309494e-02</internalNodes>
          <leafValues>
            -5.2809908986091614e-02 4.8889398574829102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.4011217281222343e-03</internalNodes>
          <leafValues>
            -2.6480755209922791e-01 6.7067034542560577e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -4.7063212841749191e-03</internalNodes>
          <leafValues>
            1.8113054335117340e-01 -8.5777729749679565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 4.1324101388454437e-02</internalNodes>
          <leafValues>
            3.6658015102148056e-02 -3.7590286135673523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 3.5628475248813629e-02</internalNodes>
          <leafValues>
            5.6436277925968170e-02 -2.5550296902656555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 -4.7398754395544529e-03</internalNodes>
          <leafValues>
            -2.9169684648513794e-01 4.4327523559331894e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 1.5505719929933548e-02</internalNodes>
          <leafValues>
            -5.5075723677873611e-02 2.5607308745384216e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 -3.6411150358617306e-03</internalNodes>
          <leafValues>
            9.1809079051017761e-02 -1.4290983974933624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 1.1584915965795517e-01</internalNodes>
          <leafValues>
            -1.6125135123729706e-02 6.6367083787918091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -1.1296113952994347e-02</internalNodes>
          <leafValues>
            7.7994249761104584e-02 -1.9273655116558075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 1.5821809647604823e-03</internalNodes>
          <leafValues>
            -8.9062705636024475e-02 1.9616013765335083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -8.9528376702219248e-04</internalNodes>
          <leafValues>
            -2.0790441334247589e-01 6.3594676554203033e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 1.3772413134574890e-01</internalNodes>
          <leafValues>
            -1.5156629495322704e-02 7.3264116048812866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 2.2061679046601057e-03</internalNodes>
          <leafValues>
            -1.0195031017065048e-01 1.1495742946863174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -1.4039440080523491e-02</internalNodes>
          <leafValues>
            2.0183975994586945e-01 -6.6422335803508759e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 1.0891531128436327e-03</internalNodes>
          <leafValues>
            9.4811514019966125e-02 -1.4426676928997040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 5.0080264918506145e-04</internalNodes>
          <leafValues>
            6.7843742668628693e-02 -1.7498357594013214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 1.2283197138458490e-03</internalNodes>
          <leafValues>
            -1.4237472414970398e-01 9.0626426041126251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 1.4741972088813782e-02</internalNodes>
          <leafValues>
            -5.3207393735647202e-02 2.2127123177051544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 4.6899020671844482e-03</internalNodes>
          <leafValues>
            -8.1043422222137451e-02 1.5218327939510345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -1.5077457763254642e-02</internalNodes>
          <leafValues>
            -7.9121005535125732e-01 1.9337363541126251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 2.2046435624361038e-03</internalNodes>
          <leafValues>
            -7.1248635649681091e-02 1.7568725347518921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -7.4766492471098900e-03</internalNodes>
          <leafValues>
            7.2655372321605682e-02 -2.0010799169540405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 3.3137053251266479e-02</internalNodes>
          <leafValues>
            2.7295796200633049e-02 -4.0024402737617493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -3.1176599441096187e-04</internalNodes>
          <leafValues>
            -1.4571221172809601e-01 7.5945556163787842e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 1.4017643406987190e-03</internalNodes>
          <leafValues>
            4.4591099023818970e-02 -2.6086330413818359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 2.2736121900379658e-03</internalNodes>
          <leafValues>
            -9.2390798032283783e-02 1.3052475452423096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 5.7999780401587486e-03</internalNodes>
          <leafValues>
            -6.2100835144519806e-02 1.8269613385200500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -3.8204863667488098e-03</internalNodes>
          <leafValues>
            -3.2231575250625610e-01 3.6378446966409683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -7.7193886041641235e-02</internalNodes>
          <leafValues>
            -5.9084433317184448e-01 1.7133004963397980e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 6.6418210044503212e-03</internalNodes>
          <leafValues>
            -5.4384581744670868e-02 2.2350031137466431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -1.7356695607304573e-02</internalNodes>
          <leafValues>
            -3.0131280422210693e-01 3.9146792143583298e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 9.0188331902027130e-02</internalNodes>
          <leafValues>
            5.0812754780054092e-02 -2.2861295938491821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 4.8749256879091263e-02</internalNodes>
          <leafValues>
            -4.4668447226285934e-02 2.4426239728927612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 1.0026019066572189e-02</internalNodes>
          <leafValues>
            4.3902941048145294e-02 -2.8066545724868774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 2.6639918796718121e-03</internalNodes>
          <leafValues>
            -1.0179819911718369e-01 1.1943999677896500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -6.5070288255810738e-03</internalNodes>
          <leafValues>
            -1.9876565039157867e-01 5.7940617203712463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -9.7422823309898376e-02</internalNodes>
          <leafValues>
            2.0435473322868347e-01 -4.9559257924556732e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -4.0142815560102463e-02</internalNodes>
          <leafValues>
            -3.3336064219474792e-01 4.0398702025413513e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 3.0557299032807350e-02</internalNodes>
          <leafValues>
            -3.5598903894424438e-02 3.2562831044197083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 2.9816641472280025e-04</internalNodes>
          <leafValues>
            7.1317121386528015e-02 -1.6527101397514343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -1.6355575993657112e-02</internalNodes>
          <leafValues>
            2.2503763437271118e-01 -5.0674412399530411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 1.8848639447242022e-03</internalNodes>
          <leafValues>
            -9.0952344238758087e-02 1.4082632958889008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -4.4729746878147125e-04</internalNodes>
          <leafValues>
            -1.5898950397968292e-01 6.9703407585620880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -2.5215221103280783e-03</internalNodes>
          <leafValues>
            -3.0624261498451233e-01 3.6249022930860519e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 1.9252084894105792e-03</internalNodes>
          <leafValues>
            3.6387380212545395e-02 -3.1321862339973450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -3.7373252213001251e-02</internalNodes>
          <leafValues>
            3.1784465909004211e-01 -3.4439451992511749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 6.9518506526947021e-02</internalNodes>
          <leafValues>
            1.2795915827155113e-02 -8.8063067197799683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 5.4603703320026398e-03</internalNodes>
          <leafValues>
            -2.9467523097991943e-02 3.7379798293113708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 5.7824563980102539e-01</internalNodes>
          <leafValues>
            -1.2310218997299671e-02 7.3806530237197876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 1.9715549424290657e-02</internalNodes>
          <leafValues>
            -2.5310672819614410e-02 3.4024074673652649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -1.0157385841012001e-03</internalNodes>
          <leafValues>
            -2.1628184616565704e-01 4.6518422663211823e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 1.6416633129119873e-01</internalNodes>
          <leafValues>
            -1.6684949398040771e-02 6.0693007707595825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 3.0036568641662598e-01</internalNodes>
          <leafValues>
            3.7359055131673813e-02 -3.5269036889076233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 7.7569214627146721e-03</internalNodes>
          <leafValues>
            -6.8597905337810516e-02 1.5012669563293457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -2.2023231722414494e-03</internalNodes>
          <leafValues>
            -2.9209938645362854e-01 3.3214934170246124e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -1.2885553762316704e-02</internalNodes>
          <leafValues>
            2.2187130153179169e-01 -5.5338744074106216e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -4.9018714576959610e-02</internalNodes>
          <leafValues>
            6.1158406734466553e-01 -1.6296258196234703e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -1.7959313467144966e-02</internalNodes>
          <leafValues>
            -3.8117864727973938e-01 2.9971782118082047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -1.9014426507055759e-03</internalNodes>
          <leafValues>
            9.1471135616302490e-02 -1.0518968105316162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -5.7400185614824295e-03</internalNodes>
          <leafValues>
            1.5520434081554413e-01 -6.4406789839267731e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 1.0151274502277374e-01</internalNodes>
          <leafValues>
            1.7060320824384689e-02 -5.2889156341552734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -9.1343596577644348e-03</internalNodes>
          <leafValues>
            -4.1445133090019226e-01 2.0250953733921051e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 5.2760425023734570e-03</internalNodes>
          <leafValues>
            -4.4600475579500198e-02 1.9151103496551514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -1.8147143418900669e-04</internalNodes>
          <leafValues>
            -9.3672588467597961e-02 1.0027404129505157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 3.5803554055746645e-05</internalNodes>
          <leafValues>
            1.0660683363676071e-01 -9.4504274427890778e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 8.5228532552719116e-03</internalNodes>
          <leafValues>
            2.2481195628643036e-02 -3.9348608255386353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 8.2799680531024933e-02</internalNodes>
          <leafValues>
            2.5154968723654747e-02 -3.5495665669441223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 1.0982755571603775e-02</internalNodes>
          <leafValues>
            -4.8668380826711655e-02 2.0479159057140350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -1.5747633296996355e-03</internalNodes>
          <leafValues>
            1.1258259415626526e-01 -9.1958180069923401e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -4.1079055517911911e-03</internalNodes>
          <leafValues>
            8.8233612477779388e-02 -1.2680000066757202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -4.4870399869978428e-04</internalNodes>
          <leafValues>
            1.4752995967864990e-01 -8.0178499221801758e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -1.2474490329623222e-02</internalNodes>
          <leafValues>
            1.6758175194263458e-01 -6.0494195669889450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 -4.2010255157947540e-02</internalNodes>
          <leafValues>
            1.8697726726531982e-01 -5.3510941565036774e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -3.8130920380353928e-02</internalNodes>
          <leafValues>
            -3.7715110182762146e-01 2.6987962424755096e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 3.4088611602783203e-02</internalNodes>
          <leafValues>
            -6.5472997725009918e-02 1.9231842458248138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -3.2588467001914978e-02</internalNodes>
          <leafValues>
            -8.4204691648483276e-01 9.5814196392893791e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -8.6871637031435966e-03</internalNodes>
          <leafValues>
            1.6216906905174255e-01 -6.2708698213100433e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 1.5091013628989458e-03</internalNodes>
          <leafValues>
            -5.5420856922864914e-02 1.6572044789791107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -2.3330131080001593e-03</internalNodes>
          <leafValues>
            -4.3291422724723816e-01 2.2932117804884911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 3.5802777856588364e-03</internalNodes>
          <leafValues>
            -5.2918158471584320e-02 1.7642790079116821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 2.9144328087568283e-02</internalNodes>
          <leafValues>
            2.1209644153714180e-02 -4.9683877825737000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -4.3403979390859604e-02</internalNodes>
          <leafValues>
            5.5360573530197144e-01 -1.9633451476693153e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -2.0611038804054260e-01</internalNodes>
          <leafValues>
            2.6142635941505432e-01 -3.4441486001014709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -3.5926513373851776e-03</internalNodes>
          <leafValues>
            -2.1267905831336975e-01 4.6755302697420120e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 4.2024150490760803e-02</internalNodes>
          <leafValues>
            -3.3278327435255051e-02 2.8783932328224182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 4.2326875030994415e-02</internalNodes>
          <leafValues>
            8.1050410866737366e-02 -1.0978707671165466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 3.7544581573456526e-03</internalNodes>
          <leafValues>
            -7.0363961160182953e-02 1.2802217900753021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 3.7929476238787174e-03</internalNodes>
          <leafValues>
            -5.4748576134443283e-02 1.8049922585487366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 -4.6265489072538912e-04</internalNodes>
          <leafValues>
            -1.4556133747100830e-01 6.6852122545242310e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1149159222841263e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 715 -4.9528889358043671e-03</internalNodes>
          <leafValues>
            1.1997871845960617e-01 -2.0124943554401398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -4.1857585310935974e-03</internalNodes>
          <leafValues>
            1.4436231553554535e-01 -1.4546087384223938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 9.4141196459531784e-03</internalNodes>
          <leafValues>
            -1.3107690215110779e-01 1.5216529369354248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -5.5846206843852997e-02</internalNodes>
          <leafValues>
            2.4477456510066986e-01 -6.6262535750865936e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 6.8596014752984047e-03</internalNodes>
          <leafValues>
            -1.8464431166648865e-01 6.0714367777109146e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -8.4632518701255322e-04</internalNodes>
          <leafValues>
            -2.2074539959430695e-01 6.5861389040946960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 2.4402116239070892e-01</internalNodes>
          <leafValues>
            -4.3666828423738480e-02 6.2571918964385986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 -3.7877671420574188e-03</internalNodes>
          <leafValues>
            1.3630047440528870e-01 -1.2177240848541260e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 1.8322062678635120e-03</internalNodes>
          <leafValues>
            3.9499737322330475e-02 -3.2490858435630798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 2.5763481855392456e-01</internalNodes>
          <leafValues>
            -4.5994941145181656e-02 3.0326351523399353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -2.8372887754812837e-04</internalNodes>
          <leafValues>
            -1.6349786520004272e-01 1.0174392908811569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -2.5015277788043022e-04</internalNodes>
          <leafValues>
            -1.6302846372127533e-01 7.8955829143524170e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 2.7949996292591095e-02</internalNodes>
          <leafValues>
            -4.3625678867101669e-02 2.4939322471618652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -3.7678204476833344e-02</internalNodes>
          <leafValues>
            1.4087665081024170e-01 -1.2390100210905075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 1.5388990286737680e-03</internalNodes>
          <leafValues>
            -5.3686790168285370e-02 1.9596946239471436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 3.5240995202912018e-05</internalNodes>
          <leafValues>
            8.4080986678600311e-02 -1.4871707558631897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -3.6084096063859761e-04</internalNodes>
          <leafValues>
            -1.4198261499404907e-01 1.0957521200180054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 1.1265483498573303e-01</internalNodes>
          <leafValues>
            -3.6130975931882858e-02 7.1016490459442139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 7.9236015677452087e-02</internalNodes>
          <leafValues>
            2.6335395872592926e-02 -8.7406688928604126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -3.9529884816147387e-05</internalNodes>
          <leafValues>
            9.4610705971717834e-02 -1.1674528568983078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 8.7697863578796387e-02</internalNodes>
          <leafValues>
            -2.1550783887505531e-02 5.3851372003555298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -4.1110599413514137e-03</internalNodes>
          <leafValues>
            1.8772755563259125e-01 -6.3333399593830109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 2.0301726181060076e-03</internalNodes>
          <leafValues>
            -8.5957713425159454e-02 1.6021344065666199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -1.0376691073179245e-01</internalNodes>
          <leafValues>
            -5.6556481122970581e-01 1.2692298740148544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 3.8193198852241039e-03</internalNodes>
          <leafValues>
            2.7215344831347466e-02 -4.0734079480171204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 6.2053434550762177e-02</internalNodes>
          <leafValues>
            -2.6341857388615608e-02 4.2105406522750854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -4.3093776330351830e-03</internalNodes>
          <leafValues>
            3.1470480561256409e-01 -3.5756953060626984e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 4.0796034038066864e-02</internalNodes>
          <leafValues>
            2.7774659916758537e-02 -4.5389136672019958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 5.1139399874955416e-04</internalNodes>
          <leafValues>
            5.5389292538166046e-02 -2.1514788269996643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -5.1853884942829609e-03</internalNodes>
          <leafValues>
            1.4098206162452698e-01 -7.8793413937091827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 -1.6270997002720833e-03</internalNodes>
          <leafValues>
            2.0104250311851501e-01 -5.3328633308410645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.4405857548117638e-03</internalNodes>
          <leafValues>
            2.7940994128584862e-02 -4.0843316912651062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 8.4158115088939667e-02</internalNodes>
          <leafValues>
            3.5318721085786819e-02 -2.8606197237968445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 -2.0781920757144690e-03</internalNodes>
          <leafValues>
            1.5342773497104645e-01 -7.7776804566383362e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -5.5966433137655258e-04</internalNodes>
          <leafValues>
            -2.0051589608192444e-01 6.6816546022891998e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -5.2336394786834717e-02</internalNodes>
          <leafValues>
            1.7675676941871643e-01 -5.6476708501577377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 1.3426578370854259e-03</internalNodes>
          <leafValues>
            9.8878420889377594e-02 -1.3398432731628418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -4.8435389995574951e-02</internalNodes>
          <leafValues>
            3.6354637145996094e-01 -2.9884612187743187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -1.3544814661145210e-02</internalNodes>
          <leafValues>
            -3.5419347882270813e-01 3.1206110492348671e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 1.4261767268180847e-02</internalNodes>
          <leafValues>
            -4.1016720235347748e-02 3.1163546442985535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 2.8766090981662273e-03</internalNodes>
          <leafValues>
            -1.5510460734367371e-01 7.8532822430133820e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -2.3053832352161407e-02</internalNodes>
          <leafValues>
            2.5992825627326965e-01 -4.0168240666389465e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 2.2266724705696106e-01</internalNodes>
          <leafValues>
            3.4274432808160782e-02 -3.3886539936065674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -1.8268650770187378e-01</internalNodes>
          <leafValues>
            3.4271258115768433e-01 -4.2145147919654846e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 2.4932395899668336e-04</internalNodes>
          <leafValues>
            8.6467102169990540e-02 -1.2622484564781189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 6.2018051743507385e-02</internalNodes>
          <leafValues>
            2.0220417529344559e-02 -6.6024225950241089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -5.5826818570494652e-03</internalNodes>
          <leafValues>
            1.3902857899665833e-01 -7.6246395707130432e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 7.3382118716835976e-03</internalNodes>
          <leafValues>
            4.7073461115360260e-02 -2.6641991734504700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -6.6374018788337708e-02</internalNodes>
          <leafValues>
            -5.2648949623107910e-01 1.7274485900998116e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 1.8524512648582458e-02</internalNodes>
          <leafValues>
            -3.3170536160469055e-02 2.9963651299476624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 8.6405931506305933e-04</internalNodes>
          <leafValues>
            -9.4790935516357422e-02 1.0829377919435501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 7.8073628246784210e-03</internalNodes>
          <leafValues>
            -6.7041248083114624e-02 1.5152813494205475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 1.7114669084548950e-02</internalNodes>
          <leafValues>
            3.2704476267099380e-02 -3.2476812601089478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -1.1528747528791428e-01</internalNodes>
          <leafValues>
            -3.3592727780342102e-01 2.7257358655333519e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 1.0290399193763733e-02</internalNodes>
          <leafValues>
            -4.2908836156129837e-02 2.2714419662952423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 2.6556588709354401e-03</internalNodes>
          <leafValues>
            -7.3050275444984436e-02 1.3801284134387970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.8213007599115372e-02</internalNodes>
          <leafValues>
            1.5356680750846863e-01 -7.8418947756290436e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 5.0309691578149796e-03</internalNodes>
          <leafValues>
            3.1925603747367859e-02 -3.2727310061454773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 1.8652817606925964e-01</internalNodes>
          <leafValues>
            -3.3626589924097061e-02 3.3077761530876160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -9.2790683265775442e-04</internalNodes>
          <leafValues>
            -2.6127195358276367e-01 4.1616328060626984e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -1.4940057881176472e-03</internalNodes>
          <leafValues>
            7.5644917786121368e-02 -1.4327596127986908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -1.5628661960363388e-02</internalNodes>
          <leafValues>
            1.5479066967964172e-01 -7.1098208427429199e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 5.9640239924192429e-03</internalNodes>
          <leafValues>
            -5.1610507071018219e-02 2.0054066181182861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 3.5832464694976807e-02</internalNodes>
          <leafValues>
            5.1607795059680939e-02 -1.9321420788764954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -6.2377564609050751e-03</internalNodes>
          <leafValues>
            1.8323200941085815e-01 -5.7069275528192520e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 2.4893303215503693e-01</internalNodes>
          <leafValues>
            3.9405301213264465e-02 -2.8546485304832458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 1.5652000904083252e-02</internalNodes>
          <leafValues>
            1.1280156672000885e-02 -7.4075150489807129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 2.4096034467220306e-02</internalNodes>
          <leafValues>
            1.6375288367271423e-02 -5.1729422807693481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 -1.9017248414456844e-03</internalNodes>
          <leafValues>
            -1.4222285151481628e-01 6.4225122332572937e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 2.1039128303527832e-02</internalNodes>
          <leafValues>
            1.3715206645429134e-02 -7.3698598146438599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -9.2262730002403259e-02</internalNodes>
          <leafValues>
            -6.4694428443908691e-01 1.1761401779949665e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -4.7493702732026577e-03</internalNodes>
          <leafValues>
            1.9384439289569855e-01 -4.5839495956897736e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 -1.5775047242641449e-02</internalNodes>
          <leafValues>
            -1.1346919089555740e-01 8.5793472826480865e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -8.7584525346755981e-02</internalNodes>
          <leafValues>
            -2.2126072645187378e-01 4.3830387294292450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -4.2204595956718549e-05</internalNodes>
          <leafValues>
            -1.0567152500152588e-01 8.9418150484561920e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 2.5465753860771656e-03</internalNodes>
          <leafValues>
            -1.0538739711046219e-01 8.3637759089469910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 1.0517187183722854e-03</internalNodes>
          <leafValues>
            3.1656090170145035e-02 -2.7274617552757263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -1.6760528087615967e-02</internalNodes>
          <leafValues>
            -1.6621926426887512e-01 5.6035786867141724e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -2.5923396460711956e-03</internalNodes>
          <leafValues>
            8.8481187820434570e-02 -1.0327942669391632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 1.8406637012958527e-02</internalNodes>
          <leafValues>
            4.8542253673076630e-02 -2.1680940687656403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -3.2299198210239410e-04</internalNodes>
          <leafValues>
            -9.9027901887893677e-02 9.2941820621490479e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -2.8676044940948486e-01</internalNodes>
          <leafValues>
            6.4099121093750000e-01 -1.4859468676149845e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -4.1830213740468025e-04</internalNodes>
          <leafValues>
            -1.2424407154321671e-01 8.0428406596183777e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -1.1659267358481884e-02</internalNodes>
          <leafValues>
            1.9815041124820709e-01 -4.8007287085056305e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 1.6152842435985804e-03</internalNodes>
          <leafValues>
            3.8100995123386383e-02 -2.5961765646934509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 -2.7848925441503525e-02</internalNodes>
          <leafValues>
            3.0644896626472473e-01 -3.3185232430696487e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -4.8673641867935658e-04</internalNodes>
          <leafValues>
            -1.7009891569614410e-01 5.8935932815074921e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 4.9147685058414936e-03</internalNodes>
          <leafValues>
            -3.1149026006460190e-02 3.1740611791610718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 -4.9519602907821536e-04</internalNodes>
          <leafValues>
            9.4794876873493195e-02 -9.7609765827655792e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 9.4866938889026642e-04</internalNodes>
          <leafValues>
            9.0648740530014038e-02 -1.1060659587383270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -1.4180510770529509e-03</internalNodes>
          <leafValues>
            7.3680393397808075e-02 -1.3275025784969330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -5.5100757163017988e-04</internalNodes>
          <leafValues>
            -1.7678083479404449e-01 5.2517183125019073e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 1.0566090047359467e-01</internalNodes>
          <leafValues>
            -1.3010156340897083e-02 7.6655751466751099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 4.2815688066184521e-03</internalNodes>
          <leafValues>
            -8.0072790384292603e-02 1.2640838325023651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -3.6339433863759041e-03</internalNodes>
          <leafValues>
            1.3115817308425903e-01 -7.2688378393650055e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 1.3961220975033939e-04</internalNodes>
          <leafValues>
            -9.7626179456710815e-02 1.0107193887233734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 6.3971020281314850e-03</internalNodes>
          <leafValues>
            -4.8138990998268127e-02 1.9401805102825165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -1.7330216942355037e-03</internalNodes>
          <leafValues>
            -3.2110691070556641e-01 3.2583080232143402e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -1.7967203166335821e-03</internalNodes>
          <leafValues>
            1.0493227839469910e-01 -8.7635457515716553e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 -3.5133962519466877e-03</internalNodes>
          <leafValues>
            1.4484895765781403e-01 -8.9180842041969299e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-9.8986995406448841e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 785 2.4814028292894363e-03</internalNodes>
          <leafValues>
            -1.5474553406238556e-01 1.4553686976432800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -8.8187083601951599e-03</internalNodes>
          <leafValues>
            1.4368614554405212e-01 -1.3834892213344574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -6.7149121314287186e-03</internalNodes>
          <leafValues>
            1.3654722273349762e-01 -1.2839722633361816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 6.2419041059911251e-03</internalNodes>
          <leafValues>
            -2.4220885336399078e-01 8.3356983959674835e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -5.4463874548673630e-03</internalNodes>
          <leafValues>
            1.1431916058063507e-01 -1.3107110559940338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 -1.4420047402381897e-01</internalNodes>
          <leafValues>
            3.7977737188339233e-01 -5.7025253772735596e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -3.4629306755959988e-03</internalNodes>
          <leafValues>
            1.6638848185539246e-01 -9.2261515557765961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 6.3929269090294838e-03</internalNodes>
          <leafValues>
            -1.0456480085849762e-01 1.8776454031467438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -4.5767910778522491e-03</internalNodes>
          <leafValues>
            -1.9903075695037842e-01 4.4049732387065887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -3.0129350489005446e-04</internalNodes>
          <leafValues>
            -1.2446661293506622e-01 1.0757967829704285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 1.0029017925262451e-02</internalNodes>
          <leafValues>
            -4.8741769045591354e-02 2.4419689178466797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 4.0048449300229549e-03</internalNodes>
          <leafValues>
            -7.7996507287025452e-02 1.4550746977329254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 1.8277872353792191e-02</internalNodes>
          <leafValues>
            -6.3085347414016724e-02 1.8988144397735596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 3.2493355683982372e-03</internalNodes>
          <leafValues>
            3.9417449384927750e-02 -2.8663125634193420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 4.1492232121527195e-03</internalNodes>
          <leafValues>
            -6.8600967526435852e-02 1.6383045911788940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 1.3151043653488159e-01</internalNodes>
          <leafValues>
            -3.0329821631312370e-02 5.2531635761260986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 -1.4821951277554035e-02</internalNodes>
          <leafValues>
            9.5356062054634094e-02 -1.1186674982309341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -2.5903028436005116e-03</internalNodes>
          <leafValues>
            1.1183688044548035e-01 -1.1341924220323563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -4.1753955185413361e-02</internalNodes>
          <leafValues>
            -3.8280141353607178e-01 1.8917240202426910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 6.3076205551624298e-03</internalNodes>
          <leafValues>
            -4.1334073990583420e-02 2.4408204853534698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -1.6096821054816246e-02</internalNodes>
          <leafValues>
            1.8886107206344604e-01 -6.0507528483867645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 1.4541280269622803e-01</internalNodes>
          <leafValues>
            -2.8912385925650597e-02 4.0186789631843567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 1.3501853682100773e-02</internalNodes>
          <leafValues>
            1.7288828268647194e-02 -5.7681018114089966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 -8.1407709512859583e-04</internalNodes>
          <leafValues>
            -1.8088106811046600e-01 5.4541293531656265e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 -2.5107548572123051e-03</internalNodes>
          <leafValues>
            1.9689866900444031e-01 -5.2018597722053528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 -4.8342935042455792e-04</internalNodes>
          <leafValues>
            -1.6601727902889252e-01 7.2094313800334930e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -2.4029645323753357e-01</internalNodes>
          <leafValues>
            2.0531839132308960e-01 -5.3776595741510391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 3.5186145454645157e-02</internalNodes>
          <leafValues>
            2.2435508668422699e-02 -3.9353772997856140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 -2.4529136717319489e-02</internalNodes>
          <leafValues>
            -2.7130889892578125e-01 3.9409913122653961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 4.7725808690302074e-04</internalNodes>
          <leafValues>
            6.0999553650617599e-02 -1.6832228004932404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 1.0141162201762199e-03</internalNodes>
          <leafValues>
            4.5086372643709183e-02 -2.0914173126220703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 1.9440266769379377e-03</internalNodes>
          <leafValues>
            -5.6968897581100464e-02 1.8192581832408905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -4.6072425320744514e-03</internalNodes>
          <leafValues>
            1.0273393988609314e-01 -1.0644573718309402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 -1.4971846248954535e-03</internalNodes>
          <leafValues>
            1.5331666171550751e-01 -7.0915691554546356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -4.2205560952425003e-02</internalNodes>
          <leafValues>
            3.3581879734992981e-01 -2.5689981877803802e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 1.5546936541795731e-02</internalNodes>
          <leafValues>
            4.0060829371213913e-02 -2.5530785322189331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 -3.6966636776924133e-02</internalNodes>
          <leafValues>
            -2.2400599718093872e-01 4.4119257479906082e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -8.6521619232371449e-04</internalNodes>
          <leafValues>
            7.1752034127712250e-02 -1.3217642903327942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -1.8106959760189056e-02</internalNodes>
          <leafValues>
            1.9477303326129913e-01 -5.7577088475227356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 1.3036519289016724e-02</internalNodes>
          <leafValues>
            3.3012583851814270e-02 -3.1614193320274353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -1.8727027345448732e-03</internalNodes>
          <leafValues>
            1.6315281391143799e-01 -7.9874247312545776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 3.2363343052566051e-03</internalNodes>
          <leafValues>
            -6.8614006042480469e-02 1.8411801755428314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 -3.2601375132799149e-03</internalNodes>
          <leafValues>
            8.5558779537677765e-02 -1.2465950846672058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -4.0929943323135376e-02</internalNodes>
          <leafValues>
            4.0781953930854797e-01 -2.6469789445400238e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 4.6854648739099503e-02</internalNodes>
          <leafValues>
            4.1562825441360474e-02 -2.6718169450759888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 3.3297929912805557e-03</internalNodes>
          <leafValues>
            7.1356058120727539e-02 -1.5492832660675049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 -5.7435771450400352e-03</internalNodes>
          <leafValues>
            6.0833938419818878e-02 -1.7486046254634857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 3.1318652629852295e-01</internalNodes>
          <leafValues>
            -3.7394002079963684e-02 3.7835210561752319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -1.1410310864448547e-02</internalNodes>
          <leafValues>
            -3.6315780878067017e-01 3.0280549079179764e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 4.5071691274642944e-02</internalNodes>
          <leafValues>
            1.2301258742809296e-02 -6.8985772132873535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 -9.8592136055231094e-04</internalNodes>
          <leafValues>
            1.2600864470005035e-01 -8.0215707421302795e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 2.4196163576561958e-04</internalNodes>
          <leafValues>
            9.1919973492622375e-02 -1.4134685695171356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.7537546702660620e-04</internalNodes>
          <leafValues>
            -1.3454264402389526e-01 8.8784836232662201e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 -4.2658314108848572e-02</internalNodes>
          <leafValues>
            3.8143447041511536e-01 -3.2507784664630890e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 3.0107530765235424e-03</internalNodes>
          <leafValues>
            3.1585633754730225e-02 -3.3451023697853088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 1.7067433800548315e-03</internalNodes>
          <leafValues>
            -5.7308509945869446e-02 1.6926389932632446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -3.6022924177814275e-05</internalNodes>
          <leafValues>
            -1.2114825099706650e-01 8.5586182773113251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 -1.1932495981454849e-02</internalNodes>
          <leafValues>
            -3.5601598024368286e-01 2.6055173948407173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 2.1304753609001637e-03</internalNodes>
          <leafValues>
            -1.2225759774446487e-01 7.2612300515174866e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 1.3394830748438835e-03</internalNodes>
          <leafValues>
            4.2955312877893448e-02 -2.0062126219272614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 1.2970920652151108e-02</internalNodes>
          <leafValues>
            -6.2718108296394348e-02 1.3815915584564209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 2.2267538309097290e-01</internalNodes>
          <leafValues>
            2.7816982939839363e-02 -3.3276784420013428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 3.1961237546056509e-03</internalNodes>
          <leafValues>
            2.7743130922317505e-02 -3.1363910436630249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 3.9977058768272400e-03</internalNodes>
          <leafValues>
            -7.2397708892822266e-02 1.4369505643844604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -8.7807863950729370e-02</internalNodes>
          <leafValues>
            -3.4697365760803223e-01 2.8086425736546516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 -8.9681474491953850e-04</internalNodes>
          <leafValues>
            1.6770008206367493e-01 -7.2441406548023224e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 -2.2642596159130335e-03</internalNodes>
          <leafValues>
            1.8031778931617737e-01 -5.8104313910007477e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -2.4185837246477604e-03</internalNodes>
          <leafValues>
            -4.0458172559738159e-01 2.3693026974797249e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 1.9758695270866156e-03</internalNodes>
          <leafValues>
            -9.0009167790412903e-02 9.6060514450073242e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 -2.2558797150850296e-02</internalNodes>
          <leafValues>
            2.5939244031906128e-01 -3.3843502402305603e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -6.2831053510308266e-03</internalNodes>
          <leafValues>
            1.3903389871120453e-01 -6.4927458763122559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 1.8539583543315530e-03</internalNodes>
          <leafValues>
            -7.2370395064353943e-02 1.6183556616306305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 -1.6861459240317345e-02</internalNodes>
          <leafValues>
            3.6373648047447205e-01 -2.7997285127639771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 2.2658210946246982e-04</internalNodes>
          <leafValues>
            6.5753147006034851e-02 -1.5786181390285492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 8.1471418961882591e-03</internalNodes>
          <leafValues>
            2.3179970681667328e-02 -4.0201792120933533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 -6.3032861799001694e-03</internalNodes>
          <leafValues>
            9.2486903071403503e-02 -9.7455807030200958e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 1.7876850441098213e-02</internalNodes>
          <leafValues>
            -3.6702439188957214e-02 2.7991119027137756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 6.5264761447906494e-02</internalNodes>
          <leafValues>
            4.9611832946538925e-02 -1.9512762129306793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 7.3726481059566140e-04</internalNodes>
          <leafValues>
            -1.0298034548759460e-01 8.8698275387287140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 1.6256407834589481e-03</internalNodes>
          <leafValues>
            -6.0822863131761551e-02 1.5388768911361694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 1.4179128222167492e-02</internalNodes>
          <leafValues>
            2.5934046134352684e-02 -3.9853796362876892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 6.5465457737445831e-02</internalNodes>
          <leafValues>
            7.2551965713500977e-03 -8.2282799482345581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 2.9825236648321152e-02</internalNodes>
          <leafValues>
            1.2739879079163074e-02 -5.3268367052078247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 1.2131053209304810e-01</internalNodes>
          <leafValues>
            -3.8795724511146545e-02 2.4265123903751373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 3.4442573087289929e-04</internalNodes>
          <leafValues>
            9.2044912278652191e-02 -1.0755432397127151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 -1.5362330712378025e-02</internalNodes>
          <leafValues>
            -7.4180763959884644e-01 1.3272367417812347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 1.7186636105179787e-03</internalNodes>
          <leafValues>
            2.7748141437768936e-02 -3.1166547536849976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 4.7806580550968647e-03</internalNodes>
          <leafValues>
            -5.6828495115041733e-02 1.5528303384780884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 2.4538332945667207e-04</internalNodes>
          <leafValues>
            5.9246815741062164e-02 -1.4306700229644775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 -4.3017604184569791e-05</internalNodes>
          <leafValues>
            -1.2932772934436798e-01 9.3519665300846100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 5.4868977516889572e-02</internalNodes>
          <leafValues>
            -4.4859305024147034e-02 2.0144966244697571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -1.4133322983980179e-02</internalNodes>
          <leafValues>
            -1.7125216126441956e-01 5.5995985865592957e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 -4.0270998142659664e-03</internalNodes>
          <leafValues>
            1.0437879711389542e-01 -9.4292379915714264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 -4.7244345769286156e-03</internalNodes>
          <leafValues>
            1.5901224315166473e-01 -7.2190366685390472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 -1.5494976192712784e-02</internalNodes>
          <leafValues>
            -2.9567879438400269e-01 4.1421551257371902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 -2.6513438671827316e-02</internalNodes>
          <leafValues>
            -5.1610100269317627e-01 1.4768234454095364e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -3.6345538683235645e-03</internalNodes>
          <leafValues>
            2.6000109314918518e-01 -3.3345032483339310e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 3.9931785315275192e-02</internalNodes>
          <leafValues>
            1.7184438183903694e-02 -4.3706679344177246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 -9.0378448367118835e-03</internalNodes>
          <leafValues>
            1.3263513147830963e-01 -6.0034252703189850e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 3.7539079785346985e-03</internalNodes>
          <leafValues>
            -5.4380878806114197e-02 1.6938540339469910e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          0 6 6 14 -1.</_>
        <_>
          0 6 3 7 2.</_>
        <_>
          3 13 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 6 7 -1.</_>
        <_>
          7 5 3 7 2.</_></rects>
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
          3 19 3 1 -1.</_>
        <_>
          4 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 1 4 -1.</_>
        <_>
          8 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 3 1 -1.</_>
        <_>
          6 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 16 -1.</_>
        <_>
          4 3 3 8 2.</_>
        <_>
          7 11 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 6 6 -1.</_>
        <_>
          3 12 3 6 2.</_></rects>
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
          0 0 1 2 -1.</_>
        <_>
          0 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 16 -1.</_>
        <_>
          0 12 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 9 -1.</_>
        <_>
          2 1 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 16 -1.</_>
        <_>
          4 4 3 8 2.</_>
        <_>
          7 12 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 8 -1.</_>
        <_>
          3 4 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 6 8 -1.</_>
        <_>
          0 11 3 4 2.</_>
        <_>
          3 15 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 8 -1.</_>
        <_>
          2 4 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 6 6 -1.</_>
        <_>
          3 10 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 17 -1.</_>
        <_>
          8 0 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 2 -1.</_>
        <_>
          9 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 4 -1.</_>
        <_>
          4 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 7 12 -1.</_>
        <_>
          3 13 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 11 -1.</_>
        <_>
          5 4 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 2 1 -1.</_>
        <_>
          5 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 12 -1.</_>
        <_>
          4 5 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 3 5 -1.</_>
        <_>
          6 6 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 10 18 -1.</_>
        <_>
          5 2 5 18 2.</_></rects>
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
          0 19 10 1 -1.</_>
        <_>
          5 19 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 6 14 -1.</_>
        <_>
          4 6 3 7 2.</_>
        <_>
          7 13 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 6 4 -1.</_>
        <_>
          3 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 4 7 -1.</_>
        <_>
          8 2 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 9 18 -1.</_>
        <_>
          4 0 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 5 -1.</_>
        <_>
          4 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 11 -1.</_>
        <_>
          4 5 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 3 2 -1.</_>
        <_>
          4 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 3 4 -1.</_>
        <_>
          5 11 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 10 -1.</_>
        <_>
          4 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 10 1 -1.</_>
        <_>
          5 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 17 -1.</_>
        <_>
          5 0 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 5 4 -1.</_>
        <_>
          4 9 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 9 -1.</_>
        <_>
          1 1 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 4 5 -1.</_>
        <_>
          4 4 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 5 4 -1.</_>
        <_>
          0 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 4 -1.</_>
        <_>
          0 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 4 3 -1.</_>
        <_>
          2 9 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 5 3 7 -1.</_>
        <_>
          6 5 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 6 3 -1.</_>
        <_>
          7 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 10 10 -1.</_>
        <_>
          5 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 4 4 -1.</_>
        <_>
          5 13 2 2 2.</_>
        <_>
          7 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 3 -1.</_>
        <_>
          8 11 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 10 4 5 -1.</_>
        <_>
          6 11 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 12 -1.</_>
        <_>
          5 3 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 10 -1.</_>
        <_>
          5 1 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 4 -1.</_>
        <_>
          9 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 1 -1.</_>
        <_>
          4 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 7 -1.</_>
        <_>
          1 2 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 5 -1.</_>
        <_>
          3 3 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 6 6 -1.</_>
        <_>
          1 15 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 1 8 -1.</_>
        <_>
          5 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 3 1 -1.</_>
        <_>
          4 11 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 6 2 1 -1.</_>
        <_>
          5 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 9 -1.</_>
        <_>
          3 14 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 1 4 -1.</_>
        <_>
          4 15 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 5 4 1 -1.</_>
        <_>
          7 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 12 -1.</_>
        <_>
          0 4 5 6 2.</_>
        <_>
          5 10 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 12 -1.</_>
        <_>
          9 3 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 2 3 -1.</_>
        <_>
          7 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 1 -1.</_>
        <_>
          4 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 14 -1.</_>
        <_>
          4 2 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 10 -1.</_>
        <_>
          2 0 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 2 6 -1.</_>
        <_>
          2 4 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 8 -1.</_>
        <_>
          2 3 2 8 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 1 6 -1.</_>
        <_>
          0 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 4 -1.</_>
        <_>
          0 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 7 2 5 -1.</_>
        <_>
          4 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 1 4 13 -1.</_>
        <_>
          8 1 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 9 9 -1.</_>
        <_>
          4 11 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 2 2 -1.</_>
        <_>
          4 17 1 1 2.</_>
        <_>
          5 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 9 5 -1.</_>
        <_>
          3 12 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 3 4 -1.</_>
        <_>
          4 7 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 8 -1.</_>
        <_>
          9 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 12 -1.</_>
        <_>
          0 7 3 6 2.</_>
        <_>
          3 13 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 10 2 -1.</_>
        <_>
          5 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 2 2 -1.</_>
        <_>
          5 17 1 1 2.</_>
        <_>
          6 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 3 -1.</_>
        <_>
          4 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 4 9 -1.</_>
        <_>
          8 2 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 8 -1.</_>
        <_>
          7 11 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 8 3 -1.</_>
        <_>
          3 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 8 -1.</_>
        <_>
          2 4 6 4 2.</_></rects>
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
          5 12 4 6 -1.</_>
        <_>
          5 12 2 3 2.</_>
        <_>
          7 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 6 8 -1.</_>
        <_>
          4 12 3 4 2.</_>
        <_>
          7 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 4 -1.</_>
        <_>
          9 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 1 2 -1.</_>
        <_>
          9 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 17 -1.</_>
        <_>
          2 1 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 4 6 -1.</_>
        <_>
          6 14 2 3 2.</_>
        <_>
          8 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 2 1 -1.</_>
        <_>
          9 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 6 18 -1.</_>
        <_>
          2 11 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 5 -1.</_>
        <_>
          4 5 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 10 14 -1.</_>
        <_>
          5 6 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 10 13 -1.</_>
        <_>
          5 6 5 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 2 2 -1.</_>
        <_>
          4 15 1 1 2.</_>
        <_>
          5 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          5 11 4 4 -1.</_>
        <_>
          4 12 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 3 3 -1.</_>
        <_>
          5 5 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 3 11 -1.</_>
        <_>
          5 5 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 4 5 -1.</_>
        <_>
          7 11 2 5 2.</_></rects>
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
          0 9 6 1 -1.</_>
        <_>
          3 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 10 7 -1.</_>
        <_>
          5 13 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 3 7 -1.</_>
        <_>
          6 11 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 3 8 -1.</_>
        <_>
          6 8 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 6 -1.</_>
        <_>
          9 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 4 15 -1.</_>
        <_>
          6 2 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 2 -1.</_>
        <_>
          4 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 2 4 -1.</_>
        <_>
          4 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 4 -1.</_>
        <_>
          4 5 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 3 1 -1.</_>
        <_>
          4 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 3 6 -1.</_>
        <_>
          8 10 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 8 -1.</_>
        <_>
          6 0 2 4 2.</_>
        <_>
          8 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 18 -1.</_>
        <_>
          0 2 2 9 2.</_>
        <_>
          2 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 3 6 -1.</_>
        <_>
          3 11 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 3 14 -1.</_>
        <_>
          3 4 1 14 3.</_></rects>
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
          0 11 10 4 -1.</_>
        <_>
          5 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 10 1 -1.</_>
        <_>
          5 9 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 10 -1.</_>
        <_>
          5 3 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 3 2 -1.</_>
        <_>
          5 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 10 12 -1.</_>
        <_>
          0 12 10 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 4 6 -1.</_>
        <_>
          7 11 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 15 3 2 -1.</_>
        <_>
          4 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 10 -1.</_>
        <_>
          9 0 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 1 -1.</_>
        <_>
          9 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 1 8 -1.</_>
        <_>
          9 6 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 7 10 -1.</_>
        <_>
          2 6 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 10 -1.</_>
        <_>
          0 7 1 5 2.</_></rects>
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
          3 5 4 3 -1.</_>
        <_>
          4 6 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 14 -1.</_>
        <_>
          8 4 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 7 3 -1.</_>
        <_>
          2 9 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 10 5 3 -1.</_>
        <_>
          2 11 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 16 2 2 -1.</_>
        <_>
          3 16 1 1 2.</_>
        <_>
          4 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 4 3 -1.</_>
        <_>
          5 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 1 3 -1.</_>
        <_>
          5 11 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 7 9 6 -1.</_>
        <_>
          1 10 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 3 1 -1.</_>
        <_>
          5 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 10 4 -1.</_>
        <_>
          0 10 5 2 2.</_>
        <_>
          5 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          4 12 4 4 -1.</_>
        <_>
          3 13 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 14 -1.</_>
        <_>
          1 1 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 2 2 -1.</_>
        <_>
          5 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 2 12 -1.</_>
        <_>
          4 11 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 2 2 -1.</_>
        <_>
          4 18 1 1 2.</_>
        <_>
          5 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 6 -1.</_>
        <_>
          2 3 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 2 2 -1.</_>
        <_>
          3 17 1 1 2.</_>
        <_>
          4 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 8 -1.</_>
        <_>
          4 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 6 6 -1.</_>
        <_>
          4 13 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 6 7 -1.</_>
        <_>
          3 13 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 4 6 -1.</_>
        <_>
          8 3 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 2 2 -1.</_>
        <_>
          4 16 1 1 2.</_>
        <_>
          5 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 6 1 -1.</_>
        <_>
          3 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 1 -1.</_>
        <_>
          8 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 8 -1.</_>
        <_>
          3 14 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 3 8 -1.</_>
        <_>
          4 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 2 2 -1.</_>
        <_>
          8 18 1 1 2.</_>
        <_>
          9 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 3 5 -1.</_>
        <_>
          6 3 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 3 8 -1.</_>
        <_>
          5 2 1 8 3.</_></rects>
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
          8 2 2 14 -1.</_>
        <_>
          9 2 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 3 -1.</_>
        <_>
          8 14 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 6 -1.</_>
        <_>
          7 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 8 8 -1.</_>
        <_>
          3 11 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 2 2 -1.</_>
        <_>
          0 18 1 1 2.</_>
        <_>
          1 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 3 7 -1.</_>
        <_>
          3 2 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 3 6 -1.</_>
        <_>
          2 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 5 -1.</_>
        <_>
          4 2 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 10 2 -1.</_>
        <_>
          5 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 10 -1.</_>
        <_>
          0 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 8 -1.</_>
        <_>
          0 4 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 7 6 -1.</_>
        <_>
          1 5 7 3 2.</_></rects>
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
          9 1 1 8 -1.</_>
        <_>
          9 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 10 -1.</_>
        <_>
          9 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 1 8 -1.</_>
        <_>
          5 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 12 -1.</_>
        <_>
          1 8 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 1 2 -1.</_>
        <_>
          0 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 5 4 -1.</_>
        <_>
          2 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 2 12 -1.</_>
        <_>
          2 6 1 12 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 15 3 2 -1.</_>
        <_>
          3 15 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 3 4 16 -1.</_>
        <_>
          6 3 2 8 2.</_>
        <_>
          8 11 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 4 2 -1.</_>
        <_>
          4 10 2 2 2.</_></rects>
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
          3 11 4 6 -1.</_>
        <_>
          4 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 4 6 -1.</_>
        <_>
          1 12 2 3 2.</_>
        <_>
          3 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 6 -1.</_>
        <_>
          1 6 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 6 8 -1.</_>
        <_>
          2 7 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 4 8 -1.</_>
        <_>
          0 10 2 4 2.</_>
        <_>
          2 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 8 -1.</_>
        <_>
          6 11 1 4 2.</_>
        <_>
          7 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 5 3 -1.</_>
        <_>
          2 6 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 8 3 -1.</_>
        <_>
          5 10 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 4 4 -1.</_>
        <_>
          5 12 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 8 -1.</_>
        <_>
          5 1 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 2 -1.</_>
        <_>
          4 12 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 5 -1.</_>
        <_>
          5 3 1 5 3.</_></rects>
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
          7 9 3 8 -1.</_>
        <_>
          7 11 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 1 10 -1.</_>
        <_>
          6 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 5 3 -1.</_>
        <_>
          2 12 5 1 3.</_></rects>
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
          5 5 3 8 -1.</_>
        <_>
          6 5 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 10 16 -1.</_>
        <_>
          0 3 5 8 2.</_>
        <_>
          5 11 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 3 5 -1.</_>
        <_>
          4 15 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 6 -1.</_>
        <_>
          7 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          6 5 2 2 -1.</_>
        <_>
          6 5 1 1 2.</_>
        <_>
          7 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 1 2 -1.</_>
        <_>
          5 17 1 1 2.</_></rects>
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
          0 0 5 6 -1.</_>
        <_>
          0 3 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 5 4 -1.</_>
        <_>
          2 4 5 2 2.</_></rects>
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
          3 13 5 2 -1.</_>
        <_>
          3 13 5 1 2.</_></rects>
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
          0 8 8 6 -1.</_>
        <_>
          0 10 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 3 5 -1.</_>
        <_>
          4 8 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 4 8 -1.</_>
        <_>
          3 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 3 10 -1.</_>
        <_>
          3 5 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 2 12 -1.</_>
        <_>
          0 5 1 6 2.</_>
        <_>
          1 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 4 7 -1.</_>
        <_>
          2 11 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 6 9 -1.</_>
        <_>
          4 8 2 3 9.</_></rects>
      <tilted>0</tilted></_>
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
          0 7 4 8 -1.</_>
        <_>
          1 7 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 1 6 -1.</_>
        <_>
          5 8 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 1 4 -1.</_>
        <_>
          9 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 3 2 -1.</_>
        <_>
          3 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 1 6 -1.</_>
        <_>
          5 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 10 -1.</_>
        <_>
          8 0 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 1 10 -1.</_>
        <_>
          2 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 1 -1.</_>
        <_>
          6 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 6 8 -1.</_>
        <_>
          7 12 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 10 1 -1.</_>
        <_>
          5 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 2 2 -1.</_>
        <_>
          6 13 2 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          2 19 8 1 -1.</_>
        <_>
          6 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 10 6 -1.</_>
        <_>
          0 5 5 3 2.</_>
        <_>
          5 8 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 10 11 -1.</_>
        <_>
          5 9 5 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 1 8 -1.</_>
        <_>
          9 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 10 1 -1.</_>
        <_>
          5 12 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 3 2 -1.</_>
        <_>
          5 8 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 15 -1.</_>
        <_>
          5 1 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 8 -1.</_>
        <_>
          1 4 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 3 1 -1.</_>
        <_>
          4 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 2 5 -1.</_>
        <_>
          8 13 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 4 -1.</_>
        <_>
          5 3 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 6 -1.</_>
        <_>
          9 4 1 6 2.</_></rects>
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
          2 2 7 6 -1.</_>
        <_>
          2 5 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 5 8 -1.</_>
        <_>
          2 3 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 10 3 -1.</_>
        <_>
          0 6 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 8 -1.</_>
        <_>
          0 6 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 1 9 -1.</_>
        <_>
          0 14 1 3 3.</_></rects>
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
          4 10 4 2 -1.</_>
        <_>
          5 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 1 16 -1.</_>
        <_>
          9 7 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 1 3 -1.</_>
        <_>
          5 12 1 1 3.</_></rects>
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
          8 10 2 7 -1.</_>
        <_>
          8 10 1 7 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 4 1 4 -1.</_>
        <_>
          0 6 1 2 2.</_></rects>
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
          1 6 2 9 -1.</_>
        <_>
          2 6 1 9 2.</_></rects>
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
          1 19 3 1 -1.</_>
        <_>
          2 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 1 8 -1.</_>
        <_>
          5 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 2 2 -1.</_>
        <_>
          4 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 1 4 -1.</_>
        <_>
          5 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 1 9 -1.</_>
        <_>
          9 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 2 2 -1.</_>
        <_>
          5 16 1 1 2.</_>
        <_>
          6 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 6 -1.</_>
        <_>
          3 3 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 2 5 -1.</_>
        <_>
          8 12 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 3 6 -1.</_>
        <_>
          5 12 1 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 3 -1.</_>
        <_>
          6 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 1 3 -1.</_>
        <_>
          0 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 6 -1.</_>
        <_>
          4 14 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 2 2 -1.</_>
        <_>
          4 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 2 2 -1.</_>
        <_>
          3 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 2 2 -1.</_>
        <_>
          3 15 1 1 2.</_>
        <_>
          4 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 6 -1.</_>
        <_>
          0 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 1 12 -1.</_>
        <_>
          4 10 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 3 2 -1.</_>
        <_>
          4 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 5 6 -1.</_>
        <_>
          1 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 2 16 -1.</_>
        <_>
          4 4 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 8 8 -1.</_>
        <_>
          1 5 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 8 3 -1.</_>
        <_>
          2 7 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 7 8 -1.</_>
        <_>
          0 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 1 16 -1.</_>
        <_>
          9 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 3 2 -1.</_>
        <_>
          3 3 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 3 2 -1.</_>
        <_>
          4 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 4 2 -1.</_>
        <_>
          5 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 16 -1.</_>
        <_>
          0 4 3 8 2.</_>
        <_>
          3 12 3 8 2.</_></rects>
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
          8 2 2 9 -1.</_>
        <_>
          9 2 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 11 -1.</_>
        <_>
          1 3 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 2 8 -1.</_>
        <_>
          2 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 2 12 -1.</_>
        <_>
          4 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 4 5 -1.</_>
        <_>
          1 11 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 10 -1.</_>
        <_>
          0 8 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 6 8 -1.</_>
        <_>
          2 7 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 2 1 -1.</_>
        <_>
          9 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 9 -1.</_>
        <_>
          3 3 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 9 -1.</_>
        <_>
          8 0 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 4 -1.</_>
        <_>
          2 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 4 2 -1.</_>
        <_>
          3 17 4 1 2.</_></rects>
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
          4 1 1 16 -1.</_>
        <_>
          4 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 5 -1.</_>
        <_>
          8 8 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 10 2 -1.</_>
        <_>
          5 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 4 4 -1.</_>
        <_>
          2 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 4 1 -1.</_>
        <_>
          4 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 13 -1.</_>
        <_>
          5 1 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 6 -1.</_>
        <_>
          5 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 10 8 -1.</_>
        <_>
          0 11 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 7 4 -1.</_>
        <_>
          2 6 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 10 -1.</_>
        <_>
          0 5 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 9 6 -1.</_>
        <_>
          3 16 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 4 -1.</_>
        <_>
          8 13 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 5 -1.</_>
        <_>
          4 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 16 -1.</_>
        <_>
          2 0 3 8 2.</_>
        <_>
          5 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 4 5 -1.</_>
        <_>
          7 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 1 10 -1.</_>
        <_>
          9 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 2 1 -1.</_>
        <_>
          4 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 2 -1.</_>
        <_>
          0 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 2 9 -1.</_>
        <_>
          1 7 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 2 2 -1.</_>
        <_>
          3 18 1 1 2.</_>
        <_>
          4 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 1 6 -1.</_>
        <_>
          4 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 4 2 -1.</_>
        <_>
          3 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 1 6 -1.</_>
        <_>
          5 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 4 -1.</_>
        <_>
          5 12 2 2 2.</_>
        <_>
          7 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 1 2 -1.</_>
        <_>
          0 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 10 -1.</_>
        <_>
          2 0 1 10 2.</_></rects>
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
          2 7 3 2 -1.</_>
        <_>
          3 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 8 16 -1.</_>
        <_>
          2 12 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 8 10 -1.</_>
        <_>
          1 5 4 5 2.</_>
        <_>
          5 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 1 18 -1.</_>
        <_>
          2 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 1 15 -1.</_>
        <_>
          5 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 8 6 -1.</_>
        <_>
          1 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 3 10 -1.</_>
        <_>
          6 10 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 2 -1.</_>
        <_>
          4 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 1 2 -1.</_>
        <_>
          9 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 1 3 -1.</_>
        <_>
          0 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 6 6 -1.</_>
        <_>
          4 8 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 3 4 -1.</_>
        <_>
          4 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 6 -1.</_>
        <_>
          4 3 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 4 8 -1.</_>
        <_>
          6 11 2 4 2.</_>
        <_>
          8 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 1 3 -1.</_>
        <_>
          9 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 3 1 -1.</_>
        <_>
          3 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 10 2 -1.</_>
        <_>
          0 15 5 1 2.</_>
        <_>
          5 16 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 3 8 -1.</_>
        <_>
          3 11 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 14 -1.</_>
        <_>
          3 0 1 7 2.</_>
        <_>
          4 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 2 2 -1.</_>
        <_>
          3 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 6 3 -1.</_>
        <_>
          6 7 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 4 1 -1.</_>
        <_>
          6 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 4 8 -1.</_>
        <_>
          3 3 2 4 2.</_>
        <_>
          5 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 4 4 -1.</_>
        <_>
          0 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 2 8 -1.</_>
        <_>
          4 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 2 10 -1.</_>
        <_>
          4 11 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 6 12 -1.</_>
        <_>
          2 7 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 18 -1.</_>
        <_>
          0 8 8 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 6 4 -1.</_>
        <_>
          4 3 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 10 3 -1.</_>
        <_>
          0 5 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 6 6 -1.</_>
        <_>
          4 6 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 4 6 -1.</_>
        <_>
          6 8 4 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 11 3 1 -1.</_>
        <_>
          7 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 3 1 -1.</_>
        <_>
          6 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 2 -1.</_>
        <_>
          6 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 1 8 -1.</_>
        <_>
          0 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 2 2 -1.</_>
        <_>
          1 10 1 1 2.</_>
        <_>
          2 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 2 2 -1.</_>
        <_>
          2 6 1 1 2.</_>
        <_>
          3 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 4 -1.</_>
        <_>
          0 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 10 -1.</_>
        <_>
          2 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 1 10 -1.</_>
        <_>
          3 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 1 4 -1.</_>
        <_>
          4 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 8 -1.</_>
        <_>
          1 0 4 4 2.</_>
        <_>
          5 4 4 4 2.</_></rects>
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
          5 6 2 2 -1.</_>
        <_>
          5 6 1 1 2.</_>
        <_>
          6 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 4 -1.</_>
        <_>
          8 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 3 1 -1.</_>
        <_>
          5 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 1 -1.</_>
        <_>
          4 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 8 9 -1.</_>
        <_>
          3 11 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 2 8 -1.</_>
        <_>
          7 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 6 12 -1.</_>
        <_>
          2 9 6 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 4 9 -1.</_>
        <_>
          3 13 4 3 3.</_></rects>
      <tilted>0</tilted></_>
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
          6 11 4 6 -1.</_>
        <_>
          6 11 2 3 2.</_>
        <_>
          8 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 9 6 -1.</_>
        <_>
          1 7 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 3 9 -1.</_>
        <_>
          1 7 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 6 -1.</_>
        <_>
          0 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 12 -1.</_>
        <_>
          9 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 2 16 -1.</_>
        <_>
          0 4 1 8 2.</_>
        <_>
          1 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 3 4 -1.</_>
        <_>
          3 4 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 3 2 -1.</_>
        <_>
          3 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 13 -1.</_>
        <_>
          9 0 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 3 2 -1.</_>
        <_>
          4 12 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 4 9 -1.</_>
        <_>
          3 8 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 4 4 -1.</_>
        <_>
          8 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 8 -1.</_>
        <_>
          8 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 8 -1.</_>
        <_>
          0 7 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 9 6 -1.</_>
        <_>
          1 5 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 8 1 -1.</_>
        <_>
          5 7 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 8 3 -1.</_>
        <_>
          2 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 2 4 -1.</_>
        <_>
          5 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 3 2 -1.</_>
        <_>
          5 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 1 18 -1.</_>
        <_>
          5 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 3 1 -1.</_>
        <_>
          7 7 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 2 14 -1.</_>
        <_>
          2 0 1 7 2.</_>
        <_>
          3 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 7 14 -1.</_>
        <_>
          2 9 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 7 8 -1.</_>
        <_>
          1 6 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 3 2 -1.</_>
        <_>
          6 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 6 4 -1.</_>
        <_>
          6 4 2 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 4 2 3 -1.</_>
        <_>
          4 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 3 6 -1.</_>
        <_>
          0 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 1 3 -1.</_>
        <_>
          9 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 1 12 -1.</_>
        <_>
          4 11 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 1 8 -1.</_>
        <_>
          5 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 3 -1.</_>
        <_>
          9 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 8 1 -1.</_>
        <_>
          5 6 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 3 2 -1.</_>
        <_>
          4 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 3 8 -1.</_>
        <_>
          4 1 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 2 4 -1.</_>
        <_>
          7 6 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 1 1 8 -1.</_>
        <_>
          7 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 1 15 -1.</_>
        <_>
          1 10 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 2 4 -1.</_>
        <_>
          4 0 1 4 2.</_></rects>
      <tilted>1</tilted></_>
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
          8 5 2 8 -1.</_>
        <_>
          9 5 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 3 6 -1.</_>
        <_>
          4 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 8 3 -1.</_>
        <_>
          1 12 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 6 4 -1.</_>
        <_>
          2 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 1 2 -1.</_>
        <_>
          5 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 1 3 -1.</_>
        <_>
          1 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 4 -1.</_>
        <_>
          0 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 1 8 -1.</_>
        <_>
          4 10 1 4 2.</_></rects>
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
          6 4 3 12 -1.</_>
        <_>
          6 8 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 6 4 -1.</_>
        <_>
          2 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 2 19 -1.</_>
        <_>
          9 1 1 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 1 4 -1.</_>
        <_>
          0 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 8 -1.</_>
        <_>
          9 2 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 10 6 -1.</_>
        <_>
          5 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 6 5 -1.</_>
        <_>
          7 14 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 6 1 -1.</_>
        <_>
          7 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 2 2 -1.</_>
        <_>
          3 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 6 2 -1.</_>
        <_>
          4 9 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 17 1 3 -1.</_>
        <_>
          9 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 2 14 -1.</_>
        <_>
          1 6 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 5 4 -1.</_>
        <_>
          3 7 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 16 1 4 -1.</_>
        <_>
          4 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 3 2 -1.</_>
        <_>
          4 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 1 3 -1.</_>
        <_>
          6 10 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 8 1 12 -1.</_>
        <_>
          4 12 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 2 2 -1.</_>
        <_>
          8 17 1 1 2.</_>
        <_>
          9 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 10 6 -1.</_>
        <_>
          0 11 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 4 6 -1.</_>
        <_>
          4 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 3 3 -1.</_>
        <_>
          4 9 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 2 1 -1.</_>
        <_>
          4 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 3 3 -1.</_>
        <_>
          4 7 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 14 8 2 -1.</_>
        <_>
          1 14 4 1 2.</_>
        <_>
          5 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 2 18 -1.</_>
        <_>
          4 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 8 2 -1.</_>
        <_>
          4 0 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 5 -1.</_>
        <_>
          3 0 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 10 -1.</_>
        <_>
          8 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 2 14 -1.</_>
        <_>
          8 3 1 7 2.</_>
        <_>
          9 10 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 14 -1.</_>
        <_>
          0 5 2 7 2.</_>
        <_>
          2 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 4 8 -1.</_>
        <_>
          2 12 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 6 6 -1.</_>
        <_>
          2 7 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 2 6 -1.</_>
        <_>
          6 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 2 -1.</_>
        <_>
          9 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 8 6 -1.</_>
        <_>
          1 2 4 3 2.</_>
        <_>
          5 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 4 1 -1.</_>
        <_>
          7 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 9 10 -1.</_>
        <_>
          3 9 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 6 4 -1.</_>
        <_>
          0 12 3 2 2.</_>
        <_>
          3 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 5 -1.</_>
        <_>
          7 11 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 1 8 -1.</_>
        <_>
          4 12 1 4 2.</_></rects>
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
          0 9 6 8 -1.</_>
        <_>
          2 9 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 3 4 -1.</_>
        <_>
          6 3 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 2 1 -1.</_>
        <_>
          6 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 1 2 -1.</_>
        <_>
          2 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 3 -1.</_>
        <_>
          1 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 16 -1.</_>
        <_>
          0 2 1 8 2.</_>
        <_>
          1 10 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 2 3 -1.</_>
        <_>
          7 6 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 3 1 6 -1.</_>
        <_>
          2 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 9 2 -1.</_>
        <_>
          0 5 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 10 4 -1.</_>
        <_>
          0 11 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 3 7 -1.</_>
        <_>
          6 13 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 2 -1.</_>
        <_>
          3 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 4 -1.</_>
        <_>
          0 0 5 2 2.</_>
        <_>
          5 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 1 6 -1.</_>
        <_>
          7 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 8 12 -1.</_>
        <_>
          1 2 4 6 2.</_>
        <_>
          5 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 6 -1.</_>
        <_>
          8 8 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 1 3 -1.</_>
        <_>
          7 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 8 -1.</_>
        <_>
          6 12 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 7 -1.</_>
        <_>
          8 13 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 2 10 -1.</_>
        <_>
          3 8 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 3 1 -1.</_>
        <_>
          3 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 4 3 -1.</_>
        <_>
          5 4 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 4 5 12 -1.</_>
        <_>
          2 8 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 6 3 -1.</_>
        <_>
          4 8 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 3 1 -1.</_>
        <_>
          5 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 5 4 -1.</_>
        <_>
          3 8 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 14 4 6 -1.</_>
        <_>
          2 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 2 15 -1.</_>
        <_>
          1 4 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 2 1 -1.</_>
        <_>
          1 6 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 6 2 8 -1.</_>
        <_>
          0 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 1 2 -1.</_>
        <_>
          5 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 10 -1.</_>
        <_>
          6 0 2 5 2.</_>
        <_>
          8 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 9 9 -1.</_>
        <_>
          1 6 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 4 3 -1.</_>
        <_>
          5 5 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 14 2 4 -1.</_>
        <_>
          8 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 1 12 -1.</_>
        <_>
          9 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 10 12 -1.</_>
        <_>
          0 7 5 6 2.</_>
        <_>
          5 13 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 1 4 -1.</_>
        <_>
          0 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 3 6 -1.</_>
        <_>
          3 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 1 2 -1.</_>
        <_>
          4 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 17 -1.</_>
        <_>
          4 2 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 1 18 -1.</_>
        <_>
          5 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 9 6 -1.</_>
        <_>
          0 9 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 2 2 -1.</_>
        <_>
          4 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 18 -1.</_>
        <_>
          0 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 3 4 -1.</_>
        <_>
          8 12 1 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          8 0 2 2 -1.</_>
        <_>
          8 0 1 1 2.</_>
        <_>
          9 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 9 3 -1.</_>
        <_>
          4 18 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 12 -1.</_>
        <_>
          4 6 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 6 3 -1.</_>
        <_>
          3 15 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 2 6 -1.</_>
        <_>
          3 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 2 2 -1.</_>
        <_>
          2 15 1 1 2.</_>
        <_>
          3 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 5 4 -1.</_>
        <_>
          2 10 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 3 3 -1.</_>
        <_>
          7 18 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 1 6 -1.</_>
        <_>
          9 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 17 -1.</_>
        <_>
          2 3 1 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 4 2 -1.</_>
        <_>
          4 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 12 -1.</_>
        <_>
          0 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 1 2 -1.</_>
        <_>
          9 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 16 -1.</_>
        <_>
          1 7 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 3 1 -1.</_>
        <_>
          2 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 3 2 -1.</_>
        <_>
          5 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 2 2 -1.</_>
        <_>
          5 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 3 3 -1.</_>
        <_>
          5 8 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 3 4 3 -1.</_>
        <_>
          2 4 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 1 2 12 -1.</_>
        <_>
          5 1 1 6 2.</_>
        <_>
          6 7 1 6 2.</_></rects>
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
          1 5 2 12 -1.</_>
        <_>
          1 9 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 6 6 -1.</_>
        <_>
          7 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 2 15 -1.</_>
        <_>
          8 4 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 1 -1.</_>
        <_>
          6 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 5 4 -1.</_>
        <_>
          4 10 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 3 -1.</_>
        <_>
          5 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 5 4 -1.</_>
        <_>
          1 18 5 2 2.</_></rects>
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
          2 3 7 8 -1.</_>
        <_>
          2 7 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 3 4 -1.</_>
        <_>
          6 6 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 2 -1.</_>
        <_>
          4 14 1 1 2.</_>
        <_>
          5 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 4 3 -1.</_>
        <_>
          2 7 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 11 5 6 -1.</_>
        <_>
          2 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 1 3 -1.</_>
        <_>
          0 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 3 2 -1.</_>
        <_>
          4 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 2 1 -1.</_>
        <_>
          4 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 5 4 -1.</_>
        <_>
          3 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 3 7 -1.</_>
        <_>
          8 10 1 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 10 6 4 -1.</_>
        <_>
          0 10 3 2 2.</_>
        <_>
          3 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 5 6 -1.</_>
        <_>
          2 5 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 9 -1.</_>
        <_>
          9 3 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 2 12 -1.</_>
        <_>
          8 5 1 6 2.</_>
        <_>
          9 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 2 -1.</_>
        <_>
          4 2 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 1 8 -1.</_>
        <_>
          4 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 1 14 -1.</_>
        <_>
          3 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 1 8 16 -1.</_>
        <_>
          0 1 4 8 2.</_>
        <_>
          4 9 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 2 16 -1.</_>
        <_>
          1 4 1 8 2.</_>
        <_>
          2 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 3 1 -1.</_>
        <_>
          2 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 13 -1.</_>
        <_>
          4 2 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 6 1 -1.</_>
        <_>
          5 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 5 6 -1.</_>
        <_>
          2 16 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 4 3 -1.</_>
        <_>
          3 8 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 11 6 1 -1.</_>
        <_>
          3 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 5 -1.</_>
        <_>
          4 8 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 2 -1.</_>
        <_>
          4 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 3 1 -1.</_>
        <_>
          8 6 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 6 6 3 -1.</_>
        <_>
          6 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 3 5 -1.</_>
        <_>
          6 4 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 1 8 -1.</_>
        <_>
          9 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 12 -1.</_>
        <_>
          0 3 9 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 5 1 2 -1.</_>
        <_>
          7 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 6 1 -1.</_>
        <_>
          1 11 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 11 3 5 -1.</_>
        <_>
          8 12 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 4 -1.</_>
        <_>
          6 11 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 15 -1.</_>
        <_>
          2 3 1 15 2.</_></rects>
      <tilted>0</tilted></_>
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
          2 18 3 2 -1.</_>
        <_>
          3 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 10 6 -1.</_>
        <_>
          0 8 5 3 2.</_>
        <_>
          5 11 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 4 4 -1.</_>
        <_>
          6 15 2 2 2.</_>
        <_>
          8 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 1 4 -1.</_>
        <_>
          5 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 2 2 -1.</_>
        <_>
          0 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 3 2 -1.</_>
        <_>
          5 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 3 6 -1.</_>
        <_>
          5 9 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 1 4 -1.</_>
        <_>
          9 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 1 -1.</_>
        <_>
          2 7 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 14 1 3 -1.</_>
        <_>
          9 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 8 -1.</_>
        <_>
          3 10 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 20 -1.</_>
        <_>
          9 0 1 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 9 3 -1.</_>
        <_>
          1 2 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 12 -1.</_>
        <_>
          3 4 3 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 1 -1.</_>
        <_>
          5 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 6 -1.</_>
        <_>
          4 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 4 2 -1.</_>
        <_>
          2 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 6 2 -1.</_>
        <_>
          2 17 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 10 5 -1.</_>
        <_>
          5 14 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 3 1 -1.</_>
        <_>
          6 11 1 1 3.</_></rects>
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
          5 16 1 4 -1.</_>
        <_>
          5 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 1 2 -1.</_>
        <_>
          1 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 2 2 -1.</_>
        <_>
          0 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 1 4 -1.</_>
        <_>
          4 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 4 9 9 -1.</_>
        <_>
          1 7 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 2 16 -1.</_>
        <_>
          7 4 1 8 2.</_>
        <_>
          8 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 12 -1.</_>
        <_>
          7 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 18 -1.</_>
        <_>
          0 2 3 9 2.</_>
        <_>
          3 11 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 4 8 -1.</_>
        <_>
          2 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 2 4 -1.</_>
        <_>
          5 3 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 6 8 -1.</_>
        <_>
          0 12 3 4 2.</_>
        <_>
          3 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 4 6 -1.</_>
        <_>
          6 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 1 16 -1.</_>
        <_>
          4 4 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 1 8 -1.</_>
        <_>
          0 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 7 2 -1.</_>
        <_>
          2 8 7 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 4 -1.</_>
        <_>
          3 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 4 3 -1.</_>
        <_>
          4 4 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 8 -1.</_>
        <_>
          2 0 3 4 2.</_>
        <_>
          5 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 1 2 -1.</_>
        <_>
          2 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 2 -1.</_>
        <_>
          8 5 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 17 -1.</_>
        <_>
          1 0 1 17 2.</_></rects>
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
          0 0 6 10 -1.</_>
        <_>
          3 0 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 4 1 -1.</_>
        <_>
          4 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 2 1 -1.</_>
        <_>
          1 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 1 12 -1.</_>
        <_>
          5 12 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 1 4 -1.</_>
        <_>
          5 15 1 2 2.</_></rects>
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
          2 15 6 2 -1.</_>
        <_>
          2 16 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 2 2 -1.</_>
        <_>
          4 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 2 7 -1.</_>
        <_>
          7 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 3 6 -1.</_>
        <_>
          5 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 1 4 -1.</_>
        <_>
          9 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 1 4 -1.</_>
        <_>
          7 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 1 2 -1.</_>
        <_>
          5 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 2 3 -1.</_>
        <_>
          6 16 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 6 -1.</_>
        <_>
          6 12 2 3 2.</_>
        <_>
          8 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 4 7 -1.</_>
        <_>
          2 9 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 3 2 -1.</_>
        <_>
          4 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 1 4 -1.</_>
        <_>
          8 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 10 7 -1.</_>
        <_>
          5 12 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 7 6 -1.</_>
        <_>
          1 6 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 1 10 -1.</_>
        <_>
          9 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 3 6 -1.</_>
        <_>
          7 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 1 9 -1.</_>
        <_>
          9 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 8 8 -1.</_>
        <_>
          1 6 8 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 1 2 2 -1.</_>
        <_>
          0 1 1 1 2.</_>
        <_>
          1 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 4 3 -1.</_>
        <_>
          3 14 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 17 6 1 -1.</_>
        <_>
          3 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 1 3 -1.</_>
        <_>
          1 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 2 2 -1.</_>
        <_>
          8 15 1 1 2.</_>
        <_>
          9 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 4 3 -1.</_>
        <_>
          2 8 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 7 4 -1.</_>
        <_>
          0 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 2 2 -1.</_>
        <_>
          3 5 1 1 2.</_>
        <_>
          4 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 15 -1.</_>
        <_>
          0 5 10 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 3 1 -1.</_>
        <_>
          8 16 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 17 2 2 -1.</_>
        <_>
          0 17 1 1 2.</_>
        <_>
          1 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 8 -1.</_>
        <_>
          4 13 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 6 10 -1.</_>
        <_>
          2 12 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 5 3 -1.</_>
        <_>
          1 12 5 1 3.</_></rects>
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
          8 15 2 3 -1.</_>
        <_>
          8 15 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 17 10 2 -1.</_>
        <_>
          0 17 5 1 2.</_>
        <_>
          5 18 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 1 8 -1.</_>
        <_>
          2 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 3 -1.</_>
        <_>
          6 2 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 6 -1.</_>
        <_>
          5 5 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 15 1 3 -1.</_>
        <_>
          0 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 2 4 -1.</_>
        <_>
          2 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 2 -1.</_>
        <_>
          9 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 14 -1.</_>
        <_>
          3 0 2 7 2.</_>
        <_>
          5 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 4 6 -1.</_>
        <_>
          5 10 2 3 2.</_>
        <_>
          7 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 1 -1.</_>
        <_>
          4 13 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 7 4 4 -1.</_>
        <_>
          4 7 2 4 2.</_></rects>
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
          4 0 3 5 -1.</_>
        <_>
          5 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 3 9 -1.</_>
        <_>
          6 8 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 8 4 -1.</_>
        <_>
          2 5 4 2 2.</_>
        <_>
          6 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 3 4 -1.</_>
        <_>
          5 16 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 4 -1.</_>
        <_>
          8 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 4 2 1 -1.</_>
        <_>
          5 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 6 1 -1.</_>
        <_>
          6 17 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 2 4 -1.</_>
        <_>
          8 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 4 12 -1.</_>
        <_>
          2 6 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 1 2 -1.</_>
        <_>
          9 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 2 -1.</_>
        <_>
          7 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 13 9 6 -1.</_>
        <_>
          4 15 3 2 9.</_></rects>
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
          3 5 3 1 -1.</_>
        <_>
          4 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 1 3 -1.</_>
        <_>
          9 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 4 1 -1.</_>
        <_>
          5 8 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 10 -1.</_>
        <_>
          1 0 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 6 6 -1.</_>
        <_>
          3 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 2 14 -1.</_>
        <_>
          1 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 15 -1.</_>
        <_>
          8 0 1 15 2.</_></rects>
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
          0 13 6 1 -1.</_>
        <_>
          3 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 9 20 -1.</_>
        <_>
          3 0 3 20 3.</_></rects>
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
          3 4 4 6 -1.</_>
        <_>
          3 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 9 6 -1.</_>
        <_>
          0 6 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 1 2 -1.</_>
        <_>
          4 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 2 8 -1.</_>
        <_>
          5 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 3 7 -1.</_>
        <_>
          4 13 1 7 3.</_></rects>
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
          7 8 3 6 -1.</_>
        <_>
          8 9 1 6 3.</_></rects>
      <tilted>1</tilted></_>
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
          9 11 1 2 -1.</_>
        <_>
          9 12 1 1 2.</_></rects>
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
          6 11 2 1 -1.</_>
        <_>
          6 11 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 3 2 1 -1.</_>
        <_>
          6 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 6 6 -1.</_>
        <_>
          4 9 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 2 8 -1.</_>
        <_>
          3 12 1 4 2.</_>
        <_>
          4 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 5 6 -1.</_>
        <_>
          3 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 5 2 -1.</_>
        <_>
          3 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 1 6 -1.</_>
        <_>
          0 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 6 2 -1.</_>
        <_>
          2 8 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 1 10 -1.</_>
        <_>
          5 14 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 5 10 -1.</_>
        <_>
          2 11 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 6 9 -1.</_>
        <_>
          3 7 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 2 6 -1.</_>
        <_>
          8 5 1 3 2.</_>
        <_>
          9 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 2 16 -1.</_>
        <_>
          5 1 1 8 2.</_>
        <_>
          6 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 2 2 -1.</_>
        <_>
          8 16 2 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          5 11 4 4 -1.</_>
        <_>
          5 11 2 2 2.</_>
        <_>
          7 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 2 6 -1.</_>
        <_>
          4 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 2 3 -1.</_>
        <_>
          2 5 2 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 11 3 9 -1.</_>
        <_>
          1 14 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 3 3 -1.</_>
        <_>
          5 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 7 8 -1.</_>
        <_>
          1 14 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 6 -1.</_>
        <_>
          4 2 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 1 6 -1.</_>
        <_>
          7 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 4 14 -1.</_>
        <_>
          2 1 2 7 2.</_>
        <_>
          4 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 3 18 -1.</_>
        <_>
          8 8 1 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 1 3 -1.</_>
        <_>
          0 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 6 1 -1.</_>
        <_>
          4 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 3 -1.</_>
        <_>
          8 1 1 1 9.</_></rects>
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
          3 0 4 4 -1.</_>
        <_>
          3 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 2 -1.</_>
        <_>
          5 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 9 3 -1.</_>
        <_>
          4 1 3 1 9.</_></rects>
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
          8 1 2 2 -1.</_>
        <_>
          8 2 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 11 -1.</_>
        <_>
          9 0 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 1 14 -1.</_>
        <_>
          9 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 2 8 -1.</_>
        <_>
          3 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 3 -1.</_>
        <_>
          1 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 1 6 -1.</_>
        <_>
          5 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 10 -1.</_>
        <_>
          3 5 4 5 2.</_></rects>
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
          4 16 6 4 -1.</_>
        <_>
          4 16 3 2 2.</_>
        <_>
          7 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 2 2 -1.</_>
        <_>
          5 7 1 1 2.</_>
        <_>
          6 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 4 2 -1.</_>
        <_>
          7 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 4 2 -1.</_>
        <_>
          3 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 13 -1.</_>
        <_>
          2 3 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 4 4 -1.</_>
        <_>
          2 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 4 1 -1.</_>
        <_>
          2 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 1 -1.</_>
        <_>
          3 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 1 -1.</_>
        <_>
          5 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 2 12 -1.</_>
        <_>
          0 4 1 6 2.</_>
        <_>
          1 10 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 1 10 -1.</_>
        <_>
          0 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 12 -1.</_>
        <_>
          7 0 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 12 -1.</_>
        <_>
          6 3 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 4 8 -1.</_>
        <_>
          3 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 8 -1.</_>
        <_>
          4 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 3 -1.</_>
        <_>
          4 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 1 10 -1.</_>
        <_>
          4 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 1 3 -1.</_>
        <_>
          0 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 4 4 -1.</_>
        <_>
          6 11 2 2 2.</_>
        <_>
          8 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 4 9 -1.</_>
        <_>
          5 7 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 2 2 -1.</_>
        <_>
          1 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 3 -1.</_>
        <_>
          1 2 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 6 4 -1.</_>
        <_>
          3 9 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 12 6 3 -1.</_>
        <_>
          4 13 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 2 18 -1.</_>
        <_>
          8 2 1 9 2.</_>
        <_>
          9 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 6 -1.</_>
        <_>
          2 0 4 3 2.</_>
        <_>
          6 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 4 -1.</_>
        <_>
          4 3 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 2 9 -1.</_>
        <_>
          4 14 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 4 -1.</_>
        <_>
          8 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 3 2 -1.</_>
        <_>
          5 17 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 8 1 -1.</_>
        <_>
          4 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 3 3 -1.</_>
        <_>
          4 16 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 9 12 -1.</_>
        <_>
          0 6 9 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 2 2 -1.</_>
        <_>
          4 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 4 3 3 -1.</_>
        <_>
          4 5 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 2 2 -1.</_>
        <_>
          2 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 4 3 -1.</_>
        <_>
          4 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 2 2 -1.</_>
        <_>
          6 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 3 -1.</_>
        <_>
          3 12 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 10 2 -1.</_>
        <_>
          0 12 5 1 2.</_>
        <_>
          5 13 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 10 4 -1.</_>
        <_>
          5 16 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 8 1 -1.</_>
        <_>
          4 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 6 2 -1.</_>
        <_>
          2 13 3 1 2.</_>
        <_>
          5 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 4 4 -1.</_>
        <_>
          0 12 2 2 2.</_>
        <_>
          2 14 2 2 2.</_></rects>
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
          4 9 1 8 -1.</_>
        <_>
          4 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 1 18 -1.</_>
        <_>
          4 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 8 12 -1.</_>
        <_>
          1 8 8 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 2 2 -1.</_>
        <_>
          3 6 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 15 1 2 -1.</_>
        <_>
          6 15 1 1 2.</_></rects>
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
          9 16 1 2 -1.</_>
        <_>
          9 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 1 3 -1.</_>
        <_>
          2 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 1 2 -1.</_>
        <_>
          0 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 6 -1.</_>
        <_>
          0 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 2 2 -1.</_>
        <_>
          0 14 1 1 2.</_>
        <_>
          1 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 9 3 -1.</_>
        <_>
          0 12 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 7 8 -1.</_>
        <_>
          2 11 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 1 14 -1.</_>
        <_>
          0 13 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 4 14 -1.</_>
        <_>
          6 6 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 2 1 -1.</_>
        <_>
          6 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 2 2 -1.</_>
        <_>
          5 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 8 -1.</_>
        <_>
          7 0 1 4 2.</_>
        <_>
          8 4 1 4 2.</_></rects>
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
          3 8 3 1 -1.</_>
        <_>
          4 9 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 5 3 1 -1.</_>
        <_>
          3 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 2 5 -1.</_>
        <_>
          9 13 1 5 2.</_></rects>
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
          8 15 2 2 -1.</_>
        <_>
          8 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 9 -1.</_>
        <_>
          4 9 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 5 2 -1.</_>
        <_>
          2 7 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 12 -1.</_>
        <_>
          1 3 4 6 2.</_>
        <_>
          5 9 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 6 -1.</_>
        <_>
          7 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 1 4 -1.</_>
        <_>
          2 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 1 6 -1.</_>
        <_>
          9 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 8 2 -1.</_>
        <_>
          3 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 1 8 -1.</_>
        <_>
          9 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 10 6 -1.</_>
        <_>
          0 16 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 2 -1.</_>
        <_>
          4 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 1 3 -1.</_>
        <_>
          1 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 3 3 -1.</_>
        <_>
          4 2 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 1 2 -1.</_>
        <_>
          8 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 7 9 -1.</_>
        <_>
          2 5 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 2 10 -1.</_>
        <_>
          4 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 8 -1.</_>
        <_>
          3 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 2 4 -1.</_>
        <_>
          1 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 1 9 -1.</_>
        <_>
          0 7 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 2 6 -1.</_>
        <_>
          7 7 1 3 2.</_>
        <_>
          8 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 2 2 -1.</_>
        <_>
          7 3 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 6 3 3 -1.</_>
        <_>
          6 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 3 1 -1.</_>
        <_>
          6 8 1 1 3.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
