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
      <maxWeakCount>9</maxWeakCount>
      <stageThreshold>-1.4186571389436722e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -2.9869416728615761e-02</internalNodes>
          <leafValues>
            7.3421716690063477e-01 -4.8137417435646057e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 7.2641153819859028e-03</internalNodes>
          <leafValues>
            -3.4970670938491821e-01 6.2026548385620117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.0867819190025330e-02</internalNodes>
          <leafValues>
            5.2359414100646973e-01 -4.3093591928482056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -4.2636267840862274e-02</internalNodes>
          <leafValues>
            6.5032142400741577e-01 -3.0618008971214294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 2.6578798890113831e-02</internalNodes>
          <leafValues>
            -2.6412537693977356e-01 6.2949222326278687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 -2.1667720749974251e-02</internalNodes>
          <leafValues>
            5.3899991512298584e-01 -2.4000431597232819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -8.1728945951908827e-04</internalNodes>
          <leafValues>
            3.4546965360641479e-01 -4.4849202036857605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -2.4779021739959717e-02</internalNodes>
          <leafValues>
            5.5459463596343994e-01 -2.4058605730533600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 3.1615771353244781e-02</internalNodes>
          <leafValues>
            -2.4639484286308289e-01 5.9691935777664185e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.2493562251329422e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -4.5808173716068268e-02</internalNodes>
          <leafValues>
            6.1802154779434204e-01 -3.8343122601509094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 2.3162126541137695e-02</internalNodes>
          <leafValues>
            -2.4601666629314423e-01 5.3745305538177490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -4.8649581731297076e-04</internalNodes>
          <leafValues>
            2.7420777082443237e-01 -4.5454478263854980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.7833379805088043e-02</internalNodes>
          <leafValues>
            4.3051454424858093e-01 -2.5733211636543274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -1.3865363784134388e-02</internalNodes>
          <leafValues>
            3.7966755032539368e-01 -2.9009431600570679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 3.7879243493080139e-02</internalNodes>
          <leafValues>
            -1.4912016689777374e-01 5.5639272928237915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1.3410890824161470e-04</internalNodes>
          <leafValues>
            1.8316535651683807e-01 -5.3085708618164062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -2.1660199388861656e-02</internalNodes>
          <leafValues>
            4.6136310696601868e-01 -1.9137981534004211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 5.4240983445197344e-04</internalNodes>
          <leafValues>
            1.7946977913379669e-01 -4.6342888474464417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -2.5409964844584465e-02</internalNodes>
          <leafValues>
            4.7131559252738953e-01 -1.7021074891090393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 2.3451045155525208e-02</internalNodes>
          <leafValues>
            -2.4006870388984680e-01 4.1949218511581421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 5.8805313892662525e-03</internalNodes>
          <leafValues>
            1.3107961416244507e-01 -7.3307132720947266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -4.1097695939242840e-03</internalNodes>
          <leafValues>
            -7.2199606895446777e-01 7.6336473226547241e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -4.9366680905222893e-03</internalNodes>
          <leafValues>
            4.4087460637092590e-01 -1.7941138148307800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 1.7975192517042160e-02</internalNodes>
          <leafValues>
            -1.6327679157257080e-01 4.3336951732635498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 1.2295381748117507e-04</internalNodes>
          <leafValues>
            1.8639269471168518e-01 -4.0585026144981384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 7.8797567402943969e-04</internalNodes>
          <leafValues>
            1.5032419562339783e-01 -5.6205171346664429e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>24</maxWeakCount>
      <stageThreshold>-1.5257542282342911e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 1.2385079637169838e-02</internalNodes>
          <leafValues>
            -3.6537662148475647e-01 5.4978084564208984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -3.7292717024683952e-03</internalNodes>
          <leafValues>
            3.4825798869132996e-01 -3.4646299481391907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 9.4086378812789917e-03</internalNodes>
          <leafValues>
            -2.3155193030834198e-01 5.5399018526077271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 6.5653288038447499e-04</internalNodes>
          <leafValues>
            -3.0330136418342590e-01 2.7200752496719360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -7.9844675958156586e-02</internalNodes>
          <leafValues>
            5.3319191932678223e-01 -1.6123558580875397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -4.6382416039705276e-03</internalNodes>
          <leafValues>
            2.6265248656272888e-01 -3.1938368082046509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -1.9106261432170868e-02</internalNodes>
          <leafValues>
            4.1594141721725464e-01 -1.1741350591182709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 -2.5050687789916992e-01</internalNodes>
          <leafValues>
            5.2857047319412231e-01 -1.6571794450283051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.8084570765495300e-02</internalNodes>
          <leafValues>
            -1.6819083690643311e-01 3.7512290477752686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -1.5265192836523056e-02</internalNodes>
          <leafValues>
            3.7449663877487183e-01 -1.6741530597209930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 2.5998881086707115e-02</internalNodes>
          <leafValues>
            -1.3318915665149689e-01 5.2732712030410767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.2632371634244919e-02</internalNodes>
          <leafValues>
            -1.6273258626461029e-01 3.3331546187400818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -1.3796645216643810e-03</internalNodes>
          <leafValues>
            3.0002549290657043e-01 -1.9176104664802551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 -1.3594707706943154e-04</internalNodes>
          <leafValues>
            1.7381329834461212e-01 -3.2307261228561401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -4.1758683510124683e-03</internalNodes>
          <leafValues>
            -5.0768375396728516e-01 1.2847606837749481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.5282397725968622e-05</internalNodes>
          <leafValues>
            1.4828599989414215e-01 -3.3805868029594421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -1.1995305307209492e-02</internalNodes>
          <leafValues>
            2.8901210427284241e-01 -2.0490282773971558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -1.7190093785757199e-05</internalNodes>
          <leafValues>
            1.7983204126358032e-01 -2.7613803744316101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 5.8427657932043076e-03</internalNodes>
          <leafValues>
            6.0694076120853424e-02 -7.5164198875427246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -4.9122190102934837e-03</internalNodes>
          <leafValues>
            -6.7234963178634644e-01 5.6024413555860519e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -3.1461498141288757e-01</internalNodes>
          <leafValues>
            -6.1954480409622192e-01 6.1222270131111145e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.5468381345272064e-02</internalNodes>
          <leafValues>
            -3.8995835185050964e-01 1.4332060515880585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -1.6448521614074707e-01</internalNodes>
          <leafValues>
            4.5806288719177246e-01 -1.1275922507047653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -5.6701632274780422e-05</internalNodes>
          <leafValues>
            1.7640465497970581e-01 -2.7706637978553772e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.2591099292039871e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 48 1.1687159538269043e-02</internalNodes>
          <leafValues>
            -2.6276728510856628e-01 6.3519865274429321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 3.0254855751991272e-02</internalNodes>
          <leafValues>
            -2.5346678495407104e-01 5.2199786901473999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -1.1378105729818344e-02</internalNodes>
          <leafValues>
            3.0938544869422913e-01 -2.6585605740547180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -4.8283845186233521e-02</internalNodes>
          <leafValues>
            4.0286102890968323e-01 -2.2073355317115784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -8.4536988288164139e-04</internalNodes>
          <leafValues>
            1.9484573602676392e-01 -4.2143446207046509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 1.4706035144627094e-02</internalNodes>
          <leafValues>
            -1.5236613154411316e-01 3.7313511967658997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 -3.5958564281463623e-01</internalNodes>
          <leafValues>
            5.7600218057632446e-01 -7.5238555669784546e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -2.4789271876215935e-02</internalNodes>
          <leafValues>
            4.0187594294548035e-01 -1.6934219002723694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -4.1075788438320160e-02</internalNodes>
          <leafValues>
            4.0016007423400879e-01 -1.6913957893848419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -6.4610056579113007e-03</internalNodes>
          <leafValues>
            3.8079977035522461e-01 -1.3585121929645538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 3.0227117240428925e-02</internalNodes>
          <leafValues>
            -1.7293034493923187e-01 3.5649937391281128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -7.5104986317455769e-03</internalNodes>
          <leafValues>
            -6.5575999021530151e-01 8.8451012969017029e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -6.3992617651820183e-03</internalNodes>
          <leafValues>
            3.6553734540939331e-01 -1.5891176462173462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 5.9819336456712335e-05</internalNodes>
          <leafValues>
            1.4856700599193573e-01 -3.8029491901397705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -3.1896751374006271e-02</internalNodes>
          <leafValues>
            4.0329468250274658e-01 -1.4644330739974976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -2.0811993163079023e-03</internalNodes>
          <leafValues>
            2.6202890276908875e-01 -1.7648650705814362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -3.0678592622280121e-02</internalNodes>
          <leafValues>
            2.7661868929862976e-01 -2.0576828718185425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 9.4589442014694214e-03</internalNodes>
          <leafValues>
            -1.0589835792779922e-01 4.9724209308624268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -3.1353018130175769e-04</internalNodes>
          <leafValues>
            2.3840942978858948e-01 -2.2093966603279114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -2.7588594239205122e-03</internalNodes>
          <leafValues>
            -5.9767389297485352e-01 7.8001685440540314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 3.2308283261954784e-03</internalNodes>
          <leafValues>
            7.3232024908065796e-02 -6.1213368177413940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 8.9452220126986504e-03</internalNodes>
          <leafValues>
            -1.5335793793201447e-01 2.9433500766754150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -2.0731884986162186e-02</internalNodes>
          <leafValues>
            3.3436751365661621e-01 -1.7894202470779419e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.4041347503662109e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -7.6760090887546539e-02</internalNodes>
          <leafValues>
            5.5812102556228638e-01 -2.5546646118164062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -1.3688486814498901e-01</internalNodes>
          <leafValues>
            4.8417428135871887e-01 -1.4781512320041656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 2.2442793124355376e-04</internalNodes>
          <leafValues>
            1.5432234108448029e-01 -5.5102771520614624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 -2.3330027033807710e-05</internalNodes>
          <leafValues>
            1.3195712864398956e-01 -3.8771799206733704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -5.1108123734593391e-03</internalNodes>
          <leafValues>
            -6.6892659664154053e-01 1.0873886942863464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -2.5915950536727905e-03</internalNodes>
          <leafValues>
            -6.6740489006042480e-01 7.0624545216560364e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -9.3219345435500145e-03</internalNodes>
          <leafValues>
            3.3690267801284790e-01 -1.5305003523826599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 1.0949030518531799e-02</internalNodes>
          <leafValues>
            -1.4318454265594482e-01 3.5483276844024658e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 1.4669339871034026e-03</internalNodes>
          <leafValues>
            1.2879718840122223e-01 -4.2581638693809509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -4.0838219225406647e-02</internalNodes>
          <leafValues>
            4.4631478190422058e-01 -1.0731153190135956e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 2.8073507547378540e-01</internalNodes>
          <leafValues>
            -1.5655937790870667e-01 4.0508353710174561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -1.2972423434257507e-01</internalNodes>
          <leafValues>
            3.7845566868782043e-01 -1.4536549150943756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 4.8946093767881393e-02</internalNodes>
          <leafValues>
            -1.7439602315425873e-01 3.2770222425460815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 2.4059615097939968e-03</internalNodes>
          <leafValues>
            6.1960246413946152e-02 -6.8948721885681152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -2.5417950004339218e-02</internalNodes>
          <leafValues>
            2.6139354705810547e-01 -1.6706334054470062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -2.5809695944190025e-04</internalNodes>
          <leafValues>
            1.7589548230171204e-01 -2.4506795406341553e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -1.0462980717420578e-02</internalNodes>
          <leafValues>
            -7.4022555351257324e-01 5.3661968559026718e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 7.9872496426105499e-03</internalNodes>
          <leafValues>
            5.8408368378877640e-02 -6.1074179410934448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 4.1703201830387115e-02</internalNodes>
          <leafValues>
            -1.1045440286397934e-01 3.9469030499458313e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.4780281111598015e-02</internalNodes>
          <leafValues>
            2.8222021460533142e-01 -1.5263222157955170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 3.1131193041801453e-02</internalNodes>
          <leafValues>
            -6.8151175975799561e-02 5.8000111579895020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 1.1531427502632141e-02</internalNodes>
          <leafValues>
            -1.1655587702989578e-01 3.4904685616493225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -8.0239120870828629e-03</internalNodes>
          <leafValues>
            3.5354807972908020e-01 -1.1799465864896774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 1.8586355145089328e-04</internalNodes>
          <leafValues>
            1.0574214905500412e-01 -3.7736991047859192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -5.7179471477866173e-03</internalNodes>
          <leafValues>
            2.5347173213958740e-01 -1.6014979779720306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 2.4570808745920658e-03</internalNodes>
          <leafValues>
            7.3700845241546631e-02 -4.9732360243797302e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 1.9287781324237585e-03</internalNodes>
          <leafValues>
            -1.3216027617454529e-01 2.6777872443199158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 5.0233220681548119e-03</internalNodes>
          <leafValues>
            7.2377651929855347e-02 -4.6700483560562134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -5.5639138445258141e-03</internalNodes>
          <leafValues>
            2.6601761579513550e-01 -1.3066135346889496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -6.0125763411633670e-05</internalNodes>
          <leafValues>
            1.3621470332145691e-01 -2.6036420464515686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 3.8316704332828522e-02</internalNodes>
          <leafValues>
            -1.5573191642761230e-01 2.6908919215202332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.5806590672582388e-03</internalNodes>
          <leafValues>
            -1.6517531871795654e-01 2.1615971624851227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -5.4538927972316742e-02</internalNodes>
          <leafValues>
            3.1234630942344666e-01 -1.1835709959268570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -9.2099551111459732e-03</internalNodes>
          <leafValues>
            -6.3005441427230835e-01 5.8809805661439896e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.2315098792314529e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 104 -6.9428645074367523e-02</internalNodes>
          <leafValues>
            4.2822459340095520e-01 -2.9989373683929443e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -6.2446645461022854e-04</internalNodes>
          <leafValues>
            1.6984294354915619e-01 -4.1719633340835571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 9.8560154438018799e-03</internalNodes>
          <leafValues>
            -2.0715755224227905e-01 3.5135629773139954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -9.7252033650875092e-02</internalNodes>
          <leafValues>
            4.2077088356018066e-01 -1.2744493782520294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1.2133975978940725e-03</internalNodes>
          <leafValues>
            2.0608395338058472e-01 -2.6626482605934143e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -7.7436753781512380e-04</internalNodes>
          <leafValues>
            -5.4294711351394653e-01 1.1289340257644653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -1.4440488303080201e-03</internalNodes>
          <leafValues>
            -6.4243960380554199e-01 7.4395440518856049e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -4.0852741221897304e-05</internalNodes>
          <leafValues>
            1.3826954364776611e-01 -3.4247308969497681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 7.6434398069977760e-03</internalNodes>
          <leafValues>
            -2.1966376900672913e-01 2.0183730125427246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -9.4315223395824432e-03</internalNodes>
          <leafValues>
            2.2747752070426941e-01 -2.2841197252273560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 -2.4783027172088623e-01</internalNodes>
          <leafValues>
            3.4369227290153503e-01 -1.2782478332519531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -2.5719404220581055e-02</internalNodes>
          <leafValues>
            4.7732082009315491e-01 -1.2635053694248199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 5.9868618845939636e-03</internalNodes>
          <leafValues>
            -1.4511001110076904e-01 2.7914816141128540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -3.6114450544118881e-02</internalNodes>
          <leafValues>
            3.5356113314628601e-01 -1.2564602494239807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 4.8925720155239105e-02</internalNodes>
          <leafValues>
            -1.5722659230232239e-01 2.8483060002326965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.7506048791110516e-03</internalNodes>
          <leafValues>
            1.9898666441440582e-01 -2.3614563047885895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -4.0563114453107119e-04</internalNodes>
          <leafValues>
            1.9334638118743896e-01 -2.2677020728588104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -4.9282249063253403e-02</internalNodes>
          <leafValues>
            2.9375994205474854e-01 -1.5133424103260040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 1.6762685030698776e-02</internalNodes>
          <leafValues>
            -1.1057019233703613e-01 4.4010052084922791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 8.6760183330625296e-04</internalNodes>
          <leafValues>
            8.7453410029411316e-02 -5.4684799909591675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -4.7564582200720906e-04</internalNodes>
          <leafValues>
            -3.4818258881568909e-01 1.2677083909511566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 1.6435110941529274e-02</internalNodes>
          <leafValues>
            -1.0998540371656418e-01 3.3622708916664124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -4.0100263431668282e-03</internalNodes>
          <leafValues>
            -5.3502148389816284e-01 6.9743923842906952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 3.7813391536474228e-03</internalNodes>
          <leafValues>
            -1.1896836757659912e-01 3.4191387891769409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -1.3414353597909212e-03</internalNodes>
          <leafValues>
            2.6937139034271240e-01 -1.3143689930438995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 1.1707082390785217e-02</internalNodes>
          <leafValues>
            -1.6176453232765198e-01 3.0882930755615234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 -1.6349238576367497e-03</internalNodes>
          <leafValues>
            2.0001623034477234e-01 -1.8456271290779114e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 3.1323188450187445e-03</internalNodes>
          <leafValues>
            -9.8638057708740234e-02 3.5509714484214783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -2.5881500914692879e-02</internalNodes>
          <leafValues>
            3.3242803812026978e-01 -1.1788098514080048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -5.6907767429947853e-04</internalNodes>
          <leafValues>
            -3.9826726913452148e-01 8.6520992219448090e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 1.7283889651298523e-01</internalNodes>
          <leafValues>
            -9.4056770205497742e-02 3.4368413686752319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -5.0561539828777313e-02</internalNodes>
          <leafValues>
            3.0527755618095398e-01 -1.2769512832164764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.2212480604648590e-01</internalNodes>
          <leafValues>
            3.9621913433074951e-01 -1.0019158571958542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1.8580882251262665e-01</internalNodes>
          <leafValues>
            -8.2713410258293152e-02 4.4436740875244141e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.3942662905901670e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 138 1.4934376813471317e-02</internalNodes>
          <leafValues>
            -3.4816569089889526e-01 3.8966888189315796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -9.1104041785001755e-03</internalNodes>
          <leafValues>
            3.7294667959213257e-01 -2.1485526859760284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -4.2518964037299156e-03</internalNodes>
          <leafValues>
            2.7371832728385925e-01 -2.5634157657623291e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -6.9573363289237022e-03</internalNodes>
          <leafValues>
            4.2287206649780273e-01 -1.4403527975082397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -4.7624617815017700e-02</internalNodes>
          <leafValues>
            -4.3278077244758606e-01 1.1264095455408096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -7.7546329703181982e-04</internalNodes>
          <leafValues>
            1.6505591571331024e-01 -2.9339262843132019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 5.0126835703849792e-03</internalNodes>
          <leafValues>
            -1.1746439337730408e-01 3.4392267465591431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -3.9217559969983995e-04</internalNodes>
          <leafValues>
            -3.9091446995735168e-01 1.2406294047832489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -8.5397984366863966e-04</internalNodes>
          <leafValues>
            1.6547270119190216e-01 -2.3557499051094055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -7.0222102105617523e-02</internalNodes>
          <leafValues>
            3.2192301750183105e-01 -1.5292690694332123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 1.4192659873515368e-03</internalNodes>
          <leafValues>
            -2.0019210875034332e-01 1.9451139867305756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -5.3101929370313883e-04</internalNodes>
          <leafValues>
            -4.4436880946159363e-01 9.1396890580654144e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 5.3495969623327255e-03</internalNodes>
          <leafValues>
            -1.1183425784111023e-01 3.4888356924057007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 -5.3040054626762867e-04</internalNodes>
          <leafValues>
            -4.0493318438529968e-01 1.0074323415756226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -4.4637154787778854e-03</internalNodes>
          <leafValues>
            3.1023290753364563e-01 -1.3479155302047729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -4.5807629823684692e-02</internalNodes>
          <leafValues>
            -3.6924105882644653e-01 1.1336656659841537e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -8.4242777666077018e-04</internalNodes>
          <leafValues>
            1.1181288212537766e-01 -3.1650123000144958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -3.0475445091724396e-02</internalNodes>
          <leafValues>
            2.8936058282852173e-01 -1.5316785871982574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.9248897209763527e-02</internalNodes>
          <leafValues>
            1.0056313872337341e-01 -4.3161270022392273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -6.4667453989386559e-03</internalNodes>
          <leafValues>
            2.9572322964668274e-01 -1.3294702768325806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -9.6450571436434984e-04</internalNodes>
          <leafValues>
            -4.5393285155296326e-01 8.0092005431652069e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 -9.6934530884027481e-03</internalNodes>
          <leafValues>
            2.7195942401885986e-01 -1.4755339920520782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -2.5042762979865074e-02</internalNodes>
          <leafValues>
            2.1072661876678467e-01 -1.7037938535213470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -8.8126806076616049e-04</internalNodes>
          <leafValues>
            2.0496694743633270e-01 -2.2155803442001343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -5.7534985244274139e-03</internalNodes>
          <leafValues>
            3.7255442142486572e-01 -8.8047727942466736e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -4.7439351677894592e-02</internalNodes>
          <leafValues>
            2.7038493752479553e-01 -1.5898665785789490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -1.9017492377315648e-05</internalNodes>
          <leafValues>
            1.2771998345851898e-01 -2.8167551755905151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -4.7005442902445793e-03</internalNodes>
          <leafValues>
            2.3024693131446838e-01 -1.2867063283920288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -7.2737368755042553e-03</internalNodes>
          <leafValues>
            -5.9227252006530762e-01 4.7876756638288498e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 9.6359625458717346e-03</internalNodes>
          <leafValues>
            -1.3312827050685883e-01 2.0996701717376709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 1.5932055190205574e-02</internalNodes>
          <leafValues>
            -6.1534728854894638e-02 4.6918469667434692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -1.7690252279862761e-03</internalNodes>
          <leafValues>
            2.3435273766517639e-01 -1.2866371870040894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 1.6665374860167503e-03</internalNodes>
          <leafValues>
            4.1678588837385178e-02 -6.6676765680313110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -5.4459518287330866e-04</internalNodes>
          <leafValues>
            -3.7932193279266357e-01 6.6632576286792755e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -5.2524209022521973e-02</internalNodes>
          <leafValues>
            -4.6109637618064880e-01 5.6221626698970795e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -1.1052491515874863e-01</internalNodes>
          <leafValues>
            -9.0817743539810181e-01 2.3856768384575844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 1.0415355791337788e-04</internalNodes>
          <leafValues>
            8.8878996670246124e-02 -2.7649512887001038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -2.2021494805812836e-03</internalNodes>
          <leafValues>
            2.1319311857223511e-01 -1.2600450217723846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 1.0733483359217644e-03</internalNodes>
          <leafValues>
            -1.5670801699161530e-01 1.7371307313442230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -3.7725905422121286e-03</internalNodes>
          <leafValues>
            2.4898108839988708e-01 -1.2288836389780045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 8.4876045584678650e-03</internalNodes>
          <leafValues>
            -7.4316598474979401e-02 3.5753098130226135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 3.6281934008002281e-03</internalNodes>
          <leafValues>
            6.0191586613655090e-02 -4.5746400952339172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 -7.2995442897081375e-03</internalNodes>
          <leafValues>
            2.3756013810634613e-01 -1.1884196102619171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -2.3232337553054094e-03</internalNodes>
          <leafValues>
            -2.5884321331977844e-01 1.0292559862136841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -1.1460687220096588e-01</internalNodes>
          <leafValues>
            -7.5219690799713135e-01 3.2780613750219345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 4.5487224124372005e-03</internalNodes>
          <leafValues>
            -6.8483076989650726e-02 4.2989072203636169e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.2823587730526924e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 184 -9.3300417065620422e-02</internalNodes>
          <leafValues>
            5.1409775018692017e-01 -1.8630790710449219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -1.7674475908279419e-02</internalNodes>
          <leafValues>
            4.5847350358963013e-01 -1.3782609999179840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 3.7293028435669839e-04</internalNodes>
          <leafValues>
            8.8485248386859894e-02 -4.6104523539543152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 8.1831379793584347e-04</internalNodes>
          <leafValues>
            9.7192212939262390e-02 -4.9248352646827698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 2.0345009397715330e-03</internalNodes>
          <leafValues>
            8.3685241639614105e-02 -5.0439870357513428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -6.4126902725547552e-04</internalNodes>
          <leafValues>
            1.5979881584644318e-01 -2.5539430975914001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -2.8162139654159546e-01</internalNodes>
          <leafValues>
            -6.1553460359573364e-01 6.6635720431804657e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.0368473827838898e-02</internalNodes>
          <leafValues>
            -3.0109933018684387e-01 1.1480944603681564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -1.9877009093761444e-02</internalNodes>
          <leafValues>
            3.3826139569282532e-01 -1.2639209628105164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -2.3789996339473873e-04</internalNodes>
          <leafValues>
            1.4048783481121063e-01 -3.0960202217102051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -2.1648304536938667e-03</internalNodes>
          <leafValues>
            -5.4740399122238159e-01 7.6284646987915039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -8.2658911123871803e-03</internalNodes>
          <leafValues>
            -8.5273224115371704e-01 3.4099131822586060e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -1.3725636526942253e-02</internalNodes>
          <leafValues>
            -2.9709926247596741e-01 9.6169300377368927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -6.2807453796267509e-03</internalNodes>
          <leafValues>
            1.7951966822147369e-01 -1.7952276766300201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 1.6129636205732822e-03</internalNodes>
          <leafValues>
            -1.7890325188636780e-01 1.9430512189865112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -1.3925505802035332e-02</internalNodes>
          <leafValues>
            2.5601345300674438e-01 -1.2646295130252838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 6.5629243850708008e-02</internalNodes>
          <leafValues>
            -1.0992449522018433e-01 3.5136732459068298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 2.0408947602845728e-04</internalNodes>
          <leafValues>
            8.0671541392803192e-02 -4.4300228357315063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 7.1669772267341614e-02</internalNodes>
          <leafValues>
            -1.3939537107944489e-01 2.5625163316726685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 1.2308252975344658e-02</internalNodes>
          <leafValues>
            5.1063373684883118e-02 -6.1327785253524780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 -1.0195717914029956e-03</internalNodes>
          <leafValues>
            -5.0424981117248535e-01 5.6141123175621033e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 1.1499137617647648e-02</internalNodes>
          <leafValues>
            -8.7075002491474152e-02 3.4373542666435242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -6.5655827522277832e-02</internalNodes>
          <leafValues>
            2.5080689787864685e-01 -1.2443896383047104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 3.9925128221511841e-03</internalNodes>
          <leafValues>
            -1.3955137133598328e-01 2.2442218661308289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 7.7010528184473515e-04</internalNodes>
          <leafValues>
            8.0760799348354340e-02 -3.6926555633544922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -4.7127241268754005e-03</internalNodes>
          <leafValues>
            3.9723533391952515e-01 -7.2379164397716522e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -8.2649309188127518e-03</internalNodes>
          <leafValues>
            2.2223591804504395e-01 -1.2282281368970871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 6.8955430760979652e-03</internalNodes>
          <leafValues>
            3.8777448236942291e-02 -7.0092600584030151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 3.9713922888040543e-03</internalNodes>
          <leafValues>
            -1.0098107159137726e-01 2.6996287703514099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -1.5856605768203735e-01</internalNodes>
          <leafValues>
            3.1750914454460144e-01 -8.2022078335285187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -2.9782782075926661e-04</internalNodes>
          <leafValues>
            1.3873983919620514e-01 -2.2706605494022369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1.7744652926921844e-02</internalNodes>
          <leafValues>
            2.0005626976490021e-01 -1.4898061752319336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -3.4229114651679993e-02</internalNodes>
          <leafValues>
            -5.5196470022201538e-01 5.2143841981887817e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -5.4426729911938310e-04</internalNodes>
          <leafValues>
            -3.9456421136856079e-01 6.4986728131771088e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -5.6615862995386124e-03</internalNodes>
          <leafValues>
            2.8169733285903931e-01 -9.2707671225070953e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 2.4257654324173927e-02</internalNodes>
          <leafValues>
            -7.6582320034503937e-02 3.3443152904510498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -1.4566837344318628e-03</internalNodes>
          <leafValues>
            -3.2523095607757568e-01 8.3308272063732147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -2.8959167003631592e-01</internalNodes>
          <leafValues>
            4.0779185295104980e-01 -7.0055186748504639e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -2.1994404494762421e-02</internalNodes>
          <leafValues>
            4.4064438343048096e-01 -5.4552782326936722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -1.2490184744819999e-03</internalNodes>
          <leafValues>
            -2.6678779721260071e-01 1.0063120722770691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 2.7468409389257431e-03</internalNodes>
          <leafValues>
            -1.2333686649799347e-01 2.1757543087005615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -1.6229312866926193e-02</internalNodes>
          <leafValues>
            1.6131789982318878e-01 -1.4826846122741699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -1.6437441110610962e-02</internalNodes>
          <leafValues>
            -4.7926211357116699e-01 5.3919952362775803e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 4.9303192645311356e-03</internalNodes>
          <leafValues>
            -7.8897081315517426e-02 3.0891847610473633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -8.2313027232885361e-03</internalNodes>
          <leafValues>
            -5.2106553316116333e-01 4.8224922269582748e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -3.2939610537141562e-03</internalNodes>
          <leafValues>
            1.2135030329227448e-01 -1.8132257461547852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 1.4347125776112080e-02</internalNodes>
          <leafValues>
            3.2769631594419479e-02 -7.5667893886566162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -1.5675470232963562e-02</internalNodes>
          <leafValues>
            1.6990426182746887e-01 -1.5251676738262177e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.3084921520203352e-03</internalNodes>
          <leafValues>
            -1.1157743632793427e-01 2.2300766408443451e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>57</maxWeakCount>
      <stageThreshold>-1.2678130939602852e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 227 -1.0640224814414978e-01</internalNodes>
          <leafValues>
            4.5196506381034851e-01 -2.3648133873939514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -7.1879867464303970e-03</internalNodes>
          <leafValues>
            2.3588596284389496e-01 -2.6635980606079102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 -8.8038872927427292e-03</internalNodes>
          <leafValues>
            3.8668477535247803e-01 -1.3377209007740021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -3.5729131195694208e-04</internalNodes>
          <leafValues>
            1.1156012862920761e-01 -3.1391635537147522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 5.0280047580599785e-03</internalNodes>
          <leafValues>
            -1.6258278489112854e-01 2.2886852920055389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 1.7271575052291155e-03</internalNodes>
          <leafValues>
            1.1353966593742371e-01 -3.4914967417716980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 -7.7053949236869812e-02</internalNodes>
          <leafValues>
            3.2053333520889282e-01 -1.1186460405588150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 2.8023296967148781e-02</internalNodes>
          <leafValues>
            -7.2336696088314056e-02 4.4523182511329651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 1.2975540012121201e-02</internalNodes>
          <leafValues>
            -2.2235342860221863e-01 1.9943957030773163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -6.4148530364036560e-03</internalNodes>
          <leafValues>
            3.4157744050025940e-01 -1.2659002840518951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -1.0262101888656616e-02</internalNodes>
          <leafValues>
            2.4942426383495331e-01 -1.5713191032409668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -4.0225382690550759e-05</internalNodes>
          <leafValues>
            1.2520562112331390e-01 -3.0950200557708740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 4.8228703439235687e-02</internalNodes>
          <leafValues>
            -1.4964623749256134e-01 2.4850136041641235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -7.6205661753192544e-04</internalNodes>
          <leafValues>
            2.1558715403079987e-01 -1.5232041478157043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -2.0922449231147766e-01</internalNodes>
          <leafValues>
            3.6818742752075195e-01 -1.0797712951898575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -1.5301624080166221e-03</internalNodes>
          <leafValues>
            -3.9574861526489258e-01 7.7215000987052917e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -2.5663778069429100e-04</internalNodes>
          <leafValues>
            1.4324338734149933e-01 -2.1280051767826080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -2.0824925974011421e-02</internalNodes>
          <leafValues>
            4.2836621403694153e-01 -6.7960463464260101e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 2.3598498664796352e-03</internalNodes>
          <leafValues>
            -1.0668776184320450e-01 2.5963807106018066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -1.0365147609263659e-03</internalNodes>
          <leafValues>
            -3.5174161195755005e-01 1.0119414329528809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 -1.9499540328979492e-02</internalNodes>
          <leafValues>
            -7.5952541828155518e-01 2.4738328531384468e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 2.9602996073663235e-03</internalNodes>
          <leafValues>
            -1.2001572549343109e-01 2.1995815634727478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -1.9767026603221893e-01</internalNodes>
          <leafValues>
            3.6643177270889282e-01 -6.6678248345851898e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 6.0877413488924503e-03</internalNodes>
          <leafValues>
            -1.5298511087894440e-01 2.1417511999607086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 1.4467347646132112e-03</internalNodes>
          <leafValues>
            4.2771115899085999e-02 -5.7702577114105225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 1.1878265650011599e-04</internalNodes>
          <leafValues>
            9.7364157438278198e-02 -2.5789365172386169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -1.6537178307771683e-02</internalNodes>
          <leafValues>
            -3.9802977442741394e-01 6.8792104721069336e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -5.6227203458547592e-05</internalNodes>
          <leafValues>
            9.6055954694747925e-02 -2.6074472069740295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -1.2379088439047337e-02</internalNodes>
          <leafValues>
            2.1357794106006622e-01 -1.2637722492218018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -1.1999880895018578e-02</internalNodes>
          <leafValues>
            3.5353341698646545e-01 -7.2495065629482269e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -1.4355161227285862e-02</internalNodes>
          <leafValues>
            -6.2208056449890137e-01 4.6949684619903564e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 1.5689648687839508e-02</internalNodes>
          <leafValues>
            2.9471118003129959e-02 -6.3625031709671021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -1.3070860505104065e-01</internalNodes>
          <leafValues>
            2.6187837123870850e-01 -1.0436748713254929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 1.2214262038469315e-02</internalNodes>
          <leafValues>
            -1.3254122436046600e-01 2.4664056301116943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 6.9026574492454529e-03</internalNodes>
          <leafValues>
            -1.0889684408903122e-01 2.3548455536365509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -4.0444163605570793e-03</internalNodes>
          <leafValues>
            -5.3429913520812988e-01 4.4929560273885727e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -1.2962376698851585e-02</internalNodes>
          <leafValues>
            -8.5079938173294067e-01 2.2160343825817108e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 1.7856864724308252e-03</internalNodes>
          <leafValues>
            -1.3314832746982574e-01 1.6553525626659393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 6.8424738943576813e-02</internalNodes>
          <leafValues>
            2.6738755404949188e-02 -9.1480827331542969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 4.2407441139221191e-01</internalNodes>
          <leafValues>
            1.7665361985564232e-02 -7.9348462820053101e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 3.3391520846635103e-03</internalNodes>
          <leafValues>
            -1.2498302012681961e-01 1.7094816267490387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -9.3478467315435410e-03</internalNodes>
          <leafValues>
            2.0679022371768951e-01 -1.0178975760936737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -1.5225598588585854e-02</internalNodes>
          <leafValues>
            2.4939206242561340e-01 -9.2969097197055817e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -4.5668692328035831e-03</internalNodes>
          <leafValues>
            2.1704508364200592e-01 -1.0180772095918655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 4.3600477511063218e-04</internalNodes>
          <leafValues>
            7.3447845876216888e-02 -3.1101515889167786e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -8.8906222954392433e-03</internalNodes>
          <leafValues>
            3.0244156718254089e-01 -7.4588797986507416e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -2.9334626160562038e-03</internalNodes>
          <leafValues>
            -3.3819019794464111e-01 6.7039608955383301e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -1.1443577706813812e-02</internalNodes>
          <leafValues>
            2.7784073352813721e-01 -7.9017058014869690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 3.2334283459931612e-03</internalNodes>
          <leafValues>
            -9.1068267822265625e-02 2.3753596842288971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 4.0737660601735115e-03</internalNodes>
          <leafValues>
            -8.0570094287395477e-02 2.6807487010955811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -3.3864335273392498e-04</internalNodes>
          <leafValues>
            9.5993630588054657e-02 -2.5494837760925293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.7126427739858627e-02</internalNodes>
          <leafValues>
            1.7724633216857910e-01 -1.2913028895854950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 2.9314793646335602e-03</internalNodes>
          <leafValues>
            -8.5279367864131927e-02 2.7803474664688110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 1.1941625270992517e-03</internalNodes>
          <leafValues>
            -1.1872784048318863e-01 1.9162440299987793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -5.4952041245996952e-03</internalNodes>
          <leafValues>
            -3.8647255301475525e-01 5.7941675186157227e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 -7.0135751739144325e-03</internalNodes>
          <leafValues>
            1.8054968118667603e-01 -1.1706464737653732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -6.8784207105636597e-02</internalNodes>
          <leafValues>
            2.8660374879837036e-01 -7.4093364179134369e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>62</maxWeakCount>
      <stageThreshold>-1.1904208995401859e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 282 -1.1848998256027699e-02</internalNodes>
          <leafValues>
            4.0306121110916138e-01 -2.1042618155479431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -1.0061652399599552e-02</internalNodes>
          <leafValues>
            3.9852786064147949e-01 -1.3396935164928436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 4.4856777094537392e-05</internalNodes>
          <leafValues>
            -2.0346035063266754e-01 1.8720203638076782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -1.3086263788864017e-04</internalNodes>
          <leafValues>
            8.1532083451747894e-02 -3.5608035326004028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 4.2525202035903931e-02</internalNodes>
          <leafValues>
            -9.8280422389507294e-02 3.3674240112304688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 8.2060955464839935e-03</internalNodes>
          <leafValues>
            -1.1523196846246719e-01 3.2648393511772156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -1.6875421351869591e-05</internalNodes>
          <leafValues>
            1.3428249955177307e-01 -2.5305899977684021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -2.3699509911239147e-03</internalNodes>
          <leafValues>
            2.1470735967159271e-01 -1.4291805028915405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -5.7238875888288021e-04</internalNodes>
          <leafValues>
            -4.5214423537254333e-01 8.1386335194110870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -4.7307340428233147e-03</internalNodes>
          <leafValues>
            1.7874814569950104e-01 -1.7459335923194885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 3.6871775984764099e-02</internalNodes>
          <leafValues>
            4.2663887143135071e-02 -6.0478198528289795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -4.9264379777014256e-04</internalNodes>
          <leafValues>
            -3.5744053125381470e-01 7.9078093171119690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 -6.9567183963954449e-03</internalNodes>
          <leafValues>
            -5.0007951259613037e-01 4.4760886579751968e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 7.2640106081962585e-03</internalNodes>
          <leafValues>
            4.5484215021133423e-02 -6.0132318735122681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -2.1276369690895081e-02</internalNodes>
          <leafValues>
            -4.6916463971138000e-01 5.0388958305120468e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -5.8610181440599263e-05</internalNodes>
          <leafValues>
            9.8168604075908661e-02 -3.1225228309631348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 7.7520078048110008e-03</internalNodes>
          <leafValues>
            -1.4157737791538239e-01 2.3986843228340149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 2.2066966630518436e-03</internalNodes>
          <leafValues>
            -1.2489244341850281e-01 2.0965494215488434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -5.4019736126065254e-03</internalNodes>
          <leafValues>
            1.9155661761760712e-01 -1.2706364691257477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 2.0630969665944576e-03</internalNodes>
          <leafValues>
            5.8244384825229645e-02 -4.1313156485557556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -3.1508891843259335e-03</internalNodes>
          <leafValues>
            -2.8765574097633362e-01 8.3197385072708130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -2.7838782407343388e-03</internalNodes>
          <leafValues>
            1.8728135526180267e-01 -1.5910735726356506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 -1.2793052010238171e-02</internalNodes>
          <leafValues>
            -6.7321735620498657e-01 3.7712749093770981e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 7.5667509809136391e-03</internalNodes>
          <leafValues>
            -8.5596613585948944e-02 2.9531291127204895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -1.2113928794860840e-02</internalNodes>
          <leafValues>
            2.0739310979843140e-01 -1.2932422757148743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -1.9017492377315648e-05</internalNodes>
          <leafValues>
            1.0781657695770264e-01 -2.0867522060871124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -5.0469905138015747e-02</internalNodes>
          <leafValues>
            -5.7150375843048096e-01 3.6937057971954346e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 5.1568227354437113e-04</internalNodes>
          <leafValues>
            -1.4038075506687164e-01 1.4696417748928070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -2.0985746756196022e-02</internalNodes>
          <leafValues>
            2.5980702042579651e-01 -9.4908989965915680e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -3.1180172227323055e-03</internalNodes>
          <leafValues>
            -3.2125779986381531e-01 6.7308880388736725e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -6.0103451833128929e-03</internalNodes>
          <leafValues>
            2.9575541615486145e-01 -7.5270071625709534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 3.4441226162016392e-03</internalNodes>
          <leafValues>
            -7.1448445320129395e-02 2.6992627978324890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -3.7567941471934319e-03</internalNodes>
          <leafValues>
            2.7957177162170410e-01 -7.3940217494964600e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 1.0371305979788303e-02</internalNodes>
          <leafValues>
            -1.2741701304912567e-01 1.6088077425956726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -7.8223012387752533e-03</internalNodes>
          <leafValues>
            2.3825000226497650e-01 -1.1378009617328644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 1.4298374298959970e-03</internalNodes>
          <leafValues>
            4.6579509973526001e-02 -5.0547075271606445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -3.5475713014602661e-01</internalNodes>
          <leafValues>
            2.9157799482345581e-01 -7.6278828084468842e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -5.2339942194521427e-03</internalNodes>
          <leafValues>
            -5.1249158382415771e-01 4.1220616549253464e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 2.7746148407459259e-02</internalNodes>
          <leafValues>
            -8.7190218269824982e-02 2.3490506410598755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.7922607064247131e-01</internalNodes>
          <leafValues>
            3.3476257324218750e-01 -6.9584675133228302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 1.2577240122482181e-03</internalNodes>
          <leafValues>
            -1.5386657416820526e-01 1.3087975978851318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -5.1748141646385193e-02</internalNodes>
          <leafValues>
            2.7893951535224915e-01 -8.3226405084133148e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -1.1154768057167530e-02</internalNodes>
          <leafValues>
            -2.3645642399787903e-01 8.1120774149894714e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 8.0422647297382355e-03</internalNodes>
          <leafValues>
            -6.8649880588054657e-02 2.9849666357040405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 1.1560124403331429e-04</internalNodes>
          <leafValues>
            6.8585760891437531e-02 -2.9552388191223145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -7.1442138869315386e-04</internalNodes>
          <leafValues>
            1.3973675668239594e-01 -1.4065390825271606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -7.5672520324587822e-05</internalNodes>
          <leafValues>
            1.0390065610408783e-01 -2.0158031582832336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 7.6957177370786667e-03</internalNodes>
          <leafValues>
            -6.3820898532867432e-02 3.0534291267395020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 -1.4164669439196587e-02</internalNodes>
          <leafValues>
            -6.7478054761886597e-01 2.6306571438908577e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 3.9786831475794315e-03</internalNodes>
          <leafValues>
            -7.4236147105693817e-02 2.8199070692062378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -3.7865180056542158e-03</internalNodes>
          <leafValues>
            1.5404997766017914e-01 -1.4107647538185120e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -1.5333794988691807e-02</internalNodes>
          <leafValues>
            -6.0050201416015625e-01 3.1086036935448647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -2.2339320275932550e-04</internalNodes>
          <leafValues>
            -1.5819427371025085e-01 1.1619865894317627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 3.6619445309042931e-03</internalNodes>
          <leafValues>
            -6.9535225629806519e-02 2.8636085987091064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 4.7729164361953735e-02</internalNodes>
          <leafValues>
            2.3358995094895363e-02 -8.0094975233078003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -1.4980192482471466e-01</internalNodes>
          <leafValues>
            -6.5195345878601074e-01 2.1990219131112099e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 2.7083873748779297e-01</internalNodes>
          <leafValues>
            1.8160410225391388e-02 -7.8349024057388306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -4.4283373281359673e-03</internalNodes>
          <leafValues>
            2.0728327333927155e-01 -9.7951769828796387e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -5.0953462050529197e-05</internalNodes>
          <leafValues>
            9.2274226248264313e-02 -2.0765243470668793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 1.0003273189067841e-01</internalNodes>
          <leafValues>
            -1.1193283647298813e-01 1.6722325980663300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -2.1793088308186270e-05</internalNodes>
          <leafValues>
            9.5834590494632721e-02 -1.8829645216464996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -1.1619269847869873e-02</internalNodes>
          <leafValues>
            -7.2424924373626709e-01 2.2573357447981834e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>71</maxWeakCount>
      <stageThreshold>-1.1814737692475319e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 340 2.5806788355112076e-02</internalNodes>
          <leafValues>
            -2.8911966085433960e-01 3.2553812861442566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -1.1864532716572285e-02</internalNodes>
          <leafValues>
            3.4689041972160339e-01 -1.7496982216835022e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -8.1467851996421814e-03</internalNodes>
          <leafValues>
            -3.0743941664695740e-01 1.2392636388540268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -2.2709015756845474e-03</internalNodes>
          <leafValues>
            2.2837279736995697e-01 -1.5112309157848358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 2.2897279262542725e-01</internalNodes>
          <leafValues>
            -1.1520781368017197e-01 3.0596685409545898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 9.8930764943361282e-03</internalNodes>
          <leafValues>
            -1.1608600616455078e-01 2.3697331547737122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -4.5356131158769131e-04</internalNodes>
          <leafValues>
            -2.7285397052764893e-01 8.8317811489105225e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 8.8266003876924515e-04</internalNodes>
          <leafValues>
            7.5678378343582153e-02 -4.7824472188949585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 2.7469318360090256e-02</internalNodes>
          <leafValues>
            3.2089360058307648e-02 -5.1084750890731812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -1.5253108739852905e-01</internalNodes>
          <leafValues>
            -5.1025837659835815e-01 4.3526794761419296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.7823989765020087e-05</internalNodes>
          <leafValues>
            9.0753011405467987e-02 -2.8287872672080994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -5.4603940807282925e-03</internalNodes>
          <leafValues>
            2.3971965909004211e-01 -1.0219357162714005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 3.2676249742507935e-02</internalNodes>
          <leafValues>
            -7.2614759206771851e-02 3.4319695830345154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 2.8525260277092457e-03</internalNodes>
          <leafValues>
            -8.8973261415958405e-02 2.5565934181213379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 5.8224529493600130e-04</internalNodes>
          <leafValues>
            -1.6635765135288239e-01 1.5682835876941681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -3.0740708112716675e-01</internalNodes>
          <leafValues>
            2.7228134870529175e-01 -7.7497035264968872e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -1.2417449615895748e-03</internalNodes>
          <leafValues>
            1.2642575800418854e-01 -1.9041332602500916e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -1.5949174761772156e-01</internalNodes>
          <leafValues>
            2.7204722166061401e-01 -8.1824645400047302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -2.6601828634738922e-02</internalNodes>
          <leafValues>
            1.6625924408435822e-01 -1.3572542369365692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -7.6105175539851189e-03</internalNodes>
          <leafValues>
            -6.5973770618438721e-01 3.1100992113351822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 1.4022626914083958e-02</internalNodes>
          <leafValues>
            -5.6485958397388458e-02 3.9472192525863647e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 1.1229003779590130e-02</internalNodes>
          <leafValues>
            3.3275626599788666e-02 -6.7168784141540527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -9.8045170307159424e-02</internalNodes>
          <leafValues>
            -7.9941481351852417e-01 1.8975863233208656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -4.4957526028156281e-02</internalNodes>
          <leafValues>
            -3.0233386158943176e-01 6.0620103031396866e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -7.4105197563767433e-03</internalNodes>
          <leafValues>
            2.6842457056045532e-01 -7.5665801763534546e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 2.0175310783088207e-03</internalNodes>
          <leafValues>
            -1.1413908749818802e-01 2.3564429581165314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -6.6038563090842217e-05</internalNodes>
          <leafValues>
            1.1930629611015320e-01 -1.7106761038303375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 -4.6903306245803833e-01</internalNodes>
          <leafValues>
            4.3895888328552246e-01 -4.9486637115478516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.1657192371785641e-02</internalNodes>
          <leafValues>
            8.0744825303554535e-02 -2.4368609488010406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 1.1925434693694115e-02</internalNodes>
          <leafValues>
            5.1534745842218399e-02 -4.0751555562019348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 1.1348322965204716e-02</internalNodes>
          <leafValues>
            -1.1117252707481384e-01 2.0079550147056580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -2.2405780851840973e-02</internalNodes>
          <leafValues>
            -4.1757643222808838e-01 4.7502223402261734e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -4.6365540474653244e-03</internalNodes>
          <leafValues>
            2.3841784894466400e-01 -7.9730488359928131e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -2.3892982426332310e-05</internalNodes>
          <leafValues>
            1.0225143283605576e-01 -1.8275946378707886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -3.8577076047658920e-03</internalNodes>
          <leafValues>
            -7.1048593521118164e-01 2.6529045775532722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -1.9583158195018768e-02</internalNodes>
          <leafValues>
            -7.8653836250305176e-01 1.8726436421275139e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -5.7980483397841454e-03</internalNodes>
          <leafValues>
            1.9745221734046936e-01 -9.2693433165550232e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 4.7483919188380241e-03</internalNodes>
          <leafValues>
            -9.4400115311145782e-02 2.2923718392848969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -3.0826244503259659e-02</internalNodes>
          <leafValues>
            -6.2384945154190063e-01 2.8901141136884689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -4.9518579617142677e-03</internalNodes>
          <leafValues>
            2.6951709389686584e-01 -6.8480163812637329e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -2.4437219835817814e-03</internalNodes>
          <leafValues>
            1.6123150289058685e-01 -1.2274906039237976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -1.3979733921587467e-02</internalNodes>
          <leafValues>
            1.6606758534908295e-01 -1.2389262020587921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -3.6806568969041109e-03</internalNodes>
          <leafValues>
            2.3198111355304718e-01 -7.7533006668090820e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 1.6411888645961881e-03</internalNodes>
          <leafValues>
            5.5567178875207901e-02 -3.2185274362564087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 9.9516916088759899e-04</internalNodes>
          <leafValues>
            -9.4037376344203949e-02 1.7951148748397827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -6.0946983285248280e-04</internalNodes>
          <leafValues>
            -2.8844210505485535e-01 6.4740404486656189e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 5.4059341549873352e-02</internalNodes>
          <leafValues>
            1.7147036269307137e-02 -7.8780078887939453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 9.3291373923420906e-03</internalNodes>
          <leafValues>
            2.3201823234558105e-02 -5.6571418046951294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 7.7848611399531364e-03</internalNodes>
          <leafValues>
            -1.0244199633598328e-01 1.6347058117389679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -6.8901926279067993e-03</internalNodes>
          <leafValues>
            2.6365986466407776e-01 -6.3640356063842773e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -1.5511022866121493e-05</internalNodes>
          <leafValues>
            9.4818368554115295e-02 -1.8723832070827484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -2.0566834791679867e-05</internalNodes>
          <leafValues>
            9.3292742967605591e-02 -1.6839422285556793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -2.0894841291010380e-03</internalNodes>
          <leafValues>
            1.1040201038122177e-01 -1.4368778467178345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -2.1287254057824612e-03</internalNodes>
          <leafValues>
            -4.5327344536781311e-01 3.6246713250875473e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -4.9875304102897644e-04</internalNodes>
          <leafValues>
            1.1649082601070404e-01 -1.4302799105644226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 4.1564540006220341e-03</internalNodes>
          <leafValues>
            -8.0684848129749298e-02 2.4651819467544556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 2.5376863777637482e-02</internalNodes>
          <leafValues>
            2.4629520252346992e-02 -7.6820456981658936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 2.2721989080309868e-03</internalNodes>
          <leafValues>
            4.1575729846954346e-02 -3.4876152873039246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -2.8701648116111755e-03</internalNodes>
          <leafValues>
            1.8560428917407990e-01 -8.9335337281227112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 6.1848079785704613e-03</internalNodes>
          <leafValues>
            3.8999758660793304e-02 -4.0078935027122498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 5.2407630719244480e-03</internalNodes>
          <leafValues>
            -8.7360039353370667e-02 1.9310690462589264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -4.3442556634545326e-03</internalNodes>
          <leafValues>
            2.3610664904117584e-01 -7.5511068105697632e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 6.2808119691908360e-03</internalNodes>
          <leafValues>
            3.9944157004356384e-02 -4.2048433423042297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -6.8289984483271837e-05</internalNodes>
          <leafValues>
            8.4926500916481018e-02 -1.8415348231792450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -5.8121653273701668e-04</internalNodes>
          <leafValues>
            -3.0909854173660278e-01 5.2329983562231064e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 2.3115064948797226e-02</internalNodes>
          <leafValues>
            -1.0990750789642334e-01 1.4084668457508087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 4.4475574977695942e-03</internalNodes>
          <leafValues>
            -6.8937398493289948e-02 2.2797505557537079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -7.2877537459135056e-03</internalNodes>
          <leafValues>
            1.9260083138942719e-01 -8.5108995437622070e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 2.2261213511228561e-02</internalNodes>
          <leafValues>
            5.0335496664047241e-02 -3.4411707520484924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 -1.4057744294404984e-02</internalNodes>
          <leafValues>
            -2.7108764648437500e-01 5.9337433427572250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -3.3509545028209686e-02</internalNodes>
          <leafValues>
            -7.8669291734695435e-01 2.1071964874863625e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>84</maxWeakCount>
      <stageThreshold>-1.1241255123168230e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 405 1.4538078568875790e-02</internalNodes>
          <leafValues>
            -2.3805229365825653e-01 2.9629629850387573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 4.4040083885192871e-03</internalNodes>
          <leafValues>
            -1.1977638304233551e-01 3.1591573357582092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -2.5340314954519272e-02</internalNodes>
          <leafValues>
            2.3520010709762573e-01 -1.4685161411762238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -1.2126644141972065e-03</internalNodes>
          <leafValues>
            9.5762409269809723e-02 -2.6207089424133301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -5.1257153972983360e-04</internalNodes>
          <leafValues>
            -2.9009550809860229e-01 1.3051231205463409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -1.8225407984573394e-05</internalNodes>
          <leafValues>
            1.1935503035783768e-01 -2.2051431238651276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -6.6056250943802297e-05</internalNodes>
          <leafValues>
            1.6238538920879364e-01 -2.0409022271633148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 4.2164740152657032e-03</internalNodes>
          <leafValues>
            2.6510534808039665e-02 -4.5821771025657654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -2.4604801088571548e-02</internalNodes>
          <leafValues>
            -3.2266393303871155e-01 8.6470022797584534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -4.2462009005248547e-03</internalNodes>
          <leafValues>
            2.6135504245758057e-01 -1.0225850343704224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -2.4162521585822105e-03</internalNodes>
          <leafValues>
            -2.1635557711124420e-01 1.1493855714797974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -5.1502818678272888e-05</internalNodes>
          <leafValues>
            9.3476735055446625e-02 -2.4167403578758240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -1.0365670314058661e-03</internalNodes>
          <leafValues>
            -3.6348706483840942e-01 6.2303453683853149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -6.1929803341627121e-03</internalNodes>
          <leafValues>
            -4.8402702808380127e-01 4.1686840355396271e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 3.0769505538046360e-03</internalNodes>
          <leafValues>
            -1.1137332022190094e-01 1.8445783853530884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -3.1843059696257114e-03</internalNodes>
          <leafValues>
            1.7359748482704163e-01 -1.3214878737926483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 -2.5833576917648315e-02</internalNodes>
          <leafValues>
            2.4807718396186829e-01 -9.0287029743194580e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 3.3475500531494617e-03</internalNodes>
          <leafValues>
            -8.8840387761592865e-02 2.4541227519512177e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 7.3211379349231720e-03</internalNodes>
          <leafValues>
            4.7026660293340683e-02 -5.2971214056015015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 8.8391620665788651e-03</internalNodes>
          <leafValues>
            -5.3182948380708694e-02 4.0333321690559387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -2.8751064091920853e-03</internalNodes>
          <leafValues>
            2.3923470079898834e-01 -9.6888624131679535e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 2.9730140231549740e-03</internalNodes>
          <leafValues>
            3.8549087941646576e-02 -4.9235785007476807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 2.5710886716842651e-01</internalNodes>
          <leafValues>
            5.2131835371255875e-02 -3.6743962764739990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 -6.3400760293006897e-02</internalNodes>
          <leafValues>
            1.7888981103897095e-01 -1.1311467736959457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 6.8409740924835205e-03</internalNodes>
          <leafValues>
            -1.2745273113250732e-01 1.5646101534366608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -4.4272770173847675e-04</internalNodes>
          <leafValues>
            -2.6454898715019226e-01 7.3762245476245880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 3.4096371382474899e-03</internalNodes>
          <leafValues>
            -8.5693739354610443e-02 2.0555298030376434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -5.5754169821739197e-02</internalNodes>
          <leafValues>
            -3.0294421315193176e-01 7.4179373681545258e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -3.4611217677593231e-02</internalNodes>
          <leafValues>
            1.6128502786159515e-01 -1.1688038706779480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -7.8226905316114426e-03</internalNodes>
          <leafValues>
            -4.4280880689620972e-01 4.0269676595926285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 1.0595051571726799e-02</internalNodes>
          <leafValues>
            -1.0706452280282974e-01 1.5814483165740967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 1.8799027428030968e-02</internalNodes>
          <leafValues>
            -7.3806293308734894e-02 2.4468189477920532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -1.0193331167101860e-02</internalNodes>
          <leafValues>
            2.0032918453216553e-01 -9.1071106493473053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -2.1971382200717926e-02</internalNodes>
          <leafValues>
            -6.8402159214019775e-01 2.5418153032660484e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -2.0090101752430201e-03</internalNodes>
          <leafValues>
            -3.5173815488815308e-01 4.3332122266292572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -5.2841180004179478e-03</internalNodes>
          <leafValues>
            -4.4656026363372803e-01 3.4580241888761520e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -6.2042288482189178e-03</internalNodes>
          <leafValues>
            1.7891481518745422e-01 -9.2450447380542755e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -5.5769447237253189e-02</internalNodes>
          <leafValues>
            -7.0327562093734741e-01 2.2753270342946053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 1.1616730690002441e-01</internalNodes>
          <leafValues>
            1.8061919137835503e-02 -7.2760641574859619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 8.6630634963512421e-02</internalNodes>
          <leafValues>
            4.1026920080184937e-02 -3.2282751798629761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 1.3126583769917488e-02</internalNodes>
          <leafValues>
            1.3007245957851410e-02 -9.3208724260330200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 3.0659750103950500e-02</internalNodes>
          <leafValues>
            -2.9867935925722122e-02 5.3518939018249512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -9.5297303050756454e-04</internalNodes>
          <leafValues>
            1.5381157398223877e-01 -9.3982137739658356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 -5.9187199920415878e-02</internalNodes>
          <leafValues>
            1.9953741133213043e-01 -9.0732999145984650e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 3.1695695361122489e-04</internalNodes>
          <leafValues>
            -1.5964625775814056e-01 1.0248455405235291e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -1.6343579045496881e-04</internalNodes>
          <leafValues>
            -1.5670675039291382e-01 9.2884704470634460e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -6.1873681843280792e-02</internalNodes>
          <leafValues>
            -8.5306388139724731e-01 2.0848199725151062e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 1.3251266442239285e-02</internalNodes>
          <leafValues>
            1.1856532655656338e-02 -8.0411636829376221e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -3.7320419214665890e-03</internalNodes>
          <leafValues>
            1.6218708455562592e-01 -8.7286107242107391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 1.5918292105197906e-02</internalNodes>
          <leafValues>
            -4.8820305615663528e-02 3.6379852890968323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 3.9215721189975739e-03</internalNodes>
          <leafValues>
            -7.2350360453128815e-02 1.9363872706890106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -3.7040365859866142e-03</internalNodes>
          <leafValues>
            -3.8279837369918823e-01 4.2029384523630142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -5.0852319691330194e-04</internalNodes>
          <leafValues>
            9.3011043965816498e-02 -1.5411067008972168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 4.7034695744514465e-03</internalNodes>
          <leafValues>
            -5.1707327365875244e-02 2.7017757296562195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -1.5197662869468331e-03</internalNodes>
          <leafValues>
            1.8921764194965363e-01 -8.0607339739799500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -1.7439291113987565e-03</internalNodes>
          <leafValues>
            1.3863603770732880e-01 -1.0858478397130966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 -6.3539308030158281e-04</internalNodes>
          <leafValues>
            9.4065792858600616e-02 -1.7597833275794983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 1.3644933700561523e-02</internalNodes>
          <leafValues>
            -5.5751118808984756e-02 3.0621173977851868e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 -7.6955500990152359e-03</internalNodes>
          <leafValues>
            -2.1886159479618073e-01 7.1648724377155304e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 1.2300325557589531e-02</internalNodes>
          <leafValues>
            2.6607085019350052e-02 -5.3712803125381470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -7.9058809205889702e-03</internalNodes>
          <leafValues>
            1.9011203944683075e-01 -7.4688918888568878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -2.4509407579898834e-02</internalNodes>
          <leafValues>
            -4.7822660207748413e-01 3.2659877091646194e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 2.3918607831001282e-01</internalNodes>
          <leafValues>
            1.4809209853410721e-02 -8.1891924142837524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -2.0453878678381443e-03</internalNodes>
          <leafValues>
            1.7527028918266296e-01 -8.0589905381202698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -1.7998492345213890e-02</internalNodes>
          <leafValues>
            -5.6820768117904663e-01 2.3257156834006310e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -4.2686320375651121e-04</internalNodes>
          <leafValues>
            -1.4834398031234741e-01 9.0506479144096375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -6.2233554199337959e-03</internalNodes>
          <leafValues>
            2.8555551171302795e-01 -5.0468280911445618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 1.8512655049562454e-02</internalNodes>
          <leafValues>
            2.9300021007657051e-02 -5.4099720716476440e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 2.9635785613209009e-03</internalNodes>
          <leafValues>
            3.1079035252332687e-02 -4.0350180864334106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 9.2690240126103163e-04</internalNodes>
          <leafValues>
            -1.2688693404197693e-01 1.0653456300497055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 -6.7896381020545959e-02</internalNodes>
          <leafValues>
            1.7656432092189789e-01 -8.9830763638019562e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 2.8178822249174118e-03</internalNodes>
          <leafValues>
            -7.7052541077136993e-02 2.0799122750759125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -2.1296702470863238e-05</internalNodes>
          <leafValues>
            7.7166497707366943e-02 -1.9419267773628235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 3.9213653653860092e-03</internalNodes>
          <leafValues>
            -9.6304737031459808e-02 1.5748915076255798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 -1.4662506058812141e-02</internalNodes>
          <leafValues>
            1.4432035386562347e-01 -1.1631930619478226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 -9.9258851259946823e-03</internalNodes>
          <leafValues>
            -5.0533175468444824e-01 3.2372009009122849e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -6.1731222085654736e-03</internalNodes>
          <leafValues>
            -5.3639799356460571e-01 2.2547941654920578e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 -2.3990264162421227e-04</internalNodes>
          <leafValues>
            -2.0885893702507019e-01 6.7072317004203796e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -2.2906553000211716e-02</internalNodes>
          <leafValues>
            -8.0956435203552246e-01 1.6776978969573975e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -3.9826646447181702e-02</internalNodes>
          <leafValues>
            1.6183938086032867e-01 -8.5547626018524170e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 9.1733653098344803e-03</internalNodes>
          <leafValues>
            2.2176429629325867e-02 -6.0044425725936890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -2.9114220291376114e-02</internalNodes>
          <leafValues>
            -7.3318755626678467e-01 1.5020373277366161e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 1.5918585704639554e-03</internalNodes>
          <leafValues>
            -8.2328923046588898e-02 1.6317482292652130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -1.6235347837209702e-02</internalNodes>
          <leafValues>
            1.6372594237327576e-01 -8.3389215171337128e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>99</maxWeakCount>
      <stageThreshold>-1.1852983357384801e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 485 1.8439892679452896e-02</internalNodes>
          <leafValues>
            -1.7404553294181824e-01 4.0107393264770508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -2.0208284258842468e-02</internalNodes>
          <leafValues>
            2.0285497605800629e-01 -2.1860805153846741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -5.1021901890635490e-04</internalNodes>
          <leafValues>
            2.5578743219375610e-01 -1.2970994412899017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -4.7422051429748535e-03</internalNodes>
          <leafValues>
            3.2670608162879944e-01 -1.2356412410736084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -4.9274088814854622e-04</internalNodes>
          <leafValues>
            1.0541595518589020e-01 -2.6531171798706055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -1.8396697938442230e-02</internalNodes>
          <leafValues>
            -3.5843440890312195e-01 8.8669270277023315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 -2.4596910225227475e-04</internalNodes>
          <leafValues>
            -3.1661725044250488e-01 5.4122477769851685e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 2.4433134123682976e-02</internalNodes>
          <leafValues>
            6.9711007177829742e-02 -3.6345756053924561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -3.8099486380815506e-02</internalNodes>
          <leafValues>
            2.4597831070423126e-01 -1.0345198214054108e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 2.5683272629976273e-02</internalNodes>
          <leafValues>
            -1.1917789280414581e-01 2.2775572538375854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 1.2418397818692029e-04</internalNodes>
          <leafValues>
            1.0992686450481415e-01 -2.9082179069519043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 5.1140696741640568e-03</internalNodes>
          <leafValues>
            -1.0487395524978638e-01 2.5801154971122742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 1.6008937964215875e-03</internalNodes>
          <leafValues>
            8.9365787804126740e-02 -3.2260435819625854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -9.5137127209454775e-04</internalNodes>
          <leafValues>
            1.5809863805770874e-01 -1.2424017488956451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -4.4672070071101189e-03</internalNodes>
          <leafValues>
            2.4083341658115387e-01 -6.9343835115432739e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 5.2494782721623778e-04</internalNodes>
          <leafValues>
            5.3625449538230896e-02 -3.3336102962493896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -9.3841936904937029e-04</internalNodes>
          <leafValues>
            -3.0020710825920105e-01 5.9478640556335449e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -8.1968749873340130e-04</internalNodes>
          <leafValues>
            9.3348920345306396e-02 -1.8279382586479187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 3.6279078572988510e-02</internalNodes>
          <leafValues>
            -1.1398755013942719e-01 1.7053793370723724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -4.9327281303703785e-03</internalNodes>
          <leafValues>
            1.6238752007484436e-01 -1.3883996009826660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 3.8606994785368443e-03</internalNodes>
          <leafValues>
            -7.7380716800689697e-02 2.1901720762252808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 1.4337555330712348e-04</internalNodes>
          <leafValues>
            6.3670784235000610e-02 -2.5227397680282593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -5.6514334678649902e-01</internalNodes>
          <leafValues>
            5.0025057792663574e-01 -3.4782603383064270e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 -4.4218413531780243e-03</internalNodes>
          <leafValues>
            -5.4693812131881714e-01 3.3899687230587006e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 7.0585906505584717e-03</internalNodes>
          <leafValues>
            -6.1650086194276810e-02 2.9097345471382141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 -3.6380896344780922e-03</internalNodes>
          <leafValues>
            1.7399898171424866e-01 -9.0251162648200989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 2.1970781963318586e-03</internalNodes>
          <leafValues>
            -7.3556177318096161e-02 2.0842486619949341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -4.9377911636838689e-05</internalNodes>
          <leafValues>
            9.2116907238960266e-02 -1.6478827595710754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -7.2582745924592018e-03</internalNodes>
          <leafValues>
            -4.2523214221000671e-01 4.3602302670478821e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 -5.1414221525192261e-03</internalNodes>
          <leafValues>
            -5.4314726591110229e-01 2.5510402396321297e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 1.4260335592553020e-03</internalNodes>
          <leafValues>
            -9.0222805738449097e-02 1.9147519767284393e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 3.1291958875954151e-03</internalNodes>
          <leafValues>
            -1.2244077026844025e-01 1.3288305699825287e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -5.9328982606530190e-03</internalNodes>
          <leafValues>
            -4.9281224608421326e-01 3.2580770552158356e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 2.6968386024236679e-02</internalNodes>
          <leafValues>
            5.0370458513498306e-02 -3.0022513866424561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 2.4595461785793304e-02</internalNodes>
          <leafValues>
            -1.2313588708639145e-01 1.2517955899238586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -1.0955858975648880e-01</internalNodes>
          <leafValues>
            2.1192544698715210e-01 -7.7667385339736938e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 7.9905927181243896e-02</internalNodes>
          <leafValues>
            4.7468788921833038e-02 -3.6546698212623596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 1.8059734720736742e-03</internalNodes>
          <leafValues>
            -1.0352817922830582e-01 1.5919253230094910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 -2.7652345597743988e-03</internalNodes>
          <leafValues>
            2.0713774859905243e-01 -7.9767405986785889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -2.1492615342140198e-03</internalNodes>
          <leafValues>
            -2.3575407266616821e-01 6.6290825605392456e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -8.9327828027307987e-04</internalNodes>
          <leafValues>
            1.2562769651412964e-01 -1.2489721179008484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 4.9742028117179871e-02</internalNodes>
          <leafValues>
            3.1105136498808861e-02 -5.0751835107803345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -1.0295457392930984e-01</internalNodes>
          <leafValues>
            -4.6817129850387573e-01 2.6084717363119125e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -1.7014980316162109e-02</internalNodes>
          <leafValues>
            -5.3683054447174072e-01 2.2926712408661842e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -1.0376753285527229e-02</internalNodes>
          <leafValues>
            1.9616878032684326e-01 -7.5722150504589081e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 1.9900475163012743e-03</internalNodes>
          <leafValues>
            -1.4950467646121979e-01 1.1442290991544724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -6.3297003507614136e-03</internalNodes>
          <leafValues>
            -4.6738678216934204e-01 2.7517830953001976e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 -3.5763764753937721e-03</internalNodes>
          <leafValues>
            1.8484809994697571e-01 -7.8751675784587860e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 4.8707937821745872e-03</internalNodes>
          <leafValues>
            -9.5297157764434814e-02 1.7356763780117035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -3.1068138778209686e-03</internalNodes>
          <leafValues>
            -2.7985307574272156e-01 4.8571635037660599e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -8.0164093524217606e-03</internalNodes>
          <leafValues>
            1.5755414962768555e-01 -9.2691294848918915e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 5.8668055571615696e-03</internalNodes>
          <leafValues>
            -8.1911399960517883e-02 2.1270655095577240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 -4.0762502700090408e-02</internalNodes>
          <leafValues>
            -8.7870419025421143e-01 1.8284378573298454e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 1.8989916425198317e-03</internalNodes>
          <leafValues>
            4.8346646130084991e-02 -2.5206479430198669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -1.2966887094080448e-02</internalNodes>
          <leafValues>
            -5.2888309955596924e-01 2.3666737601161003e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -7.9749373253434896e-04</internalNodes>
          <leafValues>
            1.1229221522808075e-01 -1.1424268782138824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -2.0874156325589865e-04</internalNodes>
          <leafValues>
            9.9503882229328156e-02 -1.7692451179027557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -3.6706888675689697e-01</internalNodes>
          <leafValues>
            4.0527278184890747e-01 -3.7686217576265335e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -2.4026142433285713e-02</internalNodes>
          <leafValues>
            -6.8550944328308105e-01 2.0577061921358109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -3.3946114126592875e-03</internalNodes>
          <leafValues>
            2.0500588417053223e-01 -6.5618894994258881e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 1.9607663154602051e-01</internalNodes>
          <leafValues>
            -2.9767382889986038e-02 4.3622934818267822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 -8.0057456216309220e-05</internalNodes>
          <leafValues>
            1.0823030024766922e-01 -1.3726140558719635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 9.9816836882382631e-04</internalNodes>
          <leafValues>
            -9.0763539075851440e-02 1.5077731013298035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -7.4304863810539246e-03</internalNodes>
          <leafValues>
            -4.1828569769859314e-01 3.0775664374232292e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -5.2427873015403748e-02</internalNodes>
          <leafValues>
            -5.2821183204650879e-01 2.3251578211784363e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 1.5846216119825840e-03</internalNodes>
          <leafValues>
            -8.5820473730564117e-02 1.6406698524951935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -2.7296883054077625e-03</internalNodes>
          <leafValues>
            -8.5127615928649902e-01 1.6676945611834526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 -1.9957496260758489e-04</internalNodes>
          <leafValues>
            -1.9316235184669495e-01 6.6255182027816772e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 1.3921580277383327e-02</internalNodes>
          <leafValues>
            1.7489748075604439e-02 -6.7181962728500366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 1.2339681852608919e-03</internalNodes>
          <leafValues>
            -7.7857092022895813e-02 1.5295855700969696e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -4.1633308865129948e-03</internalNodes>
          <leafValues>
            2.1559789776802063e-01 -9.5957480370998383e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -6.3465073704719543e-02</internalNodes>
          <leafValues>
            -4.5753297209739685e-01 2.9584631323814392e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -1.9924505613744259e-03</internalNodes>
          <leafValues>
            1.2000808864831924e-01 -1.0359924286603928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 -5.4662865586578846e-03</internalNodes>
          <leafValues>
            1.9289697706699371e-01 -6.8978793919086456e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -4.1501879692077637e-02</internalNodes>
          <leafValues>
            -2.4735312163829803e-01 5.2813079208135605e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -4.0218630601884797e-05</internalNodes>
          <leafValues>
            8.5205785930156708e-02 -1.6685621440410614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -2.9155237134546041e-03</internalNodes>
          <leafValues>
            2.2202092409133911e-01 -5.9774659574031830e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -1.2683357344940305e-03</internalNodes>
          <leafValues>
            8.9608095586299896e-02 -1.4399129152297974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 1.7912272363901138e-02</internalNodes>
          <leafValues>
            2.5298587977886200e-02 -4.5866021513938904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -1.3667204976081848e-01</internalNodes>
          <leafValues>
            4.1959598660469055e-01 -3.1650975346565247e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -2.3412580776493996e-04</internalNodes>
          <leafValues>
            -1.7356319725513458e-01 7.4566476047039032e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 2.7622213587164879e-02</internalNodes>
          <leafValues>
            1.5342868864536285e-02 -9.0901815891265869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 -7.9931225627660751e-03</internalNodes>
          <leafValues>
            -3.2119929790496826e-01 3.4390281885862350e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -2.8827466070652008e-02</internalNodes>
          <leafValues>
            4.3483397364616394e-01 -3.0141698196530342e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 2.0965463481843472e-03</internalNodes>
          <leafValues>
            -5.3515125066041946e-02 2.2717660665512085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 -1.1664661578834057e-03</internalNodes>
          <leafValues>
            -3.6850491166114807e-01 3.5758331418037415e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 2.8654806315898895e-02</internalNodes>
          <leafValues>
            1.1501893401145935e-02 -9.1226261854171753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 4.0638567879796028e-03</internalNodes>
          <leafValues>
            -5.6435696780681610e-02 2.2129045426845551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -1.0067598195746541e-03</internalNodes>
          <leafValues>
            1.8220299482345581e-01 -6.4951345324516296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 4.8266346566379070e-03</internalNodes>
          <leafValues>
            2.5043772533535957e-02 -5.0824278593063354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -3.4756574779748917e-02</internalNodes>
          <leafValues>
            1.4034585654735565e-01 -8.5053391754627228e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 -3.9050653576850891e-02</internalNodes>
          <leafValues>
            -8.1219977140426636e-01 1.2413498945534229e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -7.3541165329515934e-04</internalNodes>
          <leafValues>
            1.5411184728145599e-01 -7.4765577912330627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 4.9989894032478333e-03</internalNodes>
          <leafValues>
            2.3450402542948723e-02 -4.7748145461082458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 2.4314124137163162e-02</internalNodes>
          <leafValues>
            -4.4868603348731995e-02 2.6415297389030457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 2.2894921712577343e-03</internalNodes>
          <leafValues>
            4.2373072355985641e-02 -3.2806035876274109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 6.4162407070398331e-03</internalNodes>
          <leafValues>
            -1.0519962757825851e-01 1.1252669245004654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 1.1994510143995285e-01</internalNodes>
          <leafValues>
            -2.9448924586176872e-02 4.5119875669479370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 4.4467728585004807e-03</internalNodes>
          <leafValues>
            5.2855782210826874e-02 -2.4751694500446320e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1982653848826885e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 578 -1.0631735622882843e-01</internalNodes>
          <leafValues>
            3.6411502957344055e-01 -1.6253842413425446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -7.0121446624398232e-03</internalNodes>
          <leafValues>
            2.4605461955070496e-01 -1.4570058882236481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 2.7121305465698242e-03</internalNodes>
          <leafValues>
            -1.2092306464910507e-01 2.7054360508918762e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -2.3232914507389069e-02</internalNodes>
          <leafValues>
            -3.5534870624542236e-01 5.2959568798542023e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 -4.7468720003962517e-03</internalNodes>
          <leafValues>
            2.5324603915214539e-01 -1.0532653331756592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -1.0915506572928280e-04</internalNodes>
          <leafValues>
            6.5147906541824341e-02 -3.3063852787017822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -5.3923036903142929e-03</internalNodes>
          <leafValues>
            -5.8978480100631714e-01 2.2477772086858749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 -1.8677897751331329e-02</internalNodes>
          <leafValues>
            2.4766869843006134e-01 -7.0610672235488892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 1.6531854867935181e-02</internalNodes>
          <leafValues>
            9.7370252013206482e-02 -2.6551565527915955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -7.6614902354776859e-04</internalNodes>
          <leafValues>
            -4.2832529544830322e-01 8.0190133303403854e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 3.9005388971418142e-03</internalNodes>
          <leafValues>
            -6.7102156579494476e-02 2.4209982156753540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -1.2188488617539406e-02</internalNodes>
          <leafValues>
            -2.3037041723728180e-01 9.8076187074184418e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 -5.4250180255621672e-05</internalNodes>
          <leafValues>
            6.4275279641151428e-02 -2.4787937104701996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 -5.7221669703722000e-03</internalNodes>
          <leafValues>
            -2.3979163169860840e-01 8.5888981819152832e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 2.4348762817680836e-03</internalNodes>
          <leafValues>
            -1.1392436176538467e-01 1.5955395996570587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 9.6066193655133247e-03</internalNodes>
          <leafValues>
            -9.3714520335197449e-02 1.8547981977462769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -5.5095599964261055e-04</internalNodes>
          <leafValues>
            -1.7815828323364258e-01 9.1323494911193848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -3.1376208644360304e-03</internalNodes>
          <leafValues>
            1.5353310108184814e-01 -1.2069629132747650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -3.8540019886568189e-04</internalNodes>
          <leafValues>
            1.7806370556354523e-01 -1.0061363130807877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 8.3530964329838753e-03</internalNodes>
          <leafValues>
            8.0875091254711151e-02 -2.1620318293571472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -7.4768358899746090e-05</internalNodes>
          <leafValues>
            6.9001898169517517e-02 -2.3137831687927246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 -1.0453703999519348e-01</internalNodes>
          <leafValues>
            -8.2373672723770142e-01 1.4340081252157688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 -1.5382906794548035e-01</internalNodes>
          <leafValues>
            2.3003108799457550e-01 -6.6465936601161957e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -4.0606390684843063e-02</internalNodes>
          <leafValues>
            -3.8822141289710999e-01 4.2531382292509079e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 5.1389676518738270e-03</internalNodes>
          <leafValues>
            -6.9641701877117157e-02 2.0760491490364075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 2.8242389671504498e-03</internalNodes>
          <leafValues>
            5.1054462790489197e-02 -3.1492295861244202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 7.0485700853168964e-03</internalNodes>
          <leafValues>
            2.7187906205654144e-02 -4.3963652849197388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 5.4878793656826019e-02</internalNodes>
          <leafValues>
            3.2140564173460007e-02 -3.9002236723899841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 1.7965221777558327e-03</internalNodes>
          <leafValues>
            -9.4649821519851685e-02 1.8264137208461761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -1.7952472262550145e-04</internalNodes>
          <leafValues>
            -2.1555231511592865e-01 6.6116929054260254e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -3.5151415504515171e-03</internalNodes>
          <leafValues>
            -4.8048192262649536e-01 2.7160737663507462e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -2.2236062213778496e-03</internalNodes>
          <leafValues>
            2.1992631256580353e-01 -6.1092693358659744e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 4.4211540371179581e-03</internalNodes>
          <leafValues>
            -1.2289106100797653e-01 1.0783919692039490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 1.4793663285672665e-03</internalNodes>
          <leafValues>
            -7.5597018003463745e-02 1.7480514943599701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -1.0323857888579369e-02</internalNodes>
          <leafValues>
            -6.2202835083007812e-01 2.7610832825303078e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 -6.0722772032022476e-03</internalNodes>
          <leafValues>
            1.6232508420944214e-01 -8.4645166993141174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -3.2026857137680054e-01</internalNodes>
          <leafValues>
            2.7591770887374878e-01 -5.0691127777099609e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -6.9038860965520144e-04</internalNodes>
          <leafValues>
            1.0543371737003326e-01 -1.4453266561031342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 7.4468761682510376e-02</internalNodes>
          <leafValues>
            -9.3684859573841095e-02 1.5467545390129089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -5.5318768136203289e-04</internalNodes>
          <leafValues>
            1.0236155241727829e-01 -1.7746195197105408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -6.2618839740753174e-01</internalNodes>
          <leafValues>
            3.7094768881797791e-01 -3.6204252392053604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -2.5987421395257115e-04</internalNodes>
          <leafValues>
            8.6739361286163330e-02 -1.8600721657276154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 -1.0170951485633850e-02</internalNodes>
          <leafValues>
            1.5025469660758972e-01 -9.2704497277736664e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -2.2607890423387289e-03</internalNodes>
          <leafValues>
            1.6089473664760590e-01 -8.3777263760566711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 3.8718809373676777e-03</internalNodes>
          <leafValues>
            2.6037400588393211e-02 -5.1293903589248657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 3.1328991055488586e-02</internalNodes>
          <leafValues>
            -3.4189824014902115e-02 4.1239008307456970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 1.3205248396843672e-03</internalNodes>
          <leafValues>
            4.3266981840133667e-02 -3.3423203229904175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 1.0903490707278252e-02</internalNodes>
          <leafValues>
            -6.8692259490489960e-02 2.0502504706382751e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -1.9459453225135803e-01</internalNodes>
          <leafValues>
            1.8074561655521393e-01 -6.4670488238334656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 1.2331958860158920e-03</internalNodes>
          <leafValues>
            -1.1646693944931030e-01 1.2798744440078735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 7.2380299679934978e-03</internalNodes>
          <leafValues>
            -7.0484049618244171e-02 1.8675343692302704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 -2.0709360018372536e-02</internalNodes>
          <leafValues>
            1.7841602861881256e-01 -7.2308957576751709e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 2.1866932511329651e-03</internalNodes>
          <leafValues>
            -1.0871304571628571e-01 1.3619586825370789e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -1.7087945889215916e-04</internalNodes>
          <leafValues>
            -1.7203643918037415e-01 7.6027892529964447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -2.7951181400567293e-03</internalNodes>
          <leafValues>
            1.2804126739501953e-01 -9.6801273524761200e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -1.9895493984222412e-02</internalNodes>
          <leafValues>
            -1.2158259004354477e-01 1.0960730910301208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -4.2915097437798977e-03</internalNodes>
          <leafValues>
            1.2402619421482086e-01 -1.1728918552398682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 5.1796082407236099e-03</internalNodes>
          <leafValues>
            3.3076621592044830e-02 -3.8066852092742920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -1.2771635316312313e-02</internalNodes>
          <leafValues>
            2.6944899559020996e-01 -4.4700320810079575e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -2.5010150857269764e-03</internalNodes>
          <leafValues>
            1.2078360468149185e-01 -1.0055706650018692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 -1.5805384609848261e-03</internalNodes>
          <leafValues>
            1.2698392570018768e-01 -1.0917223989963531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 3.2140992581844330e-02</internalNodes>
          <leafValues>
            -3.3947415649890900e-02 5.1509398221969604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -5.0477473996579647e-03</internalNodes>
          <leafValues>
            1.8821887671947479e-01 -6.1081662774085999e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -1.5118625760078430e-01</internalNodes>
          <leafValues>
            -6.0314363241195679e-01 2.1890895441174507e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 2.7018213272094727e-01</internalNodes>
          <leafValues>
            2.3338772356510162e-02 -4.6240946650505066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -6.2027957756072283e-04</internalNodes>
          <leafValues>
            1.0464558005332947e-01 -1.3358838856220245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 5.4661646485328674e-02</internalNodes>
          <leafValues>
            -3.9486415684223175e-02 3.4536057710647583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 -2.5171402376145124e-04</internalNodes>
          <leafValues>
            -1.7639602720737457e-01 6.7930296063423157e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -1.2384864967316389e-03</internalNodes>
          <leafValues>
            1.5178687870502472e-01 -8.0149941146373749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 4.1059628129005432e-03</internalNodes>
          <leafValues>
            -6.4898177981376648e-02 2.0317985117435455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -6.2457948923110962e-02</internalNodes>
          <leafValues>
            -6.7426860332489014e-01 1.6823999583721161e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 3.8516327738761902e-02</internalNodes>
          <leafValues>
            2.4480184540152550e-02 -4.1791212558746338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 -6.5230362117290497e-02</internalNodes>
          <leafValues>
            -6.6175907850265503e-01 1.4984381385147572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -2.1057955920696259e-02</internalNodes>
          <leafValues>
            -6.4536303281784058e-01 1.4140952378511429e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -3.8353806734085083e-01</internalNodes>
          <leafValues>
            4.1933435201644897e-01 -2.6951253414154053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -7.2584882378578186e-02</internalNodes>
          <leafValues>
            -6.0324889421463013e-01 1.8862048164010048e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 8.8688789401203394e-04</internalNodes>
          <leafValues>
            -1.2467275559902191e-01 9.3766137957572937e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -9.4779152423143387e-03</internalNodes>
          <leafValues>
            -2.7695819735527039e-01 4.1280232369899750e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 1.1456307023763657e-02</internalNodes>
          <leafValues>
            1.6075553372502327e-02 -6.4866006374359131e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -1.9017492377315648e-05</internalNodes>
          <leafValues>
            7.8664124011993408e-02 -1.3860847055912018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -7.8019360080361366e-03</internalNodes>
          <leafValues>
            1.7854395508766174e-01 -6.1678353697061539e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 2.6642582379281521e-03</internalNodes>
          <leafValues>
            -8.7730146944522858e-02 2.0145614445209503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 5.9498451650142670e-02</internalNodes>
          <leafValues>
            2.4253215640783310e-02 -4.6897333860397339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -6.6889445297420025e-03</internalNodes>
          <leafValues>
            1.4949768781661987e-01 -7.5208045542240143e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 2.8164903633296490e-03</internalNodes>
          <leafValues>
            -6.4111843705177307e-02 1.7423783242702484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -4.0011471137404442e-03</internalNodes>
          <leafValues>
            1.6181476414203644e-01 -6.9475784897804260e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -4.9829706549644470e-03</internalNodes>
          <leafValues>
            -7.2638577222824097e-01 1.4801669865846634e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 -7.5452020391821861e-03</internalNodes>
          <leafValues>
            -5.2622288465499878e-01 1.7640437930822372e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 1.2268947903066874e-03</internalNodes>
          <leafValues>
            -9.9497705698013306e-02 1.0407907515764236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -1.8868497572839260e-03</internalNodes>
          <leafValues>
            9.4599336385726929e-02 -1.1404833942651749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 1.3533377088606358e-02</internalNodes>
          <leafValues>
            -4.6140231192111969e-02 2.7247801423072815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -1.3341556768864393e-04</internalNodes>
          <leafValues>
            1.2246824800968170e-01 -1.0452582687139511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 4.4790501124225557e-04</internalNodes>
          <leafValues>
            5.1046986132860184e-02 -2.3003132641315460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1.8869600899051875e-04</internalNodes>
          <leafValues>
            -1.7871838808059692e-01 8.2397498190402985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 1.7015377525240183e-03</internalNodes>
          <leafValues>
            -4.0544424206018448e-02 3.0067658424377441e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -1.4366449788212776e-02</internalNodes>
          <leafValues>
            -5.3544145822525024e-01 2.0961808040738106e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 1.7785795032978058e-02</internalNodes>
          <leafValues>
            -5.5855005979537964e-02 2.0920953154563904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -1.9614639313658699e-05</internalNodes>
          <leafValues>
            6.7333832383155823e-02 -1.5329211950302124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 5.0557544454932213e-04</internalNodes>
          <leafValues>
            -7.9409658908843994e-02 1.3984705507755280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 1.5650023706257343e-03</internalNodes>
          <leafValues>
            -5.6059937924146652e-02 2.2484332323074341e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2623866098001599e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 670 7.3553626425564289e-03</internalNodes>
          <leafValues>
            -1.4528462290763855e-01 4.0425533056259155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 -7.9080769792199135e-03</internalNodes>
          <leafValues>
            2.3607304692268372e-01 -1.3499039411544800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 6.4121012110263109e-04</internalNodes>
          <leafValues>
            -1.0650126636028290e-01 2.4639470875263214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -4.3721491098403931e-01</internalNodes>
          <leafValues>
            4.4530040025711060e-01 -7.1778483688831329e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -1.4026926830410957e-02</internalNodes>
          <leafValues>
            -3.2772594690322876e-01 6.7578598856925964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 -7.2334811557084322e-04</internalNodes>
          <leafValues>
            -3.2663565874099731e-01 8.9848853647708893e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -2.1137705445289612e-01</internalNodes>
          <leafValues>
            2.8712344169616699e-01 -7.4967548251152039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -1.8576533766463399e-03</internalNodes>
          <leafValues>
            1.2402527034282684e-01 -1.6144098341464996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -5.5055960547178984e-04</internalNodes>
          <leafValues>
            9.4851016998291016e-02 -2.3183751106262207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 -1.2958992738276720e-03</internalNodes>
          <leafValues>
            -2.0901301503181458e-01 8.6899228394031525e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -7.2669154033064842e-03</internalNodes>
          <leafValues>
            2.8316032886505127e-01 -8.0985844135284424e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 -3.5657016560435295e-03</internalNodes>
          <leafValues>
            1.5428499877452850e-01 -1.2057611346244812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -4.5242868363857269e-03</internalNodes>
          <leafValues>
            -3.7645727396011353e-01 2.8267847374081612e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -2.3703931365162134e-03</internalNodes>
          <leafValues>
            -2.2208975255489349e-01 6.5072916448116302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -4.3188835843466222e-04</internalNodes>
          <leafValues>
            -2.4493336677551270e-01 5.0775814801454544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -4.2486106976866722e-03</internalNodes>
          <leafValues>
            1.6840344667434692e-01 -7.9693116247653961e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 7.2904629632830620e-03</internalNodes>
          <leafValues>
            -6.0936134308576584e-02 2.3744262754917145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -5.7776853442192078e-02</internalNodes>
          <leafValues>
            -2.6577827334403992e-01 5.5112872272729874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -1.0981925297528505e-03</internalNodes>
          <leafValues>
            1.0042640566825867e-01 -1.4561097323894501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -4.3069585226476192e-03</internalNodes>
          <leafValues>
            1.4952839910984039e-01 -9.8775163292884827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -7.4516207678243518e-04</internalNodes>
          <leafValues>
            6.8542003631591797e-02 -2.1043241024017334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -1.1872835457324982e-02</internalNodes>
          <leafValues>
            -1.2143782526254654e-01 1.3349784910678864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -4.6030655503273010e-03</internalNodes>
          <leafValues>
            1.6050752997398376e-01 -1.0089629143476486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 2.4351165629923344e-03</internalNodes>
          <leafValues>
            -6.8591833114624023e-02 2.8056916594505310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 -1.9512533908709884e-03</internalNodes>
          <leafValues>
            1.4723208546638489e-01 -9.0142093598842621e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 1.0456048883497715e-02</internalNodes>
          <leafValues>
            2.9853403568267822e-02 -5.7210963964462280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 2.3345652967691422e-02</internalNodes>
          <leafValues>
            3.7461996078491211e-02 -3.3748427033424377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 5.8635298162698746e-02</internalNodes>
          <leafValues>
            2.1244877949357033e-02 -5.7720923423767090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -1.8383989110589027e-02</internalNodes>
          <leafValues>
            1.4720436930656433e-01 -1.0408956557512283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 4.2918249964714050e-03</internalNodes>
          <leafValues>
            -7.8649029135704041e-02 1.9080832600593567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -7.1030661463737488e-02</internalNodes>
          <leafValues>
            -6.2246996164321899e-01 2.3358359932899475e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 8.1237643957138062e-02</internalNodes>
          <leafValues>
            2.4422332644462585e-02 -4.7240939736366272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -2.6348247192800045e-03</internalNodes>
          <leafValues>
            1.2874843180179596e-01 -1.0311897099018097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 -1.9171029634890147e-05</internalNodes>
          <leafValues>
            8.5542872548103333e-02 -1.4744666218757629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -2.2595010523218662e-04</internalNodes>
          <leafValues>
            1.0240344703197479e-01 -1.5271438658237457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 2.7420585975050926e-03</internalNodes>
          <leafValues>
            -1.0476589202880859e-01 1.3592961430549622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 3.7410496734082699e-03</internalNodes>
          <leafValues>
            -7.0679418742656708e-02 1.8961155414581299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 2.4165781214833260e-02</internalNodes>
          <leafValues>
            2.7209810912609100e-02 -4.9732026457786560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -4.3559763580560684e-03</internalNodes>
          <leafValues>
            2.4515755474567413e-01 -5.5203571915626526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -3.2751954859122634e-04</internalNodes>
          <leafValues>
            -2.2037222981452942e-01 6.1972301453351974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 2.6952908374369144e-03</internalNodes>
          <leafValues>
            3.4757200628519058e-02 -3.5512474179267883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 2.1813295781612396e-01</internalNodes>
          <leafValues>
            1.9338486716151237e-02 -5.9160310029983521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -3.5247248597443104e-03</internalNodes>
          <leafValues>
            1.6240064799785614e-01 -8.1243798136711121e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 2.0299146417528391e-03</internalNodes>
          <leafValues>
            3.7612613290548325e-02 -3.3025991916656494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 8.6164899403229356e-04</internalNodes>
          <leafValues>
            -6.5505869686603546e-02 1.8781016767024994e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -6.8907141685485840e-03</internalNodes>
          <leafValues>
            1.4109924435615540e-01 -1.0249592363834381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -1.5514640137553215e-02</internalNodes>
          <leafValues>
            2.0868743956089020e-01 -6.2603414058685303e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -1.0039646178483963e-02</internalNodes>
          <leafValues>
            -1.9493807852268219e-01 7.4400112032890320e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 -4.2198294401168823e-01</internalNodes>
          <leafValues>
            4.2193633317947388e-01 -3.3174712210893631e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -2.8187427669763565e-02</internalNodes>
          <leafValues>
            -6.4766597747802734e-01 2.0399551838636398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -2.4273674935102463e-02</internalNodes>
          <leafValues>
            -5.5627381801605225e-01 1.5861535444855690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 -3.2384365797042847e-02</internalNodes>
          <leafValues>
            -4.6456089615821838e-01 2.1473100408911705e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -8.9693767949938774e-04</internalNodes>
          <leafValues>
            -2.7614364027976990e-01 3.6324869841337204e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 8.6610537255182862e-04</internalNodes>
          <leafValues>
            -6.6820375621318817e-02 1.5492069721221924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -2.5400237645953894e-03</internalNodes>
          <leafValues>
            1.3024674355983734e-01 -1.0411982983350754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -7.1292417123913765e-04</internalNodes>
          <leafValues>
            1.5053158998489380e-01 -9.2847749590873718e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 1.3067114353179932e-01</internalNodes>
          <leafValues>
            4.5411769300699234e-02 -2.6018002629280090e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -5.3222291171550751e-03</internalNodes>
          <leafValues>
            -3.8578173518180847e-01 2.4614287540316582e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -5.1656635478138924e-03</internalNodes>
          <leafValues>
            1.6973905265331268e-01 -6.2112692743539810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -2.5044745416380465e-04</internalNodes>
          <leafValues>
            9.4234675168991089e-02 -1.2213642895221710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 8.5322428494691849e-03</internalNodes>
          <leafValues>
            -8.9554294943809509e-02 1.3286605477333069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 3.0427759885787964e-01</internalNodes>
          <leafValues>
            -4.2887713760137558e-02 2.9981833696365356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 3.6633573472499847e-03</internalNodes>
          <leafValues>
            -9.3538537621498108e-02 1.2432339042425156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 3.8161523640155792e-02</internalNodes>
          <leafValues>
            -4.2564760893583298e-02 3.4686532616615295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 4.5502902939915657e-03</internalNodes>
          <leafValues>
            -8.1290379166603088e-02 1.5413048863410950e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 1.8354910425841808e-03</internalNodes>
          <leafValues>
            -8.3771154284477234e-02 1.3962653279304504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -2.8313496150076389e-03</internalNodes>
          <leafValues>
            -3.8321304321289062e-01 2.9789034277200699e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 2.0210690796375275e-02</internalNodes>
          <leafValues>
            -6.0053326189517975e-02 2.1439866721630096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -2.1971790120005608e-03</internalNodes>
          <leafValues>
            -3.8247528672218323e-01 2.8204021975398064e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 4.6657528728246689e-03</internalNodes>
          <leafValues>
            -5.8938119560480118e-02 1.7838715016841888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -1.2905930634588003e-03</internalNodes>
          <leafValues>
            -2.5935903191566467e-01 4.4558174908161163e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -3.2316143624484539e-03</internalNodes>
          <leafValues>
            2.7951774001121521e-01 -3.9145410060882568e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 2.1417101379483938e-03</internalNodes>
          <leafValues>
            4.2490720748901367e-02 -2.4400061368942261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 1.1672057211399078e-02</internalNodes>
          <leafValues>
            -5.0713483244180679e-02 2.0290398597717285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 -1.5274388715624809e-04</internalNodes>
          <leafValues>
            -1.3389645516872406e-01 7.6025724411010742e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 -5.7598826970206574e-05</internalNodes>
          <leafValues>
            4.8973903059959412e-02 -2.0033459365367889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 1.9784276373684406e-03</internalNodes>
          <leafValues>
            -5.3075123578310013e-02 2.1981179714202881e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -5.4161511361598969e-03</internalNodes>
          <leafValues>
            -1.8867748975753784e-01 6.0077216476202011e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 -7.4028782546520233e-04</internalNodes>
          <leafValues>
            1.1994528025388718e-01 -9.8473250865936279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -1.6969161151791923e-05</internalNodes>
          <leafValues>
            7.8523866832256317e-02 -1.8809711933135986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 5.8403855655342340e-04</internalNodes>
          <leafValues>
            -8.1179492175579071e-02 1.4636169373989105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -1.6314338892698288e-02</internalNodes>
          <leafValues>
            1.3310739398002625e-01 -8.6454100906848907e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 1.0317666828632355e-01</internalNodes>
          <leafValues>
            2.4346966296434402e-02 -4.6064847707748413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 8.1477686762809753e-03</internalNodes>
          <leafValues>
            2.8577964752912521e-02 -3.3328989148139954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 5.9058710932731628e-02</internalNodes>
          <leafValues>
            1.6332058236002922e-02 -6.3325417041778564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 9.4012439250946045e-02</internalNodes>
          <leafValues>
            -5.7751055806875229e-02 2.3831035196781158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 9.6136033535003662e-03</internalNodes>
          <leafValues>
            -5.0486166030168533e-02 2.0507125556468964e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 8.5195787250995636e-03</internalNodes>
          <leafValues>
            1.3619210571050644e-02 -7.5995635986328125e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -4.8403009772300720e-02</internalNodes>
          <leafValues>
            -2.6070129871368408e-01 3.1680427491664886e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 1.2462217807769775e+00</internalNodes>
          <leafValues>
            -2.6411622762680054e-02 3.9861455559730530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 2.0134055987000465e-02</internalNodes>
          <leafValues>
            2.2811006754636765e-02 -5.2189844846725464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 -8.1357900053262711e-03</internalNodes>
          <leafValues>
            1.7593587934970856e-01 -5.4818365722894669e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 1.4300390612334013e-03</internalNodes>
          <leafValues>
            -7.5495399534702301e-02 1.7347104847431183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -1.6862962394952774e-02</internalNodes>
          <leafValues>
            -4.9103417992591858e-01 2.2475853562355042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -1.6161274106707424e-04</internalNodes>
          <leafValues>
            -1.3373081386089325e-01 7.0729680359363556e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -1.1539098341017962e-03</internalNodes>
          <leafValues>
            1.6656965017318726e-01 -5.5676255375146866e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -1.1725895106792450e-02</internalNodes>
          <leafValues>
            -3.2433775067329407e-01 2.9960403218865395e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 1.4382150955498219e-02</internalNodes>
          <leafValues>
            1.1218898929655552e-02 -6.8292450904846191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -2.5214456021785736e-02</internalNodes>
          <leafValues>
            -6.1174291372299194e-01 1.2327792122960091e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -7.6028816401958466e-03</internalNodes>
          <leafValues>
            3.2071515917778015e-01 -3.0969165265560150e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1759467497467995e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 761 8.5988966748118401e-03</internalNodes>
          <leafValues>
            -1.9238558411598206e-01 3.1025472283363342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 -1.5124913305044174e-02</internalNodes>
          <leafValues>
            2.0562446117401123e-01 -1.7856901884078979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 -3.7566755781881511e-04</internalNodes>
          <leafValues>
            2.1400421857833862e-01 -1.3712048530578613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -1.1834676377475262e-02</internalNodes>
          <leafValues>
            8.3755537867546082e-02 -1.9568105041980743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -3.0790200456976891e-02</internalNodes>
          <leafValues>
            -3.2667925953865051e-01 6.9583050906658173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 4.6442478196695447e-04</internalNodes>
          <leafValues>
            6.5329112112522125e-02 -3.0989369750022888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -1.9444281861069612e-05</internalNodes>
          <leafValues>
            7.8989408910274506e-02 -1.9645565748214722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 4.2572384700179100e-03</internalNodes>
          <leafValues>
            -6.8843185901641846e-02 2.0967672765254974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -5.0867047160863876e-02</internalNodes>
          <leafValues>
            -3.8970375061035156e-01 2.3882001638412476e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -1.2585563585162163e-02</internalNodes>
          <leafValues>
            -2.3939944803714752e-01 7.0707432925701141e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 -1.9740536808967590e-02</internalNodes>
          <leafValues>
            1.2075936049222946e-01 -1.2509363889694214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -4.8044623690657318e-04</internalNodes>
          <leafValues>
            -2.3245376348495483e-01 6.6048167645931244e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -5.9491616487503052e-01</internalNodes>
          <leafValues>
            4.9182665348052979e-01 -3.4549184143543243e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 -4.2485599406063557e-03</internalNodes>
          <leafValues>
            1.4642465114593506e-01 -9.3808621168136597e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 2.0975363440811634e-03</internalNodes>
          <leafValues>
            5.1064331084489822e-02 -2.6658833026885986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -8.5398415103554726e-04</internalNodes>
          <leafValues>
            6.9759204983711243e-02 -2.1696299314498901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -2.0625651814043522e-03</internalNodes>
          <leafValues>
            1.2844026088714600e-01 -1.3138587772846222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -2.2481440100818872e-04</internalNodes>
          <leafValues>
            9.0985864400863647e-02 -1.8795675039291382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 2.6882099919021130e-03</internalNodes>
          <leafValues>
            -7.8050859272480011e-02 2.2995975613594055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 -2.8514526784420013e-02</internalNodes>
          <leafValues>
            -8.0508834123611450e-01 2.2759946063160896e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 3.4520082175731659e-02</internalNodes>
          <leafValues>
            3.0463898554444313e-02 -3.8475838303565979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 1.5658242627978325e-02</internalNodes>
          <leafValues>
            -1.1574473232030869e-01 1.3230083882808685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -1.8423171713948250e-02</internalNodes>
          <leafValues>
            -4.5805808901786804e-01 2.7280880138278008e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 5.7718520984053612e-03</internalNodes>
          <leafValues>
            6.0868591070175171e-02 -1.9816036522388458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 -5.5604586377739906e-03</internalNodes>
          <leafValues>
            2.9187321662902832e-01 -5.4159462451934814e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -8.5897129029035568e-03</internalNodes>
          <leafValues>
            -2.1359629929065704e-01 5.8477755635976791e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -3.4949341788887978e-03</internalNodes>
          <leafValues>
            1.3638547062873840e-01 -1.0420644283294678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 1.2515190988779068e-02</internalNodes>
          <leafValues>
            -5.4194588214159012e-02 3.2023525238037109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 -1.7853995086625218e-04</internalNodes>
          <leafValues>
            -1.5631031990051270e-01 7.3451414704322815e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 4.5253532007336617e-03</internalNodes>
          <leafValues>
            -6.9995820522308350e-02 1.8418942391872406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 -7.3211312294006348e-02</internalNodes>
          <leafValues>
            1.4402821660041809e-01 -8.4988325834274292e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 6.1057880520820618e-04</internalNodes>
          <leafValues>
            -1.1723966896533966e-01 1.0965710133314133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 -5.5703663825988770e-01</internalNodes>
          <leafValues>
            4.6597334742546082e-01 -2.8774861246347427e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -2.1517122513614595e-04</internalNodes>
          <leafValues>
            8.4922201931476593e-02 -1.4361758530139923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 -7.9404143616557121e-03</internalNodes>
          <leafValues>
            -1.9985121488571167e-01 6.3929006457328796e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -1.8871633074013516e-05</internalNodes>
          <leafValues>
            1.1094776540994644e-01 -1.3325403630733490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -1.3547652633860707e-03</internalNodes>
          <leafValues>
            1.3588017225265503e-01 -8.4277063608169556e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -2.9556970112025738e-03</internalNodes>
          <leafValues>
            2.0077781379222870e-01 -6.7644499242305756e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -4.8553367378190160e-05</internalNodes>
          <leafValues>
            1.0041277855634689e-01 -1.2516316771507263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 -1.9101111218333244e-02</internalNodes>
          <leafValues>
            3.0474862456321716e-01 -3.3761408179998398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -1.5455733519047499e-03</internalNodes>
          <leafValues>
            -3.1987690925598145e-01 3.3930789679288864e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 5.7295956648886204e-03</internalNodes>
          <leafValues>
            -5.6180875748395920e-02 1.8948303163051605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 -6.8339388817548752e-03</internalNodes>
          <leafValues>
            1.3805256783962250e-01 -7.6730564236640930e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 1.1503193527460098e-02</internalNodes>
          <leafValues>
            -6.3071794807910919e-02 1.8264976143836975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -1.2884828448295593e-01</internalNodes>
          <leafValues>
            -8.3795946836471558e-01 1.0818468406796455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -3.7229754030704498e-02</internalNodes>
          <leafValues>
            1.5749455988407135e-01 -7.2870433330535889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 2.0298879593610764e-02</internalNodes>
          <leafValues>
            -2.8777692466974258e-02 3.7476572394371033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 -1.6003898344933987e-03</internalNodes>
          <leafValues>
            -3.5445588827133179e-01 3.3299166709184647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 3.2671915832906961e-03</internalNodes>
          <leafValues>
            1.6636323183774948e-02 -6.0374218225479126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 1.2340138200670481e-03</internalNodes>
          <leafValues>
            4.2852818965911865e-02 -2.3601625859737396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -2.9367934912443161e-03</internalNodes>
          <leafValues>
            1.7076253890991211e-01 -6.2580473721027374e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 -1.6110767319332808e-05</internalNodes>
          <leafValues>
            7.9045005142688751e-02 -1.2772309780120850e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 2.3099267855286598e-03</internalNodes>
          <leafValues>
            -5.8302391320466995e-02 1.7157015204429626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -2.0138930529356003e-02</internalNodes>
          <leafValues>
            -7.0585769414901733e-01 1.6248220577836037e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 1.1369720101356506e-02</internalNodes>
          <leafValues>
            1.7610736191272736e-02 -4.7359070181846619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 5.0966583192348480e-02</internalNodes>
          <leafValues>
            1.2695153243839741e-02 -7.2947269678115845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 -2.4602629127912223e-04</internalNodes>
          <leafValues>
            -1.5687684714794159e-01 6.1468031257390976e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 8.7566627189517021e-04</internalNodes>
          <leafValues>
            -7.8795723617076874e-02 1.3316132128238678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 5.4542790167033672e-04</internalNodes>
          <leafValues>
            -9.6052378416061401e-02 1.0033323615789413e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -2.6074375957250595e-02</internalNodes>
          <leafValues>
            2.2283920645713806e-01 -4.4357664883136749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 -3.0719009228050709e-03</internalNodes>
          <leafValues>
            -2.7894133329391479e-01 3.4309424459934235e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 -1.4973068237304688e-01</internalNodes>
          <leafValues>
            3.5155379772186279e-01 -2.9561767354607582e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 -3.9917146787047386e-03</internalNodes>
          <leafValues>
            1.2226117402315140e-01 -1.0273121297359467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 1.9208583980798721e-03</internalNodes>
          <leafValues>
            -5.5344067513942719e-02 1.9516661763191223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -1.9625838845968246e-02</internalNodes>
          <leafValues>
            -6.9954311847686768e-01 1.4232829213142395e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 -4.5122029259800911e-03</internalNodes>
          <leafValues>
            1.4875757694244385e-01 -6.8530023097991943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 -1.9314218312501907e-02</internalNodes>
          <leafValues>
            1.5308076143264771e-01 -7.6948314905166626e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 -2.2845577914267778e-03</internalNodes>
          <leafValues>
            1.0558845847845078e-01 -9.7892373800277710e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 7.1136653423309326e-02</internalNodes>
          <leafValues>
            2.7392946183681488e-02 -3.5049423575401306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 -3.6664312938228250e-04</internalNodes>
          <leafValues>
            7.9076834022998810e-02 -1.2567712366580963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 1.9617567304521799e-03</internalNodes>
          <leafValues>
            -6.5933234989643097e-02 1.5694919228553772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 9.9229370243847370e-04</internalNodes>
          <leafValues>
            3.2070133835077286e-02 -3.0852559208869934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 -7.2138711810112000e-02</internalNodes>
          <leafValues>
            -7.5160241127014160e-01 1.1825681664049625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 4.5052284002304077e-01</internalNodes>
          <leafValues>
            8.2976836711168289e-03 -8.2230204343795776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 -5.0063775852322578e-03</internalNodes>
          <leafValues>
            -3.8414493203163147e-01 2.2271592170000076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -3.5350345075130463e-02</internalNodes>
          <leafValues>
            -8.8269430398941040e-01 9.4758616760373116e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -3.5481405211612582e-04</internalNodes>
          <leafValues>
            -1.7573794722557068e-01 5.0154086202383041e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -2.6115402579307556e-03</internalNodes>
          <leafValues>
            1.2338978797197342e-01 -7.3987312614917755e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 2.9599741101264954e-03</internalNodes>
          <leafValues>
            3.2024022191762924e-02 -2.8480112552642822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 1.6402661800384521e-02</internalNodes>
          <leafValues>
            -4.8163734376430511e-02 2.2500863671302795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 -5.1776587963104248e-02</internalNodes>
          <leafValues>
            -4.7521901130676270e-01 2.0189670845866203e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -4.4925305992364883e-03</internalNodes>
          <leafValues>
            -3.6446937918663025e-01 2.2773640230298042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 4.5571951195597649e-03</internalNodes>
          <leafValues>
            -9.1389678418636322e-02 9.8146632313728333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -7.7272357884794474e-05</internalNodes>
          <leafValues>
            9.3614675104618073e-02 -1.2723669409751892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 8.2116305828094482e-02</internalNodes>
          <leafValues>
            3.2503724098205566e-02 -2.7151107788085938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 7.6836271909996867e-04</internalNodes>
          <leafValues>
            -7.5632877647876740e-02 1.1872016638517380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 3.0016433447599411e-03</internalNodes>
          <leafValues>
            2.7407031506299973e-02 -3.2821381092071533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 -1.4377087354660034e-03</internalNodes>
          <leafValues>
            1.5753972530364990e-01 -5.4993197321891785e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -4.4365093111991882e-02</internalNodes>
          <leafValues>
            7.3037034273147583e-01 -1.1639786884188652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 -3.6017112433910370e-03</internalNodes>
          <leafValues>
            -6.6505455970764160e-01 1.6110014170408249e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 4.3852422386407852e-02</internalNodes>
          <leafValues>
            1.4771140180528164e-02 -4.9507853388786316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 -1.5785943716764450e-02</internalNodes>
          <leafValues>
            2.4445095658302307e-01 -3.8917589932680130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 2.3646198213100433e-02</internalNodes>
          <leafValues>
            -4.0531277656555176e-02 2.2552475333213806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 -2.2416640073060989e-02</internalNodes>
          <leafValues>
            1.8020255863666534e-01 -4.6667829155921936e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 6.9667492061853409e-03</internalNodes>
          <leafValues>
            -8.5331276059150696e-02 1.3565930724143982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 6.0744669288396835e-02</internalNodes>
          <leafValues>
            -6.6855505108833313e-02 1.4000095427036285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 -8.1700808368623257e-04</internalNodes>
          <leafValues>
            8.1600807607173920e-02 -1.5810471773147583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 9.8286345601081848e-03</internalNodes>
          <leafValues>
            -6.7684084177017212e-02 1.4796461164951324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 1.2495893985033035e-02</internalNodes>
          <leafValues>
            1.8127063289284706e-02 -5.7944220304489136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 -5.2625900134444237e-03</internalNodes>
          <leafValues>
            1.1421734839677811e-01 -7.2101123631000519e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1721351323649287e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 852 -5.4425917565822601e-02</internalNodes>
          <leafValues>
            2.4849808216094971e-01 -2.0977409183979034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 -1.3796192407608032e-01</internalNodes>
          <leafValues>
            3.2309600710868835e-01 -9.4115592539310455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 2.8922499623149633e-03</internalNodes>
          <leafValues>
            -1.4712600409984589e-01 1.7503774166107178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -1.9152681343257427e-03</internalNodes>
          <leafValues>
            -3.5262620449066162e-01 2.4349262937903404e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 -9.6647031605243683e-03</internalNodes>
          <leafValues>
            3.1815031170845032e-01 -2.0580325275659561e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -6.8909384310245514e-02</internalNodes>
          <leafValues>
            -3.6128637194633484e-01 3.5536728799343109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 -1.0229647159576416e-03</internalNodes>
          <leafValues>
            7.6107479631900787e-02 -2.5709715485572815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 7.4494458734989166e-02</internalNodes>
          <leafValues>
            -1.4096741378307343e-01 1.2502744793891907e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 -4.3327212333679199e-03</internalNodes>
          <leafValues>
            2.6417151093482971e-01 -6.9956272840499878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -3.1261816620826721e-03</internalNodes>
          <leafValues>
            1.2215722352266312e-01 -1.2626530230045319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 1.4423031359910965e-02</internalNodes>
          <leafValues>
            -8.4270536899566650e-02 2.3628516495227814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 2.8736381791532040e-03</internalNodes>
          <leafValues>
            -6.4747042953968048e-02 1.9745226204395294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 -4.5931886881589890e-02</internalNodes>
          <leafValues>
            -4.1363182663917542e-01 3.0187500640749931e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 -7.5115931394975632e-05</internalNodes>
          <leafValues>
            8.0679260194301605e-02 -1.7950877547264099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.2830588966608047e-02</internalNodes>
          <leafValues>
            -6.8383699655532837e-01 2.1513504907488823e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 -2.5830166414380074e-03</internalNodes>
          <leafValues>
            1.7141421139240265e-01 -8.1179670989513397e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 -1.8285950645804405e-02</internalNodes>
          <leafValues>
            1.8302318453788757e-01 -7.6018035411834717e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 1.0691286996006966e-02</internalNodes>
          <leafValues>
            -5.4439391940832138e-02 2.5901496410369873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 9.0557243674993515e-04</internalNodes>
          <leafValues>
            -1.1607671529054642e-01 1.3877369463443756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 -2.3780774790793657e-03</internalNodes>
          <leafValues>
            1.4928968250751495e-01 -8.9939482510089874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 1.6781757585704327e-03</internalNodes>
          <leafValues>
            3.9346866309642792e-02 -3.4045293927192688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 -3.0698894988745451e-04</internalNodes>
          <leafValues>
            8.0891810357570648e-02 -1.6144347190856934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 -3.3528249710798264e-02</internalNodes>
          <leafValues>
            -1.7991448938846588e-01 8.8692262768745422e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 -9.9536459892988205e-03</internalNodes>
          <leafValues>
            -4.5948129892349243e-01 2.6419330388307571e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 3.5203754901885986e-01</internalNodes>
          <leafValues>
            3.0057664960622787e-02 -4.4524618983268738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 1.9908708054572344e-03</internalNodes>
          <leafValues>
            -8.9266061782836914e-02 1.5587383508682251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 -8.5227608680725098e-02</internalNodes>
          <leafValues>
            -4.5898824930191040e-01 2.6036746799945831e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -7.6745712757110596e-01</internalNodes>
          <leafValues>
            5.0996696949005127e-01 -2.4271136149764061e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 -5.3367093642009422e-05</internalNodes>
          <leafValues>
            1.0482659935951233e-01 -1.2630020081996918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 -4.9411514773964882e-03</internalNodes>
          <leafValues>
            -3.8156700134277344e-01 2.8242630884051323e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 2.1099068224430084e-02</internalNodes>
          <leafValues>
            -2.5635417550802231e-02 4.7140350937843323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 877 3.9018578827381134e-02</internalNodes>
          <leafValues>
            2.0774580538272858e-02 -5.1017779111862183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 878 1.1866067070513964e-03</internalNodes>
          <leafValues>
            -7.9053036868572235e-02 1.3172218203544617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 5.4177725687623024e-03</internalNodes>
          <leafValues>
            -8.3668597042560577e-02 1.3633713126182556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 2.4614017456769943e-03</internalNodes>
          <leafValues>
            -6.3180081546306610e-02 2.0479087531566620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 -7.4807496275752783e-04</internalNodes>
          <leafValues>
            1.0030594468116760e-01 -1.3097192347049713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 1.1098160408437252e-02</internalNodes>
          <leafValues>
            -6.2615148723125458e-02 2.0244073867797852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -1.9438180606812239e-03</internalNodes>
          <leafValues>
            1.2003442645072937e-01 -1.2960584461688995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 883 -4.1420701891183853e-03</internalNodes>
          <leafValues>
            -4.0124651789665222e-01 2.9247995465993881e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 -2.1330842282623053e-03</internalNodes>
          <leafValues>
            1.5854656696319580e-01 -7.2342388331890106e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 4.6068844385445118e-03</internalNodes>
          <leafValues>
            3.5787846893072128e-02 -3.7852665781974792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 3.7646543933078647e-04</internalNodes>
          <leafValues>
            -1.1664720624685287e-01 1.0383006185293198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 9.8583695944398642e-04</internalNodes>
          <leafValues>
            6.0856759548187256e-02 -2.1269358694553375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 -3.0502359732054174e-04</internalNodes>
          <leafValues>
            8.7523967027664185e-02 -1.2623648345470428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 -9.5162793993949890e-02</internalNodes>
          <leafValues>
            2.2120289504528046e-01 -6.9713369011878967e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 -1.3205486536026001e-01</internalNodes>
          <leafValues>
            2.3485913872718811e-01 -6.0832820832729340e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 -3.9657820016145706e-03</internalNodes>
          <leafValues>
            1.3813978433609009e-01 -8.1786997616291046e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -4.2695894080679864e-05</internalNodes>
          <leafValues>
            6.4232714474201202e-02 -1.8313322961330414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 1.3691186904907227e-02</internalNodes>
          <leafValues>
            3.4986585378646851e-02 -3.2111012935638428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 -1.0363367618992925e-04</internalNodes>
          <leafValues>
            -1.3494360446929932e-01 8.1424847245216370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 -4.5148483477532864e-03</internalNodes>
          <leafValues>
            2.7981951832771301e-01 -4.0670223534107208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -1.2010905146598816e-01</internalNodes>
          <leafValues>
            -4.1317969560623169e-01 2.6558937504887581e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 894 -1.6399595551774837e-05</internalNodes>
          <leafValues>
            7.2995319962501526e-02 -1.3655792176723480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 895 -1.5411332249641418e-02</internalNodes>
          <leafValues>
            -1.7788805067539215e-01 5.6114919483661652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 896 -1.7570828276802786e-05</internalNodes>
          <leafValues>
            7.4032209813594818e-02 -1.4437533915042877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 897 4.3256077915430069e-03</internalNodes>
          <leafValues>
            -7.8207679092884064e-02 1.4573681354522705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 898 2.4421890266239643e-03</internalNodes>
          <leafValues>
            2.2108945995569229e-02 -5.3393936157226562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 899 6.4137205481529236e-02</internalNodes>
          <leafValues>
            1.6048863530158997e-02 -6.3852196931838989e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 900 -1.6264699399471283e-02</internalNodes>
          <leafValues>
            -3.5340991616249084e-01 2.6856705546379089e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 901 2.4228473193943501e-03</internalNodes>
          <leafValues>
            -6.0222834348678589e-02 1.8025657534599304e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 -2.0566834791679867e-05</internalNodes>
          <leafValues>
            7.4956089258193970e-02 -1.4111253619194031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 902 1.5324210748076439e-02</internalNodes>
          <leafValues>
            -4.0538001805543900e-02 3.0108189582824707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 903 -3.8095749914646149e-03</internalNodes>
          <leafValues>
            1.3773572444915771e-01 -7.3758818209171295e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -6.1620101332664490e-03</internalNodes>
          <leafValues>
            -3.5021734237670898e-01 3.0361829325556755e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 904 9.0539106167852879e-04</internalNodes>
          <leafValues>
            -8.1243120133876801e-02 1.3705654442310333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 905 3.4292414784431458e-02</internalNodes>
          <leafValues>
            2.2439662367105484e-02 -5.3849923610687256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 906 5.8176727034151554e-03</internalNodes>
          <leafValues>
            -5.2575040608644485e-02 2.0698587596416473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 907 3.4557171165943146e-03</internalNodes>
          <leafValues>
            1.8936011940240860e-02 -5.7402294874191284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 908 4.5125357806682587e-02</internalNodes>
          <leafValues>
            2.2478183731436729e-02 -3.8814300298690796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -1.4491001144051552e-02</internalNodes>
          <leafValues>
            2.3827387392520905e-01 -4.3890163302421570e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 909 2.3505356162786484e-02</internalNodes>
          <leafValues>
            1.0128562338650227e-02 -9.2764747142791748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 910 -8.2499158452264965e-05</internalNodes>
          <leafValues>
            7.4441939592361450e-02 -1.1718570441007614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 911 2.4751869495958090e-03</internalNodes>
          <leafValues>
            -6.7997567355632782e-02 1.6906987130641937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 912 3.0110952258110046e-01</internalNodes>
          <leafValues>
            1.6338139772415161e-02 -6.0707187652587891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 913 -1.1754970252513885e-01</internalNodes>
          <leafValues>
            -2.6011914014816284e-01 3.4908808767795563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 914 -3.6047236062586308e-03</internalNodes>
          <leafValues>
            1.4087718725204468e-01 -7.5123734772205353e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 915 -2.3698922246694565e-02</internalNodes>
          <leafValues>
            1.6040737926959991e-01 -6.8217836320400238e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 916 -7.5625095632858574e-05</internalNodes>
          <leafValues>
            1.0289742052555084e-01 -1.1308717727661133e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 917 -3.7908304482698441e-02</internalNodes>
          <leafValues>
            2.2052629292011261e-01 -4.4763632118701935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 918 5.4518524557352066e-03</internalNodes>
          <leafValues>
            -8.1837095320224762e-02 1.4043365418910980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 919 1.5611262060701847e-03</internalNodes>
          <leafValues>
            -8.1378780305385590e-02 1.4786565303802490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 920 -2.3477805778384209e-02</internalNodes>
          <leafValues>
            -7.3332732915878296e-01 1.2528339400887489e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 921 -2.5323061272501945e-03</internalNodes>
          <leafValues>
            -2.2568930685520172e-01 3.9487928152084351e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 922 4.8011838225647807e-04</internalNodes>
          <leafValues>
            5.9776484966278076e-02 -1.9814856350421906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 923 -1.1026895046234131e-01</internalNodes>
          <leafValues>
            5.4491049051284790e-01 -1.8346836790442467e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 924 2.4590981192886829e-03</internalNodes>
          <leafValues>
            -5.8510705828666687e-02 1.6861276328563690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 2.6781755685806274e-01</internalNodes>
          <leafValues>
            1.9433477893471718e-02 -5.5557930469512939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 926 3.4058685414493084e-03</internalNodes>
          <leafValues>
            -9.8709680140018463e-02 1.0231547802686691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 927 -7.4580713408067822e-04</internalNodes>
          <leafValues>
            7.4748098850250244e-02 -1.2682734429836273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 928 2.3961542546749115e-01</internalNodes>
          <leafValues>
            2.4882230907678604e-02 -4.2047673463821411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 929 -5.9299450367689133e-04</internalNodes>
          <leafValues>
            1.3736531138420105e-01 -7.9661913216114044e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 930 2.8887200169265270e-03</internalNodes>
          <leafValues>
            1.9401980563998222e-02 -5.2879375219345093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 931 -3.7940260022878647e-02</internalNodes>
          <leafValues>
            -5.9145468473434448e-01 1.4566177502274513e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 932 5.1453672349452972e-03</internalNodes>
          <leafValues>
            -5.0390604883432388e-02 2.0886687934398651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 933 -6.1490565538406372e-02</internalNodes>
          <leafValues>
            -5.8732455968856812e-01 1.7363104969263077e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 934 -3.0387053266167641e-03</internalNodes>
          <leafValues>
            9.9458202719688416e-02 -1.0357572883367538e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 -1.5881049912422895e-03</internalNodes>
          <leafValues>
            9.6932388842105865e-02 -9.4980284571647644e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 935 -1.4835963957011700e-03</internalNodes>
          <leafValues>
            1.3490684330463409e-01 -7.5572185218334198e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 936 -2.7923285961151123e-03</internalNodes>
          <leafValues>
            1.5448878705501556e-01 -6.4927309751510620e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 937 5.7194484397768974e-03</internalNodes>
          <leafValues>
            -4.7809701412916183e-02 1.8792802095413208e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1416778974235058e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 938 -6.6462218761444092e-02</internalNodes>
          <leafValues>
            2.5273492932319641e-01 -2.0315670967102051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 939 -4.6124230138957500e-03</internalNodes>
          <leafValues>
            1.8973308801651001e-01 -1.4929728209972382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 940 -2.1226704120635986e-03</internalNodes>
          <leafValues>
            1.6770711541175842e-01 -1.3856762647628784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 941 -1.8000531941652298e-02</internalNodes>
          <leafValues>
            2.3707121610641479e-01 -1.1017528176307678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 942 5.6066729128360748e-02</internalNodes>
          <leafValues>
            -1.0721913725137711e-01 1.8075047433376312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 943 -5.4910441394895315e-04</internalNodes>
          <leafValues>
            1.0141320526599884e-01 -2.4955542385578156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 944 2.8652286157011986e-02</internalNodes>
          <leafValues>
            -7.3648877441883087e-03 -4.5122694969177246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 945 -1.9739789422601461e-03</internalNodes>
          <leafValues>
            -1.6406695544719696e-01 1.1149502545595169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 946 -2.2481518681161106e-04</internalNodes>
          <leafValues>
            1.1908449977636337e-01 -1.5197992324829102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 947 2.0800428465008736e-03</internalNodes>
          <leafValues>
            -9.1069772839546204e-02 1.8480627238750458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 948 -3.0320514924824238e-03</internalNodes>
          <leafValues>
            -3.0868229269981384e-01 4.9416720867156982e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 949 2.1064546890556812e-03</internalNodes>
          <leafValues>
            9.0534575283527374e-02 -1.3975962996482849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 950 -3.2753087580204010e-03</internalNodes>
          <leafValues>
            1.7844253778457642e-01 -7.5414814054965973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 951 -5.4774198681116104e-02</internalNodes>
          <leafValues>
            -4.2955568432807922e-01 3.0121535062789917e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 952 -5.1884729415178299e-02</internalNodes>
          <leafValues>
            -3.0980867147445679e-01 4.2401872575283051e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 953 -4.5124873518943787e-02</internalNodes>
          <leafValues>
            -3.0098259449005127e-01 4.4643606990575790e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 954 -2.6181037537753582e-03</internalNodes>
          <leafValues>
            -2.5765892863273621e-01 4.9178585410118103e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -1.9017492377315648e-05</internalNodes>
          <leafValues>
            6.1269607394933701e-02 -1.6931192576885223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 955 2.5636404752731323e-03</internalNodes>
          <leafValues>
            -6.6473968327045441e-02 1.7024219036102295e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 956 4.5588617213070393e-03</internalNodes>
          <leafValues>
            -5.9258982539176941e-02 2.2163170576095581e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 957 1.4028031378984451e-02</internalNodes>
          <leafValues>
            1.8328614532947540e-02 -6.0335296392440796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 1.8871154636144638e-02</internalNodes>
          <leafValues>
            3.6236822605133057e-02 -2.9142859578132629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 958 -2.9097579419612885e-02</internalNodes>
          <leafValues>
            -3.6255228519439697e-01 3.2641492784023285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 959 1.4346190728247166e-03</internalNodes>
          <leafValues>
            -6.9429382681846619e-02 1.6903474926948547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 960 -7.3337247595191002e-03</internalNodes>
          <leafValues>
            -5.0025391578674316e-01 2.2579748183488846e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 961 -7.5202751904726028e-03</internalNodes>
          <leafValues>
            -4.2013674974441528e-01 2.3410493507981300e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 962 1.3204219937324524e-01</internalNodes>
          <leafValues>
            1.9113864749670029e-02 -5.4881763458251953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 963 9.8375752568244934e-03</internalNodes>
          <leafValues>
            -5.9514693915843964e-02 1.8866951763629913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 964 1.3377456343732774e-04</internalNodes>
          <leafValues>
            5.2686132490634918e-02 -2.0570752024650574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 965 2.7682066429406404e-03</internalNodes>
          <leafValues>
            -5.8996051549911499e-02 1.8001188337802887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 966 -7.9756131162866950e-04</internalNodes>
          <leafValues>
            1.5052673220634460e-01 -1.0250319540500641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -5.9975838661193848e-01</internalNodes>
          <leafValues>
            4.7682473063468933e-01 -2.2038407623767853e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 967 -3.4191992133855820e-02</internalNodes>
          <leafValues>
            -5.8541172742843628e-01 1.7037661746144295e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 968 -7.4850418604910374e-03</internalNodes>
          <leafValues>
            1.3858774304389954e-01 -7.6221935451030731e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 969 2.9545594006776810e-03</internalNodes>
          <leafValues>
            -5.9010352939367294e-02 1.8093883991241455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 970 3.8255561143159866e-02</internalNodes>
          <leafValues>
            3.6557301878929138e-02 -3.3275735378265381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 971 -5.1443846896290779e-03</internalNodes>
          <leafValues>
            2.1587666869163513e-01 -5.1796186715364456e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 972 -1.4333714544773102e-01</internalNodes>
          <leafValues>
            -5.8627563714981079e-01 2.1747574210166931e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 973 2.4519868195056915e-02</internalNodes>
          <leafValues>
            1.2026815675199032e-02 -6.7366147041320801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 974 -3.2645498868077993e-03</internalNodes>
          <leafValues>
            1.0185180604457855e-01 -9.4359330832958221e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 975 2.3436220362782478e-03</internalNodes>
          <leafValues>
            -7.3972739279270172e-02 1.4326989650726318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.6358714550733566e-02</internalNodes>
          <leafValues>
            4.5535102486610413e-02 -2.2553542256355286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 976 1.2521311640739441e-02</internalNodes>
          <leafValues>
            1.3575709424912930e-02 -6.6776949167251587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 977 -6.8037183955311775e-03</internalNodes>
          <leafValues>
            -4.5927196741104126e-01 1.8373727798461914e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 978 -2.3379284888505936e-02</internalNodes>
          <leafValues>
            -1.5524767339229584e-01 5.9560451656579971e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 979 3.6109304055571556e-03</internalNodes>
          <leafValues>
            -4.7021672129631042e-02 1.9462057948112488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 980 -1.8266234546899796e-02</internalNodes>
          <leafValues>
            -9.3780219554901123e-02 9.5078088343143463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 981 -5.1713327411562204e-04</internalNodes>
          <leafValues>
            7.6268672943115234e-02 -1.6554597020149231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 982 -8.4378727478906512e-04</internalNodes>
          <leafValues>
            8.0289758741855621e-02 -1.2408997118473053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 983 1.4421468600630760e-02</internalNodes>
          <leafValues>
            -5.2600096911191940e-02 1.7480784654617310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 984 5.7761976495385170e-03</internalNodes>
          <leafValues>
            -4.5738399028778076e-02 2.2101299464702606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 985 -1.5019539743661880e-02</internalNodes>
          <leafValues>
            2.5454416871070862e-01 -3.6562193185091019e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -3.2219087006524205e-04</internalNodes>
          <leafValues>
            1.0585781931877136e-01 -1.1400717496871948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 986 9.0407326817512512e-02</internalNodes>
          <leafValues>
            9.6454717218875885e-02 -1.3247381150722504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 987 5.4523081053048372e-04</internalNodes>
          <leafValues>
            -1.0165839642286301e-01 1.1276742070913315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 988 -1.4509950578212738e-01</internalNodes>
          <leafValues>
            -4.7743320465087891e-01 2.6775587350130081e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 989 -1.2769419117830694e-04</internalNodes>
          <leafValues>
            8.9893594384193420e-02 -1.1751256138086319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 990 -4.1752215474843979e-03</internalNodes>
          <leafValues>
            7.9935692250728607e-02 -1.2835840880870819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 991 6.3918747007846832e-02</internalNodes>
          <leafValues>
            -2.5136714801192284e-02 5.0381755828857422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 992 -8.3372113294899464e-04</internalNodes>
          <leafValues>
            -1.4884120225906372e-01 6.5942697227001190e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 993 1.2826979160308838e-01</internalNodes>
          <leafValues>
            -2.8793781995773315e-02 3.4754937887191772e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 994 3.6417879164218903e-02</internalNodes>
          <leafValues>
            1.6357889398932457e-02 -7.0794916152954102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 995 1.3192128390073776e-02</internalNodes>
          <leafValues>
            -1.0479019582271576e-01 9.0538077056407928e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 996 1.9199347123503685e-02</internalNodes>
          <leafValues>
            -6.5024845302104950e-02 1.7598213255405426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 997 5.7823210954666138e-04</internalNodes>
          <leafValues>
            -6.9532126188278198e-02 1.3296723365783691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 998 5.0977272912859917e-03</internalNodes>
          <leafValues>
            -6.2365971505641937e-02 1.4642849564552307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 999 9.4142550369724631e-04</internalNodes>
          <leafValues>
            -1.1645919829607010e-01 8.9546687901020050e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1000 2.8501721099019051e-03</internalNodes>
          <leafValues>
            4.3019898235797882e-02 -2.3257170617580414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1001 -8.3670616149902344e-03</internalNodes>
          <leafValues>
            2.0672395825386047e-01 -4.5928549021482468e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1002 4.7583030536770821e-03</internalNodes>
          <leafValues>
            -7.9520545899868011e-02 1.2373654544353485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1003 -3.7162549793720245e-02</internalNodes>
          <leafValues>
            -3.5738578438758850e-01 2.8615102171897888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1004 -9.1009754687547684e-03</internalNodes>
          <leafValues>
            1.3561682403087616e-01 -6.9992519915103912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1005 -1.3387509388849139e-03</internalNodes>
          <leafValues>
            1.7542782425880432e-01 -5.4675702005624771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1006 2.7931225486099720e-04</internalNodes>
          <leafValues>
            -1.0171072930097580e-01 9.1712430119514465e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1007 -1.7020095838233829e-03</internalNodes>
          <leafValues>
            1.4975960552692413e-01 -6.5257266163825989e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1008 -1.6872808337211609e-03</internalNodes>
          <leafValues>
            -1.7325237393379211e-01 6.0198139399290085e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1009 -1.4912935905158520e-02</internalNodes>
          <leafValues>
            -1.7362807691097260e-01 5.0634950399398804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1010 9.9946147203445435e-01</internalNodes>
          <leafValues>
            -2.7315355837345123e-02 4.4435778260231018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1011 3.6684170365333557e-02</internalNodes>
          <leafValues>
            3.6941152065992355e-02 -2.5605326890945435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1012 3.0938034877181053e-02</internalNodes>
          <leafValues>
            -3.2800558954477310e-02 3.2754522562026978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1013 3.0986084602773190e-03</internalNodes>
          <leafValues>
            1.8910063430666924e-02 -5.0502061843872070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1014 -1.0692429542541504e-01</internalNodes>
          <leafValues>
            5.4028612375259399e-01 -1.8557924777269363e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1015 -1.0540049523115158e-02</internalNodes>
          <leafValues>
            -2.4540415406227112e-01 3.5024140030145645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1016 1.6840109601616859e-02</internalNodes>
          <leafValues>
            -4.6330161392688751e-02 1.8144834041595459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1017 -6.5881256014108658e-03</internalNodes>
          <leafValues>
            2.0505681633949280e-01 -4.4302154332399368e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1018 2.0834639668464661e-02</internalNodes>
          <leafValues>
            1.3918008655309677e-02 -5.7342904806137085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1019 -3.1876289844512939e-01</internalNodes>
          <leafValues>
            5.4284971952438354e-01 -1.9507873803377151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1020 -1.2436216929927468e-03</internalNodes>
          <leafValues>
            -1.4550495147705078e-01 6.3798069953918457e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1021 4.8743593506515026e-03</internalNodes>
          <leafValues>
            2.3477453738451004e-02 -3.8559222221374512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1022 1.7306676600128412e-03</internalNodes>
          <leafValues>
            2.3720566183328629e-02 -3.4492936730384827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1023 -9.1319532657507807e-05</internalNodes>
          <leafValues>
            8.8208086788654327e-02 -9.6224814653396606e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1024 2.3360382765531540e-02</internalNodes>
          <leafValues>
            -8.2227654755115509e-02 1.3151143491268158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1025 -2.1272799931466579e-03</internalNodes>
          <leafValues>
            1.3767658174037933e-01 -6.5291874110698700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1026 6.9550971966236830e-04</internalNodes>
          <leafValues>
            -8.5428602993488312e-02 1.0167722404003143e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1027 -2.5971692055463791e-02</internalNodes>
          <leafValues>
            1.2758705019950867e-01 -7.0908382534980774e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -1.9017492377315648e-05</internalNodes>
          <leafValues>
            7.6379731297492981e-02 -1.3410371541976929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1028 -2.1164095960557461e-03</internalNodes>
          <leafValues>
            1.9354435801506042e-01 -4.7113846987485886e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1029 3.2931588590145111e-02</internalNodes>
          <leafValues>
            2.0211795344948769e-02 -5.1527458429336548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1030 -1.8408244848251343e-01</internalNodes>
          <leafValues>
            5.0889927148818970e-01 -2.0859802141785622e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1031 2.3566974326968193e-02</internalNodes>
          <leafValues>
            3.1611785292625427e-02 -2.9655924439430237e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.2120481617748737e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 1032 -6.7244037985801697e-02</internalNodes>
          <leafValues>
            2.8437289595603943e-01 -1.6899162530899048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -1.3402953743934631e-02</internalNodes>
          <leafValues>
            2.0574642717838287e-01 -1.2647232413291931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1033 -1.6449692193418741e-03</internalNodes>
          <leafValues>
            1.4334149658679962e-01 -1.6181482374668121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1034 -1.1320444755256176e-02</internalNodes>
          <leafValues>
            1.4647096395492554e-01 -1.5205906331539154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1035 2.9937285580672324e-04</internalNodes>
          <leafValues>
            -2.3412640392780304e-01 7.9987883567810059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -8.0903440713882446e-02</internalNodes>
          <leafValues>
            -4.3963122367858887e-01 6.1048917472362518e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1036 -4.7928795538609847e-05</internalNodes>
          <leafValues>
            9.5106400549411774e-02 -2.0357382297515869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1037 -1.1879217345267534e-03</internalNodes>
          <leafValues>
            -4.3064337968826294e-01 1.8130624666810036e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1038 4.1994580533355474e-04</internalNodes>
          <leafValues>
            6.3177801668643951e-02 -2.6021191477775574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 3.0918181873857975e-03</internalNodes>
          <leafValues>
            -9.1402843594551086e-02 1.4951133728027344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1039 -1.4095074497163296e-02</internalNodes>
          <leafValues>
            -2.1194876730442047e-01 8.3734713494777679e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1040 -4.2789150029420853e-03</internalNodes>
          <leafValues>
            2.0122985541820526e-01 -6.6751085221767426e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1041 -2.2840404199087061e-05</internalNodes>
          <leafValues>
            1.0335075110197067e-01 -1.6237616539001465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1042 -6.2181718647480011e-02</internalNodes>
          <leafValues>
            -3.9316534996032715e-01 4.2111337184906006e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1043 4.0776655077934265e-03</internalNodes>
          <leafValues>
            -7.7342212200164795e-02 1.9042135775089264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -2.0838338969042525e-05</internalNodes>
          <leafValues>
            8.5032515227794647e-02 -1.8267089128494263e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1044 1.1641775199677795e-04</internalNodes>
          <leafValues>
            5.2556738257408142e-02 -1.9166189432144165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1045 1.9275389611721039e-02</internalNodes>
          <leafValues>
            -5.6505754590034485e-02 2.4212147295475006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1046 4.8586743650957942e-04</internalNodes>
          <leafValues>
            -9.1279320418834686e-02 1.4151959121227264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1047 -6.7798257805407047e-04</internalNodes>
          <leafValues>
            1.6586224734783173e-01 -8.5871979594230652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1048 4.1330163367092609e-04</internalNodes>
          <leafValues>
            6.0659106820821762e-02 -2.1453213691711426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 3.4025483764708042e-03</internalNodes>
          <leafValues>
            4.1367743164300919e-02 -2.3529918491840363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -4.7332706162706017e-04</internalNodes>
          <leafValues>
            -1.2533594667911530e-01 1.0925592482089996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1049 -1.4891788363456726e-02</internalNodes>
          <leafValues>
            2.8844150900840759e-01 -3.1242473050951958e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 2.8622820973396301e-03</internalNodes>
          <leafValues>
            -5.7221800088882446e-02 2.4839936196804047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 1.9566272385418415e-03</internalNodes>
          <leafValues>
            2.6894198730587959e-02 -3.7940740585327148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1050 5.7570729404687881e-03</internalNodes>
          <leafValues>
            -7.8846082091331482e-02 1.3760796189308167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1051 3.2905077096074820e-03</internalNodes>
          <leafValues>
            5.8435272425413132e-02 -2.1490801870822906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1052 -5.7729929685592651e-02</internalNodes>
          <leafValues>
            -3.8342401385307312e-01 3.0576759949326515e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1053 2.0733214914798737e-02</internalNodes>
          <leafValues>
            2.6092985644936562e-02 -3.9792609214782715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1054 -2.3525699973106384e-02</internalNodes>
          <leafValues>
            1.7542973160743713e-01 -6.1947356909513474e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 1.4436623081564903e-02</internalNodes>
          <leafValues>
            -2.2563491016626358e-02 4.0513998270034790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1055 -7.2817207546904683e-04</internalNodes>
          <leafValues>
            2.0350600779056549e-01 -5.4019544273614883e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1056 -2.6706181233748794e-04</internalNodes>
          <leafValues>
            -1.8591798841953278e-01 5.7740628719329834e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -4.7422221541637555e-05</internalNodes>
          <leafValues>
            6.3844829797744751e-02 -1.6141602396965027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1057 -4.6216165646910667e-03</internalNodes>
          <leafValues>
            1.2603160738945007e-01 -9.4530604779720306e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1058 9.0536363422870636e-03</internalNodes>
          <leafValues>
            -6.6710017621517181e-02 2.1190349757671356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -2.1165039390325546e-02</internalNodes>
          <leafValues>
            1.4847247302532196e-01 -8.7240256369113922e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1059 -1.5737617015838623e-01</internalNodes>
          <leafValues>
            1.7010056972503662e-01 -8.5648640990257263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1060 1.2376608327031136e-02</internalNodes>
          <leafValues>
            -7.1178086102008820e-02 1.6482029855251312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1061 -9.5150367997121066e-05</internalNodes>
          <leafValues>
            -1.1157279461622238e-01 8.4483176469802856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1062 -2.5784840807318687e-02</internalNodes>
          <leafValues>
            -2.6893025636672974e-01 3.3933915197849274e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1063 -1.0195340029895306e-02</internalNodes>
          <leafValues>
            -2.0555044710636139e-01 4.5761894434690475e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1064 -7.2515133069828153e-05</internalNodes>
          <leafValues>
            8.3578504621982574e-02 -1.1547631025314331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1065 3.7607595324516296e-02</internalNodes>
          <leafValues>
            3.3119220286607742e-02 -2.8413361310958862e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1066 7.6473428634926677e-04</internalNodes>
          <leafValues>
            -1.0084147006273270e-01 1.0993226617574692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1067 -2.7072317898273468e-02</internalNodes>
          <leafValues>
            2.8635853528976440e-01 -3.2381288707256317e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -4.2861752444878221e-04</internalNodes>
          <leafValues>
            -2.0915885269641876e-01 4.5094911009073257e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1068 -5.0263083539903164e-04</internalNodes>
          <leafValues>
            6.6276483237743378e-02 -1.3338917493820190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1069 2.7534466236829758e-02</internalNodes>
          <leafValues>
            -3.3470612019300461e-02 3.9446914196014404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1070 3.5316678695380688e-03</internalNodes>
          <leafValues>
            -5.6947540491819382e-02 1.5253810584545135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1071 -1.0557732312008739e-03</internalNodes>
          <leafValues>
            9.3126282095909119e-02 -1.0504004359245300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1072 -7.5881010852754116e-03</internalNodes>
          <leafValues>
            -4.4347527623176575e-01 2.2692851722240448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1073 1.3938021659851074e-01</internalNodes>
          <leafValues>
            2.6194700971245766e-02 -3.4611368179321289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1074 -9.9370302632451057e-04</internalNodes>
          <leafValues>
            7.3008857667446136e-02 -1.2757456302642822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1075 3.3383082598447800e-02</internalNodes>
          <leafValues>
            -7.8471332788467407e-02 1.3752432167530060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1076 -2.0050738385180011e-05</internalNodes>
          <leafValues>
            9.2197440564632416e-02 -1.1837702244520187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1077 9.0339072048664093e-03</internalNodes>
          <leafValues>
            2.9707044363021851e-02 -3.2965961098670959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -3.1747096218168736e-03</internalNodes>
          <leafValues>
            1.1016335338354111e-01 -9.0037129819393158e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 2.8627524152398109e-02</internalNodes>
          <leafValues>
            2.9213197529315948e-02 -2.9595255851745605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1078 -2.1889746189117432e-01</internalNodes>
          <leafValues>
            5.5131411552429199e-01 -1.7757629975676537e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1079 6.0510798357427120e-04</internalNodes>
          <leafValues>
            -4.6287234872579575e-02 1.9432209432125092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 1.0147562716156244e-03</internalNodes>
          <leafValues>
            3.1090516597032547e-02 -2.9190522432327271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1080 2.1192682906985283e-03</internalNodes>
          <leafValues>
            -5.4224666208028793e-02 1.6484242677688599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1081 7.2254799306392670e-02</internalNodes>
          <leafValues>
            2.2087492048740387e-02 -4.5584687590599060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1082 -8.5231594741344452e-02</internalNodes>
          <leafValues>
            -2.8575235605239868e-01 2.7956981211900711e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1083 -2.0966626703739166e-02</internalNodes>
          <leafValues>
            -5.9813791513442993e-01 1.2958338484168053e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1084 -9.3172751367092133e-03</internalNodes>
          <leafValues>
            -7.2274762392044067e-01 8.9174779132008553e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1085 -1.3222757726907730e-02</internalNodes>
          <leafValues>
            1.4397373795509338e-01 -5.6795302778482437e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1086 -5.2768486784771085e-04</internalNodes>
          <leafValues>
            -1.3472677767276764e-01 7.4130892753601074e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1087 1.2580882757902145e-03</internalNodes>
          <leafValues>
            -4.9760211259126663e-02 2.0925468206405640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -2.1048178896307945e-03</internalNodes>
          <leafValues>
            1.0921503603458405e-01 -8.7262444198131561e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -2.0384779199957848e-03</internalNodes>
          <leafValues>
            -1.9225642085075378e-01 5.0971593707799911e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1088 -6.8305176682770252e-04</internalNodes>
          <leafValues>
            7.3116347193717957e-02 -1.2448777258396149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1089 -1.5241532586514950e-02</internalNodes>
          <leafValues>
            1.1211439222097397e-01 -8.6904771625995636e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1090 9.4193935394287109e-01</internalNodes>
          <leafValues>
            -3.0859760940074921e-02 3.1745132803916931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 -1.7590044066309929e-02</internalNodes>
          <leafValues>
            -1.0787314176559448e-01 1.0357572138309479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1091 -3.0707255937159061e-03</internalNodes>
          <leafValues>
            7.2061896324157715e-02 -1.3288182020187378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1092 -1.9141088705509901e-03</internalNodes>
          <leafValues>
            -1.7648696899414062e-01 6.2549799680709839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1093 -1.4165459200739861e-02</internalNodes>
          <leafValues>
            -1.7144936323165894e-01 4.9668408930301666e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1094 -5.2730634342879057e-04</internalNodes>
          <leafValues>
            1.0414756089448929e-01 -9.9450349807739258e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1095 8.6244046688079834e-03</internalNodes>
          <leafValues>
            -4.4209476560354233e-02 2.5371828675270081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1096 -1.6828380525112152e-02</internalNodes>
          <leafValues>
            2.0657666027545929e-01 -3.9249576628208160e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1097 -1.7260345630347729e-03</internalNodes>
          <leafValues>
            1.1917582154273987e-01 -8.7350480258464813e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1098 6.7420457489788532e-03</internalNodes>
          <leafValues>
            -9.1370172798633575e-02 1.0782418400049210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1099 -6.3248805236071348e-04</internalNodes>
          <leafValues>
            -1.3439936935901642e-01 6.8587861955165863e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1100 1.9735105335712433e-02</internalNodes>
          <leafValues>
            2.7929561212658882e-02 -2.9783669114112854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1101 1.7330253031104803e-03</internalNodes>
          <leafValues>
            -8.6317196488380432e-02 1.0091785341501236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1102 -7.2249886579811573e-04</internalNodes>
          <leafValues>
            1.3715814054012299e-01 -6.2005054205656052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1103 2.2304791491478682e-03</internalNodes>
          <leafValues>
            5.0734378397464752e-02 -1.7304919660091400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1104 2.5159001350402832e-01</internalNodes>
          <leafValues>
            -2.1612985059618950e-02 4.4059616327285767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1105 -4.9971491098403931e-03</internalNodes>
          <leafValues>
            -1.9496041536331177e-01 5.0547447055578232e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1106 -9.3110144138336182e-02</internalNodes>
          <leafValues>
            3.7508428096771240e-01 -2.4024348706007004e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1107 3.0770990997552872e-02</internalNodes>
          <leafValues>
            2.0607903599739075e-02 -4.6544876694679260e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1108 -3.4831108059734106e-03</internalNodes>
          <leafValues>
            -2.0855599641799927e-01 4.1409313678741455e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1109 -4.2733550071716309e-03</internalNodes>
          <leafValues>
            1.3791924715042114e-01 -6.4197540283203125e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1110 2.4807970039546490e-03</internalNodes>
          <leafValues>
            -4.7758549451828003e-02 1.8567508459091187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1111 6.7411316558718681e-03</internalNodes>
          <leafValues>
            -4.6621583402156830e-02 1.8430739641189575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1112 1.4339698478579521e-02</internalNodes>
          <leafValues>
            2.6445517316460609e-02 -3.5079509019851685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1113 1.1808258295059204e-01</internalNodes>
          <leafValues>
            1.3955977745354176e-02 -5.2545326948165894e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1485499227419496e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 227 -7.1599811315536499e-02</internalNodes>
          <leafValues>
            2.4224855005741119e-01 -2.3828415572643280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 -1.3562921434640884e-02</internalNodes>
          <leafValues>
            3.3751735091209412e-01 -1.0985805094242096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1114 8.5648512467741966e-03</internalNodes>
          <leafValues>
            -7.6043248176574707e-02 4.0652602910995483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1115 -5.3610545583069324e-03</internalNodes>
          <leafValues>
            1.6884548962116241e-01 -1.5765181183815002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1116 -1.7581067979335785e-02</internalNodes>
          <leafValues>
            3.3904260396957397e-01 -5.8325923979282379e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -8.3069200627505779e-04</internalNodes>
          <leafValues>
            8.5993722081184387e-02 -2.4553482234477997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1117 -6.6684588789939880e-02</internalNodes>
          <leafValues>
            -2.6331233978271484e-01 9.0493507683277130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1118 -1.2674381956458092e-02</internalNodes>
          <leafValues>
            1.2205281853675842e-01 -1.4109477400779724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1119 -4.4837975874543190e-03</internalNodes>
          <leafValues>
            1.9003412127494812e-01 -7.9359404742717743e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 6.2951068393886089e-03</internalNodes>
          <leafValues>
            1.5644306316971779e-02 -4.3215581774711609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -1.8621160052134655e-05</internalNodes>
          <leafValues>
            1.0751933604478836e-01 -1.3313345611095428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -1.8355256179347634e-03</internalNodes>
          <leafValues>
            -2.5865277647972107e-01 5.4402705281972885e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1120 -1.2326062470674515e-01</internalNodes>
          <leafValues>
            -2.8210473060607910e-01 4.5857131481170654e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1121 1.5134739805944264e-04</internalNodes>
          <leafValues>
            8.0195382237434387e-02 -1.5339609980583191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1122 2.9666575137525797e-03</internalNodes>
          <leafValues>
            -6.3682019710540771e-02 1.9659671187400818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1123 -2.7333751320838928e-01</internalNodes>
          <leafValues>
            6.4653009176254272e-01 -1.5693882480263710e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1124 7.0054344832897186e-03</internalNodes>
          <leafValues>
            -7.7439904212951660e-02 1.6692268848419189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1125 -8.7043531239032745e-03</internalNodes>
          <leafValues>
            -5.4629325866699219e-01 1.9139450043439865e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1126 3.2169793848879635e-04</internalNodes>
          <leafValues>
            -1.0482738912105560e-01 1.0296122729778290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1127 -1.0887255892157555e-02</internalNodes>
          <leafValues>
            1.5181256830692291e-01 -8.1428974866867065e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1128 2.2216930519789457e-03</internalNodes>
          <leafValues>
            -7.7842131257057190e-02 1.7435741424560547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1129 -1.2924619950354099e-03</internalNodes>
          <leafValues>
            1.0183235257863998e-01 -1.0819368064403534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1130 -8.3406106568872929e-04</internalNodes>
          <leafValues>
            -2.8138604760169983e-01 3.8396105170249939e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1131 -8.8270055130124092e-03</internalNodes>
          <leafValues>
            2.2833880782127380e-01 -4.7220926731824875e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1132 6.5300175920128822e-03</internalNodes>
          <leafValues>
            -3.9593413472175598e-02 2.7860096096992493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1133 -3.3862891723401845e-04</internalNodes>
          <leafValues>
            -1.8294695019721985e-01 6.1778400093317032e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1134 2.0305304788053036e-03</internalNodes>
          <leafValues>
            -5.4990738630294800e-02 1.8593750894069672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1135 5.5933825671672821e-02</internalNodes>
          <leafValues>
            2.6465198025107384e-02 -4.1258648037910461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 -1.7303766071563587e-05</internalNodes>
          <leafValues>
            8.4262281656265259e-02 -1.4385351538658142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1136 7.0809543132781982e-02</internalNodes>
          <leafValues>
            -9.7486801445484161e-02 1.4357331395149231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1137 -7.1085907984524965e-04</internalNodes>
          <leafValues>
            7.2613984346389771e-02 -1.6671529412269592e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1138 -1.6348935663700104e-01</internalNodes>
          <leafValues>
            2.6212361454963684e-01 -5.2057426422834396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1139 3.1081542838364840e-03</internalNodes>
          <leafValues>
            -9.4624862074851990e-02 1.1599159240722656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1140 -2.2193321958184242e-02</internalNodes>
          <leafValues>
            1.1242531239986420e-01 -9.7385488450527191e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1141 -2.0124680304434150e-05</internalNodes>
          <leafValues>
            8.2560949027538300e-02 -1.3985770940780640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1142 2.0633306354284286e-02</internalNodes>
          <leafValues>
            2.8944853693246841e-02 -3.1887117028236389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1143 2.8933649882674217e-03</internalNodes>
          <leafValues>
            2.7629330754280090e-02 -3.7738594412803650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1144 4.3168649426661432e-04</internalNodes>
          <leafValues>
            -7.3167406022548676e-02 1.3167728483676910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -1.7704145610332489e-01</internalNodes>
          <leafValues>
            -6.4539593458175659e-01 1.5207285061478615e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1145 -1.1840800289064646e-03</internalNodes>
          <leafValues>
            1.4472024142742157e-01 -6.6127136349678040e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1146 -9.9646553397178650e-02</internalNodes>
          <leafValues>
            -3.7164735794067383e-01 2.8040077537298203e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1147 -2.9975062236189842e-02</internalNodes>
          <leafValues>
            -3.4743747115135193e-01 3.1852234154939651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1148 -3.9754742756485939e-03</internalNodes>
          <leafValues>
            -4.5552968978881836e-01 2.0454084500670433e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -3.5454509779810905e-03</internalNodes>
          <leafValues>
            1.6886782646179199e-01 -5.4414894431829453e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1149 2.4657419417053461e-03</internalNodes>
          <leafValues>
            -6.6227383911609650e-02 1.6476081311702728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1150 -5.5064320564270020e-01</internalNodes>
          <leafValues>
            2.8578642010688782e-01 -3.8056589663028717e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1151 -7.1477043093182147e-05</internalNodes>
          <leafValues>
            7.2310835123062134e-02 -1.5358670055866241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1152 -7.0658698678016663e-02</internalNodes>
          <leafValues>
            -6.8214666843414307e-01 1.4246501028537750e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1153 1.3236295490060002e-04</internalNodes>
          <leafValues>
            6.2411937862634659e-02 -1.5152534842491150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1154 -2.0524058490991592e-03</internalNodes>
          <leafValues>
            2.0899394154548645e-01 -4.5167345553636551e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 -2.9936800710856915e-03</internalNodes>
          <leafValues>
            1.6184276342391968e-01 -5.5875688791275024e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1155 -6.2938459450379014e-05</internalNodes>
          <leafValues>
            1.1251251399517059e-01 -1.0787162929773331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1156 7.2178505361080170e-02</internalNodes>
          <leafValues>
            -4.9151223152875900e-02 2.0431500673294067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1157 -1.8349520862102509e-02</internalNodes>
          <leafValues>
            -2.1869166195392609e-01 5.3264576941728592e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -5.2401088178157806e-03</internalNodes>
          <leafValues>
            -4.7776892781257629e-01 2.1137753501534462e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1158 1.6423307824879885e-03</internalNodes>
          <leafValues>
            -4.2184259742498398e-02 2.4706651270389557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1159 -1.4213551185093820e-04</internalNodes>
          <leafValues>
            -1.1575559526681900e-01 9.2734597623348236e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1160 1.1346461251378059e-03</internalNodes>
          <leafValues>
            -4.5602992177009583e-02 2.2049531340599060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1161 4.3085246579721570e-04</internalNodes>
          <leafValues>
            4.4928081333637238e-02 -2.0857241749763489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1162 -3.7375828251242638e-03</internalNodes>
          <leafValues>
            9.9318236112594604e-02 -9.3907721340656281e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1163 -1.7391383647918701e-02</internalNodes>
          <leafValues>
            -6.3221460580825806e-01 1.6859034076333046e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1164 6.0792150907218456e-03</internalNodes>
          <leafValues>
            -6.6108264029026031e-02 1.4560505747795105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -4.0300060063600540e-03</internalNodes>
          <leafValues>
            6.9542989134788513e-02 -1.2116617709398270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1165 -3.2552885822951794e-03</internalNodes>
          <leafValues>
            1.9054487347602844e-01 -5.1190514117479324e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1166 1.1174783576279879e-03</internalNodes>
          <leafValues>
            3.6765165627002716e-02 -2.5635322928428650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1167 -1.9710394553840160e-04</internalNodes>
          <leafValues>
            -1.4759761095046997e-01 6.6284522414207458e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1168 1.6565821133553982e-03</internalNodes>
          <leafValues>
            -6.7516945302486420e-02 1.3308581709861755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1169 2.3453224450349808e-02</internalNodes>
          <leafValues>
            -4.1163124144077301e-02 2.3032630980014801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1170 -5.7044479763135314e-04</internalNodes>
          <leafValues>
            9.1451279819011688e-02 -9.7244836390018463e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1171 -1.4134198427200317e-03</internalNodes>
          <leafValues>
            -2.0446349680423737e-01 4.4016692787408829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1172 -3.1529136002063751e-02</internalNodes>
          <leafValues>
            -4.8397219181060791e-01 1.8122790381312370e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1173 7.0336842909455299e-03</internalNodes>
          <leafValues>
            -7.3245279490947723e-02 1.2399578839540482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1174 7.7893003821372986e-02</internalNodes>
          <leafValues>
            4.1101820766925812e-02 -2.1042259037494659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1175 3.8363546133041382e-01</internalNodes>
          <leafValues>
            9.8092434927821159e-03 -8.7133890390396118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1176 -2.6343092322349548e-03</internalNodes>
          <leafValues>
            1.3544583320617676e-01 -6.3498862087726593e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1177 -1.6665406525135040e-02</internalNodes>
          <leafValues>
            -1.1502528190612793e-01 8.7411567568778992e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -7.9763843677937984e-04</internalNodes>
          <leafValues>
            7.7576033771038055e-02 -1.2674385309219360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1178 9.0522821992635727e-03</internalNodes>
          <leafValues>
            -5.9973713010549545e-02 2.3195590078830719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1179 1.2715411372482777e-02</internalNodes>
          <leafValues>
            1.3559375889599323e-02 -7.3366826772689819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -1.7706428188830614e-03</internalNodes>
          <leafValues>
            -1.8209247291088104e-01 4.5439843088388443e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1146 1.1864754557609558e-01</internalNodes>
          <leafValues>
            -1.6734860837459564e-02 5.3600180149078369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1180 -3.7553659058175981e-04</internalNodes>
          <leafValues>
            -1.9953238964080811e-01 4.6836093068122864e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1181 -2.9721679165959358e-03</internalNodes>
          <leafValues>
            -2.3082210123538971e-01 3.7254460155963898e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1182 5.4140096902847290e-01</internalNodes>
          <leafValues>
            -2.6627847924828529e-02 3.6189824342727661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1183 4.1346084326505661e-03</internalNodes>
          <leafValues>
            -7.0201739668846130e-02 1.2528741359710693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 2.7827892452478409e-02</internalNodes>
          <leafValues>
            2.5209130719304085e-02 -3.3198976516723633e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1184 6.5112888813018799e-02</internalNodes>
          <leafValues>
            -4.2405668646097183e-02 1.9686585664749146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1185 -3.3392687328159809e-04</internalNodes>
          <leafValues>
            6.8701773881912231e-02 -1.5046915411949158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1186 1.4395987987518311e-01</internalNodes>
          <leafValues>
            1.6264343634247780e-02 -5.3185367584228516e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1187 4.9526933580636978e-03</internalNodes>
          <leafValues>
            -4.3234102427959442e-02 2.0560143887996674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1188 2.8451872058212757e-03</internalNodes>
          <leafValues>
            -6.0117878019809723e-02 1.4963251352310181e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1189 -2.3851257562637329e-01</internalNodes>
          <leafValues>
            4.3784117698669434e-01 -2.0259490236639977e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -1.6232654452323914e-02</internalNodes>
          <leafValues>
            1.1143238097429276e-01 -7.9151816666126251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1190 4.0862226160243154e-04</internalNodes>
          <leafValues>
            -1.2136552482843399e-01 8.5308589041233063e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1191 -2.5477343797683716e-01</internalNodes>
          <leafValues>
            3.0196049809455872e-01 -3.3893138170242310e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1192 -2.7028243057429790e-03</internalNodes>
          <leafValues>
            1.2670680880546570e-01 -7.2347134351730347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1193 -1.8556494265794754e-02</internalNodes>
          <leafValues>
            -5.6089234352111816e-01 1.5446705743670464e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1194 -2.6785943657159805e-02</internalNodes>
          <leafValues>
            6.6234338283538818e-01 -1.5074602328240871e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1195 -1.0694038867950439e-01</internalNodes>
          <leafValues>
            -5.8377438783645630e-01 1.5528462827205658e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1196 4.6660318970680237e-02</internalNodes>
          <leafValues>
            2.6816150173544884e-02 -2.8943186998367310e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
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
          9 16 10 4 -1.</_>
        <_>
          9 18 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 6 11 -1.</_>
        <_>
          13 5 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 20 -1.</_>
        <_>
          3 0 3 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 8 7 -1.</_>
        <_>
          4 6 4 7 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 12 4 4 -1.</_>
        <_>
          7 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 11 -1.</_>
        <_>
          17 3 3 11 2.</_></rects>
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
          1 16 18 4 -1.</_>
        <_>
          1 18 18 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 4 -1.</_>
        <_>
          7 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 4 -1.</_>
        <_>
          1 2 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 4 15 -1.</_>
        <_>
          14 2 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 20 -1.</_>
        <_>
          18 0 2 20 2.</_></rects>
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
          0 8 6 12 -1.</_>
        <_>
          0 8 3 6 2.</_>
        <_>
          3 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 1 3 -1.</_>
        <_>
          12 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 8 -1.</_>
        <_>
          3 3 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 12 -1.</_>
        <_>
          3 4 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 9 -1.</_>
        <_>
          12 0 1 9 3.</_></rects>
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
          17 4 2 10 -1.</_>
        <_>
          18 4 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 8 6 -1.</_>
        <_>
          12 15 8 3 2.</_></rects>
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
          11 13 1 3 -1.</_>
        <_>
          11 14 1 1 3.</_></rects>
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
          13 9 4 6 -1.</_>
        <_>
          15 9 2 6 2.</_></rects>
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
          4 10 4 2 -1.</_>
        <_>
          6 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 11 -1.</_>
        <_>
          12 3 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 4 10 -1.</_>
        <_>
          17 3 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 17 -1.</_>
        <_>
          5 1 10 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 7 -1.</_>
        <_>
          3 5 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 9 4 -1.</_>
        <_>
          8 2 9 2 2.</_></rects>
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
          10 14 9 6 -1.</_>
        <_>
          10 17 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 4 2 -1.</_>
        <_>
          14 18 2 2 2.</_></rects>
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
          7 14 6 2 -1.</_>
        <_>
          7 15 6 1 2.</_></rects>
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
          0 2 6 7 -1.</_>
        <_>
          3 2 3 7 2.</_></rects>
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
          12 0 3 7 -1.</_>
        <_>
          13 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 1 4 -1.</_>
        <_>
          10 14 1 2 2.</_></rects>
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
          0 0 1 20 -1.</_>
        <_>
          0 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 11 12 -1.</_>
        <_>
          5 7 11 6 2.</_></rects>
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
          18 4 2 16 -1.</_>
        <_>
          19 4 1 16 2.</_></rects>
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
          11 4 4 12 -1.</_>
        <_>
          13 4 2 12 2.</_></rects>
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
          8 11 5 4 -1.</_>
        <_>
          8 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 8 -1.</_>
        <_>
          3 4 3 4 2.</_></rects>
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
          14 5 4 15 -1.</_>
        <_>
          16 5 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 9 10 -1.</_>
        <_>
          5 7 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 8 3 -1.</_>
        <_>
          12 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 2 20 -1.</_>
        <_>
          11 10 2 10 2.</_></rects>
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
          13 16 6 4 -1.</_>
        <_>
          13 16 3 2 2.</_>
        <_>
          16 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 3 2 -1.</_>
        <_>
          8 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 16 -1.</_>
        <_>
          2 4 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 4 4 -1.</_>
        <_>
          15 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 12 12 -1.</_>
        <_>
          2 11 12 6 2.</_></rects>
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
          7 16 4 2 -1.</_>
        <_>
          7 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 3 4 -1.</_>
        <_>
          11 2 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 3 5 -1.</_>
        <_>
          11 1 1 5 3.</_></rects>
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
          5 0 15 4 -1.</_>
        <_>
          5 2 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 6 -1.</_>
        <_>
          5 1 10 6 2.</_></rects>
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
          7 15 4 2 -1.</_>
        <_>
          7 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 4 5 -1.</_>
        <_>
          11 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 3 -1.</_>
        <_>
          10 2 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 4 10 -1.</_>
        <_>
          1 10 2 5 2.</_>
        <_>
          3 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 8 -1.</_>
        <_>
          15 12 2 4 2.</_>
        <_>
          17 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 3 3 -1.</_>
        <_>
          8 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 12 -1.</_>
        <_>
          2 4 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 18 -1.</_>
        <_>
          6 1 6 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 12 20 -1.</_>
        <_>
          6 5 12 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 14 8 -1.</_>
        <_>
          4 6 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 3 2 -1.</_>
        <_>
          10 1 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 8 16 -1.</_>
        <_>
          3 8 8 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 4 2 -1.</_>
        <_>
          13 14 2 2 2.</_></rects>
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
          13 0 3 14 -1.</_>
        <_>
          14 0 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 11 -1.</_>
        <_>
          18 6 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 4 9 -1.</_>
        <_>
          17 6 2 9 2.</_></rects>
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
          2 0 10 4 -1.</_>
        <_>
          2 0 5 2 2.</_>
        <_>
          7 2 5 2 2.</_></rects>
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
          7 13 2 2 -1.</_>
        <_>
          7 14 2 1 2.</_></rects>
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
          11 1 3 4 -1.</_>
        <_>
          12 1 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 4 -1.</_>
        <_>
          1 7 2 4 2.</_></rects>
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
          14 1 4 6 -1.</_>
        <_>
          14 1 2 3 2.</_>
        <_>
          16 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 3 2 -1.</_>
        <_>
          8 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 18 12 -1.</_>
        <_>
          0 12 18 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 1 -1.</_>
        <_>
          4 8 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 16 14 -1.</_>
        <_>
          4 2 8 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 18 -1.</_>
        <_>
          8 0 1 18 3.</_></rects>
      <tilted>0</tilted></_>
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
          6 12 4 4 -1.</_>
        <_>
          6 14 4 2 2.</_></rects>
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
          1 0 5 20 -1.</_>
        <_>
          1 5 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 3 4 -1.</_>
        <_>
          5 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 3 1 -1.</_>
        <_>
          10 13 1 1 3.</_></rects>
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
          11 13 2 2 -1.</_>
        <_>
          11 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 16 9 4 -1.</_>
        <_>
          9 18 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 4 15 -1.</_>
        <_>
          13 2 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 20 18 -1.</_>
        <_>
          5 2 10 18 2.</_></rects>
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
          2 0 4 8 -1.</_>
        <_>
          2 0 2 4 2.</_>
        <_>
          4 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 4 14 -1.</_>
        <_>
          9 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 9 14 -1.</_>
        <_>
          9 10 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 6 -1.</_>
        <_>
          7 11 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 4 2 -1.</_>
        <_>
          15 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 13 6 -1.</_>
        <_>
          3 3 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 6 4 -1.</_>
        <_>
          9 2 6 2 2.</_></rects>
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
          0 0 1 4 -1.</_>
        <_>
          0 1 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 4 8 -1.</_>
        <_>
          16 12 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 3 8 -1.</_>
        <_>
          9 9 1 8 3.</_></rects>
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
          6 16 2 4 -1.</_>
        <_>
          6 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 9 6 -1.</_>
        <_>
          0 16 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 2 9 -1.</_>
        <_>
          16 7 1 9 2.</_></rects>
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
          0 3 4 12 -1.</_>
        <_>
          2 3 2 12 2.</_></rects>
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
          7 2 9 16 -1.</_>
        <_>
          7 10 9 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 10 10 -1.</_>
        <_>
          5 9 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 16 10 -1.</_>
        <_>
          8 1 8 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 8 -1.</_>
        <_>
          5 0 10 8 2.</_></rects>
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
          16 1 4 19 -1.</_>
        <_>
          17 1 2 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 8 -1.</_>
        <_>
          9 14 3 4 2.</_></rects>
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
          18 0 2 20 -1.</_>
        <_>
          18 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 2 7 -1.</_>
        <_>
          15 7 1 7 2.</_></rects>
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
          7 16 2 1 -1.</_>
        <_>
          8 16 1 1 2.</_></rects>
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
          2 0 16 8 -1.</_>
        <_>
          6 0 8 8 2.</_></rects>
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
          8 12 2 2 -1.</_>
        <_>
          8 12 1 1 2.</_>
        <_>
          9 13 1 1 2.</_></rects>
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
          8 12 1 3 -1.</_>
        <_>
          8 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 3 12 -1.</_>
        <_>
          10 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          8 13 5 4 -1.</_>
        <_>
          8 15 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 8 6 -1.</_>
        <_>
          9 3 8 3 2.</_></rects>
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
          13 0 4 6 -1.</_>
        <_>
          13 0 2 3 2.</_>
        <_>
          15 3 2 3 2.</_></rects>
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
          0 14 8 6 -1.</_>
        <_>
          0 14 4 3 2.</_>
        <_>
          4 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 12 12 -1.</_>
        <_>
          4 12 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 6 2 -1.</_>
        <_>
          13 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 2 9 -1.</_>
        <_>
          19 5 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 15 -1.</_>
        <_>
          13 7 6 5 3.</_></rects>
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
          7 16 13 4 -1.</_>
        <_>
          7 17 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 3 5 -1.</_>
        <_>
          15 1 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 12 4 -1.</_>
        <_>
          5 8 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 18 6 2 -1.</_>
        <_>
          14 18 3 2 2.</_></rects>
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
          10 1 3 1 -1.</_>
        <_>
          11 1 1 1 3.</_></rects>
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
          0 13 20 6 -1.</_>
        <_>
          0 13 10 3 2.</_>
        <_>
          10 16 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 10 -1.</_>
        <_>
          16 0 2 10 3.</_></rects>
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
          9 6 4 12 -1.</_>
        <_>
          9 10 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 6 2 -1.</_>
        <_>
          6 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 12 1 -1.</_>
        <_>
          10 19 4 1 3.</_></rects>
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
          16 6 4 3 -1.</_>
        <_>
          16 7 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 4 -1.</_>
        <_>
          0 1 18 2 2.</_></rects>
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
          1 0 6 20 -1.</_>
        <_>
          3 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 4 1 -1.</_>
        <_>
          10 19 2 1 2.</_></rects>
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
          16 5 4 11 -1.</_>
        <_>
          17 5 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 3 2 -1.</_>
        <_>
          11 15 3 1 2.</_></rects>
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
          0 0 1 4 -1.</_>
        <_>
          0 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 4 3 -1.</_>
        <_>
          14 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 9 -1.</_>
        <_>
          2 2 2 9 2.</_></rects>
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
          5 13 2 2 -1.</_>
        <_>
          5 14 2 1 2.</_></rects>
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
          9 8 4 12 -1.</_>
        <_>
          9 11 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 4 -1.</_>
        <_>
          5 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 7 4 -1.</_>
        <_>
          4 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 15 6 -1.</_>
        <_>
          1 3 15 3 2.</_></rects>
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
          1 8 19 12 -1.</_>
        <_>
          1 14 19 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 6 4 -1.</_>
        <_>
          13 4 6 2 2.</_></rects>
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
          15 2 4 8 -1.</_>
        <_>
          15 2 2 4 2.</_>
        <_>
          17 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 6 17 -1.</_>
        <_>
          15 3 3 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 10 2 -1.</_>
        <_>
          6 19 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 1 3 -1.</_>
        <_>
          13 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 2 6 -1.</_>
        <_>
          17 3 1 3 2.</_>
        <_>
          18 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 4 8 -1.</_>
        <_>
          10 3 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 4 5 -1.</_>
        <_>
          8 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 4 7 -1.</_>
        <_>
          2 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 19 16 -1.</_>
        <_>
          0 5 19 8 2.</_></rects>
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
          0 0 19 6 -1.</_>
        <_>
          0 2 19 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 9 6 -1.</_>
        <_>
          1 13 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 2 1 -1.</_>
        <_>
          8 14 1 1 2.</_></rects>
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
          15 0 4 1 -1.</_>
        <_>
          17 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 13 14 -1.</_>
        <_>
          3 9 13 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 10 2 -1.</_>
        <_>
          1 1 5 1 2.</_>
        <_>
          6 2 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 13 8 -1.</_>
        <_>
          4 2 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 7 4 -1.</_>
        <_>
          1 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 3 7 -1.</_>
        <_>
          1 6 1 7 3.</_></rects>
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
          13 4 4 6 -1.</_>
        <_>
          15 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 3 13 -1.</_>
        <_>
          13 5 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 8 9 -1.</_>
        <_>
          14 11 4 9 2.</_></rects>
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
          2 0 18 5 -1.</_>
        <_>
          8 0 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 11 -1.</_>
        <_>
          16 0 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 9 -1.</_>
        <_>
          1 6 2 9 2.</_></rects>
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
          8 12 6 8 -1.</_>
        <_>
          10 12 2 8 3.</_></rects>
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
          0 9 8 11 -1.</_>
        <_>
          4 9 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 4 -1.</_>
        <_>
          6 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 12 -1.</_>
        <_>
          14 13 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 2 10 -1.</_>
        <_>
          18 3 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 13 4 -1.</_>
        <_>
          0 2 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 2 -1.</_>
        <_>
          9 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 12 12 -1.</_>
        <_>
          4 6 6 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 4 7 -1.</_>
        <_>
          14 1 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 11 14 -1.</_>
        <_>
          6 8 11 7 2.</_></rects>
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
          5 18 9 2 -1.</_>
        <_>
          8 18 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 4 4 -1.</_>
        <_>
          6 16 2 2 2.</_>
        <_>
          8 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 4 1 -1.</_>
        <_>
          8 15 2 1 2.</_></rects>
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
          0 4 4 11 -1.</_>
        <_>
          1 4 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 16 17 -1.</_>
        <_>
          8 2 8 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 9 6 -1.</_>
        <_>
          8 8 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 1 -1.</_>
        <_>
          8 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 1 2 -1.</_>
        <_>
          5 16 1 1 2.</_></rects>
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
          10 13 2 2 -1.</_>
        <_>
          10 14 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 5 -1.</_>
        <_>
          3 3 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 4 -1.</_>
        <_>
          13 0 3 2 2.</_>
        <_>
          16 2 3 2 2.</_></rects>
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
          15 0 5 4 -1.</_>
        <_>
          15 1 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 9 18 -1.</_>
        <_>
          10 6 9 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 12 4 -1.</_>
        <_>
          6 4 12 2 2.</_></rects>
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
          11 1 3 5 -1.</_>
        <_>
          12 1 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 8 -1.</_>
        <_>
          7 0 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 4 2 -1.</_>
        <_>
          3 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 6 11 -1.</_>
        <_>
          4 2 2 11 3.</_></rects>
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
          11 18 9 2 -1.</_>
        <_>
          11 19 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 7 -1.</_>
        <_>
          11 2 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 5 16 -1.</_>
        <_>
          6 5 5 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 2 10 -1.</_>
        <_>
          17 5 1 10 2.</_></rects>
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
          16 12 4 6 -1.</_>
        <_>
          16 12 2 3 2.</_>
        <_>
          18 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 6 3 -1.</_>
        <_>
          13 11 6 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 3 4 4 -1.</_>
        <_>
          0 3 2 2 2.</_>
        <_>
          2 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 9 4 -1.</_>
        <_>
          6 17 9 2 2.</_></rects>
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
          0 7 12 12 -1.</_>
        <_>
          0 11 12 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 7 2 -1.</_>
        <_>
          7 10 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 4 2 -1.</_>
        <_>
          9 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 6 3 -1.</_>
        <_>
          12 6 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 8 17 -1.</_>
        <_>
          9 3 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 17 2 -1.</_>
        <_>
          2 1 17 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 3 10 -1.</_>
        <_>
          18 6 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 4 3 -1.</_>
        <_>
          7 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 4 -1.</_>
        <_>
          7 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 4 18 -1.</_>
        <_>
          17 2 2 18 2.</_></rects>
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
          13 14 2 2 -1.</_>
        <_>
          13 15 2 1 2.</_></rects>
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
          11 13 2 2 -1.</_>
        <_>
          11 13 1 1 2.</_>
        <_>
          12 14 1 1 2.</_></rects>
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
          10 14 3 1 -1.</_>
        <_>
          11 14 1 1 3.</_></rects>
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
          10 12 2 8 -1.</_>
        <_>
          10 16 2 4 2.</_></rects>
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
          0 12 7 6 -1.</_>
        <_>
          0 15 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 2 4 -1.</_>
        <_>
          7 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 13 4 -1.</_>
        <_>
          2 17 13 2 2.</_></rects>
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
          11 1 9 2 -1.</_>
        <_>
          11 2 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 3 -1.</_>
        <_>
          14 2 6 1 3.</_></rects>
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
          0 0 4 12 -1.</_>
        <_>
          2 0 2 12 2.</_></rects>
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
          2 0 6 10 -1.</_>
        <_>
          4 0 2 10 3.</_></rects>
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
          15 5 3 12 -1.</_>
        <_>
          15 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 7 3 -1.</_>
        <_>
          11 13 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 4 4 -1.</_>
        <_>
          15 1 2 2 2.</_>
        <_>
          17 3 2 2 2.</_></rects>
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
          7 19 8 1 -1.</_>
        <_>
          9 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 14 4 -1.</_>
        <_>
          3 7 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 5 12 -1.</_>
        <_>
          9 9 5 6 2.</_></rects>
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
          5 0 15 12 -1.</_>
        <_>
          10 4 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 4 6 -1.</_>
        <_>
          10 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 20 2 -1.</_>
        <_>
          5 15 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 16 -1.</_>
        <_>
          5 1 5 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 4 3 -1.</_>
        <_>
          4 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 10 8 -1.</_>
        <_>
          3 6 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 14 -1.</_>
        <_>
          0 9 1 7 2.</_></rects>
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
          9 14 1 2 -1.</_>
        <_>
          9 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 1 9 -1.</_>
        <_>
          12 13 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 3 2 -1.</_>
        <_>
          10 16 3 1 2.</_></rects>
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
          15 1 3 6 -1.</_>
        <_>
          16 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 5 -1.</_>
        <_>
          17 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 7 -1.</_>
        <_>
          16 0 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 3 8 -1.</_>
        <_>
          17 0 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 17 4 1 -1.</_>
        <_>
          6 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 14 2 6 -1.</_>
        <_>
          15 14 1 3 2.</_>
        <_>
          16 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 11 -1.</_>
        <_>
          5 0 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 10 18 -1.</_>
        <_>
          4 0 5 9 2.</_>
        <_>
          9 9 5 9 2.</_></rects>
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
          6 9 6 8 -1.</_>
        <_>
          6 11 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 19 16 -1.</_>
        <_>
          1 12 19 8 2.</_></rects>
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
          11 2 4 8 -1.</_>
        <_>
          12 2 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 6 -1.</_>
        <_>
          16 0 4 6 2.</_></rects>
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
          19 2 1 18 -1.</_>
        <_>
          19 11 1 9 2.</_></rects>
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
          0 2 16 18 -1.</_>
        <_>
          4 2 8 18 2.</_></rects>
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
          0 0 2 2 -1.</_>
        <_>
          0 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 1 2 -1.</_>
        <_>
          1 1 1 1 2.</_></rects>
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
          7 11 13 9 -1.</_>
        <_>
          7 14 13 3 3.</_></rects>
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
          4 0 12 4 -1.</_>
        <_>
          4 2 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 4 4 -1.</_>
        <_>
          4 16 2 2 2.</_>
        <_>
          6 18 2 2 2.</_></rects>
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
          0 0 20 20 -1.</_>
        <_>
          5 0 10 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 2 8 -1.</_>
        <_>
          16 7 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 15 12 -1.</_>
        <_>
          4 8 15 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 3 15 -1.</_>
        <_>
          9 1 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 19 9 1 -1.</_>
        <_>
          12 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 3 14 -1.</_>
        <_>
          15 1 1 14 3.</_></rects>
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
          0 6 3 11 -1.</_>
        <_>
          1 6 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 7 -1.</_>
        <_>
          1 5 1 7 3.</_></rects>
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
          8 1 12 15 -1.</_>
        <_>
          12 6 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 2 -1.</_>
        <_>
          0 1 10 1 2.</_>
        <_>
          10 2 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 10 -1.</_>
        <_>
          1 0 2 5 2.</_>
        <_>
          3 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 3 6 -1.</_>
        <_>
          6 14 3 3 2.</_></rects>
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
          11 15 3 2 -1.</_>
        <_>
          11 16 3 1 2.</_></rects>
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
          17 1 3 5 -1.</_>
        <_>
          18 1 1 5 3.</_></rects>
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
          2 2 15 3 -1.</_>
        <_>
          2 3 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 10 -1.</_>
        <_>
          17 0 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 12 -1.</_>
        <_>
          15 8 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 4 8 -1.</_>
        <_>
          11 12 2 4 2.</_>
        <_>
          13 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 4 -1.</_>
        <_>
          12 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 4 -1.</_>
        <_>
          17 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 3 1 -1.</_>
        <_>
          12 16 1 1 3.</_></rects>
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
          15 7 4 4 -1.</_>
        <_>
          15 8 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 8 -1.</_>
        <_>
          3 0 2 4 2.</_>
        <_>
          5 4 2 4 2.</_></rects>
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
          11 14 1 2 -1.</_>
        <_>
          11 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 4 1 -1.</_>
        <_>
          13 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 5 12 -1.</_>
        <_>
          8 11 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 2 2 -1.</_>
        <_>
          12 1 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 4 2 -1.</_>
        <_>
          15 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 6 2 -1.</_>
        <_>
          16 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 3 8 -1.</_>
        <_>
          17 11 1 8 3.</_></rects>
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
          5 16 4 4 -1.</_>
        <_>
          5 17 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 4 -1.</_>
        <_>
          16 5 4 2 2.</_></rects>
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
          9 0 10 2 -1.</_>
        <_>
          9 0 5 1 2.</_>
        <_>
          14 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 4 9 -1.</_>
        <_>
          13 0 2 9 2.</_></rects>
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
          7 12 2 2 -1.</_>
        <_>
          7 12 1 1 2.</_>
        <_>
          8 13 1 1 2.</_></rects>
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
          13 16 4 4 -1.</_>
        <_>
          13 16 2 2 2.</_>
        <_>
          15 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 2 20 -1.</_>
        <_>
          16 0 1 20 2.</_></rects>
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
          11 11 8 1 -1.</_>
        <_>
          15 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 6 5 -1.</_>
        <_>
          6 0 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 7 -1.</_>
        <_>
          18 1 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 2 8 -1.</_>
        <_>
          16 12 1 4 2.</_>
        <_>
          17 16 1 4 2.</_></rects>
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
          10 12 2 8 -1.</_>
        <_>
          10 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 4 1 -1.</_>
        <_>
          7 15 2 1 2.</_></rects>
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
          11 16 4 1 -1.</_>
        <_>
          13 16 2 1 2.</_></rects>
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
          0 5 2 7 -1.</_>
        <_>
          1 5 1 7 2.</_></rects>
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
          18 0 2 2 -1.</_>
        <_>
          19 0 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 7 2 -1.</_>
        <_>
          13 14 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 2 -1.</_>
        <_>
          0 1 6 1 2.</_>
        <_>
          6 2 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 8 2 -1.</_>
        <_>
          10 3 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 4 16 -1.</_>
        <_>
          17 3 2 16 2.</_></rects>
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
          5 14 6 1 -1.</_>
        <_>
          8 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 8 1 -1.</_>
        <_>
          7 19 4 1 2.</_></rects>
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
          9 1 3 4 -1.</_>
        <_>
          10 1 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 16 -1.</_>
        <_>
          0 4 10 8 2.</_>
        <_>
          10 12 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 15 -1.</_>
        <_>
          14 7 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 10 6 -1.</_>
        <_>
          5 7 10 2 3.</_></rects>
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
          4 14 4 6 -1.</_>
        <_>
          4 14 2 3 2.</_>
        <_>
          6 17 2 3 2.</_></rects>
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
          1 8 11 12 -1.</_>
        <_>
          1 11 11 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 5 3 -1.</_>
        <_>
          13 5 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 19 4 -1.</_>
        <_>
          0 9 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 15 6 -1.</_>
        <_>
          0 2 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 17 4 -1.</_>
        <_>
          3 1 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 7 3 -1.</_>
        <_>
          2 2 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 3 4 -1.</_>
        <_>
          16 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 13 -1.</_>
        <_>
          1 4 2 13 2.</_></rects>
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
          6 12 6 8 -1.</_>
        <_>
          6 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 18 -1.</_>
        <_>
          0 9 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 3 7 -1.</_>
        <_>
          13 7 1 7 3.</_></rects>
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
          13 17 4 1 -1.</_>
        <_>
          15 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 8 12 -1.</_>
        <_>
          4 8 4 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 10 2 -1.</_>
        <_>
          10 14 5 1 2.</_>
        <_>
          15 15 5 1 2.</_></rects>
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
          1 0 4 20 -1.</_>
        <_>
          2 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 3 11 -1.</_>
        <_>
          14 5 1 11 3.</_></rects>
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
          16 14 4 6 -1.</_>
        <_>
          16 14 2 3 2.</_>
        <_>
          18 17 2 3 2.</_></rects>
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
          7 1 3 7 -1.</_>
        <_>
          8 1 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 6 -1.</_>
        <_>
          15 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 2 6 -1.</_>
        <_>
          1 2 1 3 2.</_>
        <_>
          2 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 2 -1.</_>
        <_>
          3 1 3 1 2.</_>
        <_>
          6 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 12 -1.</_>
        <_>
          7 10 4 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          2 16 18 4 -1.</_>
        <_>
          2 17 18 2 2.</_></rects>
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
          15 0 5 3 -1.</_>
        <_>
          15 1 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 18 3 -1.</_>
        <_>
          2 18 18 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 8 -1.</_>
        <_>
          13 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 9 12 -1.</_>
        <_>
          2 5 9 4 3.</_></rects>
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
          17 13 3 6 -1.</_>
        <_>
          18 13 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 2 -1.</_>
        <_>
          16 1 2 1 2.</_></rects>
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
          13 1 7 4 -1.</_>
        <_>
          13 2 7 2 2.</_></rects>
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
          2 12 6 1 -1.</_>
        <_>
          5 12 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 15 -1.</_>
        <_>
          7 0 6 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 4 6 -1.</_>
        <_>
          10 5 2 3 2.</_>
        <_>
          12 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 6 8 -1.</_>
        <_>
          3 7 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 9 9 -1.</_>
        <_>
          3 10 3 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 1 6 -1.</_>
        <_>
          4 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 8 2 4 -1.</_>
        <_>
          18 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 2 2 -1.</_>
        <_>
          9 13 1 1 2.</_>
        <_>
          10 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 8 -1.</_>
        <_>
          4 0 2 8 2.</_></rects>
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
          14 0 3 10 -1.</_>
        <_>
          15 0 1 10 3.</_></rects>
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
          0 4 4 4 -1.</_>
        <_>
          0 5 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 16 6 -1.</_>
        <_>
          2 5 8 3 2.</_>
        <_>
          10 8 8 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 12 4 -1.</_>
        <_>
          6 0 6 4 2.</_></rects>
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
          10 19 6 1 -1.</_>
        <_>
          12 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 3 4 -1.</_>
        <_>
          10 14 3 2 2.</_></rects>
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
          5 14 2 1 -1.</_>
        <_>
          6 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 6 6 -1.</_>
        <_>
          11 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 15 4 -1.</_>
        <_>
          1 3 15 2 2.</_></rects>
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
          16 10 4 5 -1.</_>
        <_>
          17 10 2 5 2.</_></rects>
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
          7 10 5 6 -1.</_>
        <_>
          7 12 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 3 7 -1.</_>
        <_>
          1 8 1 7 3.</_></rects>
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
          0 0 2 2 -1.</_>
        <_>
          1 0 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 6 2 -1.</_>
        <_>
          14 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 16 12 -1.</_>
        <_>
          4 14 16 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 18 4 -1.</_>
        <_>
          1 17 18 2 2.</_></rects>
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
          13 13 1 2 -1.</_>
        <_>
          13 14 1 1 2.</_></rects>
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
          0 2 4 10 -1.</_>
        <_>
          0 2 2 5 2.</_>
        <_>
          2 7 2 5 2.</_></rects>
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
          6 12 1 2 -1.</_>
        <_>
          6 13 1 1 2.</_></rects>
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
          8 2 4 5 -1.</_>
        <_>
          9 2 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 2 -1.</_>
        <_>
          12 0 3 1 2.</_>
        <_>
          15 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 6 2 -1.</_>
        <_>
          5 6 3 2 2.</_></rects>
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
          19 0 1 20 -1.</_>
        <_>
          19 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 11 14 -1.</_>
        <_>
          9 12 11 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 17 10 -1.</_>
        <_>
          0 10 17 5 2.</_></rects>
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
          8 10 11 3 -1.</_>
        <_>
          8 11 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 7 4 -1.</_>
        <_>
          4 3 7 2 2.</_></rects>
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
          0 9 13 9 -1.</_>
        <_>
          0 12 13 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 2 8 -1.</_>
        <_>
          5 8 2 4 2.</_></rects>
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
          6 11 8 4 -1.</_>
        <_>
          8 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 9 -1.</_>
        <_>
          7 0 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 9 3 -1.</_>
        <_>
          6 6 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 10 4 -1.</_>
        <_>
          6 7 5 2 2.</_>
        <_>
          11 9 5 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 19 4 -1.</_>
        <_>
          0 1 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 13 4 -1.</_>
        <_>
          3 1 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 3 17 -1.</_>
        <_>
          15 3 1 17 3.</_></rects>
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
          13 1 6 3 -1.</_>
        <_>
          13 2 6 1 3.</_></rects>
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
          10 15 5 2 -1.</_>
        <_>
          10 16 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 9 15 -1.</_>
        <_>
          14 8 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 4 -1.</_>
        <_>
          4 6 3 2 2.</_></rects>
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
          6 1 12 19 -1.</_>
        <_>
          12 1 6 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 4 1 -1.</_>
        <_>
          14 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 16 3 4 -1.</_>
        <_>
          15 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 3 5 -1.</_>
        <_>
          17 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 10 6 -1.</_>
        <_>
          2 10 5 3 2.</_>
        <_>
          7 13 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 6 2 -1.</_>
        <_>
          4 15 2 2 3.</_></rects>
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
          18 2 2 1 -1.</_>
        <_>
          19 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 2 6 -1.</_>
        <_>
          2 12 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 3 4 -1.</_>
        <_>
          2 7 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 3 11 -1.</_>
        <_>
          2 1 1 11 3.</_></rects>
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
          8 19 12 1 -1.</_>
        <_>
          11 19 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 15 -1.</_>
        <_>
          18 1 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 3 12 -1.</_>
        <_>
          12 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 2 -1.</_>
        <_>
          12 13 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 3 -1.</_>
        <_>
          1 8 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 2 11 -1.</_>
        <_>
          12 2 1 11 2.</_></rects>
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
          3 2 14 10 -1.</_>
        <_>
          3 2 7 5 2.</_>
        <_>
          10 7 7 5 2.</_></rects>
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
          10 3 4 14 -1.</_>
        <_>
          11 3 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 6 2 -1.</_>
        <_>
          9 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 8 4 -1.</_>
        <_>
          9 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 3 2 -1.</_>
        <_>
          1 10 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 3 1 -1.</_>
        <_>
          11 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 8 3 -1.</_>
        <_>
          2 3 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 6 -1.</_>
        <_>
          9 2 2 3 2.</_>
        <_>
          11 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 6 2 -1.</_>
        <_>
          11 11 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 5 -1.</_>
        <_>
          13 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 19 -1.</_>
        <_>
          16 0 2 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 15 3 -1.</_>
        <_>
          1 3 15 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 16 1 4 -1.</_>
        <_>
          14 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 4 4 -1.</_>
        <_>
          10 1 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 4 18 -1.</_>
        <_>
          10 2 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 4 1 -1.</_>
        <_>
          10 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 14 4 -1.</_>
        <_>
          4 8 14 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 3 -1.</_>
        <_>
          8 0 6 3 3.</_></rects>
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
          16 3 4 8 -1.</_>
        <_>
          17 3 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 6 1 -1.</_>
        <_>
          10 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 8 2 -1.</_>
        <_>
          3 2 8 1 2.</_></rects>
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
          7 0 4 4 -1.</_>
        <_>
          8 0 2 4 2.</_></rects>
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
          0 16 20 1 -1.</_>
        <_>
          10 16 10 1 2.</_></rects>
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
          3 0 8 2 -1.</_>
        <_>
          3 0 4 1 2.</_>
        <_>
          7 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 5 2 -1.</_>
        <_>
          6 13 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 13 2 -1.</_>
        <_>
          4 13 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 2 4 -1.</_>
        <_>
          8 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 5 4 -1.</_>
        <_>
          13 18 5 2 2.</_></rects>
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
          6 0 8 4 -1.</_>
        <_>
          8 0 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 1 8 -1.</_>
        <_>
          9 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 1 -1.</_>
        <_>
          11 0 9 1 2.</_></rects>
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
          3 0 6 20 -1.</_>
        <_>
          5 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 17 16 -1.</_>
        <_>
          1 5 17 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 1 20 -1.</_>
        <_>
          2 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 4 9 -1.</_>
        <_>
          2 4 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 5 4 -1.</_>
        <_>
          13 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 5 6 -1.</_>
        <_>
          8 17 5 3 2.</_></rects>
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
          5 13 2 1 -1.</_>
        <_>
          6 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 4 3 -1.</_>
        <_>
          9 1 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 6 -1.</_>
        <_>
          1 3 1 3 2.</_>
        <_>
          2 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 6 12 -1.</_>
        <_>
          9 5 3 6 2.</_>
        <_>
          12 11 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 4 5 -1.</_>
        <_>
          17 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 3 9 -1.</_>
        <_>
          14 3 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 14 3 -1.</_>
        <_>
          2 1 14 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 17 14 -1.</_>
        <_>
          3 9 17 7 2.</_></rects>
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
          3 6 16 14 -1.</_>
        <_>
          3 13 16 7 2.</_></rects>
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
          5 0 15 18 -1.</_>
        <_>
          10 6 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 6 -1.</_>
        <_>
          14 3 3 3 2.</_>
        <_>
          17 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 4 -1.</_>
        <_>
          2 3 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 4 -1.</_>
        <_>
          9 0 1 4 3.</_></rects>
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
          18 10 1 3 -1.</_>
        <_>
          18 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 6 6 -1.</_>
        <_>
          0 6 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 14 -1.</_>
        <_>
          5 0 10 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 4 -1.</_>
        <_>
          8 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 7 6 -1.</_>
        <_>
          0 9 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 12 -1.</_>
        <_>
          9 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 11 2 -1.</_>
        <_>
          7 7 11 1 2.</_></rects>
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
          4 19 15 1 -1.</_>
        <_>
          9 19 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 5 12 -1.</_>
        <_>
          9 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 15 -1.</_>
        <_>
          14 0 1 15 2.</_></rects>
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
          16 0 4 6 -1.</_>
        <_>
          16 0 2 3 2.</_>
        <_>
          18 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 6 -1.</_>
        <_>
          12 0 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 6 -1.</_>
        <_>
          10 3 2 3 2.</_>
        <_>
          12 6 2 3 2.</_></rects>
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
          9 4 3 9 -1.</_>
        <_>
          9 7 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 9 9 -1.</_>
        <_>
          6 7 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 18 14 -1.</_>
        <_>
          1 6 9 7 2.</_>
        <_>
          10 13 9 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 6 -1.</_>
        <_>
          4 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 17 4 -1.</_>
        <_>
          2 16 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 3 1 -1.</_>
        <_>
          11 15 1 1 3.</_></rects>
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
          17 12 2 8 -1.</_>
        <_>
          17 12 1 4 2.</_>
        <_>
          18 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 4 -1.</_>
        <_>
          0 4 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 10 4 -1.</_>
        <_>
          10 15 5 2 2.</_>
        <_>
          15 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 10 -1.</_>
        <_>
          9 0 3 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 7 3 -1.</_>
        <_>
          12 1 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 14 18 -1.</_>
        <_>
          8 0 7 18 2.</_></rects>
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
          13 11 1 8 -1.</_>
        <_>
          13 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 2 8 -1.</_>
        <_>
          8 10 1 8 2.</_></rects>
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
          0 1 3 18 -1.</_>
        <_>
          1 1 1 18 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 4 20 -1.</_>
        <_>
          0 0 2 10 2.</_>
        <_>
          2 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 0 5 4 -1.</_>
        <_>
          7 1 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 2 -1.</_>
        <_>
          0 0 6 1 2.</_>
        <_>
          6 1 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 1 3 -1.</_>
        <_>
          18 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 4 5 -1.</_>
        <_>
          12 8 2 5 2.</_></rects>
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
          9 12 2 8 -1.</_>
        <_>
          9 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 5 6 -1.</_>
        <_>
          8 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 1 6 -1.</_>
        <_>
          11 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 19 2 1 -1.</_>
        <_>
          15 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 6 4 -1.</_>
        <_>
          2 14 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 14 4 -1.</_>
        <_>
          3 5 7 2 2.</_>
        <_>
          10 7 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 10 4 -1.</_>
        <_>
          6 16 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 2 4 -1.</_>
        <_>
          3 16 1 2 2.</_>
        <_>
          4 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 10 -1.</_>
        <_>
          18 0 1 5 2.</_>
        <_>
          19 5 1 5 2.</_></rects>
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
          7 19 2 1 -1.</_>
        <_>
          8 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 18 9 -1.</_>
        <_>
          8 4 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 1 -1.</_>
        <_>
          7 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 20 -1.</_>
        <_>
          4 0 4 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 4 4 -1.</_>
        <_>
          14 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 3 4 -1.</_>
        <_>
          11 14 3 2 2.</_></rects>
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
          11 1 6 7 -1.</_>
        <_>
          13 1 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 3 3 -1.</_>
        <_>
          17 5 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 1 6 -1.</_>
        <_>
          0 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 2 -1.</_>
        <_>
          6 14 1 1 2.</_>
        <_>
          7 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 5 4 -1.</_>
        <_>
          10 17 5 2 2.</_></rects>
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
          7 12 8 8 -1.</_>
        <_>
          7 14 8 4 2.</_></rects>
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
          3 1 6 7 -1.</_>
        <_>
          5 1 2 7 3.</_></rects>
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
          9 8 4 12 -1.</_>
        <_>
          9 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 3 -1.</_>
        <_>
          18 7 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 4 6 -1.</_>
        <_>
          16 0 2 6 2.</_></rects>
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
          3 12 8 2 -1.</_>
        <_>
          7 12 4 2 2.</_></rects>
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
          0 2 6 18 -1.</_>
        <_>
          2 2 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 4 8 -1.</_>
        <_>
          2 5 2 8 2.</_></rects>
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
          1 1 9 2 -1.</_>
        <_>
          1 2 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 3 2 -1.</_>
        <_>
          8 17 3 1 2.</_></rects>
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
          2 15 12 2 -1.</_>
        <_>
          5 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 3 11 -1.</_>
        <_>
          1 5 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 3 11 -1.</_>
        <_>
          1 8 1 11 3.</_></rects>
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
          2 4 14 12 -1.</_>
        <_>
          2 7 14 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 6 4 -1.</_>
        <_>
          9 5 3 2 2.</_>
        <_>
          12 7 3 2 2.</_></rects>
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
          8 2 4 9 -1.</_>
        <_>
          10 2 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 18 -1.</_>
        <_>
          1 1 1 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 17 14 -1.</_>
        <_>
          1 9 17 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 13 4 7 -1.</_>
        <_>
          15 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 7 -1.</_>
        <_>
          17 0 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 2 8 -1.</_>
        <_>
          4 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 4 2 -1.</_>
        <_>
          14 17 2 2 2.</_></rects>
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
          14 19 4 1 -1.</_>
        <_>
          16 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 15 6 -1.</_>
        <_>
          8 16 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 4 -1.</_>
        <_>
          7 0 2 4 2.</_></rects>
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
          14 14 1 4 -1.</_>
        <_>
          14 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 11 6 -1.</_>
        <_>
          9 15 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 16 18 -1.</_>
        <_>
          8 2 8 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 2 -1.</_>
        <_>
          17 1 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 8 -1.</_>
        <_>
          14 2 3 4 2.</_>
        <_>
          17 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 5 6 -1.</_>
        <_>
          0 6 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 7 4 -1.</_>
        <_>
          1 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 3 -1.</_>
        <_>
          11 0 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 16 4 -1.</_>
        <_>
          2 5 8 2 2.</_>
        <_>
          10 7 8 2 2.</_></rects>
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
          2 0 10 2 -1.</_>
        <_>
          2 0 5 1 2.</_>
        <_>
          7 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 2 3 -1.</_>
        <_>
          11 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 19 4 1 -1.</_>
        <_>
          14 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 6 -1.</_>
        <_>
          14 0 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 6 -1.</_>
        <_>
          0 10 6 2 3.</_></rects>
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
          7 13 3 2 -1.</_>
        <_>
          7 14 3 1 2.</_></rects>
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
          6 14 9 3 -1.</_>
        <_>
          9 15 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 2 8 -1.</_>
        <_>
          10 12 2 4 2.</_></rects>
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
          6 18 4 2 -1.</_>
        <_>
          7 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 3 16 -1.</_>
        <_>
          2 4 3 8 2.</_></rects>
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
          0 7 2 4 -1.</_>
        <_>
          0 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 6 4 -1.</_>
        <_>
          3 10 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 16 -1.</_>
        <_>
          3 1 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 4 16 -1.</_>
        <_>
          11 4 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 2 4 -1.</_>
        <_>
          5 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 4 10 -1.</_>
        <_>
          13 15 4 5 2.</_></rects>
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
          5 12 6 4 -1.</_>
        <_>
          7 12 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 3 7 -1.</_>
        <_>
          18 8 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 4 -1.</_>
        <_>
          17 10 2 4 2.</_></rects>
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
          0 1 1 2 -1.</_>
        <_>
          0 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 6 2 -1.</_>
        <_>
          10 7 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 6 7 -1.</_>
        <_>
          10 4 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 3 6 -1.</_>
        <_>
          4 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 4 7 -1.</_>
        <_>
          14 13 2 7 2.</_></rects>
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
          18 3 2 11 -1.</_>
        <_>
          19 3 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 12 4 -1.</_>
        <_>
          8 0 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 2 1 -1.</_>
        <_>
          13 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 19 6 -1.</_>
        <_>
          0 16 19 2 3.</_></rects>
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
          1 3 4 4 -1.</_>
        <_>
          1 3 2 2 2.</_>
        <_>
          3 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 6 8 -1.</_>
        <_>
          6 14 6 4 2.</_></rects>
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
          0 4 8 16 -1.</_>
        <_>
          2 4 4 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 2 1 -1.</_>
        <_>
          1 17 1 1 2.</_></rects>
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
          13 0 6 5 -1.</_>
        <_>
          15 0 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 5 4 -1.</_>
        <_>
          7 15 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 1 12 -1.</_>
        <_>
          10 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 4 3 -1.</_>
        <_>
          14 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 3 9 -1.</_>
        <_>
          16 11 1 9 3.</_></rects>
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
          12 5 6 12 -1.</_>
        <_>
          12 11 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 8 -1.</_>
        <_>
          10 0 2 8 3.</_></rects>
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
          16 0 4 4 -1.</_>
        <_>
          16 0 2 2 2.</_>
        <_>
          18 2 2 2 2.</_></rects>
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
          11 0 9 2 -1.</_>
        <_>
          11 1 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 16 2 -1.</_>
        <_>
          1 1 16 1 2.</_></rects>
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
          0 11 6 3 -1.</_>
        <_>
          2 11 2 3 3.</_></rects>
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
          2 14 6 2 -1.</_>
        <_>
          5 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 9 18 -1.</_>
        <_>
          14 8 3 6 9.</_></rects>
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
          13 10 1 10 -1.</_>
        <_>
          13 15 1 5 2.</_></rects>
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
          8 19 8 1 -1.</_>
        <_>
          10 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 17 2 1 -1.</_>
        <_>
          15 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 6 4 -1.</_>
        <_>
          7 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 3 2 -1.</_>
        <_>
          8 14 1 2 3.</_></rects>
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
          3 3 8 6 -1.</_>
        <_>
          3 5 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 14 4 -1.</_>
        <_>
          4 6 7 2 2.</_>
        <_>
          11 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 8 12 -1.</_>
        <_>
          3 6 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 7 12 -1.</_>
        <_>
          12 8 7 4 3.</_></rects>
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
          17 10 1 3 -1.</_>
        <_>
          17 11 1 1 3.</_></rects>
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
          0 0 3 2 -1.</_>
        <_>
          0 1 3 1 2.</_></rects>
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
          0 3 4 3 -1.</_>
        <_>
          1 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 3 9 -1.</_>
        <_>
          3 0 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 0 3 4 -1.</_>
        <_>
          17 1 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 4 9 -1.</_>
        <_>
          6 10 2 9 2.</_></rects>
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
          5 11 4 4 -1.</_>
        <_>
          6 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 4 2 -1.</_>
        <_>
          9 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 5 12 -1.</_>
        <_>
          7 7 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 9 -1.</_>
        <_>
          8 3 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 16 6 -1.</_>
        <_>
          8 3 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 2 14 -1.</_>
        <_>
          16 3 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 2 6 -1.</_>
        <_>
          1 13 1 3 2.</_>
        <_>
          2 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 6 -1.</_>
        <_>
          15 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 4 6 -1.</_>
        <_>
          0 13 2 3 2.</_>
        <_>
          2 16 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 7 12 -1.</_>
        <_>
          7 10 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 6 6 -1.</_>
        <_>
          8 3 2 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 6 6 -1.</_>
        <_>
          9 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 1 8 -1.</_>
        <_>
          11 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 3 1 -1.</_>
        <_>
          8 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 9 5 -1.</_>
        <_>
          6 1 3 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 20 -1.</_>
        <_>
          1 0 9 10 2.</_>
        <_>
          10 10 9 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 1 4 -1.</_>
        <_>
          6 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 8 2 -1.</_>
        <_>
          10 1 4 1 2.</_>
        <_>
          14 2 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 4 3 -1.</_>
        <_>
          13 15 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 14 8 -1.</_>
        <_>
          6 14 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 9 -1.</_>
        <_>
          5 7 1 3 9.</_></rects>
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
          13 15 6 4 -1.</_>
        <_>
          13 17 6 2 2.</_></rects>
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
          10 12 10 8 -1.</_>
        <_>
          10 12 5 4 2.</_>
        <_>
          15 16 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 4 5 -1.</_>
        <_>
          4 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 2 3 -1.</_>
        <_>
          1 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 4 -1.</_>
        <_>
          9 9 2 2 2.</_>
        <_>
          11 11 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 12 1 -1.</_>
        <_>
          12 8 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 3 1 -1.</_>
        <_>
          12 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 6 15 -1.</_>
        <_>
          14 1 2 15 3.</_></rects>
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
          12 2 8 18 -1.</_>
        <_>
          14 2 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 4 17 -1.</_>
        <_>
          10 3 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 12 6 -1.</_>
        <_>
          4 2 6 3 2.</_>
        <_>
          10 5 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 16 12 -1.</_>
        <_>
          1 14 16 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 2 6 -1.</_>
        <_>
          5 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 6 -1.</_>
        <_>
          3 7 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 1 8 -1.</_>
        <_>
          5 7 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 3 15 -1.</_>
        <_>
          18 3 1 15 3.</_></rects>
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
          8 1 12 10 -1.</_>
        <_>
          8 1 6 5 2.</_>
        <_>
          14 6 6 5 2.</_></rects>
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
          1 5 3 11 -1.</_>
        <_>
          2 5 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 5 4 -1.</_>
        <_>
          7 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 12 -1.</_>
        <_>
          0 13 20 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 2 9 -1.</_>
        <_>
          18 6 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 2 -1.</_>
        <_>
          0 2 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 13 6 -1.</_>
        <_>
          2 3 13 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 3 8 -1.</_>
        <_>
          2 6 1 8 3.</_></rects>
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
          7 15 2 2 -1.</_>
        <_>
          7 16 2 1 2.</_></rects>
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
          2 19 18 1 -1.</_>
        <_>
          8 19 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 17 4 -1.</_>
        <_>
          1 17 17 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 12 1 -1.</_>
        <_>
          6 16 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 7 3 -1.</_>
        <_>
          7 18 7 1 3.</_></rects>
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
          9 6 4 14 -1.</_>
        <_>
          9 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 3 12 -1.</_>
        <_>
          14 1 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 4 6 -1.</_>
        <_>
          9 6 2 3 2.</_>
        <_>
          11 9 2 3 2.</_></rects>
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
          15 14 1 4 -1.</_>
        <_>
          15 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 3 3 -1.</_>
        <_>
          15 6 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 3 1 8 -1.</_>
        <_>
          15 7 1 4 2.</_></rects>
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
          3 16 4 4 -1.</_>
        <_>
          3 16 2 2 2.</_>
        <_>
          5 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 6 4 -1.</_>
        <_>
          1 3 3 2 2.</_>
        <_>
          4 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 5 2 -1.</_>
        <_>
          8 1 5 1 2.</_></rects>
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
          15 0 4 12 -1.</_>
        <_>
          15 0 2 6 2.</_>
        <_>
          17 6 2 6 2.</_></rects>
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
          5 7 12 2 -1.</_>
        <_>
          5 7 6 1 2.</_>
        <_>
          11 8 6 1 2.</_></rects>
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
          6 8 4 1 -1.</_>
        <_>
          8 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 3 3 -1.</_>
        <_>
          13 3 1 3 3.</_></rects>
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
          2 0 16 14 -1.</_>
        <_>
          6 0 8 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 12 12 -1.</_>
        <_>
          7 10 12 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 3 -1.</_>
        <_>
          5 1 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 2 1 -1.</_>
        <_>
          5 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 18 4 2 -1.</_>
        <_>
          6 18 2 2 2.</_></rects>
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
          10 6 1 14 -1.</_>
        <_>
          10 13 1 7 2.</_></rects>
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
          10 8 8 4 -1.</_>
        <_>
          10 8 4 2 2.</_>
        <_>
          14 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 3 1 -1.</_>
        <_>
          13 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 20 -1.</_>
        <_>
          2 0 2 10 2.</_>
        <_>
          4 10 2 10 2.</_></rects>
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
          5 0 5 3 -1.</_>
        <_>
          5 1 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 4 9 -1.</_>
        <_>
          12 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 2 -1.</_>
        <_>
          0 1 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 4 3 -1.</_>
        <_>
          2 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 16 -1.</_>
        <_>
          2 3 2 16 2.</_></rects>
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
          19 6 1 3 -1.</_>
        <_>
          19 7 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 3 9 -1.</_>
        <_>
          1 13 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 7 3 12 -1.</_>
        <_>
          12 7 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 8 -1.</_>
        <_>
          16 1 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 3 1 9 -1.</_>
        <_>
          17 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 8 -1.</_>
        <_>
          0 5 20 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 0 2 8 -1.</_>
        <_>
          2 0 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 11 -1.</_>
        <_>
          9 0 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 2 1 -1.</_>
        <_>
          16 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 13 4 -1.</_>
        <_>
          3 4 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 6 -1.</_>
        <_>
          10 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 2 -1.</_>
        <_>
          16 2 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 5 -1.</_>
        <_>
          10 0 2 5 3.</_></rects>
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
          16 12 1 3 -1.</_>
        <_>
          16 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 12 3 -1.</_>
        <_>
          12 9 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 3 -1.</_>
        <_>
          10 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 12 18 -1.</_>
        <_>
          8 2 6 9 2.</_>
        <_>
          14 11 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 10 4 6 -1.</_>
        <_>
          16 13 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 1 8 -1.</_>
        <_>
          6 12 1 4 2.</_></rects>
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
          16 9 2 8 -1.</_>
        <_>
          16 9 1 4 2.</_>
        <_>
          17 13 1 4 2.</_></rects>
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
          1 0 3 20 -1.</_>
        <_>
          2 0 1 20 3.</_></rects>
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
          3 8 6 11 -1.</_>
        <_>
          5 8 2 11 3.</_></rects>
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
          15 15 4 4 -1.</_>
        <_>
          15 15 2 2 2.</_>
        <_>
          17 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 4 -1.</_>
        <_>
          16 2 2 2 2.</_>
        <_>
          18 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 3 6 -1.</_>
        <_>
          2 10 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 5 15 -1.</_>
        <_>
          14 5 5 5 3.</_></rects>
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
          8 16 6 4 -1.</_>
        <_>
          8 17 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 14 -1.</_>
        <_>
          2 3 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 9 18 -1.</_>
        <_>
          11 11 9 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 3 4 -1.</_>
        <_>
          9 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 10 6 -1.</_>
        <_>
          8 11 10 2 3.</_></rects>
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
          10 16 6 1 -1.</_>
        <_>
          13 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 5 4 -1.</_>
        <_>
          8 17 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 2 -1.</_>
        <_>
          18 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 6 6 -1.</_>
        <_>
          10 16 2 2 9.</_></rects>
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
          11 0 8 7 -1.</_>
        <_>
          13 0 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 12 6 8 -1.</_>
        <_>
          9 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 6 8 -1.</_>
        <_>
          5 14 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 6 1 -1.</_>
        <_>
          9 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 1 9 -1.</_>
        <_>
          4 14 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 2 10 -1.</_>
        <_>
          0 10 1 5 2.</_>
        <_>
          1 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 2 8 -1.</_>
        <_>
          3 11 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 1 14 -1.</_>
        <_>
          2 9 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 2 -1.</_>
        <_>
          2 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 10 -1.</_>
        <_>
          7 1 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 3 4 -1.</_>
        <_>
          17 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 8 8 -1.</_>
        <_>
          6 16 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 5 4 -1.</_>
        <_>
          12 16 5 2 2.</_></rects>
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
          0 6 3 5 -1.</_>
        <_>
          1 6 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 2 -1.</_>
        <_>
          1 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 4 12 -1.</_>
        <_>
          3 8 2 12 2.</_></rects>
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
          17 11 3 5 -1.</_>
        <_>
          18 11 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 1 20 -1.</_>
        <_>
          18 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 2 8 -1.</_>
        <_>
          19 5 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 6 -1.</_>
        <_>
          0 3 20 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 18 -1.</_>
        <_>
          0 0 1 9 2.</_>
        <_>
          1 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 10 2 -1.</_>
        <_>
          9 1 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 7 4 -1.</_>
        <_>
          0 6 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 3 14 -1.</_>
        <_>
          14 3 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 11 -1.</_>
        <_>
          11 0 1 11 3.</_></rects>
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
          0 7 5 4 -1.</_>
        <_>
          0 8 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 15 12 -1.</_>
        <_>
          0 14 15 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 1 6 -1.</_>
        <_>
          6 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 4 -1.</_>
        <_>
          6 11 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 14 4 -1.</_>
        <_>
          3 4 7 2 2.</_>
        <_>
          10 6 7 2 2.</_></rects>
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
          10 17 6 3 -1.</_>
        <_>
          12 17 2 3 3.</_></rects>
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
          7 9 4 2 -1.</_>
        <_>
          9 9 2 2 2.</_></rects>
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
          11 16 4 2 -1.</_>
        <_>
          11 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 6 10 -1.</_>
        <_>
          15 0 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 8 7 -1.</_>
        <_>
          14 5 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 11 3 -1.</_>
        <_>
          7 11 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 3 -1.</_>
        <_>
          8 1 6 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 7 -1.</_>
        <_>
          8 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 8 -1.</_>
        <_>
          0 2 4 4 2.</_>
        <_>
          4 6 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 8 6 -1.</_>
        <_>
          3 16 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 4 2 -1.</_>
        <_>
          3 13 2 2 2.</_></rects>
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
          4 12 4 5 -1.</_>
        <_>
          6 12 2 5 2.</_></rects>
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
          16 5 1 8 -1.</_>
        <_>
          16 9 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 12 4 -1.</_>
        <_>
          5 7 6 2 2.</_>
        <_>
          11 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 5 8 -1.</_>
        <_>
          0 13 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 12 1 -1.</_>
        <_>
          6 19 6 1 2.</_></rects>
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
          8 8 6 3 -1.</_>
        <_>
          8 9 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 14 2 -1.</_>
        <_>
          1 8 7 1 2.</_>
        <_>
          8 9 7 1 2.</_></rects>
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
          8 11 7 4 -1.</_>
        <_>
          8 13 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 15 18 -1.</_>
        <_>
          8 8 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 8 3 -1.</_>
        <_>
          6 11 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 16 1 -1.</_>
        <_>
          8 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          16 0 2 15 -1.</_>
        <_>
          16 5 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 14 2 -1.</_>
        <_>
          1 2 7 1 2.</_>
        <_>
          8 3 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 6 -1.</_>
        <_>
          0 4 8 2 3.</_></rects>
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
          16 14 4 5 -1.</_>
        <_>
          17 14 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 15 -1.</_>
        <_>
          15 7 2 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 5 3 -1.</_>
        <_>
          15 12 5 1 3.</_></rects>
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
          18 11 1 3 -1.</_>
        <_>
          18 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 4 6 -1.</_>
        <_>
          7 4 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 6 -1.</_>
        <_>
          5 3 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 6 15 -1.</_>
        <_>
          6 6 6 5 3.</_></rects>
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
          2 11 12 8 -1.</_>
        <_>
          2 13 12 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 3 15 -1.</_>
        <_>
          1 0 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 5 -1.</_>
        <_>
          6 1 6 5 2.</_></rects>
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
          8 1 12 8 -1.</_>
        <_>
          11 1 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 2 6 -1.</_>
        <_>
          10 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 10 2 -1.</_>
        <_>
          5 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 9 3 -1.</_>
        <_>
          9 15 3 3 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 11 1 2 -1.</_>
        <_>
          7 12 1 1 2.</_></rects>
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
          0 0 18 1 -1.</_>
        <_>
          9 0 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 2 5 -1.</_>
        <_>
          1 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 4 1 -1.</_>
        <_>
          15 16 2 1 2.</_></rects>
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
          16 9 4 7 -1.</_>
        <_>
          17 9 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 1 2 -1.</_>
        <_>
          6 12 1 1 2.</_></rects>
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
          16 16 2 4 -1.</_>
        <_>
          16 17 2 2 2.</_></rects>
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
          11 12 2 2 -1.</_>
        <_>
          11 12 1 1 2.</_>
        <_>
          12 13 1 1 2.</_></rects>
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
          6 7 12 4 -1.</_>
        <_>
          6 7 6 2 2.</_>
        <_>
          12 9 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 10 1 -1.</_>
        <_>
          11 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 18 2 -1.</_>
        <_>
          11 16 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 2 9 -1.</_>
        <_>
          4 12 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 12 8 -1.</_>
        <_>
          4 4 6 4 2.</_>
        <_>
          10 8 6 4 2.</_></rects>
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
          8 13 2 2 -1.</_>
        <_>
          8 13 1 1 2.</_>
        <_>
          9 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 11 2 -1.</_>
        <_>
          1 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 13 4 -1.</_>
        <_>
          4 1 13 2 2.</_></rects>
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
          0 3 13 6 -1.</_>
        <_>
          0 5 13 2 3.</_></rects>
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
          5 12 3 8 -1.</_>
        <_>
          5 14 3 4 2.</_></rects>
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
          9 10 1 2 -1.</_>
        <_>
          9 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 6 4 -1.</_>
        <_>
          4 8 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 4 4 -1.</_>
        <_>
          6 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 8 6 -1.</_>
        <_>
          7 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 4 2 -1.</_>
        <_>
          14 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 4 16 -1.</_>
        <_>
          14 4 2 16 2.</_></rects>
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
          12 0 6 4 -1.</_>
        <_>
          14 0 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 3 5 -1.</_>
        <_>
          15 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 19 6 -1.</_>
        <_>
          0 6 19 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 4 4 -1.</_>
        <_>
          5 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 13 6 -1.</_>
        <_>
          4 17 13 3 2.</_></rects>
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
          12 16 8 2 -1.</_>
        <_>
          12 16 4 1 2.</_>
        <_>
          16 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 12 12 -1.</_>
        <_>
          7 2 6 6 2.</_>
        <_>
          13 8 6 6 2.</_></rects>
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
          1 9 4 4 -1.</_>
        <_>
          1 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 3 12 -1.</_>
        <_>
          4 9 1 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 9 6 -1.</_>
        <_>
          9 16 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 4 7 -1.</_>
        <_>
          4 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 4 -1.</_>
        <_>
          6 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 6 4 12 -1.</_>
        <_>
          11 10 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 10 6 -1.</_>
        <_>
          7 9 10 2 3.</_></rects>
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
          10 14 3 4 -1.</_>
        <_>
          10 16 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 7 4 -1.</_>
        <_>
          12 2 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 18 -1.</_>
        <_>
          8 6 5 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 6 6 -1.</_>
        <_>
          7 12 6 3 2.</_></rects>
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
          11 9 8 1 -1.</_>
        <_>
          15 9 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 2 3 -1.</_>
        <_>
          17 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 8 3 8 -1.</_>
        <_>
          18 8 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 3 12 -1.</_>
        <_>
          9 9 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 4 6 -1.</_>
        <_>
          8 5 4 2 3.</_></rects>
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
          1 0 1 4 -1.</_>
        <_>
          1 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 16 4 -1.</_>
        <_>
          4 7 16 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 12 4 -1.</_>
        <_>
          6 7 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 2 4 -1.</_>
        <_>
          2 3 1 2 2.</_>
        <_>
          3 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 6 1 -1.</_>
        <_>
          10 16 3 1 2.</_></rects>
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
          12 11 1 6 -1.</_>
        <_>
          12 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 3 12 -1.</_>
        <_>
          16 11 1 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 4 11 -1.</_>
        <_>
          17 9 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 9 3 -1.</_>
        <_>
          11 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 9 3 -1.</_>
        <_>
          7 18 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 2 4 -1.</_>
        <_>
          1 4 1 2 2.</_>
        <_>
          2 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 12 3 -1.</_>
        <_>
          8 18 12 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 12 2 -1.</_>
        <_>
          6 17 6 1 2.</_>
        <_>
          12 18 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 7 8 -1.</_>
        <_>
          5 16 7 4 2.</_></rects>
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
          3 19 12 1 -1.</_>
        <_>
          7 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 8 4 7 -1.</_>
        <_>
          16 8 2 7 2.</_></rects>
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
          11 0 4 13 -1.</_>
        <_>
          13 0 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 3 9 -1.</_>
        <_>
          2 6 1 9 3.</_></rects>
      <tilted>0</tilted></_>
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
          13 15 2 2 -1.</_>
        <_>
          13 15 1 1 2.</_>
        <_>
          14 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 3 12 -1.</_>
        <_>
          17 5 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 5 -1.</_>
        <_>
          6 0 6 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 6 -1.</_>
        <_>
          0 4 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 7 2 -1.</_>
        <_>
          12 16 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 4 3 -1.</_>
        <_>
          7 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 6 -1.</_>
        <_>
          3 0 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 3 5 -1.</_>
        <_>
          2 6 1 5 3.</_></rects>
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
          11 17 2 2 -1.</_>
        <_>
          11 17 1 1 2.</_>
        <_>
          12 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 4 9 -1.</_>
        <_>
          14 11 2 9 2.</_></rects>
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
          1 0 2 2 -1.</_>
        <_>
          1 0 1 1 2.</_>
        <_>
          2 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 16 4 2 -1.</_>
        <_>
          15 16 2 1 2.</_>
        <_>
          17 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 15 6 -1.</_>
        <_>
          5 10 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 14 14 -1.</_>
        <_>
          6 13 14 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 6 3 -1.</_>
        <_>
          14 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 8 14 -1.</_>
        <_>
          6 8 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 6 8 -1.</_>
        <_>
          12 7 3 4 2.</_>
        <_>
          15 11 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 12 8 -1.</_>
        <_>
          0 2 12 4 2.</_></rects>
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
          0 0 1 16 -1.</_>
        <_>
          0 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 2 3 -1.</_>
        <_>
          17 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 2 4 -1.</_>
        <_>
          13 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 16 2 4 -1.</_>
        <_>
          16 16 1 2 2.</_>
        <_>
          17 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 17 12 3 -1.</_>
        <_>
          12 18 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 13 4 6 -1.</_>
        <_>
          12 15 4 2 3.</_></rects>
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
          13 0 6 2 -1.</_>
        <_>
          13 0 3 1 2.</_>
        <_>
          16 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 15 15 -1.</_>
        <_>
          10 5 5 5 9.</_></rects>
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
          0 0 20 2 -1.</_>
        <_>
          0 1 20 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 2 1 -1.</_>
        <_>
          2 1 1 1 2.</_></rects>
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
          13 16 2 4 -1.</_>
        <_>
          13 16 1 2 2.</_>
        <_>
          14 18 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 14 -1.</_>
        <_>
          3 1 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 3 8 -1.</_>
        <_>
          13 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 19 4 1 -1.</_>
        <_>
          4 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 2 3 -1.</_>
        <_>
          5 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 4 1 -1.</_>
        <_>
          6 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 2 2 -1.</_>
        <_>
          5 10 1 1 2.</_>
        <_>
          6 11 1 1 2.</_></rects>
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
          2 13 3 7 -1.</_>
        <_>
          3 13 1 7 3.</_></rects>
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
          18 5 2 6 -1.</_>
        <_>
          19 5 1 6 2.</_></rects>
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
          18 1 2 4 -1.</_>
        <_>
          19 1 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 5 4 -1.</_>
        <_>
          0 7 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 10 5 -1.</_>
        <_>
          11 3 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 2 7 -1.</_>
        <_>
          12 12 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 1 4 -1.</_>
        <_>
          0 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 2 8 -1.</_>
        <_>
          3 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 10 6 -1.</_>
        <_>
          6 5 5 3 2.</_>
        <_>
          11 8 5 3 2.</_></rects>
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
          0 4 17 12 -1.</_>
        <_>
          0 8 17 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 12 2 -1.</_>
        <_>
          2 18 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 4 10 -1.</_>
        <_>
          9 15 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 8 -1.</_>
        <_>
          10 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 2 6 -1.</_>
        <_>
          3 12 1 6 2.</_></rects>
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
          3 13 4 2 -1.</_>
        <_>
          3 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 12 15 -1.</_>
        <_>
          6 7 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 8 2 -1.</_>
        <_>
          12 19 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 14 8 -1.</_>
        <_>
          4 15 14 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 8 10 12 -1.</_>
        <_>
          6 8 5 6 2.</_>
        <_>
          11 14 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 3 8 -1.</_>
        <_>
          3 7 1 8 3.</_></rects>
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
          13 1 6 12 -1.</_>
        <_>
          15 5 2 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 6 1 -1.</_>
        <_>
          6 13 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 14 13 -1.</_>
        <_>
          8 1 7 13 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 2 6 6 -1.</_>
        <_>
          9 2 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 8 1 -1.</_>
        <_>
          13 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 5 12 -1.</_>
        <_>
          4 11 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 10 2 -1.</_>
        <_>
          5 6 5 2 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
