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
  <stageNum>16</stageNum>
  <stages>
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.2855489142239094e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 7.3981904983520508e-01</internalNodes>
          <leafValues>
            -1.6377571225166321e-01 7.7927064895629883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 3.8479421287775040e-02</internalNodes>
          <leafValues>
            -1.7196483910083771e-01 4.8912024497985840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -2.8551515191793442e-02</internalNodes>
          <leafValues>
            5.2074420452117920e-01 -2.1182589232921600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 3.5401120781898499e-02</internalNodes>
          <leafValues>
            -1.8837764859199524e-01 4.6233391761779785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -5.5019679712131619e-04</internalNodes>
          <leafValues>
            3.3950078487396240e-01 -2.1415577828884125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 7.9385153949260712e-03</internalNodes>
          <leafValues>
            -2.1230348944664001e-01 3.9681267738342285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -3.3741721417754889e-03</internalNodes>
          <leafValues>
            -6.1320304870605469e-01 1.5653455257415771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -9.5263831317424774e-03</internalNodes>
          <leafValues>
            3.9160677790641785e-01 -1.9211086630821228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.4203554019331932e-02</internalNodes>
          <leafValues>
            -1.6137842833995819e-01 5.4091596603393555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.8821583837270737e-02</internalNodes>
          <leafValues>
            3.9866682887077332e-01 -1.3256475329399109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -3.7973388098180294e-03</internalNodes>
          <leafValues>
            3.4570330381393433e-01 -1.8784004449844360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -6.5329670906066895e-03</internalNodes>
          <leafValues>
            3.3841845393180847e-01 -1.5667492151260376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.6695287777110934e-03</internalNodes>
          <leafValues>
            -7.8213644027709961e-01 7.4450053274631500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -9.0154577046632767e-03</internalNodes>
          <leafValues>
            -7.0749348402023315e-01 5.7596672326326370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 3.8374436553567648e-03</internalNodes>
          <leafValues>
            -1.4644773304462433e-01 3.5014244914054871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -8.7326541543006897e-03</internalNodes>
          <leafValues>
            2.6447892189025879e-01 -2.0094075798988342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -3.3969734795391560e-03</internalNodes>
          <leafValues>
            3.7034213542938232e-01 -1.3013568520545959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.0506067425012589e-02</internalNodes>
          <leafValues>
            -7.5673717260360718e-01 5.1949415355920792e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -6.1648124828934669e-03</internalNodes>
          <leafValues>
            4.5997205376625061e-01 -1.0537018626928329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -1.8748367438092828e-04</internalNodes>
          <leafValues>
            -3.2409876585006714e-01 1.6604995727539062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 1.5115431509912014e-02</internalNodes>
          <leafValues>
            -1.2672819197177887e-01 3.6918649077415466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 2.9713436961174011e-03</internalNodes>
          <leafValues>
            7.5358510017395020e-02 -5.3919410705566406e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.2120010703802109e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 22 -4.6883415430784225e-02</internalNodes>
          <leafValues>
            -8.4017926454544067e-01 2.4136450886726379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -6.0225620865821838e-02</internalNodes>
          <leafValues>
            -8.5737138986587524e-01 1.9514717161655426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 1.0120353102684021e-01</internalNodes>
          <leafValues>
            -2.2558258473873138e-01 8.2635533809661865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -1.7767470329999924e-02</internalNodes>
          <leafValues>
            -7.3178511857986450e-01 2.1152955293655396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -4.7805793583393097e-02</internalNodes>
          <leafValues>
            -8.3915698528289795e-01 1.4355568587779999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -1.5766513347625732e-01</internalNodes>
          <leafValues>
            8.2746398448944092e-01 -1.8484531342983246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -3.6076985299587250e-02</internalNodes>
          <leafValues>
            -8.2986241579055786e-01 1.8145011365413666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 1.3481934368610382e-01</internalNodes>
          <leafValues>
            -2.0757764577865601e-01 7.2806954383850098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -4.8459045588970184e-02</internalNodes>
          <leafValues>
            -7.8224635124206543e-01 1.6630238294601440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.7278119921684265e-01</internalNodes>
          <leafValues>
            7.9626940190792084e-02 -9.2983424663543701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.5518830716609955e-01</internalNodes>
          <leafValues>
            7.3757164180278778e-02 -8.6584019660949707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -2.3783884942531586e-02</internalNodes>
          <leafValues>
            -7.0751416683197021e-01 1.4336346089839935e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.4281507246196270e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 1.3535723090171814e-01</internalNodes>
          <leafValues>
            -1.7238529026508331e-01 7.1772807836532593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -5.2093109115958214e-04</internalNodes>
          <leafValues>
            -5.2629917860031128e-01 1.9994036853313446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -3.5724630579352379e-03</internalNodes>
          <leafValues>
            -7.3719984292984009e-01 1.2871906161308289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -4.7657787799835205e-02</internalNodes>
          <leafValues>
            5.3836560249328613e-01 -1.6856889426708221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -3.2250939402729273e-03</internalNodes>
          <leafValues>
            -5.1891940832138062e-01 1.6120237112045288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -6.9479783996939659e-04</internalNodes>
          <leafValues>
            -4.4036984443664551e-01 1.7911523580551147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -3.9620876312255859e-02</internalNodes>
          <leafValues>
            5.5112093687057495e-01 -1.4414240419864655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 1.8792352080345154e-01</internalNodes>
          <leafValues>
            -1.0767299681901932e-01 6.7643493413925171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.1344103515148163e-01</internalNodes>
          <leafValues>
            -1.7317940294742584e-01 4.0444603562355042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -2.5810389779508114e-03</internalNodes>
          <leafValues>
            3.5710567235946655e-01 -1.5983329713344574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -7.8233552630990744e-04</internalNodes>
          <leafValues>
            -4.4254726171493530e-01 1.4674969017505646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -3.2267990172840655e-04</internalNodes>
          <leafValues>
            -3.1303563714027405e-01 1.6989269852638245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -5.8898539282381535e-04</internalNodes>
          <leafValues>
            -3.5128435492515564e-01 1.5111936628818512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 3.7517786026000977e-02</internalNodes>
          <leafValues>
            -1.0188150405883789e-01 5.8362698554992676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 6.4425445161759853e-03</internalNodes>
          <leafValues>
            -1.2966877222061157e-01 3.8430199027061462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -6.8873446434736252e-04</internalNodes>
          <leafValues>
            -4.8758605122566223e-01 1.0177655518054962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -8.3036045543849468e-04</internalNodes>
          <leafValues>
            -2.7364128828048706e-01 1.8821801245212555e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -1.1236560344696045e-01</internalNodes>
          <leafValues>
            5.4060202836990356e-01 -9.3401558697223663e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -8.6050319671630859e-01</internalNodes>
          <leafValues>
            9.0793627500534058e-01 -5.0273202359676361e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 2.2266741842031479e-02</internalNodes>
          <leafValues>
            8.8726818561553955e-02 -6.7605018615722656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -4.9115758389234543e-02</internalNodes>
          <leafValues>
            -7.0835435390472412e-01 5.1172379404306412e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 4.3985545635223389e-02</internalNodes>
          <leafValues>
            -1.0754213482141495e-01 4.4077306985855103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -1.6969352960586548e-02</internalNodes>
          <leafValues>
            4.0577983856201172e-01 -1.1218567192554474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -1.5488446690142155e-02</internalNodes>
          <leafValues>
            -4.1834214329719543e-01 1.1357726156711578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 7.6059930026531219e-02</internalNodes>
          <leafValues>
            4.8817701637744904e-02 -7.7154386043548584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 5.6736888363957405e-03</internalNodes>
          <leafValues>
            6.4926631748676300e-02 -6.0992628335952759e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.2963186874985695e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 60 -7.0156250149011612e-04</internalNodes>
          <leafValues>
            -5.9611994028091431e-01 1.3892313838005066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 1.2610837817192078e-01</internalNodes>
          <leafValues>
            -1.0795487463474274e-01 8.0869388580322266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 4.9758631736040115e-02</internalNodes>
          <leafValues>
            -1.6146765649318695e-01 5.0861787796020508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -4.2910021147690713e-04</internalNodes>
          <leafValues>
            -4.8396232724189758e-01 2.0190824568271637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 8.9634361211210489e-04</internalNodes>
          <leafValues>
            1.1255648732185364e-01 -5.7732188701629639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -3.0785542912781239e-04</internalNodes>
          <leafValues>
            -3.5834506154060364e-01 2.0531372725963593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -3.0731249600648880e-02</internalNodes>
          <leafValues>
            4.1762799024581909e-01 -1.6226732730865479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -4.3973408639431000e-02</internalNodes>
          <leafValues>
            4.6636512875556946e-01 -9.6466071903705597e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -5.9522455558180809e-04</internalNodes>
          <leafValues>
            -5.0991082191467285e-01 9.4317950308322906e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -3.1237671151757240e-02</internalNodes>
          <leafValues>
            5.6757837533950806e-01 -1.0555130988359451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -1.0906933806836605e-02</internalNodes>
          <leafValues>
            3.4312742948532104e-01 -1.7001874744892120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -4.8716115998104215e-04</internalNodes>
          <leafValues>
            -3.8407444953918457e-01 1.5597511827945709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -3.9355747867375612e-04</internalNodes>
          <leafValues>
            -3.8994735479354858e-01 1.2032700330018997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -4.0824318421073258e-04</internalNodes>
          <leafValues>
            -3.7570157647132874e-01 1.3535530865192413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -1.4743717387318611e-02</internalNodes>
          <leafValues>
            4.1760769486427307e-01 -1.3520832359790802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 1.1723434552550316e-02</internalNodes>
          <leafValues>
            -1.2621676921844482e-01 3.4210634231567383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -2.8198392828926444e-04</internalNodes>
          <leafValues>
            -3.1825006008148193e-01 1.3443963229656219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 1.4610433951020241e-02</internalNodes>
          <leafValues>
            -1.0912044346332550e-01 4.0263822674751282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 1.2755035422742367e-02</internalNodes>
          <leafValues>
            -1.1692766100168228e-01 3.7976631522178650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 7.1306712925434113e-03</internalNodes>
          <leafValues>
            1.0046195238828659e-01 -4.6212646365165710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -5.6327447295188904e-02</internalNodes>
          <leafValues>
            6.1459565162658691e-01 -7.9732611775398254e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -9.7735587041825056e-04</internalNodes>
          <leafValues>
            2.8971222043037415e-01 -1.5306578576564789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 1.1562951840460300e-02</internalNodes>
          <leafValues>
            -1.3951352238655090e-01 3.0948886275291443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 5.2641262300312519e-04</internalNodes>
          <leafValues>
            1.0161937028169632e-01 -4.3812334537506104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.9862729823216796e-04</internalNodes>
          <leafValues>
            1.8234653770923615e-01 -1.9467833638191223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 1.1253937147557735e-02</internalNodes>
          <leafValues>
            -1.3841770589351654e-01 3.1013521552085876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -4.3213431490585208e-04</internalNodes>
          <leafValues>
            -3.1084060668945312e-01 1.2524875998497009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 3.5852715373039246e-02</internalNodes>
          <leafValues>
            -9.5641210675239563e-02 3.9090433716773987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 2.0602252334356308e-05</internalNodes>
          <leafValues>
            -2.4321810901165009e-01 1.5572552382946014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.6369046643376350e-02</internalNodes>
          <leafValues>
            4.0960735082626343e-01 -9.6345029771327972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -2.2326147882267833e-04</internalNodes>
          <leafValues>
            -2.5815385580062866e-01 1.5888644754886627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 7.8193685039877892e-03</internalNodes>
          <leafValues>
            -1.1061605066061020e-01 3.6324498057365417e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>32</maxWeakCount>
      <stageThreshold>-1.1364757008850574e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 8.6503505706787109e-01</internalNodes>
          <leafValues>
            -1.2175962328910828e-01 6.8281936645507812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -1.4651298988610506e-03</internalNodes>
          <leafValues>
            2.7635464072227478e-01 -1.9691044092178345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 7.1033380925655365e-02</internalNodes>
          <leafValues>
            -1.6491536796092987e-01 4.5587044954299927e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 1.1201621964573860e-03</internalNodes>
          <leafValues>
            1.0318637639284134e-01 -6.0404133796691895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -3.7970463745296001e-04</internalNodes>
          <leafValues>
            -4.0686151385307312e-01 1.4104266464710236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -5.8432376384735107e-01</internalNodes>
          <leafValues>
            -7.5612038373947144e-01 6.3197799026966095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -2.5783104356378317e-03</internalNodes>
          <leafValues>
            2.9358837008476257e-01 -1.8281313776969910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -2.7321008965373039e-03</internalNodes>
          <leafValues>
            2.7204886078834534e-01 -1.8570876121520996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -9.2439225409179926e-04</internalNodes>
          <leafValues>
            -4.9436607956886292e-01 1.1377154290676117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 -1.3850738294422626e-02</internalNodes>
          <leafValues>
            2.9455950856208801e-01 -1.6797675192356110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 3.2376921735703945e-03</internalNodes>
          <leafValues>
            -1.4046575129032135e-01 3.1861475110054016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 1.4895254280418158e-03</internalNodes>
          <leafValues>
            7.1916192770004272e-02 -6.2004929780960083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -2.2826394997537136e-03</internalNodes>
          <leafValues>
            2.7191847562789917e-01 -1.4231911301612854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -3.4087657695636153e-04</internalNodes>
          <leafValues>
            2.2296114265918732e-01 -1.7095918953418732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 2.1422649733722210e-03</internalNodes>
          <leafValues>
            6.9457203149795532e-02 -6.5206801891326904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.3793110847473145e-03</internalNodes>
          <leafValues>
            -1.6723512113094330e-01 2.5828057527542114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -3.6386065185070038e-02</internalNodes>
          <leafValues>
            4.9801450967788696e-01 -5.8464147150516510e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -1.0946141555905342e-03</internalNodes>
          <leafValues>
            -6.4503967761993408e-01 6.0221780091524124e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -8.6154071614146233e-03</internalNodes>
          <leafValues>
            3.3088859915733337e-01 -1.2109795957803726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -6.7802169360220432e-04</internalNodes>
          <leafValues>
            -4.1865327954292297e-01 1.1251287162303925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -2.0599854178726673e-03</internalNodes>
          <leafValues>
            2.5555378198623657e-01 -1.6699703037738800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -1.1686047073453665e-03</internalNodes>
          <leafValues>
            -4.0173834562301636e-01 1.1166117340326309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1.2429653666913509e-02</internalNodes>
          <leafValues>
            -1.4521305263042450e-01 3.3228230476379395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -5.0239608390256763e-04</internalNodes>
          <leafValues>
            2.5635772943496704e-01 -1.5201172232627869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 5.6051778793334961e-01</internalNodes>
          <leafValues>
            -4.9349993467330933e-02 7.8148597478866577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 2.6680207811295986e-03</internalNodes>
          <leafValues>
            6.8090170621871948e-02 -5.8711743354797363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 1.3582301326096058e-03</internalNodes>
          <leafValues>
            6.0615781694650650e-02 -4.5391952991485596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 6.5116332843899727e-03</internalNodes>
          <leafValues>
            -1.1978892236948013e-01 2.6869532465934753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -3.0521838925778866e-04</internalNodes>
          <leafValues>
            1.9713537395000458e-01 -1.4357490837574005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -6.2558382749557495e-02</internalNodes>
          <leafValues>
            1.9441834092140198e-01 -1.7861360311508179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -7.1647062897682190e-02</internalNodes>
          <leafValues>
            2.4384213984012604e-01 -1.2220452725887299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.4349710196256638e-02</internalNodes>
          <leafValues>
            -1.0597344487905502e-01 2.8150030970573425e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.2360027749091387e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 117 -1.8284426769241691e-03</internalNodes>
          <leafValues>
            3.0043858289718628e-01 -2.5183823704719543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 1.0556477354839444e-03</internalNodes>
          <leafValues>
            -2.1454244852066040e-01 2.8066101670265198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.3099286772776395e-04</internalNodes>
          <leafValues>
            -3.5161128640174866e-01 1.3583068549633026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 1.3143809512257576e-02</internalNodes>
          <leafValues>
            1.0419972985982895e-01 -7.3704910278320312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.1548712849617004e-02</internalNodes>
          <leafValues>
            -6.7361599206924438e-01 2.4329693987965584e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -1.4618653804063797e-03</internalNodes>
          <leafValues>
            2.9051461815834045e-01 -1.5687118470668793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 1.4488874003291130e-03</internalNodes>
          <leafValues>
            -1.7845565080642700e-01 2.7799236774444580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -9.8365847952663898e-04</internalNodes>
          <leafValues>
            2.9160344600677490e-01 -1.4230193197727203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -7.0881944894790649e-01</internalNodes>
          <leafValues>
            5.1206368207931519e-01 -7.4705734848976135e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.0019734036177397e-03</internalNodes>
          <leafValues>
            -3.7284669280052185e-01 1.0733358561992645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -3.6221020855009556e-04</internalNodes>
          <leafValues>
            2.0889146625995636e-01 -1.7297694087028503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -4.2075008968822658e-04</internalNodes>
          <leafValues>
            -2.8268533945083618e-01 1.2239540368318558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -1.9789617508649826e-03</internalNodes>
          <leafValues>
            2.4308307468891144e-01 -1.4293488860130310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -8.6611732840538025e-03</internalNodes>
          <leafValues>
            -5.2570211887359619e-01 8.7044484913349152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 1.1322444304823875e-02</internalNodes>
          <leafValues>
            -1.2151813507080078e-01 3.0977052450180054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -8.5030402988195419e-03</internalNodes>
          <leafValues>
            3.9230310916900635e-01 -9.6381172537803650e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -1.5214183926582336e-01</internalNodes>
          <leafValues>
            5.1276952028274536e-01 -5.4788630455732346e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.0412767529487610e-01</internalNodes>
          <leafValues>
            3.6389330029487610e-01 -8.2757122814655304e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -2.6486962451599538e-04</internalNodes>
          <leafValues>
            -2.9458230733871460e-01 1.0434614866971970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -2.3307974915951490e-03</internalNodes>
          <leafValues>
            1.9133549928665161e-01 -1.4162418246269226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -5.1924888975918293e-04</internalNodes>
          <leafValues>
            -2.4728742241859436e-01 1.0690421611070633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 2.0534265786409378e-03</internalNodes>
          <leafValues>
            -1.0153162479400635e-01 2.4718430638313293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -1.6810540109872818e-03</internalNodes>
          <leafValues>
            2.0897425711154938e-01 -1.4851298928260803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -1.6417980077676475e-05</internalNodes>
          <leafValues>
            1.7045147716999054e-01 -1.6763785481452942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 1.2286712881177664e-03</internalNodes>
          <leafValues>
            -1.3624148070812225e-01 2.1048688888549805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -4.2248220415785909e-04</internalNodes>
          <leafValues>
            -3.1484049558639526e-01 1.0589151829481125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 4.2847706936299801e-03</internalNodes>
          <leafValues>
            -9.1174766421318054e-02 3.5226032137870789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -4.9894081894308329e-04</internalNodes>
          <leafValues>
            -3.2634231448173523e-01 8.8962912559509277e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -7.6540268957614899e-02</internalNodes>
          <leafValues>
            -7.6527994871139526e-01 2.6425780728459358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 9.8499804735183716e-02</internalNodes>
          <leafValues>
            -4.2326699942350388e-02 6.6059261560440063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 2.8222198598086834e-03</internalNodes>
          <leafValues>
            -1.1025575548410416e-01 2.1926762163639069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -1.4784618280827999e-02</internalNodes>
          <leafValues>
            1.6055865585803986e-01 -1.5712992846965790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -4.8545782919973135e-04</internalNodes>
          <leafValues>
            -2.9221644997596741e-01 9.0272232890129089e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 1.0293915402144194e-03</internalNodes>
          <leafValues>
            -1.4019098877906799e-01 1.9011750817298889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -4.2973004747182131e-04</internalNodes>
          <leafValues>
            -2.4300783872604370e-01 1.1296636611223221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -5.4317126050591469e-03</internalNodes>
          <leafValues>
            2.6750418543815613e-01 -9.8045781254768372e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 8.4711015224456787e-02</internalNodes>
          <leafValues>
            3.7100568413734436e-02 -7.3587328195571899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 7.3719298839569092e-01</internalNodes>
          <leafValues>
            -4.2350161820650101e-02 6.2025672197341919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 1.7335307784378529e-03</internalNodes>
          <leafValues>
            -1.0977579653263092e-01 2.0993626117706299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 2.0497728139162064e-02</internalNodes>
          <leafValues>
            2.9064692556858063e-02 -8.7012857198715210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -5.3631290793418884e-02</internalNodes>
          <leafValues>
            2.0997205376625061e-01 -1.1096269637346268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -2.7284410316497087e-04</internalNodes>
          <leafValues>
            1.8989713490009308e-01 -1.5414839982986450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -7.2076683863997459e-04</internalNodes>
          <leafValues>
            -3.2981798052787781e-01 7.6710358262062073e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 2.4663964286446571e-03</internalNodes>
          <leafValues>
            -1.1075061559677124e-01 2.2875502705574036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 8.8627547025680542e-02</internalNodes>
          <leafValues>
            -3.2879024744033813e-02 6.6832590103149414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 4.0523828938603401e-03</internalNodes>
          <leafValues>
            -1.3000035285949707e-01 1.7806114256381989e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>58</maxWeakCount>
      <stageThreshold>-1.1418097168207169e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 163 -1.0055530583485961e-04</internalNodes>
          <leafValues>
            2.4192087352275848e-01 -2.9788026213645935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 1.4655940467491746e-03</internalNodes>
          <leafValues>
            6.7327268421649933e-02 -6.5303635597229004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 2.1506138145923615e-03</internalNodes>
          <leafValues>
            -1.4037938416004181e-01 3.3107104897499084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 5.0484491512179375e-03</internalNodes>
          <leafValues>
            5.1764968782663345e-02 -5.1768571138381958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -5.1355990581214428e-04</internalNodes>
          <leafValues>
            2.3598808050155640e-01 -1.6687270998954773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 5.7581160217523575e-03</internalNodes>
          <leafValues>
            2.6115622371435165e-02 -5.1583832502365112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -4.9326370935887098e-04</internalNodes>
          <leafValues>
            -3.7509024143218994e-01 1.1721791326999664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -3.4271890763193369e-04</internalNodes>
          <leafValues>
            1.9619546830654144e-01 -1.8065182864665985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 4.7770068049430847e-03</internalNodes>
          <leafValues>
            -8.1374309957027435e-02 3.2381209731101990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 5.7168342173099518e-03</internalNodes>
          <leafValues>
            1.3536281883716583e-01 -2.1632529795169830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -6.7281880183145404e-04</internalNodes>
          <leafValues>
            -3.4917238354682922e-01 9.9850282073020935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -3.5079612280242145e-04</internalNodes>
          <leafValues>
            1.6781446337699890e-01 -1.5685848891735077e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -2.1792329847812653e-02</internalNodes>
          <leafValues>
            -6.3520562648773193e-01 4.1608665138483047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 1.5089316293597221e-02</internalNodes>
          <leafValues>
            -7.6407574117183685e-02 3.3195075392723083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -1.4332566410303116e-02</internalNodes>
          <leafValues>
            2.7790877223014832e-01 -1.2085866183042526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -3.8906006375327706e-04</internalNodes>
          <leafValues>
            -2.8992870450019836e-01 1.0770493745803833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 3.0472183134406805e-03</internalNodes>
          <leafValues>
            -1.3596878945827484e-01 2.1350759267807007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -5.3963536629453301e-04</internalNodes>
          <leafValues>
            -2.7116605639457703e-01 1.2003067880868912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -7.0503359893336892e-04</internalNodes>
          <leafValues>
            1.8929624557495117e-01 -1.4627376198768616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -4.6357139945030212e-02</internalNodes>
          <leafValues>
            4.0928632020950317e-01 -8.0515764653682709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -4.6988250687718391e-04</internalNodes>
          <leafValues>
            -2.4381586909294128e-01 1.2990041077136993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 5.8223446831107140e-03</internalNodes>
          <leafValues>
            -7.7290505170822144e-02 3.3809328079223633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -7.5569655746221542e-03</internalNodes>
          <leafValues>
            4.0727728605270386e-01 -6.0787700116634369e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -1.7634073272347450e-02</internalNodes>
          <leafValues>
            2.8711450099945068e-01 -8.1881001591682434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 6.0757161118090153e-03</internalNodes>
          <leafValues>
            4.6384591609239578e-02 -5.9908568859100342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 1.7530930042266846e-01</internalNodes>
          <leafValues>
            -4.4935647398233414e-02 6.4300447702407837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 4.4786892831325531e-03</internalNodes>
          <leafValues>
            1.2959185242652893e-01 -2.0569327473640442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -1.1411847081035376e-03</internalNodes>
          <leafValues>
            -4.4092920422554016e-01 5.5004201829433441e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 6.2367161735892296e-03</internalNodes>
          <leafValues>
            -9.6148520708084106e-02 2.9443144798278809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 7.0033792871981859e-04</internalNodes>
          <leafValues>
            -1.6276080906391144e-01 1.8102358281612396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -1.6691479831933975e-02</internalNodes>
          <leafValues>
            -6.1010527610778809e-01 3.4238964319229126e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -4.7291017835959792e-04</internalNodes>
          <leafValues>
            -2.6165330410003662e-01 8.8300622999668121e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -2.8792996890842915e-03</internalNodes>
          <leafValues>
            2.3538051545619965e-01 -9.6771866083145142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 3.5269251465797424e-01</internalNodes>
          <leafValues>
            -4.4264670461416245e-02 4.7480776906013489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 2.1868560463190079e-02</internalNodes>
          <leafValues>
            1.2553054094314575e-01 -1.9023279845714569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -8.9345179731026292e-04</internalNodes>
          <leafValues>
            2.1700111031532288e-01 -1.1425254493951797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -3.8428348489105701e-03</internalNodes>
          <leafValues>
            -5.9213531017303467e-01 3.6705967038869858e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 4.4007319957017899e-03</internalNodes>
          <leafValues>
            -7.4479624629020691e-02 3.3040341734886169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -4.3648312566801906e-04</internalNodes>
          <leafValues>
            -2.8718274831771851e-01 8.9379720389842987e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 -9.7622554749250412e-03</internalNodes>
          <leafValues>
            2.1919508278369904e-01 -1.1486284434795380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -4.0052703116089106e-04</internalNodes>
          <leafValues>
            -2.5874459743499756e-01 8.5461653769016266e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 1.3593626022338867e-01</internalNodes>
          <leafValues>
            -6.6755771636962891e-02 3.3756661415100098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 1.9825077615678310e-03</internalNodes>
          <leafValues>
            -1.3661257922649384e-01 1.7190349102020264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 1.8538653850555420e-02</internalNodes>
          <leafValues>
            1.1958567053079605e-01 -2.0425611734390259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -1.5474646352231503e-03</internalNodes>
          <leafValues>
            2.2968162596225739e-01 -1.1201746016740799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -2.4260333157144487e-04</internalNodes>
          <leafValues>
            -2.5096207857131958e-01 8.6832761764526367e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -2.8925726655870676e-04</internalNodes>
          <leafValues>
            1.7639997601509094e-01 -1.2160146236419678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -1.1199879227206111e-03</internalNodes>
          <leafValues>
            2.0667067170143127e-01 -9.6456587314605713e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 4.2950049974024296e-03</internalNodes>
          <leafValues>
            4.4623721390962601e-02 -4.7648611664772034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -1.7813954036682844e-03</internalNodes>
          <leafValues>
            2.1030388772487640e-01 -1.0160613059997559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -7.1519017219543457e-02</internalNodes>
          <leafValues>
            1.7339003086090088e-01 -1.2603513896465302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -1.4746439410373569e-03</internalNodes>
          <leafValues>
            2.6576292514801025e-01 -8.0442756414413452e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.3262472930364311e-04</internalNodes>
          <leafValues>
            -1.8983967602252960e-01 1.1247456073760986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 1.6940538771450520e-03</internalNodes>
          <leafValues>
            -6.4955234527587891e-02 3.3501881361007690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -1.9795008120127022e-04</internalNodes>
          <leafValues>
            -1.7544402182102203e-01 1.1383146792650223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -1.2727091088891029e-03</internalNodes>
          <leafValues>
            -4.4076272845268250e-01 4.5136772096157074e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 2.8277756646275520e-03</internalNodes>
          <leafValues>
            -1.0334546864032745e-01 1.9807375967502594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -5.4606711491942406e-03</internalNodes>
          <leafValues>
            1.5480339527130127e-01 -1.3459965586662292e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>61</maxWeakCount>
      <stageThreshold>-1.0917260497808456e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 217 -6.8699405528604984e-04</internalNodes>
          <leafValues>
            2.4209123849868774e-01 -2.4257591366767883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -1.3287292676977813e-04</internalNodes>
          <leafValues>
            2.0309641957283020e-01 -1.9899730384349823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -2.4313834728673100e-04</internalNodes>
          <leafValues>
            -3.2254254817962646e-01 1.1002676934003830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 2.1038711071014404e-02</internalNodes>
          <leafValues>
            -8.7929055094718933e-02 3.2996898889541626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 9.7162616252899170e-01</internalNodes>
          <leafValues>
            -1.2436015903949738e-01 4.8856267333030701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 1.3377408031374216e-03</internalNodes>
          <leafValues>
            6.9995917379856110e-02 -5.2905625104904175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 3.3501582220196724e-03</internalNodes>
          <leafValues>
            -1.0960042476654053e-01 2.8125309944152832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -9.9010672420263290e-04</internalNodes>
          <leafValues>
            2.2290575504302979e-01 -1.3680985569953918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -1.1517331004142761e-03</internalNodes>
          <leafValues>
            -3.5384151339530945e-01 8.2763426005840302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 6.8117305636405945e-04</internalNodes>
          <leafValues>
            -1.5573696792125702e-01 2.1012638509273529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.9180326489731669e-03</internalNodes>
          <leafValues>
            -1.3519111275672913e-01 2.6262229681015015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 3.7011718377470970e-03</internalNodes>
          <leafValues>
            7.0862159132957458e-02 -4.5750018954277039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -3.7023846525698900e-03</internalNodes>
          <leafValues>
            2.2711455821990967e-01 -1.3991802930831909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -9.6690241480246186e-04</internalNodes>
          <leafValues>
            -5.9269475936889648e-01 5.5438168346881866e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -1.9398525182623416e-04</internalNodes>
          <leafValues>
            -2.4953828752040863e-01 9.4349533319473267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -1.4108508825302124e-02</internalNodes>
          <leafValues>
            2.8528741002082825e-01 -9.3647070229053497e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 1.5194040024653077e-03</internalNodes>
          <leafValues>
            -1.2006832659244537e-01 2.0222954452037811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -5.1034327596426010e-02</internalNodes>
          <leafValues>
            4.6994879841804504e-01 -5.1913551986217499e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 -5.5140291806310415e-04</internalNodes>
          <leafValues>
            -3.4079185128211975e-01 7.7916406095027924e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 4.2705899104475975e-03</internalNodes>
          <leafValues>
            -9.4551734626293182e-02 3.3765771985054016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -4.4191366760060191e-04</internalNodes>
          <leafValues>
            -3.0664741992950439e-01 9.8531596362590790e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -2.0619500428438187e-03</internalNodes>
          <leafValues>
            2.1317686140537262e-01 -1.1811360716819763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 -3.4136138856410980e-02</internalNodes>
          <leafValues>
            5.5192881822586060e-01 -4.6094540506601334e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -2.2704293951392174e-04</internalNodes>
          <leafValues>
            -2.5351911783218384e-01 1.0204000771045685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -2.4735843762755394e-03</internalNodes>
          <leafValues>
            1.9815070927143097e-01 -1.2142793089151382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -1.6286183381453156e-04</internalNodes>
          <leafValues>
            -1.9978255033493042e-01 1.2039969116449356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -2.1623903885483742e-03</internalNodes>
          <leafValues>
            1.9242021441459656e-01 -1.2619948387145996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 4.9960529804229736e-01</internalNodes>
          <leafValues>
            -4.9587227404117584e-02 5.2132672071456909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -4.4237173278816044e-04</internalNodes>
          <leafValues>
            -3.1567734479904175e-01 7.9813405871391296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -1.4434113167226315e-02</internalNodes>
          <leafValues>
            3.1535062193870544e-01 -7.1510180830955505e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 1.0524255922064185e-03</internalNodes>
          <leafValues>
            5.6829918175935745e-02 -3.8588804006576538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 2.0034785848110914e-03</internalNodes>
          <leafValues>
            -1.3528792560100555e-01 1.5819069743156433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 1.6673289239406586e-02</internalNodes>
          <leafValues>
            1.4574812352657318e-01 -1.8613205850124359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 1.9902964122593403e-03</internalNodes>
          <leafValues>
            -5.0822466611862183e-02 4.9406805634498596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -1.7650846391916275e-02</internalNodes>
          <leafValues>
            -6.3537466526031494e-01 4.0606070309877396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 1.7011925810948014e-03</internalNodes>
          <leafValues>
            -1.1977272480726242e-01 1.9835945963859558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 2.0508874207735062e-02</internalNodes>
          <leafValues>
            -4.7800481319427490e-02 4.9143990874290466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 2.7454295195639133e-04</internalNodes>
          <leafValues>
            -1.3821689784526825e-01 1.4330179989337921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -2.6188589981757104e-04</internalNodes>
          <leafValues>
            1.5024581551551819e-01 -1.5185576677322388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 7.1472283452749252e-03</internalNodes>
          <leafValues>
            3.5322833806276321e-02 -5.9894001483917236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 5.3681093454360962e-01</internalNodes>
          <leafValues>
            -3.9591152220964432e-02 5.5017513036727905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 4.8732291907072067e-03</internalNodes>
          <leafValues>
            -6.9975771009922028e-02 2.7561557292938232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -4.3053433182649314e-04</internalNodes>
          <leafValues>
            -2.5069364905357361e-01 8.0491788685321808e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 2.4990807287395000e-04</internalNodes>
          <leafValues>
            -1.5113617479801178e-01 1.3814160227775574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -1.8742216343525797e-04</internalNodes>
          <leafValues>
            -2.0200580358505249e-01 1.1096682399511337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -8.6570372804999352e-03</internalNodes>
          <leafValues>
            1.6174182295799255e-01 -1.4369398355484009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 2.6242327294312418e-04</internalNodes>
          <leafValues>
            -1.3812306523323059e-01 1.7178317904472351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 4.8728128895163536e-03</internalNodes>
          <leafValues>
            -8.4787860512733459e-02 2.5484654307365417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -4.9064657650887966e-04</internalNodes>
          <leafValues>
            -2.2718815505504608e-01 8.8135264813899994e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -4.9695190973579884e-03</internalNodes>
          <leafValues>
            1.4253261685371399e-01 -1.3233022391796112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.0982839157804847e-03</internalNodes>
          <leafValues>
            -1.0194744169712067e-01 2.7289351820945740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -1.5106436330825090e-03</internalNodes>
          <leafValues>
            -3.5088157653808594e-01 6.0347177088260651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -3.1259723007678986e-02</internalNodes>
          <leafValues>
            3.4705072641372681e-01 -5.7926535606384277e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -7.4718589894473553e-04</internalNodes>
          <leafValues>
            1.8215428292751312e-01 -1.3641107082366943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -9.9480361677706242e-04</internalNodes>
          <leafValues>
            2.3942786455154419e-01 -8.2892991602420807e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -2.9796967282891273e-04</internalNodes>
          <leafValues>
            -2.0294998586177826e-01 1.0658556967973709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -8.5818609222769737e-03</internalNodes>
          <leafValues>
            3.2612434029579163e-01 -5.8068551123142242e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -4.8911455087363720e-03</internalNodes>
          <leafValues>
            -6.2908089160919189e-01 3.1523089855909348e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -2.9962316621094942e-03</internalNodes>
          <leafValues>
            2.6373824477195740e-01 -7.7414974570274353e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 5.7426993735134602e-03</internalNodes>
          <leafValues>
            4.4278368353843689e-02 -4.6973761916160583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -4.9919482320547104e-02</internalNodes>
          <leafValues>
            1.6876918077468872e-01 -1.1063174158334732e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>80</maxWeakCount>
      <stageThreshold>-1.0965049471706152e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 270 -1.8296390771865845e-04</internalNodes>
          <leafValues>
            -3.0707693099975586e-01 1.1405714601278305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -2.7335050981491804e-04</internalNodes>
          <leafValues>
            -3.1189936399459839e-01 1.0678537935018539e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 9.1229262761771679e-04</internalNodes>
          <leafValues>
            -1.3821633160114288e-01 2.2568276524543762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -2.0566987222991884e-04</internalNodes>
          <leafValues>
            -2.8795996308326721e-01 8.8923729956150055e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -7.8659914433956146e-03</internalNodes>
          <leafValues>
            2.2975184023380280e-01 -1.1858576536178589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -1.0226010344922543e-03</internalNodes>
          <leafValues>
            1.9310742616653442e-01 -1.6896194219589233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -1.4951667981222272e-04</internalNodes>
          <leafValues>
            -2.2130084037780762e-01 1.3822934031486511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 4.5861266553401947e-03</internalNodes>
          <leafValues>
            7.0778079330921173e-02 -5.1400613784790039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -7.9827625304460526e-03</internalNodes>
          <leafValues>
            1.2741880118846893e-01 -2.1241942048072815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -1.0063347872346640e-03</internalNodes>
          <leafValues>
            2.7901366353034973e-01 -9.0871788561344147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -3.3965157344937325e-03</internalNodes>
          <leafValues>
            2.0495422184467316e-01 -1.4073461294174194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -4.5275809243321419e-03</internalNodes>
          <leafValues>
            -2.0093132555484772e-01 1.5050278604030609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -4.7733026440255344e-04</internalNodes>
          <leafValues>
            -3.3962899446487427e-01 4.0235150605440140e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -1.3584882253780961e-03</internalNodes>
          <leafValues>
            2.5917249917984009e-01 -8.6315095424652100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -4.9345707520842552e-04</internalNodes>
          <leafValues>
            -3.2768058776855469e-01 8.6530700325965881e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 4.0042810142040253e-03</internalNodes>
          <leafValues>
            -1.2183684110641479e-01 2.1492488682270050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -7.2861427906900644e-04</internalNodes>
          <leafValues>
            1.6537369787693024e-01 -1.4162200689315796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 1.8538212403655052e-02</internalNodes>
          <leafValues>
            -5.7072751224040985e-02 3.7439194321632385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -1.8919892609119415e-02</internalNodes>
          <leafValues>
            2.5121328234672546e-01 -7.6253801584243774e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -1.4531026827171445e-03</internalNodes>
          <leafValues>
            1.9113548099994659e-01 -1.1448275297880173e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 2.5493392720818520e-02</internalNodes>
          <leafValues>
            -3.6281801760196686e-02 4.0020239353179932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 8.1761088222265244e-03</internalNodes>
          <leafValues>
            4.1456241160631180e-02 -5.2956300973892212e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 2.1782021503895521e-03</internalNodes>
          <leafValues>
            -1.1141617596149445e-01 2.0257203280925751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -1.7950471374206245e-04</internalNodes>
          <leafValues>
            -2.2152264416217804e-01 9.6000485122203827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -1.6979381325654685e-04</internalNodes>
          <leafValues>
            -1.9097912311553955e-01 1.0484158247709274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 1.1459074914455414e-02</internalNodes>
          <leafValues>
            -6.0462508350610733e-02 3.7703683972358704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -1.2167947134003043e-03</internalNodes>
          <leafValues>
            -3.2825189828872681e-01 5.8080531656742096e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 1.5998189337551594e-03</internalNodes>
          <leafValues>
            -8.6706146597862244e-02 2.2758021950721741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -1.3773376122117043e-02</internalNodes>
          <leafValues>
            2.3463009297847748e-01 -8.6990438401699066e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -1.2411607895046473e-03</internalNodes>
          <leafValues>
            1.7143540084362030e-01 -1.3188657164573669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 1.8301800591871142e-03</internalNodes>
          <leafValues>
            4.6828832477331161e-02 -4.7050577402114868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -4.5409331505652517e-05</internalNodes>
          <leafValues>
            1.0996527969837189e-01 -1.8335072696208954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -5.7062855921685696e-04</internalNodes>
          <leafValues>
            -2.2293075919151306e-01 8.9013159275054932e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -1.3689223676919937e-02</internalNodes>
          <leafValues>
            1.8488821387290955e-01 -8.6033321917057037e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -3.2034893520176411e-03</internalNodes>
          <leafValues>
            1.5119944512844086e-01 -1.2745662033557892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -8.8289685663767159e-05</internalNodes>
          <leafValues>
            -1.5546907484531403e-01 1.1759792268276215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -1.5760873793624341e-04</internalNodes>
          <leafValues>
            -1.9238013029098511e-01 9.0790353715419769e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 4.6256426721811295e-03</internalNodes>
          <leafValues>
            -6.5537482500076294e-02 2.8244179487228394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -2.1861682762391865e-04</internalNodes>
          <leafValues>
            1.5026256442070007e-01 -1.5825000405311584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -6.9607596378773451e-04</internalNodes>
          <leafValues>
            -2.6965105533599854e-01 9.2456139624118805e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -1.4964060857892036e-02</internalNodes>
          <leafValues>
            2.3081980645656586e-01 -8.1876955926418304e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -3.2816769089549780e-04</internalNodes>
          <leafValues>
            1.4774475991725922e-01 -1.1314895749092102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -2.3223683820106089e-04</internalNodes>
          <leafValues>
            -1.6437202692031860e-01 1.0513923317193985e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 1.8939319998025894e-03</internalNodes>
          <leafValues>
            -1.1043492704629898e-01 1.6998979449272156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -8.0889835953712463e-02</internalNodes>
          <leafValues>
            -6.5255582332611084e-01 3.1367667019367218e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -4.2422034312039614e-04</internalNodes>
          <leafValues>
            1.3872587680816650e-01 -1.2770028412342072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 1.0947310365736485e-03</internalNodes>
          <leafValues>
            5.3940679877996445e-02 -3.4717398881912231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 1.2523473706096411e-03</internalNodes>
          <leafValues>
            -1.0397921502590179e-01 1.6910724341869354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 -3.0783083639107645e-04</internalNodes>
          <leafValues>
            -1.7587064206600189e-01 1.0062982887029648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -2.7219147887080908e-04</internalNodes>
          <leafValues>
            -2.3158130049705505e-01 7.3296383023262024e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 2.2200238890945911e-03</internalNodes>
          <leafValues>
            -7.0667050778865814e-02 2.4999001622200012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -2.1250326186418533e-02</internalNodes>
          <leafValues>
            2.0707176625728607e-01 -7.8799143433570862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -1.0353990364819765e-03</internalNodes>
          <leafValues>
            1.8465399742126465e-01 -1.1274413764476776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 5.7220836170017719e-03</internalNodes>
          <leafValues>
            9.7599938511848450e-02 -1.6695851087570190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 9.5317540690302849e-03</internalNodes>
          <leafValues>
            -4.6312972903251648e-02 3.5447323322296143e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 -1.8778230994939804e-02</internalNodes>
          <leafValues>
            3.8885530829429626e-01 -4.4499106705188751e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 1.4059891691431403e-03</internalNodes>
          <leafValues>
            -9.9417373538017273e-02 1.5231807529926300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -4.2965468019247055e-03</internalNodes>
          <leafValues>
            -2.9846033453941345e-01 5.2172925323247910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -2.4521771818399429e-02</internalNodes>
          <leafValues>
            -6.2587207555770874e-01 2.2755203768610954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -9.0036168694496155e-04</internalNodes>
          <leafValues>
            2.0668186247348785e-01 -7.3905222117900848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 6.2978472560644150e-03</internalNodes>
          <leafValues>
            -7.1863427758216858e-02 2.3095847666263580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -4.4340209569782019e-04</internalNodes>
          <leafValues>
            -2.6382789015769958e-01 6.4112484455108643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 1.8205709755420685e-02</internalNodes>
          <leafValues>
            1.0211327672004700e-01 -1.6443553566932678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -1.7224350012838840e-03</internalNodes>
          <leafValues>
            1.6118882596492767e-01 -1.0575125366449356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -6.3823710661381483e-04</internalNodes>
          <leafValues>
            -1.7741845548152924e-01 9.2914916574954987e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 7.0977948606014252e-02</internalNodes>
          <leafValues>
            -3.0251560732722282e-02 6.1596727371215820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -4.3168410775251687e-04</internalNodes>
          <leafValues>
            -1.8779876828193665e-01 8.2535050809383392e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 1.4756470918655396e-02</internalNodes>
          <leafValues>
            -6.8281657993793488e-02 2.2127664089202881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 -5.4542096331715584e-03</internalNodes>
          <leafValues>
            -3.7419667840003967e-01 4.4694393873214722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 6.0046609723940492e-04</internalNodes>
          <leafValues>
            -1.1487037688493729e-01 1.3835249841213226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 3.5228622145950794e-03</internalNodes>
          <leafValues>
            -8.0086760222911835e-02 2.0537917315959930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 4.9878996610641479e-01</internalNodes>
          <leafValues>
            -1.9669741392135620e-02 6.8145489692687988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -2.6647961931303144e-04</internalNodes>
          <leafValues>
            -1.9746704399585724e-01 8.1545315682888031e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 6.7507602274417877e-02</internalNodes>
          <leafValues>
            7.6651483774185181e-02 -1.9157305359840393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -9.1222370974719524e-04</internalNodes>
          <leafValues>
            1.9145089387893677e-01 -9.2932172119617462e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 9.8562147468328476e-03</internalNodes>
          <leafValues>
            3.0437948182225227e-02 -5.3855836391448975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 8.1070160865783691e-01</internalNodes>
          <leafValues>
            -2.9080089181661606e-02 6.1853402853012085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 1.9796578271780163e-04</internalNodes>
          <leafValues>
            8.7241992354393005e-02 -2.0348852872848511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -7.0049718488007784e-05</internalNodes>
          <leafValues>
            1.0634653270244598e-01 -1.4520938694477081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 2.5946825742721558e-02</internalNodes>
          <leafValues>
            1.1836800724267960e-01 -1.5997433662414551e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>90</maxWeakCount>
      <stageThreshold>-1.1728125363588333e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 344 -5.4450856987386942e-04</internalNodes>
          <leafValues>
            2.3890663683414459e-01 -2.1143575012683868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -8.7314639240503311e-03</internalNodes>
          <leafValues>
            3.8002267479896545e-01 -9.6271902322769165e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -1.5745871933177114e-03</internalNodes>
          <leafValues>
            1.8719546496868134e-01 -1.5120734274387360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 1.3306783512234688e-02</internalNodes>
          <leafValues>
            -9.8214969038963318e-02 2.6676365733146667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -6.9759458710905164e-05</internalNodes>
          <leafValues>
            1.5348117053508759e-01 -1.9799138605594635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -6.3548033358529210e-04</internalNodes>
          <leafValues>
            -3.0013388395309448e-01 1.1070494353771210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -4.6059978194534779e-04</internalNodes>
          <leafValues>
            -2.9140755534172058e-01 9.3891270458698273e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 6.5130265429615974e-03</internalNodes>
          <leafValues>
            -9.7786106169223785e-02 2.7925777435302734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -1.5311464085243642e-04</internalNodes>
          <leafValues>
            -1.9992598891258240e-01 1.1495972424745560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -1.4055358769837767e-04</internalNodes>
          <leafValues>
            -1.7945583164691925e-01 1.3163213431835175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -8.9488634839653969e-03</internalNodes>
          <leafValues>
            1.6480238735675812e-01 -1.3839149475097656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 2.6648748666048050e-02</internalNodes>
          <leafValues>
            -7.5549438595771790e-02 2.8051593899726868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -6.0560402926057577e-04</internalNodes>
          <leafValues>
            -3.4576073288917542e-01 8.2002393901348114e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -3.5213544033467770e-03</internalNodes>
          <leafValues>
            2.1203234791755676e-01 -1.2190980464220047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -3.5707291681319475e-04</internalNodes>
          <leafValues>
            2.1030366420745850e-01 -1.0036903619766235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 4.5371484011411667e-03</internalNodes>
          <leafValues>
            -1.3593298196792603e-01 1.9011238217353821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -7.7003100886940956e-04</internalNodes>
          <leafValues>
            -5.1925432682037354e-01 6.3062340021133423e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 7.9645682126283646e-04</internalNodes>
          <leafValues>
            4.7649659216403961e-02 -3.3615541458129883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -2.3560374393127859e-04</internalNodes>
          <leafValues>
            -2.0805956423282623e-01 9.1205239295959473e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 7.2101391851902008e-03</internalNodes>
          <leafValues>
            -7.0246204733848572e-02 3.2119429111480713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -3.9744208334013820e-04</internalNodes>
          <leafValues>
            1.7042028903961182e-01 -1.2097553163766861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 4.6694297343492508e-03</internalNodes>
          <leafValues>
            1.4825586974620819e-01 -1.5528982877731323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -1.4937928062863648e-04</internalNodes>
          <leafValues>
            -1.8417239189147949e-01 1.2182337790727615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 5.3713647648692131e-03</internalNodes>
          <leafValues>
            -9.8651602864265442e-02 1.8927845358848572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 9.7245653159916401e-04</internalNodes>
          <leafValues>
            -1.0535670816898346e-01 1.7626428604125977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 1.3353491667658091e-03</internalNodes>
          <leafValues>
            4.2791206389665604e-02 -4.2090559005737305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 4.0478754043579102e-01</internalNodes>
          <leafValues>
            -2.6421919465065002e-02 7.6163339614868164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -7.1839932352304459e-03</internalNodes>
          <leafValues>
            2.5929537415504456e-01 -6.5535075962543488e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 6.0166614130139351e-03</internalNodes>
          <leafValues>
            -8.5449285805225372e-02 2.9293361306190491e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -1.5526433708146214e-04</internalNodes>
          <leafValues>
            -1.6894070804119110e-01 1.0132046043872833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 1.9602615386247635e-02</internalNodes>
          <leafValues>
            1.7805213108658791e-02 -6.2706863880157471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 9.6864110231399536e-01</internalNodes>
          <leafValues>
            -3.3488310873508453e-02 5.2151745557785034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -6.2460895627737045e-02</internalNodes>
          <leafValues>
            4.1878452897071838e-01 -3.7701223045587540e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 9.4368144869804382e-02</internalNodes>
          <leafValues>
            -2.6214091107249260e-02 5.2563869953155518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -8.2815458881668746e-05</internalNodes>
          <leafValues>
            1.3863646984100342e-01 -1.5159171819686890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -5.5414987727999687e-03</internalNodes>
          <leafValues>
            2.0971141755580902e-01 -8.3768233656883240e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -1.1112347245216370e-02</internalNodes>
          <leafValues>
            2.6347362995147705e-01 -7.5512193143367767e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 6.2034756410866976e-04</internalNodes>
          <leafValues>
            -1.1132247745990753e-01 1.6696727275848389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 1.0258604586124420e-01</internalNodes>
          <leafValues>
            -2.9805663973093033e-02 6.3006645441055298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -6.4579814672470093e-02</internalNodes>
          <leafValues>
            -6.5755701065063477e-01 3.0319368466734886e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -1.7073350318241864e-04</internalNodes>
          <leafValues>
            -2.1976959705352783e-01 7.2878830134868622e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -4.7056577750481665e-04</internalNodes>
          <leafValues>
            -3.0852827429771423e-01 5.1966421306133270e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 9.0951239690184593e-04</internalNodes>
          <leafValues>
            -8.2732670009136200e-02 1.9379627704620361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -6.1598476022481918e-03</internalNodes>
          <leafValues>
            1.4066696166992188e-01 -1.0900796949863434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -5.8344547142041847e-05</internalNodes>
          <leafValues>
            1.2047584354877472e-01 -1.4598700404167175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -4.1524749249219894e-03</internalNodes>
          <leafValues>
            1.8583178520202637e-01 -9.2290125787258148e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 1.8835011869668961e-03</internalNodes>
          <leafValues>
            -9.1855332255363464e-02 1.7534926533699036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -1.6796265263110399e-03</internalNodes>
          <leafValues>
            -2.2367954254150391e-01 8.3507090806961060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 4.7967645514290780e-05</internalNodes>
          <leafValues>
            -1.8014566600322723e-01 9.3456454575061798e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 4.9302349798381329e-03</internalNodes>
          <leafValues>
            3.4487202763557434e-02 -5.4728341102600098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 9.4752311706542969e-03</internalNodes>
          <leafValues>
            -5.9544522315263748e-02 2.7960020303726196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -1.9758336246013641e-02</internalNodes>
          <leafValues>
            1.4200516045093536e-01 -1.1463905125856400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 1.0895613580942154e-02</internalNodes>
          <leafValues>
            -4.8451311886310577e-02 3.8694480061531067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 3.4150970168411732e-03</internalNodes>
          <leafValues>
            -5.7354010641574860e-02 2.5951600074768066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 2.4381981347687542e-04</internalNodes>
          <leafValues>
            8.5313484072685242e-02 -2.4465981125831604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -1.1884061619639397e-02</internalNodes>
          <leafValues>
            2.8622153401374817e-01 -4.9282185733318329e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 5.1154093816876411e-03</internalNodes>
          <leafValues>
            4.2607504874467850e-02 -3.5702824592590332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 3.9364580065011978e-02</internalNodes>
          <leafValues>
            -6.9472469389438629e-02 2.0834165811538696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -6.0752555727958679e-03</internalNodes>
          <leafValues>
            3.0272537469863892e-01 -4.5387256890535355e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -6.7085344344377518e-03</internalNodes>
          <leafValues>
            1.9954550266265869e-01 -6.4285732805728912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -2.1218371693976223e-04</internalNodes>
          <leafValues>
            -1.6140770912170410e-01 8.5732072591781616e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -3.3296204637736082e-03</internalNodes>
          <leafValues>
            -2.2935996949672699e-01 6.0125954449176788e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 2.9427190311253071e-03</internalNodes>
          <leafValues>
            -7.7659577131271362e-02 1.8580794334411621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -3.5649019991979003e-04</internalNodes>
          <leafValues>
            1.3576650619506836e-01 -1.0474444180727005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 9.6378754824399948e-04</internalNodes>
          <leafValues>
            -8.2498349249362946e-02 1.8773055076599121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.0938346278853714e-04</internalNodes>
          <leafValues>
            -2.0708473026752472e-01 7.5926400721073151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 3.9728037081658840e-03</internalNodes>
          <leafValues>
            3.8685321807861328e-02 -3.4760543704032898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 -7.2452716995030642e-04</internalNodes>
          <leafValues>
            2.3411510884761810e-01 -6.0301192104816437e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -9.7058783285319805e-04</internalNodes>
          <leafValues>
            -2.7109482884407043e-01 5.3088583052158356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -3.3077975967898965e-04</internalNodes>
          <leafValues>
            2.0553450286388397e-01 -7.0421323180198669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -4.5970715582370758e-03</internalNodes>
          <leafValues>
            3.4757626056671143e-01 -4.0159009397029877e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 2.1294139325618744e-02</internalNodes>
          <leafValues>
            -2.0079346373677254e-02 6.4419811964035034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -1.4882588584441692e-04</internalNodes>
          <leafValues>
            -1.5138068795204163e-01 8.9054547250270844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 4.3446026393212378e-04</internalNodes>
          <leafValues>
            6.0550361871719360e-02 -2.6242044568061829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -2.5789219886064529e-02</internalNodes>
          <leafValues>
            6.5866982936859131e-01 -2.2578617557883263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -1.9210206810384989e-03</internalNodes>
          <leafValues>
            1.8077582120895386e-01 -7.3626056313514709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 2.7899593114852905e-03</internalNodes>
          <leafValues>
            -9.0161867439746857e-02 1.5078164637088776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -2.0240331650711596e-04</internalNodes>
          <leafValues>
            -2.0197826623916626e-01 7.1561358869075775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -2.0235430449247360e-02</internalNodes>
          <leafValues>
            -4.9260592460632324e-01 2.4636892601847649e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -7.2268899530172348e-03</internalNodes>
          <leafValues>
            3.7371173501014709e-01 -3.9594955742359161e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -3.0601257458329201e-03</internalNodes>
          <leafValues>
            -2.2829709947109222e-01 6.5282493829727173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -1.9619139493443072e-04</internalNodes>
          <leafValues>
            -1.5760733187198639e-01 7.9527966678142548e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 3.4124749898910522e-01</internalNodes>
          <leafValues>
            -2.2460823878645897e-02 5.2394980192184448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 3.4235958009958267e-03</internalNodes>
          <leafValues>
            -8.3946533501148224e-02 1.5302607417106628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -3.7234649062156677e-03</internalNodes>
          <leafValues>
            1.7974279820919037e-01 -7.7370069921016693e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 2.0931907929480076e-03</internalNodes>
          <leafValues>
            -8.8711470365524292e-02 1.4928467571735382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -1.6166195564437658e-05</internalNodes>
          <leafValues>
            1.1832400411367416e-01 -1.2742131948471069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -3.4146696329116821e-01</internalNodes>
          <leafValues>
            -5.5079239606857300e-01 2.2036829963326454e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 -2.4655991001054645e-04</internalNodes>
          <leafValues>
            -1.6235683858394623e-01 7.9494185745716095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 7.3409527540206909e-03</internalNodes>
          <leafValues>
            9.5145083963871002e-02 -1.4840613305568695e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>99</maxWeakCount>
      <stageThreshold>-1.0695049362257123e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 424 -4.7815279685892165e-04</internalNodes>
          <leafValues>
            -3.7894737720489502e-01 8.8888891041278839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -6.5757471020333469e-05</internalNodes>
          <leafValues>
            1.4417527616024017e-01 -2.2428725659847260e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 5.5442424491047859e-03</internalNodes>
          <leafValues>
            9.3254514038562775e-02 -4.5384144783020020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 5.5827357573434711e-04</internalNodes>
          <leafValues>
            -1.8704387545585632e-01 1.5426836907863617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -2.0752204582095146e-03</internalNodes>
          <leafValues>
            3.3114644885063171e-01 -8.8930577039718628e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -3.9714563172310591e-04</internalNodes>
          <leafValues>
            -3.1280443072319031e-01 6.7857854068279266e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 3.7639966467395425e-04</internalNodes>
          <leafValues>
            -1.1782930791378021e-01 1.8105649948120117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -2.1903896413277835e-04</internalNodes>
          <leafValues>
            -2.4455574154853821e-01 7.5240172445774078e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 9.4233686104416847e-04</internalNodes>
          <leafValues>
            -1.2187166512012482e-01 2.0285224914550781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 8.7086833082139492e-04</internalNodes>
          <leafValues>
            5.8481365442276001e-02 -3.5761651396751404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 3.9177574217319489e-02</internalNodes>
          <leafValues>
            -5.7549450546503067e-02 3.7238624691963196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -8.4074672486167401e-05</internalNodes>
          <leafValues>
            1.1084752529859543e-01 -2.0073862373828888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 7.5399959087371826e-01</internalNodes>
          <leafValues>
            -3.8793049752712250e-02 6.5146559476852417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -6.9725455250591040e-04</internalNodes>
          <leafValues>
            -3.0638384819030762e-01 7.5159981846809387e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 4.9383095465600491e-03</internalNodes>
          <leafValues>
            1.3031321763992310e-01 -1.9916576147079468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -2.3002117872238159e-02</internalNodes>
          <leafValues>
            2.8435805439949036e-01 -8.0615431070327759e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 4.0526669472455978e-03</internalNodes>
          <leafValues>
            -9.8170727491378784e-02 2.1139080822467804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 -4.5217186212539673e-02</internalNodes>
          <leafValues>
            3.3514446020126343e-01 -6.0328494757413864e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 3.3004850149154663e-01</internalNodes>
          <leafValues>
            -2.6530781760811806e-02 6.5718412399291992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -2.1334015764296055e-04</internalNodes>
          <leafValues>
            -1.6517227888107300e-01 1.0346188396215439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 5.0986749120056629e-03</internalNodes>
          <leafValues>
            5.9517607092857361e-02 -2.9148799180984497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 2.5055304286070168e-04</internalNodes>
          <leafValues>
            -1.0126451402902603e-01 1.5216462314128876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -2.6309577515348792e-04</internalNodes>
          <leafValues>
            -2.6784014701843262e-01 6.5701164305210114e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1.6950459394138306e-04</internalNodes>
          <leafValues>
            -2.1650886535644531e-01 7.0625565946102142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -1.0311652440577745e-03</internalNodes>
          <leafValues>
            1.5569491684436798e-01 -9.9409393966197968e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -2.3845728486776352e-02</internalNodes>
          <leafValues>
            2.1133136749267578e-01 -6.6507570445537567e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 7.6449269056320190e-01</internalNodes>
          <leafValues>
            -4.9858454614877701e-02 3.5871490836143494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 1.0246315505355597e-03</internalNodes>
          <leafValues>
            -1.0179556906223297e-01 1.6894616186618805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -2.3310369579121470e-04</internalNodes>
          <leafValues>
            -2.0303732156753540e-01 7.8043781220912933e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -2.9995429213158786e-04</internalNodes>
          <leafValues>
            1.3098604977130890e-01 -1.1211294680833817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 1.7288412898778915e-02</internalNodes>
          <leafValues>
            1.1932575702667236e-01 -1.4985187351703644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -3.4655496710911393e-04</internalNodes>
          <leafValues>
            1.4990736544132233e-01 -1.1367861181497574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -7.4187421705573797e-04</internalNodes>
          <leafValues>
            -3.3584892749786377e-01 4.5528892427682877e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 4.9986653029918671e-03</internalNodes>
          <leafValues>
            -8.1194229423999786e-02 2.1056462824344635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -1.0426307562738657e-03</internalNodes>
          <leafValues>
            1.6349638998508453e-01 -1.0412545502185822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 5.9549917932599783e-04</internalNodes>
          <leafValues>
            -1.0435086488723755e-01 1.6566929221153259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 6.7791854962706566e-04</internalNodes>
          <leafValues>
            6.1350587755441666e-02 -2.6821953058242798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -7.9777911305427551e-03</internalNodes>
          <leafValues>
            -2.2970810532569885e-01 6.9609507918357849e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 1.8771983683109283e-02</internalNodes>
          <leafValues>
            -7.1882084012031555e-02 1.9897268712520599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 1.9602430256782100e-05</internalNodes>
          <leafValues>
            -1.3019309937953949e-01 1.3044080138206482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -4.2646313086152077e-03</internalNodes>
          <leafValues>
            -2.6663392782211304e-01 5.7028841227293015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -6.1238149646669626e-04</internalNodes>
          <leafValues>
            -2.5179788470268250e-01 5.7083092629909515e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 4.3769180774688721e-03</internalNodes>
          <leafValues>
            1.1347128450870514e-01 -1.2916733324527740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -3.4383442252874374e-02</internalNodes>
          <leafValues>
            2.7382928133010864e-01 -4.9081653356552124e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 3.7279215175658464e-03</internalNodes>
          <leafValues>
            -1.0542697459459305e-01 1.4033332467079163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -7.2805560193955898e-04</internalNodes>
          <leafValues>
            2.1778427064418793e-01 -6.3299842178821564e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -2.3451544344425201e-02</internalNodes>
          <leafValues>
            1.1486529558897018e-01 -1.1363035440444946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -9.7687663510441780e-03</internalNodes>
          <leafValues>
            -4.8653587698936462e-01 3.1622555106878281e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 6.8072360591031611e-05</internalNodes>
          <leafValues>
            -1.1063922196626663e-01 1.1869158595800400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -5.6034335866570473e-03</internalNodes>
          <leafValues>
            1.8819692730903625e-01 -6.6501475870609283e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 2.5286248419433832e-03</internalNodes>
          <leafValues>
            -9.2213682830333710e-02 1.7477498948574066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -1.4478535740636289e-04</internalNodes>
          <leafValues>
            -1.6549935936927795e-01 7.9788476228713989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -9.9422328639775515e-04</internalNodes>
          <leafValues>
            1.3034197688102722e-01 -1.1318697780370712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 3.8691645022481680e-04</internalNodes>
          <leafValues>
            -1.0804508626461029e-01 1.6380769014358521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 -9.3198446556925774e-03</internalNodes>
          <leafValues>
            2.1750071644783020e-01 -6.8372868001461029e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -4.2024656431749463e-04</internalNodes>
          <leafValues>
            -2.1754674613475800e-01 6.4967095851898193e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -9.3581742839887738e-04</internalNodes>
          <leafValues>
            -3.8721328973770142e-01 3.1078832224011421e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 1.0180272161960602e-01</internalNodes>
          <leafValues>
            -2.3961115628480911e-02 5.6876957416534424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 -2.1198366302996874e-03</internalNodes>
          <leafValues>
            1.4998051524162292e-01 -9.4639301300048828e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 1.2963016051799059e-03</internalNodes>
          <leafValues>
            -9.3040540814399719e-02 1.5978845953941345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 -2.3407017579302192e-04</internalNodes>
          <leafValues>
            -1.4955553412437439e-01 9.7537443041801453e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 4.3245023116469383e-03</internalNodes>
          <leafValues>
            -7.8890368342399597e-02 1.8665461242198944e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 1.0172938928008080e-03</internalNodes>
          <leafValues>
            4.5452091842889786e-02 -3.0803975462913513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 1.0927276313304901e-01</internalNodes>
          <leafValues>
            -1.9352603703737259e-02 7.7411204576492310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -1.7729371786117554e-02</internalNodes>
          <leafValues>
            1.6573992371559143e-01 -7.6183281838893890e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -1.5893400995992124e-04</internalNodes>
          <leafValues>
            -1.5461333096027374e-01 9.6926309168338776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 3.9880268741399050e-04</internalNodes>
          <leafValues>
            -1.0774031281471252e-01 1.2448000907897949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 1.7874587792903185e-03</internalNodes>
          <leafValues>
            4.4501438736915588e-02 -3.0641838908195496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 4.4503664970397949e-01</internalNodes>
          <leafValues>
            -2.9470222070813179e-02 4.9189087748527527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -1.6949069686233997e-04</internalNodes>
          <leafValues>
            1.3931244611740112e-01 -9.9444121122360229e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 2.1355208009481430e-03</internalNodes>
          <leafValues>
            -7.5358778238296509e-02 1.8143923580646515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -8.3431962411850691e-04</internalNodes>
          <leafValues>
            1.7628704011440277e-01 -9.5008328557014465e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -2.3034686455503106e-04</internalNodes>
          <leafValues>
            -1.7777557671070099e-01 7.3668926954269409e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 2.7476211544126272e-03</internalNodes>
          <leafValues>
            9.5333054661750793e-02 -1.5529921650886536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 1.0679858969524503e-03</internalNodes>
          <leafValues>
            -9.2823259532451630e-02 1.5317633748054504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 1.3085028156638145e-02</internalNodes>
          <leafValues>
            3.1529765576124191e-02 -4.1609269380569458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -1.8687058240175247e-02</internalNodes>
          <leafValues>
            -4.6405929327011108e-01 2.7246182784438133e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 4.1756711900234222e-02</internalNodes>
          <leafValues>
            1.3587270863354206e-02 -7.5239986181259155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -2.1115713752806187e-04</internalNodes>
          <leafValues>
            -1.5426754951477051e-01 7.5853183865547180e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -7.2103310376405716e-03</internalNodes>
          <leafValues>
            1.3789883255958557e-01 -9.3016244471073151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -1.2691784650087357e-03</internalNodes>
          <leafValues>
            1.3981102406978607e-01 -1.1020015180110931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -3.5632756771519780e-04</internalNodes>
          <leafValues>
            -1.6957242786884308e-01 7.3946841061115265e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 2.0259161829017103e-04</internalNodes>
          <leafValues>
            7.9402253031730652e-02 -1.6093875467777252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 4.8446408472955227e-03</internalNodes>
          <leafValues>
            -7.5652025640010834e-02 1.8685737252235413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 2.9114575590938330e-04</internalNodes>
          <leafValues>
            -9.5567658543586731e-02 1.4739601314067841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 1.0998026281595230e-01</internalNodes>
          <leafValues>
            -2.7806669473648071e-02 5.3738343715667725e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -2.8461515903472900e-03</internalNodes>
          <leafValues>
            3.5862740874290466e-01 -3.8243483752012253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -1.6312929801642895e-03</internalNodes>
          <leafValues>
            -5.1675474643707275e-01 2.7676546946167946e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 -6.8112332373857498e-03</internalNodes>
          <leafValues>
            2.1221958100795746e-01 -6.5066747367382050e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 7.2608445771038532e-03</internalNodes>
          <leafValues>
            2.4369549006223679e-02 -6.0676658153533936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 7.1060995105654001e-04</internalNodes>
          <leafValues>
            -9.2679545283317566e-02 1.3301129639148712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -5.6905194651335478e-04</internalNodes>
          <leafValues>
            -1.5912035107612610e-01 7.8634768724441528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -3.2698118593543768e-04</internalNodes>
          <leafValues>
            1.2750859558582306e-01 -9.3801937997341156e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -2.3309793323278427e-03</internalNodes>
          <leafValues>
            2.4573488533496857e-01 -5.1863312721252441e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 -7.4103008955717087e-04</internalNodes>
          <leafValues>
            -1.5101510286331177e-01 8.0576077103614807e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -1.1382829397916794e-03</internalNodes>
          <leafValues>
            -1.8920774757862091e-01 6.4831390976905823e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 4.7161068767309189e-02</internalNodes>
          <leafValues>
            6.0242015868425369e-02 -2.1241566538810730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 9.6548140048980713e-02</internalNodes>
          <leafValues>
            -2.8308562934398651e-02 4.3765798211097717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -6.6696124849840999e-04</internalNodes>
          <leafValues>
            1.7694118618965149e-01 -6.7366212606430054e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0408572182059288e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 382 -9.9665034213103354e-05</internalNodes>
          <leafValues>
            1.6153399646282196e-01 -2.1735730767250061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 3.7013468681834638e-04</internalNodes>
          <leafValues>
            -1.5492337942123413e-01 1.7568066716194153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -4.7298593563027680e-04</internalNodes>
          <leafValues>
            -3.2444262504577637e-01 5.9467170387506485e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -8.5462321294471622e-04</internalNodes>
          <leafValues>
            1.9212169945240021e-01 -9.4737276434898376e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 1.9332427764311433e-03</internalNodes>
          <leafValues>
            -1.2141087651252747e-01 1.7164897918701172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -2.0315684378147125e-04</internalNodes>
          <leafValues>
            1.5365825593471527e-01 -1.2593644857406616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 1.1099573457613587e-03</internalNodes>
          <leafValues>
            5.8130651712417603e-02 -3.9772796630859375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -1.5858950791880488e-04</internalNodes>
          <leafValues>
            -2.3836819827556610e-01 5.2744001150131226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -1.3229310512542725e-01</internalNodes>
          <leafValues>
            1.4093482494354248e-01 -1.2836800515651703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 6.5245665609836578e-03</internalNodes>
          <leafValues>
            -5.5102743208408356e-02 2.2078517079353333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 2.9565268778242171e-04</internalNodes>
          <leafValues>
            -1.4667241275310516e-01 1.1579145491123199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 1.4675791608169675e-03</internalNodes>
          <leafValues>
            5.0845548510551453e-02 -4.2309612035751343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 1.2673550518229604e-03</internalNodes>
          <leafValues>
            -9.4061255455017090e-02 1.8550823628902435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -7.3935824912041426e-04</internalNodes>
          <leafValues>
            1.9403353333473206e-01 -1.1777824908494949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 6.7652920261025429e-03</internalNodes>
          <leafValues>
            5.7353943586349487e-02 -3.1358110904693604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 2.8334651142358780e-04</internalNodes>
          <leafValues>
            6.8410128355026245e-02 -2.3567993938922882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 6.6644250182434916e-04</internalNodes>
          <leafValues>
            -9.0831756591796875e-02 1.6379988193511963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 1.0977202653884888e-01</internalNodes>
          <leafValues>
            -3.3964358270168304e-02 4.5930543541908264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -2.9506138525903225e-04</internalNodes>
          <leafValues>
            -2.2985653579235077e-01 7.5700946152210236e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 2.2043734788894653e-03</internalNodes>
          <leafValues>
            -9.3057751655578613e-02 1.6044889390468597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -2.9583799187093973e-04</internalNodes>
          <leafValues>
            1.5584492683410645e-01 -1.1397856473922729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 9.3046075198799372e-04</internalNodes>
          <leafValues>
            5.7761609554290771e-02 -3.2489341497421265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 7.4362577870488167e-03</internalNodes>
          <leafValues>
            9.1477558016777039e-02 -1.4903028309345245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -1.2758880620822310e-03</internalNodes>
          <leafValues>
            2.0651957392692566e-01 -9.7202226519584656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -1.5546353824902326e-04</internalNodes>
          <leafValues>
            -1.9597908854484558e-01 9.2969454824924469e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 3.0772312311455607e-04</internalNodes>
          <leafValues>
            -1.0969844460487366e-01 1.3415843248367310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -1.3672404747921973e-04</internalNodes>
          <leafValues>
            -1.6198840737342834e-01 9.7092479467391968e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 3.7817722186446190e-03</internalNodes>
          <leafValues>
            -7.3928840458393097e-02 2.0776289701461792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -7.5932852923870087e-02</internalNodes>
          <leafValues>
            -6.2477731704711914e-01 2.6373561471700668e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 1.2732844799757004e-02</internalNodes>
          <leafValues>
            -5.0588149577379227e-02 3.2305553555488586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -9.3973763287067413e-03</internalNodes>
          <leafValues>
            2.7067378163337708e-01 -5.3400974720716476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -2.0968343596905470e-04</internalNodes>
          <leafValues>
            -1.7219755053520203e-01 7.6859414577484131e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 2.6267066132277250e-03</internalNodes>
          <leafValues>
            -7.3097720742225647e-02 1.8670360743999481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -4.2539046262390912e-04</internalNodes>
          <leafValues>
            -2.3194195330142975e-01 5.8331854641437531e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 5.0996229983866215e-03</internalNodes>
          <leafValues>
            -4.3179959058761597e-02 3.3655273914337158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -3.3275393070653081e-04</internalNodes>
          <leafValues>
            1.5830737352371216e-01 -9.1841198503971100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -7.7712553320452571e-04</internalNodes>
          <leafValues>
            1.5169794857501984e-01 -8.8873207569122314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 7.1351788938045502e-03</internalNodes>
          <leafValues>
            -7.8387595713138580e-02 1.9766606390476227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 7.6605668291449547e-03</internalNodes>
          <leafValues>
            1.0416066646575928e-01 -1.2934906780719757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -1.8382794223725796e-04</internalNodes>
          <leafValues>
            -1.8295679986476898e-01 8.7385237216949463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 5.2311289310455322e-01</internalNodes>
          <leafValues>
            -1.5752820298075676e-02 7.4846875667572021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 4.4470658758655190e-04</internalNodes>
          <leafValues>
            5.1723234355449677e-02 -2.4385984241962433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 1.5132171101868153e-03</internalNodes>
          <leafValues>
            -8.6708396673202515e-02 1.4534655213356018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 4.9652262532617897e-05</internalNodes>
          <leafValues>
            -1.1898279190063477e-01 1.0582509636878967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -7.6998315751552582e-02</internalNodes>
          <leafValues>
            1.5422141551971436e-01 -1.0215705633163452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -2.4084449978545308e-04</internalNodes>
          <leafValues>
            1.5112173557281494e-01 -1.1443161964416504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -2.2575304319616407e-04</internalNodes>
          <leafValues>
            -1.9941586256027222e-01 8.9766345918178558e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 2.1061167120933533e-02</internalNodes>
          <leafValues>
            -5.0317820161581039e-02 2.9054692387580872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 -2.3134032380767167e-04</internalNodes>
          <leafValues>
            -1.5489786863327026e-01 7.8871600329875946e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 1.2759130448102951e-02</internalNodes>
          <leafValues>
            -4.0104355663061142e-02 2.8757393360137939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -6.0937204398214817e-04</internalNodes>
          <leafValues>
            1.8174789845943451e-01 -6.7620739340782166e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -6.4035076647996902e-03</internalNodes>
          <leafValues>
            -1.5986108779907227e-01 7.9865477979183197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 1.0217097587883472e-02</internalNodes>
          <leafValues>
            1.0571088641881943e-01 -1.3206987082958221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -4.1407643584534526e-04</internalNodes>
          <leafValues>
            1.5515173971652985e-01 -9.6453957259654999e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -1.5786930453032255e-03</internalNodes>
          <leafValues>
            -2.1058812737464905e-01 6.3515529036521912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 4.5477034291252494e-04</internalNodes>
          <leafValues>
            6.3373081386089325e-02 -2.0088818669319153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 1.3987653888761997e-02</internalNodes>
          <leafValues>
            2.9026065021753311e-02 -4.4515088200569153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 9.8951393738389015e-04</internalNodes>
          <leafValues>
            -9.2175774276256561e-02 1.5701627731323242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -3.2409109175205231e-02</internalNodes>
          <leafValues>
            1.7076468467712402e-01 -7.4766620993614197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -1.8979334272444248e-03</internalNodes>
          <leafValues>
            -1.6618004441261292e-01 9.6306920051574707e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 7.7123558148741722e-03</internalNodes>
          <leafValues>
            -4.7874461859464645e-02 2.6336842775344849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 5.3086972236633301e-01</internalNodes>
          <leafValues>
            -2.0164644345641136e-02 5.9579944610595703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -1.8201653438154608e-04</internalNodes>
          <leafValues>
            -1.5072011947631836e-01 8.7351776659488678e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -4.6997942263260484e-04</internalNodes>
          <leafValues>
            -1.9576382637023926e-01 5.8947518467903137e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -4.6635119360871613e-04</internalNodes>
          <leafValues>
            1.1655527353286743e-01 -1.0147521644830704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 -2.7167978696525097e-03</internalNodes>
          <leafValues>
            1.4488823711872101e-01 -1.2276736646890640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 1.5229722484946251e-03</internalNodes>
          <leafValues>
            -1.0159077495336533e-01 1.6188137233257294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 3.1550195999443531e-03</internalNodes>
          <leafValues>
            -6.1971534043550491e-02 1.9781415164470673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -4.9809808842837811e-04</internalNodes>
          <leafValues>
            -2.3946996033191681e-01 6.2035731971263885e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 1.8223673105239868e-02</internalNodes>
          <leafValues>
            9.3508966267108917e-02 -1.5498153865337372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -1.8481374354450963e-05</internalNodes>
          <leafValues>
            9.5136612653732300e-02 -1.5156117081642151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 2.3855760809965432e-04</internalNodes>
          <leafValues>
            -1.0149952024221420e-01 1.4613451063632965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 1.1688770726323128e-02</internalNodes>
          <leafValues>
            -5.9983488172292709e-02 2.1975454688072205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -1.1731217819033191e-04</internalNodes>
          <leafValues>
            -1.8455627560615540e-01 7.7438175678253174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 2.4455130100250244e-02</internalNodes>
          <leafValues>
            -2.3830141872167587e-02 5.6404495239257812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -1.3283395674079657e-03</internalNodes>
          <leafValues>
            2.2763334214687347e-01 -5.2633717656135559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 -1.5812716446816921e-03</internalNodes>
          <leafValues>
            -2.5155192613601685e-01 5.6685775518417358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -1.1417032219469547e-03</internalNodes>
          <leafValues>
            1.6549065709114075e-01 -7.8950203955173492e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -3.6365902633406222e-04</internalNodes>
          <leafValues>
            -1.8078482151031494e-01 8.1713147461414337e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -8.9417584240436554e-03</internalNodes>
          <leafValues>
            1.5257452428340912e-01 -7.9473726451396942e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 -2.3039725783746690e-04</internalNodes>
          <leafValues>
            -1.5164256095886230e-01 8.7564699351787567e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 3.9036886300891638e-04</internalNodes>
          <leafValues>
            -9.2795342206954956e-02 1.3403965532779694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 2.9485106933861971e-03</internalNodes>
          <leafValues>
            5.7825002819299698e-02 -2.0220576226711273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 1.5957008581608534e-03</internalNodes>
          <leafValues>
            -5.0461631268262863e-02 2.3123665153980255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -7.6728584244847298e-03</internalNodes>
          <leafValues>
            1.5150627493858337e-01 -8.1708133220672607e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -1.5257432824000716e-04</internalNodes>
          <leafValues>
            -1.5824258327484131e-01 7.8755989670753479e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -5.4820021614432335e-03</internalNodes>
          <leafValues>
            2.0270785689353943e-01 -5.9007588773965836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 4.9042729660868645e-03</internalNodes>
          <leafValues>
            -6.3689380884170532e-02 1.8327464163303375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 1.5930652618408203e-02</internalNodes>
          <leafValues>
            2.7949089184403419e-02 -5.2246415615081787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -2.3355560551863164e-04</internalNodes>
          <leafValues>
            -1.4712397754192352e-01 8.1276230514049530e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 -2.1853733807802200e-02</internalNodes>
          <leafValues>
            -2.2613982856273651e-01 5.0782717764377594e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 1.7503041308373213e-03</internalNodes>
          <leafValues>
            -9.1839499771595001e-02 1.4424292743206024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -9.0265199542045593e-02</internalNodes>
          <leafValues>
            3.1763690710067749e-01 -3.6944955587387085e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -8.1255426630377769e-03</internalNodes>
          <leafValues>
            -8.1003648042678833e-01 1.5314987860620022e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 2.9477184638381004e-02</internalNodes>
          <leafValues>
            1.1902964673936367e-02 -6.9204205274581909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -2.0299881696701050e-02</internalNodes>
          <leafValues>
            -7.2767341136932373e-01 1.2295955792069435e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 2.8534162044525146e-01</internalNodes>
          <leafValues>
            -1.8405674025416374e-02 6.3310760259628296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 -3.6666810046881437e-03</internalNodes>
          <leafValues>
            -1.2646433711051941e-01 9.7036801278591156e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -8.2451384514570236e-04</internalNodes>
          <leafValues>
            1.9322574138641357e-01 -6.2957540154457092e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 -3.3757585287094116e-01</internalNodes>
          <leafValues>
            -7.5064426660537720e-01 1.7776820808649063e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0896534174680710e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 71 -2.2102796356193721e-04</internalNodes>
          <leafValues>
            -2.9686361551284790e-01 8.7923958897590637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -2.5418354198336601e-04</internalNodes>
          <leafValues>
            1.6568847000598907e-01 -1.3788081705570221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -7.6130527304485440e-05</internalNodes>
          <leafValues>
            1.0702022165060043e-01 -1.7422728240489960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -1.7700590251479298e-04</internalNodes>
          <leafValues>
            -1.8897978961467743e-01 1.1455700546503067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 2.1753650798927993e-04</internalNodes>
          <leafValues>
            -1.2685188651084900e-01 1.5428115427494049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 6.5308632329106331e-03</internalNodes>
          <leafValues>
            1.0528595186769962e-02 -4.5053786039352417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -6.4903795719146729e-01</internalNodes>
          <leafValues>
            -7.2990185022354126e-01 1.8649177625775337e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 -8.4364006761461496e-04</internalNodes>
          <leafValues>
            1.5218335390090942e-01 -9.2379070818424225e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -4.3474974518176168e-05</internalNodes>
          <leafValues>
            -1.4031477272510529e-01 1.2777246534824371e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -1.8447462935000658e-04</internalNodes>
          <leafValues>
            -1.9658002257347107e-01 6.1708468943834305e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 1.0719955898821354e-03</internalNodes>
          <leafValues>
            -7.7106021344661713e-02 1.7850150167942047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -2.4720614310353994e-03</internalNodes>
          <leafValues>
            2.2005674242973328e-01 -8.3954140543937683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -2.4786716676317155e-04</internalNodes>
          <leafValues>
            -1.6151249408721924e-01 1.1181013286113739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -6.6671192646026611e-02</internalNodes>
          <leafValues>
            1.1795441806316376e-01 -1.2941519916057587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -1.3956808834336698e-04</internalNodes>
          <leafValues>
            -1.7881654202938080e-01 9.0026490390300751e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -2.6853894814848900e-04</internalNodes>
          <leafValues>
            -1.9998283684253693e-01 9.0030580759048462e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -2.5356272235512733e-03</internalNodes>
          <leafValues>
            2.9190313816070557e-01 -6.3669428229331970e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -2.5756657123565674e-04</internalNodes>
          <leafValues>
            1.4312595129013062e-01 -1.2678608298301697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 -1.9151243614032865e-03</internalNodes>
          <leafValues>
            1.5320339798927307e-01 -1.2243372201919556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -1.6840436728671193e-04</internalNodes>
          <leafValues>
            -1.4941008388996124e-01 1.2399100512266159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -1.1304600629955530e-03</internalNodes>
          <leafValues>
            -4.5716392993927002e-01 3.0784169211983681e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 3.5580521216616035e-04</internalNodes>
          <leafValues>
            -8.6746536195278168e-02 1.7543040215969086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 9.9946418777108192e-04</internalNodes>
          <leafValues>
            -1.2471013516187668e-01 1.4502131938934326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -1.7561644315719604e-02</internalNodes>
          <leafValues>
            3.5635411739349365e-01 -4.6586077660322189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -3.1417459249496460e-03</internalNodes>
          <leafValues>
            -4.2817038297653198e-01 4.0196593850851059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -4.9137519672513008e-03</internalNodes>
          <leafValues>
            4.4927316904067993e-01 -3.3297415822744370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 8.7427850812673569e-03</internalNodes>
          <leafValues>
            -3.1423594802618027e-02 3.5165119171142578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 7.0014935918152332e-03</internalNodes>
          <leafValues>
            3.3744078129529953e-02 -3.8238930702209473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 5.1766538619995117e-01</internalNodes>
          <leafValues>
            -2.2320086136460304e-02 5.7105410099029541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 3.6516222171485424e-03</internalNodes>
          <leafValues>
            3.5239100456237793e-02 -3.8697761297225952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -2.0377730834297836e-04</internalNodes>
          <leafValues>
            -2.0104676485061646e-01 6.4857080578804016e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.0452438436914235e-04</internalNodes>
          <leafValues>
            9.3368582427501678e-02 -1.3722595572471619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -3.4253532066941261e-03</internalNodes>
          <leafValues>
            1.6343745589256287e-01 -9.2053495347499847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 2.4791758041828871e-03</internalNodes>
          <leafValues>
            -9.4654291868209839e-02 1.2950135767459869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 2.0174435339868069e-03</internalNodes>
          <leafValues>
            -9.8477847874164581e-02 1.3709059357643127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -5.0319628790020943e-03</internalNodes>
          <leafValues>
            2.2417929768562317e-01 -5.2144262939691544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 6.8628974258899689e-03</internalNodes>
          <leafValues>
            -5.9294492006301880e-02 2.3898176848888397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 -1.0534223169088364e-02</internalNodes>
          <leafValues>
            -1.9196908175945282e-01 6.8481199443340302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 7.7641746029257774e-03</internalNodes>
          <leafValues>
            6.1567801982164383e-02 -2.3788979649543762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 -1.7581300926394761e-04</internalNodes>
          <leafValues>
            -1.4414432644844055e-01 8.6792416870594025e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -2.8301772545091808e-04</internalNodes>
          <leafValues>
            1.3020028173923492e-01 -8.8728539645671844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 2.6944316923618317e-03</internalNodes>
          <leafValues>
            -9.3527063727378845e-02 1.3789212703704834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 -5.0363136688247323e-04</internalNodes>
          <leafValues>
            -2.3533082008361816e-01 5.9681572020053864e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -1.3230830430984497e-01</internalNodes>
          <leafValues>
            -7.5695294141769409e-01 1.2716226279735565e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 1.4603154733777046e-02</internalNodes>
          <leafValues>
            -2.1776737645268440e-02 5.3883498907089233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 5.7658494915813208e-04</internalNodes>
          <leafValues>
            5.9559643268585205e-02 -1.8943431973457336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 1.0468664113432169e-03</internalNodes>
          <leafValues>
            -6.9774098694324493e-02 1.6331681609153748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -4.3560320045799017e-04</internalNodes>
          <leafValues>
            -2.3907023668289185e-01 5.4383605718612671e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -1.0584239661693573e-01</internalNodes>
          <leafValues>
            2.2042900323867798e-01 -5.5773913860321045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 1.7732338747009635e-03</internalNodes>
          <leafValues>
            -7.3257051408290863e-02 1.6497412323951721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 -3.0658463947474957e-04</internalNodes>
          <leafValues>
            -1.7866541445255280e-01 6.6392712295055389e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -2.7954962570220232e-04</internalNodes>
          <leafValues>
            1.2225150316953659e-01 -1.0162290185689926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 2.8965324163436890e-02</internalNodes>
          <leafValues>
            6.9225452840328217e-02 -1.9070637226104736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 -2.7609633281826973e-02</internalNodes>
          <leafValues>
            2.1608297526836395e-01 -6.4207963645458221e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 6.3504627905786037e-04</internalNodes>
          <leafValues>
            -1.0588977485895157e-01 1.5247546136379242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 1.4607810974121094e-01</internalNodes>
          <leafValues>
            -2.7842257171869278e-02 4.3172010779380798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 -1.0046504437923431e-02</internalNodes>
          <leafValues>
            -2.0691779255867004e-01 6.0722917318344116e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -4.6311467885971069e-03</internalNodes>
          <leafValues>
            1.9761617481708527e-01 -6.3852928578853607e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -2.3681664606556296e-04</internalNodes>
          <leafValues>
            -1.8802723288536072e-01 6.6411375999450684e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -1.4289696700870991e-03</internalNodes>
          <leafValues>
            1.4431682229042053e-01 -9.0444862842559814e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 1.7120461910963058e-02</internalNodes>
          <leafValues>
            9.8489388823509216e-02 -1.2811826169490814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -8.5752643644809723e-04</internalNodes>
          <leafValues>
            -3.5815390944480896e-01 3.3296797424554825e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 -3.0173535924404860e-04</internalNodes>
          <leafValues>
            1.6562807559967041e-01 -8.4978595376014709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -4.1827341192401946e-04</internalNodes>
          <leafValues>
            1.3547036051750183e-01 -9.9382996559143066e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -6.1905598267912865e-03</internalNodes>
          <leafValues>
            2.8222280740737915e-01 -4.8814717680215836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 5.8901107311248779e-01</internalNodes>
          <leafValues>
            -2.1904975175857544e-02 5.5402594804763794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 2.4545937776565552e-03</internalNodes>
          <leafValues>
            -7.3213100433349609e-02 1.4842432737350464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -1.4044484123587608e-04</internalNodes>
          <leafValues>
            -1.2695552408695221e-01 8.9900352060794830e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -2.3489337763749063e-04</internalNodes>
          <leafValues>
            -1.2292005121707916e-01 8.8735558092594147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -2.0073195919394493e-03</internalNodes>
          <leafValues>
            2.2230713069438934e-01 -4.8327878117561340e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -2.4220530758611858e-04</internalNodes>
          <leafValues>
            -1.6953794658184052e-01 8.0741174519062042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -1.5221358626149595e-04</internalNodes>
          <leafValues>
            -1.5394541621208191e-01 7.1502931416034698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 2.4347977887373418e-04</internalNodes>
          <leafValues>
            1.1203240603208542e-01 -1.1265963315963745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 9.7309961915016174e-02</internalNodes>
          <leafValues>
            -2.1847894415259361e-02 5.1911318302154541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -2.5264540687203407e-02</internalNodes>
          <leafValues>
            6.9247376918792725e-01 -1.4558876864612103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 7.1918987669050694e-04</internalNodes>
          <leafValues>
            -7.0998117327690125e-02 1.5523588657379150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -7.8063318505883217e-04</internalNodes>
          <leafValues>
            -1.8941149115562439e-01 7.8208386898040771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -1.3390352251008153e-04</internalNodes>
          <leafValues>
            -1.3945080339908600e-01 8.6166448891162872e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -2.2379338741302490e-02</internalNodes>
          <leafValues>
            5.2009505033493042e-01 -2.2633260115981102e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 -3.6022220738232136e-03</internalNodes>
          <leafValues>
            1.1645831912755966e-01 -8.9314498007297516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -2.2469938267022371e-03</internalNodes>
          <leafValues>
            1.1811841279268265e-01 -9.8938792943954468e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -4.6266854042187333e-04</internalNodes>
          <leafValues>
            -2.4853491783142090e-01 5.0615329295396805e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 6.8869075039401650e-04</internalNodes>
          <leafValues>
            -8.7783068418502808e-02 1.3016691803932190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -1.1352341971360147e-04</internalNodes>
          <leafValues>
            9.2770062386989594e-02 -1.0866620391607285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 6.6207014024257660e-03</internalNodes>
          <leafValues>
            -8.0828495323657990e-02 1.6970190405845642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 9.8202319350093603e-04</internalNodes>
          <leafValues>
            -5.6940134614706039e-02 1.8781796097755432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -2.2352534532546997e-01</internalNodes>
          <leafValues>
            2.9863691329956055e-01 -4.2619884014129639e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -1.0869132354855537e-02</internalNodes>
          <leafValues>
            5.0530171394348145e-01 -2.0442048087716103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 6.2776310369372368e-04</internalNodes>
          <leafValues>
            -8.6323387920856476e-02 1.2104833871126175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -4.5502794091589749e-04</internalNodes>
          <leafValues>
            1.4688464999198914e-01 -8.2849718630313873e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 9.9569736048579216e-03</internalNodes>
          <leafValues>
            -7.6289042830467224e-02 1.6463746130466461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 5.1633664406836033e-03</internalNodes>
          <leafValues>
            5.1448456943035126e-02 -2.1716575324535370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 -6.8819075822830200e-03</internalNodes>
          <leafValues>
            -1.2922506034374237e-01 8.1188000738620758e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -1.5294928103685379e-02</internalNodes>
          <leafValues>
            1.4977411925792694e-01 -8.8451504707336426e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -7.3723336681723595e-03</internalNodes>
          <leafValues>
            1.4884459972381592e-01 -8.3457604050636292e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 3.6824992857873440e-03</internalNodes>
          <leafValues>
            -8.8126726448535919e-02 1.3924844563007355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 3.5220617428421974e-03</internalNodes>
          <leafValues>
            9.6091449260711670e-02 -1.1221029609441757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -7.6370890019461513e-04</internalNodes>
          <leafValues>
            1.3805283606052399e-01 -7.6367676258087158e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -1.2192627036711201e-04</internalNodes>
          <leafValues>
            -1.4141446352005005e-01 7.6815381646156311e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -9.4425503630191088e-04</internalNodes>
          <leafValues>
            -1.7841373383998871e-01 5.4997138679027557e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0463157156482339e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 687 3.7340148992370814e-05</internalNodes>
          <leafValues>
            -2.0269133150577545e-01 1.3307565450668335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -1.8233420269098133e-04</internalNodes>
          <leafValues>
            1.3755597174167633e-01 -1.4761072397232056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 2.4141925387084484e-03</internalNodes>
          <leafValues>
            5.3775656968355179e-02 -3.3010676503181458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -3.3435819204896688e-04</internalNodes>
          <leafValues>
            2.3892539739608765e-01 -7.8895963728427887e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 8.1887893611565232e-04</internalNodes>
          <leafValues>
            -1.6830992698669434e-01 1.2141272425651550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 4.5152697712182999e-03</internalNodes>
          <leafValues>
            -1.0320005565881729e-01 2.1799066662788391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -2.9882515082135797e-04</internalNodes>
          <leafValues>
            -2.3697899281978607e-01 8.6365059018135071e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -2.4381099501624703e-04</internalNodes>
          <leafValues>
            -2.3050118982791901e-01 7.2795666754245758e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 -2.0656622946262360e-03</internalNodes>
          <leafValues>
            2.0496504008769989e-01 -7.2464898228645325e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 8.8820193195715547e-04</internalNodes>
          <leafValues>
            3.8639958947896957e-02 -3.3210545778274536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 2.7337711071595550e-04</internalNodes>
          <leafValues>
            -9.3636088073253632e-02 2.0348447561264038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -2.0460899395402521e-04</internalNodes>
          <leafValues>
            -1.7503315210342407e-01 1.1536545306444168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -7.3612867854535580e-03</internalNodes>
          <leafValues>
            2.4663282930850983e-01 -8.7320014834403992e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -1.0143105464521796e-04</internalNodes>
          <leafValues>
            -1.4188641309738159e-01 1.0792209208011627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 6.0799522325396538e-03</internalNodes>
          <leafValues>
            9.6464790403842926e-02 -1.6691511869430542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -4.1900956421159208e-04</internalNodes>
          <leafValues>
            -3.0834940075874329e-01 4.7264002263545990e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 3.3046454191207886e-03</internalNodes>
          <leafValues>
            -6.4705252647399902e-02 2.1666981279850006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 6.8452265113592148e-03</internalNodes>
          <leafValues>
            -6.2995702028274536e-02 2.8785035014152527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -1.8190649151802063e-01</internalNodes>
          <leafValues>
            6.8405216932296753e-01 -1.1669448576867580e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 3.5659569501876831e-01</internalNodes>
          <leafValues>
            -1.6439503058791161e-02 6.0807222127914429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -2.0934190601110458e-02</internalNodes>
          <leafValues>
            2.9762220382690430e-01 -3.6736384034156799e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -6.7302142269909382e-04</internalNodes>
          <leafValues>
            1.0525741428136826e-01 -1.2162607163190842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 4.7102634562179446e-04</internalNodes>
          <leafValues>
            -1.0962756723165512e-01 1.3155503571033478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 9.0504225227050483e-05</internalNodes>
          <leafValues>
            -1.2091492116451263e-01 1.3389250636100769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -5.3421041229739785e-04</internalNodes>
          <leafValues>
            -2.8311380743980408e-01 5.1491566002368927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -1.6168663278222084e-03</internalNodes>
          <leafValues>
            1.1525358259677887e-01 -1.0564695298671722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -2.2328029444906861e-04</internalNodes>
          <leafValues>
            -1.6523957252502441e-01 7.3482394218444824e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -3.1238223891705275e-04</internalNodes>
          <leafValues>
            1.3811855018138885e-01 -9.4003938138484955e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 1.2617546599358320e-03</internalNodes>
          <leafValues>
            -7.2209671139717102e-02 1.9571678340435028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 6.1688417196273804e-01</internalNodes>
          <leafValues>
            -1.4213842339813709e-02 5.7298439741134644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -2.0591213251464069e-04</internalNodes>
          <leafValues>
            -1.4601668715476990e-01 8.5123084485530853e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -2.8502492932602763e-04</internalNodes>
          <leafValues>
            1.0086607187986374e-01 -1.2231855094432831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 1.0528901591897011e-02</internalNodes>
          <leafValues>
            1.0439796745777130e-01 -1.2659613788127899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 -1.0517328977584839e-01</internalNodes>
          <leafValues>
            1.9211314618587494e-01 -7.6015859842300415e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 3.6879947874695063e-03</internalNodes>
          <leafValues>
            2.8618410229682922e-02 -3.9295831322669983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -2.4907760322093964e-02</internalNodes>
          <leafValues>
            3.8755717873573303e-01 -2.9252039268612862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -9.9503993988037109e-03</internalNodes>
          <leafValues>
            -1.8722355365753174e-01 6.0961861163377762e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 4.8812227323651314e-03</internalNodes>
          <leafValues>
            -3.0369853600859642e-02 3.3036190271377563e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -3.8193335058167577e-04</internalNodes>
          <leafValues>
            -2.0245081186294556e-01 5.5658485740423203e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 2.6925730705261230e-01</internalNodes>
          <leafValues>
            -1.9329909235239029e-02 6.9807350635528564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 1.0019219480454922e-03</internalNodes>
          <leafValues>
            3.1637400388717651e-02 -3.8109749555587769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 4.3263491243124008e-03</internalNodes>
          <leafValues>
            -2.8690198436379433e-02 4.6919941902160645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 4.6339211985468864e-03</internalNodes>
          <leafValues>
            4.0928795933723450e-02 -3.0644503235816956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -1.3064919039607048e-03</internalNodes>
          <leafValues>
            -1.9673633575439453e-01 5.6956794112920761e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 1.1900227982550859e-03</internalNodes>
          <leafValues>
            -7.3672220110893250e-02 1.4792148768901825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -3.4928618697449565e-04</internalNodes>
          <leafValues>
            1.1552401632070541e-01 -1.1274220794439316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 2.5612521171569824e-01</internalNodes>
          <leafValues>
            -1.7940508201718330e-02 5.9049814939498901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 9.6340139862149954e-04</internalNodes>
          <leafValues>
            9.6910730004310608e-02 -1.1159592866897583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 -2.8361524455249310e-03</internalNodes>
          <leafValues>
            3.2568776607513428e-01 -3.4423992037773132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -2.6529972092248499e-04</internalNodes>
          <leafValues>
            -1.9778235256671906e-01 5.4205525666475296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 8.4522794932126999e-03</internalNodes>
          <leafValues>
            -6.0388226062059402e-02 1.9169434905052185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 7.7000178862363100e-04</internalNodes>
          <leafValues>
            -7.7845118939876556e-02 1.4706951379776001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -4.3121341150254011e-04</internalNodes>
          <leafValues>
            -1.6084080934524536e-01 6.6485576331615448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -3.4460902679711580e-04</internalNodes>
          <leafValues>
            1.2708409130573273e-01 -8.0909699201583862e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -2.3088032321538776e-04</internalNodes>
          <leafValues>
            -2.0366546511650085e-01 7.1544043719768524e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 1.0371215641498566e-02</internalNodes>
          <leafValues>
            -5.8845948427915573e-02 2.1958544850349426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 -1.8082823953591287e-04</internalNodes>
          <leafValues>
            -1.5268625319004059e-01 8.1017792224884033e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 1.3479419285431504e-03</internalNodes>
          <leafValues>
            -7.1167431771755219e-02 1.5885776281356812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 -9.5473267138004303e-03</internalNodes>
          <leafValues>
            -1.9641798734664917e-01 6.2428053468465805e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 4.8945029266178608e-04</internalNodes>
          <leafValues>
            -7.4579313397407532e-02 1.5059591829776764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 -4.9467280041426420e-04</internalNodes>
          <leafValues>
            -1.4877851307392120e-01 7.6943948864936829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 1.7860515508800745e-03</internalNodes>
          <leafValues>
            5.4240208119153976e-02 -2.0081269741058350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -6.0319120530039072e-04</internalNodes>
          <leafValues>
            1.5847703814506531e-01 -6.1658136546611786e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 9.2242643237113953e-02</internalNodes>
          <leafValues>
            -1.9256260246038437e-02 4.9279257655143738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -5.1530334167182446e-03</internalNodes>
          <leafValues>
            2.7089172601699829e-01 -3.7535119801759720e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -6.2450263649225235e-03</internalNodes>
          <leafValues>
            -3.5692155361175537e-01 3.0724657699465752e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 1.0394696146249771e-02</internalNodes>
          <leafValues>
            -4.3343782424926758e-02 2.4637816846370697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 1.2241930700838566e-02</internalNodes>
          <leafValues>
            -7.4982151389122009e-02 1.4122186601161957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 1.1602636426687241e-02</internalNodes>
          <leafValues>
            2.7253272011876106e-02 -3.8803294301033020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -4.0581944631412625e-04</internalNodes>
          <leafValues>
            1.1062848567962646e-01 -9.9317632615566254e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 2.1079480648040771e-03</internalNodes>
          <leafValues>
            4.8226803541183472e-02 -2.3894608020782471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 2.8982919454574585e-01</internalNodes>
          <leafValues>
            -1.4117972925305367e-02 7.7658045291900635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 7.5231865048408508e-03</internalNodes>
          <leafValues>
            2.9115639626979828e-02 -3.8096624612808228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 1.2780392542481422e-02</internalNodes>
          <leafValues>
            -3.5358082503080368e-02 2.6778438687324524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 -6.0484576970338821e-03</internalNodes>
          <leafValues>
            1.2034287303686142e-01 -7.7301248908042908e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -3.3422277192585170e-04</internalNodes>
          <leafValues>
            1.4818976819515228e-01 -7.8091971576213837e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 3.7382099777460098e-02</internalNodes>
          <leafValues>
            8.7829858064651489e-02 -1.2476681917905807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 1.7748521268367767e-01</internalNodes>
          <leafValues>
            -3.3738516271114349e-02 4.0134626626968384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -5.1131425425410271e-04</internalNodes>
          <leafValues>
            -2.1476909518241882e-01 4.4810254126787186e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -4.4574216008186340e-03</internalNodes>
          <leafValues>
            3.2680433988571167e-01 -3.0666196718811989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -1.1444722622400150e-04</internalNodes>
          <leafValues>
            -1.2602238357067108e-01 7.7370055019855499e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 8.3906892687082291e-03</internalNodes>
          <leafValues>
            2.4583749473094940e-02 -3.8608360290527344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -1.1682542972266674e-03</internalNodes>
          <leafValues>
            1.9889685511589050e-01 -5.3655844181776047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -1.1384488083422184e-02</internalNodes>
          <leafValues>
            4.6091535687446594e-01 -2.1448988467454910e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -1.1244222521781921e-02</internalNodes>
          <leafValues>
            -3.4675601124763489e-01 3.0384182929992676e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 1.2867688201367855e-03</internalNodes>
          <leafValues>
            -7.5744576752185822e-02 1.4930814504623413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 3.9118134975433350e-01</internalNodes>
          <leafValues>
            -1.2564764358103275e-02 7.0884907245635986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -8.7175089865922928e-03</internalNodes>
          <leafValues>
            2.9028788208961487e-01 -3.2234307378530502e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -1.9103667000308633e-04</internalNodes>
          <leafValues>
            -1.3382542133331299e-01 7.2229161858558655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 6.5851426916196942e-04</internalNodes>
          <leafValues>
            -5.2500441670417786e-02 1.8666937947273254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 1.2657202780246735e-02</internalNodes>
          <leafValues>
            9.5645196735858917e-02 -1.3695418834686279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -1.1149029433727264e-01</internalNodes>
          <leafValues>
            -5.0675398111343384e-01 2.3738654330372810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 -8.5348729044198990e-03</internalNodes>
          <leafValues>
            -3.7758719921112061e-01 2.7196520939469337e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 6.0546146705746651e-03</internalNodes>
          <leafValues>
            -3.0265485867857933e-02 3.3117800951004028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -4.1208235779777169e-04</internalNodes>
          <leafValues>
            -1.9050134718418121e-01 5.3356047719717026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -6.0302333440631628e-04</internalNodes>
          <leafValues>
            1.5584824979305267e-01 -7.2055608034133911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 -7.4926420347765088e-04</internalNodes>
          <leafValues>
            1.1441846191883087e-01 -9.5677472651004791e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 1.6894397558644414e-03</internalNodes>
          <leafValues>
            -2.5866994634270668e-02 3.8897982239723206e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 9.7475509392097592e-04</internalNodes>
          <leafValues>
            3.7209525704383850e-02 -2.6264643669128418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 5.3785566706210375e-04</internalNodes>
          <leafValues>
            -8.1689558923244476e-02 1.2130042165517807e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0360192549414933e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 776 -8.3333713700994849e-04</internalNodes>
          <leafValues>
            1.5873523056507111e-01 -1.7323109507560730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -1.6025012882892042e-04</internalNodes>
          <leafValues>
            -2.1292123198509216e-01 8.5441738367080688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 -2.8528429567813873e-02</internalNodes>
          <leafValues>
            5.5680978298187256e-01 -2.8005888685584068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 -2.0977891108486801e-04</internalNodes>
          <leafValues>
            -2.2758357226848602e-01 5.9435985982418060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 3.5118468804284930e-04</internalNodes>
          <leafValues>
            -1.1243481189012527e-01 1.6570688784122467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 3.3945736940950155e-03</internalNodes>
          <leafValues>
            6.4700953662395477e-02 -3.8962560892105103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 -7.7306067396420985e-05</internalNodes>
          <leafValues>
            7.7990062534809113e-02 -1.5849141776561737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 1.2626477109733969e-04</internalNodes>
          <leafValues>
            -1.3253550231456757e-01 1.3424386084079742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 1.4804629608988762e-03</internalNodes>
          <leafValues>
            -9.2099234461784363e-02 1.7489217221736908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 -2.1016807295382023e-04</internalNodes>
          <leafValues>
            -2.0460075139999390e-01 7.0909909904003143e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 1.4931844780221581e-03</internalNodes>
          <leafValues>
            3.8054890930652618e-02 -4.2494028806686401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 -7.4443385004997253e-02</internalNodes>
          <leafValues>
            -6.3561105728149414e-01 -4.5897611416876316e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 3.8777422159910202e-02</internalNodes>
          <leafValues>
            -2.9889464378356934e-02 3.1506559252738953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 5.9153568744659424e-01</internalNodes>
          <leafValues>
            -1.1198729276657104e-02 5.7672560214996338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 3.4056447446346283e-02</internalNodes>
          <leafValues>
            -6.7571267485618591e-02 2.1736091375350952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 1.5772392973303795e-02</internalNodes>
          <leafValues>
            1.1846990883350372e-01 -1.1899889260530472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 1.2152759882155806e-04</internalNodes>
          <leafValues>
            -1.5786650776863098e-01 8.9601248502731323e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 -1.9501205533742905e-03</internalNodes>
          <leafValues>
            1.2205189466476440e-01 -1.0664758831262589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -1.9445282220840454e-01</internalNodes>
          <leafValues>
            3.9239138364791870e-01 -4.0783245116472244e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 4.9453868996351957e-04</internalNodes>
          <leafValues>
            4.5064993202686310e-02 -2.9723742604255676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 2.4013184010982513e-03</internalNodes>
          <leafValues>
            -9.3427956104278564e-02 1.3352741301059723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -9.3773789703845978e-03</internalNodes>
          <leafValues>
            2.2729463875293732e-01 -5.9836607426404953e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 -9.4596277922391891e-03</internalNodes>
          <leafValues>
            1.4164957404136658e-01 -8.3803415298461914e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 1.2348413001745939e-03</internalNodes>
          <leafValues>
            -8.6036100983619690e-02 1.6204422712326050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -5.8139819884672761e-04</internalNodes>
          <leafValues>
            -2.5062403082847595e-01 5.6742094457149506e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -3.3667957177385688e-04</internalNodes>
          <leafValues>
            -2.0473277568817139e-01 5.2207428961992264e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 -4.0537660242989659e-04</internalNodes>
          <leafValues>
            1.5591336786746979e-01 -8.7488964200019836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 -6.9329485995694995e-04</internalNodes>
          <leafValues>
            -1.5653672814369202e-01 9.0009279549121857e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -6.8604876287281513e-04</internalNodes>
          <leafValues>
            1.1752754449844360e-01 -1.0934016853570938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 9.3729776563122869e-04</internalNodes>
          <leafValues>
            -5.2973333746194839e-02 2.4068136513233185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -3.2728869700804353e-04</internalNodes>
          <leafValues>
            7.8385055065155029e-02 -1.4294490218162537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 4.2129191569983959e-03</internalNodes>
          <leafValues>
            1.1111678183078766e-01 -1.2960766255855560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -3.6629789974540472e-04</internalNodes>
          <leafValues>
            -2.1225550770759583e-01 4.7847893089056015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 2.9588635079562664e-03</internalNodes>
          <leafValues>
            -6.0989201068878174e-02 1.6903272271156311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 -4.9404329620301723e-03</internalNodes>
          <leafValues>
            1.4545685052871704e-01 -7.1250617504119873e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 -2.1245742391329259e-04</internalNodes>
          <leafValues>
            -1.2432433664798737e-01 8.7629310786724091e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 2.0927911996841431e-01</internalNodes>
          <leafValues>
            -1.5246855095028877e-02 7.7804225683212280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 1.0258299298584461e-02</internalNodes>
          <leafValues>
            -4.1684955358505249e-02 2.3043003678321838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -9.8027987405657768e-04</internalNodes>
          <leafValues>
            1.6018258035182953e-01 -6.8804331123828888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 -1.1044516577385366e-04</internalNodes>
          <leafValues>
            -1.4196504652500153e-01 7.9435624182224274e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 -4.7073990572243929e-04</internalNodes>
          <leafValues>
            1.6567091643810272e-01 -6.1923217028379440e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.8374198407400399e-04</internalNodes>
          <leafValues>
            -1.8418580293655396e-01 6.9737091660499573e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 4.6625186223536730e-04</internalNodes>
          <leafValues>
            -7.4494943022727966e-02 1.7668238282203674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -4.5131531078368425e-04</internalNodes>
          <leafValues>
            -2.2630842030048370e-01 5.0856307148933411e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 3.4882419276982546e-04</internalNodes>
          <leafValues>
            -8.7468191981315613e-02 1.2557937204837799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 1.9586106645874679e-04</internalNodes>
          <leafValues>
            6.8254165351390839e-02 -1.5872444212436676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -2.0963489077985287e-04</internalNodes>
          <leafValues>
            -1.4994888007640839e-01 6.8843401968479156e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 7.9212430864572525e-03</internalNodes>
          <leafValues>
            -7.5399234890937805e-02 1.6682578623294830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 5.8895517140626907e-03</internalNodes>
          <leafValues>
            9.4339095056056976e-02 -1.3188292086124420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 -2.7299677021801472e-03</internalNodes>
          <leafValues>
            -1.2574459612369537e-01 8.2553617656230927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 2.2396975755691528e-01</internalNodes>
          <leafValues>
            -2.3823253810405731e-02 5.0591349601745605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -4.1567310108803213e-04</internalNodes>
          <leafValues>
            -1.7198088765144348e-01 6.5847069025039673e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -2.1292871679179370e-04</internalNodes>
          <leafValues>
            9.9040821194648743e-02 -1.1012466251850128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 1.1598176788538694e-03</internalNodes>
          <leafValues>
            -6.4658828079700470e-02 1.9357539713382721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 1.6051603597588837e-04</internalNodes>
          <leafValues>
            6.9881975650787354e-02 -1.8905514478683472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -2.3412634618580341e-04</internalNodes>
          <leafValues>
            -1.9981312751770020e-01 5.6411605328321457e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 1.2497645802795887e-03</internalNodes>
          <leafValues>
            5.1328301429748535e-02 -2.2746902704238892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 2.6020747609436512e-03</internalNodes>
          <leafValues>
            -3.8302779197692871e-02 3.0071520805358887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 6.8943202495574951e-04</internalNodes>
          <leafValues>
            -9.0427987277507782e-02 1.1187471449375153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 9.9159609526395798e-03</internalNodes>
          <leafValues>
            9.8042257130146027e-02 -1.1003329604864120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 -2.4106504861265421e-03</internalNodes>
          <leafValues>
            1.9728685915470123e-01 -6.1847005039453506e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 5.0263220071792603e-01</internalNodes>
          <leafValues>
            -2.3344080895185471e-02 5.8115148544311523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 3.7841890007257462e-02</internalNodes>
          <leafValues>
            1.9275125116109848e-02 -6.5243202447891235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 5.0033684819936752e-03</internalNodes>
          <leafValues>
            -5.9994410723447800e-02 1.6968049108982086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 -1.7453979700803757e-02</internalNodes>
          <leafValues>
            2.7114129066467285e-01 -3.6336101591587067e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 1.2446310371160507e-02</internalNodes>
          <leafValues>
            4.1077442467212677e-02 -2.3249901831150055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 6.0247518122196198e-03</internalNodes>
          <leafValues>
            -4.8395585268735886e-02 1.9147683680057526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 -3.9061275310814381e-03</internalNodes>
          <leafValues>
            -1.7583747208118439e-01 5.9396192431449890e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 2.4499874562025070e-03</internalNodes>
          <leafValues>
            -4.9559690058231354e-02 2.0362035930156708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -1.6539252828806639e-04</internalNodes>
          <leafValues>
            -1.4843733608722687e-01 7.7001623809337616e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 4.1874973103404045e-03</internalNodes>
          <leafValues>
            4.8586092889308929e-02 -2.0336759090423584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 1.5964798629283905e-01</internalNodes>
          <leafValues>
            -1.7523163929581642e-02 5.7790017127990723e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 -2.4971206486225128e-01</internalNodes>
          <leafValues>
            5.9915322065353394e-01 -1.3870065100491047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -4.6366365859284997e-04</internalNodes>
          <leafValues>
            -1.9241648912429810e-01 4.9055933952331543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -3.5982613917440176e-04</internalNodes>
          <leafValues>
            9.7262576222419739e-02 -1.0042489320039749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 7.6172727858647704e-04</internalNodes>
          <leafValues>
            -5.0120055675506592e-02 2.5043109059333801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 -1.2061175890266895e-02</internalNodes>
          <leafValues>
            -6.4877545833587646e-01 1.4368408359587193e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -2.9287599027156830e-02</internalNodes>
          <leafValues>
            4.9616900086402893e-01 -2.1060781553387642e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 -7.1771303191781044e-03</internalNodes>
          <leafValues>
            3.2545831799507141e-01 -2.7955822646617889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 -1.6201402992010117e-02</internalNodes>
          <leafValues>
            1.6222704946994781e-01 -5.5783364921808243e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 -1.5686322876717895e-04</internalNodes>
          <leafValues>
            -1.2660653889179230e-01 8.0808795988559723e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 6.4083948731422424e-02</internalNodes>
          <leafValues>
            -1.6921715810894966e-02 5.9131276607513428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -2.9966646432876587e-01</internalNodes>
          <leafValues>
            -8.1971907615661621e-01 1.2759269215166569e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 -1.1349171400070190e-03</internalNodes>
          <leafValues>
            -2.1882052719593048e-01 3.7110358476638794e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 7.8395023941993713e-02</internalNodes>
          <leafValues>
            -1.5552069060504436e-02 5.7920366525650024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 -4.7955245827324688e-04</internalNodes>
          <leafValues>
            -1.6485604643821716e-01 5.8334931731224060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 2.5887587107717991e-03</internalNodes>
          <leafValues>
            3.3170953392982483e-02 -2.9037791490554810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 1.9870945252478123e-03</internalNodes>
          <leafValues>
            -6.5871551632881165e-02 1.6938778758049011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 -5.6719519197940826e-03</internalNodes>
          <leafValues>
            3.0148524045944214e-01 -2.8844702988862991e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 1.2458550743758678e-02</internalNodes>
          <leafValues>
            -6.1870675534009933e-02 1.4307662844657898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 -2.5920933112502098e-03</internalNodes>
          <leafValues>
            -3.0847913026809692e-01 3.1627293676137924e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 1.1898720636963844e-02</internalNodes>
          <leafValues>
            5.0602030009031296e-02 -2.0024220645427704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 -2.4105119705200195e-01</internalNodes>
          <leafValues>
            4.8072889447212219e-01 -1.8323488533496857e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 -7.8496243804693222e-04</internalNodes>
          <leafValues>
            1.2054343521595001e-01 -8.5232019424438477e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 1.9539729692041874e-03</internalNodes>
          <leafValues>
            -4.3768003582954407e-02 2.3406805098056793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 7.1162539534270763e-03</internalNodes>
          <leafValues>
            -5.3714200854301453e-02 1.6942253708839417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 -2.3094955831766129e-03</internalNodes>
          <leafValues>
            -1.5100371837615967e-01 6.4510256052017212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 7.1517787873744965e-03</internalNodes>
          <leafValues>
            4.6916611492633820e-02 -2.2160777449607849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 2.1817265078425407e-02</internalNodes>
          <leafValues>
            3.4262742847204208e-02 -2.5034689903259277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 7.9925246536731720e-03</internalNodes>
          <leafValues>
            1.4282992109656334e-02 -6.5095388889312744e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0081924134865403e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 857 -8.3010445814579725e-04</internalNodes>
          <leafValues>
            1.7059037089347839e-01 -1.4541524648666382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 -6.3993997173383832e-05</internalNodes>
          <leafValues>
            9.4923727214336395e-02 -1.7890475690364838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -1.8984716734848917e-04</internalNodes>
          <leafValues>
            -1.8971282243728638e-01 8.4102444350719452e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 1.3461455237120390e-03</internalNodes>
          <leafValues>
            -7.7650219202041626e-02 1.8860320746898651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -2.3749654064886272e-04</internalNodes>
          <leafValues>
            -1.8365669250488281e-01 7.7048540115356445e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 -8.2429468631744385e-02</internalNodes>
          <leafValues>
            1.5625013411045074e-01 -1.3043257594108582e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 2.5436955690383911e-01</internalNodes>
          <leafValues>
            -3.8740795105695724e-02 4.6415835618972778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 -6.5058888867497444e-04</internalNodes>
          <leafValues>
            1.3780274987220764e-01 -1.2266745418310165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 -3.8098853547126055e-03</internalNodes>
          <leafValues>
            1.6201888024806976e-01 -9.9444076418876648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 1.3295419048517942e-03</internalNodes>
          <leafValues>
            1.1669030785560608e-01 -2.2255350649356842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 -1.6974239770206623e-05</internalNodes>
          <leafValues>
            5.2745845168828964e-02 -1.9864504039287567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -2.3301766486838460e-04</internalNodes>
          <leafValues>
            -1.7694234848022461e-01 1.0110595077276230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 -1.0420858860015869e-02</internalNodes>
          <leafValues>
            2.1700969338417053e-01 -7.1794532239437103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 1.6090364661067724e-03</internalNodes>
          <leafValues>
            -7.5172960758209229e-02 1.8244698643684387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 -1.9178830552846193e-04</internalNodes>
          <leafValues>
            -1.7172446846961975e-01 7.6694518327713013e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 7.9394207568839192e-04</internalNodes>
          <leafValues>
            -8.5111960768699646e-02 1.5751087665557861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 -6.0895504429936409e-04</internalNodes>
          <leafValues>
            1.7377954721450806e-01 -8.5323803126811981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 -2.5923276552930474e-04</internalNodes>
          <leafValues>
            -1.7284405231475830e-01 6.8699277937412262e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 -7.5819678604602814e-02</internalNodes>
          <leafValues>
            7.6874572038650513e-01 -8.0218603834509850e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 3.6500301212072372e-04</internalNodes>
          <leafValues>
            4.9775004386901855e-02 -2.2163721919059753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 -5.1719946786761284e-03</internalNodes>
          <leafValues>
            3.2963553071022034e-01 -3.2966163009405136e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 1.6519576311111450e-03</internalNodes>
          <leafValues>
            3.2915301620960236e-02 -3.0072480440139771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 4.8502811114303768e-04</internalNodes>
          <leafValues>
            -9.5991343259811401e-02 1.3407789170742035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 -3.5440571606159210e-02</internalNodes>
          <leafValues>
            3.3188539743423462e-01 -2.6344865560531616e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 -1.6367965145036578e-04</internalNodes>
          <leafValues>
            -1.4594426751136780e-01 8.0660432577133179e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 877 1.5965008642524481e-03</internalNodes>
          <leafValues>
            -6.5427601337432861e-02 2.2641485929489136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -1.7232134996447712e-04</internalNodes>
          <leafValues>
            -1.4029517769813538e-01 8.7893515825271606e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 6.6479500383138657e-03</internalNodes>
          <leafValues>
            -7.0208519697189331e-02 1.7096078395843506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 878 -1.1758934851968661e-04</internalNodes>
          <leafValues>
            -1.3271643221378326e-01 7.4262350797653198e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 3.5012362059205770e-04</internalNodes>
          <leafValues>
            -6.0552995651960373e-02 1.8776711821556091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 2.5681478902697563e-02</internalNodes>
          <leafValues>
            3.6658484488725662e-02 -2.7756473422050476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 1.3145009288564324e-03</internalNodes>
          <leafValues>
            -4.6648621559143066e-02 2.0601385831832886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -3.0744139803573489e-04</internalNodes>
          <leafValues>
            9.7610935568809509e-02 -1.0406366735696793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 1.1337024625390768e-03</internalNodes>
          <leafValues>
            4.0257845073938370e-02 -2.7754077315330505e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 4.1101002134382725e-03</internalNodes>
          <leafValues>
            5.3253475576639175e-02 -1.9337049126625061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 883 -5.4608462378382683e-03</internalNodes>
          <leafValues>
            2.0120617747306824e-01 -4.9688033759593964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 6.7640645429491997e-03</internalNodes>
          <leafValues>
            -5.1695667207241058e-02 2.0455375313758850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.9611038442235440e-04</internalNodes>
          <leafValues>
            -1.4087465405464172e-01 7.1902640163898468e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 -1.4137714169919491e-03</internalNodes>
          <leafValues>
            1.0398422926664352e-01 -9.7240455448627472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 1.8252234440296888e-03</internalNodes>
          <leafValues>
            -7.4526362121105194e-02 1.3855786621570587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 2.2029134925105609e-05</internalNodes>
          <leafValues>
            -1.1031478643417358e-01 1.1056656390428543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -2.9399688355624676e-04</internalNodes>
          <leafValues>
            -1.8437902629375458e-01 6.0593154281377792e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 -6.9038156652823091e-04</internalNodes>
          <leafValues>
            1.1696919798851013e-01 -1.0324029624462128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 1.5219122171401978e-01</internalNodes>
          <leafValues>
            -1.7089826986193657e-02 6.0239946842193604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 5.5525712668895721e-03</internalNodes>
          <leafValues>
            2.4926429614424706e-02 -4.4767823815345764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 -3.2700982410460711e-04</internalNodes>
          <leafValues>
            1.4299349486827850e-01 -7.4312351644039154e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 1.8917815759778023e-02</internalNodes>
          <leafValues>
            8.1938378512859344e-02 -1.5374626219272614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 2.4887558072805405e-02</internalNodes>
          <leafValues>
            7.1059554815292358e-02 -1.6599546372890472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 894 1.1516681406646967e-03</internalNodes>
          <leafValues>
            4.9220129847526550e-02 -2.3417216539382935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 895 4.6585834026336670e-01</internalNodes>
          <leafValues>
            1.8544316291809082e-02 -5.8311045169830322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 896 4.0785642340779305e-03</internalNodes>
          <leafValues>
            -7.6595604419708252e-02 1.3355658948421478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 897 2.9115262441337109e-03</internalNodes>
          <leafValues>
            9.9575936794281006e-02 -1.1616607755422592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 898 1.0282578468322754e+00</internalNodes>
          <leafValues>
            -2.3809000849723816e-02 4.2787900567054749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 899 3.8887578994035721e-03</internalNodes>
          <leafValues>
            9.5604486763477325e-02 -1.1224473267793655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 900 2.9193330556154251e-03</internalNodes>
          <leafValues>
            -9.1221399605274200e-02 1.3049231469631195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 901 -4.7773992992006242e-04</internalNodes>
          <leafValues>
            -2.5756630301475525e-01 3.8800649344921112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 902 2.3832062724977732e-03</internalNodes>
          <leafValues>
            -5.7776045054197311e-02 1.5760655701160431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 903 -7.5051427120342851e-04</internalNodes>
          <leafValues>
            -2.2312636673450470e-01 4.4268403202295303e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 904 -6.9139376282691956e-03</internalNodes>
          <leafValues>
            -5.4629629850387573e-01 1.5679659321904182e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 905 1.8570406828075647e-03</internalNodes>
          <leafValues>
            -3.8940005004405975e-02 2.5491738319396973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -6.2922787037678063e-05</internalNodes>
          <leafValues>
            9.9026903510093689e-02 -1.4843621850013733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 906 4.5219720341265202e-03</internalNodes>
          <leafValues>
            1.0163050144910812e-01 -1.0411565750837326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 907 5.0824321806430817e-03</internalNodes>
          <leafValues>
            -7.5582504272460938e-02 1.4570330083370209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 908 -1.9198333029635251e-04</internalNodes>
          <leafValues>
            -1.3983947038650513e-01 7.4940256774425507e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 909 -3.0341389356181026e-04</internalNodes>
          <leafValues>
            1.3091196119785309e-01 -7.9508461058139801e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 910 2.6559052057564259e-03</internalNodes>
          <leafValues>
            3.6214780062437057e-02 -2.9465770721435547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 911 5.4594728862866759e-04</internalNodes>
          <leafValues>
            -8.7403222918510437e-02 1.1423490941524506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 912 -1.4956307131797075e-03</internalNodes>
          <leafValues>
            1.7350709438323975e-01 -5.3887393325567245e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -4.6642837696708739e-04</internalNodes>
          <leafValues>
            -2.1721887588500977e-01 4.4167790561914444e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 913 6.0465196147561073e-03</internalNodes>
          <leafValues>
            -4.6479906886816025e-02 2.1801257133483887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 7.0249130949378014e-03</internalNodes>
          <leafValues>
            2.1978728473186493e-02 -4.5693859457969666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 914 -1.3422633055597544e-03</internalNodes>
          <leafValues>
            -1.5170252323150635e-01 6.9606527686119080e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 915 3.7536667659878731e-03</internalNodes>
          <leafValues>
            -3.0297826975584030e-02 3.4079951047897339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 916 -3.8275774568319321e-04</internalNodes>
          <leafValues>
            -1.4683042466640472e-01 6.0129158198833466e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 917 -1.6793962568044662e-03</internalNodes>
          <leafValues>
            1.9171783328056335e-01 -4.8546299338340759e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 918 -1.5471854567294940e-05</internalNodes>
          <leafValues>
            -1.2204256653785706e-01 8.1843219697475433e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 919 -1.7531515914015472e-04</internalNodes>
          <leafValues>
            -1.3593384623527527e-01 6.7842245101928711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 920 -1.7126742750406265e-04</internalNodes>
          <leafValues>
            -1.3464929163455963e-01 6.7538395524024963e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 921 -1.3810645788908005e-02</internalNodes>
          <leafValues>
            1.9356168806552887e-01 -4.7770179808139801e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 922 -8.1064328551292419e-03</internalNodes>
          <leafValues>
            1.1162459105253220e-01 -8.2609705626964569e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 923 5.7148169726133347e-03</internalNodes>
          <leafValues>
            -5.4613262414932251e-02 1.7424154281616211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 924 2.7234843000769615e-03</internalNodes>
          <leafValues>
            2.3847607895731926e-02 -3.8319876790046692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 -2.4216833990067244e-03</internalNodes>
          <leafValues>
            -1.4663894474506378e-01 6.2744528055191040e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 926 3.8809459656476974e-02</internalNodes>
          <leafValues>
            -1.8636450171470642e-02 5.6543612480163574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 927 -3.8869288982823491e-04</internalNodes>
          <leafValues>
            1.2597614526748657e-01 -7.8504353761672974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 928 6.5061450004577637e-04</internalNodes>
          <leafValues>
            -7.8750379383563995e-02 1.1462666839361191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 929 -2.2878265008330345e-03</internalNodes>
          <leafValues>
            -4.7463563084602356e-01 2.0287645980715752e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 930 -4.4534197077155113e-03</internalNodes>
          <leafValues>
            1.7439229786396027e-01 -5.6959323585033417e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -1.6326714539900422e-03</internalNodes>
          <leafValues>
            1.7487765848636627e-01 -5.2289005368947983e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 931 -1.7796256579458714e-03</internalNodes>
          <leafValues>
            1.0467957705259323e-01 -1.0405179858207703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 932 1.3633407652378082e-02</internalNodes>
          <leafValues>
            2.2854486480355263e-02 -4.6326357126235962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 933 -7.5976760126650333e-03</internalNodes>
          <leafValues>
            -3.7797465920448303e-01 2.2709444165229797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 934 1.2389315292239189e-02</internalNodes>
          <leafValues>
            -3.8675691932439804e-02 2.6704373955726624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 935 9.6471898723393679e-04</internalNodes>
          <leafValues>
            -6.1272088438272476e-02 1.4412993192672729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 1.5795613580849022e-04</internalNodes>
          <leafValues>
            6.4327254891395569e-02 -1.4692026376724243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 936 9.3145087361335754e-02</internalNodes>
          <leafValues>
            -2.1730633452534676e-02 4.1380727291107178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 937 -4.4219657778739929e-02</internalNodes>
          <leafValues>
            -6.9416660070419312e-01 1.3610962778329849e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 938 4.0125916711986065e-04</internalNodes>
          <leafValues>
            -6.6582672297954559e-02 1.3252460956573486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -2.1453105728141963e-04</internalNodes>
          <leafValues>
            -1.3758401572704315e-01 6.8091779947280884e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 -9.3507296696770936e-05</internalNodes>
          <leafValues>
            9.8344832658767700e-02 -1.1574752628803253e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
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
          7 7 12 12 -1.</_>
        <_>
          7 7 6 6 2.</_>
        <_>
          13 13 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 14 8 -1.</_>
        <_>
          5 9 7 4 2.</_>
        <_>
          12 13 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 8 13 -1.</_>
        <_>
          16 4 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 1 4 -1.</_>
        <_>
          9 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 2 9 -1.</_>
        <_>
          9 14 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 3 3 -1.</_>
        <_>
          10 9 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 8 -1.</_>
        <_>
          3 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 8 -1.</_>
        <_>
          0 3 3 4 2.</_>
        <_>
          3 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 14 -1.</_>
        <_>
          0 0 4 7 2.</_>
        <_>
          4 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 8 2 -1.</_>
        <_>
          16 9 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 2 8 -1.</_>
        <_>
          13 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 1 3 -1.</_>
        <_>
          10 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 10 3 -1.</_>
        <_>
          7 8 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 4 4 -1.</_>
        <_>
          5 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 12 8 -1.</_>
        <_>
          5 7 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 2 4 -1.</_>
        <_>
          9 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 10 3 -1.</_>
        <_>
          4 9 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 3 4 -1.</_>
        <_>
          9 9 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 1 3 -1.</_>
        <_>
          10 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 8 8 -1.</_>
        <_>
          1 5 4 4 2.</_>
        <_>
          5 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 3 3 -1.</_>
        <_>
          9 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 13 6 -1.</_>
        <_>
          4 10 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 17 6 -1.</_>
        <_>
          0 7 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 5 -1.</_>
        <_>
          5 7 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 14 3 -1.</_>
        <_>
          1 5 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 20 4 -1.</_>
        <_>
          0 17 20 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 16 16 -1.</_>
        <_>
          1 2 8 8 2.</_>
        <_>
          9 10 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 20 3 -1.</_>
        <_>
          0 16 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 16 16 -1.</_>
        <_>
          3 4 8 8 2.</_>
        <_>
          11 12 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 12 6 -1.</_>
        <_>
          4 9 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 15 6 -1.</_>
        <_>
          1 16 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 19 6 -1.</_>
        <_>
          1 2 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 14 4 -1.</_>
        <_>
          0 2 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 7 -1.</_>
        <_>
          5 6 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 1 3 -1.</_>
        <_>
          10 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 3 3 -1.</_>
        <_>
          10 10 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 12 -1.</_>
        <_>
          4 6 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 3 3 -1.</_>
        <_>
          11 11 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 3 3 -1.</_>
        <_>
          9 8 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 8 7 -1.</_>
        <_>
          9 11 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 18 -1.</_>
        <_>
          3 0 8 9 2.</_>
        <_>
          11 9 8 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 11 -1.</_>
        <_>
          9 0 9 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 4 -1.</_>
        <_>
          6 12 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 1 3 -1.</_>
        <_>
          10 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 1 3 -1.</_>
        <_>
          10 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 4 2 -1.</_>
        <_>
          7 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 12 -1.</_>
        <_>
          0 4 3 6 2.</_>
        <_>
          3 10 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 9 2 -1.</_>
        <_>
          3 7 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 1 3 -1.</_>
        <_>
          9 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 2 3 -1.</_>
        <_>
          11 5 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 16 -1.</_>
        <_>
          8 1 6 8 2.</_>
        <_>
          14 9 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 18 -1.</_>
        <_>
          6 8 6 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 6 1 -1.</_>
        <_>
          4 14 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 6 11 6 -1.</_>
        <_>
          3 8 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 14 -1.</_>
        <_>
          12 0 4 7 2.</_>
        <_>
          16 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 6 6 -1.</_>
        <_>
          17 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 13 4 6 -1.</_>
        <_>
          16 15 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 7 6 -1.</_>
        <_>
          5 2 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 3 3 -1.</_>
        <_>
          6 9 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 3 1 -1.</_>
        <_>
          9 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 8 10 -1.</_>
        <_>
          13 3 4 10 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 1 8 14 -1.</_>
        <_>
          5 1 4 7 2.</_>
        <_>
          9 8 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 1 3 -1.</_>
        <_>
          9 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 1 -1.</_>
        <_>
          8 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 8 16 -1.</_>
        <_>
          4 3 4 8 2.</_>
        <_>
          8 11 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 1 3 -1.</_>
        <_>
          8 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 10 -1.</_>
        <_>
          14 3 3 5 2.</_>
        <_>
          17 8 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 12 3 -1.</_>
        <_>
          11 10 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 3 1 -1.</_>
        <_>
          12 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 3 1 -1.</_>
        <_>
          11 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 3 1 -1.</_>
        <_>
          10 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 8 -1.</_>
        <_>
          5 0 3 4 2.</_>
        <_>
          8 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 10 -1.</_>
        <_>
          0 4 3 5 2.</_>
        <_>
          3 9 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 2 2 -1.</_>
        <_>
          7 9 1 1 2.</_>
        <_>
          8 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 14 -1.</_>
        <_>
          16 5 2 7 2.</_>
        <_>
          18 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 6 10 -1.</_>
        <_>
          6 8 3 5 2.</_>
        <_>
          9 13 3 5 2.</_></rects>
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
          7 10 8 10 -1.</_>
        <_>
          7 10 4 5 2.</_>
        <_>
          11 15 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 1 4 -1.</_>
        <_>
          8 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 10 6 -1.</_>
        <_>
          4 17 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 2 2 -1.</_>
        <_>
          9 7 1 1 2.</_>
        <_>
          10 8 1 1 2.</_></rects>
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
          5 12 10 6 -1.</_>
        <_>
          5 14 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 3 1 -1.</_>
        <_>
          13 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 16 -1.</_>
        <_>
          12 0 3 8 2.</_>
        <_>
          15 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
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
          12 0 4 14 -1.</_>
        <_>
          12 0 2 7 2.</_>
        <_>
          14 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 3 1 -1.</_>
        <_>
          14 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 4 -1.</_>
        <_>
          2 7 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 4 -1.</_>
        <_>
          9 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 8 14 -1.</_>
        <_>
          16 5 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 1 3 -1.</_>
        <_>
          11 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 14 -1.</_>
        <_>
          0 13 20 7 2.</_></rects>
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
          4 6 3 4 -1.</_>
        <_>
          4 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 12 -1.</_>
        <_>
          4 4 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 2 6 -1.</_>
        <_>
          9 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 2 4 -1.</_>
        <_>
          4 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 2 2 -1.</_>
        <_>
          14 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 1 3 -1.</_>
        <_>
          7 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 8 1 -1.</_>
        <_>
          2 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 17 -1.</_>
        <_>
          2 3 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 12 4 -1.</_>
        <_>
          8 9 6 2 2.</_>
        <_>
          14 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 1 3 -1.</_>
        <_>
          9 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 2 4 -1.</_>
        <_>
          11 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 2 3 -1.</_>
        <_>
          8 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 6 8 -1.</_>
        <_>
          11 12 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 2 -1.</_>
        <_>
          13 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 15 12 -1.</_>
        <_>
          6 12 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 3 2 -1.</_>
        <_>
          8 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 1 3 -1.</_>
        <_>
          12 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 9 2 -1.</_>
        <_>
          14 9 3 2 3.</_></rects>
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
          4 8 12 12 -1.</_>
        <_>
          8 12 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 9 15 -1.</_>
        <_>
          13 5 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 10 6 -1.</_>
        <_>
          5 2 5 3 2.</_>
        <_>
          10 5 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 2 4 -1.</_>
        <_>
          9 13 2 2 2.</_></rects>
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
          10 10 3 1 -1.</_>
        <_>
          11 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 10 3 -1.</_>
        <_>
          6 8 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 18 3 -1.</_>
        <_>
          0 8 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 4 -1.</_>
        <_>
          3 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 8 1 -1.</_>
        <_>
          2 10 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 1 4 -1.</_>
        <_>
          10 17 1 2 2.</_></rects>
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
          7 9 4 3 -1.</_>
        <_>
          7 10 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 1 -1.</_>
        <_>
          14 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 1 3 -1.</_>
        <_>
          10 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 2 4 -1.</_>
        <_>
          14 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 19 3 -1.</_>
        <_>
          0 9 19 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 9 3 -1.</_>
        <_>
          14 10 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 18 -1.</_>
        <_>
          1 0 1 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 16 -1.</_>
        <_>
          5 0 6 8 2.</_>
        <_>
          11 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 7 -1.</_>
        <_>
          11 0 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 3 1 -1.</_>
        <_>
          9 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 8 4 -1.</_>
        <_>
          10 4 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 3 1 -1.</_>
        <_>
          13 10 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 8 3 4 -1.</_>
        <_>
          7 10 3 2 2.</_></rects>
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
          10 13 1 6 -1.</_>
        <_>
          10 15 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 1 3 -1.</_>
        <_>
          9 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 3 4 -1.</_>
        <_>
          5 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 3 1 -1.</_>
        <_>
          8 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 13 4 -1.</_>
        <_>
          3 17 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 2 15 -1.</_>
        <_>
          14 7 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 6 8 -1.</_>
        <_>
          5 8 3 4 2.</_>
        <_>
          8 12 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 18 7 -1.</_>
        <_>
          8 11 6 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 3 1 -1.</_>
        <_>
          13 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 4 2 -1.</_>
        <_>
          8 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 3 2 -1.</_>
        <_>
          6 8 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 6 6 -1.</_>
        <_>
          14 8 3 3 2.</_>
        <_>
          17 11 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 17 6 -1.</_>
        <_>
          1 12 17 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 15 15 -1.</_>
        <_>
          5 10 5 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 6 3 -1.</_>
        <_>
          15 8 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 11 3 -1.</_>
        <_>
          5 11 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 9 9 -1.</_>
        <_>
          14 8 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 2 -1.</_>
        <_>
          14 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 1 3 -1.</_>
        <_>
          9 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 2 -1.</_>
        <_>
          2 8 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 7 -1.</_>
        <_>
          7 1 2 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 2 6 6 -1.</_>
        <_>
          9 4 2 2 9.</_></rects>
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
          5 10 4 2 -1.</_>
        <_>
          7 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 3 3 -1.</_>
        <_>
          9 9 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 4 1 -1.</_>
        <_>
          12 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 2 -1.</_>
        <_>
          9 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 4 4 -1.</_>
        <_>
          2 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 8 5 -1.</_>
        <_>
          7 7 4 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 10 1 3 -1.</_>
        <_>
          6 11 1 1 3.</_></rects>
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
          1 15 18 2 -1.</_>
        <_>
          1 16 18 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 8 2 -1.</_>
        <_>
          2 9 8 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 13 12 3 -1.</_>
        <_>
          7 13 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 2 -1.</_>
        <_>
          6 10 1 1 2.</_>
        <_>
          7 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 3 6 -1.</_>
        <_>
          10 14 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 3 1 -1.</_>
        <_>
          13 9 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 4 -1.</_>
        <_>
          7 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 6 14 -1.</_>
        <_>
          8 1 3 7 2.</_>
        <_>
          11 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 2 3 -1.</_>
        <_>
          11 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 2 12 -1.</_>
        <_>
          19 3 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 2 2 13 -1.</_>
        <_>
          19 2 1 13 2.</_></rects>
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
          8 11 4 3 -1.</_>
        <_>
          8 12 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 5 9 -1.</_>
        <_>
          11 9 5 3 3.</_></rects>
      <tilted>1</tilted></_>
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
          12 7 1 3 -1.</_>
        <_>
          12 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 7 4 -1.</_>
        <_>
          11 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 2 2 -1.</_>
        <_>
          16 8 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          8 11 1 3 -1.</_>
        <_>
          8 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 4 6 -1.</_>
        <_>
          12 11 2 3 2.</_>
        <_>
          14 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 15 9 -1.</_>
        <_>
          5 9 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 16 9 -1.</_>
        <_>
          2 8 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 2 -1.</_>
        <_>
          8 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 5 3 -1.</_>
        <_>
          8 9 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 3 4 -1.</_>
        <_>
          6 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 1 3 -1.</_>
        <_>
          12 11 1 1 3.</_></rects>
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
          10 6 10 14 -1.</_>
        <_>
          15 6 5 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 6 3 -1.</_>
        <_>
          9 4 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 17 -1.</_>
        <_>
          8 0 3 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 5 2 -1.</_>
        <_>
          8 18 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 3 1 -1.</_>
        <_>
          9 10 1 1 3.</_></rects>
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
          13 9 3 2 -1.</_>
        <_>
          13 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 3 3 -1.</_>
        <_>
          8 7 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 4 2 -1.</_>
        <_>
          12 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 15 9 -1.</_>
        <_>
          7 4 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 1 4 -1.</_>
        <_>
          8 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 3 1 -1.</_>
        <_>
          7 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 2 2 -1.</_>
        <_>
          8 15 1 2 2.</_></rects>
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
          7 9 1 3 -1.</_>
        <_>
          7 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 4 4 -1.</_>
        <_>
          11 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 11 12 -1.</_>
        <_>
          4 4 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 1 4 -1.</_>
        <_>
          10 12 1 2 2.</_></rects>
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
          7 9 3 1 -1.</_>
        <_>
          8 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 11 10 -1.</_>
        <_>
          4 13 11 5 2.</_></rects>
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
          1 12 8 2 -1.</_>
        <_>
          3 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 1 4 -1.</_>
        <_>
          5 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 3 -1.</_>
        <_>
          8 12 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 1 -1.</_>
        <_>
          8 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 8 -1.</_>
        <_>
          6 9 2 4 2.</_>
        <_>
          8 13 2 4 2.</_></rects>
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
          10 8 1 3 -1.</_>
        <_>
          10 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 3 1 -1.</_>
        <_>
          7 9 1 1 3.</_></rects>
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
          5 3 6 2 -1.</_>
        <_>
          7 3 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 6 14 -1.</_>
        <_>
          5 1 3 7 2.</_>
        <_>
          8 8 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 4 -1.</_>
        <_>
          10 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 12 -1.</_>
        <_>
          16 5 2 6 2.</_>
        <_>
          18 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 3 1 -1.</_>
        <_>
          11 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 1 12 -1.</_>
        <_>
          7 3 1 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 5 4 4 -1.</_>
        <_>
          3 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 15 -1.</_>
        <_>
          4 6 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 1 3 -1.</_>
        <_>
          11 10 1 1 3.</_></rects>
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
          7 5 6 3 -1.</_>
        <_>
          9 6 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 12 12 -1.</_>
        <_>
          8 5 4 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 1 4 -1.</_>
        <_>
          10 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 15 4 -1.</_>
        <_>
          0 8 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 6 -1.</_>
        <_>
          7 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 8 -1.</_>
        <_>
          16 5 2 4 2.</_>
        <_>
          18 9 2 4 2.</_></rects>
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
          0 2 20 12 -1.</_>
        <_>
          0 5 20 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 1 4 -1.</_>
        <_>
          9 10 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 2 12 15 -1.</_>
        <_>
          11 7 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 2 -1.</_>
        <_>
          8 0 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 1 3 -1.</_>
        <_>
          11 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 2 1 -1.</_>
        <_>
          12 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 10 3 3 -1.</_>
        <_>
          10 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 9 6 -1.</_>
        <_>
          9 8 3 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 2 6 -1.</_>
        <_>
          5 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 6 -1.</_>
        <_>
          6 0 2 3 2.</_>
        <_>
          8 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 12 9 -1.</_>
        <_>
          9 9 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 4 1 -1.</_>
        <_>
          10 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 3 -1.</_>
        <_>
          6 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 10 -1.</_>
        <_>
          7 6 3 5 2.</_>
        <_>
          10 11 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 1 4 -1.</_>
        <_>
          6 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 18 2 2 -1.</_>
        <_>
          8 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 1 3 -1.</_>
        <_>
          6 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 3 13 -1.</_>
        <_>
          1 4 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 2 8 -1.</_>
        <_>
          8 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 4 1 -1.</_>
        <_>
          3 16 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 9 -1.</_>
        <_>
          7 3 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 3 1 -1.</_>
        <_>
          10 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 3 1 -1.</_>
        <_>
          11 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 4 1 -1.</_>
        <_>
          5 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 3 1 -1.</_>
        <_>
          9 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 12 9 -1.</_>
        <_>
          7 10 4 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 2 2 -1.</_>
        <_>
          9 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 3 1 -1.</_>
        <_>
          8 8 1 1 3.</_></rects>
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
          8 8 3 12 -1.</_>
        <_>
          8 11 3 6 2.</_></rects>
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
          6 2 8 10 -1.</_>
        <_>
          8 2 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 10 1 10 -1.</_>
        <_>
          19 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 1 3 -1.</_>
        <_>
          12 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 1 4 -1.</_>
        <_>
          12 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 15 2 -1.</_>
        <_>
          8 17 5 2 3.</_></rects>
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
          9 2 6 6 -1.</_>
        <_>
          9 2 3 3 2.</_>
        <_>
          12 5 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 8 8 -1.</_>
        <_>
          7 1 4 4 2.</_>
        <_>
          11 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 6 2 -1.</_>
        <_>
          2 6 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 12 -1.</_>
        <_>
          0 2 2 6 2.</_>
        <_>
          2 8 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 3 3 -1.</_>
        <_>
          11 12 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 8 4 -1.</_>
        <_>
          3 9 4 2 2.</_>
        <_>
          7 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 3 1 -1.</_>
        <_>
          12 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 3 1 -1.</_>
        <_>
          7 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 1 8 -1.</_>
        <_>
          6 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 2 3 -1.</_>
        <_>
          12 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 6 1 -1.</_>
        <_>
          15 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 12 2 -1.</_>
        <_>
          11 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 4 2 -1.</_>
        <_>
          16 9 2 2 2.</_></rects>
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
          9 14 2 3 -1.</_>
        <_>
          9 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 12 3 -1.</_>
        <_>
          3 12 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 12 7 -1.</_>
        <_>
          9 9 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 3 1 -1.</_>
        <_>
          14 10 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 10 3 1 -1.</_>
        <_>
          10 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 3 4 -1.</_>
        <_>
          12 12 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 2 2 -1.</_>
        <_>
          11 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 10 6 -1.</_>
        <_>
          7 8 5 3 2.</_>
        <_>
          12 11 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 2 2 -1.</_>
        <_>
          7 10 2 1 2.</_></rects>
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
          13 6 1 2 -1.</_>
        <_>
          13 6 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 1 -1.</_>
        <_>
          10 6 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 3 2 -1.</_>
        <_>
          6 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 2 2 -1.</_>
        <_>
          7 8 1 1 2.</_>
        <_>
          8 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 6 1 -1.</_>
        <_>
          4 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 2 8 -1.</_>
        <_>
          15 2 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 5 2 4 -1.</_>
        <_>
          14 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 2 10 -1.</_>
        <_>
          15 5 1 10 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 2 12 -1.</_>
        <_>
          1 3 1 12 2.</_></rects>
      <tilted>0</tilted></_>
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
          10 4 6 3 -1.</_>
        <_>
          12 4 2 3 3.</_></rects>
      <tilted>0</tilted></_>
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
          4 6 14 4 -1.</_>
        <_>
          4 7 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 2 2 -1.</_>
        <_>
          6 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 2 6 -1.</_>
        <_>
          5 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 3 -1.</_>
        <_>
          7 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 6 11 -1.</_>
        <_>
          14 4 2 11 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 2 4 -1.</_>
        <_>
          7 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 4 3 -1.</_>
        <_>
          8 6 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 5 8 -1.</_>
        <_>
          10 7 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 1 3 -1.</_>
        <_>
          13 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 6 -1.</_>
        <_>
          6 16 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 12 3 -1.</_>
        <_>
          3 10 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 6 1 -1.</_>
        <_>
          9 4 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 4 6 -1.</_>
        <_>
          10 0 2 3 2.</_>
        <_>
          12 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 12 12 -1.</_>
        <_>
          6 12 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 1 3 -1.</_>
        <_>
          11 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 18 -1.</_>
        <_>
          8 0 4 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 4 1 -1.</_>
        <_>
          12 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 7 -1.</_>
        <_>
          10 2 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 15 15 -1.</_>
        <_>
          10 10 5 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 2 -1.</_>
        <_>
          9 9 1 1 2.</_>
        <_>
          10 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 1 2 -1.</_>
        <_>
          7 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 15 12 -1.</_>
        <_>
          3 8 15 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 2 2 -1.</_>
        <_>
          9 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 3 4 -1.</_>
        <_>
          9 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 2 4 -1.</_>
        <_>
          14 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 6 8 -1.</_>
        <_>
          11 6 3 4 2.</_>
        <_>
          14 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 2 3 -1.</_>
        <_>
          8 8 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 6 4 -1.</_>
        <_>
          3 12 6 2 2.</_></rects>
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
          11 11 3 1 -1.</_>
        <_>
          12 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 2 12 -1.</_>
        <_>
          4 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 8 8 -1.</_>
        <_>
          6 12 4 4 2.</_>
        <_>
          10 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 4 8 -1.</_>
        <_>
          11 10 2 4 2.</_>
        <_>
          13 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 2 2 -1.</_>
        <_>
          12 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 6 6 -1.</_>
        <_>
          7 4 3 3 2.</_>
        <_>
          10 7 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 2 2 -1.</_>
        <_>
          9 10 1 1 2.</_>
        <_>
          10 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 1 3 -1.</_>
        <_>
          8 7 1 1 3.</_></rects>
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
          6 9 3 2 -1.</_>
        <_>
          6 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 6 8 -1.</_>
        <_>
          7 2 6 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 10 1 3 -1.</_>
        <_>
          9 11 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 6 -1.</_>
        <_>
          3 1 3 3 2.</_>
        <_>
          6 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 6 2 -1.</_>
        <_>
          3 6 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 12 9 -1.</_>
        <_>
          7 14 4 3 9.</_></rects>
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
          16 3 4 16 -1.</_>
        <_>
          17 3 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 1 3 -1.</_>
        <_>
          8 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 16 3 -1.</_>
        <_>
          3 13 16 1 3.</_></rects>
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
          3 2 16 1 -1.</_>
        <_>
          7 6 8 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 4 15 1 -1.</_>
        <_>
          10 9 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 2 -1.</_>
        <_>
          8 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 6 -1.</_>
        <_>
          7 7 3 3 2.</_>
        <_>
          10 10 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 1 10 -1.</_>
        <_>
          12 5 1 5 2.</_></rects>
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
          16 3 4 8 -1.</_>
        <_>
          14 5 4 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 14 11 4 -1.</_>
        <_>
          5 16 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 2 2 -1.</_>
        <_>
          8 9 1 1 2.</_>
        <_>
          9 10 1 1 2.</_></rects>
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
          2 5 16 3 -1.</_>
        <_>
          6 5 8 3 2.</_></rects>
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
          9 10 4 10 -1.</_>
        <_>
          9 10 2 5 2.</_>
        <_>
          11 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 4 2 -1.</_>
        <_>
          15 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          13 10 2 1 -1.</_>
        <_>
          13 10 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 6 -1.</_>
        <_>
          0 6 2 3 2.</_>
        <_>
          2 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 9 9 -1.</_>
        <_>
          3 9 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 2 4 -1.</_>
        <_>
          8 8 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 8 2 4 -1.</_>
        <_>
          13 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 2 2 -1.</_>
        <_>
          11 10 1 1 2.</_>
        <_>
          12 11 1 1 2.</_></rects>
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
          0 2 6 16 -1.</_>
        <_>
          3 2 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 4 -1.</_>
        <_>
          11 0 2 2 2.</_>
        <_>
          13 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 4 -1.</_>
        <_>
          5 0 4 2 2.</_>
        <_>
          9 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 3 1 -1.</_>
        <_>
          13 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          6 0 6 4 -1.</_>
        <_>
          6 0 3 2 2.</_>
        <_>
          9 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 1 -1.</_>
        <_>
          11 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 2 -1.</_>
        <_>
          11 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 3 5 -1.</_>
        <_>
          11 6 1 5 3.</_></rects>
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
          6 9 2 3 -1.</_>
        <_>
          6 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 1 2 -1.</_>
        <_>
          8 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 6 2 -1.</_>
        <_>
          7 18 3 1 2.</_>
        <_>
          10 19 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 1 9 -1.</_>
        <_>
          12 10 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 3 2 -1.</_>
        <_>
          11 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 2 2 -1.</_>
        <_>
          10 6 1 1 2.</_>
        <_>
          11 7 1 1 2.</_></rects>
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
          12 8 4 6 -1.</_>
        <_>
          12 8 2 3 2.</_>
        <_>
          14 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 5 6 -1.</_>
        <_>
          14 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 11 3 -1.</_>
        <_>
          8 2 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 2 4 -1.</_>
        <_>
          10 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 13 3 -1.</_>
        <_>
          1 11 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 3 1 -1.</_>
        <_>
          16 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 12 9 -1.</_>
        <_>
          7 9 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 6 3 -1.</_>
        <_>
          13 4 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 15 2 -1.</_>
        <_>
          4 2 15 1 2.</_></rects>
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
          12 14 1 2 -1.</_>
        <_>
          12 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 15 9 -1.</_>
        <_>
          7 5 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 1 3 -1.</_>
        <_>
          7 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 12 8 -1.</_>
        <_>
          8 10 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 3 1 -1.</_>
        <_>
          8 10 1 1 3.</_></rects>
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
          7 9 3 3 -1.</_>
        <_>
          8 10 1 1 9.</_></rects>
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
          5 11 6 1 -1.</_>
        <_>
          8 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 1 3 -1.</_>
        <_>
          11 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 1 6 -1.</_>
        <_>
          10 14 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 3 1 -1.</_>
        <_>
          6 8 1 1 3.</_></rects>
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
          8 11 3 1 -1.</_>
        <_>
          9 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 19 -1.</_>
        <_>
          18 1 2 19 2.</_></rects>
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
          1 8 18 12 -1.</_>
        <_>
          7 12 6 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 1 3 -1.</_>
        <_>
          9 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 4 8 -1.</_>
        <_>
          13 9 4 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 17 -1.</_>
        <_>
          18 0 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 6 4 -1.</_>
        <_>
          3 7 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 20 -1.</_>
        <_>
          2 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 12 9 -1.</_>
        <_>
          12 11 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 1 -1.</_>
        <_>
          5 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 7 3 -1.</_>
        <_>
          7 4 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 2 1 -1.</_>
        <_>
          11 7 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 8 -1.</_>
        <_>
          10 8 2 4 2.</_>
        <_>
          12 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 10 -1.</_>
        <_>
          0 2 4 5 2.</_>
        <_>
          4 7 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 15 18 -1.</_>
        <_>
          5 8 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 6 -1.</_>
        <_>
          14 14 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 2 2 -1.</_>
        <_>
          10 8 1 1 2.</_>
        <_>
          11 9 1 1 2.</_></rects>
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
          3 3 12 12 -1.</_>
        <_>
          3 7 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 2 -1.</_>
        <_>
          15 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 6 6 -1.</_>
        <_>
          10 5 3 3 2.</_>
        <_>
          13 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 6 2 -1.</_>
        <_>
          14 9 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 1 4 -1.</_>
        <_>
          10 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 3 6 -1.</_>
        <_>
          0 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 20 -1.</_>
        <_>
          2 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 2 1 -1.</_>
        <_>
          4 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 4 1 -1.</_>
        <_>
          1 14 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 6 1 3 -1.</_>
        <_>
          11 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 9 11 -1.</_>
        <_>
          7 4 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 8 8 -1.</_>
        <_>
          6 3 4 4 2.</_>
        <_>
          10 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 6 3 -1.</_>
        <_>
          8 4 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 1 2 -1.</_>
        <_>
          16 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 12 -1.</_>
        <_>
          12 5 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 12 3 -1.</_>
        <_>
          7 8 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 1 4 -1.</_>
        <_>
          10 16 1 2 2.</_></rects>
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
          0 0 4 15 -1.</_>
        <_>
          1 0 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 2 4 -1.</_>
        <_>
          12 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 1 8 -1.</_>
        <_>
          9 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 2 8 -1.</_>
        <_>
          8 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 1 3 -1.</_>
        <_>
          13 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 12 3 -1.</_>
        <_>
          9 7 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 11 8 -1.</_>
        <_>
          8 8 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 11 2 -1.</_>
        <_>
          9 9 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 3 1 -1.</_>
        <_>
          16 8 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 6 8 4 -1.</_>
        <_>
          12 6 4 2 2.</_>
        <_>
          16 8 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 3 1 -1.</_>
        <_>
          10 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 6 -1.</_>
        <_>
          8 5 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 9 8 2 -1.</_>
        <_>
          14 11 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 11 3 1 -1.</_>
        <_>
          14 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 3 6 -1.</_>
        <_>
          12 13 1 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 2 3 -1.</_>
        <_>
          10 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 12 12 -1.</_>
        <_>
          5 11 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 1 2 -1.</_>
        <_>
          5 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 2 -1.</_>
        <_>
          10 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 6 1 -1.</_>
        <_>
          10 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 1 3 -1.</_>
        <_>
          7 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 5 -1.</_>
        <_>
          10 9 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 6 -1.</_>
        <_>
          6 13 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 11 3 -1.</_>
        <_>
          3 5 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 13 2 -1.</_>
        <_>
          3 16 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 15 3 -1.</_>
        <_>
          3 3 15 1 3.</_></rects>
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
          12 4 8 8 -1.</_>
        <_>
          12 4 4 4 2.</_>
        <_>
          16 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 1 6 -1.</_>
        <_>
          14 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 1 3 -1.</_>
        <_>
          13 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 2 -1.</_>
        <_>
          12 11 1 1 2.</_>
        <_>
          13 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 6 1 -1.</_>
        <_>
          14 15 2 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          3 1 2 18 -1.</_>
        <_>
          3 7 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 2 4 -1.</_>
        <_>
          0 6 1 2 2.</_>
        <_>
          1 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 2 -1.</_>
        <_>
          4 1 15 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          14 11 6 1 -1.</_>
        <_>
          16 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 3 -1.</_>
        <_>
          13 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 1 2 -1.</_>
        <_>
          12 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 2 -1.</_>
        <_>
          14 12 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 3 4 -1.</_>
        <_>
          5 5 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 3 3 -1.</_>
        <_>
          9 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 14 9 -1.</_>
        <_>
          3 6 14 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 5 12 -1.</_>
        <_>
          10 4 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 2 2 -1.</_>
        <_>
          6 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 1 4 -1.</_>
        <_>
          5 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 2 6 -1.</_>
        <_>
          8 15 2 2 3.</_></rects>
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
          3 8 15 12 -1.</_>
        <_>
          8 12 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 6 -1.</_>
        <_>
          0 6 4 3 2.</_>
        <_>
          4 9 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 4 2 -1.</_>
        <_>
          10 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 3 -1.</_>
        <_>
          8 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 2 4 -1.</_>
        <_>
          9 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 1 4 -1.</_>
        <_>
          8 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 14 3 -1.</_>
        <_>
          3 6 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 2 2 -1.</_>
        <_>
          11 9 1 1 2.</_>
        <_>
          12 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 10 2 -1.</_>
        <_>
          5 14 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 8 6 -1.</_>
        <_>
          8 4 4 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 9 1 9 -1.</_>
        <_>
          13 12 1 3 3.</_></rects>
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
          8 7 1 3 -1.</_>
        <_>
          8 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 8 5 -1.</_>
        <_>
          8 8 4 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 2 -1.</_>
        <_>
          10 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 3 1 -1.</_>
        <_>
          11 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 2 3 -1.</_>
        <_>
          9 7 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 3 1 -1.</_>
        <_>
          6 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 4 8 -1.</_>
        <_>
          15 10 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 5 2 -1.</_>
        <_>
          4 13 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 10 3 1 -1.</_>
        <_>
          12 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 9 -1.</_>
        <_>
          17 4 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 11 2 4 -1.</_>
        <_>
          19 11 1 4 2.</_></rects>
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
          13 6 1 4 -1.</_>
        <_>
          13 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 3 6 -1.</_>
        <_>
          13 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 5 8 -1.</_>
        <_>
          13 5 5 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 1 9 15 -1.</_>
        <_>
          13 6 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 2 2 -1.</_>
        <_>
          11 7 1 1 2.</_>
        <_>
          12 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 6 2 -1.</_>
        <_>
          7 4 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 3 -1.</_>
        <_>
          6 9 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 12 12 -1.</_>
        <_>
          4 7 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 1 2 -1.</_>
        <_>
          7 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 6 -1.</_>
        <_>
          7 14 3 3 2.</_>
        <_>
          10 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 3 1 -1.</_>
        <_>
          3 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 2 5 -1.</_>
        <_>
          17 13 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 10 1 2 -1.</_>
        <_>
          9 11 1 1 2.</_></rects>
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
          3 4 12 7 -1.</_>
        <_>
          7 4 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 2 2 -1.</_>
        <_>
          12 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 3 3 -1.</_>
        <_>
          6 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 7 3 -1.</_>
        <_>
          6 16 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 1 6 -1.</_>
        <_>
          8 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 19 8 -1.</_>
        <_>
          1 14 19 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 15 3 -1.</_>
        <_>
          4 15 15 1 3.</_></rects>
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
          1 6 12 12 -1.</_>
        <_>
          5 10 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 3 1 -1.</_>
        <_>
          14 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 1 3 -1.</_>
        <_>
          7 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 3 2 -1.</_>
        <_>
          12 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 1 8 -1.</_>
        <_>
          17 4 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 6 9 1 -1.</_>
        <_>
          14 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 6 -1.</_>
        <_>
          8 7 2 3 2.</_>
        <_>
          10 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 11 9 -1.</_>
        <_>
          5 8 11 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 2 2 -1.</_>
        <_>
          12 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 3 2 -1.</_>
        <_>
          6 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 6 8 -1.</_>
        <_>
          9 3 3 4 2.</_>
        <_>
          12 7 3 4 2.</_></rects>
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
          13 11 1 2 -1.</_>
        <_>
          13 11 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 11 3 3 -1.</_>
        <_>
          9 12 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 1 3 -1.</_>
        <_>
          10 14 1 1 3.</_></rects>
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
          11 16 1 3 -1.</_>
        <_>
          11 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 3 1 -1.</_>
        <_>
          12 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 3 -1.</_>
        <_>
          2 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 1 2 -1.</_>
        <_>
          11 8 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 11 8 1 -1.</_>
        <_>
          11 13 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 10 2 2 -1.</_>
        <_>
          8 10 1 1 2.</_>
        <_>
          9 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 3 17 -1.</_>
        <_>
          1 0 1 17 3.</_></rects>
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
          2 12 4 2 -1.</_>
        <_>
          3 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 17 3 2 -1.</_>
        <_>
          17 17 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 7 6 -1.</_>
        <_>
          7 3 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 6 4 -1.</_>
        <_>
          2 3 3 2 2.</_>
        <_>
          5 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 4 -1.</_>
        <_>
          10 0 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 3 3 -1.</_>
        <_>
          10 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 3 11 -1.</_>
        <_>
          17 6 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 8 2 -1.</_>
        <_>
          5 15 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 9 9 -1.</_>
        <_>
          6 13 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 4 16 -1.</_>
        <_>
          11 1 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 1 -1.</_>
        <_>
          9 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 12 12 -1.</_>
        <_>
          9 7 4 4 9.</_></rects>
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
          8 11 1 2 -1.</_>
        <_>
          8 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          9 7 6 1 -1.</_>
        <_>
          11 7 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 3 3 -1.</_>
        <_>
          7 10 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 15 18 -1.</_>
        <_>
          4 11 15 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 1 4 -1.</_>
        <_>
          15 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 2 4 -1.</_>
        <_>
          11 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 3 1 -1.</_>
        <_>
          15 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          8 12 4 2 -1.</_>
        <_>
          10 12 2 2 2.</_></rects>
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
          5 11 3 1 -1.</_>
        <_>
          6 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 1 -1.</_>
        <_>
          7 11 1 1 2.</_></rects>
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
          4 7 12 7 -1.</_>
        <_>
          7 7 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 2 3 -1.</_>
        <_>
          11 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 1 3 -1.</_>
        <_>
          12 9 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 2 2 -1.</_>
        <_>
          8 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 6 -1.</_>
        <_>
          8 5 1 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 6 3 -1.</_>
        <_>
          15 14 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 3 1 -1.</_>
        <_>
          10 7 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 18 4 2 -1.</_>
        <_>
          8 18 2 1 2.</_>
        <_>
          10 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 4 -1.</_>
        <_>
          9 2 2 2 2.</_>
        <_>
          11 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 15 2 3 -1.</_>
        <_>
          17 16 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 12 -1.</_>
        <_>
          4 11 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 3 1 -1.</_>
        <_>
          10 11 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          10 2 3 12 -1.</_>
        <_>
          10 5 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 6 3 -1.</_>
        <_>
          9 5 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 4 6 -1.</_>
        <_>
          6 4 2 3 2.</_>
        <_>
          8 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 3 14 -1.</_>
        <_>
          18 4 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 4 11 -1.</_>
        <_>
          17 7 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 3 8 -1.</_>
        <_>
          17 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 3 1 -1.</_>
        <_>
          4 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 11 4 -1.</_>
        <_>
          9 14 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 14 2 -1.</_>
        <_>
          5 4 7 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 7 1 8 -1.</_>
        <_>
          11 9 1 4 2.</_></rects>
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
          2 6 14 12 -1.</_>
        <_>
          2 6 7 6 2.</_>
        <_>
          9 12 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 6 -1.</_>
        <_>
          7 8 2 3 2.</_>
        <_>
          9 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 6 6 -1.</_>
        <_>
          6 4 6 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 15 14 4 -1.</_>
        <_>
          3 17 14 2 2.</_></rects>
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
          3 2 12 2 -1.</_>
        <_>
          7 6 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 12 2 8 -1.</_>
        <_>
          0 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 14 -1.</_>
        <_>
          2 2 1 7 2.</_>
        <_>
          3 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 5 2 -1.</_>
        <_>
          7 18 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 12 15 -1.</_>
        <_>
          7 1 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 2 2 -1.</_>
        <_>
          10 11 1 1 2.</_>
        <_>
          11 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 2 1 -1.</_>
        <_>
          12 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 1 4 -1.</_>
        <_>
          7 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 4 6 -1.</_>
        <_>
          1 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 9 18 -1.</_>
        <_>
          14 7 3 6 9.</_></rects>
      <tilted>0</tilted></_>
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
          6 12 1 3 -1.</_>
        <_>
          6 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 2 3 -1.</_>
        <_>
          8 18 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 1 2 -1.</_>
        <_>
          15 9 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 6 3 1 -1.</_>
        <_>
          11 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 4 15 -1.</_>
        <_>
          10 0 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 7 -1.</_>
        <_>
          9 0 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 2 -1.</_>
        <_>
          16 0 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 7 3 2 -1.</_>
        <_>
          8 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 3 3 -1.</_>
        <_>
          7 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 1 3 -1.</_>
        <_>
          8 3 1 1 3.</_></rects>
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
          6 9 12 5 -1.</_>
        <_>
          9 9 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 8 5 -1.</_>
        <_>
          2 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 1 6 -1.</_>
        <_>
          16 8 1 2 3.</_></rects>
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
          7 11 2 6 -1.</_>
        <_>
          5 13 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 9 2 2 -1.</_>
        <_>
          15 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 9 14 -1.</_>
        <_>
          10 7 9 7 2.</_></rects>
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
          13 5 4 1 -1.</_>
        <_>
          14 6 2 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          10 0 10 6 -1.</_>
        <_>
          10 0 5 3 2.</_>
        <_>
          15 3 5 3 2.</_></rects>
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
          10 0 4 19 -1.</_>
        <_>
          12 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 10 1 -1.</_>
        <_>
          2 0 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 7 4 -1.</_>
        <_>
          0 7 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 3 -1.</_>
        <_>
          10 4 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 11 2 -1.</_>
        <_>
          5 5 11 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 10 2 2 -1.</_>
        <_>
          4 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 3 2 -1.</_>
        <_>
          10 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 1 -1.</_>
        <_>
          18 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 13 1 2 -1.</_>
        <_>
          8 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 3 3 -1.</_>
        <_>
          11 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 1 2 -1.</_>
        <_>
          11 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 2 6 -1.</_>
        <_>
          7 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 8 -1.</_>
        <_>
          7 6 2 4 2.</_>
        <_>
          9 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          9 10 2 1 -1.</_>
        <_>
          10 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 3 3 -1.</_>
        <_>
          8 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 4 -1.</_>
        <_>
          4 1 12 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 10 2 2 -1.</_>
        <_>
          10 10 1 1 2.</_>
        <_>
          11 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 4 4 -1.</_>
        <_>
          12 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 2 9 -1.</_>
        <_>
          1 4 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 2 15 -1.</_>
        <_>
          11 7 2 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 6 12 9 -1.</_>
        <_>
          12 9 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 3 -1.</_>
        <_>
          2 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 2 4 -1.</_>
        <_>
          11 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 2 6 -1.</_>
        <_>
          10 12 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 1 4 -1.</_>
        <_>
          10 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 2 2 -1.</_>
        <_>
          12 10 1 1 2.</_>
        <_>
          13 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 12 5 -1.</_>
        <_>
          8 3 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 2 2 -1.</_>
        <_>
          11 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 2 3 -1.</_>
        <_>
          10 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 18 9 -1.</_>
        <_>
          6 12 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 1 -1.</_>
        <_>
          13 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 1 -1.</_>
        <_>
          12 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 11 -1.</_>
        <_>
          15 4 2 11 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 16 14 -1.</_>
        <_>
          0 5 8 7 2.</_>
        <_>
          8 12 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 3 1 -1.</_>
        <_>
          12 11 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 8 -1.</_>
        <_>
          16 3 2 4 2.</_>
        <_>
          18 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 4 2 6 -1.</_>
        <_>
          0 4 1 3 2.</_>
        <_>
          1 7 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 9 9 -1.</_>
        <_>
          9 13 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 2 -1.</_>
        <_>
          7 11 1 1 2.</_>
        <_>
          8 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 4 -1.</_>
        <_>
          8 12 1 2 2.</_></rects>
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
          9 12 2 3 -1.</_>
        <_>
          9 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 6 1 -1.</_>
        <_>
          4 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 3 2 -1.</_>
        <_>
          4 10 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 9 9 -1.</_>
        <_>
          4 10 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 6 5 -1.</_>
        <_>
          7 5 2 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 4 -1.</_>
        <_>
          17 1 1 2 2.</_>
        <_>
          18 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 6 6 -1.</_>
        <_>
          8 6 3 3 2.</_>
        <_>
          11 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 6 1 -1.</_>
        <_>
          14 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 3 2 -1.</_>
        <_>
          12 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 2 2 -1.</_>
        <_>
          11 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 3 1 -1.</_>
        <_>
          11 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 6 6 -1.</_>
        <_>
          11 3 3 3 2.</_>
        <_>
          14 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 3 1 -1.</_>
        <_>
          13 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 13 4 1 -1.</_>
        <_>
          16 14 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 14 4 6 -1.</_>
        <_>
          16 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 2 2 -1.</_>
        <_>
          10 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 3 -1.</_>
        <_>
          16 1 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 4 3 -1.</_>
        <_>
          10 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 1 2 -1.</_>
        <_>
          4 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 2 9 -1.</_>
        <_>
          9 3 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 15 4 4 -1.</_>
        <_>
          16 15 2 2 2.</_>
        <_>
          18 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 18 15 2 -1.</_>
        <_>
          3 19 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 16 8 -1.</_>
        <_>
          2 14 16 4 2.</_></rects>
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
          10 7 1 3 -1.</_>
        <_>
          9 8 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 4 9 9 -1.</_>
        <_>
          8 7 3 3 9.</_></rects>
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
          15 0 5 3 -1.</_>
        <_>
          14 1 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          19 1 1 8 -1.</_>
        <_>
          17 3 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 9 1 2 -1.</_>
        <_>
          16 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 11 -1.</_>
        <_>
          14 3 3 11 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 1 8 10 -1.</_>
        <_>
          12 3 4 10 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 15 4 2 -1.</_>
        <_>
          6 15 2 2 2.</_></rects>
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
          6 10 3 3 -1.</_>
        <_>
          7 11 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 4 1 -1.</_>
        <_>
          8 8 2 1 2.</_></rects>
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
          15 3 3 8 -1.</_>
        <_>
          16 4 1 8 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 1 -1.</_>
        <_>
          10 3 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 9 12 -1.</_>
        <_>
          13 12 3 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 4 -1.</_>
        <_>
          7 0 2 2 2.</_>
        <_>
          9 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 3 1 -1.</_>
        <_>
          6 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 2 1 -1.</_>
        <_>
          8 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 12 8 -1.</_>
        <_>
          9 7 4 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 8 6 -1.</_>
        <_>
          13 2 4 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 1 2 2 -1.</_>
        <_>
          3 1 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 9 3 4 -1.</_>
        <_>
          9 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 1 3 -1.</_>
        <_>
          6 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 2 -1.</_>
        <_>
          9 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 3 2 2 -1.</_>
        <_>
          2 3 1 1 2.</_>
        <_>
          3 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 3 1 -1.</_>
        <_>
          11 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 4 2 -1.</_>
        <_>
          8 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 4 2 -1.</_>
        <_>
          13 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 3 4 -1.</_>
        <_>
          7 10 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 7 3 1 -1.</_>
        <_>
          10 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 6 2 -1.</_>
        <_>
          13 7 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 3 3 -1.</_>
        <_>
          6 8 3 1 3.</_></rects>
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
          7 13 2 4 -1.</_>
        <_>
          7 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 4 2 -1.</_>
        <_>
          13 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 1 -1.</_>
        <_>
          10 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 14 4 -1.</_>
        <_>
          2 17 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 13 -1.</_>
        <_>
          2 5 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 15 12 -1.</_>
        <_>
          10 12 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 12 6 -1.</_>
        <_>
          5 14 6 3 2.</_>
        <_>
          11 17 6 3 2.</_></rects>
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
          6 8 2 2 -1.</_>
        <_>
          7 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 3 4 -1.</_>
        <_>
          4 11 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 10 20 -1.</_>
        <_>
          5 0 5 10 2.</_>
        <_>
          10 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 3 -1.</_>
        <_>
          6 4 2 1 9.</_></rects>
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
          0 10 12 4 -1.</_>
        <_>
          3 10 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 4 4 -1.</_>
        <_>
          7 12 2 2 2.</_>
        <_>
          9 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 3 1 -1.</_>
        <_>
          9 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 1 -1.</_>
        <_>
          8 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 3 1 -1.</_>
        <_>
          12 13 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 12 2 2 -1.</_>
        <_>
          10 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 1 6 -1.</_>
        <_>
          10 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 8 -1.</_>
        <_>
          0 9 12 4 2.</_></rects>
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
          7 5 8 4 -1.</_>
        <_>
          7 5 4 2 2.</_>
        <_>
          11 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 3 -1.</_>
        <_>
          8 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 15 8 -1.</_>
        <_>
          4 7 15 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 6 4 -1.</_>
        <_>
          7 2 3 2 2.</_>
        <_>
          10 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 3 2 -1.</_>
        <_>
          12 4 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 3 2 -1.</_>
        <_>
          8 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 8 1 -1.</_>
        <_>
          8 10 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 1 6 -1.</_>
        <_>
          13 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 2 1 -1.</_>
        <_>
          12 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 6 3 -1.</_>
        <_>
          9 8 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 9 9 -1.</_>
        <_>
          11 5 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 2 8 -1.</_>
        <_>
          17 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 5 9 -1.</_>
        <_>
          12 6 5 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 9 2 2 -1.</_>
        <_>
          11 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 1 6 -1.</_>
        <_>
          12 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 2 3 -1.</_>
        <_>
          10 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 2 4 -1.</_>
        <_>
          0 7 1 2 2.</_>
        <_>
          1 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 12 8 -1.</_>
        <_>
          6 5 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 3 2 -1.</_>
        <_>
          7 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 15 9 -1.</_>
        <_>
          6 14 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 3 -1.</_>
        <_>
          2 7 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 14 4 -1.</_>
        <_>
          3 17 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 4 2 -1.</_>
        <_>
          2 14 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 4 7 4 -1.</_>
        <_>
          5 5 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 3 2 -1.</_>
        <_>
          7 7 3 1 2.</_></rects>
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
          5 8 5 4 -1.</_>
        <_>
          5 9 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 6 9 -1.</_>
        <_>
          8 9 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 16 -1.</_>
        <_>
          0 6 8 8 2.</_></rects>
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
          6 9 12 3 -1.</_>
        <_>
          6 10 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 5 -1.</_>
        <_>
          7 4 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 14 4 4 -1.</_>
        <_>
          16 14 2 2 2.</_>
        <_>
          18 16 2 2 2.</_></rects>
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
          2 10 3 1 -1.</_>
        <_>
          3 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 8 5 -1.</_>
        <_>
          10 13 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 15 6 -1.</_>
        <_>
          7 3 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 2 3 -1.</_>
        <_>
          13 9 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 3 6 -1.</_>
        <_>
          13 10 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 2 -1.</_>
        <_>
          8 12 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 6 -1.</_>
        <_>
          6 9 2 3 2.</_>
        <_>
          8 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 3 1 3 -1.</_>
        <_>
          17 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 18 -1.</_>
        <_>
          16 1 2 18 3.</_></rects>
      <tilted>0</tilted></_>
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
          19 13 1 6 -1.</_>
        <_>
          19 13 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 4 19 8 -1.</_>
        <_>
          0 8 19 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 2 2 -1.</_>
        <_>
          10 5 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 0 4 2 -1.</_>
        <_>
          8 0 2 1 2.</_>
        <_>
          10 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 5 13 3 -1.</_>
        <_>
          3 6 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 20 3 -1.</_>
        <_>
          0 6 20 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 16 1 -1.</_>
        <_>
          8 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 2 1 -1.</_>
        <_>
          14 13 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 9 4 1 -1.</_>
        <_>
          13 9 2 1 2.</_></rects>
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
          11 12 2 6 -1.</_>
        <_>
          11 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 12 9 -1.</_>
        <_>
          10 13 4 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 18 -1.</_>
        <_>
          3 0 6 9 2.</_>
        <_>
          9 9 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 4 -1.</_>
        <_>
          14 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 8 -1.</_>
        <_>
          10 10 2 4 2.</_>
        <_>
          12 14 2 4 2.</_></rects>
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
          16 0 4 19 -1.</_>
        <_>
          17 0 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 4 6 -1.</_>
        <_>
          17 7 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 4 -1.</_>
        <_>
          8 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 4 -1.</_>
        <_>
          6 9 2 2 2.</_>
        <_>
          8 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 4 1 -1.</_>
        <_>
          9 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 3 1 -1.</_>
        <_>
          15 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 8 4 -1.</_>
        <_>
          5 8 8 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 18 6 2 -1.</_>
        <_>
          5 18 3 1 2.</_>
        <_>
          8 19 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 3 2 -1.</_>
        <_>
          8 8 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 2 2 -1.</_>
        <_>
          8 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 2 10 -1.</_>
        <_>
          9 7 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 1 3 -1.</_>
        <_>
          9 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 2 -1.</_>
        <_>
          3 8 2 1 2.</_></rects>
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
          10 12 2 1 -1.</_>
        <_>
          11 12 1 1 2.</_></rects>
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
          5 17 4 2 -1.</_>
        <_>
          6 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 4 -1.</_>
        <_>
          2 0 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 3 14 -1.</_>
        <_>
          1 2 1 14 3.</_></rects>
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
          1 5 6 9 -1.</_>
        <_>
          1 8 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 6 4 -1.</_>
        <_>
          6 12 3 2 2.</_>
        <_>
          9 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 1 4 -1.</_>
        <_>
          6 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 2 -1.</_>
        <_>
          4 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 12 5 -1.</_>
        <_>
          11 7 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 3 1 -1.</_>
        <_>
          14 7 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 13 2 1 -1.</_>
        <_>
          11 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 9 11 -1.</_>
        <_>
          7 6 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 4 11 -1.</_>
        <_>
          11 1 2 11 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 10 2 3 -1.</_>
        <_>
          10 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 17 16 -1.</_>
        <_>
          0 12 17 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 6 6 -1.</_>
        <_>
          6 6 3 3 2.</_>
        <_>
          9 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 5 16 -1.</_>
        <_>
          15 7 5 8 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 2 8 14 -1.</_>
        <_>
          9 2 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 6 3 -1.</_>
        <_>
          11 6 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 2 2 -1.</_>
        <_>
          10 9 1 1 2.</_>
        <_>
          11 10 1 1 2.</_></rects>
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
          9 10 2 3 -1.</_>
        <_>
          9 11 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 3 3 -1.</_>
        <_>
          9 8 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 1 4 -1.</_>
        <_>
          8 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 14 -1.</_>
        <_>
          16 2 2 14 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 6 8 8 -1.</_>
        <_>
          4 10 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 1 3 -1.</_>
        <_>
          8 9 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 9 1 2 -1.</_>
        <_>
          11 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 6 3 1 -1.</_>
        <_>
          11 7 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 5 6 1 -1.</_>
        <_>
          13 5 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 2 3 -1.</_>
        <_>
          11 4 1 3 2.</_></rects>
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
          0 13 1 6 -1.</_>
        <_>
          0 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          16 7 3 1 -1.</_>
        <_>
          17 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 2 2 -1.</_>
        <_>
          10 9 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 6 3 4 -1.</_>
        <_>
          8 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 3 1 -1.</_>
        <_>
          3 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 3 1 -1.</_>
        <_>
          6 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 6 -1.</_>
        <_>
          5 0 3 3 2.</_>
        <_>
          8 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 8 2 -1.</_>
        <_>
          5 2 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 18 -1.</_>
        <_>
          4 1 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 3 2 -1.</_>
        <_>
          7 9 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 11 3 -1.</_>
        <_>
          5 5 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 1 12 -1.</_>
        <_>
          13 6 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 3 2 -1.</_>
        <_>
          13 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 6 1 -1.</_>
        <_>
          9 16 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 2 3 -1.</_>
        <_>
          8 10 2 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          14 6 5 8 -1.</_>
        <_>
          12 8 5 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 3 -1.</_>
        <_>
          2 8 2 1 3.</_></rects>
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
          18 1 2 19 -1.</_>
        <_>
          19 1 1 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 4 4 -1.</_>
        <_>
          7 9 2 2 2.</_>
        <_>
          9 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 9 8 -1.</_>
        <_>
          13 12 3 8 3.</_></rects>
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
          7 15 1 4 -1.</_>
        <_>
          7 16 1 2 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
