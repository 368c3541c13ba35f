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
  <stageNum>19</stageNum>
  <stages>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2946482673287392e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 1.6573615372180939e-02</internalNodes>
          <leafValues>
            -4.0388077497482300e-01 6.7277574539184570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -3.2308250665664673e-02</internalNodes>
          <leafValues>
            5.8197009563446045e-01 -3.1410878896713257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -3.9969235658645630e-03</internalNodes>
          <leafValues>
            3.5654592514038086e-01 -4.2418903112411499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -2.3306759074330330e-02</internalNodes>
          <leafValues>
            5.1978754997253418e-01 -2.7234807610511780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -1.9269751384854317e-02</internalNodes>
          <leafValues>
            5.5497944355010986e-01 -1.9730538129806519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -1.7332818359136581e-02</internalNodes>
          <leafValues>
            6.0717791318893433e-01 -1.9524890184402466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -5.0809416919946671e-02</internalNodes>
          <leafValues>
            6.5601980686187744e-01 -1.7117218673229218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 3.1702276319265366e-02</internalNodes>
          <leafValues>
            -1.8008603155612946e-01 5.5768191814422607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -1.4701855368912220e-02</internalNodes>
          <leafValues>
            6.3093030452728271e-01 -1.3448455929756165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.0029502213001251e-02</internalNodes>
          <leafValues>
            -1.3648118078708649e-01 6.3221311569213867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.3070850633084774e-02</internalNodes>
          <leafValues>
            6.0127991437911987e-01 -1.2452720850706100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 1.5791043639183044e-02</internalNodes>
          <leafValues>
            -1.7875196039676666e-01 4.7844889760017395e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.4379723742604256e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 -9.1825060546398163e-02</internalNodes>
          <leafValues>
            6.8817204236984253e-01 -3.6852207779884338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 5.4347123950719833e-02</internalNodes>
          <leafValues>
            -3.4842151403427124e-01 5.6704664230346680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -1.0111784934997559e-01</internalNodes>
          <leafValues>
            6.8308407068252563e-01 -2.0456366240978241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 2.3692333698272705e-01</internalNodes>
          <leafValues>
            -1.5872977674007416e-01 6.8374747037887573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -5.7266779243946075e-02</internalNodes>
          <leafValues>
            5.4120051860809326e-01 -1.7944122850894928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 3.2339524477720261e-02</internalNodes>
          <leafValues>
            -1.8580780923366547e-01 4.3555524945259094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 4.8789046704769135e-02</internalNodes>
          <leafValues>
            -1.5430507063865662e-01 5.6207072734832764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -8.8941364083439112e-04</internalNodes>
          <leafValues>
            -5.6806612014770508e-01 1.3064713776111603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 5.4450344759970903e-04</internalNodes>
          <leafValues>
            1.5698188543319702e-01 -5.2050632238388062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -3.5091117024421692e-02</internalNodes>
          <leafValues>
            3.9451012015342712e-01 -2.0830141007900238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.6486950218677521e-02</internalNodes>
          <leafValues>
            4.3568521738052368e-01 -1.9237035512924194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 2.2973595187067986e-02</internalNodes>
          <leafValues>
            -1.0826088488101959e-01 6.6997998952865601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -6.6913947463035583e-02</internalNodes>
          <leafValues>
            5.7936298847198486e-01 -9.9309735000133514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -2.3218333721160889e-02</internalNodes>
          <leafValues>
            5.3161054849624634e-01 -1.2824913859367371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 1.7844684422016144e-02</internalNodes>
          <leafValues>
            -6.4447171986103058e-02 6.2830978631973267e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.3259146064519882e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 26 -5.1483798772096634e-02</internalNodes>
          <leafValues>
            5.1733332872390747e-01 -3.1040000915527344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 1.2497493997216225e-02</internalNodes>
          <leafValues>
            -2.9769706726074219e-01 4.5238301157951355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 8.5577759891748428e-03</internalNodes>
          <leafValues>
            -3.0031627416610718e-01 4.0331935882568359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -4.7694046050310135e-02</internalNodes>
          <leafValues>
            3.9778435230255127e-01 -2.2755683958530426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 2.7157859876751900e-03</internalNodes>
          <leafValues>
            -2.0292676985263824e-01 4.1011855006217957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -1.6625858843326569e-02</internalNodes>
          <leafValues>
            5.5935937166213989e-01 -1.2764061987400055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.5367259271442890e-02</internalNodes>
          <leafValues>
            -1.3252370059490204e-01 4.1658893227577209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -2.1805364638566971e-02</internalNodes>
          <leafValues>
            5.1319330930709839e-01 -1.0947795957326889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -9.0230464935302734e-02</internalNodes>
          <leafValues>
            4.1365447640419006e-01 -1.6150070726871490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 5.9152305126190186e-02</internalNodes>
          <leafValues>
            -2.1269211173057556e-01 5.0340086221694946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -1.3875503093004227e-02</internalNodes>
          <leafValues>
            5.4145264625549316e-01 -9.8687626421451569e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 3.6403615958988667e-03</internalNodes>
          <leafValues>
            -1.7949940264225006e-01 2.9535660147666931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -6.5941298380494118e-03</internalNodes>
          <leafValues>
            3.5651195049285889e-01 -1.5208518505096436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.7979316413402557e-02</internalNodes>
          <leafValues>
            4.7551590204238892e-01 -1.1520817130804062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 6.2948569655418396e-02</internalNodes>
          <leafValues>
            -9.8552361130714417e-02 5.4920226335525513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -2.4954420514404774e-03</internalNodes>
          <leafValues>
            1.9070051610469818e-01 -2.9002618789672852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.5037351287901402e-02</internalNodes>
          <leafValues>
            -9.1988161206245422e-02 4.8441803455352783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 1.4846841804683208e-02</internalNodes>
          <leafValues>
            -1.6667990386486053e-01 2.7405053377151489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 8.6752057075500488e-01</internalNodes>
          <leafValues>
            -8.9113891124725342e-02 6.0811406373977661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -9.5452722162008286e-03</internalNodes>
          <leafValues>
            -5.8762925863265991e-01 7.9101875424385071e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -9.3130692839622498e-03</internalNodes>
          <leafValues>
            2.8957685828208923e-01 -1.4026896655559540e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>29</maxWeakCount>
      <stageThreshold>-1.3801556974649429e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 47 -2.0705793052911758e-02</internalNodes>
          <leafValues>
            5.7061654329299927e-01 -2.2842639684677124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.3497069478034973e-02</internalNodes>
          <leafValues>
            4.8836916685104370e-01 -2.1906234323978424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 1.3831593096256256e-02</internalNodes>
          <leafValues>
            -1.8719725310802460e-01 4.9188336730003357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.0020252317190170e-02</internalNodes>
          <leafValues>
            5.0513064861297607e-01 -1.2356714904308319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 5.0728201866149902e-02</internalNodes>
          <leafValues>
            -2.2856664657592773e-01 3.3777499198913574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -6.5165892243385315e-02</internalNodes>
          <leafValues>
            6.5779483318328857e-01 -1.0343211144208908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 9.5175895839929581e-03</internalNodes>
          <leafValues>
            -1.3845959305763245e-01 3.7698292732238770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -1.2958799488842487e-02</internalNodes>
          <leafValues>
            4.1980263590812683e-01 -1.7608027160167694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 1.2383139692246914e-03</internalNodes>
          <leafValues>
            -2.1166726946830750e-01 2.8414750099182129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 1.1543092131614685e-01</internalNodes>
          <leafValues>
            -1.0889256000518799e-01 4.1387715935707092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -1.1341290548443794e-02</internalNodes>
          <leafValues>
            3.2908844947814941e-01 -2.4921435117721558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 1.4267270453274250e-03</internalNodes>
          <leafValues>
            1.0791995376348495e-01 -4.4515553116798401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 8.9838448911905289e-03</internalNodes>
          <leafValues>
            7.0958547294139862e-02 -5.5620598793029785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1.0003510862588882e-02</internalNodes>
          <leafValues>
            -8.6440302431583405e-02 5.0209671258926392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 3.0383241176605225e-01</internalNodes>
          <leafValues>
            6.1866782605648041e-02 -7.0262277126312256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 2.3308566305786371e-03</internalNodes>
          <leafValues>
            8.9419059455394745e-02 -4.7562170028686523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -6.5516834147274494e-03</internalNodes>
          <leafValues>
            3.3891049027442932e-01 -1.2794323265552521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 1.4966828748583794e-02</internalNodes>
          <leafValues>
            -1.0696823149919510e-01 4.8288571834564209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -5.0043538212776184e-03</internalNodes>
          <leafValues>
            3.4498551487922668e-01 -1.2064624577760696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -4.5678070187568665e-01</internalNodes>
          <leafValues>
            4.5394253730773926e-01 -1.0264281183481216e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 3.7863827310502529e-03</internalNodes>
          <leafValues>
            -1.2997077405452728e-01 3.8801994919776917e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -4.4169276952743530e-03</internalNodes>
          <leafValues>
            1.7669969797134399e-01 -2.7810016274452209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -2.2257626056671143e-02</internalNodes>
          <leafValues>
            4.0157911181449890e-01 -1.2078534066677094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -5.0493830349296331e-04</internalNodes>
          <leafValues>
            -4.3673571944236755e-01 1.0285066068172455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 1.0824759490787983e-02</internalNodes>
          <leafValues>
            -1.5647852420806885e-01 2.8386792540550232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -9.2720640823245049e-03</internalNodes>
          <leafValues>
            3.1251615285873413e-01 -1.3456690311431885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -3.9883013814687729e-03</internalNodes>
          <leafValues>
            -5.5749833583831787e-01 7.8917093575000763e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 6.0432292520999908e-03</internalNodes>
          <leafValues>
            6.4208917319774628e-02 -5.7002514600753784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -3.4187268465757370e-04</internalNodes>
          <leafValues>
            1.9535307586193085e-01 -1.9726896286010742e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.3193967007100582e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 76 -8.6927935481071472e-02</internalNodes>
          <leafValues>
            5.5663037300109863e-01 -2.5022649765014648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 2.4393420666456223e-02</internalNodes>
          <leafValues>
            -1.8647964298725128e-01 3.6600697040557861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -1.6042329370975494e-02</internalNodes>
          <leafValues>
            4.4121187925338745e-01 -1.4738711714744568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 5.8432020246982574e-02</internalNodes>
          <leafValues>
            -1.8682298064231873e-01 4.6279031038284302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -3.0551793053746223e-02</internalNodes>
          <leafValues>
            4.6779283881187439e-01 -1.2725777924060822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 7.4763342738151550e-02</internalNodes>
          <leafValues>
            -1.8223434686660767e-01 3.7630617618560791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -6.0481518507003784e-02</internalNodes>
          <leafValues>
            4.6513146162033081e-01 -1.1188627034425735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 4.4170618057250977e-03</internalNodes>
          <leafValues>
            7.4005208909511566e-02 -6.3510876893997192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 3.8659034762531519e-03</internalNodes>
          <leafValues>
            6.7848317325115204e-02 -7.4244123697280884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 1.1585215106606483e-02</internalNodes>
          <leafValues>
            -1.0827958583831787e-01 4.6666765213012695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 2.4257475137710571e-01</internalNodes>
          <leafValues>
            -1.0995268821716309e-01 4.5795342326164246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -8.7975449860095978e-02</internalNodes>
          <leafValues>
            -6.6995412111282349e-01 9.8542079329490662e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 3.5704143811017275e-03</internalNodes>
          <leafValues>
            5.7666752487421036e-02 -6.2049525976181030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -3.1765738967806101e-03</internalNodes>
          <leafValues>
            2.0849472284317017e-01 -2.0280896127223969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 3.5618171095848083e-02</internalNodes>
          <leafValues>
            -1.1856525391340256e-01 3.5174649953842163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 4.4522056123241782e-04</internalNodes>
          <leafValues>
            -2.5510749220848083e-01 1.8973478674888611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 -2.6129597425460815e-01</internalNodes>
          <leafValues>
            6.8238836526870728e-01 -7.2989739477634430e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 2.4608308449387550e-03</internalNodes>
          <leafValues>
            7.2266094386577606e-02 -6.8570947647094727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 8.6128665134310722e-03</internalNodes>
          <leafValues>
            -1.4901635050773621e-01 2.7167028188705444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -6.3045686110854149e-03</internalNodes>
          <leafValues>
            2.6260268688201904e-01 -1.4289763569831848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 1.0658010840415955e-02</internalNodes>
          <leafValues>
            7.4616819620132446e-02 -5.8290761709213257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 4.8388130962848663e-02</internalNodes>
          <leafValues>
            -9.9062204360961914e-02 4.3758594989776611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 3.5488402936607599e-03</internalNodes>
          <leafValues>
            8.7104544043540955e-02 -4.9826291203498840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -6.4703650423325598e-05</internalNodes>
          <leafValues>
            1.5386641025543213e-01 -2.3526640236377716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 1.6531677916646004e-02</internalNodes>
          <leafValues>
            -1.3397653400897980e-01 2.8957271575927734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -4.2320679873228073e-02</internalNodes>
          <leafValues>
            3.4192454814910889e-01 -1.2711390852928162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 9.8781548440456390e-03</internalNodes>
          <leafValues>
            -1.8755193054676056e-01 2.5110757350921631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -1.5783733688294888e-03</internalNodes>
          <leafValues>
            -4.8799520730972290e-01 8.3895534276962280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -1.0431579314172268e-02</internalNodes>
          <leafValues>
            3.0798819661140442e-01 -1.3336089253425598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 1.1241754982620478e-03</internalNodes>
          <leafValues>
            8.5970386862754822e-02 -4.4943824410438538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 6.4008594490587711e-03</internalNodes>
          <leafValues>
            -1.0942845791578293e-01 3.6542087793350220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -1.3712113723158836e-02</internalNodes>
          <leafValues>
            3.2017344236373901e-01 -1.5384441614151001e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-1.3123153932392597e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 107 -4.6497799456119537e-02</internalNodes>
          <leafValues>
            6.4981949329376221e-01 -1.7040075361728668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1.3697689771652222e-01</internalNodes>
          <leafValues>
            5.7433962821960449e-01 -1.1930258572101593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 1.6277088224887848e-01</internalNodes>
          <leafValues>
            -1.6761420667171478e-01 4.5211541652679443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 7.0066735148429871e-02</internalNodes>
          <leafValues>
            -8.3509072661399841e-02 6.0545569658279419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -1.6860265750437975e-03</internalNodes>
          <leafValues>
            2.1995079517364502e-01 -2.2494035959243774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 9.4462297856807709e-03</internalNodes>
          <leafValues>
            8.2216016948223114e-02 -5.5471885204315186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 1.7535332590341568e-02</internalNodes>
          <leafValues>
            -1.1113020777702332e-01 4.2243373394012451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 2.2329213097691536e-03</internalNodes>
          <leafValues>
            -2.1327111124992371e-01 2.8287217020988464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -1.0318702552467585e-03</internalNodes>
          <leafValues>
            -5.4675614833831787e-01 1.0506858676671982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -2.0429480820894241e-02</internalNodes>
          <leafValues>
            4.6783205866813660e-01 -1.0338678210973740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 5.0176270306110382e-03</internalNodes>
          <leafValues>
            7.9217143356800079e-02 -5.8955556154251099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -8.8705290108919144e-03</internalNodes>
          <leafValues>
            -6.5402853488922119e-01 6.2877953052520752e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -4.6573779545724392e-03</internalNodes>
          <leafValues>
            3.5755577683448792e-01 -1.2382572889328003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 4.4257083209231496e-04</internalNodes>
          <leafValues>
            1.2235210835933685e-01 -3.6201193928718567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1.5324538573622704e-02</internalNodes>
          <leafValues>
            -7.9942494630813599e-02 4.8353037238121033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.8254064023494720e-02</internalNodes>
          <leafValues>
            3.5618340969085693e-01 -1.1746466159820557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 2.0380198955535889e-02</internalNodes>
          <leafValues>
            7.8390762209892273e-02 -4.5253634452819824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -1.2292217463254929e-02</internalNodes>
          <leafValues>
            -5.9070098400115967e-01 6.4428038895130157e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -3.4770360798574984e-04</internalNodes>
          <leafValues>
            1.7342285811901093e-01 -2.2538143396377563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 2.2283564321696758e-03</internalNodes>
          <leafValues>
            6.7033216357231140e-02 -5.3228360414505005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 1.6969148418866098e-05</internalNodes>
          <leafValues>
            -2.2295083105564117e-01 1.4950093626976013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.0753751732409000e-02</internalNodes>
          <leafValues>
            2.8866669535636902e-01 -1.4027400314807892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -5.6390250101685524e-03</internalNodes>
          <leafValues>
            2.9114869236946106e-01 -1.3907928764820099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 3.1393088400363922e-02</internalNodes>
          <leafValues>
            -1.5773640573024750e-01 2.1814869344234467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 6.9087008014321327e-03</internalNodes>
          <leafValues>
            6.1956226825714111e-02 -5.5975735187530518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 1.4805922284722328e-02</internalNodes>
          <leafValues>
            -7.5328923761844635e-02 4.7694331407546997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -2.4280505254864693e-02</internalNodes>
          <leafValues>
            2.8734308481216431e-01 -1.1368571966886520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 6.6204536706209183e-03</internalNodes>
          <leafValues>
            -1.6497525572776794e-01 3.0481129884719849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 4.4454791350290179e-04</internalNodes>
          <leafValues>
            1.0932531952857971e-01 -3.3291161060333252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 4.8379073268733919e-04</internalNodes>
          <leafValues>
            -1.9526386260986328e-01 1.5787354111671448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 6.5913400612771511e-04</internalNodes>
          <leafValues>
            9.7496770322322845e-02 -3.1264945864677429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.2031484395265579e-02</internalNodes>
          <leafValues>
            2.6475840806961060e-01 -1.2199295312166214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -6.1823241412639618e-03</internalNodes>
          <leafValues>
            2.6623842120170593e-01 -1.5317468345165253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 8.7106358259916306e-03</internalNodes>
          <leafValues>
            -9.7230583429336548e-02 3.8865849375724792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 8.3851795643568039e-03</internalNodes>
          <leafValues>
            5.3680259734392166e-02 -6.9081252813339233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 3.6413660272955894e-03</internalNodes>
          <leafValues>
            6.2896370887756348e-02 -4.8511540889739990e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>43</maxWeakCount>
      <stageThreshold>-1.3005244135856628e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 141 -7.5211986899375916e-02</internalNodes>
          <leafValues>
            4.9149921536445618e-01 -2.3503325879573822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -2.0530745387077332e-02</internalNodes>
          <leafValues>
            6.0161638259887695e-01 -1.2981408834457397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -6.5190903842449188e-03</internalNodes>
          <leafValues>
            1.8358685076236725e-01 -3.0262580513954163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 1.5835221856832504e-02</internalNodes>
          <leafValues>
            -1.0400278121232986e-01 5.6016790866851807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -8.4059080109000206e-03</internalNodes>
          <leafValues>
            -3.7874552607536316e-01 1.3016022741794586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -2.4558490142226219e-02</internalNodes>
          <leafValues>
            5.3825110197067261e-01 -7.9555213451385498e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -1.2235478498041630e-02</internalNodes>
          <leafValues>
            -5.8703935146331787e-01 7.8273609280586243e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 6.5768421627581120e-03</internalNodes>
          <leafValues>
            -1.3598123192787170e-01 3.5096794366836548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 4.5657800510525703e-03</internalNodes>
          <leafValues>
            -1.0188578814268112e-01 3.3078372478485107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -2.6065997779369354e-02</internalNodes>
          <leafValues>
            2.7248054742813110e-01 -1.2545871734619141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -9.1536715626716614e-03</internalNodes>
          <leafValues>
            -4.9412640929222107e-01 7.7546961605548859e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -6.9340862333774567e-02</internalNodes>
          <leafValues>
            -4.6840348839759827e-01 6.6484071314334869e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 7.5250407680869102e-03</internalNodes>
          <leafValues>
            -1.0115288943052292e-01 3.1613403558731079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 1.7215393483638763e-02</internalNodes>
          <leafValues>
            -7.0344857871532440e-02 5.2359187602996826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 4.1304104961454868e-03</internalNodes>
          <leafValues>
            -1.4625640213489532e-01 2.2980256378650665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -7.9774856567382812e-03</internalNodes>
          <leafValues>
            -5.8977961540222168e-01 5.3692240267992020e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 5.3946010302752256e-04</internalNodes>
          <leafValues>
            7.9561196267604828e-02 -4.0076810121536255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -2.1143065532669425e-04</internalNodes>
          <leafValues>
            -2.8485760092735291e-01 1.3099464774131775e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.4654036611318588e-02</internalNodes>
          <leafValues>
            -1.2270891666412354e-01 2.6069283485412598e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 5.0943717360496521e-03</internalNodes>
          <leafValues>
            -1.0022146999835968e-01 3.1017225980758667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 9.6248194575309753e-02</internalNodes>
          <leafValues>
            5.6995913386344910e-02 -5.7856214046478271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -5.6048120313789696e-05</internalNodes>
          <leafValues>
            1.4699243009090424e-01 -2.3021906614303589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -2.3125302791595459e-01</internalNodes>
          <leafValues>
            3.5945689678192139e-01 -9.5615617930889130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 1.4524898491799831e-02</internalNodes>
          <leafValues>
            -7.6919563114643097e-02 5.2008473873138428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 2.6414083549752831e-04</internalNodes>
          <leafValues>
            -1.9960981607437134e-01 1.6567976772785187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -5.0625018775463104e-04</internalNodes>
          <leafValues>
            -3.8994762301445007e-01 8.1077471375465393e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 3.9370269514620304e-03</internalNodes>
          <leafValues>
            -1.4290603995323181e-01 2.1899028122425079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -1.7335396260023117e-02</internalNodes>
          <leafValues>
            4.1358903050422668e-01 -7.3931008577346802e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -5.1585793495178223e-02</internalNodes>
          <leafValues>
            4.2125928401947021e-01 -7.4132658541202545e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 3.6159936338663101e-02</internalNodes>
          <leafValues>
            8.5075795650482178e-02 -4.0443575382232666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -8.3029922097921371e-03</internalNodes>
          <leafValues>
            2.6599469780921936e-01 -1.2042562663555145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 3.3202886581420898e-02</internalNodes>
          <leafValues>
            4.7783453017473221e-02 -7.2498863935470581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 3.1380425207316875e-03</internalNodes>
          <leafValues>
            -1.3813999295234680e-01 2.3440343141555786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 3.4886583685874939e-02</internalNodes>
          <leafValues>
            6.1146814376115799e-02 -5.0408405065536499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 1.9875153899192810e-02</internalNodes>
          <leafValues>
            -8.3147160708904266e-02 4.5812511444091797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -8.6875129491090775e-03</internalNodes>
          <leafValues>
            -5.8083176612854004e-01 5.1576115190982819e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -6.3797752372920513e-03</internalNodes>
          <leafValues>
            2.5234788656234741e-01 -1.1771237105131149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -5.4665615607518703e-05</internalNodes>
          <leafValues>
            1.5820562839508057e-01 -1.8123809993267059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -2.1585484966635704e-02</internalNodes>
          <leafValues>
            -5.6672000885009766e-01 5.7417899370193481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -5.9714121744036674e-03</internalNodes>
          <leafValues>
            -5.8994108438491821e-01 4.2608220130205154e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -2.3932296782732010e-02</internalNodes>
          <leafValues>
            3.9822998642921448e-01 -7.5595580041408539e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.4295829460024834e-02</internalNodes>
          <leafValues>
            -6.9461293518543243e-02 4.1306743025779724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 5.9739714488387108e-03</internalNodes>
          <leafValues>
            -8.9105986058712006e-02 3.1082829833030701e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.3046535812318325e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 180 -8.0504044890403748e-02</internalNodes>
          <leafValues>
            3.5447639226913452e-01 -2.1576513350009918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -1.3621257618069649e-02</internalNodes>
          <leafValues>
            4.4711616635322571e-01 -1.5067774057388306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -7.9407123848795891e-03</internalNodes>
          <leafValues>
            2.6331749558448792e-01 -1.8598385155200958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -1.5337370336055756e-02</internalNodes>
          <leafValues>
            4.3091985583305359e-01 -1.4066252112388611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 3.1292341649532318e-02</internalNodes>
          <leafValues>
            -1.3723172247409821e-01 3.2068657875061035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -6.2101241201162338e-03</internalNodes>
          <leafValues>
            -5.1606351137161255e-01 1.0803347080945969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 8.4485754370689392e-02</internalNodes>
          <leafValues>
            -1.1971057951450348e-01 4.4549551606178284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -6.0706916265189648e-03</internalNodes>
          <leafValues>
            -4.1009986400604248e-01 1.1674673855304718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -1.9770856946706772e-02</internalNodes>
          <leafValues>
            2.7282461524009705e-01 -1.5769708156585693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 4.9322661943733692e-03</internalNodes>
          <leafValues>
            7.5702659785747528e-02 -4.4946742057800293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -1.1849596630781889e-03</internalNodes>
          <leafValues>
            1.5166214108467102e-01 -2.6121366024017334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -1.1447861790657043e-02</internalNodes>
          <leafValues>
            2.7403455972671509e-01 -1.5592320263385773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -7.5714290142059326e-02</internalNodes>
          <leafValues>
            4.5696020126342773e-01 -8.5406117141246796e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -6.8132195156067610e-04</internalNodes>
          <leafValues>
            2.2161738574504852e-01 -1.7342862486839294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -6.7138271406292915e-03</internalNodes>
          <leafValues>
            -5.2186024188995361e-01 5.5581249296665192e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.0133090615272522e-01</internalNodes>
          <leafValues>
            3.2126826047897339e-01 -1.1872529238462448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -5.0824694335460663e-02</internalNodes>
          <leafValues>
            3.6843350529670715e-01 -1.0163175314664841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -1.2962372973561287e-02</internalNodes>
          <leafValues>
            3.1241881847381592e-01 -1.1653576046228409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -5.3348008077591658e-04</internalNodes>
          <leafValues>
            1.5263375639915466e-01 -2.1901099383831024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -4.3925717473030090e-02</internalNodes>
          <leafValues>
            -5.1863706111907959e-01 6.7050583660602570e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 1.5254050493240356e-02</internalNodes>
          <leafValues>
            -1.3086538016796112e-01 2.8253898024559021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -1.2827934697270393e-03</internalNodes>
          <leafValues>
            -4.4339615106582642e-01 7.8794077038764954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 -6.2550440430641174e-02</internalNodes>
          <leafValues>
            4.4959187507629395e-01 -7.2751246392726898e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -3.1176401535049081e-04</internalNodes>
          <leafValues>
            2.2447517514228821e-01 -1.4699804782867432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 9.6042994409799576e-03</internalNodes>
          <leafValues>
            5.3034357726573944e-02 -6.4945477247238159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 7.5208568014204502e-03</internalNodes>
          <leafValues>
            -8.7423115968704224e-02 3.4185007214546204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 1.9084534869762138e-05</internalNodes>
          <leafValues>
            -2.1379420161247253e-01 1.6097140312194824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -2.0186228211969137e-03</internalNodes>
          <leafValues>
            -4.3227630853652954e-01 6.5671831369400024e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -9.7756916657090187e-03</internalNodes>
          <leafValues>
            2.2996878623962402e-01 -1.2243345379829407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 5.8886315673589706e-03</internalNodes>
          <leafValues>
            -1.1124219000339508e-01 3.0724745988845825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 1.0121231898665428e-03</internalNodes>
          <leafValues>
            8.3222121000289917e-02 -3.4579801559448242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 3.0467109754681587e-03</internalNodes>
          <leafValues>
            -1.2097091972827911e-01 2.3665961623191833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -2.6622586301527917e-04</internalNodes>
          <leafValues>
            1.6563613712787628e-01 -1.7011213302612305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 5.8566955849528313e-03</internalNodes>
          <leafValues>
            3.8280345499515533e-02 -7.1028888225555420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 4.6282419934868813e-03</internalNodes>
          <leafValues>
            -1.2520971894264221e-01 2.3084503412246704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 7.4449023231863976e-03</internalNodes>
          <leafValues>
            -9.9845007061958313e-02 3.3594202995300293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -1.6218631571973674e-05</internalNodes>
          <leafValues>
            1.3772805035114288e-01 -2.0243468880653381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 1.5793717466294765e-03</internalNodes>
          <leafValues>
            5.5968213826417923e-02 -4.8969486355781555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -8.1746704876422882e-02</internalNodes>
          <leafValues>
            -5.6749844551086426e-01 4.2703539133071899e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -4.3529499322175980e-02</internalNodes>
          <leafValues>
            -4.8410239815711975e-01 5.3823623806238174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -2.9342062771320343e-03</internalNodes>
          <leafValues>
            -5.1562184095382690e-01 5.2062783390283585e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 3.1518763862550259e-03</internalNodes>
          <leafValues>
            -1.1349572986364365e-01 2.6748174428939819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 1.5015413984656334e-02</internalNodes>
          <leafValues>
            -1.6458450257778168e-01 1.6854928433895111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -1.2434675358235836e-02</internalNodes>
          <leafValues>
            -6.1379313468933105e-01 3.9143282920122147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 3.0678238719701767e-02</internalNodes>
          <leafValues>
            4.0139444172382355e-02 -5.4118031263351440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 2.2492799162864685e-01</internalNodes>
          <leafValues>
            3.7480648607015610e-02 -5.7986986637115479e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.2482762672007084e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 226 5.4061491042375565e-02</internalNodes>
          <leafValues>
            -2.2589020431041718e-01 4.6702453494071960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -1.9489128142595291e-02</internalNodes>
          <leafValues>
            4.6756553649902344e-01 -1.5483193099498749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 1.3504700735211372e-02</internalNodes>
          <leafValues>
            -1.2896473705768585e-01 4.1046768426895142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1.4177326112985611e-02</internalNodes>
          <leafValues>
            4.2115637660026550e-01 -6.4819425344467163e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 1.0243875533342361e-01</internalNodes>
          <leafValues>
            -1.6114169359207153e-01 3.5716500878334045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -4.3558692559599876e-03</internalNodes>
          <leafValues>
            -3.9805731177330017e-01 1.1924200505018234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -3.2599851489067078e-02</internalNodes>
          <leafValues>
            2.3430648446083069e-01 -1.5708006918430328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -5.8010290376842022e-04</internalNodes>
          <leafValues>
            1.4136834442615509e-01 -2.5413179397583008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 6.3602410955354571e-04</internalNodes>
          <leafValues>
            7.7923797070980072e-02 -4.4393256306648254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -2.2779408842325211e-02</internalNodes>
          <leafValues>
            2.7360901236534119e-01 -1.1485452950000763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 9.4150338554754853e-04</internalNodes>
          <leafValues>
            7.2150714695453644e-02 -4.7767955064773560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -5.7693868875503540e-03</internalNodes>
          <leafValues>
            2.0683082938194275e-01 -1.5288679301738739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -1.1054236441850662e-02</internalNodes>
          <leafValues>
            3.5465577244758606e-01 -8.6551375687122345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 9.3265939503908157e-03</internalNodes>
          <leafValues>
            -1.0600898414850235e-01 2.8357774019241333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -9.4346812693402171e-04</internalNodes>
          <leafValues>
            1.9495388865470886e-01 -1.6212831437587738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 4.9033337272703648e-03</internalNodes>
          <leafValues>
            6.6211216151714325e-02 -4.7898843884468079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -1.1218360625207424e-02</internalNodes>
          <leafValues>
            2.9298189282417297e-01 -1.0316007584333420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 5.7075629010796547e-03</internalNodes>
          <leafValues>
            -1.4138609170913696e-01 2.5132825970649719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -5.1747643947601318e-01</internalNodes>
          <leafValues>
            4.2256066203117371e-01 -7.9013407230377197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 2.9648833442479372e-03</internalNodes>
          <leafValues>
            -1.3028417527675629e-01 2.5828999280929565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 -4.5361104421317577e-03</internalNodes>
          <leafValues>
            -5.8570885658264160e-01 5.3493954241275787e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -4.3862045276910067e-04</internalNodes>
          <leafValues>
            1.6779366135597229e-01 -1.8603086471557617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 1.0238981340080500e-03</internalNodes>
          <leafValues>
            7.5274415314197540e-02 -3.6152246594429016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 1.8569742678664625e-05</internalNodes>
          <leafValues>
            -2.0711773633956909e-01 1.2662690877914429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 2.3087719455361366e-03</internalNodes>
          <leafValues>
            -1.1948182433843613e-01 2.3604559898376465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -3.0927192419767380e-02</internalNodes>
          <leafValues>
            4.5248526334762573e-01 -5.5821914225816727e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -1.2869907543063164e-02</internalNodes>
          <leafValues>
            -5.5010712146759033e-01 5.0235096365213394e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 2.0465515553951263e-02</internalNodes>
          <leafValues>
            -7.0133931934833527e-02 4.7388285398483276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 1.8865594267845154e-01</internalNodes>
          <leafValues>
            3.6718003451824188e-02 -8.7105417251586914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -3.2810337841510773e-02</internalNodes>
          <leafValues>
            6.5145289897918701e-01 -5.1169563084840775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 9.6561498939990997e-03</internalNodes>
          <leafValues>
            5.1710184663534164e-02 -6.1247557401657104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 1.3285436434671283e-03</internalNodes>
          <leafValues>
            -1.3848169147968292e-01 1.8556888401508331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 2.2441234439611435e-02</internalNodes>
          <leafValues>
            -5.1793482154607773e-02 5.1236766576766968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 1.9433110952377319e-01</internalNodes>
          <leafValues>
            -8.8836126029491425e-02 3.0888116359710693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -4.2606756091117859e-02</internalNodes>
          <leafValues>
            -5.2384132146835327e-01 5.7104859501123428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 6.1167927924543619e-05</internalNodes>
          <leafValues>
            -1.8478672206401825e-01 1.3691034913063049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -9.5969401299953461e-03</internalNodes>
          <leafValues>
            2.3156522214412689e-01 -1.3466399908065796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -4.4183980207890272e-05</internalNodes>
          <leafValues>
            1.2540026009082794e-01 -2.0024979114532471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 2.1715136244893074e-03</internalNodes>
          <leafValues>
            -1.2714083492755890e-01 1.9375759363174438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 1.6478614415973425e-03</internalNodes>
          <leafValues>
            7.7422946691513062e-02 -3.1625664234161377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -1.7424865291104652e-05</internalNodes>
          <leafValues>
            1.2987050414085388e-01 -1.7812561988830566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.0244173929095268e-02</internalNodes>
          <leafValues>
            3.6727789044380188e-01 -6.5059185028076172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 3.1341258436441422e-03</internalNodes>
          <leafValues>
            5.8268278837203979e-02 -4.0443107485771179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -1.5039935708045959e-02</internalNodes>
          <leafValues>
            1.7432656884193420e-01 -1.4676840603351593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 6.1467052437365055e-03</internalNodes>
          <leafValues>
            -8.8893540203571320e-02 2.8893849253654480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -1.6644478819216602e-05</internalNodes>
          <leafValues>
            1.2999862432479858e-01 -1.9866473972797394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -1.4530184864997864e-01</internalNodes>
          <leafValues>
            -5.6692051887512207e-01 4.3521806597709656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -4.4359089806675911e-03</internalNodes>
          <leafValues>
            2.5684463977813721e-01 -1.0745551437139511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -2.0183864980936050e-02</internalNodes>
          <leafValues>
            3.7058591842651367e-01 -6.4909160137176514e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>55</maxWeakCount>
      <stageThreshold>-1.2171078845858574e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 267 -6.8618565797805786e-02</internalNodes>
          <leafValues>
            3.6066138744354248e-01 -2.0541495084762573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -2.8141010552644730e-02</internalNodes>
          <leafValues>
            4.5171624422073364e-01 -1.2778730690479279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 9.8943915218114853e-03</internalNodes>
          <leafValues>
            3.4495394676923752e-02 -5.5461364984512329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -9.0861972421407700e-03</internalNodes>
          <leafValues>
            2.8810992836952209e-01 -9.4658344984054565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 6.1327321454882622e-03</internalNodes>
          <leafValues>
            -1.6637457907199860e-01 2.1670307219028473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -2.0954406261444092e-01</internalNodes>
          <leafValues>
            3.9975574612617493e-01 -9.0326972305774689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -6.2674330547451973e-04</internalNodes>
          <leafValues>
            1.8349651992321014e-01 -1.9377328455448151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 2.9381673783063889e-02</internalNodes>
          <leafValues>
            -6.3178896903991699e-02 6.4992552995681763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -6.6563202999532223e-03</internalNodes>
          <leafValues>
            -4.9051064252853394e-01 7.4782185256481171e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -2.2091720253229141e-02</internalNodes>
          <leafValues>
            5.2533781528472900e-01 -4.5514065772294998e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 7.2543846908956766e-04</internalNodes>
          <leafValues>
            8.6557671427726746e-02 -3.5511803627014160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -1.0187624953687191e-02</internalNodes>
          <leafValues>
            2.3293246328830719e-01 -1.2331263720989227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -4.2183790355920792e-03</internalNodes>
          <leafValues>
            -4.4142401218414307e-01 6.4758069813251495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -1.0767234489321709e-02</internalNodes>
          <leafValues>
            -4.9086692929267883e-01 5.1782134920358658e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -1.4613352715969086e-01</internalNodes>
          <leafValues>
            -7.0781278610229492e-01 3.6355096846818924e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -2.2841547429561615e-01</internalNodes>
          <leafValues>
            -5.4596590995788574e-01 5.1378846168518066e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -5.7711978442966938e-03</internalNodes>
          <leafValues>
            -4.6714389324188232e-01 5.3779717534780502e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 6.6137947142124176e-03</internalNodes>
          <leafValues>
            5.7756178081035614e-02 -4.7941625118255615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 3.0913418158888817e-03</internalNodes>
          <leafValues>
            -1.0719160735607147e-01 2.5578781962394714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -5.2755279466509819e-03</internalNodes>
          <leafValues>
            1.9781084358692169e-01 -1.5390950441360474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -3.6448601167649031e-04</internalNodes>
          <leafValues>
            1.4018408954143524e-01 -2.0122395455837250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 7.5664450414478779e-03</internalNodes>
          <leafValues>
            6.2130108475685120e-02 -3.7596270442008972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 1.2584349140524864e-02</internalNodes>
          <leafValues>
            -7.7769704163074493e-02 3.5824215412139893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -3.8765177596360445e-03</internalNodes>
          <leafValues>
            2.3700146377086639e-01 -1.0432766377925873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 4.3135983869433403e-03</internalNodes>
          <leafValues>
            -7.9808495938777924e-02 2.8809583187103271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -7.3305003752466291e-05</internalNodes>
          <leafValues>
            1.3810752332210541e-01 -1.7970211803913116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 2.5714913499541581e-04</internalNodes>
          <leafValues>
            1.0302723944187164e-01 -2.3677170276641846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 1.2987566180527210e-02</internalNodes>
          <leafValues>
            -6.8027414381504059e-02 3.4172111749649048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 8.4275342524051666e-03</internalNodes>
          <leafValues>
            -1.0307965427637100e-01 2.4703504145145416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -5.6759901344776154e-03</internalNodes>
          <leafValues>
            -4.5300394296646118e-01 5.8577176183462143e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 1.7022853717207909e-03</internalNodes>
          <leafValues>
            6.5852381289005280e-02 -3.4102573990821838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 -1.1097062379121780e-03</internalNodes>
          <leafValues>
            -2.4670051038265228e-01 9.6072942018508911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 2.2231158800423145e-03</internalNodes>
          <leafValues>
            -9.6707440912723541e-02 2.4683149158954620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 3.9132516831159592e-03</internalNodes>
          <leafValues>
            -1.3623219728469849e-01 1.7685876786708832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 1.2322174385190010e-02</internalNodes>
          <leafValues>
            -1.0064123570919037e-01 2.5431954860687256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 1.2692813761532307e-02</internalNodes>
          <leafValues>
            3.9334323257207870e-02 -6.1730223894119263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 1.1505650728940964e-01</internalNodes>
          <leafValues>
            3.8912385702133179e-02 -5.1057016849517822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -1.0236612521111965e-02</internalNodes>
          <leafValues>
            1.9032709300518036e-01 -1.2072120606899261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 6.7896861582994461e-03</internalNodes>
          <leafValues>
            -1.0541345179080963e-01 2.7374121546745300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 2.3773231077939272e-03</internalNodes>
          <leafValues>
            5.7282157242298126e-02 -4.4587090611457825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 4.2811343446373940e-03</internalNodes>
          <leafValues>
            -1.1420421302318573e-01 2.1324838697910309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -9.9035073071718216e-03</internalNodes>
          <leafValues>
            3.0110281705856323e-01 -1.1961916834115982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -5.2770655602216721e-02</internalNodes>
          <leafValues>
            -6.2404417991638184e-01 4.2609862983226776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 2.6657041162252426e-03</internalNodes>
          <leafValues>
            -1.1639173328876495e-01 2.1260690689086914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -6.2621003016829491e-03</internalNodes>
          <leafValues>
            1.6553023457527161e-01 -1.5002025663852692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 2.9978284612298012e-02</internalNodes>
          <leafValues>
            -6.6941805183887482e-02 4.2750045657157898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -8.8555701076984406e-03</internalNodes>
          <leafValues>
            -4.6640822291374207e-01 5.7350397109985352e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -3.0965942889451981e-02</internalNodes>
          <leafValues>
            2.3293192684650421e-01 -9.9381141364574432e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 2.0154392346739769e-02</internalNodes>
          <leafValues>
            -8.8926851749420166e-02 2.4764212965965271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 2.6025422266684473e-04</internalNodes>
          <leafValues>
            -1.7730101943016052e-01 1.3766244053840637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 4.3666269630193710e-03</internalNodes>
          <leafValues>
            3.1115718185901642e-02 -6.9099140167236328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -5.3360743913799524e-04</internalNodes>
          <leafValues>
            -3.0913382768630981e-01 6.1862826347351074e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 1.2005634605884552e-02</internalNodes>
          <leafValues>
            -6.0387637466192245e-02 3.3350205421447754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -6.8042250350117683e-03</internalNodes>
          <leafValues>
            1.8253211677074432e-01 -1.1123711615800858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.4189190696924925e-03</internalNodes>
          <leafValues>
            1.3448244333267212e-01 -1.7711858451366425e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>71</maxWeakCount>
      <stageThreshold>-1.2597698122262955e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 319 -9.3131691217422485e-02</internalNodes>
          <leafValues>
            4.9857550859451294e-01 -1.4011208713054657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -3.8422465324401855e-02</internalNodes>
          <leafValues>
            3.4982943534851074e-01 -1.4070644974708557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 2.7466618921607733e-03</internalNodes>
          <leafValues>
            -2.0220603048801422e-01 2.1035033464431763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -3.2358628232032061e-04</internalNodes>
          <leafValues>
            1.4703193306922913e-01 -2.2112676501274109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 2.0998522639274597e-02</internalNodes>
          <leafValues>
            -1.2705798447132111e-01 2.4324011802673340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 3.8055081386119127e-03</internalNodes>
          <leafValues>
            8.1556133925914764e-02 -4.1929301619529724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -2.8708625584840775e-02</internalNodes>
          <leafValues>
            3.9255180954933167e-01 -5.4805133491754532e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 2.7268469333648682e-02</internalNodes>
          <leafValues>
            -9.8918125033378601e-02 3.0917954444885254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 -9.9585773423314095e-03</internalNodes>
          <leafValues>
            2.0370410382747650e-01 -1.4494727551937103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -6.3954345881938934e-02</internalNodes>
          <leafValues>
            -6.5564829111099243e-01 3.9444811642169952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 5.1142014563083649e-03</internalNodes>
          <leafValues>
            -1.0451089590787888e-01 2.3134106397628784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -1.9955206662416458e-02</internalNodes>
          <leafValues>
            2.4148945510387421e-01 -1.1464919894933701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 4.7470703721046448e-03</internalNodes>
          <leafValues>
            5.9646595269441605e-02 -4.6240076422691345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -2.9049133881926537e-02</internalNodes>
          <leafValues>
            -4.2850580811500549e-01 5.6092690676450729e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 1.8963963157148100e-05</internalNodes>
          <leafValues>
            -1.9465662539005280e-01 1.2821440398693085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 2.3114217445254326e-02</internalNodes>
          <leafValues>
            -5.5881869047880173e-02 5.2233064174652100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -1.1303974315524101e-02</internalNodes>
          <leafValues>
            2.2637359797954559e-01 -1.0581688582897186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 -9.2380046844482422e-03</internalNodes>
          <leafValues>
            -5.7298123836517334e-01 3.6887027323246002e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 6.9174496456980705e-03</internalNodes>
          <leafValues>
            -9.2091530561447144e-02 2.5511640310287476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -2.3356007877737284e-03</internalNodes>
          <leafValues>
            -3.8538485765457153e-01 6.6606223583221436e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -3.3828811137937009e-04</internalNodes>
          <leafValues>
            1.2837190926074982e-01 -1.7932167649269104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 2.3149108886718750e-01</internalNodes>
          <leafValues>
            4.4863630086183548e-02 -5.0383102893829346e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -2.4259693920612335e-02</internalNodes>
          <leafValues>
            -3.9196372032165527e-01 5.0546642392873764e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -5.0805206410586834e-03</internalNodes>
          <leafValues>
            2.2509491443634033e-01 -1.0486785322427750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 1.7562999855726957e-03</internalNodes>
          <leafValues>
            6.4226604998111725e-02 -3.4852600097656250e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 2.2807805798947811e-03</internalNodes>
          <leafValues>
            -9.5279254019260406e-02 2.1750292181968689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 7.3593407869338989e-03</internalNodes>
          <leafValues>
            5.0469227135181427e-02 -4.7027385234832764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 3.9987422525882721e-02</internalNodes>
          <leafValues>
            3.1837306916713715e-02 -5.3153824806213379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -3.6329835653305054e-02</internalNodes>
          <leafValues>
            -5.7104033231735229e-01 3.3996261656284332e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -2.0489597227424383e-03</internalNodes>
          <leafValues>
            2.3831374943256378e-01 -1.0946312546730042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 -2.5927931070327759e-01</internalNodes>
          <leafValues>
            4.0810772776603699e-01 -5.3045827895402908e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 7.8267324715852737e-03</internalNodes>
          <leafValues>
            -8.5596971213817596e-02 2.4647618830204010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 2.8319128323346376e-03</internalNodes>
          <leafValues>
            -6.4338564872741699e-02 3.5665738582611084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 2.8553674928843975e-03</internalNodes>
          <leafValues>
            5.5109180510044098e-02 -3.8449603319168091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -8.9075779542326927e-03</internalNodes>
          <leafValues>
            -5.2760499715805054e-01 3.5530280321836472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 6.6870432347059250e-03</internalNodes>
          <leafValues>
            -6.7997492849826813e-02 2.9481121897697449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -4.9602678045630455e-03</internalNodes>
          <leafValues>
            1.6117511689662933e-01 -1.4344182610511780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 2.1346770226955414e-03</internalNodes>
          <leafValues>
            -7.9881593585014343e-02 2.6721403002738953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -2.9612877406179905e-03</internalNodes>
          <leafValues>
            2.7710843086242676e-01 -7.4096523225307465e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -7.3486636392772198e-03</internalNodes>
          <leafValues>
            -3.5905876755714417e-01 6.2796287238597870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -9.3038119375705719e-03</internalNodes>
          <leafValues>
            2.3850172758102417e-01 -9.5386177301406860e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -1.6177805140614510e-02</internalNodes>
          <leafValues>
            1.7111966013908386e-01 -1.2967407703399658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 7.4310362339019775e-02</internalNodes>
          <leafValues>
            -6.6618904471397400e-02 3.9516997337341309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 1.7499355599284172e-03</internalNodes>
          <leafValues>
            5.2408829331398010e-02 -3.9205911755561829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -8.4378316998481750e-02</internalNodes>
          <leafValues>
            -6.7896908521652222e-01 2.3881779983639717e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -4.4465577229857445e-03</internalNodes>
          <leafValues>
            1.3108243048191071e-01 -1.3557535409927368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -3.4476135624572635e-04</internalNodes>
          <leafValues>
            9.3480512499809265e-02 -2.0721139013767242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -5.6850682012736797e-03</internalNodes>
          <leafValues>
            2.2784738242626190e-01 -8.2068510353565216e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 2.7967995265498757e-04</internalNodes>
          <leafValues>
            8.4100425243377686e-02 -2.3807145655155182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -3.3039995469152927e-03</internalNodes>
          <leafValues>
            2.5322252511978149e-01 -7.4416980147361755e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -4.3062056647613645e-04</internalNodes>
          <leafValues>
            1.5734753012657166e-01 -1.1086595058441162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 7.1967500261962414e-03</internalNodes>
          <leafValues>
            -1.2799264490604401e-01 1.4633738994598389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 1.5625157952308655e-01</internalNodes>
          <leafValues>
            -7.5237303972244263e-02 2.4838268756866455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -2.6953232008963823e-04</internalNodes>
          <leafValues>
            -1.9809812307357788e-01 9.8675042390823364e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 1.2098488397896290e-02</internalNodes>
          <leafValues>
            -7.5022108852863312e-02 2.7436023950576782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -9.9383257329463959e-03</internalNodes>
          <leafValues>
            2.0054741203784943e-01 -1.0205172747373581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 5.4288478568196297e-03</internalNodes>
          <leafValues>
            4.5788146555423737e-02 -4.2545896768569946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -1.0701632127165794e-03</internalNodes>
          <leafValues>
            -3.1682687997817993e-01 5.4520539939403534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 1.9028664100915194e-03</internalNodes>
          <leafValues>
            5.9758044779300690e-02 -3.2299771904945374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 4.3400526046752930e-03</internalNodes>
          <leafValues>
            -1.0267919301986694e-01 1.7163610458374023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 5.2987072616815567e-02</internalNodes>
          <leafValues>
            3.6602847278118134e-02 -5.7017612457275391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 5.2303569391369820e-03</internalNodes>
          <leafValues>
            -1.0481774061918259e-01 1.8151712417602539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 1.7960644981940277e-05</internalNodes>
          <leafValues>
            -1.7815463244915009e-01 1.0811997205018997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -3.6359351361170411e-04</internalNodes>
          <leafValues>
            -2.6711580157279968e-01 6.2891103327274323e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 4.2196968570351601e-03</internalNodes>
          <leafValues>
            -8.0134034156799316e-02 2.1113604307174683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 3.1100509688258171e-02</internalNodes>
          <leafValues>
            3.4779861569404602e-02 -5.1419949531555176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -9.1938525438308716e-03</internalNodes>
          <leafValues>
            2.4955424666404724e-01 -8.3447366952896118e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -5.9350151568651199e-02</internalNodes>
          <leafValues>
            -5.7425022125244141e-01 2.8476810082793236e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 1.2751207686960697e-03</internalNodes>
          <leafValues>
            -6.8324148654937744e-02 2.7197995781898499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 2.3052520118653774e-03</internalNodes>
          <leafValues>
            -1.0994645208120346e-01 1.9963952898979187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 8.2764606922864914e-03</internalNodes>
          <leafValues>
            8.8454872369766235e-02 -2.0596516132354736e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>78</maxWeakCount>
      <stageThreshold>-1.2459424883127213e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 385 -6.2875556945800781e-01</internalNodes>
          <leafValues>
            5.4982078075408936e-01 -1.1612414568662643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.8583144992589951e-02</internalNodes>
          <leafValues>
            3.1382337212562561e-01 -1.6339552402496338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -1.8552911933511496e-03</internalNodes>
          <leafValues>
            1.9223622977733612e-01 -2.2260138392448425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 1.8401915207505226e-02</internalNodes>
          <leafValues>
            -8.2795321941375732e-02 3.7332773208618164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 1.9620288163423538e-02</internalNodes>
          <leafValues>
            -4.6689104288816452e-02 4.1918352246284485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 6.0898048104718328e-05</internalNodes>
          <leafValues>
            -2.1810424327850342e-01 1.1949560791254044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -1.4748865738511086e-02</internalNodes>
          <leafValues>
            3.0231508612632751e-01 -8.3342209458351135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -4.2675901204347610e-02</internalNodes>
          <leafValues>
            -6.4574563503265381e-01 5.5821619927883148e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 5.0103757530450821e-03</internalNodes>
          <leafValues>
            -1.5959233045578003e-01 1.4052860438823700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -5.6105181574821472e-03</internalNodes>
          <leafValues>
            -4.1125085949897766e-01 6.6962637007236481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -2.1757862996309996e-03</internalNodes>
          <leafValues>
            2.4622189998626709e-01 -9.1833524405956268e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -7.6751448214054108e-03</internalNodes>
          <leafValues>
            2.4056227505207062e-01 -9.8484866321086884e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 7.4738571420311928e-03</internalNodes>
          <leafValues>
            -9.3709222972393036e-02 2.5776994228363037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 9.1137029230594635e-03</internalNodes>
          <leafValues>
            4.2134810239076614e-02 -5.0228208303451538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 3.7094587460160255e-03</internalNodes>
          <leafValues>
            -1.0040065646171570e-01 2.1693167090415955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 6.4387139864265919e-03</internalNodes>
          <leafValues>
            -8.6255647242069244e-02 2.2968980669975281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 3.1289395410567522e-03</internalNodes>
          <leafValues>
            -1.2239784002304077e-01 1.9614174962043762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -3.1201469898223877e-01</internalNodes>
          <leafValues>
            4.9102070927619934e-01 -4.2703069746494293e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 4.6188697218894958e-02</internalNodes>
          <leafValues>
            -1.3179589807987213e-01 1.8149474263191223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 3.5423290682956576e-05</internalNodes>
          <leafValues>
            -2.3595909774303436e-01 1.1809464544057846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 -4.6037515858188272e-04</internalNodes>
          <leafValues>
            -2.9751887917518616e-01 8.8275037705898285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 3.7605574470944703e-04</internalNodes>
          <leafValues>
            8.2764238119125366e-02 -3.0260610580444336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 1.1512326076626778e-02</internalNodes>
          <leafValues>
            3.6773465573787689e-02 -4.9917554855346680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -9.2889852821826935e-03</internalNodes>
          <leafValues>
            -2.3417355120182037e-01 8.1993147730827332e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -4.3802283704280853e-02</internalNodes>
          <leafValues>
            -6.3533478975296021e-01 3.0050536617636681e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 1.0760920122265816e-03</internalNodes>
          <leafValues>
            -1.1373566091060638e-01 1.7300841212272644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 1.5492790937423706e-01</internalNodes>
          <leafValues>
            3.9744492620229721e-02 -5.6005966663360596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -2.8691190527752042e-04</internalNodes>
          <leafValues>
            1.1680560559034348e-01 -1.7726831138134003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 2.9185920953750610e-02</internalNodes>
          <leafValues>
            6.0586452484130859e-02 -3.3249169588088989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 5.9660137630999088e-03</internalNodes>
          <leafValues>
            -7.7307917177677155e-02 2.4842631816864014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -3.5124238580465317e-02</internalNodes>
          <leafValues>
            -4.7933524847030640e-01 4.4070325791835785e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 6.7068370990455151e-03</internalNodes>
          <leafValues>
            -7.6400920748710632e-02 2.8114509582519531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -1.4844089746475220e-03</internalNodes>
          <leafValues>
            1.8480563163757324e-01 -1.2284079939126968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -1.8786400556564331e-01</internalNodes>
          <leafValues>
            2.5994959473609924e-01 -7.8792296350002289e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -6.1961429310031235e-05</internalNodes>
          <leafValues>
            1.1756960302591324e-01 -1.6896897554397583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.5806883573532104e-02</internalNodes>
          <leafValues>
            -6.7544192075729370e-02 3.2779917120933533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -3.2025843858718872e-02</internalNodes>
          <leafValues>
            5.4110395908355713e-01 -3.1401433050632477e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -5.8126067742705345e-03</internalNodes>
          <leafValues>
            -5.5302238464355469e-01 3.8443230092525482e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 1.7229546792805195e-03</internalNodes>
          <leafValues>
            -1.0938487946987152e-01 1.8032100796699524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 7.9979579895734787e-03</internalNodes>
          <leafValues>
            -8.6331300437450409e-02 2.5865969061851501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -2.0931917242705822e-03</internalNodes>
          <leafValues>
            -3.7663236260414124e-01 5.8450039476156235e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 1.2920232489705086e-02</internalNodes>
          <leafValues>
            -8.4145821630954742e-02 2.6267817616462708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 1.2450209818780422e-02</internalNodes>
          <leafValues>
            -7.9393446445465088e-02 2.4889101088047028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -2.1305679183569737e-05</internalNodes>
          <leafValues>
            1.3463191688060760e-01 -1.8047210574150085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 7.3227286338806152e-04</internalNodes>
          <leafValues>
            6.2183525413274765e-02 -3.2425302267074585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -5.5374600924551487e-03</internalNodes>
          <leafValues>
            -3.7830391526222229e-01 4.7012463212013245e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -1.2980262981727719e-03</internalNodes>
          <leafValues>
            1.9499935209751129e-01 -9.7206786274909973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 -2.4449866265058517e-02</internalNodes>
          <leafValues>
            -8.5131675004959106e-01 2.5499450042843819e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -7.5875963084399700e-03</internalNodes>
          <leafValues>
            2.9207918047904968e-01 -6.6046059131622314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -3.5829464904963970e-03</internalNodes>
          <leafValues>
            -3.7146764993667603e-01 4.8553977161645889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 1.0086724907159805e-01</internalNodes>
          <leafValues>
            4.0721554309129715e-02 -4.1374537348747253e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 2.6480834931135178e-03</internalNodes>
          <leafValues>
            6.2863990664482117e-02 -2.5553700327873230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -1.1312790215015411e-02</internalNodes>
          <leafValues>
            2.9286405444145203e-01 -5.7731296867132187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 7.6096700504422188e-03</internalNodes>
          <leafValues>
            -8.2399383187294006e-02 2.3180665075778961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -5.7124588638544083e-03</internalNodes>
          <leafValues>
            -4.6188777685165405e-01 3.8626842200756073e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -1.0428036749362946e-01</internalNodes>
          <leafValues>
            -4.3402099609375000e-01 4.0066447108983994e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 1.3415857683867216e-03</internalNodes>
          <leafValues>
            -9.7806565463542938e-02 1.8120345473289490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -4.1531426832079887e-03</internalNodes>
          <leafValues>
            2.1424919366836548e-01 -7.6748609542846680e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -1.9852785044349730e-05</internalNodes>
          <leafValues>
            1.2608711421489716e-01 -1.5032066404819489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -1.7612126612220891e-05</internalNodes>
          <leafValues>
            1.0061131417751312e-01 -1.7075657844543457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -2.7147112414240837e-03</internalNodes>
          <leafValues>
            1.3157379627227783e-01 -1.2847822904586792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -2.0343763753771782e-03</internalNodes>
          <leafValues>
            -5.7217234373092651e-01 2.8890712186694145e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 -2.8793649747967720e-02</internalNodes>
          <leafValues>
            -8.2521015405654907e-01 1.6332726925611496e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 4.1820153594017029e-02</internalNodes>
          <leafValues>
            -3.5124331712722778e-02 5.2304780483245850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 -4.2967092245817184e-02</internalNodes>
          <leafValues>
            -6.1989319324493408e-01 2.9550166800618172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -1.2849034741520882e-02</internalNodes>
          <leafValues>
            -7.6102495193481445e-01 1.7148949205875397e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 4.4896756298840046e-03</internalNodes>
          <leafValues>
            -8.2373432815074921e-02 2.0566530525684357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -4.6319462126120925e-04</internalNodes>
          <leafValues>
            -2.1933616697788239e-01 8.0415368080139160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 1.4988565817475319e-03</internalNodes>
          <leafValues>
            -9.0077862143516541e-02 1.9152273237705231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 2.0891822714474984e-05</internalNodes>
          <leafValues>
            -1.7301672697067261e-01 1.1353933066129684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -2.3253271356225014e-03</internalNodes>
          <leafValues>
            1.9102290272712708e-01 -1.0898925364017487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 1.0546422004699707e-01</internalNodes>
          <leafValues>
            3.7635896354913712e-02 -4.7423294186592102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -7.1344107389450073e-02</internalNodes>
          <leafValues>
            -2.7942135930061340e-01 6.6929720342159271e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -1.0180374607443810e-02</internalNodes>
          <leafValues>
            2.1697172522544861e-01 -8.4083147346973419e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 1.2124806642532349e-02</internalNodes>
          <leafValues>
            -8.8263742625713348e-02 2.0281109213829041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 2.7737198397517204e-03</internalNodes>
          <leafValues>
            -1.0642223805189133e-01 1.7255048453807831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 1.0100232437252998e-02</internalNodes>
          <leafValues>
            2.8366740792989731e-02 -5.8340293169021606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 4.2464728467166424e-03</internalNodes>
          <leafValues>
            3.3916961401700974e-02 -4.5590373873710632e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>78</maxWeakCount>
      <stageThreshold>-1.0944542828947306e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 456 -1.7139637470245361e-01</internalNodes>
          <leafValues>
            4.7147846221923828e-01 -1.2893982231616974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -9.2652263119816780e-03</internalNodes>
          <leafValues>
            4.5168334245681763e-01 -9.3323580920696259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 7.6771834865212440e-03</internalNodes>
          <leafValues>
            -1.7191393673419952e-01 1.6104707121849060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 4.6174800954759121e-03</internalNodes>
          <leafValues>
            7.2579301893711090e-02 -3.7464192509651184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -1.7654611729085445e-03</internalNodes>
          <leafValues>
            2.7182027697563171e-01 -7.4223637580871582e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -7.7646095305681229e-03</internalNodes>
          <leafValues>
            1.8071782588958740e-01 -1.4824143052101135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 9.4913310022093356e-05</internalNodes>
          <leafValues>
            -1.8276304006576538e-01 1.2879535555839539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -1.7129953950643539e-02</internalNodes>
          <leafValues>
            3.0937391519546509e-01 -6.9445013999938965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -5.7820665836334229e-01</internalNodes>
          <leafValues>
            3.2037347555160522e-01 -6.3356533646583557e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 -1.4330454170703888e-02</internalNodes>
          <leafValues>
            1.6934069991111755e-01 -1.5805427730083466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -1.0515240952372551e-02</internalNodes>
          <leafValues>
            -5.7365804910659790e-01 3.2344289124011993e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 4.3720440007746220e-03</internalNodes>
          <leafValues>
            -9.2298164963722229e-02 2.3103652894496918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 6.7522209137678146e-03</internalNodes>
          <leafValues>
            -9.7912833094596863e-02 2.9456055164337158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -5.6915439199656248e-04</internalNodes>
          <leafValues>
            -3.3342018723487854e-01 7.0476137101650238e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 5.6144723203033209e-04</internalNodes>
          <leafValues>
            7.7338546514511108e-02 -2.8844329714775085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -2.9717830475419760e-03</internalNodes>
          <leafValues>
            2.8645160794258118e-01 -6.6764876246452332e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -8.6915143765509129e-04</internalNodes>
          <leafValues>
            9.3931935727596283e-02 -2.1856370568275452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 2.9776703566312790e-02</internalNodes>
          <leafValues>
            7.8400887548923492e-02 -2.8556349873542786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 2.0542270503938198e-03</internalNodes>
          <leafValues>
            -1.0419050604104996e-01 2.0667886734008789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 3.4946352243423462e-03</internalNodes>
          <leafValues>
            -1.1067060381174088e-01 1.9031408429145813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 1.0376605391502380e-01</internalNodes>
          <leafValues>
            7.8118138015270233e-02 -2.5823414325714111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -5.6456308811903000e-04</internalNodes>
          <leafValues>
            1.5411885082721710e-01 -1.2325871735811234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 1.6567135229706764e-02</internalNodes>
          <leafValues>
            7.1093715727329254e-02 -2.6529192924499512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 1.9665952771902084e-02</internalNodes>
          <leafValues>
            -1.3701809942722321e-01 1.3867399096488953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 5.3638905286788940e-02</internalNodes>
          <leafValues>
            -4.4278271496295929e-02 6.1108827590942383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 -1.9252716447226703e-04</internalNodes>
          <leafValues>
            1.4352355897426605e-01 -1.3621366024017334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 6.6788159310817719e-03</internalNodes>
          <leafValues>
            2.7041640132665634e-02 -7.6196801662445068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 1.4689000323414803e-02</internalNodes>
          <leafValues>
            -6.6828519105911255e-02 2.9383668303489685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 2.9475828632712364e-03</internalNodes>
          <leafValues>
            5.7483244687318802e-02 -3.9455145597457886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -3.2394030131399632e-03</internalNodes>
          <leafValues>
            1.9673675298690796e-01 -8.6599051952362061e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -8.1825582310557365e-04</internalNodes>
          <leafValues>
            -2.9175463318824768e-01 6.4156763255596161e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -8.0239996314048767e-02</internalNodes>
          <leafValues>
            -6.0857439041137695e-01 2.7093674987554550e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 7.8638242557644844e-03</internalNodes>
          <leafValues>
            2.5212343782186508e-02 -5.5808681249618530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -4.1863899677991867e-03</internalNodes>
          <leafValues>
            1.8076023459434509e-01 -9.6704356372356415e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -5.1047345623373985e-03</internalNodes>
          <leafValues>
            2.5901606678962708e-01 -6.6834203898906708e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -2.1232279017567635e-02</internalNodes>
          <leafValues>
            -6.8338459730148315e-01 2.6412414386868477e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 6.1135124415159225e-03</internalNodes>
          <leafValues>
            -7.0435926318168640e-02 2.5640559196472168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -5.7813376188278198e-03</internalNodes>
          <leafValues>
            1.7305015027523041e-01 -1.0021851956844330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 1.3951576547697186e-03</internalNodes>
          <leafValues>
            4.8245579004287720e-02 -3.1462651491165161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 6.1935782432556152e-03</internalNodes>
          <leafValues>
            3.9862625300884247e-02 -3.7989440560340881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 -1.9807568751275539e-03</internalNodes>
          <leafValues>
            1.7432360351085663e-01 -1.0077335685491562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 3.4734159708023071e-03</internalNodes>
          <leafValues>
            -7.7588982880115509e-02 2.0978246629238129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -6.3311606645584106e-03</internalNodes>
          <leafValues>
            1.8418978154659271e-01 -9.6032515168190002e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -6.9718505255877972e-04</internalNodes>
          <leafValues>
            1.4427942037582397e-01 -1.1762186884880066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -7.5703710317611694e-02</internalNodes>
          <leafValues>
            -3.0381405353546143e-01 6.4848557114601135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -4.3321112170815468e-03</internalNodes>
          <leafValues>
            -4.1943147778511047e-01 3.5256281495094299e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 3.6112722009420395e-03</internalNodes>
          <leafValues>
            -9.7373709082603455e-02 1.6626308858394623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 9.0822540223598480e-03</internalNodes>
          <leafValues>
            4.3886702507734299e-02 -3.9114850759506226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 1.0359432548284531e-02</internalNodes>
          <leafValues>
            -8.8653780519962311e-02 1.9266276061534882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 4.4509368017315865e-03</internalNodes>
          <leafValues>
            3.6740515381097794e-02 -4.7311007976531982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 4.1188811883330345e-03</internalNodes>
          <leafValues>
            -1.1790256947278976e-01 1.3624969124794006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -1.9147675629938021e-05</internalNodes>
          <leafValues>
            1.0685015469789505e-01 -1.6188427805900574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 1.2401270214468241e-03</internalNodes>
          <leafValues>
            -9.8724402487277985e-02 1.6507184505462646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 2.1991452202200890e-02</internalNodes>
          <leafValues>
            6.0815654695034027e-02 -2.8085216879844666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -3.6906485911458731e-04</internalNodes>
          <leafValues>
            1.3760058581829071e-01 -1.1671061068773270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 3.1780274584889412e-03</internalNodes>
          <leafValues>
            -9.4412468373775482e-02 1.7741857469081879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 -1.9543431699275970e-02</internalNodes>
          <leafValues>
            -7.1679109334945679e-01 2.6866672560572624e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 2.4385634809732437e-02</internalNodes>
          <leafValues>
            1.7992248758673668e-02 -6.6512179374694824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -7.7228476293385029e-03</internalNodes>
          <leafValues>
            -4.0303197503089905e-01 3.4133285284042358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 4.7919666394591331e-03</internalNodes>
          <leafValues>
            -6.6467069089412689e-02 2.3832763731479645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 -3.2748568337410688e-03</internalNodes>
          <leafValues>
            2.0895582437515259e-01 -1.1032388359308243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -7.7777758240699768e-02</internalNodes>
          <leafValues>
            -4.9432343244552612e-01 3.1668428331613541e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 3.9645880460739136e-03</internalNodes>
          <leafValues>
            2.8061335906386375e-02 -5.1759773492813110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -2.2032234119251370e-04</internalNodes>
          <leafValues>
            8.5491150617599487e-02 -1.7341779172420502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -2.1326174028217793e-03</internalNodes>
          <leafValues>
            2.0726810395717621e-01 -7.5693473219871521e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -2.7600806206464767e-02</internalNodes>
          <leafValues>
            -8.3700472116470337e-01 1.9881619140505791e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 1.2097782455384731e-03</internalNodes>
          <leafValues>
            -8.6386367678642273e-02 1.6659830510616302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 7.2791436687111855e-03</internalNodes>
          <leafValues>
            -7.2571799159049988e-02 2.0885178446769714e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -1.2190716713666916e-01</internalNodes>
          <leafValues>
            -6.3585036993026733e-01 2.8510650619864464e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 7.6764146797358990e-05</internalNodes>
          <leafValues>
            -1.5311774611473083e-01 1.0017762333154678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 2.6118219830095768e-04</internalNodes>
          <leafValues>
            6.8298332393169403e-02 -2.1734116971492767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -1.9792185048572719e-04</internalNodes>
          <leafValues>
            -1.9214807450771332e-01 7.4762351810932159e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 -4.3817888945341110e-03</internalNodes>
          <leafValues>
            2.1410077810287476e-01 -6.9772236049175262e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -2.2294900845736265e-03</internalNodes>
          <leafValues>
            1.4874103665351868e-01 -9.8209127783775330e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 2.2789263725280762e-01</internalNodes>
          <leafValues>
            -2.4745974689722061e-02 6.4138936996459961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 8.1762373447418213e-03</internalNodes>
          <leafValues>
            2.4171324446797371e-02 -7.3092091083526611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 3.1370218843221664e-02</internalNodes>
          <leafValues>
            3.7416968494653702e-02 -3.4215590357780457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -2.9968395829200745e-02</internalNodes>
          <leafValues>
            -3.6362972855567932e-01 3.7752911448478699e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>94</maxWeakCount>
      <stageThreshold>-1.1767506487667561e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 527 1.0366404056549072e-01</internalNodes>
          <leafValues>
            -1.7149220407009125e-01 3.5375192761421204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 -1.0665472596883774e-02</internalNodes>
          <leafValues>
            3.7465548515319824e-01 -1.1633921414613724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -1.7003547400236130e-03</internalNodes>
          <leafValues>
            1.8584197759628296e-01 -1.5926237404346466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -5.0442982465028763e-03</internalNodes>
          <leafValues>
            3.3793962001800537e-01 -5.6399866938591003e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -6.3548889011144638e-03</internalNodes>
          <leafValues>
            -2.7446669340133667e-01 6.3402302563190460e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 1.8926080083474517e-03</internalNodes>
          <leafValues>
            7.1383707225322723e-02 -3.2866048812866211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -1.2019287794828415e-02</internalNodes>
          <leafValues>
            3.0165594816207886e-01 -5.8888483792543411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -1.9384965300559998e-01</internalNodes>
          <leafValues>
            3.7352403998374939e-01 -6.8968877196311951e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -8.1086475402116776e-03</internalNodes>
          <leafValues>
            2.9120063781738281e-01 -7.9251743853092194e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 1.6181476414203644e-02</internalNodes>
          <leafValues>
            -8.4487959742546082e-02 2.4156603217124939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 5.8830631896853447e-03</internalNodes>
          <leafValues>
            -1.1227095872163773e-01 2.0353248715400696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -4.2617381550371647e-03</internalNodes>
          <leafValues>
            -3.9392715692520142e-01 4.5102395117282867e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 5.0908220000565052e-03</internalNodes>
          <leafValues>
            -1.0139060765504837e-01 2.0703232288360596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -3.8006811519153416e-04</internalNodes>
          <leafValues>
            -2.7583208680152893e-01 7.8894317150115967e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -2.0069310266990215e-05</internalNodes>
          <leafValues>
            1.1153096705675125e-01 -1.7010727524757385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 5.2358414977788925e-03</internalNodes>
          <leafValues>
            -6.5244339406490326e-02 2.6591175794601440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 4.6202359953895211e-04</internalNodes>
          <leafValues>
            7.0105269551277161e-02 -2.8019776940345764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 2.7777177747339010e-03</internalNodes>
          <leafValues>
            -1.0109882056713104e-01 1.9366665184497833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -2.8873141855001450e-04</internalNodes>
          <leafValues>
            1.6145804524421692e-01 -1.3427990674972534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -5.1217210292816162e-01</internalNodes>
          <leafValues>
            2.5761106610298157e-01 -9.6673920750617981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 1.5960400560288690e-05</internalNodes>
          <leafValues>
            -1.8212859332561493e-01 1.1095997691154480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 9.3850996345281601e-03</internalNodes>
          <leafValues>
            4.7939158976078033e-02 -3.9473912119865417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -1.4199836179614067e-02</internalNodes>
          <leafValues>
            -4.0467360615730286e-01 4.3849375098943710e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -1.9458688795566559e-02</internalNodes>
          <leafValues>
            1.6100159287452698e-01 -1.1044826358556747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 1.1288816109299660e-02</internalNodes>
          <leafValues>
            -6.9158680737018585e-02 2.5355783104896545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -1.2022197246551514e-02</internalNodes>
          <leafValues>
            3.0631595849990845e-01 -5.2587877959012985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 -4.9988180398941040e-03</internalNodes>
          <leafValues>
            -4.3940395116806030e-01 3.9214991033077240e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -5.0033843144774437e-03</internalNodes>
          <leafValues>
            1.7857998609542847e-01 -1.0839734226465225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -2.0181447325740010e-05</internalNodes>
          <leafValues>
            1.1685173958539963e-01 -1.5558280050754547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 2.7374543249607086e-02</internalNodes>
          <leafValues>
            -6.8547852337360382e-02 2.6472234725952148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 2.9446925036609173e-03</internalNodes>
          <leafValues>
            5.7219114154577255e-02 -3.5209706425666809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -2.8420921415090561e-02</internalNodes>
          <leafValues>
            3.2924705743789673e-01 -5.3708583116531372e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 2.6397116016596556e-03</internalNodes>
          <leafValues>
            -9.8740831017494202e-02 1.6684463620185852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 3.1869214028120041e-02</internalNodes>
          <leafValues>
            2.6620915159583092e-02 -6.0721236467361450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -1.2503512203693390e-02</internalNodes>
          <leafValues>
            2.1235454082489014e-01 -8.8590428233146667e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -7.5739264488220215e-02</internalNodes>
          <leafValues>
            -6.9897425174713135e-01 2.5765301659703255e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -4.4290977530181408e-03</internalNodes>
          <leafValues>
            2.6289924979209900e-01 -6.5111957490444183e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 1.3726397883147001e-03</internalNodes>
          <leafValues>
            5.0533898174762726e-02 -3.4110397100448608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 8.2159750163555145e-03</internalNodes>
          <leafValues>
            -7.4015997350215912e-02 2.2250995039939880e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -1.2931770179420710e-03</internalNodes>
          <leafValues>
            1.3410225510597229e-01 -1.4913855493068695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -3.6824890412390232e-04</internalNodes>
          <leafValues>
            1.0045652091503143e-01 -1.8326914310455322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 1.8831808120012283e-02</internalNodes>
          <leafValues>
            4.9549248069524765e-02 -3.2609471678733826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 5.9824623167514801e-03</internalNodes>
          <leafValues>
            -8.9960157871246338e-02 2.1094159781932831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 3.1595112523064017e-04</internalNodes>
          <leafValues>
            -1.2463837862014771e-01 1.3244408369064331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -3.6341175436973572e-03</internalNodes>
          <leafValues>
            1.9430285692214966e-01 -8.6875967681407928e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 2.8488097712397575e-02</internalNodes>
          <leafValues>
            3.0516779050230980e-02 -5.2596169710159302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 1.8204390071332455e-03</internalNodes>
          <leafValues>
            4.8483721911907196e-02 -3.1766328215599060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -2.1689238492399454e-03</internalNodes>
          <leafValues>
            2.0125542581081390e-01 -8.6330257356166840e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -1.3863847125321627e-03</internalNodes>
          <leafValues>
            1.8992808461189270e-01 -8.6333997547626495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -3.0706584220752120e-04</internalNodes>
          <leafValues>
            1.2519246339797974e-01 -1.4104674756526947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 7.7700102701783180e-03</internalNodes>
          <leafValues>
            -7.1553274989128113e-02 2.4458810687065125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -3.5420492291450500e-02</internalNodes>
          <leafValues>
            -5.0578576326370239e-01 3.8339331746101379e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 1.4526280574500561e-03</internalNodes>
          <leafValues>
            3.9590768516063690e-02 -3.6516436934471130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -1.5657752752304077e-01</internalNodes>
          <leafValues>
            -4.0900662541389465e-01 3.5134218633174896e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 9.0881809592247009e-02</internalNodes>
          <leafValues>
            2.0729839801788330e-02 -6.3455688953399658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 4.6434169635176659e-03</internalNodes>
          <leafValues>
            3.3895004540681839e-02 -3.8565638661384583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -2.6631779968738556e-02</internalNodes>
          <leafValues>
            -9.5552104711532593e-01 1.4141457155346870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 6.3429428264498711e-03</internalNodes>
          <leafValues>
            1.9532518461346626e-02 -5.5374979972839355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -1.0117765516042709e-02</internalNodes>
          <leafValues>
            3.8194763660430908e-01 -3.7236742675304413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 -1.7535793781280518e-01</internalNodes>
          <leafValues>
            4.9360591173171997e-01 -2.9149839654564857e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -8.2821939140558243e-03</internalNodes>
          <leafValues>
            1.7513737082481384e-01 -9.0252615511417389e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -9.4738020561635494e-04</internalNodes>
          <leafValues>
            -1.8888744711875916e-01 7.7627010643482208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 1.4867497608065605e-02</internalNodes>
          <leafValues>
            -5.2025422453880310e-02 3.0720341205596924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 1.0277301073074341e-02</internalNodes>
          <leafValues>
            1.8084352836012840e-02 -7.5652647018432617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -4.1583985090255737e-02</internalNodes>
          <leafValues>
            -7.8156894445419312e-01 1.2891886755824089e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 2.1842117421329021e-03</internalNodes>
          <leafValues>
            -4.5066274702548981e-02 3.1953239440917969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 8.9013850083574653e-04</internalNodes>
          <leafValues>
            -1.1303387582302094e-01 1.4145576953887939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -1.4652449171990156e-03</internalNodes>
          <leafValues>
            8.4355965256690979e-02 -2.0538033545017242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 8.4056463092565536e-03</internalNodes>
          <leafValues>
            -9.4595149159431458e-02 1.9190905988216400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -4.0569226257503033e-03</internalNodes>
          <leafValues>
            2.3164014518260956e-01 -7.0362530648708344e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 5.2232360467314720e-03</internalNodes>
          <leafValues>
            1.0287939012050629e-01 -1.6255104541778564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 3.9467639289796352e-03</internalNodes>
          <leafValues>
            -7.4227221310138702e-02 2.5070831179618835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -2.3828645050525665e-01</internalNodes>
          <leafValues>
            3.1531131267547607e-01 -4.8771183937788010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 1.0771568864583969e-02</internalNodes>
          <leafValues>
            -6.6073827445507050e-02 2.4240289628505707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 5.2582384087145329e-03</internalNodes>
          <leafValues>
            3.2033924013376236e-02 -4.6872875094413757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -3.9296559989452362e-02</internalNodes>
          <leafValues>
            -3.8053002953529358e-01 3.6895070225000381e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 1.7319393809884787e-03</internalNodes>
          <leafValues>
            2.6523703709244728e-02 -4.7736996412277222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -1.6637612134218216e-02</internalNodes>
          <leafValues>
            -6.4501333236694336e-01 1.9868323579430580e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 -9.4930514693260193e-02</internalNodes>
          <leafValues>
            -3.7943825125694275e-01 3.2336801290512085e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -2.3384805535897613e-04</internalNodes>
          <leafValues>
            1.0656950622797012e-01 -1.2132518738508224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 3.2176129519939423e-02</internalNodes>
          <leafValues>
            6.5148502588272095e-02 -2.1604704856872559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 2.9500522650778294e-03</internalNodes>
          <leafValues>
            -6.8856984376907349e-02 2.3418129980564117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 1.4906935393810272e-03</internalNodes>
          <leafValues>
            4.0728624910116196e-02 -3.7353175878524780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 1.9532474689185619e-03</internalNodes>
          <leafValues>
            -8.2825049757957458e-02 1.7195622622966766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 8.2170637324452400e-03</internalNodes>
          <leafValues>
            3.9733044803142548e-02 -3.1073704361915588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 8.5962787270545959e-03</internalNodes>
          <leafValues>
            -1.1462447047233582e-01 1.3659507036209106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -6.9084228016436100e-04</internalNodes>
          <leafValues>
            1.2802320718765259e-01 -1.1552149802446365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -5.0051696598529816e-04</internalNodes>
          <leafValues>
            -2.6111820340156555e-01 4.7597605735063553e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -1.0308925062417984e-02</internalNodes>
          <leafValues>
            2.9948964715003967e-01 -4.2190432548522949e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 6.6542206332087517e-03</internalNodes>
          <leafValues>
            2.3771211504936218e-02 -5.7857686281204224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -7.4707031250000000e-02</internalNodes>
          <leafValues>
            -5.5522477626800537e-01 2.0804351195693016e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 8.9746136218309402e-03</internalNodes>
          <leafValues>
            1.8533403053879738e-02 -6.0492432117462158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -4.5474171638488770e-02</internalNodes>
          <leafValues>
            7.6917797327041626e-01 -1.7837610095739365e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -5.6477659381926060e-04</internalNodes>
          <leafValues>
            -2.2263631224632263e-01 6.2458444386720657e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1199704036116600e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 609 -3.0647221952676773e-02</internalNodes>
          <leafValues>
            2.5987654924392700e-01 -1.7689076066017151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 -2.1120280027389526e-02</internalNodes>
          <leafValues>
            1.9844061136245728e-01 -1.8421475589275360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -8.8572921231389046e-03</internalNodes>
          <leafValues>
            3.2323977351188660e-01 -9.9257029592990875e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 1.2372210621833801e-02</internalNodes>
          <leafValues>
            -1.2400738149881363e-01 2.4806413054466248e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -8.4060737863183022e-03</internalNodes>
          <leafValues>
            -2.9015496373176575e-01 8.0232091248035431e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -3.2795548439025879e-02</internalNodes>
          <leafValues>
            -4.0312981605529785e-01 5.9668976813554764e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 1.0351654142141342e-02</internalNodes>
          <leafValues>
            -5.4474849253892899e-02 3.4060013294219971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -2.8646350838243961e-03</internalNodes>
          <leafValues>
            2.0828834176063538e-01 -9.9128164350986481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 -8.6255669593811035e-03</internalNodes>
          <leafValues>
            3.7292945384979248e-01 -3.2936714589595795e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -9.4106029719114304e-03</internalNodes>
          <leafValues>
            3.8981679081916809e-01 -5.7847689837217331e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -1.7889371141791344e-02</internalNodes>
          <leafValues>
            2.2571203112602234e-01 -9.4713047146797180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 1.2022512964904308e-03</internalNodes>
          <leafValues>
            5.9963282197713852e-02 -3.3390268683433533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -5.8357133530080318e-03</internalNodes>
          <leafValues>
            1.5881188213825226e-01 -1.1017376929521561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 5.7278468739241362e-04</internalNodes>
          <leafValues>
            -1.0696787387132645e-01 1.6014494001865387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -2.2135697305202484e-02</internalNodes>
          <leafValues>
            2.4321670830249786e-01 -7.6332613825798035e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -5.4398410022258759e-02</internalNodes>
          <leafValues>
            -5.9905314445495605e-01 2.5489209219813347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 7.5310943648219109e-03</internalNodes>
          <leafValues>
            5.1259789615869522e-02 -3.2634106278419495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 3.1651104800403118e-03</internalNodes>
          <leafValues>
            -9.1465078294277191e-02 1.7695750296115875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -1.7930418252944946e-03</internalNodes>
          <leafValues>
            -3.2927513122558594e-01 4.1910536587238312e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 1.1650943756103516e-01</internalNodes>
          <leafValues>
            2.1754898130893707e-02 -7.6102674007415771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 -5.0819925963878632e-02</internalNodes>
          <leafValues>
            -5.0608968734741211e-01 2.7927974238991737e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -9.3715339899063110e-03</internalNodes>
          <leafValues>
            -2.0794798433780670e-01 7.5020022690296173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 3.5991542041301727e-02</internalNodes>
          <leafValues>
            3.3997908234596252e-02 -4.5356091856956482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.4367638155817986e-02</internalNodes>
          <leafValues>
            -2.2215583920478821e-01 7.5214013457298279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -5.8637363836169243e-03</internalNodes>
          <leafValues>
            1.5377725660800934e-01 -1.0206642001867294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 6.3380211591720581e-02</internalNodes>
          <leafValues>
            1.9657704979181290e-02 -6.6618770360946655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 3.1621619127690792e-03</internalNodes>
          <leafValues>
            -8.6932778358459473e-02 1.5943634510040283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 1.9960557110607624e-03</internalNodes>
          <leafValues>
            -1.0708691924810410e-01 1.5363648533821106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -2.0339868962764740e-02</internalNodes>
          <leafValues>
            2.1023249626159668e-01 -8.5075601935386658e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 2.6707649230957031e-03</internalNodes>
          <leafValues>
            3.5864919424057007e-02 -5.0132691860198975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 -5.5674798786640167e-02</internalNodes>
          <leafValues>
            -5.0892031192779541e-01 2.7062503620982170e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 3.3345115371048450e-03</internalNodes>
          <leafValues>
            2.9339857399463654e-02 -4.1977059841156006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -7.4084429070353508e-03</internalNodes>
          <leafValues>
            2.9250931739807129e-01 -4.9270428717136383e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 7.6124919578433037e-03</internalNodes>
          <leafValues>
            -6.9139070808887482e-02 2.2362987697124481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 1.0922971367835999e-01</internalNodes>
          <leafValues>
            5.2003309130668640e-02 -2.9179432988166809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -1.7646332707954571e-05</internalNodes>
          <leafValues>
            1.1043028533458710e-01 -1.4410129189491272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 4.7076689079403877e-03</internalNodes>
          <leafValues>
            -8.3611048758029938e-02 2.1572539210319519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 -7.8189204214140773e-04</internalNodes>
          <leafValues>
            1.0806097090244293e-01 -1.4868782460689545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -7.9432325437664986e-03</internalNodes>
          <leafValues>
            1.8639904260635376e-01 -8.1194624304771423e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 1.0752296075224876e-03</internalNodes>
          <leafValues>
            4.9184937030076981e-02 -2.6210972666740417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 5.4934145882725716e-03</internalNodes>
          <leafValues>
            -6.8368919193744659e-02 1.9530378282070160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 2.5870578829199076e-03</internalNodes>
          <leafValues>
            2.9498394578695297e-02 -5.1541256904602051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 2.6501726824790239e-03</internalNodes>
          <leafValues>
            -5.8741550892591476e-02 2.8968730568885803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 3.1184926629066467e-02</internalNodes>
          <leafValues>
            4.4528599828481674e-02 -4.2295798659324646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -1.6349905636161566e-03</internalNodes>
          <leafValues>
            1.5231443941593170e-01 -9.6535243093967438e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -2.2818185389041901e-03</internalNodes>
          <leafValues>
            1.5904608368873596e-01 -8.6762689054012299e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 1.3092733570374548e-04</internalNodes>
          <leafValues>
            -1.4777660369873047e-01 9.8128482699394226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 8.7395776063203812e-03</internalNodes>
          <leafValues>
            8.0166079103946686e-02 -1.6175454854965210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -3.1172647140920162e-04</internalNodes>
          <leafValues>
            9.4512730836868286e-02 -1.5300488471984863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -4.4192196801304817e-03</internalNodes>
          <leafValues>
            2.3807263374328613e-01 -6.3807815313339233e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 5.7299532927572727e-03</internalNodes>
          <leafValues>
            -1.1111948639154434e-01 1.3042555749416351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -1.6870055696927011e-04</internalNodes>
          <leafValues>
            1.1096363514661789e-01 -1.3305900990962982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -1.2373504042625427e-01</internalNodes>
          <leafValues>
            2.4633634090423584e-01 -5.5940140038728714e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 3.0999799491837621e-04</internalNodes>
          <leafValues>
            -1.2267634272575378e-01 1.3217389583587646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -1.5702807903289795e-01</internalNodes>
          <leafValues>
            -3.9243909716606140e-01 3.9839420467615128e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 2.4117878638207912e-03</internalNodes>
          <leafValues>
            3.3788319677114487e-02 -4.0650761127471924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 4.6847318299114704e-03</internalNodes>
          <leafValues>
            -5.9956543147563934e-02 2.2332945466041565e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -4.2117778211832047e-03</internalNodes>
          <leafValues>
            2.2737847268581390e-01 -7.1326851844787598e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 2.0868959836661816e-03</internalNodes>
          <leafValues>
            4.7883462160825729e-02 -2.6356980204582214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 1.7232983373105526e-03</internalNodes>
          <leafValues>
            -9.2618443071842194e-02 1.5384545922279358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -7.0615758886560798e-05</internalNodes>
          <leafValues>
            1.0538630932569504e-01 -1.3236899673938751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -1.7450621817260981e-03</internalNodes>
          <leafValues>
            1.1039882898330688e-01 -1.3690437376499176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -1.7157822847366333e-02</internalNodes>
          <leafValues>
            -2.3263274133205414e-01 6.3359506428241730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -1.7759719863533974e-02</internalNodes>
          <leafValues>
            1.4026899635791779e-01 -8.9459627866744995e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -7.3528685607016087e-04</internalNodes>
          <leafValues>
            1.7467239499092102e-01 -8.2890026271343231e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -3.8711640983819962e-02</internalNodes>
          <leafValues>
            -7.2440761327743530e-01 1.9178094342350960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 4.6338380343513563e-05</internalNodes>
          <leafValues>
            -1.4269031584262848e-01 8.7357059121131897e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 1.5907036140561104e-03</internalNodes>
          <leafValues>
            -7.5253315269947052e-02 1.6155780851840973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 3.4808702766895294e-03</internalNodes>
          <leafValues>
            -1.1212915182113647e-01 1.1215505003929138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 7.7885137870907784e-03</internalNodes>
          <leafValues>
            -7.2803393006324768e-02 1.8483693897724152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -1.4109672047197819e-02</internalNodes>
          <leafValues>
            1.5949514508247375e-01 -9.6382759511470795e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -1.1887426080647856e-04</internalNodes>
          <leafValues>
            1.1868540197610855e-01 -1.2880660593509674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 8.5434569045901299e-03</internalNodes>
          <leafValues>
            -7.7844023704528809e-02 1.8519207835197449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -7.0398807292804122e-04</internalNodes>
          <leafValues>
            -2.5947749614715576e-01 5.1607165485620499e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 5.7276184670627117e-03</internalNodes>
          <leafValues>
            -4.5349895954132080e-02 2.8958147764205933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 1.0561407543718815e-03</internalNodes>
          <leafValues>
            4.7978717833757401e-02 -2.6611346006393433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -7.1459278464317322e-02</internalNodes>
          <leafValues>
            -6.4062982797622681e-01 1.7209032550454140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 -9.7768157720565796e-03</internalNodes>
          <leafValues>
            2.0286618173122406e-01 -7.2338595986366272e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 1.9586972892284393e-02</internalNodes>
          <leafValues>
            -7.4799403548240662e-02 2.6830658316612244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 8.0442607402801514e-02</internalNodes>
          <leafValues>
            4.4146396219730377e-02 -3.2925015687942505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -2.7986783534288406e-02</internalNodes>
          <leafValues>
            -6.9386774301528931e-01 1.7152592539787292e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 1.7473897896707058e-03</internalNodes>
          <leafValues>
            2.5531779974699020e-02 -4.2885693907737732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 1.4210194349288940e-01</internalNodes>
          <leafValues>
            1.8886087462306023e-02 -5.5763548612594604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -1.2886642478406429e-02</internalNodes>
          <leafValues>
            -1.8306735157966614e-01 6.5151505172252655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -1.9934434443712234e-02</internalNodes>
          <leafValues>
            2.6068589091300964e-01 -4.7898150980472565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 8.8691003620624542e-03</internalNodes>
          <leafValues>
            -6.4334250986576080e-02 2.0509725809097290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -2.1147665393073112e-04</internalNodes>
          <leafValues>
            1.2538477778434753e-01 -1.0987556725740433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -4.5051522552967072e-02</internalNodes>
          <leafValues>
            -2.3355385661125183e-01 7.2103299200534821e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -1.0792808979749680e-01</internalNodes>
          <leafValues>
            -5.4786169528961182e-01 2.1163785830140114e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -4.0194869041442871e-02</internalNodes>
          <leafValues>
            3.9382222294807434e-01 -4.0499664843082428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 5.7203080505132675e-03</internalNodes>
          <leafValues>
            2.6321345940232277e-02 -5.9489649534225464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -1.7165048047900200e-02</internalNodes>
          <leafValues>
            1.8173439800739288e-01 -6.8289980292320251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 7.9615339636802673e-03</internalNodes>
          <leafValues>
            -7.8295268118381500e-02 2.0298281311988831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 3.4282514825463295e-03</internalNodes>
          <leafValues>
            4.0501624345779419e-02 -3.1810200214385986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 6.7985076457262039e-03</internalNodes>
          <leafValues>
            -7.2544917464256287e-02 1.8667155504226685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 1.6857832670211792e-02</internalNodes>
          <leafValues>
            -1.3038645684719086e-01 1.4835737645626068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 3.1745000742375851e-03</internalNodes>
          <leafValues>
            3.6706499755382538e-02 -3.5195568203926086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 -1.4269825071096420e-02</internalNodes>
          <leafValues>
            1.3602499663829803e-01 -9.2753089964389801e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -1.0438481345772743e-02</internalNodes>
          <leafValues>
            -4.7533160448074341e-01 2.7412535622715950e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 2.7555372565984726e-02</internalNodes>
          <leafValues>
            -4.0264084935188293e-02 3.2445117831230164e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2317169578745961e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 694 -2.2625616192817688e-01</internalNodes>
          <leafValues>
            3.2870370149612427e-01 -1.2157534062862396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -2.2192651405930519e-02</internalNodes>
          <leafValues>
            3.7935346364974976e-01 -8.3267904818058014e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 2.4644430959597230e-04</internalNodes>
          <leafValues>
            -1.8921609222888947e-01 1.4496989548206329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 -1.8210329581052065e-03</internalNodes>
          <leafValues>
            1.5027388930320740e-01 -1.5120112895965576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -6.0842558741569519e-03</internalNodes>
          <leafValues>
            3.0891525745391846e-01 -7.3388941586017609e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -4.0012848377227783e-01</internalNodes>
          <leafValues>
            4.7780478000640869e-01 -2.9639637097716331e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -2.4112094193696976e-02</internalNodes>
          <leafValues>
            -8.1875324249267578e-01 2.5366378948092461e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -1.4792982488870621e-02</internalNodes>
          <leafValues>
            -2.6041501760482788e-01 5.9636209160089493e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 2.6432231068611145e-02</internalNodes>
          <leafValues>
            6.2770374119281769e-02 -3.1502497196197510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 5.9920414350926876e-03</internalNodes>
          <leafValues>
            7.3102593421936035e-02 -2.4380025267601013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 1.0675873607397079e-02</internalNodes>
          <leafValues>
            -7.1811877191066742e-02 2.5893810391426086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 2.6109460741281509e-03</internalNodes>
          <leafValues>
            7.1657150983810425e-02 -2.5599938631057739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -7.0620332844555378e-03</internalNodes>
          <leafValues>
            2.2777898609638214e-01 -8.2479260861873627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -1.9616438294178806e-05</internalNodes>
          <leafValues>
            9.6487253904342651e-02 -1.6383458673954010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -4.8090454190969467e-02</internalNodes>
          <leafValues>
            -3.3080735802650452e-01 4.6064019203186035e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 3.2498665153980255e-02</internalNodes>
          <leafValues>
            -7.6038189232349396e-02 2.1610857546329498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 5.1824110560119152e-03</internalNodes>
          <leafValues>
            -9.4683527946472168e-02 1.7266173660755157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 4.9669353757053614e-04</internalNodes>
          <leafValues>
            5.6731082499027252e-02 -2.8158202767372131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -6.8309651687741280e-03</internalNodes>
          <leafValues>
            1.2530677020549774e-01 -1.1864172667264938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 4.6701109968125820e-03</internalNodes>
          <leafValues>
            -7.1503192186355591e-02 2.4528430402278900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 -2.4677896872162819e-03</internalNodes>
          <leafValues>
            -3.6955964565277100e-01 4.0495038032531738e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -2.1249949350021780e-04</internalNodes>
          <leafValues>
            -1.8081521987915039e-01 7.0387154817581177e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 2.3572747595608234e-03</internalNodes>
          <leafValues>
            -7.3911681771278381e-02 1.8777196109294891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -2.3870375007390976e-03</internalNodes>
          <leafValues>
            1.4613762497901917e-01 -9.4694614410400391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -3.8864292204380035e-02</internalNodes>
          <leafValues>
            -2.8514310717582703e-01 5.1779244095087051e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 1.8892707303166389e-02</internalNodes>
          <leafValues>
            4.3578378856182098e-02 -3.8085874915122986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 6.9156521931290627e-03</internalNodes>
          <leafValues>
            -8.1230595707893372e-02 1.8740715086460114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -1.7294767530984245e-05</internalNodes>
          <leafValues>
            1.1545767635107040e-01 -1.1440505832433701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 2.5677168741822243e-03</internalNodes>
          <leafValues>
            3.3548340201377869e-02 -4.1742932796478271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 4.4577773660421371e-02</internalNodes>
          <leafValues>
            -3.1640212982892990e-02 4.9513918161392212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -4.8089111223816872e-03</internalNodes>
          <leafValues>
            1.4681366086006165e-01 -1.0290057957172394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -9.9507132545113564e-03</internalNodes>
          <leafValues>
            1.7596101760864258e-01 -9.3988709151744843e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 5.9426389634609222e-03</internalNodes>
          <leafValues>
            -7.6594114303588867e-02 1.8755465745925903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 2.5692218914628029e-03</internalNodes>
          <leafValues>
            6.0229256749153137e-02 -2.2453188896179199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 -1.0073770536109805e-03</internalNodes>
          <leafValues>
            1.0789643228054047e-01 -1.2698081135749817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 2.8427042998373508e-03</internalNodes>
          <leafValues>
            -9.5494814217090607e-02 1.5270411968231201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 2.9501942917704582e-03</internalNodes>
          <leafValues>
            -1.0494332015514374e-01 1.6457529366016388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -3.7415910512208939e-02</internalNodes>
          <leafValues>
            -2.9203441739082336e-01 5.5031325668096542e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -1.8998734958586283e-05</internalNodes>
          <leafValues>
            8.8103115558624268e-02 -1.5576037764549255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 2.3907786235213280e-03</internalNodes>
          <leafValues>
            -6.7911893129348755e-02 2.0046637952327728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 4.4671851210296154e-03</internalNodes>
          <leafValues>
            -1.2580117583274841e-01 1.2167344242334366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -3.0230518430471420e-02</internalNodes>
          <leafValues>
            -6.1139523983001709e-01 2.0741647109389305e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -3.1000845134258270e-02</internalNodes>
          <leafValues>
            -2.0527511835098267e-01 6.7668661475181580e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -4.2713113361969590e-04</internalNodes>
          <leafValues>
            1.0515929758548737e-01 -1.3712304830551147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 6.2513845041394234e-03</internalNodes>
          <leafValues>
            -5.9717122465372086e-02 2.3890355229377747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 2.0696621388196945e-02</internalNodes>
          <leafValues>
            -4.9914740025997162e-02 2.6977509260177612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 6.2047429382801056e-03</internalNodes>
          <leafValues>
            3.0827479436993599e-02 -4.2339941859245300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -1.9972397014498711e-02</internalNodes>
          <leafValues>
            3.5515627264976501e-01 -4.0078435093164444e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 -9.4900671392679214e-03</internalNodes>
          <leafValues>
            -6.5788441896438599e-01 2.2172952070832253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 4.5674517750740051e-03</internalNodes>
          <leafValues>
            -1.1039498448371887e-01 1.1880809068679810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -6.3768215477466583e-02</internalNodes>
          <leafValues>
            -3.3944073319435120e-01 3.9350889623165131e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -2.3821085051167756e-04</internalNodes>
          <leafValues>
            1.0431196540594101e-01 -1.2398099899291992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 1.1296898126602173e-02</internalNodes>
          <leafValues>
            -5.1385503262281418e-02 2.5677871704101562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -5.1491009071469307e-03</internalNodes>
          <leafValues>
            1.9836504757404327e-01 -6.1206042766571045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 1.8865127116441727e-02</internalNodes>
          <leafValues>
            1.9559510052204132e-02 -6.4337652921676636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 1.7122326418757439e-02</internalNodes>
          <leafValues>
            -3.9160907268524170e-02 3.1856274604797363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 5.6215566582977772e-03</internalNodes>
          <leafValues>
            3.8170401006937027e-02 -3.3230346441268921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -8.5825137794017792e-03</internalNodes>
          <leafValues>
            -5.0099670886993408e-01 2.1665697917342186e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -7.4491638224571943e-04</internalNodes>
          <leafValues>
            1.0708911716938019e-01 -1.1017596721649170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -2.2286479361355305e-03</internalNodes>
          <leafValues>
            1.4760817587375641e-01 -8.8498666882514954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 -4.5800112187862396e-02</internalNodes>
          <leafValues>
            -6.7670375108718872e-01 1.8238434568047523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 -7.1757072582840919e-03</internalNodes>
          <leafValues>
            1.6509735584259033e-01 -7.6057255268096924e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -5.6860953918658197e-05</internalNodes>
          <leafValues>
            9.8373718559741974e-02 -1.2615096569061279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 3.2983787357807159e-02</internalNodes>
          <leafValues>
            1.4269116334617138e-02 -8.6555063724517822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -5.5137770250439644e-03</internalNodes>
          <leafValues>
            -3.0116897821426392e-01 3.6130197346210480e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -2.6765267830342054e-03</internalNodes>
          <leafValues>
            2.1953703463077545e-01 -5.6288078427314758e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 1.5825077891349792e-02</internalNodes>
          <leafValues>
            5.1452219486236572e-02 -2.5566875934600830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 2.8632697649300098e-04</internalNodes>
          <leafValues>
            -1.0482114553451538e-01 1.1621131747961044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 1.1751239001750946e-01</internalNodes>
          <leafValues>
            2.9551442712545395e-02 -4.0281200408935547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -3.5185057204216719e-03</internalNodes>
          <leafValues>
            2.1692995727062225e-01 -5.5442817509174347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 -2.1473383530974388e-02</internalNodes>
          <leafValues>
            -7.3239994049072266e-01 1.9738255068659782e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -3.1051291152834892e-03</internalNodes>
          <leafValues>
            -3.9050826430320740e-01 2.8201442211866379e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -3.8294496480375528e-03</internalNodes>
          <leafValues>
            -3.4956321120262146e-01 3.1412634998559952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -5.5695706978440285e-03</internalNodes>
          <leafValues>
            1.4491435885429382e-01 -8.1615023314952850e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 5.2243492973502725e-05</internalNodes>
          <leafValues>
            -1.2949630618095398e-01 9.8384365439414978e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 -5.3063854575157166e-03</internalNodes>
          <leafValues>
            2.3239633440971375e-01 -5.5153544992208481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -4.6429278881987557e-05</internalNodes>
          <leafValues>
            9.9042929708957672e-02 -1.2786240875720978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 2.2685103118419647e-02</internalNodes>
          <leafValues>
            -9.6101075410842896e-02 1.4298026263713837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 2.0553935319185257e-03</internalNodes>
          <leafValues>
            -1.0080099850893021e-01 1.4027130603790283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -4.7936518676578999e-03</internalNodes>
          <leafValues>
            2.0582892000675201e-01 -5.5945068597793579e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -6.2294945120811462e-02</internalNodes>
          <leafValues>
            -4.8162546753883362e-01 2.5183733552694321e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 -4.3072272092103958e-03</internalNodes>
          <leafValues>
            1.5793040394783020e-01 -8.1129081547260284e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -2.5771021842956543e-02</internalNodes>
          <leafValues>
            -5.6125837564468384e-01 2.5269007310271263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 5.0412560813128948e-04</internalNodes>
          <leafValues>
            5.9199091047048569e-02 -2.0139661431312561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 2.3601232096552849e-03</internalNodes>
          <leafValues>
            -7.8147672116756439e-02 1.4966902136802673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -3.7526985397562385e-04</internalNodes>
          <leafValues>
            1.0480643808841705e-01 -1.1712130904197693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 5.1048756577074528e-03</internalNodes>
          <leafValues>
            -5.9321265667676926e-02 1.9674153625965118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -1.4288170496001840e-04</internalNodes>
          <leafValues>
            -1.6401952505111694e-01 7.1509219706058502e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -1.3772654533386230e-01</internalNodes>
          <leafValues>
            -7.5351387262344360e-01 1.4825774356722832e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 6.7389188334345818e-03</internalNodes>
          <leafValues>
            2.3055309429764748e-02 -4.4228503108024597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 1.2352032586932182e-02</internalNodes>
          <leafValues>
            -4.9159076064825058e-02 2.5473433732986450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 -8.7255127727985382e-03</internalNodes>
          <leafValues>
            -4.1867038607597351e-01 2.6745298877358437e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 -9.2182904481887817e-03</internalNodes>
          <leafValues>
            1.6488148272037506e-01 -7.8645795583724976e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 1.0723860003054142e-02</internalNodes>
          <leafValues>
            -5.0679933279752731e-02 2.1212033927440643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -2.5182506069540977e-03</internalNodes>
          <leafValues>
            1.1394789814949036e-01 -1.0435996949672699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -9.3729645013809204e-02</internalNodes>
          <leafValues>
            -5.1698386669158936e-01 2.1772757172584534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -1.1077061295509338e-02</internalNodes>
          <leafValues>
            -6.1966228485107422e-01 1.3871254399418831e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 1.4101947890594602e-03</internalNodes>
          <leafValues>
            -6.9691553711891174e-02 1.6159819066524506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -4.6542714699171484e-04</internalNodes>
          <leafValues>
            -1.8191048502922058e-01 6.7041255533695221e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -1.7612126612220891e-05</internalNodes>
          <leafValues>
            9.2278696596622467e-02 -1.4400956034660339e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1591875161975622e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 107 -4.6508878469467163e-02</internalNodes>
          <leafValues>
            3.3708921074867249e-01 -1.2231686711311340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 9.2466492205858231e-03</internalNodes>
          <leafValues>
            -6.8735167384147644e-02 4.2349433898925781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 3.1953514553606510e-03</internalNodes>
          <leafValues>
            -1.2014812976121902e-01 1.7571066319942474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -2.3581016808748245e-02</internalNodes>
          <leafValues>
            2.6600471138954163e-01 -1.1558663845062256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 -8.6926771327853203e-03</internalNodes>
          <leafValues>
            1.4189720153808594e-01 -1.3417108356952667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 6.1186463572084904e-03</internalNodes>
          <leafValues>
            4.8317316919565201e-02 -4.0491017699241638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 -3.6263903602957726e-03</internalNodes>
          <leafValues>
            3.0374369025230408e-01 -5.0403315573930740e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 7.7094710431993008e-03</internalNodes>
          <leafValues>
            -9.1477818787097931e-02 2.0945374667644501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 -5.4569635540246964e-03</internalNodes>
          <leafValues>
            -3.9766377210617065e-01 4.6051029115915298e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -8.5484981536865234e-03</internalNodes>
          <leafValues>
            1.7981369793415070e-01 -8.6362697184085846e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 3.7950344383716583e-02</internalNodes>
          <leafValues>
            -3.3384200185537338e-02 5.4542702436447144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 5.8720406377688050e-04</internalNodes>
          <leafValues>
            7.5172632932662964e-02 -2.0903927087783813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 5.6710490025579929e-03</internalNodes>
          <leafValues>
            -3.8941577076911926e-02 3.4981358051300049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 5.4545225575566292e-03</internalNodes>
          <leafValues>
            -7.4948385357856750e-02 2.0321564376354218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -3.4147374331951141e-02</internalNodes>
          <leafValues>
            -3.1738591194152832e-01 4.9900852143764496e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -1.7612126612220891e-05</internalNodes>
          <leafValues>
            1.0581555962562561e-01 -1.5351958572864532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 1.7703674966469407e-03</internalNodes>
          <leafValues>
            -7.6589353382587433e-02 2.1187327802181244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 3.8469981518574059e-04</internalNodes>
          <leafValues>
            7.0597216486930847e-02 -2.1980008482933044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -5.4672546684741974e-04</internalNodes>
          <leafValues>
            1.0794992744922638e-01 -1.3814842700958252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -5.9168577194213867e-02</internalNodes>
          <leafValues>
            -3.7703251838684082e-01 3.8017559796571732e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -2.3752055130898952e-03</internalNodes>
          <leafValues>
            1.4691609144210815e-01 -1.0092952847480774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 1.5372816051240079e-05</internalNodes>
          <leafValues>
            -1.3163536787033081e-01 1.1037240922451019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 2.3966684937477112e-02</internalNodes>
          <leafValues>
            6.8540684878826141e-02 -2.2232814133167267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 1.5726145356893539e-02</internalNodes>
          <leafValues>
            -7.4213698506355286e-02 2.2343471646308899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 2.4020592682063580e-03</internalNodes>
          <leafValues>
            -7.8478835523128510e-02 1.7424866557121277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 -5.8930665545631200e-05</internalNodes>
          <leafValues>
            9.8883777856826782e-02 -1.4938884973526001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -7.6347487047314644e-03</internalNodes>
          <leafValues>
            1.2409271299839020e-01 -1.2836618721485138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 -1.2197081744670868e-01</internalNodes>
          <leafValues>
            -5.3475272655487061e-01 2.8748096898198128e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 4.9544670619070530e-03</internalNodes>
          <leafValues>
            4.1117221117019653e-02 -3.2139903306961060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 1.6630033496767282e-03</internalNodes>
          <leafValues>
            -1.0770870745182037e-01 1.2174439430236816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 1.0901350760832429e-03</internalNodes>
          <leafValues>
            5.3555112332105637e-02 -2.8914999961853027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 2.2870753891766071e-03</internalNodes>
          <leafValues>
            -1.0706526786088943e-01 1.3378947973251343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -4.2185142636299133e-02</internalNodes>
          <leafValues>
            1.4783480763435364e-01 -1.0083717852830887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 2.0155070524197072e-04</internalNodes>
          <leafValues>
            -1.2628503143787384e-01 1.4466945827007294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -3.0693170265294611e-04</internalNodes>
          <leafValues>
            1.2099152803421021e-01 -1.1105522513389587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 -8.8385734707117081e-03</internalNodes>
          <leafValues>
            -1.5420062839984894e-01 9.1925777494907379e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 1.1144188046455383e-01</internalNodes>
          <leafValues>
            2.5319188833236694e-02 -5.4687124490737915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 -1.5389971435070038e-02</internalNodes>
          <leafValues>
            -1.9707351922988892e-01 6.2655068933963776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -1.2887972593307495e-01</internalNodes>
          <leafValues>
            -5.8593893051147461e-01 1.8284188583493233e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 -4.6265438199043274e-02</internalNodes>
          <leafValues>
            -5.9756058454513550e-01 1.7254345118999481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 9.4905756413936615e-03</internalNodes>
          <leafValues>
            5.0833426415920258e-02 -2.2913685441017151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 -7.9118739813566208e-03</internalNodes>
          <leafValues>
            2.7563121914863586e-01 -4.6419337391853333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 -2.1031465381383896e-02</internalNodes>
          <leafValues>
            -7.1787327527999878e-01 2.0407436415553093e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 2.9196232557296753e-02</internalNodes>
          <leafValues>
            9.6149835735559464e-03 -8.8094705343246460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 -7.0832725614309311e-03</internalNodes>
          <leafValues>
            3.4797376394271851e-01 -3.7565618753433228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 4.4694910757243633e-03</internalNodes>
          <leafValues>
            -6.8187102675437927e-02 1.7168599367141724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 -1.9065424799919128e-02</internalNodes>
          <leafValues>
            1.4854109287261963e-01 -8.2887984812259674e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 5.2538013551384211e-04</internalNodes>
          <leafValues>
            -1.0846854001283646e-01 1.1506814509630203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -1.4580617425963283e-04</internalNodes>
          <leafValues>
            -1.6262261569499969e-01 7.3315434157848358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 -3.6435304209589958e-03</internalNodes>
          <leafValues>
            1.2548796832561493e-01 -1.0362501442432404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 -5.4303472861647606e-03</internalNodes>
          <leafValues>
            -3.8798666000366211e-01 2.9962558299303055e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 -9.5204412937164307e-03</internalNodes>
          <leafValues>
            -2.7816152572631836e-01 4.1935358196496964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -1.6730031347833574e-04</internalNodes>
          <leafValues>
            7.4529513716697693e-02 -1.5147012472152710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -6.8656692747026682e-05</internalNodes>
          <leafValues>
            9.2036165297031403e-02 -1.2870192527770996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 1.1944778263568878e-02</internalNodes>
          <leafValues>
            -5.6759614497423172e-02 2.2084760665893555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -5.1819225773215294e-03</internalNodes>
          <leafValues>
            1.7984735965728760e-01 -7.2875946760177612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 6.2619435787200928e-01</internalNodes>
          <leafValues>
            -1.9528094679117203e-02 5.9512799978256226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 1.9994166214019060e-03</internalNodes>
          <leafValues>
            -7.5425788760185242e-02 1.5768110752105713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 4.5142346061766148e-03</internalNodes>
          <leafValues>
            3.2471518963575363e-02 -3.6116275191307068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 2.2242767736315727e-03</internalNodes>
          <leafValues>
            3.0394909903407097e-02 -3.4150978922843933e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -7.3210649192333221e-02</internalNodes>
          <leafValues>
            -3.2732450962066650e-01 3.2631795853376389e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 2.7199028991162777e-03</internalNodes>
          <leafValues>
            -9.0648882091045380e-02 1.4610596001148224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 -3.0929551576264203e-04</internalNodes>
          <leafValues>
            1.0835979133844376e-01 -1.2542127072811127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 5.6181480176746845e-03</internalNodes>
          <leafValues>
            -5.5407386273145676e-02 2.2821740806102753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 -8.0720838159322739e-03</internalNodes>
          <leafValues>
            1.1061540246009827e-01 -1.0659891366958618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 1.8948658180306666e-05</internalNodes>
          <leafValues>
            -1.3656313717365265e-01 9.6646480262279510e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 6.7703553941100836e-04</internalNodes>
          <leafValues>
            6.2910981476306915e-02 -2.1401955187320709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 4.2589079588651657e-02</internalNodes>
          <leafValues>
            2.3672077804803848e-02 -4.5452469587326050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 -3.6063003353774548e-03</internalNodes>
          <leafValues>
            2.0916563272476196e-01 -5.9692837297916412e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 1.5788763761520386e-02</internalNodes>
          <leafValues>
            2.3162668570876122e-02 -5.5864465236663818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 -4.2791687883436680e-03</internalNodes>
          <leafValues>
            2.2010004520416260e-01 -5.7081088423728943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 -1.7448525875806808e-02</internalNodes>
          <leafValues>
            -6.2390989065170288e-01 2.0200204104185104e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 2.1673007868230343e-03</internalNodes>
          <leafValues>
            4.0749024599790573e-02 -2.7985525131225586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 6.7643690854310989e-03</internalNodes>
          <leafValues>
            -3.8971990346908569e-02 3.0235528945922852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 -1.8756343051791191e-02</internalNodes>
          <leafValues>
            -6.0604536533355713e-01 2.2018644958734512e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 4.0071983821690083e-03</internalNodes>
          <leafValues>
            4.1115306317806244e-02 -2.5424084067344666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 -1.5125654172152281e-03</internalNodes>
          <leafValues>
            1.6728125512599945e-01 -6.4136877655982971e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 -9.3035876750946045e-02</internalNodes>
          <leafValues>
            -7.1293711662292480e-01 1.7956506460905075e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 -3.9226815104484558e-02</internalNodes>
          <leafValues>
            -6.7640203237533569e-01 1.2023240327835083e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -1.0997408628463745e-01</internalNodes>
          <leafValues>
            -4.3003141880035400e-01 2.2723324596881866e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 -1.3300423324108124e-01</internalNodes>
          <leafValues>
            -4.2791140079498291e-01 2.5878416374325752e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 -9.4887800514698029e-02</internalNodes>
          <leafValues>
            -4.9373629689216614e-01 2.1377691999077797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 8.5401432588696480e-03</internalNodes>
          <leafValues>
            -7.2831548750400543e-02 1.6626276075839996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 9.4466777518391609e-03</internalNodes>
          <leafValues>
            -7.5592935085296631e-02 1.7126478254795074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 5.7635856792330742e-03</internalNodes>
          <leafValues>
            -6.3709445297718048e-02 2.0541420578956604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 5.7095633819699287e-03</internalNodes>
          <leafValues>
            3.2862603664398193e-02 -4.2772763967514038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 -5.9663904830813408e-03</internalNodes>
          <leafValues>
            1.2204524874687195e-01 -9.3523360788822174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 -2.4835503101348877e-01</internalNodes>
          <leafValues>
            -3.1307274103164673e-01 4.0955651551485062e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 -7.1809021756052971e-04</internalNodes>
          <leafValues>
            -2.7400892972946167e-01 4.0982186794281006e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 5.3196423687040806e-03</internalNodes>
          <leafValues>
            -4.6274170279502869e-02 2.2865319252014160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 7.9172186087816954e-04</internalNodes>
          <leafValues>
            -8.0406874418258667e-02 1.4905513823032379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -2.1352723240852356e-02</internalNodes>
          <leafValues>
            3.1028130650520325e-01 -3.5314656794071198e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 -2.2855312563478947e-03</internalNodes>
          <leafValues>
            1.0008909553289413e-01 -1.0631416738033295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 -2.3804581724107265e-03</internalNodes>
          <leafValues>
            1.5732105076313019e-01 -7.2475023567676544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 1.0313113452866673e-03</internalNodes>
          <leafValues>
            3.7683255970478058e-02 -2.9328396916389465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 -1.8654899904504418e-03</internalNodes>
          <leafValues>
            2.2317695617675781e-01 -5.0162695348262787e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -3.2873754389584064e-04</internalNodes>
          <leafValues>
            -1.7176689207553864e-01 6.5772019326686859e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 -9.2292428016662598e-03</internalNodes>
          <leafValues>
            2.6446691155433655e-01 -4.2577710002660751e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 -1.8181428313255310e-02</internalNodes>
          <leafValues>
            -4.0886166691780090e-01 2.6203494518995285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 1.4742602594196796e-02</internalNodes>
          <leafValues>
            -4.1778009384870529e-02 2.5883689522743225e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1684961756691337e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 877 -2.8803309425711632e-02</internalNodes>
          <leafValues>
            3.9583334326744080e-01 -9.4059407711029053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 878 -3.4502047300338745e-01</internalNodes>
          <leafValues>
            4.9191784858703613e-01 -5.8524183928966522e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 4.4689483940601349e-02</internalNodes>
          <leafValues>
            -1.3425253331661224e-01 1.9433677196502686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 6.8629668094217777e-03</internalNodes>
          <leafValues>
            -8.8224954903125763e-02 2.4379634857177734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 7.5772656127810478e-03</internalNodes>
          <leafValues>
            -1.0193678736686707e-01 2.2262994945049286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 -2.4710302241146564e-03</internalNodes>
          <leafValues>
            1.2409068644046783e-01 -1.4614875614643097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 1.1330338194966316e-02</internalNodes>
          <leafValues>
            -3.9886102080345154e-02 3.6438861489295959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 883 9.6476189792156219e-03</internalNodes>
          <leafValues>
            -6.4858973026275635e-02 2.7745339274406433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 -1.9257590174674988e-03</internalNodes>
          <leafValues>
            1.7558497190475464e-01 -1.0142774134874344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 1.5448813792318106e-03</internalNodes>
          <leafValues>
            7.3000706732273102e-02 -2.9093378782272339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 -9.7404971718788147e-02</internalNodes>
          <leafValues>
            -7.8678834438323975e-01 8.5805784910917282e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 -2.5069899857044220e-03</internalNodes>
          <leafValues>
            -3.2946410775184631e-01 4.5046020299196243e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 1.4269924722611904e-03</internalNodes>
          <leafValues>
            -7.3744513094425201e-02 1.9153937697410583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 -2.8656406793743372e-03</internalNodes>
          <leafValues>
            2.1622318029403687e-01 -7.0060856640338898e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 -6.6090235486626625e-03</internalNodes>
          <leafValues>
            -2.7901554107666016e-01 6.7075327038764954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 -4.0608858689665794e-03</internalNodes>
          <leafValues>
            -4.0936508774757385e-01 2.4196401238441467e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 2.3544202558696270e-03</internalNodes>
          <leafValues>
            -7.5064226984977722e-02 1.9721804559230804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 -3.4818602725863457e-03</internalNodes>
          <leafValues>
            1.4835759997367859e-01 -1.0587274283170700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 -1.4132645726203918e-01</internalNodes>
          <leafValues>
            3.8995870947837830e-01 -4.6706072986125946e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 1.0120116174221039e-02</internalNodes>
          <leafValues>
            -6.7032203078269958e-02 2.0216134190559387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 -3.5265078768134117e-03</internalNodes>
          <leafValues>
            -3.9705389738082886e-01 3.6100815981626511e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 894 3.8018170744180679e-03</internalNodes>
          <leafValues>
            -6.5312728285789490e-02 2.0973327755928040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 895 4.8716500401496887e-02</internalNodes>
          <leafValues>
            3.5264104604721069e-02 -4.3481048941612244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -1.0438760742545128e-02</internalNodes>
          <leafValues>
            1.4750716090202332e-01 -9.2427290976047516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 896 -6.5905012190341949e-02</internalNodes>
          <leafValues>
            -5.4019343852996826e-01 2.3367870599031448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 897 3.7539773620665073e-04</internalNodes>
          <leafValues>
            6.1396121978759766e-02 -2.0076203346252441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -2.2010094835422933e-04</internalNodes>
          <leafValues>
            1.1165994405746460e-01 -1.0970802605152130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 898 -2.9309066012501717e-03</internalNodes>
          <leafValues>
            1.6557404398918152e-01 -8.5419431328773499e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 899 -2.8304627630859613e-04</internalNodes>
          <leafValues>
            -1.9245436787605286e-01 6.9897674024105072e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 900 -9.1158486902713776e-03</internalNodes>
          <leafValues>
            1.0436212271451950e-01 -1.1711245030164719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 2.8594143223017454e-03</internalNodes>
          <leafValues>
            3.7595722824335098e-02 -3.3806362748146057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 901 2.0650210790336132e-03</internalNodes>
          <leafValues>
            -8.4312275052070618e-02 1.4372445642948151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 902 -2.8021819889545441e-02</internalNodes>
          <leafValues>
            2.8328835964202881e-01 -4.8956517130136490e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 903 1.4013104140758514e-02</internalNodes>
          <leafValues>
            2.4226022884249687e-02 -5.1514023542404175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 904 1.9275031518191099e-03</internalNodes>
          <leafValues>
            -7.3911421000957489e-02 1.7705662548542023e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 905 1.9027151574846357e-04</internalNodes>
          <leafValues>
            -1.3367401063442230e-01 1.0588826984167099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 906 -7.7393711544573307e-03</internalNodes>
          <leafValues>
            2.6691085100173950e-01 -5.8755274862051010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 907 2.3024454712867737e-03</internalNodes>
          <leafValues>
            -9.9730938673019409e-02 1.3864527642726898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 908 3.0727824196219444e-04</internalNodes>
          <leafValues>
            -1.3408842682838440e-01 1.0236906260251999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 909 -1.1199398431926966e-03</internalNodes>
          <leafValues>
            1.2571439146995544e-01 -1.1893910169601440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 910 -3.6168079823255539e-03</internalNodes>
          <leafValues>
            2.7350714802742004e-01 -4.9737464636564255e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 911 -1.7358942423015833e-03</internalNodes>
          <leafValues>
            -2.2098204493522644e-01 5.7453036308288574e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 912 1.3409922830760479e-03</internalNodes>
          <leafValues>
            3.7853773683309555e-02 -3.2814741134643555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 913 1.0959770530462265e-02</internalNodes>
          <leafValues>
            8.3248123526573181e-02 -1.4418204128742218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 914 -6.9756584707647562e-04</internalNodes>
          <leafValues>
            1.5109479427337646e-01 -9.9492847919464111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 -2.6393204461783171e-04</internalNodes>
          <leafValues>
            -1.7163275182247162e-01 7.1610987186431885e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 915 3.3223386853933334e-03</internalNodes>
          <leafValues>
            -1.1941851675510406e-01 1.0525087267160416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 916 3.1925424933433533e-02</internalNodes>
          <leafValues>
            3.4036118537187576e-02 -3.2560658454895020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 4.3559283949434757e-03</internalNodes>
          <leafValues>
            -6.9857604801654816e-02 1.6660544276237488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 917 -1.8627147073857486e-04</internalNodes>
          <leafValues>
            9.8282098770141602e-02 -1.4154385030269623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 918 -3.7020207382738590e-03</internalNodes>
          <leafValues>
            2.1464595198631287e-01 -6.0202497988939285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 919 -6.1550259124487638e-04</internalNodes>
          <leafValues>
            8.9031197130680084e-02 -1.5814910829067230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 920 -1.8486950546503067e-02</internalNodes>
          <leafValues>
            1.2831917405128479e-01 -1.1191210895776749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 921 4.9411305226385593e-03</internalNodes>
          <leafValues>
            -7.2800733149051666e-02 1.7749337852001190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 3.5181215498596430e-03</internalNodes>
          <leafValues>
            -5.1419205963611603e-02 2.0245575904846191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -7.2885217377915978e-05</internalNodes>
          <leafValues>
            9.4230368733406067e-02 -1.4425528049468994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 922 -5.5704060941934586e-03</internalNodes>
          <leafValues>
            9.8147429525852203e-02 -1.2237257510423660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 923 4.5965365134179592e-03</internalNodes>
          <leafValues>
            3.1705547124147415e-02 -4.1864717006683350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 924 1.7388217151165009e-02</internalNodes>
          <leafValues>
            1.3877375982701778e-02 -7.0271039009094238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 1.8051221966743469e-01</internalNodes>
          <leafValues>
            3.3248603343963623e-02 -2.9377472400665283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 926 -3.2941617071628571e-02</internalNodes>
          <leafValues>
            1.8622203171253204e-01 -5.6902453303337097e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 927 4.2258314788341522e-03</internalNodes>
          <leafValues>
            -8.4831185638904572e-02 1.5565884113311768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 928 1.2493417598307133e-02</internalNodes>
          <leafValues>
            2.7655242010951042e-02 -4.2749583721160889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -1.8845960497856140e-02</internalNodes>
          <leafValues>
            -2.3163889348506927e-01 4.7454219311475754e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 929 -2.7327232062816620e-02</internalNodes>
          <leafValues>
            -8.2734107971191406e-01 9.9653499200940132e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 930 -7.9266279935836792e-03</internalNodes>
          <leafValues>
            1.5121830999851227e-01 -6.9674067199230194e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 931 -6.2676132074557245e-05</internalNodes>
          <leafValues>
            8.8021762669086456e-02 -1.3577294349670410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 932 9.1893691569566727e-04</internalNodes>
          <leafValues>
            -6.1715751886367798e-02 1.7984545230865479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 933 -7.6898679253645241e-05</internalNodes>
          <leafValues>
            8.4409959614276886e-02 -1.6380715370178223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 934 -1.2646012473851442e-03</internalNodes>
          <leafValues>
            1.6959574818611145e-01 -7.0182345807552338e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 935 3.2911798916757107e-03</internalNodes>
          <leafValues>
            8.5506618022918701e-02 -1.3804566860198975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 936 2.3154104128479958e-03</internalNodes>
          <leafValues>
            -1.1924917995929718e-01 9.0658739209175110e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 937 3.4111565910279751e-03</internalNodes>
          <leafValues>
            -5.7263147085905075e-02 1.8911534547805786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 938 -3.7914104759693146e-03</internalNodes>
          <leafValues>
            1.9607543945312500e-01 -5.9759877622127533e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 939 -2.3958028852939606e-01</internalNodes>
          <leafValues>
            -4.9793943762779236e-01 1.9957428798079491e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 940 3.4027481451630592e-03</internalNodes>
          <leafValues>
            2.2496402263641357e-02 -4.5871388912200928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 941 3.6866769194602966e-01</internalNodes>
          <leafValues>
            -2.2434104233980179e-02 5.0700491666793823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 942 2.0570738706737757e-04</internalNodes>
          <leafValues>
            8.1459857523441315e-02 -1.3024364411830902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 943 3.4125309437513351e-02</internalNodes>
          <leafValues>
            -2.2871199995279312e-02 5.0845950841903687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 944 3.9293331792578101e-04</internalNodes>
          <leafValues>
            -1.1512451618909836e-01 1.0697773844003677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 945 1.3169673085212708e-01</internalNodes>
          <leafValues>
            3.3847831189632416e-02 -3.1966161727905273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 946 8.5777603089809418e-03</internalNodes>
          <leafValues>
            -4.6897765249013901e-02 2.3206871747970581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 947 4.7467905096709728e-03</internalNodes>
          <leafValues>
            2.9037352651357651e-02 -3.7679189443588257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 948 -1.8207140266895294e-01</internalNodes>
          <leafValues>
            -6.8274199962615967e-01 1.3731659390032291e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 949 -7.1855083107948303e-02</internalNodes>
          <leafValues>
            -5.1489496231079102e-01 1.7725296318531036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -7.1139582432806492e-03</internalNodes>
          <leafValues>
            -5.8896213769912720e-01 1.5037450008094311e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 950 -1.6584491822868586e-03</internalNodes>
          <leafValues>
            -1.2100763618946075e-01 8.4922559559345245e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 951 -6.8386219441890717e-02</internalNodes>
          <leafValues>
            -3.9223930239677429e-01 2.7744431048631668e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 952 -2.3446888662874699e-03</internalNodes>
          <leafValues>
            1.9275279343128204e-01 -6.4903445541858673e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 953 -1.5998816117644310e-02</internalNodes>
          <leafValues>
            -5.0406861305236816e-01 2.1014932543039322e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 954 2.0728851668536663e-03</internalNodes>
          <leafValues>
            -6.9476470351219177e-02 1.5888060629367828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 955 -6.6783735528588295e-03</internalNodes>
          <leafValues>
            3.2632067799568176e-01 -3.2555688172578812e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 956 2.6301944255828857e-01</internalNodes>
          <leafValues>
            -1.8331298604607582e-02 5.4356044530868530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 957 -4.5766651630401611e-01</internalNodes>
          <leafValues>
            -8.2770860195159912e-01 1.5696456655859947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 958 1.3327580690383911e-01</internalNodes>
          <leafValues>
            1.2608202174305916e-02 -6.1524653434753418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 959 -3.8090503949206322e-05</internalNodes>
          <leafValues>
            8.1359349191188812e-02 -1.2921279668807983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 960 -2.8670001775026321e-03</internalNodes>
          <leafValues>
            -2.4826970696449280e-01 4.3790634721517563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 961 -1.0577063262462616e-01</internalNodes>
          <leafValues>
            7.2779232263565063e-01 -1.5359719283878803e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 962 -3.5626206547021866e-02</internalNodes>
          <leafValues>
            3.5737407207489014e-01 -2.8421681374311447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 963 -1.2097854167222977e-02</internalNodes>
          <leafValues>
            -5.2319949865341187e-01 2.2048961371183395e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2250508731231093e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 964 -5.5085029453039169e-03</internalNodes>
          <leafValues>
            3.4308779239654541e-01 -1.1299435049295425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 965 -5.9544863179326057e-03</internalNodes>
          <leafValues>
            1.9859415292739868e-01 -1.3305032253265381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 966 -8.0420393496751785e-03</internalNodes>
          <leafValues>
            2.2809579968452454e-01 -9.1261744499206543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 967 5.7061174884438515e-03</internalNodes>
          <leafValues>
            -1.0480936616659164e-01 2.5389781594276428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 968 4.1003366932272911e-03</internalNodes>
          <leafValues>
            8.1362374126911163e-02 -2.3033010959625244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 969 3.8521427195519209e-03</internalNodes>
          <leafValues>
            -6.3424691557884216e-02 2.2762311995029449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 970 3.9452351629734039e-03</internalNodes>
          <leafValues>
            2.0305667072534561e-02 -4.3246516585350037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 971 5.2708965085912496e-05</internalNodes>
          <leafValues>
            -1.4103092253208160e-01 1.2287532538175583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 972 -8.9762089774012566e-03</internalNodes>
          <leafValues>
            1.4016823470592499e-01 -1.1797915399074554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 -1.2538889423012733e-02</internalNodes>
          <leafValues>
            -2.4253872036933899e-01 8.2057967782020569e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 973 3.3709858544170856e-03</internalNodes>
          <leafValues>
            -8.7544567883014679e-02 2.0652078092098236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 974 -2.9173502698540688e-03</internalNodes>
          <leafValues>
            -2.4456200003623962e-01 8.5197590291500092e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 975 -3.6950879730284214e-03</internalNodes>
          <leafValues>
            1.4665709435939789e-01 -1.1175186932086945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 976 -3.5444581881165504e-03</internalNodes>
          <leafValues>
            1.4720052480697632e-01 -1.0098353028297424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 977 -6.6137772798538208e-01</internalNodes>
          <leafValues>
            5.4105472564697266e-01 -2.5624463334679604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 978 3.2719224691390991e-03</internalNodes>
          <leafValues>
            -7.7752821147441864e-02 1.8197722733020782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 979 -8.5918218246661127e-05</internalNodes>
          <leafValues>
            9.6424326300621033e-02 -1.4055946469306946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 980 -2.2446427494287491e-02</internalNodes>
          <leafValues>
            -5.5308365821838379e-01 2.7133552357554436e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 981 1.9280144479125738e-03</internalNodes>
          <leafValues>
            -7.3320269584655762e-02 1.9120199978351593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -1.1519500985741615e-03</internalNodes>
          <leafValues>
            1.2653037905693054e-01 -1.2338974326848984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 982 -2.6077528018504381e-03</internalNodes>
          <leafValues>
            -2.8029733896255493e-01 4.7717358916997910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 983 1.4507321175187826e-03</internalNodes>
          <leafValues>
            -7.9459331929683685e-02 1.6829647123813629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 984 -4.1249342262744904e-02</internalNodes>
          <leafValues>
            -2.9477962851524353e-01 5.1880676299333572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -5.9214478824287653e-05</internalNodes>
          <leafValues>
            1.0029327124357224e-01 -1.6954188048839569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 985 -5.3004994988441467e-02</internalNodes>
          <leafValues>
            -4.7104221582412720e-01 2.6988388970494270e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 986 -3.2910604029893875e-02</internalNodes>
          <leafValues>
            -4.7625797986984253e-01 2.5667797774076462e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 987 2.9513696208596230e-03</internalNodes>
          <leafValues>
            6.1809901148080826e-02 -1.9696450233459473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 988 7.2762407362461090e-03</internalNodes>
          <leafValues>
            -3.5386811941862106e-02 3.6603701114654541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 989 2.6763569563627243e-02</internalNodes>
          <leafValues>
            3.3838197588920593e-02 -3.5172188282012939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 990 1.2831065803766251e-02</internalNodes>
          <leafValues>
            -9.7801275551319122e-02 1.2761914730072021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -4.8432889161631465e-04</internalNodes>
          <leafValues>
            1.3584101200103760e-01 -1.1192325502634048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 991 -1.8998114392161369e-02</internalNodes>
          <leafValues>
            3.6749234795570374e-01 -3.2577082514762878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 992 2.0588440820574760e-03</internalNodes>
          <leafValues>
            3.7120554596185684e-02 -3.1121820211410522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 993 -1.8564004451036453e-02</internalNodes>
          <leafValues>
            -6.5487301349639893e-01 1.6404950991272926e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 994 -9.1515798121690750e-03</internalNodes>
          <leafValues>
            2.7692767977714539e-01 -4.5801430940628052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 995 2.2335120593197644e-04</internalNodes>
          <leafValues>
            -1.2347282469272614e-01 1.1332467198371887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 996 -1.0962234809994698e-02</internalNodes>
          <leafValues>
            1.5414787828922272e-01 -8.9872345328330994e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 997 -5.2809424698352814e-02</internalNodes>
          <leafValues>
            -6.1059767007827759e-01 1.5457625500857830e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 998 1.7109720036387444e-02</internalNodes>
          <leafValues>
            -6.6977843642234802e-02 1.8011519312858582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -8.3572318544611335e-04</internalNodes>
          <leafValues>
            -3.1313300132751465e-01 3.8355674594640732e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 999 2.9998288955539465e-03</internalNodes>
          <leafValues>
            -6.6110409796237946e-02 1.7247299849987030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1000 -2.3610920179635286e-03</internalNodes>
          <leafValues>
            -2.3070292174816132e-01 5.7544995099306107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1001 7.0718186907470226e-03</internalNodes>
          <leafValues>
            -5.6084919720888138e-02 1.9747245311737061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 1.6923057846724987e-03</internalNodes>
          <leafValues>
            -7.0780470967292786e-02 1.5306693315505981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1002 -9.9138007499277592e-04</internalNodes>
          <leafValues>
            1.7068870365619659e-01 -7.9518176615238190e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1003 -3.8616156578063965e-01</internalNodes>
          <leafValues>
            3.0535772442817688e-01 -4.0411699563264847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1004 -2.1063885651528835e-03</internalNodes>
          <leafValues>
            7.1394093334674835e-02 -1.8036282062530518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1005 8.3134043961763382e-04</internalNodes>
          <leafValues>
            -6.3427515327930450e-02 2.1178600192070007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1006 -6.2254455406218767e-04</internalNodes>
          <leafValues>
            -1.5392075479030609e-01 9.1694377362728119e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1007 -2.6616511866450310e-02</internalNodes>
          <leafValues>
            -6.5297460556030273e-01 1.8944919109344482e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 976 -2.9435517266392708e-02</internalNodes>
          <leafValues>
            -6.3077586889266968e-01 1.4777171425521374e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1008 8.9297546073794365e-03</internalNodes>
          <leafValues>
            -5.0753422081470490e-02 2.2027157247066498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1009 -1.9394760020077229e-03</internalNodes>
          <leafValues>
            1.8305872380733490e-01 -6.5542727708816528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1010 -2.9701547697186470e-02</internalNodes>
          <leafValues>
            -4.2762932181358337e-01 3.2390102744102478e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1011 1.7526356969028711e-03</internalNodes>
          <leafValues>
            4.0572337806224823e-02 -2.4583415687084198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1012 9.4189643859863281e-03</internalNodes>
          <leafValues>
            1.5498768538236618e-02 -6.6566604375839233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1013 1.8657550215721130e-02</internalNodes>
          <leafValues>
            1.3335044495761395e-02 -6.5585625171661377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1014 4.1312664747238159e-02</internalNodes>
          <leafValues>
            8.4693720564246178e-03 -8.8889580965042114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1015 -7.5240302830934525e-03</internalNodes>
          <leafValues>
            1.8347984552383423e-01 -5.5898591876029968e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 1.8948658180306666e-05</internalNodes>
          <leafValues>
            -1.4695025980472565e-01 8.3641685545444489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1016 -3.9485576562583447e-03</internalNodes>
          <leafValues>
            -2.7993372082710266e-01 3.7354532629251480e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1017 -2.1621763706207275e-01</internalNodes>
          <leafValues>
            6.0545063018798828e-01 -1.8682017922401428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1018 -5.6774862110614777e-02</internalNodes>
          <leafValues>
            -5.9078729152679443e-01 2.2371416911482811e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1019 1.3812592951580882e-03</internalNodes>
          <leafValues>
            -8.2678206264972687e-02 1.3362202048301697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1020 -9.4721233472228050e-04</internalNodes>
          <leafValues>
            1.3670533895492554e-01 -7.5392350554466248e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1021 -5.5576618760824203e-03</internalNodes>
          <leafValues>
            -3.2276570796966553e-01 3.0073013156652451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1022 7.2625405155122280e-03</internalNodes>
          <leafValues>
            -5.9257343411445618e-02 1.8461985886096954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1023 9.7491415217518806e-03</internalNodes>
          <leafValues>
            7.7161088585853577e-02 -1.5187196433544159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1024 -9.5845595933496952e-04</internalNodes>
          <leafValues>
            1.4899496734142303e-01 -7.3937505483627319e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 2.2686223383061588e-04</internalNodes>
          <leafValues>
            6.2900550663471222e-02 -1.5980228781700134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1025 -9.0803373605012894e-03</internalNodes>
          <leafValues>
            1.8560056388378143e-01 -5.2146203815937042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1026 -8.1922588869929314e-03</internalNodes>
          <leafValues>
            1.9856195151805878e-01 -5.4567027837038040e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1027 2.3404153762385249e-04</internalNodes>
          <leafValues>
            -1.1550763994455338e-01 8.6302787065505981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1028 -6.4692841842770576e-03</internalNodes>
          <leafValues>
            2.6812750101089478e-01 -3.8340982049703598e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1029 -6.6441495437175035e-04</internalNodes>
          <leafValues>
            -1.9833062589168549e-01 5.2602745592594147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1030 -1.7080941470339894e-03</internalNodes>
          <leafValues>
            -2.3246918618679047e-01 4.1265960782766342e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1031 -7.6042957603931427e-02</internalNodes>
          <leafValues>
            4.3297940492630005e-01 -2.3824004456400871e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1032 -5.5219116620719433e-04</internalNodes>
          <leafValues>
            7.8690119087696075e-02 -1.4304997026920319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 5.5941585451364517e-03</internalNodes>
          <leafValues>
            9.7568489611148834e-02 -1.2733033299446106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1033 -3.5597453825175762e-04</internalNodes>
          <leafValues>
            7.6444551348686218e-02 -1.3970445096492767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1034 7.6682069338858128e-03</internalNodes>
          <leafValues>
            9.1053806245326996e-02 -1.2579159438610077e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1035 3.4500886686146259e-03</internalNodes>
          <leafValues>
            -6.5557271242141724e-02 1.7214827239513397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 5.8040162548422813e-03</internalNodes>
          <leafValues>
            -6.7840173840522766e-02 1.5083204209804535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1036 -6.8118730559945107e-03</internalNodes>
          <leafValues>
            -3.5712552070617676e-01 3.2755658030509949e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1037 -7.0033028721809387e-02</internalNodes>
          <leafValues>
            7.5876790285110474e-01 -1.4596904627978802e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1038 3.3172167837619781e-02</internalNodes>
          <leafValues>
            1.7300449311733246e-02 -7.0730173587799072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1039 -1.3978091999888420e-02</internalNodes>
          <leafValues>
            2.2871011495590210e-01 -4.4681187719106674e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1040 3.1154402531683445e-03</internalNodes>
          <leafValues>
            5.1631510257720947e-02 -2.0896117389202118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1041 -4.8917863750830293e-05</internalNodes>
          <leafValues>
            8.2191683351993561e-02 -1.1432194709777832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1042 -8.4908619523048401e-02</internalNodes>
          <leafValues>
            -6.7230874300003052e-01 1.4146405272185802e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1043 4.8863450065255165e-03</internalNodes>
          <leafValues>
            -5.5584456771612167e-02 1.9131705164909363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 9.7769394051283598e-04</internalNodes>
          <leafValues>
            4.4823236763477325e-02 -2.3792912065982819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1044 -5.5514883249998093e-02</internalNodes>
          <leafValues>
            -3.4499773383140564e-01 2.6811871677637100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1045 -2.4537690915167332e-03</internalNodes>
          <leafValues>
            1.0976928472518921e-01 -9.7116857767105103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1046 1.4238713309168816e-02</internalNodes>
          <leafValues>
            -3.1322635710239410e-02 3.1058293581008911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1047 1.9179822877049446e-02</internalNodes>
          <leafValues>
            7.8525304794311523e-02 -1.2536083161830902e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1048 5.8632185682654381e-03</internalNodes>
          <leafValues>
            -5.6198958307504654e-02 1.7134737968444824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1049 -1.8821388483047485e-02</internalNodes>
          <leafValues>
            -2.2573868930339813e-01 4.3071258813142776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1050 -1.0431399568915367e-03</internalNodes>
          <leafValues>
            6.4040422439575195e-02 -1.6704601049423218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1051 5.9901469945907593e-01</internalNodes>
          <leafValues>
            1.0307125747203827e-02 -8.2825601100921631e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          3 0 6 10 -1.</_>
        <_>
          3 0 3 5 2.</_>
        <_>
          6 5 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 9 10 -1.</_>
        <_>
          14 5 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 8 -1.</_>
        <_>
          8 14 4 4 2.</_></rects>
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
          0 2 6 14 -1.</_>
        <_>
          2 2 2 14 3.</_></rects>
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
          1 4 6 13 -1.</_>
        <_>
          4 4 3 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 8 -1.</_>
        <_>
          4 2 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 5 4 -1.</_>
        <_>
          13 1 5 2 2.</_></rects>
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
          15 0 5 3 -1.</_>
        <_>
          14 1 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 16 12 4 -1.</_>
        <_>
          5 18 12 2 2.</_></rects>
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
          4 4 12 11 -1.</_>
        <_>
          8 4 4 11 3.</_></rects>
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
          0 3 20 12 -1.</_>
        <_>
          5 3 10 12 2.</_></rects>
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
          2 2 6 12 -1.</_>
        <_>
          5 2 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 11 -1.</_>
        <_>
          17 4 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 17 2 2 -1.</_>
        <_>
          19 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 18 2 1 -1.</_>
        <_>
          19 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 8 8 -1.</_>
        <_>
          15 8 4 8 2.</_></rects>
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
          1 0 18 2 -1.</_>
        <_>
          7 0 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 1 16 -1.</_>
        <_>
          9 9 1 8 2.</_></rects>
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
          2 0 16 4 -1.</_>
        <_>
          6 0 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 10 6 -1.</_>
        <_>
          9 12 5 3 2.</_>
        <_>
          14 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 4 10 -1.</_>
        <_>
          6 5 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 8 9 -1.</_>
        <_>
          4 10 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 2 8 -1.</_>
        <_>
          4 5 1 8 2.</_></rects>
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
          7 7 7 6 -1.</_>
        <_>
          7 9 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 6 -1.</_>
        <_>
          0 0 4 3 2.</_>
        <_>
          4 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 8 16 -1.</_>
        <_>
          15 2 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 8 10 -1.</_>
        <_>
          16 9 4 10 2.</_></rects>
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
          0 18 18 2 -1.</_>
        <_>
          0 19 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 6 3 -1.</_>
        <_>
          14 16 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 8 4 -1.</_>
        <_>
          6 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 6 -1.</_>
        <_>
          7 0 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 8 -1.</_>
        <_>
          9 13 4 4 2.</_></rects>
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
          12 1 8 4 -1.</_>
        <_>
          16 1 4 4 2.</_></rects>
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
          18 12 2 4 -1.</_>
        <_>
          17 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 8 4 -1.</_>
        <_>
          10 0 4 2 2.</_>
        <_>
          14 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          17 11 2 6 2.</_></rects>
      <tilted>1</tilted></_>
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
          3 10 7 3 -1.</_>
        <_>
          2 11 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 7 12 -1.</_>
        <_>
          7 6 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 6 4 -1.</_>
        <_>
          5 10 6 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          10 0 5 4 -1.</_>
        <_>
          10 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 4 2 -1.</_>
        <_>
          7 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 8 15 -1.</_>
        <_>
          16 4 4 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 6 5 -1.</_>
        <_>
          14 3 3 5 2.</_></rects>
      <tilted>0</tilted></_>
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
          15 13 4 2 -1.</_>
        <_>
          15 13 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 3 -1.</_>
        <_>
          17 11 2 3 2.</_></rects>
      <tilted>1</tilted></_>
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
          4 14 3 1 -1.</_>
        <_>
          5 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 0 4 6 -1.</_>
        <_>
          8 1 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 6 2 9 -1.</_>
        <_>
          16 6 1 9 2.</_></rects>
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
          5 18 4 2 -1.</_>
        <_>
          7 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 10 -1.</_>
        <_>
          8 13 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 12 8 -1.</_>
        <_>
          5 7 12 4 2.</_></rects>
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
          6 6 7 6 -1.</_>
        <_>
          6 8 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 15 2 -1.</_>
        <_>
          2 1 15 1 2.</_></rects>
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
          3 12 3 2 -1.</_>
        <_>
          4 13 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 16 3 2 -1.</_>
        <_>
          10 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 3 -1.</_>
        <_>
          5 2 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 10 6 -1.</_>
        <_>
          1 0 5 3 2.</_>
        <_>
          6 3 5 3 2.</_></rects>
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
          1 2 6 16 -1.</_>
        <_>
          4 2 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 4 4 -1.</_>
        <_>
          16 12 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 4 12 12 -1.</_>
        <_>
          9 4 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 14 6 -1.</_>
        <_>
          5 3 14 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 2 -1.</_>
        <_>
          11 0 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 4 -1.</_>
        <_>
          4 13 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 14 20 -1.</_>
        <_>
          3 5 14 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 8 -1.</_>
        <_>
          0 7 10 4 2.</_>
        <_>
          10 11 10 4 2.</_></rects>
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
          4 16 12 4 -1.</_>
        <_>
          4 17 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 6 8 -1.</_>
        <_>
          17 5 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 1 -1.</_>
        <_>
          7 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 11 14 -1.</_>
        <_>
          4 8 11 7 2.</_></rects>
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
          7 9 6 6 -1.</_>
        <_>
          7 11 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 8 1 -1.</_>
        <_>
          4 4 4 1 2.</_></rects>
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
          5 0 10 8 -1.</_>
        <_>
          5 2 10 4 2.</_></rects>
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
          8 15 1 2 -1.</_>
        <_>
          8 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 10 6 -1.</_>
        <_>
          3 9 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 3 8 -1.</_>
        <_>
          8 9 3 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 5 4 14 -1.</_>
        <_>
          5 5 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 1 3 -1.</_>
        <_>
          0 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 9 8 -1.</_>
        <_>
          5 8 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 1 -1.</_>
        <_>
          10 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 4 10 -1.</_>
        <_>
          15 5 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 10 -1.</_>
        <_>
          13 0 2 5 2.</_>
        <_>
          15 5 2 5 2.</_></rects>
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
          0 15 20 4 -1.</_>
        <_>
          5 15 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 7 -1.</_>
        <_>
          11 3 6 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 5 -1.</_>
        <_>
          7 0 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 14 3 4 -1.</_>
        <_>
          8 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 5 2 -1.</_>
        <_>
          14 13 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 14 6 3 -1.</_>
        <_>
          15 14 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 2 2 -1.</_>
        <_>
          15 13 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 15 2 2 -1.</_>
        <_>
          0 15 1 1 2.</_>
        <_>
          1 16 1 1 2.</_></rects>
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
          6 0 1 3 -1.</_>
        <_>
          5 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          12 14 4 6 -1.</_>
        <_>
          12 14 2 3 2.</_>
        <_>
          14 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          17 10 3 6 -1.</_>
        <_>
          15 12 3 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          13 12 1 4 -1.</_>
        <_>
          13 14 1 2 2.</_></rects>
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
          6 5 2 1 -1.</_>
        <_>
          7 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 6 8 -1.</_>
        <_>
          7 4 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 8 -1.</_>
        <_>
          9 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 5 -1.</_>
        <_>
          15 0 5 5 2.</_></rects>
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
          1 0 4 6 -1.</_>
        <_>
          1 0 2 3 2.</_>
        <_>
          3 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 4 16 -1.</_>
        <_>
          4 4 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 4 -1.</_>
        <_>
          4 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 16 2 2 -1.</_>
        <_>
          18 16 1 1 2.</_>
        <_>
          19 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 3 -1.</_>
        <_>
          7 10 1 3 2.</_></rects>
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
          10 0 10 4 -1.</_>
        <_>
          10 0 5 2 2.</_>
        <_>
          15 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 5 4 -1.</_>
        <_>
          5 2 5 2 2.</_></rects>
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
          17 2 3 4 -1.</_>
        <_>
          17 3 3 2 2.</_></rects>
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
          0 1 6 15 -1.</_>
        <_>
          3 1 3 15 2.</_></rects>
      <tilted>0</tilted></_>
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
          9 5 6 10 -1.</_>
        <_>
          12 5 3 10 2.</_></rects>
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
          4 0 3 4 -1.</_>
        <_>
          3 1 3 2 2.</_></rects>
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
          15 9 2 10 -1.</_>
        <_>
          15 9 1 5 2.</_>
        <_>
          16 14 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 10 -1.</_>
        <_>
          2 4 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 3 -1.</_>
        <_>
          4 13 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 9 20 8 -1.</_>
        <_>
          0 9 10 4 2.</_>
        <_>
          10 13 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 10 -1.</_>
        <_>
          2 10 2 5 2.</_>
        <_>
          4 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 6 -1.</_>
        <_>
          18 11 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 16 4 4 -1.</_>
        <_>
          11 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 3 4 -1.</_>
        <_>
          1 6 3 2 2.</_></rects>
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
          7 8 6 6 -1.</_>
        <_>
          7 10 6 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 12 20 8 -1.</_>
        <_>
          0 12 10 4 2.</_>
        <_>
          10 16 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 2 1 -1.</_>
        <_>
          13 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          4 12 5 2 -1.</_>
        <_>
          4 12 5 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          17 19 2 1 -1.</_>
        <_>
          18 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 9 4 -1.</_>
        <_>
          4 9 9 2 2.</_></rects>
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
          16 10 4 6 -1.</_>
        <_>
          16 10 2 6 2.</_></rects>
      <tilted>1</tilted></_>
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
          8 6 6 8 -1.</_>
        <_>
          8 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 6 2 -1.</_>
        <_>
          6 12 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 2 -1.</_>
        <_>
          4 11 2 2 2.</_></rects>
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
          14 0 4 2 -1.</_>
        <_>
          14 0 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 3 -1.</_>
        <_>
          0 5 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 6 5 -1.</_>
        <_>
          7 15 2 5 3.</_></rects>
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
          15 12 3 4 -1.</_>
        <_>
          15 12 3 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 0 3 6 -1.</_>
        <_>
          7 1 1 6 3.</_></rects>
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
          2 0 16 5 -1.</_>
        <_>
          6 0 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 3 5 -1.</_>
        <_>
          17 13 1 5 3.</_></rects>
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
          13 0 5 2 -1.</_>
        <_>
          13 0 5 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          5 13 2 4 -1.</_>
        <_>
          5 13 1 4 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 12 3 4 -1.</_>
        <_>
          7 13 1 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          2 0 3 2 -1.</_>
        <_>
          2 0 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 6 -1.</_>
        <_>
          8 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 4 -1.</_>
        <_>
          3 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 6 12 -1.</_>
        <_>
          6 8 6 6 2.</_></rects>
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
          4 0 2 3 -1.</_>
        <_>
          3 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 18 -1.</_>
        <_>
          3 2 3 18 2.</_></rects>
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
          6 3 9 6 -1.</_>
        <_>
          6 5 9 2 3.</_></rects>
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
          6 12 5 6 -1.</_>
        <_>
          6 15 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 7 6 -1.</_>
        <_>
          6 10 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 17 2 3 -1.</_>
        <_>
          19 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 6 5 -1.</_>
        <_>
          14 8 3 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 6 2 1 -1.</_>
        <_>
          16 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 3 2 -1.</_>
        <_>
          17 2 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 7 4 7 -1.</_>
        <_>
          3 7 2 7 2.</_></rects>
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
          16 0 4 1 -1.</_>
        <_>
          18 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 2 -1.</_>
        <_>
          2 1 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 4 -1.</_>
        <_>
          5 1 9 2 2.</_></rects>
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
          7 11 5 4 -1.</_>
        <_>
          7 12 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 1 4 -1.</_>
        <_>
          13 12 1 2 2.</_></rects>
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
          12 15 6 4 -1.</_>
        <_>
          12 15 3 2 2.</_>
        <_>
          15 17 3 2 2.</_></rects>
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
          12 6 2 1 -1.</_>
        <_>
          13 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 20 6 -1.</_>
        <_>
          0 0 10 3 2.</_>
        <_>
          10 3 10 3 2.</_></rects>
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
          15 14 1 2 -1.</_>
        <_>
          15 14 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 15 2 2 -1.</_>
        <_>
          14 15 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 4 -1.</_>
        <_>
          14 0 5 4 2.</_></rects>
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
          17 13 3 4 -1.</_>
        <_>
          17 13 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 14 -1.</_>
        <_>
          0 0 10 7 2.</_>
        <_>
          10 7 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 12 -1.</_>
        <_>
          17 7 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 6 -1.</_>
        <_>
          8 1 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 12 5 3 -1.</_>
        <_>
          4 13 5 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          19 10 1 8 -1.</_>
        <_>
          19 14 1 4 2.</_></rects>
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
          7 13 2 4 -1.</_>
        <_>
          7 15 2 2 2.</_></rects>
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
          14 4 6 8 -1.</_>
        <_>
          16 4 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 15 2 2 -1.</_>
        <_>
          18 15 1 1 2.</_>
        <_>
          19 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 7 4 -1.</_>
        <_>
          3 7 7 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          14 5 6 8 -1.</_>
        <_>
          16 5 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 2 3 -1.</_>
        <_>
          16 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 3 2 -1.</_>
        <_>
          3 14 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 5 9 4 -1.</_>
        <_>
          6 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 6 -1.</_>
        <_>
          7 8 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 4 -1.</_>
        <_>
          8 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          11 15 2 2 -1.</_>
        <_>
          11 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 1 3 -1.</_>
        <_>
          2 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 2 1 -1.</_>
        <_>
          7 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 3 4 -1.</_>
        <_>
          9 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 4 -1.</_>
        <_>
          17 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 8 -1.</_>
        <_>
          6 2 12 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 7 2 -1.</_>
        <_>
          4 11 7 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 3 3 -1.</_>
        <_>
          6 12 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 2 3 -1.</_>
        <_>
          5 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 16 18 -1.</_>
        <_>
          1 10 16 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 6 3 -1.</_>
        <_>
          6 10 3 3 2.</_></rects>
      <tilted>1</tilted></_>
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
          7 6 11 12 -1.</_>
        <_>
          7 9 11 6 2.</_></rects>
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
          7 9 5 4 -1.</_>
        <_>
          7 10 5 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          11 1 3 3 -1.</_>
        <_>
          12 1 1 3 3.</_></rects>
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
          15 10 4 4 -1.</_>
        <_>
          16 11 2 4 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 10 18 10 -1.</_>
        <_>
          0 10 9 5 2.</_>
        <_>
          9 15 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 9 1 -1.</_>
        <_>
          9 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 14 -1.</_>
        <_>
          3 4 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 2 5 -1.</_>
        <_>
          5 12 1 5 2.</_></rects>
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
          4 17 6 3 -1.</_>
        <_>
          7 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 8 19 -1.</_>
        <_>
          5 1 4 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 2 4 -1.</_>
        <_>
          5 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 5 2 -1.</_>
        <_>
          12 0 5 1 2.</_></rects>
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
          14 0 6 2 -1.</_>
        <_>
          14 0 6 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          3 0 17 2 -1.</_>
        <_>
          3 1 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 4 3 -1.</_>
        <_>
          14 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 20 3 -1.</_>
        <_>
          10 0 10 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          18 14 2 3 -1.</_>
        <_>
          17 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 13 3 3 -1.</_>
        <_>
          16 14 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 3 -1.</_>
        <_>
          5 13 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 14 8 4 -1.</_>
        <_>
          2 14 4 2 2.</_>
        <_>
          6 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 1 4 -1.</_>
        <_>
          12 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 4 -1.</_>
        <_>
          6 14 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 4 -1.</_>
        <_>
          3 12 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 4 2 9 -1.</_>
        <_>
          11 4 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 3 2 -1.</_>
        <_>
          16 15 1 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          18 14 2 2 -1.</_>
        <_>
          18 14 1 1 2.</_>
        <_>
          19 15 1 1 2.</_></rects>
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
          5 0 2 2 -1.</_>
        <_>
          5 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 11 2 3 -1.</_>
        <_>
          2 12 2 1 3.</_></rects>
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
          14 13 3 2 -1.</_>
        <_>
          15 14 1 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 4 6 9 -1.</_>
        <_>
          2 4 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 3 3 -1.</_>
        <_>
          13 14 1 1 9.</_></rects>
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
          8 0 10 4 -1.</_>
        <_>
          8 0 5 2 2.</_>
        <_>
          13 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 8 4 -1.</_>
        <_>
          11 1 4 2 2.</_>
        <_>
          15 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 7 4 -1.</_>
        <_>
          7 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 7 8 -1.</_>
        <_>
          7 7 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 6 9 -1.</_>
        <_>
          13 5 2 9 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 9 5 3 -1.</_>
        <_>
          8 10 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 12 2 -1.</_>
        <_>
          4 16 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 4 6 -1.</_>
        <_>
          5 12 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 3 -1.</_>
        <_>
          3 2 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 11 -1.</_>
        <_>
          16 2 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 17 -1.</_>
        <_>
          16 0 2 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 2 1 -1.</_>
        <_>
          15 7 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 2 3 2 -1.</_>
        <_>
          8 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 18 2 2 -1.</_>
        <_>
          18 18 1 1 2.</_>
        <_>
          19 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 1 19 2 -1.</_>
        <_>
          1 2 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 4 2 -1.</_>
        <_>
          13 6 2 2 2.</_></rects>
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
          4 11 5 4 -1.</_>
        <_>
          4 11 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 2 -1.</_>
        <_>
          6 14 3 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          13 10 5 10 -1.</_>
        <_>
          13 15 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 1 4 -1.</_>
        <_>
          3 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          10 0 7 4 -1.</_>
        <_>
          10 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 5 6 -1.</_>
        <_>
          15 4 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 9 4 -1.</_>
        <_>
          5 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 14 6 -1.</_>
        <_>
          2 7 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 3 2 -1.</_>
        <_>
          7 14 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 3 -1.</_>
        <_>
          6 13 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 1 -1.</_>
        <_>
          6 13 1 1 2.</_></rects>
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
          2 1 4 19 -1.</_>
        <_>
          3 1 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 3 2 -1.</_>
        <_>
          18 2 1 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          17 11 3 2 -1.</_>
        <_>
          17 12 3 1 2.</_></rects>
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
          15 6 5 6 -1.</_>
        <_>
          15 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 4 -1.</_>
        <_>
          8 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 3 2 -1.</_>
        <_>
          9 2 1 2 3.</_></rects>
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
          4 13 3 3 -1.</_>
        <_>
          5 14 1 3 3.</_></rects>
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
          15 9 3 4 -1.</_>
        <_>
          15 9 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 13 2 4 -1.</_>
        <_>
          15 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 18 8 -1.</_>
        <_>
          7 11 6 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 9 4 -1.</_>
        <_>
          7 11 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 5 2 -1.</_>
        <_>
          7 13 5 1 2.</_></rects>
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
          15 13 3 3 -1.</_>
        <_>
          16 14 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 16 9 3 -1.</_>
        <_>
          12 16 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 1 -1.</_>
        <_>
          10 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 5 -1.</_>
        <_>
          10 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 3 5 -1.</_>
        <_>
          6 13 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 3 -1.</_>
        <_>
          15 3 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 6 -1.</_>
        <_>
          2 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 20 2 -1.</_>
        <_>
          5 3 10 2 2.</_></rects>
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
          8 1 12 6 -1.</_>
        <_>
          6 3 12 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 8 -1.</_>
        <_>
          5 1 2 8 3.</_></rects>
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
          5 6 6 6 -1.</_>
        <_>
          7 6 2 6 3.</_></rects>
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
          8 5 4 10 -1.</_>
        <_>
          9 5 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 2 2 -1.</_>
        <_>
          8 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 12 4 -1.</_>
        <_>
          0 18 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 20 -1.</_>
        <_>
          6 10 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 3 1 -1.</_>
        <_>
          9 2 1 1 3.</_></rects>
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
          16 12 2 3 -1.</_>
        <_>
          15 13 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 9 1 3 -1.</_>
        <_>
          2 10 1 1 3.</_></rects>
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
          6 8 8 4 -1.</_>
        <_>
          6 9 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 6 4 -1.</_>
        <_>
          6 9 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 3 6 -1.</_>
        <_>
          9 6 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 2 1 -1.</_>
        <_>
          7 12 1 1 2.</_></rects>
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
          13 15 7 4 -1.</_>
        <_>
          13 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 7 10 10 -1.</_>
        <_>
          6 7 5 5 2.</_>
        <_>
          11 12 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 2 -1.</_>
        <_>
          6 14 4 1 2.</_></rects>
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
          12 13 2 4 -1.</_>
        <_>
          12 13 2 2 2.</_></rects>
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
          12 14 4 2 -1.</_>
        <_>
          14 14 2 2 2.</_></rects>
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
          12 15 4 5 -1.</_>
        <_>
          14 15 2 5 2.</_></rects>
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
          15 0 3 3 -1.</_>
        <_>
          14 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 5 -1.</_>
        <_>
          13 0 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 18 2 -1.</_>
        <_>
          1 19 18 1 2.</_></rects>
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
          14 10 4 10 -1.</_>
        <_>
          14 10 2 5 2.</_>
        <_>
          16 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 2 12 -1.</_>
        <_>
          15 8 1 6 2.</_>
        <_>
          16 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 10 5 4 -1.</_>
        <_>
          8 11 5 2 2.</_></rects>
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
          7 6 6 4 -1.</_>
        <_>
          7 7 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 16 -1.</_>
        <_>
          5 8 12 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 6 -1.</_>
        <_>
          15 0 5 6 2.</_></rects>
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
          15 13 5 2 -1.</_>
        <_>
          15 13 5 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          4 0 4 20 -1.</_>
        <_>
          5 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 3 4 -1.</_>
        <_>
          8 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 8 11 -1.</_>
        <_>
          13 3 4 11 2.</_></rects>
      <tilted>1</tilted></_>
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
          5 5 10 8 -1.</_>
        <_>
          5 5 5 4 2.</_>
        <_>
          10 9 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 5 -1.</_>
        <_>
          16 12 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 7 4 8 -1.</_>
        <_>
          12 9 4 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 3 -1.</_>
        <_>
          5 14 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 18 8 1 -1.</_>
        <_>
          5 18 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 12 18 -1.</_>
        <_>
          11 2 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 2 1 -1.</_>
        <_>
          14 6 1 1 2.</_></rects>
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
          10 0 3 4 -1.</_>
        <_>
          11 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 4 -1.</_>
        <_>
          7 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 7 4 -1.</_>
        <_>
          6 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 2 2 -1.</_>
        <_>
          4 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 8 -1.</_>
        <_>
          1 0 2 4 2.</_>
        <_>
          3 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 6 8 -1.</_>
        <_>
          1 12 3 4 2.</_>
        <_>
          4 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 7 1 2 -1.</_>
        <_>
          1 8 1 1 2.</_></rects>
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
          7 3 4 7 -1.</_>
        <_>
          8 3 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 3 16 -1.</_>
        <_>
          12 1 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 3 4 -1.</_>
        <_>
          13 6 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 5 2 3 -1.</_>
        <_>
          14 6 2 1 3.</_></rects>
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
          16 0 2 2 -1.</_>
        <_>
          16 0 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          13 0 3 1 -1.</_>
        <_>
          14 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 7 2 4 -1.</_>
        <_>
          10 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 11 -1.</_>
        <_>
          11 8 2 11 2.</_></rects>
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
          12 14 1 2 -1.</_>
        <_>
          12 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 7 9 -1.</_>
        <_>
          0 12 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 9 1 2 -1.</_>
        <_>
          19 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 18 -1.</_>
        <_>
          7 0 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 2 7 -1.</_>
        <_>
          9 0 1 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 20 -1.</_>
        <_>
          4 0 2 20 2.</_></rects>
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
          7 5 5 4 -1.</_>
        <_>
          7 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 4 1 -1.</_>
        <_>
          8 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 3 -1.</_>
        <_>
          3 11 2 3 2.</_></rects>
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
          6 0 4 14 -1.</_>
        <_>
          7 0 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 8 -1.</_>
        <_>
          0 1 10 4 2.</_>
        <_>
          10 5 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 10 -1.</_>
        <_>
          0 2 10 5 2.</_>
        <_>
          10 7 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 11 -1.</_>
        <_>
          10 0 2 11 3.</_></rects>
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
          4 0 3 4 -1.</_>
        <_>
          5 1 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 3 2 -1.</_>
        <_>
          15 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 15 3 1 -1.</_>
        <_>
          2 16 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          4 10 2 10 -1.</_>
        <_>
          4 10 1 5 2.</_>
        <_>
          5 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 12 4 -1.</_>
        <_>
          7 15 6 2 2.</_>
        <_>
          13 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          11 19 4 1 -1.</_>
        <_>
          13 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 16 2 -1.</_>
        <_>
          3 2 16 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 2 8 4 -1.</_>
        <_>
          6 4 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 4 -1.</_>
        <_>
          13 0 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 12 2 4 -1.</_>
        <_>
          15 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 15 6 1 -1.</_>
        <_>
          15 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 4 3 -1.</_>
        <_>
          6 17 2 3 2.</_></rects>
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
          0 18 2 2 -1.</_>
        <_>
          1 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 3 6 -1.</_>
        <_>
          9 7 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 2 6 -1.</_>
        <_>
          8 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 6 3 -1.</_>
        <_>
          8 11 3 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 7 1 3 -1.</_>
        <_>
          10 8 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 8 1 4 -1.</_>
        <_>
          10 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 3 -1.</_>
        <_>
          14 0 6 3 2.</_></rects>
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
          16 13 1 3 -1.</_>
        <_>
          15 14 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 15 6 5 -1.</_>
        <_>
          13 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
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
          9 4 7 3 -1.</_>
        <_>
          8 5 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 5 3 1 -1.</_>
        <_>
          8 5 1 1 3.</_></rects>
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
          17 12 2 3 -1.</_>
        <_>
          16 13 2 1 3.</_></rects>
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
          9 6 4 3 -1.</_>
        <_>
          8 7 4 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          15 12 3 4 -1.</_>
        <_>
          16 13 1 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          4 9 1 3 -1.</_>
        <_>
          4 10 1 1 3.</_></rects>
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
          4 19 8 1 -1.</_>
        <_>
          6 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 3 3 -1.</_>
        <_>
          5 12 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 9 5 3 -1.</_>
        <_>
          3 10 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 10 1 6 -1.</_>
        <_>
          3 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 12 -1.</_>
        <_>
          9 14 4 6 2.</_></rects>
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
          8 8 6 4 -1.</_>
        <_>
          8 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 3 3 -1.</_>
        <_>
          5 9 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 5 6 -1.</_>
        <_>
          7 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 3 -1.</_>
        <_>
          0 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 7 6 -1.</_>
        <_>
          0 15 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 2 1 -1.</_>
        <_>
          13 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 2 3 -1.</_>
        <_>
          7 13 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 10 6 4 -1.</_>
        <_>
          8 12 2 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 17 2 2 -1.</_>
        <_>
          10 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 6 4 -1.</_>
        <_>
          4 15 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 3 17 -1.</_>
        <_>
          9 1 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 20 -1.</_>
        <_>
          16 0 1 10 2.</_>
        <_>
          17 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 2 -1.</_>
        <_>
          17 3 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 3 -1.</_>
        <_>
          12 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 5 2 -1.</_>
        <_>
          10 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 6 -1.</_>
        <_>
          0 1 10 3 2.</_>
        <_>
          10 4 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 3 -1.</_>
        <_>
          11 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 1 4 -1.</_>
        <_>
          12 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 4 6 -1.</_>
        <_>
          10 7 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 3 18 -1.</_>
        <_>
          11 1 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 1 -1.</_>
        <_>
          6 3 1 1 3.</_></rects>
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
          1 1 4 12 -1.</_>
        <_>
          1 7 4 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 19 8 1 -1.</_>
        <_>
          3 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 4 10 -1.</_>
        <_>
          6 1 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 8 7 -1.</_>
        <_>
          11 0 4 7 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 11 4 5 -1.</_>
        <_>
          6 11 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 10 6 3 -1.</_>
        <_>
          5 12 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 19 -1.</_>
        <_>
          17 1 3 19 2.</_></rects>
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
          15 11 2 3 -1.</_>
        <_>
          16 11 1 3 2.</_></rects>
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
          0 2 1 18 -1.</_>
        <_>
          0 11 1 9 2.</_></rects>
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
          0 0 4 15 -1.</_>
        <_>
          1 0 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 6 -1.</_>
        <_>
          8 2 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 7 4 -1.</_>
        <_>
          7 6 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 10 6 -1.</_>
        <_>
          6 7 10 2 3.</_></rects>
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
          3 12 3 4 -1.</_>
        <_>
          3 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 7 4 -1.</_>
        <_>
          7 10 7 2 2.</_></rects>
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
          7 11 6 3 -1.</_>
        <_>
          7 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 1 4 -1.</_>
        <_>
          14 11 1 2 2.</_></rects>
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
          14 12 5 2 -1.</_>
        <_>
          14 12 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 1 6 -1.</_>
        <_>
          15 12 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 6 6 14 -1.</_>
        <_>
          13 6 2 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 6 5 -1.</_>
        <_>
          12 15 2 5 3.</_></rects>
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
          1 0 6 4 -1.</_>
        <_>
          1 0 3 2 2.</_>
        <_>
          4 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 2 1 -1.</_>
        <_>
          12 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 13 6 -1.</_>
        <_>
          5 2 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 7 3 -1.</_>
        <_>
          7 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 3 6 -1.</_>
        <_>
          5 10 1 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 10 6 -1.</_>
        <_>
          3 8 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 9 6 -1.</_>
        <_>
          9 5 9 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 10 -1.</_>
        <_>
          9 5 1 5 2.</_>
        <_>
          10 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 3 1 -1.</_>
        <_>
          11 4 1 1 3.</_></rects>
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
          8 0 10 2 -1.</_>
        <_>
          8 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 1 4 -1.</_>
        <_>
          10 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 6 4 -1.</_>
        <_>
          3 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 2 3 -1.</_>
        <_>
          8 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 4 6 -1.</_>
        <_>
          12 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 8 4 -1.</_>
        <_>
          9 14 4 2 2.</_>
        <_>
          13 16 4 2 2.</_></rects>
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
          7 10 4 8 -1.</_>
        <_>
          8 10 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 4 10 -1.</_>
        <_>
          10 7 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 2 -1.</_>
        <_>
          15 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 4 12 -1.</_>
        <_>
          15 3 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 4 20 -1.</_>
        <_>
          13 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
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
          15 0 5 16 -1.</_>
        <_>
          15 8 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 10 12 -1.</_>
        <_>
          5 4 5 6 2.</_>
        <_>
          10 10 5 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 1 3 14 -1.</_>
        <_>
          8 1 1 14 3.</_></rects>
      <tilted>0</tilted></_>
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
          3 12 2 8 -1.</_>
        <_>
          3 12 1 4 2.</_>
        <_>
          4 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 5 16 -1.</_>
        <_>
          8 8 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 4 6 -1.</_>
        <_>
          12 0 2 3 2.</_>
        <_>
          14 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 2 4 -1.</_>
        <_>
          1 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 6 3 -1.</_>
        <_>
          6 6 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 4 1 -1.</_>
        <_>
          7 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 3 19 -1.</_>
        <_>
          15 0 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 3 2 -1.</_>
        <_>
          9 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 7 3 -1.</_>
        <_>
          7 13 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 8 -1.</_>
        <_>
          8 13 4 4 2.</_></rects>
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
          10 0 10 2 -1.</_>
        <_>
          10 0 5 1 2.</_>
        <_>
          15 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 1 6 -1.</_>
        <_>
          14 11 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 10 8 2 -1.</_>
        <_>
          6 11 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 12 19 -1.</_>
        <_>
          6 1 4 19 3.</_></rects>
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
          17 10 2 2 -1.</_>
        <_>
          17 10 1 1 2.</_>
        <_>
          18 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 14 2 4 -1.</_>
        <_>
          17 15 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 10 -1.</_>
        <_>
          0 5 10 5 2.</_>
        <_>
          10 10 10 5 2.</_></rects>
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
          9 11 6 3 -1.</_>
        <_>
          9 11 3 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 3 -1.</_>
        <_>
          7 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 3 1 -1.</_>
        <_>
          10 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 6 2 -1.</_>
        <_>
          10 17 3 1 2.</_>
        <_>
          13 18 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 7 2 -1.</_>
        <_>
          1 18 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 11 4 -1.</_>
        <_>
          2 18 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 1 6 -1.</_>
        <_>
          4 14 1 3 2.</_></rects>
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
          15 6 2 1 -1.</_>
        <_>
          15 6 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 1 6 11 -1.</_>
        <_>
          14 3 2 11 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 13 4 1 -1.</_>
        <_>
          4 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 4 4 -1.</_>
        <_>
          11 2 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 12 9 6 -1.</_>
        <_>
          13 12 3 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 4 -1.</_>
        <_>
          6 0 4 4 2.</_></rects>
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
          0 19 20 1 -1.</_>
        <_>
          5 19 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 1 6 -1.</_>
        <_>
          15 13 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 5 3 3 -1.</_>
        <_>
          12 6 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 8 2 7 -1.</_>
        <_>
          4 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 3 5 -1.</_>
        <_>
          13 5 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 2 2 -1.</_>
        <_>
          14 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          11 4 4 15 -1.</_>
        <_>
          12 4 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 12 6 -1.</_>
        <_>
          5 6 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 6 8 -1.</_>
        <_>
          13 4 2 8 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 5 5 4 -1.</_>
        <_>
          8 6 5 2 2.</_></rects>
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
          6 3 8 12 -1.</_>
        <_>
          8 3 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 6 6 -1.</_>
        <_>
          13 8 2 6 3.</_></rects>
      <tilted>1</tilted></_>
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
          13 11 5 4 -1.</_>
        <_>
          13 11 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 11 3 6 -1.</_>
        <_>
          15 13 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 4 -1.</_>
        <_>
          1 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 18 -1.</_>
        <_>
          0 0 2 9 2.</_>
        <_>
          2 9 2 9 2.</_></rects>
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
          8 7 5 4 -1.</_>
        <_>
          8 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 10 9 -1.</_>
        <_>
          5 8 10 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 1 3 -1.</_>
        <_>
          15 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 10 10 -1.</_>
        <_>
          6 6 5 5 2.</_>
        <_>
          11 11 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 3 -1.</_>
        <_>
          4 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 4 4 -1.</_>
        <_>
          14 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 14 10 -1.</_>
        <_>
          6 9 7 5 2.</_>
        <_>
          13 14 7 5 2.</_></rects>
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
          5 13 4 3 -1.</_>
        <_>
          4 14 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 8 1 8 -1.</_>
        <_>
          12 12 1 4 2.</_></rects>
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
          2 15 1 3 -1.</_>
        <_>
          2 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 11 3 -1.</_>
        <_>
          6 12 11 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          9 12 5 2 -1.</_>
        <_>
          9 13 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 10 8 -1.</_>
        <_>
          3 9 5 4 2.</_>
        <_>
          8 13 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 3 10 -1.</_>
        <_>
          17 3 1 10 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 2 3 9 -1.</_>
        <_>
          14 3 1 9 3.</_></rects>
      <tilted>1</tilted></_>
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
          13 11 1 6 -1.</_>
        <_>
          13 11 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 12 1 6 -1.</_>
        <_>
          13 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 2 10 -1.</_>
        <_>
          14 10 1 5 2.</_>
        <_>
          15 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 6 6 -1.</_>
        <_>
          14 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 1 4 -1.</_>
        <_>
          4 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 12 15 -1.</_>
        <_>
          5 2 6 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 2 1 -1.</_>
        <_>
          7 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 6 12 -1.</_>
        <_>
          4 12 2 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 2 -1.</_>
        <_>
          9 0 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 8 2 -1.</_>
        <_>
          2 0 4 1 2.</_>
        <_>
          6 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 2 -1.</_>
        <_>
          3 0 3 1 2.</_>
        <_>
          6 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 1 3 -1.</_>
        <_>
          4 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 10 3 4 -1.</_>
        <_>
          9 11 3 2 2.</_></rects>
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
          5 8 7 12 -1.</_>
        <_>
          5 11 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 4 6 -1.</_>
        <_>
          12 12 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 1 9 8 -1.</_>
        <_>
          11 1 3 8 3.</_></rects>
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
          13 0 3 18 -1.</_>
        <_>
          14 0 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 2 1 -1.</_>
        <_>
          13 7 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 6 -1.</_>
        <_>
          7 10 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 18 4 -1.</_>
        <_>
          1 12 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 18 3 -1.</_>
        <_>
          6 12 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 1 4 -1.</_>
        <_>
          15 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 6 3 -1.</_>
        <_>
          8 14 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 3 1 -1.</_>
        <_>
          9 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 10 -1.</_>
        <_>
          9 6 1 5 2.</_>
        <_>
          10 11 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 15 2 -1.</_>
        <_>
          8 5 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 9 -1.</_>
        <_>
          9 0 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 4 -1.</_>
        <_>
          8 5 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 4 19 -1.</_>
        <_>
          9 1 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 2 2 -1.</_>
        <_>
          18 8 1 1 2.</_>
        <_>
          19 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 4 1 -1.</_>
        <_>
          14 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 3 12 -1.</_>
        <_>
          9 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 4 15 -1.</_>
        <_>
          6 10 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 1 18 -1.</_>
        <_>
          11 11 1 9 2.</_></rects>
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
          8 0 1 3 -1.</_>
        <_>
          7 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 4 -1.</_>
        <_>
          3 1 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 2 3 -1.</_>
        <_>
          16 6 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 7 9 -1.</_>
        <_>
          7 4 7 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 3 3 -1.</_>
        <_>
          4 12 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 14 8 6 -1.</_>
        <_>
          4 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 12 17 -1.</_>
        <_>
          4 2 4 17 3.</_></rects>
      <tilted>0</tilted></_>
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
          8 16 6 4 -1.</_>
        <_>
          8 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 17 4 3 -1.</_>
        <_>
          13 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 18 6 -1.</_>
        <_>
          7 3 6 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 3 9 -1.</_>
        <_>
          4 10 1 9 3.</_></rects>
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
          12 16 8 4 -1.</_>
        <_>
          12 18 8 2 2.</_></rects>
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
          2 3 11 4 -1.</_>
        <_>
          2 4 11 2 2.</_></rects>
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
          14 16 2 2 -1.</_>
        <_>
          14 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 8 2 1 -1.</_>
        <_>
          14 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 3 10 -1.</_>
        <_>
          10 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 6 -1.</_>
        <_>
          0 9 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 12 4 -1.</_>
        <_>
          7 6 12 2 2.</_></rects>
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
          2 13 10 4 -1.</_>
        <_>
          2 13 5 2 2.</_>
        <_>
          7 15 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 3 2 -1.</_>
        <_>
          6 15 3 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          4 19 6 1 -1.</_>
        <_>
          6 19 2 1 3.</_></rects>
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
          4 8 8 4 -1.</_>
        <_>
          6 10 4 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 11 6 3 -1.</_>
        <_>
          5 13 2 3 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 17 1 2 -1.</_>
        <_>
          7 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 2 -1.</_>
        <_>
          10 0 1 2 3.</_></rects>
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
          5 0 6 10 -1.</_>
        <_>
          7 0 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 9 2 -1.</_>
        <_>
          3 2 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 8 4 -1.</_>
        <_>
          5 11 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 1 -1.</_>
        <_>
          16 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 2 7 2 -1.</_>
        <_>
          12 3 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 6 4 -1.</_>
        <_>
          6 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 8 3 -1.</_>
        <_>
          6 10 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 10 8 -1.</_>
        <_>
          7 5 5 4 2.</_>
        <_>
          12 9 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 4 4 -1.</_>
        <_>
          14 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 8 4 -1.</_>
        <_>
          10 14 4 2 2.</_>
        <_>
          14 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 8 6 -1.</_>
        <_>
          7 10 4 3 2.</_>
        <_>
          11 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 4 8 -1.</_>
        <_>
          7 14 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 1 6 -1.</_>
        <_>
          5 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 3 3 -1.</_>
        <_>
          4 11 3 1 3.</_></rects>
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
          0 3 3 4 -1.</_>
        <_>
          0 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 10 -1.</_>
        <_>
          8 5 2 5 2.</_>
        <_>
          10 10 2 5 2.</_></rects>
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
          3 16 5 4 -1.</_>
        <_>
          3 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 6 12 -1.</_>
        <_>
          12 11 6 6 2.</_></rects>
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
          10 17 6 3 -1.</_>
        <_>
          12 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 3 8 -1.</_>
        <_>
          14 5 1 8 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 9 3 11 -1.</_>
        <_>
          12 9 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 3 5 -1.</_>
        <_>
          14 6 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 8 1 4 -1.</_>
        <_>
          15 9 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 1 -1.</_>
        <_>
          16 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 4 8 -1.</_>
        <_>
          15 6 2 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 5 3 12 -1.</_>
        <_>
          12 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 3 9 -1.</_>
        <_>
          17 8 1 9 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 7 3 13 -1.</_>
        <_>
          10 7 1 13 3.</_></rects>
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
          10 9 2 8 -1.</_>
        <_>
          10 9 1 4 2.</_>
        <_>
          11 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 4 1 -1.</_>
        <_>
          8 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 8 7 -1.</_>
        <_>
          11 5 4 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 10 3 7 -1.</_>
        <_>
          12 10 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 3 14 -1.</_>
        <_>
          12 6 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 15 1 2 -1.</_>
        <_>
          15 15 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 4 -1.</_>
        <_>
          10 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 10 -1.</_>
        <_>
          10 0 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 2 1 -1.</_>
        <_>
          7 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 4 10 -1.</_>
        <_>
          8 3 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 2 1 -1.</_>
        <_>
          13 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 20 6 -1.</_>
        <_>
          0 16 20 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 11 4 -1.</_>
        <_>
          6 12 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 8 2 -1.</_>
        <_>
          10 0 4 1 2.</_>
        <_>
          14 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 10 6 -1.</_>
        <_>
          7 5 10 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 6 6 4 -1.</_>
        <_>
          6 6 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 3 17 -1.</_>
        <_>
          6 3 1 17 3.</_></rects>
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
          8 10 6 3 -1.</_>
        <_>
          8 11 6 1 3.</_></rects>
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
          4 0 12 7 -1.</_>
        <_>
          7 0 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 4 2 -1.</_>
        <_>
          4 16 4 1 2.</_></rects>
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
          3 11 6 3 -1.</_>
        <_>
          2 12 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 4 -1.</_>
        <_>
          14 2 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 3 9 1 -1.</_>
        <_>
          12 3 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 1 3 -1.</_>
        <_>
          5 6 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          6 13 1 3 -1.</_>
        <_>
          6 14 1 1 3.</_></rects>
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
          14 12 2 8 -1.</_>
        <_>
          14 12 1 4 2.</_>
        <_>
          15 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 5 4 -1.</_>
        <_>
          6 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 13 6 -1.</_>
        <_>
          3 7 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 12 4 -1.</_>
        <_>
          0 14 6 2 2.</_>
        <_>
          6 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 3 3 -1.</_>
        <_>
          15 14 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 19 4 1 -1.</_>
        <_>
          14 19 2 1 2.</_></rects>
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
          16 15 3 2 -1.</_>
        <_>
          16 15 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 16 -1.</_>
        <_>
          16 1 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 2 6 -1.</_>
        <_>
          9 5 2 3 2.</_></rects>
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
          6 0 4 2 -1.</_>
        <_>
          6 0 2 1 2.</_>
        <_>
          8 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 8 -1.</_>
        <_>
          7 16 3 4 2.</_></rects>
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
          12 14 4 3 -1.</_>
        <_>
          13 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 18 2 1 -1.</_>
        <_>
          18 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 1 6 -1.</_>
        <_>
          7 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 12 -1.</_>
        <_>
          1 11 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 8 2 -1.</_>
        <_>
          3 16 4 1 2.</_>
        <_>
          7 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 2 1 -1.</_>
        <_>
          7 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 8 -1.</_>
        <_>
          14 10 4 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 10 6 6 -1.</_>
        <_>
          7 12 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 3 -1.</_>
        <_>
          4 13 4 1 3.</_></rects>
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
          3 0 6 8 -1.</_>
        <_>
          5 0 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 20 -1.</_>
        <_>
          4 0 2 20 3.</_></rects>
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
          8 9 6 4 -1.</_>
        <_>
          8 10 6 2 2.</_></rects>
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
          5 7 8 4 -1.</_>
        <_>
          5 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 18 3 -1.</_>
        <_>
          6 15 6 1 9.</_></rects>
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
          8 8 1 12 -1.</_>
        <_>
          8 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 20 3 -1.</_>
        <_>
          10 15 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 16 -1.</_>
        <_>
          18 11 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 8 6 -1.</_>
        <_>
          4 7 8 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 1 4 19 -1.</_>
        <_>
          14 1 2 19 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 6 2 12 -1.</_>
        <_>
          6 6 1 6 2.</_>
        <_>
          7 12 1 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 9 3 11 -1.</_>
        <_>
          9 9 1 11 3.</_></rects>
      <tilted>0</tilted></_>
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
          4 2 13 4 -1.</_>
        <_>
          4 3 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 11 6 -1.</_>
        <_>
          5 4 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 1 -1.</_>
        <_>
          14 6 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          1 0 12 4 -1.</_>
        <_>
          1 1 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 3 -1.</_>
        <_>
          6 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 16 2 -1.</_>
        <_>
          3 1 8 1 2.</_>
        <_>
          11 2 8 1 2.</_></rects>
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
          4 15 6 5 -1.</_>
        <_>
          6 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 4 9 -1.</_>
        <_>
          6 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 16 19 -1.</_>
        <_>
          12 1 8 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 3 3 -1.</_>
        <_>
          8 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 14 1 4 -1.</_>
        <_>
          15 15 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 1 3 -1.</_>
        <_>
          4 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 10 -1.</_>
        <_>
          8 14 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 6 4 -1.</_>
        <_>
          7 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 1 6 -1.</_>
        <_>
          5 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 5 4 -1.</_>
        <_>
          7 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 9 -1.</_>
        <_>
          13 0 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 2 1 -1.</_>
        <_>
          8 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 1 -1.</_>
        <_>
          8 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 10 8 -1.</_>
        <_>
          4 8 5 4 2.</_>
        <_>
          9 12 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 4 8 -1.</_>
        <_>
          10 3 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 3 3 -1.</_>
        <_>
          5 7 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 7 -1.</_>
        <_>
          8 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 3 13 -1.</_>
        <_>
          9 5 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 2 3 -1.</_>
        <_>
          15 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 2 10 -1.</_>
        <_>
          10 6 1 5 2.</_>
        <_>
          11 11 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 11 -1.</_>
        <_>
          8 7 1 11 3.</_></rects>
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
          8 3 4 6 -1.</_>
        <_>
          9 3 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 6 10 -1.</_>
        <_>
          12 4 2 10 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 18 -1.</_>
        <_>
          5 1 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 3 12 -1.</_>
        <_>
          13 9 3 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 14 -1.</_>
        <_>
          16 7 4 7 2.</_></rects>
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
          3 0 4 6 -1.</_>
        <_>
          3 0 2 3 2.</_>
        <_>
          5 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 4 8 -1.</_>
        <_>
          3 2 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 1 3 -1.</_>
        <_>
          5 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 11 12 9 -1.</_>
        <_>
          4 14 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 2 1 -1.</_>
        <_>
          1 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 2 8 -1.</_>
        <_>
          2 10 1 4 2.</_>
        <_>
          3 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 4 2 -1.</_>
        <_>
          3 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 9 1 -1.</_>
        <_>
          3 14 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 8 -1.</_>
        <_>
          7 9 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 2 2 -1.</_>
        <_>
          11 4 1 1 2.</_>
        <_>
          12 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 4 1 -1.</_>
        <_>
          9 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 3 5 -1.</_>
        <_>
          13 4 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 7 8 4 -1.</_>
        <_>
          7 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 17 6 3 -1.</_>
        <_>
          13 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 1 -1.</_>
        <_>
          8 0 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 20 8 -1.</_>
        <_>
          5 12 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 5 20 -1.</_>
        <_>
          8 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 2 4 -1.</_>
        <_>
          10 5 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 14 12 1 -1.</_>
        <_>
          3 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 4 7 -1.</_>
        <_>
          10 3 2 7 2.</_></rects>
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
          11 19 8 1 -1.</_>
        <_>
          13 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 10 -1.</_>
        <_>
          16 4 2 10 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          18 13 2 7 -1.</_>
        <_>
          19 13 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 2 -1.</_>
        <_>
          5 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 9 -1.</_>
        <_>
          9 5 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 4 3 -1.</_>
        <_>
          4 14 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 3 -1.</_>
        <_>
          8 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 1 -1.</_>
        <_>
          7 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 2 9 1 -1.</_>
        <_>
          5 2 3 1 3.</_></rects>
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
          14 10 4 5 -1.</_>
        <_>
          15 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 12 -1.</_>
        <_>
          7 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 10 -1.</_>
        <_>
          1 5 2 5 2.</_></rects>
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
          10 2 4 15 -1.</_>
        <_>
          11 2 2 15 2.</_></rects>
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
          12 0 6 10 -1.</_>
        <_>
          14 0 2 10 3.</_></rects>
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
          6 7 7 6 -1.</_>
        <_>
          6 9 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 3 3 -1.</_>
        <_>
          13 7 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 2 8 -1.</_>
        <_>
          4 12 1 4 2.</_>
        <_>
          5 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 2 2 -1.</_>
        <_>
          6 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 2 9 -1.</_>
        <_>
          6 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 9 3 -1.</_>
        <_>
          4 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 1 2 -1.</_>
        <_>
          6 8 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 6 -1.</_>
        <_>
          8 0 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 1 -1.</_>
        <_>
          7 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 10 3 3 -1.</_>
        <_>
          2 11 3 1 3.</_></rects>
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
          7 9 8 1 -1.</_>
        <_>
          7 9 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 14 2 2 -1.</_>
        <_>
          12 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 19 2 -1.</_>
        <_>
          0 19 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 12 4 -1.</_>
        <_>
          7 14 6 2 2.</_>
        <_>
          13 16 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 1 4 -1.</_>
        <_>
          14 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 4 8 -1.</_>
        <_>
          10 10 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 4 2 -1.</_>
        <_>
          13 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 13 4 -1.</_>
        <_>
          1 2 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 14 4 -1.</_>
        <_>
          3 2 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 8 6 -1.</_>
        <_>
          9 2 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 2 1 -1.</_>
        <_>
          14 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 8 -1.</_>
        <_>
          7 11 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 8 15 -1.</_>
        <_>
          9 9 8 5 3.</_></rects>
      <tilted>0</tilted></_>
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
          5 5 10 4 -1.</_>
        <_>
          5 6 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 3 3 -1.</_>
        <_>
          6 6 1 1 9.</_></rects>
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
          11 3 4 17 -1.</_>
        <_>
          12 3 2 17 2.</_></rects>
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
          5 13 9 2 -1.</_>
        <_>
          5 14 9 1 2.</_></rects>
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
          6 13 6 2 -1.</_>
        <_>
          6 13 3 1 2.</_>
        <_>
          9 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 6 1 -1.</_>
        <_>
          6 12 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 7 2 11 -1.</_>
        <_>
          14 7 1 11 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 14 4 6 -1.</_>
        <_>
          5 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 4 3 -1.</_>
        <_>
          5 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 18 -1.</_>
        <_>
          0 2 10 9 2.</_>
        <_>
          10 11 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 3 2 -1.</_>
        <_>
          8 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 19 14 -1.</_>
        <_>
          0 11 19 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 2 2 -1.</_>
        <_>
          7 3 1 1 2.</_>
        <_>
          8 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 5 -1.</_>
        <_>
          10 0 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 4 4 1 -1.</_>
        <_>
          7 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 12 6 -1.</_>
        <_>
          8 6 4 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 4 7 -1.</_>
        <_>
          9 3 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 4 -1.</_>
        <_>
          18 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 9 10 -1.</_>
        <_>
          13 0 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 6 4 -1.</_>
        <_>
          5 9 3 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 12 6 2 -1.</_>
        <_>
          4 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 11 6 -1.</_>
        <_>
          4 3 11 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 10 4 4 -1.</_>
        <_>
          9 10 2 2 2.</_>
        <_>
          11 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 3 11 -1.</_>
        <_>
          7 6 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 3 -1.</_>
        <_>
          7 15 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 2 8 -1.</_>
        <_>
          7 9 1 4 2.</_>
        <_>
          8 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 8 19 -1.</_>
        <_>
          13 1 4 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 18 9 -1.</_>
        <_>
          7 11 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 10 6 -1.</_>
        <_>
          7 3 10 2 3.</_></rects>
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
          13 12 4 3 -1.</_>
        <_>
          13 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 15 6 -1.</_>
        <_>
          3 12 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 6 6 -1.</_>
        <_>
          8 10 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 2 4 -1.</_>
        <_>
          0 9 2 2 2.</_></rects>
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
          9 18 9 2 -1.</_>
        <_>
          12 18 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 2 9 -1.</_>
        <_>
          4 11 1 9 2.</_></rects>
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
          16 15 4 5 -1.</_>
        <_>
          18 15 2 5 2.</_></rects>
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
          7 0 1 2 -1.</_>
        <_>
          7 0 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 15 2 1 -1.</_>
        <_>
          6 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 17 2 -1.</_>
        <_>
          1 2 17 1 2.</_></rects>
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
          3 15 4 3 -1.</_>
        <_>
          3 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 6 8 -1.</_>
        <_>
          5 6 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 9 -1.</_>
        <_>
          15 0 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 9 -1.</_>
        <_>
          6 3 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 10 2 -1.</_>
        <_>
          1 0 5 1 2.</_>
        <_>
          6 1 5 1 2.</_></rects>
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
          16 11 2 4 -1.</_>
        <_>
          16 11 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 13 4 3 -1.</_>
        <_>
          4 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 3 3 -1.</_>
        <_>
          3 15 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 4 3 -1.</_>
        <_>
          8 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 4 8 -1.</_>
        <_>
          8 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 9 6 -1.</_>
        <_>
          7 4 9 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          19 0 1 14 -1.</_>
        <_>
          19 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 2 10 -1.</_>
        <_>
          5 10 1 5 2.</_>
        <_>
          6 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 4 4 -1.</_>
        <_>
          12 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 8 6 -1.</_>
        <_>
          10 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 8 -1.</_>
        <_>
          8 6 2 4 2.</_>
        <_>
          10 10 2 4 2.</_></rects>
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
          5 10 3 8 -1.</_>
        <_>
          6 10 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 7 -1.</_>
        <_>
          6 13 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 2 1 -1.</_>
        <_>
          5 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 19 2 -1.</_>
        <_>
          0 1 19 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 4 18 -1.</_>
        <_>
          3 2 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 6 -1.</_>
        <_>
          6 2 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 3 4 -1.</_>
        <_>
          8 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 4 3 -1.</_>
        <_>
          4 14 4 1 3.</_></rects>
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
          10 19 4 1 -1.</_>
        <_>
          12 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 20 -1.</_>
        <_>
          9 0 5 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 3 8 -1.</_>
        <_>
          10 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 7 2 -1.</_>
        <_>
          7 15 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 3 3 -1.</_>
        <_>
          10 14 1 1 9.</_></rects>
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
          8 7 4 6 -1.</_>
        <_>
          9 7 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 6 -1.</_>
        <_>
          9 8 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 8 12 -1.</_>
        <_>
          8 4 4 12 2.</_></rects>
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
          4 12 4 1 -1.</_>
        <_>
          6 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 8 -1.</_>
        <_>
          4 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 18 -1.</_>
        <_>
          10 0 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 7 3 -1.</_>
        <_>
          6 2 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 3 -1.</_>
        <_>
          18 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 14 -1.</_>
        <_>
          7 7 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 6 7 -1.</_>
        <_>
          12 6 2 7 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 2 4 8 -1.</_>
        <_>
          8 2 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 3 3 -1.</_>
        <_>
          3 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 16 3 -1.</_>
        <_>
          3 11 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 8 1 -1.</_>
        <_>
          8 10 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 15 2 2 -1.</_>
        <_>
          13 15 1 2 2.</_></rects>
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
          5 8 2 12 -1.</_>
        <_>
          5 8 1 6 2.</_>
        <_>
          6 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 2 2 -1.</_>
        <_>
          8 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 4 4 -1.</_>
        <_>
          12 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 1 3 -1.</_>
        <_>
          15 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 2 -1.</_>
        <_>
          13 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 19 6 -1.</_>
        <_>
          0 13 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 1 6 -1.</_>
        <_>
          12 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 1 4 -1.</_>
        <_>
          9 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 4 3 -1.</_>
        <_>
          10 12 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 13 9 3 -1.</_>
        <_>
          6 14 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 4 4 2 -1.</_>
        <_>
          15 5 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 9 4 -1.</_>
        <_>
          5 14 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 3 16 -1.</_>
        <_>
          11 4 1 16 3.</_></rects>
      <tilted>0</tilted></_>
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
          15 0 2 2 -1.</_>
        <_>
          15 0 1 2 2.</_></rects>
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
          6 6 10 12 -1.</_>
        <_>
          6 6 5 6 2.</_>
        <_>
          11 12 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 7 3 -1.</_>
        <_>
          4 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 4 12 -1.</_>
        <_>
          3 11 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 4 8 -1.</_>
        <_>
          1 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 3 4 -1.</_>
        <_>
          15 7 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 10 5 4 -1.</_>
        <_>
          9 10 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 2 -1.</_>
        <_>
          9 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 8 8 -1.</_>
        <_>
          8 7 4 4 2.</_>
        <_>
          12 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 3 6 -1.</_>
        <_>
          8 14 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 19 14 -1.</_>
        <_>
          0 7 19 7 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
