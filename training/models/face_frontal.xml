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
  <stageNum>18</stageNum>
  <stages>
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.2893885225057602e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 1.6573430970311165e-02</internalNodes>
          <leafValues>
            -3.9495131373405457e-01 6.6924887895584106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 -4.5141223818063736e-02</internalNodes>
          <leafValues>
            6.2516033649444580e-01 -3.0866670608520508e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -1.2795176357030869e-02</internalNodes>
          <leafValues>
            6.2046116590499878e-01 -2.1502548456192017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -1.3526489026844501e-02</internalNodes>
          <leafValues>
            5.3876012563705444e-01 -2.2671025991439819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1.5188360586762428e-02</internalNodes>
          <leafValues>
            -2.6021927595138550e-01 6.0169392824172974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 1.1974319815635681e-02</internalNodes>
          <leafValues>
            -1.4020591974258423e-01 5.9020745754241943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -4.2890999466180801e-03</internalNodes>
          <leafValues>
            3.0560910701751709e-01 -3.4358921647071838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -9.2130843549966812e-03</internalNodes>
          <leafValues>
            4.7344130277633667e-01 -2.1195085346698761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 1.5894813463091850e-02</internalNodes>
          <leafValues>
            -1.3885961472988129e-01 5.9641456604003906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -2.1798668429255486e-02</internalNodes>
          <leafValues>
            4.9144268035888672e-01 -2.2102528810501099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.8437648192048073e-02</internalNodes>
          <leafValues>
            4.8907926678657532e-01 -1.6277506947517395e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.3159492239356041e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 11 -1.0841877013444901e-01</internalNodes>
          <leafValues>
            7.3009639978408813e-01 -3.9334487915039062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 5.1832556724548340e-02</internalNodes>
          <leafValues>
            -2.9279011487960815e-01 5.9765350818634033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -8.4737792611122131e-02</internalNodes>
          <leafValues>
            6.9296401739120483e-01 -2.4252107739448547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 2.0786136388778687e-01</internalNodes>
          <leafValues>
            -1.2628298997879028e-01 6.4683765172958374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 4.3982714414596558e-02</internalNodes>
          <leafValues>
            -1.8885062634944916e-01 5.1707208156585693e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 6.9259910378605127e-04</internalNodes>
          <leafValues>
            1.4854954183101654e-01 -5.6991386413574219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -5.3218624088913202e-04</internalNodes>
          <leafValues>
            -5.9614676237106323e-01 2.1721462905406952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -2.9908262193202972e-02</internalNodes>
          <leafValues>
            4.0714865922927856e-01 -2.6918208599090576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -1.2054169923067093e-01</internalNodes>
          <leafValues>
            6.8522572517395020e-01 -6.8071968853473663e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 4.9049025401473045e-03</internalNodes>
          <leafValues>
            -1.9563384354114532e-01 3.2860592007637024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 4.0614744648337364e-04</internalNodes>
          <leafValues>
            1.4936283230781555e-01 -4.7619232535362244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -2.6380261988379061e-04</internalNodes>
          <leafValues>
            -4.2670974135398865e-01 1.6718785464763641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 9.5159178599715233e-03</internalNodes>
          <leafValues>
            -1.8080063164234161e-01 3.5908943414688110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -3.0304759275168180e-03</internalNodes>
          <leafValues>
            -5.6502562761306763e-01 1.1540941148996353e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.3991627208888531e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 23 3.4873813390731812e-02</internalNodes>
          <leafValues>
            -3.7763300538063049e-01 5.1222383975982666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 1.0474569164216518e-02</internalNodes>
          <leafValues>
            -3.5475465655326843e-01 4.2394384741783142e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 1.0772619396448135e-02</internalNodes>
          <leafValues>
            -2.5281366705894470e-01 4.8483839631080627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 4.6553504467010498e-01</internalNodes>
          <leafValues>
            -1.7747487127780914e-01 6.2782108783721924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -2.5014564394950867e-02</internalNodes>
          <leafValues>
            4.7907540202140808e-01 -1.7473642528057098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.5395956579595804e-03</internalNodes>
          <leafValues>
            3.0110165476799011e-01 -2.4406501650810242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -3.4048255532979965e-02</internalNodes>
          <leafValues>
            5.1287823915481567e-01 -1.1985210329294205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -9.5172077417373657e-03</internalNodes>
          <leafValues>
            4.6966543793678284e-01 -1.6613140702247620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 5.6464457884430885e-03</internalNodes>
          <leafValues>
            -1.8429708480834961e-01 3.4697371721267700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 5.0828349776566029e-03</internalNodes>
          <leafValues>
            -1.9530570507049561e-01 3.2331886887550354e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -3.7981998920440674e-01</internalNodes>
          <leafValues>
            5.0125253200531006e-01 -9.8438307642936707e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 2.5667283684015274e-02</internalNodes>
          <leafValues>
            -2.2198212146759033e-01 3.2585626840591431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 4.2528072372078896e-03</internalNodes>
          <leafValues>
            -1.1497014760971069e-01 4.2076817154884338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 6.1165019869804382e-03</internalNodes>
          <leafValues>
            9.7370050847530365e-02 -6.5310853719711304e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 1.0533061809837818e-02</internalNodes>
          <leafValues>
            5.8124426752328873e-02 -6.6720843315124512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 -3.0427407473325729e-02</internalNodes>
          <leafValues>
            2.8249475359916687e-01 -1.6422922909259796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -1.0177689790725708e-01</internalNodes>
          <leafValues>
            4.4105541706085205e-01 -1.5637823939323425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -5.9096394106745720e-03</internalNodes>
          <leafValues>
            2.9344144463539124e-01 -1.6431418061256409e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -4.0691488538868725e-04</internalNodes>
          <leafValues>
            2.2566837072372437e-01 -2.2847874462604523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -6.3816858455538750e-03</internalNodes>
          <leafValues>
            -5.8289486169815063e-01 9.4292744994163513e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 -1.6392578836530447e-03</internalNodes>
          <leafValues>
            2.8111401200294495e-01 -1.7741772532463074e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -2.3878508806228638e-01</internalNodes>
          <leafValues>
            6.2497669458389282e-01 -7.3938086628913879e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>23</maxWeakCount>
      <stageThreshold>-1.5075440034270287e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 45 -1.5472487546503544e-02</internalNodes>
          <leafValues>
            5.8188152313232422e-01 -2.7745985984802246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 8.1924684345722198e-03</internalNodes>
          <leafValues>
            -2.6399168372154236e-01 4.7923186421394348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -2.4584416300058365e-02</internalNodes>
          <leafValues>
            6.4583402872085571e-01 -1.5260279178619385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 1.0548405349254608e-02</internalNodes>
          <leafValues>
            -1.7108432948589325e-01 5.9168821573257446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 1.0422283783555031e-02</internalNodes>
          <leafValues>
            -1.9686974585056305e-01 3.8465020060539246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -5.7277886662632227e-04</internalNodes>
          <leafValues>
            3.1629589200019836e-01 -2.3332880437374115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -2.2584782913327217e-02</internalNodes>
          <leafValues>
            5.2535057067871094e-01 -1.2660418450832367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 3.6302387714385986e-02</internalNodes>
          <leafValues>
            -1.8916149437427521e-01 4.3100532889366150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 3.4915070980787277e-02</internalNodes>
          <leafValues>
            -1.9098000228404999e-01 3.8064712285995483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 1.6773624811321497e-03</internalNodes>
          <leafValues>
            -1.4247915148735046e-01 4.3633511662483215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -3.9336964255198836e-04</internalNodes>
          <leafValues>
            2.2485613822937012e-01 -3.0001094937324524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -6.1236083507537842e-02</internalNodes>
          <leafValues>
            6.2729173898696899e-01 -9.1040752828121185e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 3.7519559264183044e-02</internalNodes>
          <leafValues>
            -7.5482718646526337e-02 6.4605826139450073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1.1128460988402367e-02</internalNodes>
          <leafValues>
            3.1575876474380493e-01 -1.6762025654315948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 7.0703169330954552e-03</internalNodes>
          <leafValues>
            1.0104078799486160e-01 -6.2644338607788086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 2.0413096994161606e-02</internalNodes>
          <leafValues>
            -1.5719759464263916e-01 4.1538393497467041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -2.8725627809762955e-02</internalNodes>
          <leafValues>
            2.6360285282135010e-01 -2.0738977193832397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 1.3739500194787979e-02</internalNodes>
          <leafValues>
            -1.1924449354410172e-01 4.6257647871971130e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -1.3773217797279358e-02</internalNodes>
          <leafValues>
            4.2152324318885803e-01 -1.1252950131893158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -1.2247262522578239e-02</internalNodes>
          <leafValues>
            4.4226145744323730e-01 -1.1503681540489197e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 5.0253644585609436e-03</internalNodes>
          <leafValues>
            9.2599175870418549e-02 -6.5055310726165771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 1.0999657213687897e-02</internalNodes>
          <leafValues>
            -1.0725529491901398e-01 5.5405598878860474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 1.4994656667113304e-02</internalNodes>
          <leafValues>
            -1.5396028757095337e-01 3.1395065784454346e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>33</maxWeakCount>
      <stageThreshold>-1.3900635242462158e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 68 -8.9104034006595612e-02</internalNodes>
          <leafValues>
            6.0526317358016968e-01 -2.7640202641487122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -9.3292947858572006e-03</internalNodes>
          <leafValues>
            3.0024373531341553e-01 -2.8834310173988342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 -2.6080619543790817e-02</internalNodes>
          <leafValues>
            3.4425255656242371e-01 -2.1520961821079254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 1.6419254243373871e-02</internalNodes>
          <leafValues>
            -2.3517367243766785e-01 3.6542829871177673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -2.2748716175556183e-02</internalNodes>
          <leafValues>
            6.5071052312850952e-01 -6.5777614712715149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 2.6384109631180763e-02</internalNodes>
          <leafValues>
            -1.6884028911590576e-01 3.7080448865890503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 1.7497474327683449e-02</internalNodes>
          <leafValues>
            -8.5366547107696533e-02 6.3176220655441284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -6.9411238655447960e-03</internalNodes>
          <leafValues>
            -5.8886188268661499e-01 9.8280936479568481e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -4.1643537580966949e-02</internalNodes>
          <leafValues>
            3.6526635289192200e-01 -1.5657483041286469e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 -8.6026107892394066e-03</internalNodes>
          <leafValues>
            2.1275635063648224e-01 -2.6105728745460510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 5.4936939850449562e-03</internalNodes>
          <leafValues>
            -1.3790066540241241e-01 3.9258798956871033e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -1.2668859958648682e-01</internalNodes>
          <leafValues>
            4.4088670611381531e-01 -1.0831902921199799e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 -1.2621666304767132e-02</internalNodes>
          <leafValues>
            4.3333572149276733e-01 -1.2846101820468903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 9.4639919698238373e-03</internalNodes>
          <leafValues>
            9.3424998223781586e-02 -5.5031186342239380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 2.3051731288433075e-02</internalNodes>
          <leafValues>
            -1.2826578319072723e-01 3.6680483818054199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -6.5088532865047455e-03</internalNodes>
          <leafValues>
            -5.3167682886123657e-01 9.5772139728069305e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 6.2856759177520871e-04</internalNodes>
          <leafValues>
            -1.9880795478820801e-01 2.0722907781600952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -4.6877671033143997e-02</internalNodes>
          <leafValues>
            4.6090114116668701e-01 -9.5939360558986664e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -2.2473547607660294e-02</internalNodes>
          <leafValues>
            3.7136653065681458e-01 -1.1986822634935379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 9.3404352664947510e-03</internalNodes>
          <leafValues>
            -1.8085590004920959e-01 3.0029338598251343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.0441013425588608e-01</internalNodes>
          <leafValues>
            -6.1473268270492554e-01 7.2617948055267334e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 3.4649871289730072e-02</internalNodes>
          <leafValues>
            -9.1836564242839813e-02 5.3705275058746338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.1377649381756783e-02</internalNodes>
          <leafValues>
            -5.3008192777633667e-01 8.6925789713859558e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 5.2374806255102158e-03</internalNodes>
          <leafValues>
            6.7482978105545044e-02 -5.4498463869094849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.6667905729264021e-03</internalNodes>
          <leafValues>
            -1.8211087584495544e-01 2.1193505823612213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 2.2373134270310402e-03</internalNodes>
          <leafValues>
            1.0206490755081177e-01 -3.9749461412429810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 4.3766801245510578e-03</internalNodes>
          <leafValues>
            1.1457692831754684e-01 -3.6676409840583801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 1.2923097237944603e-02</internalNodes>
          <leafValues>
            -1.3625983893871307e-01 2.9955524206161499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 1.7645961046218872e-01</internalNodes>
          <leafValues>
            -1.0211678594350815e-01 3.6183804273605347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -1.8809627741575241e-02</internalNodes>
          <leafValues>
            4.2777597904205322e-01 -9.4045780599117279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 1.7854439094662666e-02</internalNodes>
          <leafValues>
            -6.7418858408927917e-02 5.5649822950363159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 3.9186477661132812e-03</internalNodes>
          <leafValues>
            9.3317866325378418e-02 -4.2450812458992004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -2.1699653938412666e-02</internalNodes>
          <leafValues>
            2.6996845006942749e-01 -1.4215368032455444e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.3302039280533791e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 99 -4.2287558317184448e-02</internalNodes>
          <leafValues>
            4.4845035672187805e-01 -2.9309633374214172e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -3.2042451202869415e-02</internalNodes>
          <leafValues>
            3.4370732307434082e-01 -2.5000932812690735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -2.2041987627744675e-02</internalNodes>
          <leafValues>
            5.9332942962646484e-01 -1.0791190713644028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 8.9999169111251831e-02</internalNodes>
          <leafValues>
            -1.6278564929962158e-01 4.3811735510826111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -7.6399631798267365e-02</internalNodes>
          <leafValues>
            5.6961685419082642e-01 -1.1571424454450607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1.0782087221741676e-02</internalNodes>
          <leafValues>
            -1.0041745007038116e-01 4.5866087079048157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -6.5321451984345913e-04</internalNodes>
          <leafValues>
            -4.7815516591072083e-01 1.2463375926017761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -1.8176384270191193e-02</internalNodes>
          <leafValues>
            5.2412462234497070e-01 -1.0370164364576340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -1.9300125539302826e-02</internalNodes>
          <leafValues>
            3.3772373199462891e-01 -1.3161696493625641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1.4517962932586670e-02</internalNodes>
          <leafValues>
            -2.3378379642963409e-01 2.3023593425750732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 1.0384492576122284e-02</internalNodes>
          <leafValues>
            -1.5295177698135376e-01 3.0245518684387207e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 1.0317530250176787e-03</internalNodes>
          <leafValues>
            7.6966933906078339e-02 -4.9489796161651611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -4.5153487008064985e-04</internalNodes>
          <leafValues>
            -4.3566614389419556e-01 1.0909198969602585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -8.4809139370918274e-03</internalNodes>
          <leafValues>
            2.7632173895835876e-01 -1.7123170197010040e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -9.6726454794406891e-03</internalNodes>
          <leafValues>
            -5.6975162029266357e-01 8.5109591484069824e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -1.6164701431989670e-02</internalNodes>
          <leafValues>
            3.9789530634880066e-01 -1.0700719058513641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 1.2512547895312309e-02</internalNodes>
          <leafValues>
            -1.2841837108135223e-01 3.5188430547714233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 4.3120766058564186e-03</internalNodes>
          <leafValues>
            6.3199266791343689e-02 -6.1301159858703613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -1.9380840967642143e-05</internalNodes>
          <leafValues>
            1.6212566196918488e-01 -2.4515566229820251e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 9.5608690753579140e-03</internalNodes>
          <leafValues>
            -1.0796748846769333e-01 4.0055492520332336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -2.5816002860665321e-02</internalNodes>
          <leafValues>
            3.4145617485046387e-01 -1.3426105678081512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1.3433422893285751e-02</internalNodes>
          <leafValues>
            -9.5588773488998413e-02 4.2845872044563293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 7.6525931945070624e-04</internalNodes>
          <leafValues>
            1.0369795560836792e-01 -4.5558038353919983e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -7.8469533473253250e-03</internalNodes>
          <leafValues>
            3.6895501613616943e-01 -1.2353695183992386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -3.6491482751443982e-04</internalNodes>
          <leafValues>
            1.8141984939575195e-01 -2.2258391976356506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 5.5114831775426865e-03</internalNodes>
          <leafValues>
            -1.3226811587810516e-01 3.8811543583869934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 6.2795788049697876e-02</internalNodes>
          <leafValues>
            -8.5502922534942627e-02 5.1003664731979370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -1.0032306890934706e-03</internalNodes>
          <leafValues>
            1.8293997645378113e-01 -2.4049597978591919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -1.1578657664358616e-02</internalNodes>
          <leafValues>
            4.7419863939285278e-01 -8.4725789725780487e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 1.6219073440879583e-03</internalNodes>
          <leafValues>
            7.9330004751682281e-02 -5.9156614542007446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -8.0349540803581476e-04</internalNodes>
          <leafValues>
            -4.3884643912315369e-01 8.0185286700725555e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -3.0505990982055664e-01</internalNodes>
          <leafValues>
            -8.0002665519714355e-01 4.0195833891630173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 1.7596092075109482e-03</internalNodes>
          <leafValues>
            8.6854040622711182e-02 -3.8859778642654419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 4.3796147219836712e-03</internalNodes>
          <leafValues>
            5.5431444197893143e-02 -6.2005710601806641e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-1.2943812981247902e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 131 -1.5974977612495422e-01</internalNodes>
          <leafValues>
            4.7154191136360168e-01 -2.6798665523529053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -6.3733910210430622e-03</internalNodes>
          <leafValues>
            -4.2654395103454590e-01 1.7630374431610107e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 1.4031440950930119e-03</internalNodes>
          <leafValues>
            -2.5494346022605896e-01 2.4124270677566528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -7.7780182473361492e-03</internalNodes>
          <leafValues>
            3.4995982050895691e-01 -1.5614160895347595e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 4.6134199947118759e-03</internalNodes>
          <leafValues>
            3.4044981002807617e-02 -6.8820202350616455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -2.4885803461074829e-02</internalNodes>
          <leafValues>
            5.1485055685043335e-01 -1.0993572324514389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -8.6269415915012360e-03</internalNodes>
          <leafValues>
            -6.4238029718399048e-01 9.2848263680934906e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -8.8893070816993713e-02</internalNodes>
          <leafValues>
            3.2566684484481812e-01 -1.4062400162220001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 2.6536378264427185e-01</internalNodes>
          <leafValues>
            -9.9502213299274445e-02 4.8357412219047546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -2.5066852569580078e-02</internalNodes>
          <leafValues>
            4.2400842905044556e-01 -1.0686034709215164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 1.1090732179582119e-02</internalNodes>
          <leafValues>
            -1.1364877223968506e-01 4.0135648846626282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -7.8227487392723560e-04</internalNodes>
          <leafValues>
            1.6760398447513580e-01 -2.5834837555885315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -5.4641086608171463e-03</internalNodes>
          <leafValues>
            -5.3577917814254761e-01 7.4223637580871582e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -1.8484264612197876e-02</internalNodes>
          <leafValues>
            5.2053725719451904e-01 -8.1909172236919403e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -1.5742797404527664e-02</internalNodes>
          <leafValues>
            3.4215387701988220e-01 -1.3197834789752960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 1.1334918439388275e-02</internalNodes>
          <leafValues>
            -1.3498237729072571e-01 2.9371845722198486e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -2.6147857308387756e-01</internalNodes>
          <leafValues>
            4.8748821020126343e-01 -8.7729193270206451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 3.2856394536793232e-03</internalNodes>
          <leafValues>
            1.1280795931816101e-01 -4.1152298450469971e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 1.2601187452673912e-02</internalNodes>
          <leafValues>
            -9.8246991634368896e-02 4.7658905386924744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -2.7111381292343140e-02</internalNodes>
          <leafValues>
            5.3622549772262573e-01 -6.3946992158889771e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.7747290432453156e-02</internalNodes>
          <leafValues>
            6.5109416842460632e-02 -6.4154535531997681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 1.4906328869983554e-03</internalNodes>
          <leafValues>
            -1.5368603169918060e-01 2.6702916622161865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 2.4843132123351097e-03</internalNodes>
          <leafValues>
            8.7879613041877747e-02 -5.4378879070281982e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 4.7860465943813324e-02</internalNodes>
          <leafValues>
            6.5961144864559174e-02 -5.5742883682250977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 -1.1181277036666870e-01</internalNodes>
          <leafValues>
            -5.3604739904403687e-01 5.9689518064260483e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 5.2427807822823524e-03</internalNodes>
          <leafValues>
            -1.3430181145668030e-01 2.9001021385192871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 1.5935476869344711e-02</internalNodes>
          <leafValues>
            -1.4057309925556183e-01 2.7006727457046509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -7.1361153386533260e-03</internalNodes>
          <leafValues>
            -5.5408638715744019e-01 6.6762082278728485e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 3.6774131003767252e-03</internalNodes>
          <leafValues>
            -1.3762174546718597e-01 2.4661858379840851e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 3.9852648042142391e-03</internalNodes>
          <leafValues>
            6.7811615765094757e-02 -5.4252952337265015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1.2216819450259209e-02</internalNodes>
          <leafValues>
            4.1878426074981689e-01 -8.5112713277339935e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -1.2097936123609543e-02</internalNodes>
          <leafValues>
            -5.8337038755416870e-01 6.2505975365638733e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -7.9953156411647797e-02</internalNodes>
          <leafValues>
            3.4561955928802490e-01 -1.1613903939723969e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -3.2165739685297012e-03</internalNodes>
          <leafValues>
            2.4831649661064148e-01 -1.4932280778884888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -2.9403101652860641e-03</internalNodes>
          <leafValues>
            -5.4618954658508301e-01 6.4975172281265259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 6.2277088873088360e-03</internalNodes>
          <leafValues>
            6.6281601786613464e-02 -4.4403836131095886e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>43</maxWeakCount>
      <stageThreshold>-1.2735181897878647e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 167 2.1793320775032043e-02</internalNodes>
          <leafValues>
            -2.6231691241264343e-01 3.3829420804977417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 1.0377487167716026e-02</internalNodes>
          <leafValues>
            -1.9398304820060730e-01 3.8597479462623596e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -1.6210071742534637e-02</internalNodes>
          <leafValues>
            4.6712699532508850e-01 -1.2902335822582245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 1.2915838509798050e-02</internalNodes>
          <leafValues>
            -1.2850844860076904e-01 4.6085742115974426e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 1.2638790532946587e-02</internalNodes>
          <leafValues>
            -1.0362240672111511e-01 5.0365763902664185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 9.7345158457756042e-02</internalNodes>
          <leafValues>
            -1.5759921073913574e-01 3.4121945500373840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -1.0126791894435883e-01</internalNodes>
          <leafValues>
            4.8657315969467163e-01 -8.8082306087017059e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 4.2678685858845711e-03</internalNodes>
          <leafValues>
            6.9006681442260742e-02 -5.2465051412582397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -5.2288791630417109e-04</internalNodes>
          <leafValues>
            2.2718442976474762e-01 -1.8616558611392975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -1.0354651138186455e-02</internalNodes>
          <leafValues>
            -5.3575599193572998e-01 9.3552693724632263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -1.3484083116054535e-02</internalNodes>
          <leafValues>
            3.1378403306007385e-01 -1.3892579078674316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 1.5615786425769329e-02</internalNodes>
          <leafValues>
            -1.3920843601226807e-01 3.5792091488838196e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 3.0873421579599380e-02</internalNodes>
          <leafValues>
            8.6032263934612274e-02 -5.0260376930236816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -5.0422150641679764e-02</internalNodes>
          <leafValues>
            3.4237617254257202e-01 -1.3749857246875763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 5.9494450688362122e-03</internalNodes>
          <leafValues>
            -1.8799756467342377e-01 2.4931310117244720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 2.9546720907092094e-03</internalNodes>
          <leafValues>
            4.0151342749595642e-02 -6.5269130468368530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -4.4897230691276491e-04</internalNodes>
          <leafValues>
            2.1000687777996063e-01 -1.7609624564647675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -8.5792709141969681e-03</internalNodes>
          <leafValues>
            3.2481473684310913e-01 -1.0510525107383728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 3.2715336419641972e-03</internalNodes>
          <leafValues>
            -1.5547133982181549e-01 2.8150182962417603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 3.8761871401220560e-03</internalNodes>
          <leafValues>
            7.2897635400295258e-02 -5.6029945611953735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 3.0031765345484018e-03</internalNodes>
          <leafValues>
            6.9573350250720978e-02 -4.4529601931571960e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -1.2525591999292374e-02</internalNodes>
          <leafValues>
            2.0269238948822021e-01 -1.6418349742889404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 1.2652581790462136e-03</internalNodes>
          <leafValues>
            9.2574596405029297e-02 -3.8647931814193726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 2.3059751838445663e-02</internalNodes>
          <leafValues>
            -1.0062085837125778e-01 3.5899117588996887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -1.1838465929031372e-02</internalNodes>
          <leafValues>
            -4.2650434374809265e-01 7.9719103872776031e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -5.0548827275633812e-03</internalNodes>
          <leafValues>
            2.2686432301998138e-01 -1.4992924034595490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 5.6635490618646145e-03</internalNodes>
          <leafValues>
            7.2003081440925598e-02 -4.9134403467178345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 2.3184092715382576e-03</internalNodes>
          <leafValues>
            -1.3857199251651764e-01 2.3143675923347473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 1.3413665816187859e-02</internalNodes>
          <leafValues>
            -9.2900052666664124e-02 4.4905215501785278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 1.0072832228615880e-03</internalNodes>
          <leafValues>
            7.9761296510696411e-02 -4.0719661116600037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 7.7091278508305550e-03</internalNodes>
          <leafValues>
            5.6182973086833954e-02 -5.2201700210571289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 3.0615823343396187e-03</internalNodes>
          <leafValues>
            -1.1397845298051834e-01 3.1054219603538513e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -9.1473693028092384e-03</internalNodes>
          <leafValues>
            2.1030092239379883e-01 -2.0234036445617676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -3.2929997891187668e-02</internalNodes>
          <leafValues>
            -4.9230670928955078e-01 6.8007089197635651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 8.7398970499634743e-03</internalNodes>
          <leafValues>
            5.2597887814044952e-02 -5.8925586938858032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 5.2525033243000507e-03</internalNodes>
          <leafValues>
            4.5419599860906601e-02 -6.0963374376296997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 7.7704094350337982e-02</internalNodes>
          <leafValues>
            6.6860690712928772e-02 -4.2598876357078552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 3.0246749520301819e-03</internalNodes>
          <leafValues>
            -1.3601082563400269e-01 2.5568279623985291e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -8.9763738214969635e-03</internalNodes>
          <leafValues>
            2.4219422042369843e-01 -1.2847827374935150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -5.6708175688982010e-03</internalNodes>
          <leafValues>
            -5.8553045988082886e-01 5.2683103829622269e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 3.1028073863126338e-04</internalNodes>
          <leafValues>
            -1.9331125915050507e-01 1.5619286894798279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -1.1944218538701534e-02</internalNodes>
          <leafValues>
            -6.7455291748046875e-01 4.4556841254234314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 3.5793991992250085e-04</internalNodes>
          <leafValues>
            -2.0585834980010986e-01 1.4006620645523071e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.3118215929716825e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 207 1.5664069354534149e-01</internalNodes>
          <leafValues>
            -2.1921271085739136e-01 4.9309504032135010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -1.9231174141168594e-02</internalNodes>
          <leafValues>
            3.0034896731376648e-01 -2.2576940059661865e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -3.3336291089653969e-03</internalNodes>
          <leafValues>
            2.8622826933860779e-01 -2.1432517468929291e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -1.2069290503859520e-02</internalNodes>
          <leafValues>
            3.4532606601715088e-01 -1.5746565163135529e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -4.2304014787077904e-03</internalNodes>
          <leafValues>
            -3.8749194145202637e-01 8.6530134081840515e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1.6272341832518578e-02</internalNodes>
          <leafValues>
            4.9506729841232300e-01 -5.4540231823921204e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -2.2465262562036514e-02</internalNodes>
          <leafValues>
            3.9792269468307495e-01 -8.7509959936141968e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -2.8758686967194080e-03</internalNodes>
          <leafValues>
            -4.6642389893531799e-01 8.3224855363368988e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 1.7245030030608177e-02</internalNodes>
          <leafValues>
            -6.1961468309164047e-02 5.0340098142623901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -7.3910586070269346e-04</internalNodes>
          <leafValues>
            1.9080001115798950e-01 -1.7898385226726532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -2.3647792637348175e-02</internalNodes>
          <leafValues>
            5.1047205924987793e-01 -6.9389149546623230e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 2.4350867606699467e-03</internalNodes>
          <leafValues>
            7.6695345342159271e-02 -5.3593999147415161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -1.2237378396093845e-02</internalNodes>
          <leafValues>
            2.1974152326583862e-01 -1.5492554008960724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 8.0908536911010742e-03</internalNodes>
          <leafValues>
            -9.9628485739231110e-02 3.2000380754470825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -1.0477783158421516e-02</internalNodes>
          <leafValues>
            -4.9817320704460144e-01 7.0963621139526367e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 7.8502641990780830e-03</internalNodes>
          <leafValues>
            -1.0712946951389313e-01 3.2802781462669373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -1.0566173121333122e-02</internalNodes>
          <leafValues>
            3.6793813109397888e-01 -8.7679393589496613e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 6.7847985774278641e-03</internalNodes>
          <leafValues>
            -1.7438718676567078e-01 1.9711980223655701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 5.5815321393311024e-03</internalNodes>
          <leafValues>
            -1.0934969782829285e-01 3.1624811887741089e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 9.9283363670110703e-03</internalNodes>
          <leafValues>
            5.6051537394523621e-02 -6.8406909704208374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 3.0187659431248903e-03</internalNodes>
          <leafValues>
            -1.1652525514364243e-01 2.8873822093009949e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 -1.1203305795788765e-02</internalNodes>
          <leafValues>
            3.4771502017974854e-01 -1.1787465214729309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -9.4261988997459412e-03</internalNodes>
          <leafValues>
            2.5419223308563232e-01 -1.2672284245491028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 3.1511983834207058e-03</internalNodes>
          <leafValues>
            -1.2857767939567566e-01 2.3512719571590424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 3.5724721383303404e-03</internalNodes>
          <leafValues>
            6.0206770896911621e-02 -5.2483999729156494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -2.0747143775224686e-02</internalNodes>
          <leafValues>
            -5.4760980606079102e-01 5.0006173551082611e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -4.2364123510196805e-04</internalNodes>
          <leafValues>
            -3.3656871318817139e-01 8.6669310927391052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -1.2965256348252296e-02</internalNodes>
          <leafValues>
            2.5547719001770020e-01 -1.1931423842906952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 1.0753142647445202e-02</internalNodes>
          <leafValues>
            5.9060100466012955e-02 -5.8366245031356812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 4.0486278012394905e-03</internalNodes>
          <leafValues>
            -1.2548881769180298e-01 2.5138992071151733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -7.9220589250326157e-03</internalNodes>
          <leafValues>
            -5.4964041709899902e-01 6.0622263699769974e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -6.1398629099130630e-02</internalNodes>
          <leafValues>
            -3.4986814856529236e-01 7.3513276875019073e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -1.1136753018945456e-03</internalNodes>
          <leafValues>
            1.3342989981174469e-01 -2.0282170176506042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 5.0219390541315079e-03</internalNodes>
          <leafValues>
            8.6816392838954926e-02 -3.2467576861381531e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -2.2587953135371208e-02</internalNodes>
          <leafValues>
            4.9147626757621765e-01 -5.6814961135387421e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 3.4578638151288033e-03</internalNodes>
          <leafValues>
            -1.1845006048679352e-01 2.3564115166664124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 -7.9093163367360830e-04</internalNodes>
          <leafValues>
            -4.3489342927932739e-01 6.0112614184617996e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 -3.0008124187588692e-02</internalNodes>
          <leafValues>
            -8.8521134853363037e-01 2.4852314963936806e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 1.7115497961640358e-02</internalNodes>
          <leafValues>
            -7.0477053523063660e-02 3.9371070265769958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 1.0216314345598221e-02</internalNodes>
          <leafValues>
            5.0574272871017456e-02 -5.4184311628341675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -3.7562632933259010e-03</internalNodes>
          <leafValues>
            2.2406493127346039e-01 -1.1383815109729767e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 2.6703346520662308e-02</internalNodes>
          <leafValues>
            -8.0718964338302612e-02 3.2487988471984863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 5.2957203239202499e-02</internalNodes>
          <leafValues>
            -1.2603218853473663e-01 2.1095918118953705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 -1.8780643586069345e-03</internalNodes>
          <leafValues>
            2.6265603303909302e-01 -1.1505328863859177e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 -3.1381859444081783e-03</internalNodes>
          <leafValues>
            -4.2098760604858398e-01 7.0477612316608429e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 4.2156485142186284e-04</internalNodes>
          <leafValues>
            7.1971029043197632e-02 -3.4016859531402588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 1.0127542540431023e-02</internalNodes>
          <leafValues>
            -1.1367031186819077e-01 2.4020828306674957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 8.8144689798355103e-03</internalNodes>
          <leafValues>
            -9.0425968170166016e-02 3.1922161579132080e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 6.9148307666182518e-03</internalNodes>
          <leafValues>
            4.0739040821790695e-02 -6.6841959953308105e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>55</maxWeakCount>
      <stageThreshold>-1.2726482301950455e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 254 -8.6839005351066589e-02</internalNodes>
          <leafValues>
            4.2435157299041748e-01 -2.2549770772457123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -1.9319584593176842e-02</internalNodes>
          <leafValues>
            3.6582291126251221e-01 -1.5815323591232300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.2908870354294777e-02</internalNodes>
          <leafValues>
            3.4633797407150269e-01 -1.3409894704818726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -1.0613957419991493e-02</internalNodes>
          <leafValues>
            -5.9421640634536743e-01 3.9337709546089172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -8.6528509855270386e-03</internalNodes>
          <leafValues>
            -3.1648087501525879e-01 1.1960285156965256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 1.3469758629798889e-01</internalNodes>
          <leafValues>
            6.0897704213857651e-02 -4.8632684350013733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 1.1194592341780663e-02</internalNodes>
          <leafValues>
            6.7283160984516144e-02 -4.7495746612548828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 1.5135149005800486e-03</internalNodes>
          <leafValues>
            8.0603070557117462e-02 -3.9913016557693481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 3.9622480981051922e-03</internalNodes>
          <leafValues>
            -8.5363782942295074e-02 3.2849624752998352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -3.2582791754975915e-04</internalNodes>
          <leafValues>
            1.3822416961193085e-01 -2.3361247777938843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -3.9636611938476562e-02</internalNodes>
          <leafValues>
            2.9708346724510193e-01 -1.1423056572675705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -9.1873090714216232e-03</internalNodes>
          <leafValues>
            -6.8064802885055542e-01 5.0133917480707169e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 -6.6651948145590723e-05</internalNodes>
          <leafValues>
            1.5195561945438385e-01 -2.0244026184082031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 6.3822567462921143e-03</internalNodes>
          <leafValues>
            -1.0299491137266159e-01 3.4602123498916626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -1.7123671714216471e-03</internalNodes>
          <leafValues>
            1.9909901916980743e-01 -1.6701120138168335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 2.2003585472702980e-02</internalNodes>
          <leafValues>
            5.8979716151952744e-02 -4.5443063974380493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -2.0839640870690346e-02</internalNodes>
          <leafValues>
            5.1244944334030151e-01 -6.2441829591989517e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 2.4616683367639780e-03</internalNodes>
          <leafValues>
            6.9526106119155884e-02 -4.6714201569557190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -4.2281970381736755e-03</internalNodes>
          <leafValues>
            2.1271660923957825e-01 -1.2455122917890549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 1.1207829229533672e-02</internalNodes>
          <leafValues>
            -8.1869699060916901e-02 3.2299700379371643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 4.3344171717762947e-03</internalNodes>
          <leafValues>
            -1.1374419927597046e-01 2.3462678492069244e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -7.6704905368387699e-03</internalNodes>
          <leafValues>
            2.1589100360870361e-01 -1.3446816802024841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 7.4224911630153656e-02</internalNodes>
          <leafValues>
            -1.1094619333744049e-01 3.0922964215278625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -3.4526567906141281e-03</internalNodes>
          <leafValues>
            -3.7140998244285583e-01 8.2841612398624420e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -3.1422441825270653e-03</internalNodes>
          <leafValues>
            2.2363680601119995e-01 -1.2692435085773468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -1.3157369103282690e-03</internalNodes>
          <leafValues>
            2.3743516206741333e-01 -1.1808475106954575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 1.4380218926817179e-03</internalNodes>
          <leafValues>
            6.0276083648204803e-02 -4.9611777067184448e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -2.0488474518060684e-02</internalNodes>
          <leafValues>
            -6.4797621965408325e-01 4.5616649091243744e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 2.5691846385598183e-03</internalNodes>
          <leafValues>
            -1.3348528742790222e-01 1.9258099794387817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -9.7271092236042023e-03</internalNodes>
          <leafValues>
            2.9807713627815247e-01 -1.2454138696193695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -1.5800002962350845e-02</internalNodes>
          <leafValues>
            2.6054590940475464e-01 -1.1078450828790665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 1.7612126612220891e-05</internalNodes>
          <leafValues>
            -2.1257576346397400e-01 1.3279730081558228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -4.7811919450759888e-01</internalNodes>
          <leafValues>
            3.2635322213172913e-01 -9.0053401887416840e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -1.4772973954677582e-03</internalNodes>
          <leafValues>
            1.7652881145477295e-01 -1.9088551402091980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 8.0682709813117981e-04</internalNodes>
          <leafValues>
            6.1620976775884628e-02 -4.3417039513587952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 4.3189796269871294e-04</internalNodes>
          <leafValues>
            -1.8362405896186829e-01 1.3941037654876709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -7.2399812052026391e-04</internalNodes>
          <leafValues>
            -4.1991794109344482e-01 6.8476408720016479e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 8.5736084729433060e-03</internalNodes>
          <leafValues>
            -8.2474336028099060e-02 3.0736336112022400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 5.1384267862886190e-04</internalNodes>
          <leafValues>
            7.2573453187942505e-02 -3.2725587487220764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -2.7475485694594681e-04</internalNodes>
          <leafValues>
            1.6993163526058197e-01 -1.4239086210727692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -1.7923051491379738e-03</internalNodes>
          <leafValues>
            2.5847798585891724e-01 -9.5141679048538208e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 6.7732231691479683e-03</internalNodes>
          <leafValues>
            3.8478758186101913e-02 -5.9770977497100830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -4.1023767553269863e-03</internalNodes>
          <leafValues>
            2.4770794808864594e-01 -1.0036823898553848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -5.3701534867286682e-02</internalNodes>
          <leafValues>
            -6.4469796419143677e-01 4.0852278470993042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 6.2639608979225159e-02</internalNodes>
          <leafValues>
            4.6847626566886902e-02 -4.5112001895904541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -6.1788856983184814e-03</internalNodes>
          <leafValues>
            2.0897153019905090e-01 -1.1263953894376755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 6.6064842976629734e-03</internalNodes>
          <leafValues>
            -1.0092797130346298e-01 2.4117371439933777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 1.3705620076507330e-03</internalNodes>
          <leafValues>
            7.2234697639942169e-02 -3.3903282880783081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -2.5734540075063705e-02</internalNodes>
          <leafValues>
            -6.8160432577133179e-01 2.7155540883541107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 6.0329842381179333e-03</internalNodes>
          <leafValues>
            -9.2841148376464844e-02 2.3918265104293823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -5.4624855692964047e-05</internalNodes>
          <leafValues>
            1.3952280580997467e-01 -1.7635041475296021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 1.8648259341716766e-02</internalNodes>
          <leafValues>
            -1.3832795619964600e-01 2.2226533293724060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -7.4118864722549915e-04</internalNodes>
          <leafValues>
            1.6004647314548492e-01 -1.4276984333992004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -3.1908556818962097e-01</internalNodes>
          <leafValues>
            -6.9433569908142090e-01 3.5432651638984680e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 7.9778775572776794e-02</internalNodes>
          <leafValues>
            -5.5920794606208801e-02 4.8313313722610474e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-1.2362731788307428e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 307 -4.6200592070817947e-02</internalNodes>
          <leafValues>
            2.6614728569984436e-01 -2.6336732506752014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -2.1220775321125984e-02</internalNodes>
          <leafValues>
            4.7313907742500305e-01 -1.0936294496059418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -1.1485714465379715e-02</internalNodes>
          <leafValues>
            2.9960927367210388e-01 -1.4099107682704926e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 -7.0694135501980782e-05</internalNodes>
          <leafValues>
            1.2271770089864731e-01 -2.5076058506965637e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 3.3624838106334209e-03</internalNodes>
          <leafValues>
            -1.1369422078132629e-01 2.8687506914138794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 4.2595274862833321e-05</internalNodes>
          <leafValues>
            -1.9175194203853607e-01 1.7875216901302338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -7.2728954255580902e-03</internalNodes>
          <leafValues>
            -5.1034438610076904e-01 5.9443779289722443e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 9.0778218582272530e-03</internalNodes>
          <leafValues>
            6.5770864486694336e-02 -5.2606809139251709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -1.2604080140590668e-02</internalNodes>
          <leafValues>
            2.9706913232803345e-01 -1.0188822448253632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 1.3728964142501354e-02</internalNodes>
          <leafValues>
            -1.0327325016260147e-01 3.7140449881553650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 4.2247027158737183e-02</internalNodes>
          <leafValues>
            9.1012448072433472e-02 -4.0007415413856506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -1.5515567734837532e-02</internalNodes>
          <leafValues>
            -3.8617902994155884e-01 9.0998634696006775e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -1.7612126612220891e-05</internalNodes>
          <leafValues>
            1.1023764312267303e-01 -2.2977334260940552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 6.6587356850504875e-03</internalNodes>
          <leafValues>
            5.2163138985633850e-02 -5.3659516572952271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 6.1405571177601814e-03</internalNodes>
          <leafValues>
            -1.0088388621807098e-01 2.7680832147598267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 3.7022861652076244e-03</internalNodes>
          <leafValues>
            -1.1114232987165451e-01 2.8191646933555603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -6.3598141074180603e-02</internalNodes>
          <leafValues>
            -4.4808760285377502e-01 7.1522198617458344e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -1.0165481828153133e-02</internalNodes>
          <leafValues>
            -4.6983030438423157e-01 5.2181474864482880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -3.1033553183078766e-02</internalNodes>
          <leafValues>
            -4.9359390139579773e-01 4.7938238829374313e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 3.4374627284705639e-03</internalNodes>
          <leafValues>
            -1.2609039247035980e-01 2.1509256958961487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -3.7944174837321043e-03</internalNodes>
          <leafValues>
            3.6783567070960999e-01 -9.3585975468158722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 3.2918080687522888e-03</internalNodes>
          <leafValues>
            4.2814444750547409e-02 -6.9228416681289673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 3.0011348426342010e-02</internalNodes>
          <leafValues>
            -7.2348982095718384e-02 3.7583228945732117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 1.5088062733411789e-02</internalNodes>
          <leafValues>
            -6.8137668073177338e-02 4.1941708326339722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 7.5884405523538589e-03</internalNodes>
          <leafValues>
            -6.9370426237583160e-02 3.4371832013130188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 1.3665862381458282e-02</internalNodes>
          <leafValues>
            -8.4720075130462646e-02 3.5353401303291321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -8.3886645734310150e-04</internalNodes>
          <leafValues>
            1.4064604043960571e-01 -1.8187473714351654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 3.3722096122801304e-03</internalNodes>
          <leafValues>
            6.0025438666343689e-02 -4.4704553484916687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -2.1218604160821997e-05</internalNodes>
          <leafValues>
            1.2027972936630249e-01 -1.9440959393978119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 1.8672840669751167e-03</internalNodes>
          <leafValues>
            5.9691879898309708e-02 -3.7125068902969360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -1.5986246289685369e-03</internalNodes>
          <leafValues>
            -3.2500442862510681e-01 7.3279716074466705e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 -3.9163101464509964e-03</internalNodes>
          <leafValues>
            2.0628133416175842e-01 -1.1361677944660187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 8.5983313620090485e-03</internalNodes>
          <leafValues>
            -8.9576810598373413e-02 2.7185270190238953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -8.5724424570798874e-03</internalNodes>
          <leafValues>
            2.0306546986103058e-01 -1.1024069786071777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -4.6968493610620499e-02</internalNodes>
          <leafValues>
            -5.6609904766082764e-01 3.7262544035911560e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 2.8460975736379623e-03</internalNodes>
          <leafValues>
            6.5611407160758972e-02 -3.1897485256195068e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -7.4303383007645607e-04</internalNodes>
          <leafValues>
            1.3717547059059143e-01 -1.6249182820320129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 -1.5709197148680687e-02</internalNodes>
          <leafValues>
            2.3846797645092010e-01 -1.0676018893718719e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 8.5649527609348297e-03</internalNodes>
          <leafValues>
            6.0243524610996246e-02 -3.5621958971023560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -3.6593884229660034e-02</internalNodes>
          <leafValues>
            -5.3663039207458496e-01 3.8601651787757874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 1.3574292883276939e-02</internalNodes>
          <leafValues>
            -7.2991140186786652e-02 3.0617988109588623e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 1.6597309708595276e-01</internalNodes>
          <leafValues>
            -9.2119932174682617e-02 2.4461203813552856e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -3.0596302822232246e-03</internalNodes>
          <leafValues>
            1.7354874312877655e-01 -1.2506735324859619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -2.9839347116649151e-03</internalNodes>
          <leafValues>
            2.0219907164573669e-01 -1.1526559293270111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 4.9090161919593811e-03</internalNodes>
          <leafValues>
            8.4396474063396454e-02 -2.7576935291290283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 4.8652682453393936e-03</internalNodes>
          <leafValues>
            -8.4828570485115051e-02 2.6405906677246094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -7.9244738444685936e-03</internalNodes>
          <leafValues>
            1.5478460490703583e-01 -1.3542817533016205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -2.1986408159136772e-02</internalNodes>
          <leafValues>
            -4.6450647711753845e-01 4.7190561890602112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -5.7501979172229767e-02</internalNodes>
          <leafValues>
            3.7613976001739502e-01 -5.8246634900569916e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -3.7404909729957581e-02</internalNodes>
          <leafValues>
            -2.4709439277648926e-01 9.2281036078929901e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 4.7602197155356407e-03</internalNodes>
          <leafValues>
            4.2962249368429184e-02 -4.0301162004470825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -2.5561074726283550e-03</internalNodes>
          <leafValues>
            2.1538530290126801e-01 -1.0898849368095398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -2.0189548376947641e-04</internalNodes>
          <leafValues>
            1.1140790581703186e-01 -1.8711623549461365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 2.6145773008465767e-03</internalNodes>
          <leafValues>
            -8.7410561740398407e-02 2.4329923093318939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -9.4193018972873688e-02</internalNodes>
          <leafValues>
            -6.7429208755493164e-01 3.0511127784848213e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 3.2090749591588974e-03</internalNodes>
          <leafValues>
            -9.1314710676670074e-02 2.3516629636287689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -3.0828481540083885e-03</internalNodes>
          <leafValues>
            2.0325769484043121e-01 -1.0580440610647202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 7.1557397022843361e-03</internalNodes>
          <leafValues>
            3.7258431315422058e-02 -5.4190224409103394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 8.9516416192054749e-03</internalNodes>
          <leafValues>
            3.4668125212192535e-02 -5.1094686985015869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -8.0322455614805222e-03</internalNodes>
          <leafValues>
            3.1276559829711914e-01 -6.6748164594173431e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 1.6697363462299109e-03</internalNodes>
          <leafValues>
            4.7159049659967422e-02 -4.4990664720535278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 3.4048520028591156e-03</internalNodes>
          <leafValues>
            4.7624558210372925e-02 -4.0698489546775818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 3.4791888901963830e-04</internalNodes>
          <leafValues>
            -1.4580599963665009e-01 1.2613765895366669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -2.1972735703457147e-04</internalNodes>
          <leafValues>
            -2.0343917608261108e-01 9.2949919402599335e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>71</maxWeakCount>
      <stageThreshold>-1.2182679222896695e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 366 -1.1924086511135101e-01</internalNodes>
          <leafValues>
            4.3203681707382202e-01 -1.8416829407215118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -2.7808420360088348e-02</internalNodes>
          <leafValues>
            4.4886758923530579e-01 -9.5471903681755066e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -5.4785353131592274e-03</internalNodes>
          <leafValues>
            -3.2551679015159607e-01 8.1756033003330231e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -1.6247151419520378e-02</internalNodes>
          <leafValues>
            3.7239614129066467e-01 -8.1734545528888702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 9.7723547369241714e-03</internalNodes>
          <leafValues>
            -1.0853993892669678e-01 3.2565447688102722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -6.0701742768287659e-03</internalNodes>
          <leafValues>
            3.1076651811599731e-01 -5.5994048714637756e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 4.3869134970009327e-03</internalNodes>
          <leafValues>
            -1.2859718501567841e-01 2.7435919642448425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -3.9873862988315523e-04</internalNodes>
          <leafValues>
            -3.1455829739570618e-01 8.3164848387241364e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -5.0568687584018335e-05</internalNodes>
          <leafValues>
            1.3260443508625031e-01 -1.9747954607009888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -6.9167008623480797e-03</internalNodes>
          <leafValues>
            1.9077135622501373e-01 -1.6267490386962891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 1.1389312893152237e-01</internalNodes>
          <leafValues>
            -8.2478180527687073e-02 3.7466731667518616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 5.8391354978084564e-03</internalNodes>
          <leafValues>
            -8.5944257676601410e-02 3.1329745054244995e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 4.5822747051715851e-03</internalNodes>
          <leafValues>
            5.8315727859735489e-02 -4.1019272804260254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 1.4167067408561707e-01</internalNodes>
          <leafValues>
            3.9487946778535843e-02 -4.7916153073310852e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 1.0919330641627312e-02</internalNodes>
          <leafValues>
            5.1736291497945786e-02 -4.6086335182189941e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -3.5991338081657887e-03</internalNodes>
          <leafValues>
            3.4672832489013672e-01 -7.2759523987770081e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 1.0044462978839874e-02</internalNodes>
          <leafValues>
            4.7190155833959579e-02 -5.4191327095031738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 5.1924851723015308e-03</internalNodes>
          <leafValues>
            -1.0767585784196854e-01 2.0959316194057465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -1.8758419901132584e-03</internalNodes>
          <leafValues>
            2.8161433339118958e-01 -8.0737031996250153e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 1.8932000966742635e-04</internalNodes>
          <leafValues>
            9.7561620175838470e-02 -2.4087980389595032e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 -5.9801619499921799e-03</internalNodes>
          <leafValues>
            1.5939664840698242e-01 -1.4476107060909271e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -8.8987331837415695e-03</internalNodes>
          <leafValues>
            -6.9203108549118042e-01 3.2348532229661942e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 2.4287514388561249e-03</internalNodes>
          <leafValues>
            -9.9832966923713684e-02 2.2595466673374176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -3.2289518276229501e-04</internalNodes>
          <leafValues>
            1.1915571242570877e-01 -1.9418931007385254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 -6.3924126327037811e-02</internalNodes>
          <leafValues>
            1.7052085697650909e-01 -1.4236897230148315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 1.8969990778714418e-03</internalNodes>
          <leafValues>
            -1.3026620447635651e-01 2.3259016871452332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -2.7637872844934464e-02</internalNodes>
          <leafValues>
            -3.6525389552116394e-01 6.4867235720157623e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -1.4482389204204082e-02</internalNodes>
          <leafValues>
            3.0965501070022583e-01 -7.0596724748611450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 8.9360773563385010e-04</internalNodes>
          <leafValues>
            -1.5404798090457916e-01 1.7476384341716766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -7.1967504918575287e-03</internalNodes>
          <leafValues>
            -3.4769415855407715e-01 6.1585828661918640e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -5.6943860836327076e-03</internalNodes>
          <leafValues>
            2.2034342586994171e-01 -9.7694858908653259e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 4.8244447680190206e-04</internalNodes>
          <leafValues>
            -1.0014121979475021e-01 2.2125162184238434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -9.6421409398317337e-03</internalNodes>
          <leafValues>
            2.0635759830474854e-01 -1.0588386654853821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -6.4365919679403305e-03</internalNodes>
          <leafValues>
            -5.2435100078582764e-01 4.3890904635190964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -7.6312823221087456e-03</internalNodes>
          <leafValues>
            -3.7650963664054871e-01 5.1544755697250366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -1.8238276243209839e-02</internalNodes>
          <leafValues>
            3.1430742144584656e-01 -6.6186062991619110e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -5.8269742876291275e-03</internalNodes>
          <leafValues>
            2.4747085571289062e-01 -9.0616427361965179e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -3.4799275454133749e-03</internalNodes>
          <leafValues>
            1.7176838219165802e-01 -1.2954302132129669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 4.8074667574837804e-04</internalNodes>
          <leafValues>
            6.8231374025344849e-02 -3.0607777833938599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -1.3104707468301058e-03</internalNodes>
          <leafValues>
            -4.5827767252922058e-01 4.1032455861568451e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 1.1252514086663723e-03</internalNodes>
          <leafValues>
            -1.2733179330825806e-01 1.7282804846763611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 5.9433137066662312e-03</internalNodes>
          <leafValues>
            -9.5447637140750885e-02 2.5276380777359009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 9.4869975000619888e-03</internalNodes>
          <leafValues>
            -1.2830348312854767e-01 1.9767488539218903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -1.2401524872984737e-04</internalNodes>
          <leafValues>
            -1.7037954926490784e-01 1.1713728308677673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 4.1085770353674889e-03</internalNodes>
          <leafValues>
            4.4383045285940170e-02 -4.3236461281776428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 -2.7865762822329998e-03</internalNodes>
          <leafValues>
            -4.9393472075462341e-01 3.6087799817323685e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -2.8449655510485172e-03</internalNodes>
          <leafValues>
            1.8369005620479584e-01 -1.0157648473978043e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 2.6597497053444386e-03</internalNodes>
          <leafValues>
            -1.3952374458312988e-01 2.0703084766864777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 -5.6292951107025146e-02</internalNodes>
          <leafValues>
            -6.0930854082107544e-01 3.0556438490748405e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 -1.0071234777569771e-02</internalNodes>
          <leafValues>
            -4.2173045873641968e-01 3.7889629602432251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -4.5513297664001584e-04</internalNodes>
          <leafValues>
            1.1732056736946106e-01 -1.4928311109542847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -1.4334453269839287e-02</internalNodes>
          <leafValues>
            -4.4432935118675232e-01 5.1205221563577652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 1.3478695414960384e-02</internalNodes>
          <leafValues>
            -7.0342905819416046e-02 2.8167584538459778e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -4.1750300675630569e-02</internalNodes>
          <leafValues>
            -6.0677444934844971e-01 3.7103701382875443e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -1.1943789571523666e-01</internalNodes>
          <leafValues>
            -4.9805441498756409e-01 3.1286232173442841e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -1.6077753156423569e-02</internalNodes>
          <leafValues>
            -3.5220834612846375e-01 5.9646461158990860e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -1.3906703679822385e-04</internalNodes>
          <leafValues>
            1.1499920487403870e-01 -1.4996419847011566e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 1.5705507993698120e-01</internalNodes>
          <leafValues>
            2.3384151980280876e-02 -7.7177828550338745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -2.2725928574800491e-02</internalNodes>
          <leafValues>
            -8.6038112640380859e-01 1.4356865547597408e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 2.6562055572867393e-03</internalNodes>
          <leafValues>
            4.3975796550512314e-02 -3.4253504872322083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -9.7704352810978889e-04</internalNodes>
          <leafValues>
            1.5298415720462799e-01 -1.1260842531919479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -1.0920177213847637e-02</internalNodes>
          <leafValues>
            -4.4786816835403442e-01 4.0022097527980804e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 -1.9320201317896135e-05</internalNodes>
          <leafValues>
            1.1352602392435074e-01 -1.5715369582176208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 2.2166136186569929e-03</internalNodes>
          <leafValues>
            -1.0212555527687073e-01 1.6790905594825745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -7.7792736701667309e-03</internalNodes>
          <leafValues>
            1.6737413406372070e-01 -1.1345876008272171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 -2.4603896308690310e-03</internalNodes>
          <leafValues>
            1.9691690802574158e-01 -8.3373516798019409e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 7.1380506269633770e-03</internalNodes>
          <leafValues>
            -9.7767271101474762e-02 1.9171717762947083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 7.4243515729904175e-02</internalNodes>
          <leafValues>
            -5.5049046874046326e-02 3.1301641464233398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 1.4943709596991539e-02</internalNodes>
          <leafValues>
            -5.8265913277864456e-02 2.9597723484039307e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -1.5220949426293373e-02</internalNodes>
          <leafValues>
            2.2983746230602264e-01 -1.3127557933330536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 3.4465207718312740e-03</internalNodes>
          <leafValues>
            4.3414946645498276e-02 -3.8324353098869324e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>81</maxWeakCount>
      <stageThreshold>-1.2670911122113466e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 284 -5.9592115879058838e-01</internalNodes>
          <leafValues>
            4.6733668446540833e-01 -1.3480432331562042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 3.4406888298690319e-03</internalNodes>
          <leafValues>
            -1.2847059965133667e-01 3.4821864962577820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 -3.9117210544645786e-03</internalNodes>
          <leafValues>
            1.5030586719512939e-01 -2.5940909981727600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -4.7566415742039680e-03</internalNodes>
          <leafValues>
            2.0439690351486206e-01 -1.5822079777717590e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 8.2410126924514771e-03</internalNodes>
          <leafValues>
            -8.1779591739177704e-02 3.0341133475303650e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 -9.6562672406435013e-03</internalNodes>
          <leafValues>
            2.9115736484527588e-01 -8.6961202323436737e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -7.3901541531085968e-02</internalNodes>
          <leafValues>
            -6.9739449024200439e-01 7.0672877132892609e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -2.4899288546293974e-03</internalNodes>
          <leafValues>
            -4.4587036967277527e-01 1.8499400466680527e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 3.6929128691554070e-04</internalNodes>
          <leafValues>
            9.6422411501407623e-02 -2.6593875885009766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 5.1595866680145264e-03</internalNodes>
          <leafValues>
            -1.2955945730209351e-01 1.7518083751201630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 1.7316853627562523e-03</internalNodes>
          <leafValues>
            4.3420638889074326e-02 -4.4917964935302734e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 9.0093351900577545e-03</internalNodes>
          <leafValues>
            -1.0786585509777069e-01 2.0758199691772461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 6.1147403903305531e-03</internalNodes>
          <leafValues>
            -9.6004970371723175e-02 2.6070964336395264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 1.2057737912982702e-03</internalNodes>
          <leafValues>
            6.3502237200737000e-02 -3.8026133179664612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 2.9041832312941551e-03</internalNodes>
          <leafValues>
            -1.0012666881084442e-01 2.1804304420948029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -5.5791195482015610e-03</internalNodes>
          <leafValues>
            1.5354685485363007e-01 -1.3549508154392242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -6.9245686754584312e-03</internalNodes>
          <leafValues>
            -2.3006698489189148e-01 9.3881405889987946e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 1.6374376136809587e-03</internalNodes>
          <leafValues>
            3.7404712289571762e-02 -4.8836272954940796e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 3.1926319934427738e-03</internalNodes>
          <leafValues>
            -9.6305184066295624e-02 2.3678493499755859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 4.4186376035213470e-03</internalNodes>
          <leafValues>
            -9.5854803919792175e-02 2.3158265650272369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 7.1288933977484703e-03</internalNodes>
          <leafValues>
            4.3175373226404190e-02 -4.9059042334556580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -5.4460680112242699e-03</internalNodes>
          <leafValues>
            1.6691873967647552e-01 -1.3301685452461243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -1.7099257092922926e-03</internalNodes>
          <leafValues>
            1.1231287568807602e-01 -2.1028482913970947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 -7.3967495700344443e-04</internalNodes>
          <leafValues>
            1.5372763574123383e-01 -1.5210247039794922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 4.6009458601474762e-03</internalNodes>
          <leafValues>
            -7.8704461455345154e-02 2.6015025377273560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 1.1172809172421694e-03</internalNodes>
          <leafValues>
            6.0532644391059875e-02 -3.4233146905899048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -5.5625513195991516e-03</internalNodes>
          <leafValues>
            1.9332799315452576e-01 -1.0464267432689667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -5.9543870389461517e-02</internalNodes>
          <leafValues>
            -5.6219762563705444e-01 3.8888260722160339e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -1.2996723875403404e-02</internalNodes>
          <leafValues>
            2.5431093573570251e-01 -8.4480561316013336e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 -1.8992233090102673e-03</internalNodes>
          <leafValues>
            -2.8778710961341858e-01 7.2008587419986725e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 1.3818217441439629e-02</internalNodes>
          <leafValues>
            -9.6689008176326752e-02 2.0206095278263092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -3.3895941451191902e-03</internalNodes>
          <leafValues>
            -4.2737722396850586e-01 4.7597330063581467e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 4.1082473471760750e-03</internalNodes>
          <leafValues>
            3.2176736742258072e-02 -5.2323555946350098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -6.9419853389263153e-04</internalNodes>
          <leafValues>
            2.2282834351062775e-01 -9.1383084654808044e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 -3.8483128882944584e-03</internalNodes>
          <leafValues>
            1.9085329771041870e-01 -1.1389815062284470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 5.1516145467758179e-03</internalNodes>
          <leafValues>
            -8.9428827166557312e-02 2.4244758486747742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 -3.1709573231637478e-03</internalNodes>
          <leafValues>
            1.8432448804378510e-01 -1.0627864301204681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -4.2087681591510773e-02</internalNodes>
          <leafValues>
            -5.6650882959365845e-01 3.5261821001768112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 3.9599617011845112e-03</internalNodes>
          <leafValues>
            -1.1879553645849228e-01 1.7489355802536011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -7.4021434411406517e-03</internalNodes>
          <leafValues>
            -4.2063552141189575e-01 4.2534589767456055e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -4.0981341153383255e-03</internalNodes>
          <leafValues>
            1.7542575299739838e-01 -1.0045618563890457e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 1.7163488082587719e-03</internalNodes>
          <leafValues>
            -9.9550664424896240e-02 2.0934544503688812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -2.5577496737241745e-02</internalNodes>
          <leafValues>
            2.7582097053527832e-01 -6.9799005985260010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -1.4561088755726814e-02</internalNodes>
          <leafValues>
            3.2706713676452637e-01 -5.8076869696378708e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 1.0554574429988861e-01</internalNodes>
          <leafValues>
            2.4373754858970642e-02 -7.0623582601547241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 1.0336702689528465e-02</internalNodes>
          <leafValues>
            2.1183740347623825e-02 -6.7651885747909546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -2.3484867997467518e-03</internalNodes>
          <leafValues>
            1.8236343562602997e-01 -9.0919755399227142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 -2.2488408721983433e-03</internalNodes>
          <leafValues>
            2.4125187098979950e-01 -9.3171633780002594e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 -3.6741101741790771e-01</internalNodes>
          <leafValues>
            5.2159911394119263e-01 -3.3690437674522400e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 1.1781431734561920e-02</internalNodes>
          <leafValues>
            3.9011124521493912e-02 -5.0512295961380005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 6.7557251895777881e-05</internalNodes>
          <leafValues>
            -1.6366426646709442e-01 1.0067381709814072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 8.8666491210460663e-03</internalNodes>
          <leafValues>
            -7.0314079523086548e-02 2.4340490996837616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 5.4827602580189705e-03</internalNodes>
          <leafValues>
            -8.0460906028747559e-02 2.2118601202964783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 -8.6676533101126552e-05</internalNodes>
          <leafValues>
            1.2849520146846771e-01 -1.5611001849174500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 6.1807474121451378e-03</internalNodes>
          <leafValues>
            -5.5467169731855392e-02 3.4271341562271118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 1.3823938369750977e-01</internalNodes>
          <leafValues>
            -5.1858790218830109e-02 2.8290724754333496e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -9.3806564807891846e-02</internalNodes>
          <leafValues>
            -7.1771287918090820e-01 3.0812300741672516e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 8.1313923001289368e-03</internalNodes>
          <leafValues>
            -1.0823809355497360e-01 1.5150311589241028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -2.0387720724102110e-05</internalNodes>
          <leafValues>
            1.0707717388868332e-01 -1.5534499287605286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 -1.0353778488934040e-02</internalNodes>
          <leafValues>
            1.8805946409702301e-01 -9.7627580165863037e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 1.7188515048474073e-03</internalNodes>
          <leafValues>
            5.7441238313913345e-02 -2.9822382330894470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 1.7477349610999227e-03</internalNodes>
          <leafValues>
            -9.7285918891429901e-02 1.8037793040275574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -2.5902267079800367e-03</internalNodes>
          <leafValues>
            -4.6425604820251465e-01 3.7098951637744904e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 7.3259919881820679e-03</internalNodes>
          <leafValues>
            -7.2331041097640991e-02 2.7186065912246704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -1.8176033627241850e-03</internalNodes>
          <leafValues>
            -2.0640724897384644e-01 8.6915664374828339e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 6.2469677068293095e-03</internalNodes>
          <leafValues>
            4.1189618408679962e-02 -3.7588617205619812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -5.9554623439908028e-03</internalNodes>
          <leafValues>
            1.6848556697368622e-01 -1.0695867985486984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 1.1597329378128052e-01</internalNodes>
          <leafValues>
            2.3629188537597656e-02 -7.5515758991241455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 1.9705737940967083e-03</internalNodes>
          <leafValues>
            -1.1181556433439255e-01 1.5460956096649170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 8.1387229263782501e-02</internalNodes>
          <leafValues>
            2.8370920568704605e-02 -6.0132712125778198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 -6.3531532883644104e-02</internalNodes>
          <leafValues>
            -4.8044511675834656e-01 3.2430052757263184e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -7.4368923902511597e-02</internalNodes>
          <leafValues>
            -3.8514250516891479e-01 4.0136083960533142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 -3.8570538163185120e-04</internalNodes>
          <leafValues>
            1.5944769978523254e-01 -1.3504458963871002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 6.5828976221382618e-03</internalNodes>
          <leafValues>
            -6.8254388868808746e-02 2.6124829053878784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 8.7144047021865845e-02</internalNodes>
          <leafValues>
            5.6732583791017532e-02 -3.1203654408454895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -3.6849379539489746e-02</internalNodes>
          <leafValues>
            -5.3233557939529419e-01 2.7127545326948166e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -2.4254804011434317e-03</internalNodes>
          <leafValues>
            2.3707284033298492e-01 -7.2362340986728668e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -1.9521740078926086e-01</internalNodes>
          <leafValues>
            -3.4278103709220886e-01 4.8443343490362167e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 1.6901962459087372e-02</internalNodes>
          <leafValues>
            1.6119265928864479e-02 -8.9461356401443481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 1.0280191898345947e-02</internalNodes>
          <leafValues>
            -6.9520555436611176e-02 2.4541401863098145e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 -4.6871490776538849e-02</internalNodes>
          <leafValues>
            1.8023146688938141e-01 -9.2139802873134613e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>89</maxWeakCount>
      <stageThreshold>-1.1968822628259659e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 508 -4.7922983765602112e-02</internalNodes>
          <leafValues>
            4.2316016554832458e-01 -1.2711313366889954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -1.0876610875129700e-02</internalNodes>
          <leafValues>
            2.6740640401840210e-01 -1.6043014824390411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -8.1528844311833382e-03</internalNodes>
          <leafValues>
            -3.5030156373977661e-01 9.5149837434291840e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 1.5597071498632431e-02</internalNodes>
          <leafValues>
            -1.5071977674961090e-01 2.2430211305618286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 2.2932289168238640e-02</internalNodes>
          <leafValues>
            -6.4238481223583221e-02 3.8346940279006958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 9.9875368177890778e-03</internalNodes>
          <leafValues>
            1.7356608062982559e-02 -5.6440556049346924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 -2.3648228496313095e-02</internalNodes>
          <leafValues>
            1.3833667337894440e-01 -1.6027013957500458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 7.6073809759691358e-04</internalNodes>
          <leafValues>
            -1.4873769879341125e-01 1.6068452596664429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -6.2973406165838242e-03</internalNodes>
          <leafValues>
            -4.7344610095024109e-01 5.6521192193031311e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -2.2682703565806150e-03</internalNodes>
          <leafValues>
            -2.7586635947227478e-01 7.2527475655078888e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 1.4556515961885452e-02</internalNodes>
          <leafValues>
            -7.0183113217353821e-02 2.9445156455039978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 8.3313465118408203e-02</internalNodes>
          <leafValues>
            4.6734385192394257e-02 -5.3987616300582886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -2.5416228920221329e-02</internalNodes>
          <leafValues>
            3.0069229006767273e-01 -7.1228422224521637e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -9.1290995478630066e-03</internalNodes>
          <leafValues>
            -5.4386961460113525e-01 4.3536521494388580e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 9.9334605038166046e-03</internalNodes>
          <leafValues>
            5.1192875951528549e-02 -3.4638398885726929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 -5.6197871454060078e-03</internalNodes>
          <leafValues>
            1.1928911507129669e-01 -1.4265879988670349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -1.3164838310331106e-03</internalNodes>
          <leafValues>
            1.5593802928924561e-01 -1.3042385876178741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 1.6300506889820099e-02</internalNodes>
          <leafValues>
            6.7543134093284607e-02 -2.8315931558609009e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 3.1905947253108025e-03</internalNodes>
          <leafValues>
            -8.5751540958881378e-02 2.1308955550193787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 -3.7065357901155949e-04</internalNodes>
          <leafValues>
            -2.8650572896003723e-01 6.7157678306102753e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 -2.8070661937817931e-04</internalNodes>
          <leafValues>
            -2.5294485688209534e-01 7.6519645750522614e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 5.3664911538362503e-03</internalNodes>
          <leafValues>
            -9.8263926804065704e-02 1.9641004502773285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -5.4597370326519012e-03</internalNodes>
          <leafValues>
            2.2231356799602509e-01 -1.0927501320838928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -7.7753956429660320e-04</internalNodes>
          <leafValues>
            1.0309104621410370e-01 -2.0047084987163544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 4.6019707806408405e-03</internalNodes>
          <leafValues>
            -1.6275849938392639e-01 1.2307941168546677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 1.6587240388616920e-03</internalNodes>
          <leafValues>
            6.4275480806827545e-02 -2.7435040473937988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 4.3039284646511078e-03</internalNodes>
          <leafValues>
            -7.4636243283748627e-02 2.6288902759552002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 -2.1525548771023750e-02</internalNodes>
          <leafValues>
            -7.2169291973114014e-01 2.6110442355275154e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 3.6762466188520193e-03</internalNodes>
          <leafValues>
            -8.1555463373661041e-02 2.2609238326549530e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -2.5926469243131578e-04</internalNodes>
          <leafValues>
            1.4931619167327881e-01 -1.6541229188442230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -1.2834684457629919e-04</internalNodes>
          <leafValues>
            -1.8993793427944183e-01 9.9457070231437683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -7.3548927903175354e-02</internalNodes>
          <leafValues>
            -5.1256316900253296e-01 3.4234821796417236e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 7.1142055094242096e-03</internalNodes>
          <leafValues>
            -8.8242128491401672e-02 2.3584717512130737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 -1.2967470102012157e-02</internalNodes>
          <leafValues>
            2.1850040555000305e-01 -7.5959056615829468e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 1.9222479313611984e-02</internalNodes>
          <leafValues>
            -1.0491007566452026e-01 2.1512441337108612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 3.2824520021677017e-03</internalNodes>
          <leafValues>
            3.8250356912612915e-02 -5.7834041118621826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -5.3054440766572952e-02</internalNodes>
          <leafValues>
            -4.5643380284309387e-01 3.4023843705654144e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 5.5997506715357304e-03</internalNodes>
          <leafValues>
            4.3395768851041794e-02 -3.5121294856071472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -2.9805267229676247e-02</internalNodes>
          <leafValues>
            1.5151782333850861e-01 -1.2124320864677429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 -2.5662377011030912e-03</internalNodes>
          <leafValues>
            1.8450322747230530e-01 -1.0931450873613358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -2.3972974158823490e-03</internalNodes>
          <leafValues>
            1.7158339917659760e-01 -8.9657530188560486e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 3.1308359466493130e-03</internalNodes>
          <leafValues>
            -7.7737435698509216e-02 2.0012436807155609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 1.6812785761430860e-03</internalNodes>
          <leafValues>
            -1.0003841668367386e-01 1.6214108467102051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -5.8129169046878815e-02</internalNodes>
          <leafValues>
            -2.5072920322418213e-01 8.5472121834754944e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -2.2855638526380062e-03</internalNodes>
          <leafValues>
            1.6718748211860657e-01 -1.1229280382394791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -7.3785733547993004e-05</internalNodes>
          <leafValues>
            1.1525534838438034e-01 -1.4266644418239594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 -7.7720207627862692e-04</internalNodes>
          <leafValues>
            -3.1615993380546570e-01 4.9255702644586563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 6.0402811504900455e-03</internalNodes>
          <leafValues>
            2.7479479089379311e-02 -5.3853994607925415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 3.1334448140114546e-03</internalNodes>
          <leafValues>
            -9.4044975936412811e-02 1.7796367406845093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 -1.3662721030414104e-03</internalNodes>
          <leafValues>
            -4.1305300593376160e-01 4.3145101517438889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 1.5477803535759449e-03</internalNodes>
          <leafValues>
            3.8986220955848694e-02 -3.8191640377044678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -4.5690517872571945e-03</internalNodes>
          <leafValues>
            1.1214124411344528e-01 -1.3236330449581146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -5.9466511011123657e-03</internalNodes>
          <leafValues>
            -5.2583718299865723e-01 3.0712831765413284e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 3.9308476261794567e-03</internalNodes>
          <leafValues>
            -1.3743861019611359e-01 1.0958056896924973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 8.8898278772830963e-03</internalNodes>
          <leafValues>
            -6.2956258654594421e-02 2.4968069791793823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -3.6421215627342463e-03</internalNodes>
          <leafValues>
            1.5970791876316071e-01 -1.0568594932556152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 9.9476817995309830e-03</internalNodes>
          <leafValues>
            3.1526576727628708e-02 -5.2375775575637817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 -7.9989675432443619e-03</internalNodes>
          <leafValues>
            3.5177937150001526e-01 -4.7554794698953629e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 -5.1582006562966853e-05</internalNodes>
          <leafValues>
            1.1001223325729370e-01 -1.6155172884464264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 -3.1433381140232086e-02</internalNodes>
          <leafValues>
            -8.7491220235824585e-01 1.5286117792129517e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -3.4612095914781094e-03</internalNodes>
          <leafValues>
            2.4458062648773193e-01 -7.4016630649566650e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -4.1377894580364227e-02</internalNodes>
          <leafValues>
            -3.9323350787162781e-01 4.1527919471263885e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 -1.8434787634760141e-03</internalNodes>
          <leafValues>
            1.8009185791015625e-01 -8.2134909927845001e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 9.6752695739269257e-02</internalNodes>
          <leafValues>
            2.6226298883557320e-02 -6.2465608119964600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 3.8531986065208912e-03</internalNodes>
          <leafValues>
            -9.7009547054767609e-02 1.5723939239978790e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 -6.8713456392288208e-02</internalNodes>
          <leafValues>
            -4.0879344940185547e-01 3.6779690533876419e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -9.8491728305816650e-02</internalNodes>
          <leafValues>
            2.5345271825790405e-01 -5.8829706162214279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -1.3124613463878632e-01</internalNodes>
          <leafValues>
            -7.0977461338043213e-01 2.4894192814826965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 1.9170942323398776e-05</internalNodes>
          <leafValues>
            -1.5870344638824463e-01 9.9886916577816010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -2.3481063544750214e-04</internalNodes>
          <leafValues>
            1.3924238085746765e-01 -1.1326166242361069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 -8.2198351621627808e-02</internalNodes>
          <leafValues>
            -5.1609021425247192e-01 2.7905931696295738e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -1.2293476611375809e-03</internalNodes>
          <leafValues>
            1.4463753998279572e-01 -9.8474152386188507e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 -4.1863112710416317e-04</internalNodes>
          <leafValues>
            1.1964939534664154e-01 -1.2543192505836487e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 1.1664538644254208e-02</internalNodes>
          <leafValues>
            2.5298530235886574e-02 -5.4786914587020874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -7.9471282660961151e-03</internalNodes>
          <leafValues>
            3.1390991806983948e-01 -4.7826305031776428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 -2.5047887116670609e-02</internalNodes>
          <leafValues>
            -8.1725251674652100e-01 1.7551004886627197e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -1.7297321557998657e-01</internalNodes>
          <leafValues>
            -7.0397019386291504e-01 1.4889704063534737e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -2.6245165616273880e-02</internalNodes>
          <leafValues>
            1.5491250157356262e-01 -8.4351882338523865e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 -2.5080242194235325e-03</internalNodes>
          <leafValues>
            1.5493650734424591e-01 -1.0811317712068558e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 8.2725621759891510e-03</internalNodes>
          <leafValues>
            -6.7173048853874207e-02 2.2865280508995056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -1.2996252626180649e-02</internalNodes>
          <leafValues>
            1.6030037403106689e-01 -1.0060486942529678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 5.1074177026748657e-03</internalNodes>
          <leafValues>
            -6.4491666853427887e-02 2.1455864608287811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 2.2865831851959229e-03</internalNodes>
          <leafValues>
            8.7029106914997101e-02 -1.8014438450336456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 1.1190216988325119e-02</internalNodes>
          <leafValues>
            -6.9557048380374908e-02 2.8409594297409058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -3.2006073743104935e-02</internalNodes>
          <leafValues>
            -6.0793805122375488e-01 3.1429700553417206e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 5.5618416517972946e-03</internalNodes>
          <leafValues>
            -7.2889514267444611e-02 1.9813334941864014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -4.3197569902986288e-04</internalNodes>
          <leafValues>
            -2.5169855356216431e-01 6.0853078961372375e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 2.4878914700821042e-04</internalNodes>
          <leafValues>
            6.6733673214912415e-02 -2.2307205200195312e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 2.4605043232440948e-02</internalNodes>
          <leafValues>
            4.3155729770660400e-02 -3.1799268722534180e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>99</maxWeakCount>
      <stageThreshold>-1.1449271440505981e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 46 6.4712297171354294e-03</internalNodes>
          <leafValues>
            -2.3859465122222900e-01 2.1739129722118378e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 5.9272036887705326e-03</internalNodes>
          <leafValues>
            -1.1781952530145645e-01 3.6422407627105713e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -2.0722508430480957e-02</internalNodes>
          <leafValues>
            2.3915655910968781e-01 -1.2745170295238495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 1.3236258178949356e-02</internalNodes>
          <leafValues>
            -1.3369466364383698e-01 2.3148137331008911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 -1.3668039441108704e-01</internalNodes>
          <leafValues>
            2.2703725099563599e-01 -1.1234564334154129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -8.7057624477893114e-04</internalNodes>
          <leafValues>
            2.3599410057067871e-01 -8.8532544672489166e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 9.7513303160667419e-02</internalNodes>
          <leafValues>
            8.4243044257164001e-02 -3.7257301807403564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 1.1872231960296631e-02</internalNodes>
          <leafValues>
            -1.0143805295228958e-01 2.6899647712707520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -6.5793702378869057e-03</internalNodes>
          <leafValues>
            -4.5317310094833374e-01 9.4881124794483185e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 9.2231333255767822e-03</internalNodes>
          <leafValues>
            -1.0169629752635956e-01 2.6526761054992676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 2.0482968538999557e-03</internalNodes>
          <leafValues>
            9.1314405202865601e-02 -2.8740769624710083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 1.6809296794235706e-03</internalNodes>
          <leafValues>
            -1.3491810858249664e-01 1.6482049226760864e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 -8.9459214359521866e-03</internalNodes>
          <leafValues>
            1.9258858263492584e-01 -9.5432095229625702e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 1.2010699138045311e-03</internalNodes>
          <leafValues>
            -1.2978105247020721e-01 1.5541999042034149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -3.1197951175272465e-03</internalNodes>
          <leafValues>
            1.7153412103652954e-01 -1.0200410336256027e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 -5.1094745285809040e-03</internalNodes>
          <leafValues>
            -2.1426516771316528e-01 7.2247676551342010e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 4.7869095578789711e-03</internalNodes>
          <leafValues>
            3.5494256764650345e-02 -4.9432742595672607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 6.8334918469190598e-03</internalNodes>
          <leafValues>
            7.3770828545093536e-02 -2.1547648310661316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -1.7233482139999978e-05</internalNodes>
          <leafValues>
            1.1060149967670441e-01 -1.8786810338497162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 2.1280920132994652e-02</internalNodes>
          <leafValues>
            4.2402271181344986e-02 -4.3418064713478088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -1.3024777872487903e-03</internalNodes>
          <leafValues>
            1.6499699652194977e-01 -1.0539735853672028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -4.0897965431213379e-02</internalNodes>
          <leafValues>
            -3.8122031092643738e-01 5.6069314479827881e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 -3.1356216641142964e-04</internalNodes>
          <leafValues>
            -2.0812183618545532e-01 6.9413967430591583e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 -1.3898106990382075e-03</internalNodes>
          <leafValues>
            2.0726943016052246e-01 -8.2322821021080017e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -3.1098958570510149e-03</internalNodes>
          <leafValues>
            2.3299840092658997e-01 -7.5012341141700745e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 1.0060268640518188e-01</internalNodes>
          <leafValues>
            5.8035671710968018e-02 -3.2379493117332458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 4.9136718735098839e-03</internalNodes>
          <leafValues>
            2.5942120701074600e-02 -5.4128092527389526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -2.0446183159947395e-02</internalNodes>
          <leafValues>
            -7.5484704971313477e-01 2.0391808822751045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 1.7898045480251312e-02</internalNodes>
          <leafValues>
            4.7860082238912582e-02 -3.2023185491561890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 -1.1898371158167720e-03</internalNodes>
          <leafValues>
            -4.1132816672325134e-01 3.6988537758588791e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 3.1422844040207565e-04</internalNodes>
          <leafValues>
            -1.6046427190303802e-01 1.0193419456481934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -1.4548967592418194e-02</internalNodes>
          <leafValues>
            1.6823728382587433e-01 -1.0369278490543365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 6.3641052693128586e-03</internalNodes>
          <leafValues>
            -9.7770057618618011e-02 1.9897909462451935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -6.9415075704455376e-03</internalNodes>
          <leafValues>
            2.0467241108417511e-01 -1.0968141257762909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 -1.2531640822999179e-04</internalNodes>
          <leafValues>
            -1.4843469858169556e-01 1.1897414922714233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 4.0758932009339333e-03</internalNodes>
          <leafValues>
            -6.9753684103488922e-02 2.5434017181396484e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 -3.0883830040693283e-02</internalNodes>
          <leafValues>
            -5.9232556819915771e-01 2.9634207487106323e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 5.6998117361217737e-04</internalNodes>
          <leafValues>
            -1.4082534611225128e-01 1.1583907902240753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 -1.9078738987445831e-03</internalNodes>
          <leafValues>
            -2.5698101520538330e-01 5.9082448482513428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -1.7612126612220891e-05</internalNodes>
          <leafValues>
            9.9244013428688049e-02 -1.4922772347927094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.4810149557888508e-02</internalNodes>
          <leafValues>
            -3.6396363377571106e-01 5.2592284977436066e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 2.7910387143492699e-03</internalNodes>
          <leafValues>
            -1.0894748568534851e-01 1.3752424716949463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -2.2257090313360095e-04</internalNodes>
          <leafValues>
            -1.8458279967308044e-01 7.7402517199516296e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 -2.3504199925810099e-03</internalNodes>
          <leafValues>
            1.7785945534706116e-01 -8.1019647419452667e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 7.9159148037433624e-02</internalNodes>
          <leafValues>
            3.6410152912139893e-02 -4.1739121079444885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 3.1281197443604469e-03</internalNodes>
          <leafValues>
            5.0794918090105057e-02 -2.6900321245193481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -4.1502416133880615e-01</internalNodes>
          <leafValues>
            -8.3116579055786133e-01 1.5585016459226608e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 2.1869428455829620e-03</internalNodes>
          <leafValues>
            -7.8475199639797211e-02 1.8391130864620209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 -9.3236286193132401e-03</internalNodes>
          <leafValues>
            2.3241026699542999e-01 -7.1962766349315643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 -5.8968372642993927e-02</internalNodes>
          <leafValues>
            -5.8241522312164307e-01 2.5552695617079735e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 -9.0829851105809212e-03</internalNodes>
          <leafValues>
            -5.3405386209487915e-01 2.2542756050825119e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -8.0352872610092163e-03</internalNodes>
          <leafValues>
            3.2391440868377686e-01 -5.7294487953186035e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -5.3339907899498940e-03</internalNodes>
          <leafValues>
            1.5994940698146820e-01 -1.0264366865158081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 -2.9180938145145774e-04</internalNodes>
          <leafValues>
            1.2332494556903839e-01 -1.3438370823860168e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -3.0445467680692673e-02</internalNodes>
          <leafValues>
            2.9248285293579102e-01 -5.0277806818485260e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 -2.6363562210462987e-04</internalNodes>
          <leafValues>
            1.0748205333948135e-01 -1.4099405705928802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 2.5883386842906475e-03</internalNodes>
          <leafValues>
            4.3894927948713303e-02 -3.4222778677940369e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 1.5815621009096503e-03</internalNodes>
          <leafValues>
            -9.7957246005535126e-02 1.4702150225639343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 4.5295886695384979e-02</internalNodes>
          <leafValues>
            -1.2153458595275879e-01 1.2127755582332611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 -1.5405981242656708e-01</internalNodes>
          <leafValues>
            -7.3163431882858276e-01 1.8868973478674889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 2.1115392446517944e-03</internalNodes>
          <leafValues>
            -8.8631451129913330e-02 1.7010518908500671e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 -2.3076668381690979e-02</internalNodes>
          <leafValues>
            -7.7504837512969971e-01 1.9792418926954269e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 3.7155321333557367e-03</internalNodes>
          <leafValues>
            2.0131314173340797e-02 -6.0581499338150024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 2.8130062855780125e-03</internalNodes>
          <leafValues>
            -8.9591629803180695e-02 1.6661351919174194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 1.3395242393016815e-01</internalNodes>
          <leafValues>
            -3.6051973700523376e-02 4.2750310897827148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 4.4097574427723885e-03</internalNodes>
          <leafValues>
            -7.2747647762298584e-02 1.9182707369327545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -4.1510686278343201e-03</internalNodes>
          <leafValues>
            -3.1852433085441589e-01 4.6847324818372726e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 7.9932401422411203e-04</internalNodes>
          <leafValues>
            5.8118723332881927e-02 -2.5908306241035461e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -2.3807190358638763e-02</internalNodes>
          <leafValues>
            -7.2987723350524902e-01 1.7958018928766251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 1.5224768780171871e-02</internalNodes>
          <leafValues>
            -5.2644189447164536e-02 2.6248744130134583e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -2.5035919621586800e-02</internalNodes>
          <leafValues>
            -3.7229201197624207e-01 3.8405865430831909e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -4.7599393874406815e-02</internalNodes>
          <leafValues>
            -3.4885346889495850e-01 3.6348745226860046e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -3.3410498872399330e-04</internalNodes>
          <leafValues>
            1.1395082622766495e-01 -1.1849607527256012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -1.1241290718317032e-02</internalNodes>
          <leafValues>
            1.7623677849769592e-01 -1.0765830427408218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -2.2378690482582897e-04</internalNodes>
          <leafValues>
            9.7787834703922272e-02 -1.7915073037147522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 -1.9181014504283667e-03</internalNodes>
          <leafValues>
            1.7902144789695740e-01 -7.7959887683391571e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 8.9224206749349833e-04</internalNodes>
          <leafValues>
            -7.3632590472698212e-02 1.9994693994522095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 1.1865932494401932e-02</internalNodes>
          <leafValues>
            9.1398768126964569e-02 -1.7662850022315979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -2.7095705270767212e-02</internalNodes>
          <leafValues>
            -3.6706030368804932e-01 4.5634273439645767e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 1.0763160884380341e-02</internalNodes>
          <leafValues>
            -6.5601654350757599e-02 2.1373856067657471e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 -3.6555808037519455e-04</internalNodes>
          <leafValues>
            -1.4942367374897003e-01 9.3801319599151611e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 1.1657904833555222e-02</internalNodes>
          <leafValues>
            2.6525149121880531e-02 -5.3211814165115356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 6.5716560930013657e-03</internalNodes>
          <leafValues>
            -7.0364899933338165e-02 2.0553746819496155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 2.2443680791184306e-04</internalNodes>
          <leafValues>
            6.8033888936042786e-02 -2.0781730115413666e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -1.0310454294085503e-02</internalNodes>
          <leafValues>
            2.0137706398963928e-01 -6.7133419215679169e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 -1.0875829309225082e-01</internalNodes>
          <leafValues>
            -5.0289118289947510e-01 2.5559552013874054e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 2.0010200387332588e-04</internalNodes>
          <leafValues>
            -1.2667120993137360e-01 9.8205924034118652e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -1.3241398334503174e-01</internalNodes>
          <leafValues>
            1.9513821601867676e-01 -7.8571476042270660e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -6.9652341306209564e-02</internalNodes>
          <leafValues>
            -5.5570399761199951e-01 2.8154265135526657e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 1.0332869365811348e-02</internalNodes>
          <leafValues>
            -6.0119282454252243e-02 2.3506726324558258e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 2.1760687232017517e-03</internalNodes>
          <leafValues>
            -5.9845931828022003e-02 2.2260388731956482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -5.9629652649164200e-02</internalNodes>
          <leafValues>
            -4.4780188798904419e-01 3.0705263838171959e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -2.0605370402336121e-02</internalNodes>
          <leafValues>
            -6.6466051340103149e-01 1.8030276522040367e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 4.1659675538539886e-02</internalNodes>
          <leafValues>
            3.3106993883848190e-02 -3.5783407092094421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 3.6838524974882603e-03</internalNodes>
          <leafValues>
            -5.1175069063901901e-02 2.6971226930618286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 -3.6827725125476718e-04</internalNodes>
          <leafValues>
            1.2382087856531143e-01 -1.0557108372449875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -3.5819109529256821e-02</internalNodes>
          <leafValues>
            -5.9158700704574585e-01 2.3447290062904358e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -1.1364331468939781e-02</internalNodes>
          <leafValues>
            2.3522765934467316e-01 -6.3515245914459229e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 3.3483714796602726e-03</internalNodes>
          <leafValues>
            -7.8536823391914368e-02 1.7577730119228363e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1484146062284708e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 678 -4.7145158052444458e-02</internalNodes>
          <leafValues>
            2.1224185824394226e-01 -2.1426777541637421e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 9.2825423926115036e-03</internalNodes>
          <leafValues>
            -1.0559809952974319e-01 3.2683619856834412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -1.1067807674407959e-02</internalNodes>
          <leafValues>
            -3.2184186577796936e-01 9.4719864428043365e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 6.0824747197329998e-04</internalNodes>
          <leafValues>
            -1.2585893273353577e-01 2.2270366549491882e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 -4.6270784735679626e-01</internalNodes>
          <leafValues>
            5.5330216884613037e-01 -7.2543956339359283e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -3.6361895035952330e-04</internalNodes>
          <leafValues>
            1.2360750883817673e-01 -1.6974030435085297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -2.8498111292719841e-02</internalNodes>
          <leafValues>
            3.2672512531280518e-01 -4.8852637410163879e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 -3.5095349885523319e-03</internalNodes>
          <leafValues>
            -4.0279188752174377e-01 3.7734273821115494e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 -8.5476972162723541e-03</internalNodes>
          <leafValues>
            2.9489323496818542e-01 -8.1370301544666290e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 -4.1464593261480331e-02</internalNodes>
          <leafValues>
            -5.7257074117660522e-01 2.3511694744229317e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -1.0775505006313324e-01</internalNodes>
          <leafValues>
            2.1672350168228149e-01 -9.7646161913871765e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -1.1835066601634026e-02</internalNodes>
          <leafValues>
            2.7992022037506104e-01 -6.3150502741336823e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -3.0943234451115131e-03</internalNodes>
          <leafValues>
            2.0854000747203827e-01 -8.6222931742668152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 -2.0060819224454463e-05</internalNodes>
          <leafValues>
            1.1758299171924591e-01 -1.5493944287300110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 4.9656145274639130e-03</internalNodes>
          <leafValues>
            5.9861347079277039e-02 -2.6117324829101562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 -7.6664406806230545e-03</internalNodes>
          <leafValues>
            2.4424332380294800e-01 -7.1032747626304626e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 -4.4227428734302521e-03</internalNodes>
          <leafValues>
            2.3262764513492584e-01 -8.1336975097656250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -2.0574100315570831e-02</internalNodes>
          <leafValues>
            -5.5537599325180054e-01 4.2343620210886002e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 3.6096214316785336e-03</internalNodes>
          <leafValues>
            4.2822435498237610e-02 -3.6290973424911499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 2.5738883763551712e-02</internalNodes>
          <leafValues>
            1.8614714965224266e-02 -8.4685260057449341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 4.4509973376989365e-03</internalNodes>
          <leafValues>
            3.1920205801725388e-02 -4.9014729261398315e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 9.1187404468655586e-03</internalNodes>
          <leafValues>
            -8.8906876742839813e-02 1.9825580716133118e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -8.1523917615413666e-03</internalNodes>
          <leafValues>
            -3.9998498558998108e-01 4.3554488569498062e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 3.2828673720359802e-03</internalNodes>
          <leafValues>
            -9.4115614891052246e-02 1.6333752870559692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -6.9151824712753296e-01</internalNodes>
          <leafValues>
            2.9610154032707214e-01 -5.0824314355850220e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 4.5200940803624690e-04</internalNodes>
          <leafValues>
            -1.4214190840721130e-01 1.2136572599411011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 1.8322867155075073e-01</internalNodes>
          <leafValues>
            2.0252753049135208e-02 -7.7149015665054321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -3.1293354928493500e-02</internalNodes>
          <leafValues>
            1.9389472901821136e-01 -7.8592799603939056e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -9.3284249305725098e-03</internalNodes>
          <leafValues>
            1.8694044649600983e-01 -8.1021681427955627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -6.2413834035396576e-02</internalNodes>
          <leafValues>
            -4.3122321367263794e-01 3.8105297833681107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -1.1866545537486672e-03</internalNodes>
          <leafValues>
            -3.0122146010398865e-01 4.7314573079347610e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -1.0055482387542725e-01</internalNodes>
          <leafValues>
            -3.8068795204162598e-01 3.3335819840431213e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -1.7612126612220891e-05</internalNodes>
          <leafValues>
            8.6470030248165131e-02 -1.5642111003398895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -1.5061753988265991e-01</internalNodes>
          <leafValues>
            -5.0167948007583618e-01 2.7182316407561302e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 3.1433189287781715e-03</internalNodes>
          <leafValues>
            -7.9775728285312653e-02 1.9853161275386810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 3.0333532486110926e-03</internalNodes>
          <leafValues>
            -7.4365288019180298e-02 1.7450788617134094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -2.9314000159502029e-02</internalNodes>
          <leafValues>
            -2.6120927929878235e-01 5.5819649249315262e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 1.7980415374040604e-02</internalNodes>
          <leafValues>
            -5.0868686288595200e-02 3.1910127401351929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 9.5572922145947814e-04</internalNodes>
          <leafValues>
            7.0930458605289459e-02 -2.0662030577659607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 3.6832676269114017e-03</internalNodes>
          <leafValues>
            -5.7471744716167450e-02 2.6019671559333801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 1.2939486186951399e-03</internalNodes>
          <leafValues>
            3.5909697413444519e-02 -3.7740954756736755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 3.8348278030753136e-03</internalNodes>
          <leafValues>
            2.2450497373938560e-02 -5.6551069021224976e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -2.4474583566188812e-02</internalNodes>
          <leafValues>
            3.7949079275131226e-01 -3.6071889102458954e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 1.3106474652886391e-02</internalNodes>
          <leafValues>
            2.2663488984107971e-02 -6.0686802864074707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -1.0254446417093277e-02</internalNodes>
          <leafValues>
            3.2595291733741760e-01 -4.0632210671901703e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -1.8692226149141788e-03</internalNodes>
          <leafValues>
            1.4388714730739594e-01 -1.0252688080072403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 -1.0054182261228561e-02</internalNodes>
          <leafValues>
            -4.6766936779022217e-01 2.7383610606193542e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 7.9594738781452179e-04</internalNodes>
          <leafValues>
            4.9418814480304718e-02 -2.6309818029403687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 5.2717546932399273e-03</internalNodes>
          <leafValues>
            -7.1353197097778320e-02 1.8508039414882660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 -3.6156079731881618e-03</internalNodes>
          <leafValues>
            2.3377741873264313e-01 -6.0345605015754700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -2.7081830194219947e-04</internalNodes>
          <leafValues>
            1.2703099846839905e-01 -1.1187180131673813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 -1.6662985086441040e-02</internalNodes>
          <leafValues>
            1.4524245262145996e-01 -9.9259704351425171e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -6.2965820543467999e-03</internalNodes>
          <leafValues>
            1.9065684080123901e-01 -8.1526719033718109e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 1.7382116056978703e-03</internalNodes>
          <leafValues>
            4.9140013754367828e-02 -2.7493625879287720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -1.7943635582923889e-01</internalNodes>
          <leafValues>
            5.5768316984176636e-01 -2.7257280424237251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -2.8111698338761926e-04</internalNodes>
          <leafValues>
            1.1389982700347900e-01 -1.1936811357736588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 -2.5938316248357296e-03</internalNodes>
          <leafValues>
            1.2854924798011780e-01 -1.0284856706857681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 2.3748690262436867e-02</internalNodes>
          <leafValues>
            4.0304593741893768e-02 -3.2851567864418030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 -1.2819355353713036e-02</internalNodes>
          <leafValues>
            1.2954461574554443e-01 -1.0213411599397659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -2.4010230845306069e-04</internalNodes>
          <leafValues>
            1.0168685019016266e-01 -1.2872332334518433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -8.0459952354431152e-02</internalNodes>
          <leafValues>
            -2.0707263052463531e-01 6.5473489463329315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 -9.9605252034962177e-04</internalNodes>
          <leafValues>
            1.4378513395786285e-01 -9.9095746874809265e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 1.6313020023517311e-04</internalNodes>
          <leafValues>
            8.5485264658927917e-02 -1.5218350291252136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 2.5114826858043671e-02</internalNodes>
          <leafValues>
            1.4784978702664375e-02 -8.2630437612533569e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 -4.0341685526072979e-03</internalNodes>
          <leafValues>
            1.9264033436775208e-01 -6.8433977663516998e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 3.0097242444753647e-02</internalNodes>
          <leafValues>
            -3.6669574677944183e-02 3.7046027183532715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -2.2311517386697233e-04</internalNodes>
          <leafValues>
            1.1118342727422714e-01 -1.3485066592693329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 9.1925999149680138e-03</internalNodes>
          <leafValues>
            2.6574520394206047e-02 -4.6013998985290527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -1.0410513728857040e-02</internalNodes>
          <leafValues>
            2.6876690983772278e-01 -4.7571830451488495e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 1.8765099812299013e-03</internalNodes>
          <leafValues>
            2.6477331295609474e-02 -5.0275295972824097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -2.4964427575469017e-02</internalNodes>
          <leafValues>
            -8.1882739067077637e-01 1.2192086316645145e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -2.2480547428131104e-02</internalNodes>
          <leafValues>
            4.5507392287254333e-01 -2.9922468587756157e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -4.4941841624677181e-03</internalNodes>
          <leafValues>
            1.2626537680625916e-01 -1.0171209275722504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -3.5023935139179230e-02</internalNodes>
          <leafValues>
            -3.9009469747543335e-01 3.3733610063791275e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 -2.6601850986480713e-03</internalNodes>
          <leafValues>
            2.0500957965850830e-01 -6.8360574543476105e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 -3.1739127007313073e-04</internalNodes>
          <leafValues>
            1.2257467210292816e-01 -1.0739234089851379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -3.8772700354456902e-03</internalNodes>
          <leafValues>
            1.9323547184467316e-01 -7.7697336673736572e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 7.8641431173309684e-04</internalNodes>
          <leafValues>
            5.7878967374563217e-02 -2.2681356966495514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -2.2943228483200073e-02</internalNodes>
          <leafValues>
            -8.4692203998565674e-01 1.3505429029464722e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 4.1732099652290344e-01</internalNodes>
          <leafValues>
            1.0715558193624020e-02 -8.3593511581420898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 6.4446330070495605e-03</internalNodes>
          <leafValues>
            2.3104261606931686e-02 -4.5548579096794128e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 1.5709667932242155e-03</internalNodes>
          <leafValues>
            -9.0023934841156006e-02 1.3168865442276001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 1.7454558983445168e-03</internalNodes>
          <leafValues>
            -1.0862422734498978e-01 1.4415366947650909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -1.1107038706541061e-02</internalNodes>
          <leafValues>
            -2.8195169568061829e-01 4.9024432897567749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 6.9544436410069466e-03</internalNodes>
          <leafValues>
            2.2407701238989830e-02 -5.6034159660339355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 -7.7089555561542511e-03</internalNodes>
          <leafValues>
            -5.6601017713546753e-01 1.7689222469925880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -3.4785304218530655e-02</internalNodes>
          <leafValues>
            -2.2033673524856567e-01 5.7829443365335464e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 3.5541388206183910e-03</internalNodes>
          <leafValues>
            -7.5759321451187134e-02 1.6459591686725616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 6.4857639372348785e-03</internalNodes>
          <leafValues>
            -7.3490232229232788e-02 1.6665123403072357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 -3.8066070526838303e-02</internalNodes>
          <leafValues>
            -6.8895870447158813e-01 2.0091110840439796e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 1.6593869775533676e-02</internalNodes>
          <leafValues>
            2.6542285457253456e-02 -4.0173658728599548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -3.9265239611268044e-03</internalNodes>
          <leafValues>
            1.2952522933483124e-01 -9.1371856629848480e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 1.0605328716337681e-02</internalNodes>
          <leafValues>
            -6.5516158938407898e-02 1.8234480917453766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 -1.3530776777770370e-04</internalNodes>
          <leafValues>
            -1.4536930620670319e-01 8.1219039857387543e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -3.9990770164877176e-04</internalNodes>
          <leafValues>
            1.0175222903490067e-01 -1.0833892971277237e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -2.4686096236109734e-02</internalNodes>
          <leafValues>
            -1.6745294630527496e-01 7.9563073813915253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 -3.9553690701723099e-02</internalNodes>
          <leafValues>
            -2.7977910637855530e-01 3.9379872381687164e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 -5.6532502174377441e-02</internalNodes>
          <leafValues>
            -5.5029886960983276e-01 1.8879303708672523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -2.4893479421734810e-03</internalNodes>
          <leafValues>
            1.5394113957881927e-01 -7.4215970933437347e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 8.3758104592561722e-03</internalNodes>
          <leafValues>
            -7.2740741074085236e-02 2.1683603525161743e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1410189215093851e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 141 -1.7894543707370758e-02</internalNodes>
          <leafValues>
            2.9439070820808411e-01 -1.4053554832935333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -1.9979730248451233e-01</internalNodes>
          <leafValues>
            3.3849763870239258e-01 -9.0247713029384613e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 5.1822056993842125e-03</internalNodes>
          <leafValues>
            -1.2527184188365936e-01 2.6777672767639160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 4.1477955877780914e-02</internalNodes>
          <leafValues>
            -1.3241076469421387e-01 1.7893290519714355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 6.1228824779391289e-03</internalNodes>
          <leafValues>
            -7.7838867902755737e-02 2.8916001319885254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 -2.1365890279412270e-02</internalNodes>
          <leafValues>
            2.6118606328964233e-01 -8.3599947392940521e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 1.5872747171670198e-03</internalNodes>
          <leafValues>
            6.4972199499607086e-02 -3.3879593014717102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 5.6537920609116554e-03</internalNodes>
          <leafValues>
            -7.5024724006652832e-02 2.2494864463806152e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 8.9685171842575073e-03</internalNodes>
          <leafValues>
            -6.6904470324516296e-02 2.7831545472145081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 -4.6850873332004994e-05</internalNodes>
          <leafValues>
            1.1185761541128159e-01 -1.5647590160369873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 3.5730809904634953e-03</internalNodes>
          <leafValues>
            -1.6239824891090393e-01 1.4962710440158844e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -5.0963506510015577e-05</internalNodes>
          <leafValues>
            1.6614800691604614e-01 -1.3655067980289459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 1.9859501626342535e-03</internalNodes>
          <leafValues>
            -8.1167623400688171e-02 2.2182315587997437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -2.3138549178838730e-02</internalNodes>
          <leafValues>
            1.5056903660297394e-01 -1.2298707664012909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 -5.8896047994494438e-04</internalNodes>
          <leafValues>
            1.2577724456787109e-01 -1.1848472803831100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 2.3029945790767670e-02</internalNodes>
          <leafValues>
            5.7776317000389099e-02 -4.3269380927085876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 -2.5217596441507339e-02</internalNodes>
          <leafValues>
            -7.4747687578201294e-01 5.2284011617302895e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 -4.0351456846110523e-04</internalNodes>
          <leafValues>
            -1.7486447095870972e-01 7.6610542833805084e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 1.2304266914725304e-02</internalNodes>
          <leafValues>
            -7.5098752975463867e-02 2.1015135943889618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 3.9503164589405060e-03</internalNodes>
          <leafValues>
            -8.0954432487487793e-02 1.6326586902141571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -1.0361717641353607e-01</internalNodes>
          <leafValues>
            1.6112673282623291e-01 -8.8826380670070648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 1.0957219637930393e-02</internalNodes>
          <leafValues>
            -7.3250316083431244e-02 2.3794579505920410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 3.1572198495268822e-03</internalNodes>
          <leafValues>
            -9.7756810486316681e-02 1.4771799743175507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 4.3439918954391032e-05</internalNodes>
          <leafValues>
            -1.4722639322280884e-01 1.0450185835361481e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 -7.7005568891763687e-03</internalNodes>
          <leafValues>
            -3.6577773094177246e-01 4.9095518887042999e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 8.1283636391162872e-03</internalNodes>
          <leafValues>
            3.8738008588552475e-02 -3.4941169619560242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 4.1121520102024078e-02</internalNodes>
          <leafValues>
            1.4942782931029797e-02 -7.2305440902709961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 1.0485842823982239e-02</internalNodes>
          <leafValues>
            -6.7633755505084991e-02 2.0674486458301544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -1.3056454062461853e-01</internalNodes>
          <leafValues>
            2.4803230166435242e-01 -6.5714977681636810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 8.5742201190441847e-04</internalNodes>
          <leafValues>
            -7.0497162640094757e-02 2.3418794572353363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 796 -2.1727515850216150e-03</internalNodes>
          <leafValues>
            -4.4381976127624512e-01 3.4313153475522995e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 1.8033619970083237e-02</internalNodes>
          <leafValues>
            4.9334380775690079e-02 -2.6261124014854431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -2.4575326824560761e-04</internalNodes>
          <leafValues>
            9.7348339855670929e-02 -1.5125018358230591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 8.0672036856412888e-03</internalNodes>
          <leafValues>
            -6.0549952089786530e-02 2.6771953701972961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 -3.4593333839438856e-04</internalNodes>
          <leafValues>
            1.3213132321834564e-01 -1.3330942392349243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 1.1718036839738488e-03</internalNodes>
          <leafValues>
            4.4161427766084671e-02 -3.3405956625938416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 1.1648971587419510e-02</internalNodes>
          <leafValues>
            2.6254257187247276e-02 -4.9945130944252014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 -7.1843285113573074e-03</internalNodes>
          <leafValues>
            1.8670389056205750e-01 -7.6464548707008362e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -3.1816862523555756e-02</internalNodes>
          <leafValues>
            -7.4703621864318848e-01 1.6793224960565567e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 -6.5401392057538033e-03</internalNodes>
          <leafValues>
            -4.1564807295799255e-01 3.1428053975105286e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 -2.9979276005178690e-03</internalNodes>
          <leafValues>
            -2.8465971350669861e-01 4.5150753110647202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 1.9398420117795467e-03</internalNodes>
          <leafValues>
            -6.8666100502014160e-02 1.9564494490623474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 1.1532260105013847e-02</internalNodes>
          <leafValues>
            5.3691420704126358e-02 -2.4230532348155975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 -1.5524305403232574e-02</internalNodes>
          <leafValues>
            -3.7220948934555054e-01 3.3569756895303726e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 1.6762956976890564e-02</internalNodes>
          <leafValues>
            -4.0099430829286575e-02 3.4879937767982483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 -2.4779483675956726e-02</internalNodes>
          <leafValues>
            -7.0292079448699951e-01 1.9753003492951393e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 8.7789800018072128e-03</internalNodes>
          <leafValues>
            1.2907793745398521e-02 -6.7910158634185791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 -1.2794319540262222e-02</internalNodes>
          <leafValues>
            -3.3418092131614685e-01 3.3563621342182159e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 3.8056559860706329e-02</internalNodes>
          <leafValues>
            -3.4268606454133987e-02 3.6942178010940552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -2.4128062650561333e-03</internalNodes>
          <leafValues>
            1.2536704540252686e-01 -1.1665527522563934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 -7.3219105601310730e-02</internalNodes>
          <leafValues>
            -4.6810394525527954e-01 2.4454498663544655e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -9.7211226820945740e-03</internalNodes>
          <leafValues>
            1.8134562671184540e-01 -6.5488621592521667e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -6.0581387951970100e-03</internalNodes>
          <leafValues>
            1.4805872738361359e-01 -9.8419293761253357e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 4.6437178389169276e-04</internalNodes>
          <leafValues>
            6.7370429635047913e-02 -1.9270589947700500e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 -4.6834880486130714e-03</internalNodes>
          <leafValues>
            1.8482775986194611e-01 -6.6677391529083252e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 1.9149088766425848e-03</internalNodes>
          <leafValues>
            -8.5587792098522186e-02 1.5116746723651886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 -3.2540392130613327e-03</internalNodes>
          <leafValues>
            -5.2309072017669678e-01 2.2396886721253395e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 4.1640896233730018e-04</internalNodes>
          <leafValues>
            5.0043314695358276e-02 -2.2260951995849609e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 1.2584464624524117e-02</internalNodes>
          <leafValues>
            -4.6890508383512497e-02 2.4838769435882568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 -8.3545902743935585e-03</internalNodes>
          <leafValues>
            1.4922326803207397e-01 -9.3454644083976746e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 -9.5781106501817703e-03</internalNodes>
          <leafValues>
            -8.0933207273483276e-01 1.1536364443600178e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 -1.1381691694259644e-01</internalNodes>
          <leafValues>
            -4.2308369278907776e-01 2.3017155006527901e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 4.3225837871432304e-03</internalNodes>
          <leafValues>
            7.1166202425956726e-02 -1.5331153571605682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 -1.1566989123821259e-03</internalNodes>
          <leafValues>
            1.5830828249454498e-01 -8.3369262516498566e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 9.3381591141223907e-03</internalNodes>
          <leafValues>
            1.8732875585556030e-02 -5.4941636323928833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 -5.0221709534525871e-04</internalNodes>
          <leafValues>
            9.5715567469596863e-02 -1.1174529790878296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 -2.3079467937350273e-02</internalNodes>
          <leafValues>
            2.0099289715290070e-01 -5.9256441891193390e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 1.5633973479270935e-01</internalNodes>
          <leafValues>
            2.8205806389451027e-02 -4.0395519137382507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 5.2923830226063728e-03</internalNodes>
          <leafValues>
            5.0740044564008713e-02 -2.2050547599792480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 2.7425011992454529e-01</internalNodes>
          <leafValues>
            -6.1089199036359787e-02 2.1649844944477081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 -5.1806818693876266e-02</internalNodes>
          <leafValues>
            -4.6400195360183716e-01 2.5930864736437798e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 -3.3939234912395477e-02</internalNodes>
          <leafValues>
            4.1939949989318848e-01 -3.0130505561828613e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 -8.7221413850784302e-02</internalNodes>
          <leafValues>
            4.7194755077362061e-01 -2.2292766720056534e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -2.7886799070984125e-03</internalNodes>
          <leafValues>
            -2.7590700984001160e-01 4.7730565071105957e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 6.4355358481407166e-03</internalNodes>
          <leafValues>
            -5.4895281791687012e-02 2.4229995906352997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 1.2907197698950768e-02</internalNodes>
          <leafValues>
            2.6252895593643188e-02 -4.3963506817817688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 1.0512656532227993e-02</internalNodes>
          <leafValues>
            -5.0732642412185669e-02 2.4416798353195190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 -7.5185429304838181e-03</internalNodes>
          <leafValues>
            1.7834997177124023e-01 -8.3857312798500061e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 -1.0445837862789631e-02</internalNodes>
          <leafValues>
            2.7375417947769165e-01 -5.1011778414249420e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 1.0662404820322990e-02</internalNodes>
          <leafValues>
            2.2076854482293129e-02 -5.5527997016906738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 3.5807064268738031e-03</internalNodes>
          <leafValues>
            -7.7369555830955505e-02 1.5059725940227509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 1.9309245981276035e-03</internalNodes>
          <leafValues>
            4.2603455483913422e-02 -3.1543290615081787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 -1.2826254591345787e-02</internalNodes>
          <leafValues>
            -2.2204956412315369e-01 5.0181489437818527e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 -4.8997099511325359e-03</internalNodes>
          <leafValues>
            -3.4180909395217896e-01 3.2425306737422943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 -4.2376592755317688e-02</internalNodes>
          <leafValues>
            -2.7722319960594177e-01 4.0677554905414581e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 -3.5660322755575180e-03</internalNodes>
          <leafValues>
            -2.7685508131980896e-01 3.7325605750083923e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 -1.6674444079399109e-02</internalNodes>
          <leafValues>
            -8.8470619916915894e-01 1.2521793134510517e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 1.6208518063649535e-03</internalNodes>
          <leafValues>
            -7.7211610972881317e-02 1.4337599277496338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 -1.9888456445187330e-03</internalNodes>
          <leafValues>
            1.3012343645095825e-01 -8.5685648024082184e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -3.7298345705494285e-04</internalNodes>
          <leafValues>
            8.7307550013065338e-02 -1.2960296869277954e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 1.5249419957399368e-02</internalNodes>
          <leafValues>
            8.8082574307918549e-02 -1.4865764975547791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 -3.9537148550152779e-03</internalNodes>
          <leafValues>
            2.9960221052169800e-01 -4.5378699898719788e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 -9.0901914518326521e-05</internalNodes>
          <leafValues>
            8.2639761269092560e-02 -1.4820401370525360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 1.1994410306215286e-02</internalNodes>
          <leafValues>
            1.7228605225682259e-02 -5.9831237792968750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 5.0348509103059769e-03</internalNodes>
          <leafValues>
            2.1856391802430153e-02 -4.5522311329841614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 -1.5276730991899967e-03</internalNodes>
          <leafValues>
            1.2505987286567688e-01 -8.8269129395484924e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 -7.9972647130489349e-02</internalNodes>
          <leafValues>
            -5.9948313236236572e-01 1.8506344407796860e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 -6.2406975775957108e-03</internalNodes>
          <leafValues>
            1.5455655753612518e-01 -6.8704828619956970e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 1.8675755709409714e-02</internalNodes>
          <leafValues>
            -1.1202841252088547e-01 1.1786851286888123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 2.7433918789029121e-02</internalNodes>
          <leafValues>
            3.2687183469533920e-02 -3.2915955781936646e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1498760411050171e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 858 -3.5073220729827881e-02</internalNodes>
          <leafValues>
            5.0517404079437256e-01 -7.7410981059074402e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -1.0083392262458801e-02</internalNodes>
          <leafValues>
            3.9061975479125977e-01 -8.1052199006080627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 -9.6493950113654137e-03</internalNodes>
          <leafValues>
            1.9618351757526398e-01 -1.2463302910327911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 -1.2160129845142365e-01</internalNodes>
          <leafValues>
            -6.6092133522033691e-01 1.3232159428298473e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 -5.5434908717870712e-03</internalNodes>
          <leafValues>
            -3.2841277122497559e-01 5.9371653944253922e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 2.8688530437648296e-03</internalNodes>
          <leafValues>
            -9.1510504484176636e-02 1.9305171072483063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 -6.5998709201812744e-01</internalNodes>
          <leafValues>
            5.8098280429840088e-01 3.7364813033491373e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 1.3890515081584454e-02</internalNodes>
          <leafValues>
            -9.0766608715057373e-02 2.2357800602912903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 -7.2782086208462715e-03</internalNodes>
          <leafValues>
            1.2268689274787903e-01 -1.4555400609970093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 -2.5088619440793991e-03</internalNodes>
          <leafValues>
            -3.1709122657775879e-01 4.7891180962324142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 -4.9486076459288597e-03</internalNodes>
          <leafValues>
            2.2850377857685089e-01 -6.5755821764469147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 5.0703100860118866e-03</internalNodes>
          <leafValues>
            4.4208198785781860e-02 -2.9424574971199036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 -5.1106070168316364e-03</internalNodes>
          <leafValues>
            -2.2317193448543549e-01 7.2519712150096893e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 8.3891414105892181e-03</internalNodes>
          <leafValues>
            2.8521584346890450e-02 -6.1645710468292236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 -1.4006714336574078e-03</internalNodes>
          <leafValues>
            1.4890119433403015e-01 -9.4631336629390717e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 -8.5796916391700506e-04</internalNodes>
          <leafValues>
            1.7129307985305786e-01 -8.0865934491157532e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 -5.5079287849366665e-03</internalNodes>
          <leafValues>
            9.9690891802310944e-02 -1.4310120046138763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 3.3004507422447205e-03</internalNodes>
          <leafValues>
            4.1151948273181915e-02 -3.3279827237129211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 -7.1290053892880678e-04</internalNodes>
          <leafValues>
            8.5122182965278625e-02 -1.5253756940364838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 1.4795841649174690e-02</internalNodes>
          <leafValues>
            -4.8817254602909088e-02 2.9610463976860046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 -2.2627052385360003e-03</internalNodes>
          <leafValues>
            1.3376739621162415e-01 -1.2660437822341919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 877 8.3561881911009550e-04</internalNodes>
          <leafValues>
            -9.9900737404823303e-02 1.5336781740188599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 878 -2.3757901042699814e-02</internalNodes>
          <leafValues>
            2.1950426697731018e-01 -6.3896246254444122e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 2.9328994452953339e-02</internalNodes>
          <leafValues>
            -6.8660430610179901e-02 2.0239923894405365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 -1.4393606688827276e-03</internalNodes>
          <leafValues>
            -3.3737951517105103e-01 4.4024884700775146e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 -7.1443274617195129e-02</internalNodes>
          <leafValues>
            -4.8061895370483398e-01 2.3774022236466408e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 4.7125685960054398e-03</internalNodes>
          <leafValues>
            -7.1268528699874878e-02 1.8039250373840332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 -9.9287331104278564e-03</internalNodes>
          <leafValues>
            2.5975498557090759e-01 -6.1407230794429779e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 883 -2.1513360552489758e-03</internalNodes>
          <leafValues>
            -2.3856134712696075e-01 4.9761950969696045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 -1.9801504909992218e-02</internalNodes>
          <leafValues>
            -6.4689183235168457e-01 1.9705675542354584e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 -4.2079444974660873e-02</internalNodes>
          <leafValues>
            -4.1934508085250854e-01 2.3861490190029144e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 2.2113997489213943e-02</internalNodes>
          <leafValues>
            -3.0634056776762009e-02 4.0683996677398682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 -3.0795024940744042e-04</internalNodes>
          <leafValues>
            1.0168680548667908e-01 -1.1883548647165298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 -1.7157739400863647e-01</internalNodes>
          <leafValues>
            2.6189613342285156e-01 -4.7749042510986328e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 -3.1340360874310136e-04</internalNodes>
          <leafValues>
            1.2260278314352036e-01 -1.1465101689100266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 4.4325720518827438e-03</internalNodes>
          <leafValues>
            -6.0364466160535812e-02 1.9135110080242157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 -8.8726068497635424e-05</internalNodes>
          <leafValues>
            8.6908876895904541e-02 -1.5549659729003906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 1.1859311780426651e-04</internalNodes>
          <leafValues>
            7.4033379554748535e-02 -1.4265982806682587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 -1.5406413003802299e-02</internalNodes>
          <leafValues>
            1.2417458742856979e-01 -8.8853441178798676e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 3.3210238907486200e-03</internalNodes>
          <leafValues>
            -6.9224387407302856e-02 1.7074564099311829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 7.2261523455381393e-03</internalNodes>
          <leafValues>
            -6.8605974316596985e-02 1.7184433341026306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 894 5.8471495285630226e-03</internalNodes>
          <leafValues>
            6.6881559789180756e-02 -1.7208138108253479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 895 -4.0423107566311955e-04</internalNodes>
          <leafValues>
            -1.8804842233657837e-01 6.3742406666278839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 896 3.1984059605747461e-03</internalNodes>
          <leafValues>
            -8.1946939229965210e-02 1.5777893364429474e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 897 1.2539041927084327e-03</internalNodes>
          <leafValues>
            4.1939184069633484e-02 -2.7313080430030823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 898 5.5218683555722237e-03</internalNodes>
          <leafValues>
            -5.2886329591274261e-02 2.2618147730827332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 899 -2.9033340979367495e-03</internalNodes>
          <leafValues>
            1.2003479897975922e-01 -9.2923074960708618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 900 1.6335125546902418e-03</internalNodes>
          <leafValues>
            -7.6538622379302979e-02 1.4777767658233643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 901 -1.7716835718601942e-03</internalNodes>
          <leafValues>
            1.0614208132028580e-01 -1.1249890178442001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -6.7998431622982025e-03</internalNodes>
          <leafValues>
            -3.6605998873710632e-01 3.1919039785861969e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 902 1.8070046789944172e-03</internalNodes>
          <leafValues>
            -9.4100922346115112e-02 1.2009833008050919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 903 6.8444516509771347e-03</internalNodes>
          <leafValues>
            -7.2169601917266846e-02 2.0174260437488556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 904 -1.6731344163417816e-02</internalNodes>
          <leafValues>
            -2.4280793964862823e-01 6.4311511814594269e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 905 1.6952415928244591e-02</internalNodes>
          <leafValues>
            7.1709856390953064e-02 -2.2159793972969055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -4.7225231537595391e-04</internalNodes>
          <leafValues>
            -2.4415490031242371e-01 5.3359750658273697e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 906 1.7612126612220891e-05</internalNodes>
          <leafValues>
            -1.4812053740024567e-01 9.3442052602767944e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 907 1.3913934119045734e-02</internalNodes>
          <leafValues>
            1.4767777174711227e-02 -7.3114210367202759e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 908 -1.0230557993054390e-02</internalNodes>
          <leafValues>
            1.2177914381027222e-01 -8.9244313538074493e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 8.5182907059788704e-03</internalNodes>
          <leafValues>
            -6.6778279840946198e-02 2.2032904624938965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 909 -9.9655769765377045e-02</internalNodes>
          <leafValues>
            -5.1135361194610596e-01 2.4775546044111252e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 910 -6.1625637114048004e-02</internalNodes>
          <leafValues>
            -3.8058161735534668e-01 2.7992628514766693e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 911 7.2310809046030045e-03</internalNodes>
          <leafValues>
            2.4585746228694916e-02 -4.4919338822364807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 912 1.1401162482798100e-03</internalNodes>
          <leafValues>
            -9.4709679484367371e-02 1.1531953513622284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 913 1.2886435724794865e-03</internalNodes>
          <leafValues>
            -6.3865989446640015e-02 2.0286093652248383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 914 -2.1457681432366371e-03</internalNodes>
          <leafValues>
            1.8680134415626526e-01 -6.5064102411270142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 915 1.0800631716847420e-03</internalNodes>
          <leafValues>
            4.5378446578979492e-02 -2.5254806876182556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 916 7.3486873880028725e-03</internalNodes>
          <leafValues>
            -5.4603368043899536e-02 2.0779481530189514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 917 -2.1484224125742912e-02</internalNodes>
          <leafValues>
            -5.9323203563690186e-01 2.2318774834275246e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 918 -2.9218632262200117e-03</internalNodes>
          <leafValues>
            1.6604492068290710e-01 -7.8392975032329559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 919 -8.4399059414863586e-03</internalNodes>
          <leafValues>
            -5.7481700181961060e-01 1.9403301179409027e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 920 -3.8634799420833588e-04</internalNodes>
          <leafValues>
            -1.6829234361648560e-01 6.1815183609724045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 921 -1.7302101477980614e-02</internalNodes>
          <leafValues>
            -4.4729062914848328e-01 2.2773358970880508e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 922 8.4481611847877502e-03</internalNodes>
          <leafValues>
            -4.4109851121902466e-02 2.4653290212154388e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 923 -1.4085046947002411e-01</internalNodes>
          <leafValues>
            4.0470135211944580e-01 -2.7385825291275978e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 924 2.4514356255531311e-01</internalNodes>
          <leafValues>
            -2.3611707612872124e-02 4.6108248829841614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 -1.3646722072735429e-03</internalNodes>
          <leafValues>
            1.3267064094543457e-01 -9.5536604523658752e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 926 -4.1407346725463867e-02</internalNodes>
          <leafValues>
            -5.6298089027404785e-01 1.5667002648115158e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 927 -6.9865390658378601e-02</internalNodes>
          <leafValues>
            -5.2017855644226074e-01 1.8350442871451378e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 928 3.4397647250443697e-03</internalNodes>
          <leafValues>
            -6.7303709685802460e-02 1.8100439012050629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 929 -1.3501879759132862e-02</internalNodes>
          <leafValues>
            1.4523500204086304e-01 -7.0273645222187042e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 930 -2.0543186110444367e-05</internalNodes>
          <leafValues>
            9.3429774045944214e-02 -1.3709941506385803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 931 -3.6547579802572727e-03</internalNodes>
          <leafValues>
            1.6381110250949860e-01 -6.8011641502380371e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 932 -5.1471637561917305e-03</internalNodes>
          <leafValues>
            1.3526163995265961e-01 -7.7200859785079956e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 933 2.2331267246045172e-05</internalNodes>
          <leafValues>
            -1.0346408933401108e-01 1.0967670381069183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 934 -2.1520603448152542e-02</internalNodes>
          <leafValues>
            -7.5117015838623047e-01 1.4847834594547749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 935 -5.6760590523481369e-02</internalNodes>
          <leafValues>
            6.0370951890945435e-01 -1.9384751096367836e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 936 1.8031504005193710e-02</internalNodes>
          <leafValues>
            -1.1292780190706253e-01 1.0099480301141739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 937 2.3322547785937786e-03</internalNodes>
          <leafValues>
            -7.1860775351524353e-02 1.6246709227561951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 938 -3.5516086965799332e-02</internalNodes>
          <leafValues>
            -4.2942622303962708e-01 2.6029873639345169e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 939 4.1206297464668751e-03</internalNodes>
          <leafValues>
            6.9519385695457458e-02 -1.4353208243846893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 940 3.8709600630681962e-05</internalNodes>
          <leafValues>
            -1.3251514732837677e-01 8.4816552698612213e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 941 2.3945155553519726e-03</internalNodes>
          <leafValues>
            -5.4739046841859818e-02 2.0730817317962646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 942 3.0914563685655594e-03</internalNodes>
          <leafValues>
            -9.6174240112304688e-02 1.0789275914430618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 7.5040920637547970e-04</internalNodes>
          <leafValues>
            3.8526330143213272e-02 -2.7718219161033630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 943 -2.2307273466140032e-03</internalNodes>
          <leafValues>
            1.5962718427181244e-01 -6.4783670008182526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 -7.4579998850822449e-02</internalNodes>
          <leafValues>
            -5.7610535621643066e-01 1.9876452162861824e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 944 4.0162118966691196e-04</internalNodes>
          <leafValues>
            4.3670572340488434e-02 -2.2249455749988556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 945 -1.0392449796199799e-02</internalNodes>
          <leafValues>
            -4.1837659478187561e-01 2.2527165710926056e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 946 -7.1716934442520142e-02</internalNodes>
          <leafValues>
            -5.2222198247909546e-01 1.7386447638273239e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 2.8118165209889412e-04</internalNodes>
          <leafValues>
            -1.1163152009248734e-01 9.7226694226264954e-02</leafValues></_></weakClassifiers></_></stages>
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
          11 5 9 12 -1.</_>
        <_>
          14 5 3 12 3.</_></rects>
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
          8 0 10 4 -1.</_>
        <_>
          8 2 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 4 -1.</_>
        <_>
          5 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 6 7 -1.</_>
        <_>
          15 7 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 5 8 -1.</_>
        <_>
          8 14 5 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 6 6 8 -1.</_>
        <_>
          3 6 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 18 -1.</_>
        <_>
          3 0 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 6 10 -1.</_>
        <_>
          1 2 3 5 2.</_>
        <_>
          4 7 3 5 2.</_></rects>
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
          4 4 12 11 -1.</_>
        <_>
          7 4 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 20 3 -1.</_>
        <_>
          5 16 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 20 12 -1.</_>
        <_>
          5 6 10 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 6 12 -1.</_>
        <_>
          17 5 3 12 2.</_></rects>
      <tilted>0</tilted></_>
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
          13 6 6 9 -1.</_>
        <_>
          16 6 3 9 2.</_></rects>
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
          2 18 17 2 -1.</_>
        <_>
          2 19 17 1 2.</_></rects>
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
          8 6 5 6 -1.</_>
        <_>
          8 8 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 3 3 -1.</_>
        <_>
          0 12 3 1 3.</_></rects>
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
          8 12 12 6 -1.</_>
        <_>
          8 12 6 3 2.</_>
        <_>
          14 15 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 10 -1.</_>
        <_>
          3 0 2 5 2.</_>
        <_>
          5 5 2 5 2.</_></rects>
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
          0 7 6 10 -1.</_>
        <_>
          3 7 3 10 2.</_></rects>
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
          5 2 8 9 -1.</_>
        <_>
          5 5 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 7 4 -1.</_>
        <_>
          7 1 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 18 13 2 -1.</_>
        <_>
          2 19 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 4 5 -1.</_>
        <_>
          8 5 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 18 19 -1.</_>
        <_>
          8 1 6 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 11 -1.</_>
        <_>
          4 5 4 11 2.</_></rects>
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
          5 0 2 3 -1.</_>
        <_>
          4 1 2 1 3.</_></rects>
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
          12 4 6 16 -1.</_>
        <_>
          15 4 3 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 16 11 -1.</_>
        <_>
          5 9 8 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 18 2 -1.</_>
        <_>
          1 1 18 1 2.</_></rects>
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
          15 0 3 2 -1.</_>
        <_>
          16 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 16 4 2 -1.</_>
        <_>
          13 16 2 2 2.</_></rects>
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
          11 1 6 6 -1.</_>
        <_>
          11 1 3 3 2.</_>
        <_>
          14 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 10 4 -1.</_>
        <_>
          9 14 5 2 2.</_>
        <_>
          14 16 5 2 2.</_></rects>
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
          14 0 4 3 -1.</_>
        <_>
          13 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 16 14 4 -1.</_>
        <_>
          4 18 14 2 2.</_></rects>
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
          1 0 6 8 -1.</_>
        <_>
          1 0 3 4 2.</_>
        <_>
          4 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 10 -1.</_>
        <_>
          5 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 12 -1.</_>
        <_>
          17 1 3 12 2.</_></rects>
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
          12 10 1 6 -1.</_>
        <_>
          12 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 6 4 -1.</_>
        <_>
          4 9 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 20 1 -1.</_>
        <_>
          5 3 10 1 2.</_></rects>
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
          4 0 3 2 -1.</_>
        <_>
          4 0 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 3 4 12 -1.</_>
        <_>
          4 3 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 12 11 -1.</_>
        <_>
          3 9 6 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 10 4 -1.</_>
        <_>
          10 1 5 2 2.</_>
        <_>
          15 3 5 2 2.</_></rects>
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
          5 4 8 4 -1.</_>
        <_>
          5 6 8 2 2.</_></rects>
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
          16 12 3 5 -1.</_>
        <_>
          17 13 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 11 6 -1.</_>
        <_>
          4 7 11 2 3.</_></rects>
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
          0 12 12 6 -1.</_>
        <_>
          0 12 6 3 2.</_>
        <_>
          6 15 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 18 -1.</_>
        <_>
          15 2 2 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 6 6 -1.</_>
        <_>
          6 14 3 6 2.</_></rects>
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
          1 0 10 6 -1.</_>
        <_>
          1 0 5 3 2.</_>
        <_>
          6 3 5 3 2.</_></rects>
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
          17 0 3 2 -1.</_>
        <_>
          18 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 8 -1.</_>
        <_>
          5 2 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 7 8 -1.</_>
        <_>
          6 13 7 4 2.</_></rects>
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
          0 3 8 13 -1.</_>
        <_>
          4 3 4 13 2.</_></rects>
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
          5 14 2 4 -1.</_>
        <_>
          5 14 1 4 2.</_></rects>
      <tilted>1</tilted></_>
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
          16 12 3 3 -1.</_>
        <_>
          15 13 3 1 3.</_></rects>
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
          4 4 12 8 -1.</_>
        <_>
          4 6 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 6 6 -1.</_>
        <_>
          8 7 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 10 -1.</_>
        <_>
          0 7 10 5 2.</_>
        <_>
          10 12 10 5 2.</_></rects>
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
          4 11 4 4 -1.</_>
        <_>
          5 12 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 5 4 2 -1.</_>
        <_>
          5 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 2 2 -1.</_>
        <_>
          2 1 2 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          8 7 7 6 -1.</_>
        <_>
          8 9 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 8 19 -1.</_>
        <_>
          16 1 4 19 2.</_></rects>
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
          5 0 3 5 -1.</_>
        <_>
          6 1 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 5 3 -1.</_>
        <_>
          0 4 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 4 20 -1.</_>
        <_>
          14 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 10 4 -1.</_>
        <_>
          5 1 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 12 9 -1.</_>
        <_>
          11 10 6 9 2.</_></rects>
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
          4 1 16 2 -1.</_>
        <_>
          8 5 8 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 17 18 2 -1.</_>
        <_>
          7 17 6 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          8 0 2 6 -1.</_>
        <_>
          8 0 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 6 -1.</_>
        <_>
          3 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 4 16 -1.</_>
        <_>
          6 4 2 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 14 4 -1.</_>
        <_>
          2 18 14 2 2.</_></rects>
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
          17 0 2 1 -1.</_>
        <_>
          18 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 4 8 -1.</_>
        <_>
          13 0 2 4 2.</_>
        <_>
          15 4 2 4 2.</_></rects>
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
          6 5 8 4 -1.</_>
        <_>
          6 7 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 4 6 -1.</_>
        <_>
          9 8 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 3 1 -1.</_>
        <_>
          6 14 1 1 3.</_></rects>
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
          4 11 5 4 -1.</_>
        <_>
          3 12 5 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 1 1 2 -1.</_>
        <_>
          0 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          13 12 1 4 -1.</_>
        <_>
          13 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 4 -1.</_>
        <_>
          16 12 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 0 5 4 -1.</_>
        <_>
          15 0 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 12 4 3 -1.</_>
        <_>
          13 12 2 3 2.</_></rects>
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
          9 0 3 1 -1.</_>
        <_>
          10 0 1 1 3.</_></rects>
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
          0 0 20 18 -1.</_>
        <_>
          0 0 10 9 2.</_>
        <_>
          10 9 10 9 2.</_></rects>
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
          15 14 1 3 -1.</_>
        <_>
          14 15 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 3 1 16 -1.</_>
        <_>
          0 11 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 2 -1.</_>
        <_>
          6 12 2 2 2.</_></rects>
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
          6 13 3 1 -1.</_>
        <_>
          7 14 1 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          6 0 2 3 -1.</_>
        <_>
          5 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 10 8 10 -1.</_>
        <_>
          4 10 4 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 20 12 -1.</_>
        <_>
          5 8 10 12 2.</_></rects>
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
          14 0 6 3 -1.</_>
        <_>
          13 1 6 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          2 14 5 3 -1.</_>
        <_>
          2 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 2 6 -1.</_>
        <_>
          17 11 1 6 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 8 8 6 -1.</_>
        <_>
          6 10 8 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 14 16 -1.</_>
        <_>
          2 9 14 8 2.</_></rects>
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
          5 10 4 4 -1.</_>
        <_>
          4 11 4 2 2.</_></rects>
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
          17 0 3 6 -1.</_>
        <_>
          17 2 3 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          8 0 3 3 -1.</_>
        <_>
          9 0 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 20 6 -1.</_>
        <_>
          0 11 10 3 2.</_>
        <_>
          10 14 10 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          2 16 6 4 -1.</_>
        <_>
          2 16 3 2 2.</_>
        <_>
          5 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 12 6 -1.</_>
        <_>
          7 7 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 5 3 -1.</_>
        <_>
          12 15 5 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 0 3 4 -1.</_>
        <_>
          8 0 1 4 3.</_></rects>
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
          17 6 3 4 -1.</_>
        <_>
          17 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 15 6 -1.</_>
        <_>
          3 3 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 2 4 -1.</_>
        <_>
          9 0 1 4 2.</_></rects>
      <tilted>1</tilted></_>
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
          16 0 2 3 -1.</_>
        <_>
          16 0 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 2 10 2 -1.</_>
        <_>
          15 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 10 4 -1.</_>
        <_>
          9 15 5 2 2.</_>
        <_>
          14 17 5 2 2.</_></rects>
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
          16 12 4 4 -1.</_>
        <_>
          17 13 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 2 12 16 -1.</_>
        <_>
          8 2 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 20 3 -1.</_>
        <_>
          5 15 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 2 3 -1.</_>
        <_>
          16 14 2 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          17 12 3 4 -1.</_>
        <_>
          16 13 3 2 2.</_></rects>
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
          12 0 8 6 -1.</_>
        <_>
          12 0 4 3 2.</_>
        <_>
          16 3 4 3 2.</_></rects>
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
          8 0 4 7 -1.</_>
        <_>
          8 0 2 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 16 13 4 -1.</_>
        <_>
          1 18 13 2 2.</_></rects>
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
          7 5 6 8 -1.</_>
        <_>
          7 7 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 5 4 -1.</_>
        <_>
          6 8 5 2 2.</_></rects>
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
          2 2 2 2 -1.</_>
        <_>
          2 2 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 0 12 4 -1.</_>
        <_>
          7 2 12 2 2.</_></rects>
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
          5 0 10 6 -1.</_>
        <_>
          5 2 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 4 -1.</_>
        <_>
          3 1 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 16 10 4 -1.</_>
        <_>
          9 16 5 2 2.</_>
        <_>
          14 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 12 2 3 -1.</_>
        <_>
          17 13 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 16 4 2 -1.</_>
        <_>
          6 16 2 2 2.</_></rects>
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
          8 3 3 1 -1.</_>
        <_>
          9 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 3 -1.</_>
        <_>
          5 12 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 5 -1.</_>
        <_>
          3 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 6 11 -1.</_>
        <_>
          3 9 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 6 4 -1.</_>
        <_>
          6 12 2 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 2 -1.</_>
        <_>
          6 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 5 18 10 -1.</_>
        <_>
          0 5 9 5 2.</_>
        <_>
          9 10 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 5 4 -1.</_>
        <_>
          8 10 5 2 2.</_></rects>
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
          13 8 2 1 -1.</_>
        <_>
          13 8 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 13 1 4 -1.</_>
        <_>
          15 13 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 1 -1.</_>
        <_>
          14 11 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 2 8 18 -1.</_>
        <_>
          16 2 4 18 2.</_></rects>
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
          12 13 4 3 -1.</_>
        <_>
          14 13 2 3 2.</_></rects>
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
          19 7 1 10 -1.</_>
        <_>
          19 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 5 -1.</_>
        <_>
          7 0 1 5 2.</_></rects>
      <tilted>1</tilted></_>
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
          2 13 3 3 -1.</_>
        <_>
          2 14 3 1 3.</_></rects>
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
          16 0 4 3 -1.</_>
        <_>
          15 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          6 1 4 6 -1.</_>
        <_>
          7 2 2 6 2.</_></rects>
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
          17 11 3 4 -1.</_>
        <_>
          16 12 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 12 2 4 -1.</_>
        <_>
          17 12 1 4 2.</_></rects>
      <tilted>1</tilted></_>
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
          8 12 12 4 -1.</_>
        <_>
          8 12 6 2 2.</_>
        <_>
          14 14 6 2 2.</_></rects>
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
          9 5 3 4 -1.</_>
        <_>
          9 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 10 4 -1.</_>
        <_>
          5 6 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 4 13 -1.</_>
        <_>
          3 4 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 5 4 -1.</_>
        <_>
          7 9 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 1 3 -1.</_>
        <_>
          3 1 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 4 -1.</_>
        <_>
          0 7 6 2 2.</_></rects>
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
          12 14 6 6 -1.</_>
        <_>
          14 14 2 6 3.</_></rects>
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
          7 10 6 4 -1.</_>
        <_>
          7 11 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 3 3 -1.</_>
        <_>
          4 15 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 9 5 10 -1.</_>
        <_>
          6 14 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 3 4 -1.</_>
        <_>
          9 16 3 2 2.</_></rects>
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
          4 11 5 2 -1.</_>
        <_>
          4 11 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 6 6 4 -1.</_>
        <_>
          6 7 6 2 2.</_></rects>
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
          5 1 3 17 -1.</_>
        <_>
          6 1 1 17 3.</_></rects>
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
          3 11 4 2 -1.</_>
        <_>
          4 12 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          1 4 4 13 -1.</_>
        <_>
          3 4 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 13 -1.</_>
        <_>
          16 0 4 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 2 3 -1.</_>
        <_>
          16 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 2 -1.</_>
        <_>
          16 9 4 1 2.</_></rects>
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
          2 0 8 4 -1.</_>
        <_>
          2 0 4 2 2.</_>
        <_>
          6 2 4 2 2.</_></rects>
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
          6 2 1 3 -1.</_>
        <_>
          5 3 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 6 18 -1.</_>
        <_>
          3 1 3 18 2.</_></rects>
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
          2 0 4 2 -1.</_>
        <_>
          2 0 4 1 2.</_></rects>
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
          0 1 20 14 -1.</_>
        <_>
          0 1 10 7 2.</_>
        <_>
          10 8 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 7 -1.</_>
        <_>
          7 11 1 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 1 -1.</_>
        <_>
          17 1 1 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          7 12 1 4 -1.</_>
        <_>
          7 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 4 -1.</_>
        <_>
          4 2 14 2 2.</_></rects>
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
          7 16 1 2 -1.</_>
        <_>
          7 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 4 8 -1.</_>
        <_>
          4 12 2 4 2.</_>
        <_>
          6 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 10 2 -1.</_>
        <_>
          1 15 5 1 2.</_>
        <_>
          6 16 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 3 6 -1.</_>
        <_>
          14 13 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 5 2 -1.</_>
        <_>
          14 0 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 0 8 2 -1.</_>
        <_>
          11 1 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 8 4 -1.</_>
        <_>
          6 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 10 -1.</_>
        <_>
          3 0 1 5 2.</_>
        <_>
          4 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 6 11 -1.</_>
        <_>
          6 9 2 11 3.</_></rects>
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
          3 14 2 3 -1.</_>
        <_>
          3 14 1 3 2.</_></rects>
      <tilted>1</tilted></_>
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
          11 19 4 1 -1.</_>
        <_>
          13 19 2 1 2.</_></rects>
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
          6 12 4 2 -1.</_>
        <_>
          6 12 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          3 6 11 4 -1.</_>
        <_>
          3 8 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 10 8 -1.</_>
        <_>
          5 5 10 4 2.</_></rects>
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
          0 0 20 20 -1.</_>
        <_>
          5 0 10 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 2 3 -1.</_>
        <_>
          9 2 1 3 2.</_></rects>
      <tilted>1</tilted></_>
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
          14 8 2 1 -1.</_>
        <_>
          14 8 1 1 2.</_></rects>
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
          6 1 3 4 -1.</_>
        <_>
          7 2 1 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          11 8 2 1 -1.</_>
        <_>
          12 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 5 -1.</_>
        <_>
          10 8 2 5 2.</_></rects>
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
          6 8 6 5 -1.</_>
        <_>
          8 8 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 7 6 -1.</_>
        <_>
          10 8 7 2 3.</_></rects>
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
          16 8 4 12 -1.</_>
        <_>
          16 8 2 6 2.</_>
        <_>
          18 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 11 4 -1.</_>
        <_>
          6 10 11 2 2.</_></rects>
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
          12 0 2 18 -1.</_>
        <_>
          13 0 1 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 6 3 -1.</_>
        <_>
          9 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 1 2 -1.</_>
        <_>
          10 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 15 6 -1.</_>
        <_>
          0 17 15 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 2 4 -1.</_>
        <_>
          12 17 2 2 2.</_></rects>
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
          13 0 6 4 -1.</_>
        <_>
          13 0 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 0 15 4 -1.</_>
        <_>
          7 0 5 4 3.</_></rects>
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
          5 11 4 4 -1.</_>
        <_>
          4 12 4 2 2.</_></rects>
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
          5 12 3 3 -1.</_>
        <_>
          4 13 3 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          17 12 3 3 -1.</_>
        <_>
          16 13 3 1 3.</_></rects>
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
          0 0 20 2 -1.</_>
        <_>
          10 0 10 2 2.</_></rects>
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
          12 14 1 2 -1.</_>
        <_>
          12 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 2 -1.</_>
        <_>
          5 14 1 2 3.</_></rects>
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
          3 10 2 5 -1.</_>
        <_>
          4 10 1 5 2.</_></rects>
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
          0 8 4 4 -1.</_>
        <_>
          0 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 6 3 -1.</_>
        <_>
          6 12 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 7 6 4 -1.</_>
        <_>
          8 8 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 2 -1.</_>
        <_>
          7 8 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 1 3 -1.</_>
        <_>
          17 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          14 12 4 8 -1.</_>
        <_>
          14 12 2 4 2.</_>
        <_>
          16 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 1 6 -1.</_>
        <_>
          8 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          12 7 2 1 -1.</_>
        <_>
          13 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 2 3 -1.</_>
        <_>
          15 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 12 2 3 -1.</_>
        <_>
          16 13 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 7 2 -1.</_>
        <_>
          2 1 7 1 2.</_></rects>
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
          5 0 12 4 -1.</_>
        <_>
          5 1 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 3 8 -1.</_>
        <_>
          0 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 3 2 -1.</_>
        <_>
          6 15 1 2 3.</_></rects>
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
          14 8 6 12 -1.</_>
        <_>
          14 8 3 6 2.</_>
        <_>
          17 14 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 1 12 -1.</_>
        <_>
          19 9 1 6 2.</_></rects>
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
          5 0 4 3 -1.</_>
        <_>
          6 1 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 18 -1.</_>
        <_>
          4 9 14 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 3 11 -1.</_>
        <_>
          18 7 1 11 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 16 12 2 -1.</_>
        <_>
          1 16 6 1 2.</_>
        <_>
          7 17 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 16 -1.</_>
        <_>
          0 9 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 3 -1.</_>
        <_>
          5 13 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 12 4 -1.</_>
        <_>
          0 13 6 2 2.</_>
        <_>
          6 15 6 2 2.</_></rects>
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
          12 1 8 5 -1.</_>
        <_>
          16 1 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 10 -1.</_>
        <_>
          8 15 4 5 2.</_></rects>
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
          13 1 5 2 -1.</_>
        <_>
          13 2 5 1 2.</_></rects>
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
          8 12 5 3 -1.</_>
        <_>
          8 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 10 14 -1.</_>
        <_>
          6 5 5 7 2.</_>
        <_>
          11 12 5 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 3 3 -1.</_>
        <_>
          15 13 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 9 4 11 -1.</_>
        <_>
          12 9 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 13 2 4 -1.</_>
        <_>
          16 14 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          9 3 3 1 -1.</_>
        <_>
          10 3 1 1 3.</_></rects>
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
          5 5 2 2 -1.</_>
        <_>
          6 5 1 2 2.</_></rects>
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
          0 1 6 19 -1.</_>
        <_>
          3 1 3 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 2 1 16 -1.</_>
        <_>
          19 10 1 8 2.</_></rects>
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
          5 16 9 4 -1.</_>
        <_>
          5 17 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 4 4 -1.</_>
        <_>
          9 9 2 4 2.</_></rects>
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
          13 14 1 2 -1.</_>
        <_>
          13 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 5 4 -1.</_>
        <_>
          4 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 16 6 -1.</_>
        <_>
          6 14 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 9 -1.</_>
        <_>
          15 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 2 2 -1.</_>
        <_>
          6 0 2 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          15 12 5 2 -1.</_>
        <_>
          15 12 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 7 2 5 -1.</_>
        <_>
          9 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 3 3 -1.</_>
        <_>
          10 16 1 1 9.</_></rects>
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
          10 7 1 4 -1.</_>
        <_>
          10 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 20 -1.</_>
        <_>
          15 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 2 2 -1.</_>
        <_>
          15 11 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 12 3 2 -1.</_>
        <_>
          16 13 1 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          3 0 15 6 -1.</_>
        <_>
          8 0 5 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 6 1 -1.</_>
        <_>
          7 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 18 6 -1.</_>
        <_>
          2 11 9 3 2.</_>
        <_>
          11 14 9 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 4 2 -1.</_>
        <_>
          6 15 2 2 2.</_></rects>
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
          5 19 9 1 -1.</_>
        <_>
          8 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 2 1 -1.</_>
        <_>
          7 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 7 4 -1.</_>
        <_>
          8 3 7 2 2.</_></rects>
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
          3 0 4 3 -1.</_>
        <_>
          2 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          11 0 5 2 -1.</_>
        <_>
          11 0 5 1 2.</_></rects>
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
          4 11 1 2 -1.</_>
        <_>
          4 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 9 7 4 -1.</_>
        <_>
          7 10 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 6 6 -1.</_>
        <_>
          1 17 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 1 3 -1.</_>
        <_>
          13 15 1 1 3.</_></rects>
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
          3 16 2 1 -1.</_>
        <_>
          3 16 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 5 5 8 -1.</_>
        <_>
          7 7 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 7 4 -1.</_>
        <_>
          7 7 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 8 10 -1.</_>
        <_>
          5 5 4 5 2.</_>
        <_>
          9 10 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 2 -1.</_>
        <_>
          17 2 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          10 11 1 8 -1.</_>
        <_>
          10 15 1 4 2.</_></rects>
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
          6 9 6 4 -1.</_>
        <_>
          8 11 2 4 3.</_></rects>
      <tilted>1</tilted></_>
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
          12 6 2 1 -1.</_>
        <_>
          13 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 6 14 -1.</_>
        <_>
          7 4 3 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 13 -1.</_>
        <_>
          9 0 1 13 3.</_></rects>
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
          7 0 4 5 -1.</_>
        <_>
          8 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 2 -1.</_>
        <_>
          15 1 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 8 7 3 -1.</_>
        <_>
          6 9 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 5 4 -1.</_>
        <_>
          13 2 5 2 2.</_></rects>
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
          0 5 6 12 -1.</_>
        <_>
          2 5 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 6 6 -1.</_>
        <_>
          13 14 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 8 6 -1.</_>
        <_>
          12 14 4 6 2.</_></rects>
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
          12 0 6 2 -1.</_>
        <_>
          12 0 3 1 2.</_>
        <_>
          15 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 6 3 -1.</_>
        <_>
          13 13 3 3 2.</_></rects>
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
          8 5 6 4 -1.</_>
        <_>
          8 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 5 6 -1.</_>
        <_>
          8 6 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 10 6 -1.</_>
        <_>
          8 4 10 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 1 -1.</_>
        <_>
          17 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 17 2 1 -1.</_>
        <_>
          19 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 16 2 -1.</_>
        <_>
          3 19 16 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 1 4 -1.</_>
        <_>
          1 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 6 -1.</_>
        <_>
          4 0 2 3 2.</_>
        <_>
          6 3 2 3 2.</_></rects>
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
          7 11 6 3 -1.</_>
        <_>
          7 12 6 1 3.</_></rects>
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
          0 0 1 18 -1.</_>
        <_>
          0 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 3 1 -1.</_>
        <_>
          9 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 2 2 -1.</_>
        <_>
          6 15 2 1 2.</_></rects>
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
          3 13 3 3 -1.</_>
        <_>
          4 14 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 1 6 8 -1.</_>
        <_>
          6 1 2 8 3.</_></rects>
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
          7 8 1 6 -1.</_>
        <_>
          7 11 1 3 2.</_></rects>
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
          17 9 1 3 -1.</_>
        <_>
          17 10 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 8 8 -1.</_>
        <_>
          4 7 8 4 2.</_></rects>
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
          7 2 7 4 -1.</_>
        <_>
          7 4 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 9 3 3 -1.</_>
        <_>
          15 10 3 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          4 13 3 2 -1.</_>
        <_>
          4 14 3 1 2.</_></rects>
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
          8 19 9 1 -1.</_>
        <_>
          11 19 3 1 3.</_></rects>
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
          11 19 9 1 -1.</_>
        <_>
          14 19 3 1 3.</_></rects>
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
          15 0 2 10 -1.</_>
        <_>
          16 0 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 2 3 -1.</_>
        <_>
          6 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 8 -1.</_>
        <_>
          5 11 2 8 2.</_></rects>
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
          5 0 5 4 -1.</_>
        <_>
          5 2 5 2 2.</_></rects>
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
          4 4 12 4 -1.</_>
        <_>
          4 4 12 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 11 2 3 -1.</_>
        <_>
          15 12 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 1 4 13 -1.</_>
        <_>
          10 1 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 4 8 -1.</_>
        <_>
          8 5 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 10 20 -1.</_>
        <_>
          7 10 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 2 -1.</_>
        <_>
          4 0 4 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          13 17 6 3 -1.</_>
        <_>
          15 17 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 8 -1.</_>
        <_>
          2 10 2 4 2.</_>
        <_>
          4 14 2 4 2.</_></rects>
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
          5 8 2 12 -1.</_>
        <_>
          5 8 1 6 2.</_>
        <_>
          6 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 6 17 -1.</_>
        <_>
          15 1 3 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 6 12 -1.</_>
        <_>
          13 8 2 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 6 6 -1.</_>
        <_>
          6 9 6 2 3.</_></rects>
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
          5 0 6 11 -1.</_>
        <_>
          7 0 2 11 3.</_></rects>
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
          8 10 5 3 -1.</_>
        <_>
          8 11 5 1 3.</_></rects>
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
          6 11 7 4 -1.</_>
        <_>
          6 12 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 3 3 -1.</_>
        <_>
          11 14 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 3 3 -1.</_>
        <_>
          2 2 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 20 -1.</_>
        <_>
          4 0 1 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 6 9 -1.</_>
        <_>
          6 8 3 9 2.</_></rects>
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
          3 14 16 6 -1.</_>
        <_>
          3 14 8 3 2.</_>
        <_>
          11 17 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 6 7 -1.</_>
        <_>
          9 6 2 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 12 8 8 -1.</_>
        <_>
          9 16 8 4 2.</_></rects>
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
          14 8 4 8 -1.</_>
        <_>
          15 8 2 8 2.</_></rects>
      <tilted>0</tilted></_>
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
          16 9 3 6 -1.</_>
        <_>
          14 11 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 7 2 8 -1.</_>
        <_>
          10 7 1 4 2.</_>
        <_>
          11 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 3 5 -1.</_>
        <_>
          9 14 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 3 5 -1.</_>
        <_>
          12 6 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 7 16 -1.</_>
        <_>
          0 5 7 8 2.</_></rects>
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
          0 15 12 4 -1.</_>
        <_>
          0 15 6 2 2.</_>
        <_>
          6 17 6 2 2.</_></rects>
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
          0 18 12 2 -1.</_>
        <_>
          6 18 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 4 6 -1.</_>
        <_>
          17 10 2 6 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 10 4 -1.</_>
        <_>
          5 0 5 4 2.</_></rects>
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
          19 0 1 6 -1.</_>
        <_>
          19 3 1 3 2.</_></rects>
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
          4 12 8 8 -1.</_>
        <_>
          4 16 8 4 2.</_></rects>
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
          18 1 2 2 -1.</_>
        <_>
          18 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 12 2 6 -1.</_>
        <_>
          7 12 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 12 2 -1.</_>
        <_>
          3 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 1 6 -1.</_>
        <_>
          5 15 1 3 2.</_></rects>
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
          8 9 5 3 -1.</_>
        <_>
          8 10 5 1 3.</_></rects>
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
          18 0 2 2 -1.</_>
        <_>
          18 0 1 1 2.</_>
        <_>
          19 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 8 4 -1.</_>
        <_>
          7 8 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 8 8 -1.</_>
        <_>
          8 8 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 2 6 -1.</_>
        <_>
          11 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 10 1 -1.</_>
        <_>
          15 3 5 1 2.</_></rects>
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
          4 19 6 1 -1.</_>
        <_>
          6 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 9 -1.</_>
        <_>
          14 0 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 4 5 -1.</_>
        <_>
          15 8 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 2 2 -1.</_>
        <_>
          15 10 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 2 -1.</_>
        <_>
          18 1 1 1 2.</_>
        <_>
          19 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 10 -1.</_>
        <_>
          16 8 4 5 2.</_></rects>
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
          3 4 11 4 -1.</_>
        <_>
          3 6 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 12 6 -1.</_>
        <_>
          1 7 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 1 3 -1.</_>
        <_>
          4 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 6 11 -1.</_>
        <_>
          13 4 2 11 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 0 7 8 -1.</_>
        <_>
          1 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 4 -1.</_>
        <_>
          8 0 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 4 7 -1.</_>
        <_>
          6 11 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 6 3 -1.</_>
        <_>
          6 11 6 1 3.</_></rects>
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
          8 8 5 12 -1.</_>
        <_>
          8 14 5 6 2.</_></rects>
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
          12 16 1 2 -1.</_>
        <_>
          12 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 2 2 -1.</_>
        <_>
          0 10 1 1 2.</_>
        <_>
          1 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 3 1 -1.</_>
        <_>
          6 12 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 10 3 -1.</_>
        <_>
          5 12 10 1 3.</_></rects>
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
          3 10 1 3 -1.</_>
        <_>
          3 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 5 4 -1.</_>
        <_>
          3 2 5 2 2.</_></rects>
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
          9 12 10 4 -1.</_>
        <_>
          9 12 5 2 2.</_>
        <_>
          14 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 6 3 -1.</_>
        <_>
          11 17 2 3 3.</_></rects>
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
          15 14 3 2 -1.</_>
        <_>
          15 14 3 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          12 15 1 2 -1.</_>
        <_>
          12 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 3 19 -1.</_>
        <_>
          10 0 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 7 -1.</_>
        <_>
          9 6 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 10 8 -1.</_>
        <_>
          8 7 5 4 2.</_>
        <_>
          13 11 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 4 6 -1.</_>
        <_>
          7 7 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 8 11 -1.</_>
        <_>
          9 5 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 6 3 -1.</_>
        <_>
          9 4 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 20 8 -1.</_>
        <_>
          0 10 10 4 2.</_>
        <_>
          10 14 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 12 11 -1.</_>
        <_>
          5 7 6 11 2.</_></rects>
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
          6 7 2 1 -1.</_>
        <_>
          7 7 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 2 2 -1.</_>
        <_>
          7 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 10 6 -1.</_>
        <_>
          4 4 10 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 4 3 9 -1.</_>
        <_>
          15 5 1 9 3.</_></rects>
      <tilted>1</tilted></_>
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
          16 0 3 3 -1.</_>
        <_>
          17 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 4 3 3 -1.</_>
        <_>
          12 5 1 3 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 0 20 3 -1.</_>
        <_>
          10 0 10 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 16 1 -1.</_>
        <_>
          6 4 8 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          15 1 4 3 -1.</_>
        <_>
          14 2 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          15 1 5 4 -1.</_>
        <_>
          14 2 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 12 8 4 -1.</_>
        <_>
          7 13 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 1 4 -1.</_>
        <_>
          14 14 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 16 6 4 -1.</_>
        <_>
          12 16 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 10 3 4 -1.</_>
        <_>
          15 10 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 15 7 4 -1.</_>
        <_>
          11 17 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 2 1 -1.</_>
        <_>
          6 0 1 1 2.</_></rects>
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
          0 19 20 1 -1.</_>
        <_>
          5 19 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 15 11 -1.</_>
        <_>
          10 9 5 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 2 2 -1.</_>
        <_>
          9 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 18 14 -1.</_>
        <_>
          0 6 9 7 2.</_>
        <_>
          9 13 9 7 2.</_></rects>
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
          6 0 3 5 -1.</_>
        <_>
          7 0 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 3 3 -1.</_>
        <_>
          8 5 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 13 3 3 -1.</_>
        <_>
          3 14 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 3 3 -1.</_>
        <_>
          4 12 3 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          6 11 3 3 -1.</_>
        <_>
          5 12 3 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 13 6 1 -1.</_>
        <_>
          7 13 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 16 3 4 -1.</_>
        <_>
          4 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 7 3 -1.</_>
        <_>
          7 5 7 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 2 10 6 -1.</_>
        <_>
          7 4 10 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          8 4 3 8 -1.</_>
        <_>
          9 4 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 2 10 -1.</_>
        <_>
          8 6 1 5 2.</_>
        <_>
          9 11 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 12 -1.</_>
        <_>
          0 0 10 6 2.</_>
        <_>
          10 6 10 6 2.</_></rects>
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
          5 10 3 9 -1.</_>
        <_>
          6 10 1 9 3.</_></rects>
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
          1 9 2 2 -1.</_>
        <_>
          1 9 1 1 2.</_>
        <_>
          2 10 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 2 1 -1.</_>
        <_>
          12 12 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 17 12 2 -1.</_>
        <_>
          7 17 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 13 4 -1.</_>
        <_>
          4 7 13 2 2.</_></rects>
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
          7 15 1 3 -1.</_>
        <_>
          7 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 4 4 -1.</_>
        <_>
          6 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 19 -1.</_>
        <_>
          5 0 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 4 1 -1.</_>
        <_>
          8 10 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 3 3 -1.</_>
        <_>
          13 14 3 1 3.</_></rects>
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
          12 10 1 10 -1.</_>
        <_>
          12 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 7 4 -1.</_>
        <_>
          6 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 12 3 -1.</_>
        <_>
          8 7 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 1 4 -1.</_>
        <_>
          4 1 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 5 15 12 -1.</_>
        <_>
          8 9 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 2 6 -1.</_>
        <_>
          13 15 2 2 3.</_></rects>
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
          13 7 4 12 -1.</_>
        <_>
          13 10 4 6 2.</_></rects>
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
          9 1 6 6 -1.</_>
        <_>
          11 1 2 6 3.</_></rects>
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
          5 7 9 6 -1.</_>
        <_>
          5 9 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 3 3 -1.</_>
        <_>
          16 12 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 6 3 -1.</_>
        <_>
          6 10 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 5 -1.</_>
        <_>
          14 1 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 12 7 -1.</_>
        <_>
          8 1 4 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 8 3 -1.</_>
        <_>
          7 14 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 3 7 -1.</_>
        <_>
          16 12 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 1 3 -1.</_>
        <_>
          15 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 6 4 -1.</_>
        <_>
          8 12 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 7 8 -1.</_>
        <_>
          12 0 7 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 18 6 2 -1.</_>
        <_>
          7 18 2 2 3.</_></rects>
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
          4 10 1 3 -1.</_>
        <_>
          4 11 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 3 17 -1.</_>
        <_>
          11 1 1 17 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 6 -1.</_>
        <_>
          0 8 4 3 2.</_></rects>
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
          11 16 4 1 -1.</_>
        <_>
          13 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 15 1 -1.</_>
        <_>
          7 9 5 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          9 7 4 7 -1.</_>
        <_>
          10 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 2 -1.</_>
        <_>
          10 9 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 6 -1.</_>
        <_>
          13 11 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 9 4 6 -1.</_>
        <_>
          12 11 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 10 17 4 -1.</_>
        <_>
          3 11 17 2 2.</_></rects>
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
          11 5 3 3 -1.</_>
        <_>
          12 6 1 3 3.</_></rects>
      <tilted>1</tilted></_>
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
          11 1 9 6 -1.</_>
        <_>
          14 1 3 6 3.</_></rects>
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
          4 6 15 13 -1.</_>
        <_>
          9 6 5 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 7 6 -1.</_>
        <_>
          11 6 7 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 0 3 7 -1.</_>
        <_>
          9 1 1 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 7 2 6 -1.</_>
        <_>
          8 7 1 3 2.</_>
        <_>
          9 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 10 -1.</_>
        <_>
          15 4 2 10 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 5 3 15 -1.</_>
        <_>
          9 5 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 4 6 -1.</_>
        <_>
          10 10 2 6 2.</_></rects>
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
          6 15 1 4 -1.</_>
        <_>
          6 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 4 11 -1.</_>
        <_>
          3 9 2 11 2.</_></rects>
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
          14 8 2 12 -1.</_>
        <_>
          14 8 1 6 2.</_>
        <_>
          15 14 1 6 2.</_></rects>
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
          4 13 2 2 -1.</_>
        <_>
          5 13 1 2 2.</_></rects>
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
          5 8 1 6 -1.</_>
        <_>
          5 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 14 6 -1.</_>
        <_>
          1 8 14 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 3 3 -1.</_>
        <_>
          14 15 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 12 3 3 -1.</_>
        <_>
          18 13 1 3 3.</_></rects>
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
          1 2 9 18 -1.</_>
        <_>
          4 2 3 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 6 4 -1.</_>
        <_>
          5 5 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 4 6 -1.</_>
        <_>
          14 11 2 3 2.</_>
        <_>
          16 14 2 3 2.</_></rects>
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
          19 0 1 16 -1.</_>
        <_>
          19 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 4 10 -1.</_>
        <_>
          12 10 2 10 2.</_></rects>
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
          14 9 3 10 -1.</_>
        <_>
          15 9 1 10 3.</_></rects>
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
          6 15 8 2 -1.</_>
        <_>
          8 15 4 2 2.</_></rects>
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
          1 7 15 4 -1.</_>
        <_>
          1 8 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 15 4 -1.</_>
        <_>
          4 5 15 2 2.</_></rects>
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
          8 0 11 8 -1.</_>
        <_>
          6 2 11 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 2 12 6 -1.</_>
        <_>
          5 4 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 6 8 -1.</_>
        <_>
          6 6 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 6 11 -1.</_>
        <_>
          13 3 2 11 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 7 1 3 -1.</_>
        <_>
          3 8 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 20 10 -1.</_>
        <_>
          0 3 10 5 2.</_>
        <_>
          10 8 10 5 2.</_></rects>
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
          4 12 13 8 -1.</_>
        <_>
          4 16 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 7 3 -1.</_>
        <_>
          6 13 7 1 3.</_></rects>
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
          6 11 5 6 -1.</_>
        <_>
          6 14 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 9 2 4 -1.</_>
        <_>
          4 9 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 0 4 2 -1.</_>
        <_>
          6 0 2 1 2.</_>
        <_>
          8 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 1 3 -1.</_>
        <_>
          5 6 1 1 3.</_></rects>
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
          12 11 3 3 -1.</_>
        <_>
          13 12 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 10 -1.</_>
        <_>
          6 10 1 5 2.</_>
        <_>
          7 15 1 5 2.</_></rects>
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
          15 2 5 2 -1.</_>
        <_>
          15 3 5 1 2.</_></rects>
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
          17 13 3 3 -1.</_>
        <_>
          18 14 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 5 4 6 -1.</_>
        <_>
          10 5 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 2 1 -1.</_>
        <_>
          12 9 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 8 4 -1.</_>
        <_>
          7 2 8 2 2.</_></rects>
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
          5 0 1 2 -1.</_>
        <_>
          5 0 1 1 2.</_></rects>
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
          13 15 7 4 -1.</_>
        <_>
          13 17 7 2 2.</_></rects>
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
          8 6 6 14 -1.</_>
        <_>
          8 13 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 2 2 -1.</_>
        <_>
          13 7 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 0 2 1 -1.</_>
        <_>
          16 0 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 3 10 -1.</_>
        <_>
          10 10 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 18 6 1 -1.</_>
        <_>
          6 18 2 1 3.</_></rects>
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
          5 11 1 4 -1.</_>
        <_>
          5 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 3 3 -1.</_>
        <_>
          5 11 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 3 3 12 -1.</_>
        <_>
          18 3 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 2 2 -1.</_>
        <_>
          18 10 1 1 2.</_>
        <_>
          19 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 3 12 -1.</_>
        <_>
          10 7 1 12 3.</_></rects>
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
          4 2 6 9 -1.</_>
        <_>
          6 2 2 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 5 -1.</_>
        <_>
          9 7 2 5 2.</_></rects>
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
          10 4 4 12 -1.</_>
        <_>
          11 4 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 3 9 -1.</_>
        <_>
          6 9 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 19 16 -1.</_>
        <_>
          0 8 19 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 3 1 -1.</_>
        <_>
          15 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 4 -1.</_>
        <_>
          8 7 4 2 2.</_></rects>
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
          2 8 3 6 -1.</_>
        <_>
          2 11 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 3 3 -1.</_>
        <_>
          9 16 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 3 2 -1.</_>
        <_>
          17 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 10 8 -1.</_>
        <_>
          7 4 5 4 2.</_>
        <_>
          12 8 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 10 11 3 -1.</_>
        <_>
          3 11 11 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          13 0 3 19 -1.</_>
        <_>
          14 0 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 1 6 -1.</_>
        <_>
          15 9 1 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 8 19 4 -1.</_>
        <_>
          0 9 19 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 2 2 -1.</_>
        <_>
          14 0 1 1 2.</_>
        <_>
          15 1 1 1 2.</_></rects>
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
          6 10 4 10 -1.</_>
        <_>
          6 15 4 5 2.</_></rects>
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
          16 3 3 8 -1.</_>
        <_>
          16 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 3 6 -1.</_>
        <_>
          14 5 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 5 3 5 -1.</_>
        <_>
          13 6 1 5 3.</_></rects>
      <tilted>1</tilted></_>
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
          11 4 3 2 -1.</_>
        <_>
          12 5 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 0 5 18 -1.</_>
        <_>
          8 9 5 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 3 3 -1.</_>
        <_>
          13 1 3 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 0 1 4 -1.</_>
        <_>
          0 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 7 4 -1.</_>
        <_>
          8 4 7 2 2.</_></rects>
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
          11 16 1 2 -1.</_>
        <_>
          11 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 16 6 4 -1.</_>
        <_>
          10 18 6 2 2.</_></rects>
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
          11 18 4 2 -1.</_>
        <_>
          12 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 9 7 -1.</_>
        <_>
          12 0 3 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 7 1 6 -1.</_>
        <_>
          15 10 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 3 4 -1.</_>
        <_>
          13 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 16 -1.</_>
        <_>
          7 3 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 4 -1.</_>
        <_>
          3 0 3 2 2.</_>
        <_>
          6 2 3 2 2.</_></rects>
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
          0 6 16 12 -1.</_>
        <_>
          4 6 8 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 6 5 -1.</_>
        <_>
          9 15 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 2 1 -1.</_>
        <_>
          14 5 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 3 -1.</_>
        <_>
          5 13 1 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 2 10 4 -1.</_>
        <_>
          5 2 5 2 2.</_>
        <_>
          10 4 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 15 4 -1.</_>
        <_>
          5 10 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 12 17 -1.</_>
        <_>
          5 3 6 17 2.</_></rects>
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
          17 11 2 2 -1.</_>
        <_>
          17 12 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 9 4 6 -1.</_>
        <_>
          14 11 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 9 -1.</_>
        <_>
          14 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 11 1 4 -1.</_>
        <_>
          16 11 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          7 0 6 2 -1.</_>
        <_>
          7 1 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 19 -1.</_>
        <_>
          13 0 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 2 -1.</_>
        <_>
          0 5 4 1 2.</_></rects>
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
          13 11 4 3 -1.</_>
        <_>
          14 11 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          9 5 4 3 -1.</_>
        <_>
          8 6 4 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 3 1 3 -1.</_>
        <_>
          6 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 2 5 2 -1.</_>
        <_>
          2 2 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 13 8 7 -1.</_>
        <_>
          3 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 12 1 -1.</_>
        <_>
          4 18 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 9 4 -1.</_>
        <_>
          9 10 3 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 17 8 3 -1.</_>
        <_>
          13 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 18 3 1 -1.</_>
        <_>
          18 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 3 6 -1.</_>
        <_>
          14 4 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 6 3 4 -1.</_>
        <_>
          9 7 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 8 2 1 -1.</_>
        <_>
          15 8 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 4 8 -1.</_>
        <_>
          3 11 2 4 2.</_>
        <_>
          5 15 2 4 2.</_></rects>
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
          10 15 2 4 -1.</_>
        <_>
          11 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 6 16 -1.</_>
        <_>
          1 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 14 1 4 -1.</_>
        <_>
          11 14 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          14 2 2 2 -1.</_>
        <_>
          14 2 1 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          1 4 18 16 -1.</_>
        <_>
          1 4 9 8 2.</_>
        <_>
          10 12 9 8 2.</_></rects>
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
          0 0 20 20 -1.</_>
        <_>
          0 10 20 10 2.</_></rects>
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
          9 0 1 16 -1.</_>
        <_>
          9 8 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 2 -1.</_>
        <_>
          8 0 8 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          11 11 3 3 -1.</_>
        <_>
          12 12 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 8 3 3 -1.</_>
        <_>
          6 9 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 9 3 -1.</_>
        <_>
          4 1 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 11 3 -1.</_>
        <_>
          3 1 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 3 -1.</_>
        <_>
          16 1 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 14 3 -1.</_>
        <_>
          1 12 14 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          10 10 1 10 -1.</_>
        <_>
          10 15 1 5 2.</_></rects>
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
          6 1 11 6 -1.</_>
        <_>
          4 3 11 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 6 4 2 -1.</_>
        <_>
          16 7 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 11 2 6 -1.</_>
        <_>
          14 11 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 2 3 -1.</_>
        <_>
          5 12 2 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          7 10 8 2 -1.</_>
        <_>
          7 10 4 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          9 15 2 2 -1.</_>
        <_>
          9 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 9 2 4 -1.</_>
        <_>
          4 9 1 4 2.</_></rects>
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
          11 2 8 1 -1.</_>
        <_>
          13 2 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 1 18 -1.</_>
        <_>
          18 0 1 9 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 2 6 4 -1.</_>
        <_>
          8 4 6 2 2.</_></rects>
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
          0 15 8 4 -1.</_>
        <_>
          0 17 8 2 2.</_></rects>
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
          4 10 2 10 -1.</_>
        <_>
          4 10 1 5 2.</_>
        <_>
          5 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 3 5 -1.</_>
        <_>
          18 12 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 16 -1.</_>
        <_>
          0 7 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 10 2 6 -1.</_>
        <_>
          18 13 2 3 2.</_></rects>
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
          1 0 18 9 -1.</_>
        <_>
          7 3 6 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 12 4 -1.</_>
        <_>
          1 13 6 2 2.</_>
        <_>
          7 15 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 3 3 -1.</_>
        <_>
          4 14 3 1 3.</_></rects>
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
          17 13 3 4 -1.</_>
        <_>
          16 14 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 9 2 3 -1.</_>
        <_>
          5 9 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 3 7 -1.</_>
        <_>
          13 5 1 7 3.</_></rects>
      <tilted>1</tilted></_>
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
          11 0 6 10 -1.</_>
        <_>
          13 0 2 10 3.</_></rects>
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
          13 9 1 8 -1.</_>
        <_>
          13 13 1 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 1 7 2 -1.</_>
        <_>
          1 2 7 1 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 3 14 4 -1.</_>
        <_>
          3 5 14 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          6 0 13 6 -1.</_>
        <_>
          4 2 13 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          3 8 2 12 -1.</_>
        <_>
          3 8 1 6 2.</_>
        <_>
          4 14 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 4 3 -1.</_>
        <_>
          3 15 4 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          8 10 2 10 -1.</_>
        <_>
          8 15 2 5 2.</_></rects>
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
          6 1 12 17 -1.</_>
        <_>
          9 1 6 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 1 4 -1.</_>
        <_>
          15 14 1 2 2.</_></rects>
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
          6 13 1 4 -1.</_>
        <_>
          6 15 1 2 2.</_></rects>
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
          11 3 9 3 -1.</_>
        <_>
          14 3 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 3 3 -1.</_>
        <_>
          16 5 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 2 -1.</_>
        <_>
          8 10 2 2 2.</_></rects>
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
          6 7 8 3 -1.</_>
        <_>
          6 8 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 6 1 3 -1.</_>
        <_>
          16 7 1 1 3.</_></rects>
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
          1 19 12 1 -1.</_>
        <_>
          5 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 3 8 -1.</_>
        <_>
          3 5 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 10 -1.</_>
        <_>
          3 0 2 10 2.</_></rects>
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
          0 11 14 4 -1.</_>
        <_>
          0 12 14 2 2.</_></rects>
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
          7 17 12 3 -1.</_>
        <_>
          11 18 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 1 -1.</_>
        <_>
          7 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 3 2 -1.</_>
        <_>
          13 19 3 1 2.</_></rects>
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
          7 5 12 3 -1.</_>
        <_>
          11 6 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 3 6 8 -1.</_>
        <_>
          10 5 2 8 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          17 1 3 4 -1.</_>
        <_>
          17 2 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 8 2 -1.</_>
        <_>
          1 18 4 1 2.</_>
        <_>
          5 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 2 2 -1.</_>
        <_>
          4 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 5 -1.</_>
        <_>
          7 12 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 3 1 -1.</_>
        <_>
          10 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 4 8 -1.</_>
        <_>
          9 2 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 15 -1.</_>
        <_>
          8 4 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 10 -1.</_>
        <_>
          8 1 2 10 2.</_></rects>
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
          7 3 3 1 -1.</_>
        <_>
          8 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 16 -1.</_>
        <_>
          7 2 1 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 5 -1.</_>
        <_>
          8 7 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 16 4 -1.</_>
        <_>
          8 16 8 4 2.</_></rects>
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
          11 2 6 2 -1.</_>
        <_>
          11 2 3 1 2.</_>
        <_>
          14 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 3 18 -1.</_>
        <_>
          16 2 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 3 1 15 -1.</_>
        <_>
          14 8 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 2 3 -1.</_>
        <_>
          13 1 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          16 8 4 6 -1.</_>
        <_>
          17 9 2 6 2.</_></rects>
      <tilted>1</tilted></_>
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
          13 9 4 10 -1.</_>
        <_>
          13 9 2 5 2.</_>
        <_>
          15 14 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 6 8 -1.</_>
        <_>
          7 2 2 8 3.</_></rects>
      <tilted>0</tilted></_>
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
          10 4 3 12 -1.</_>
        <_>
          11 4 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 12 -1.</_>
        <_>
          8 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 3 -1.</_>
        <_>
          15 0 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 6 3 -1.</_>
        <_>
          7 14 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 6 -1.</_>
        <_>
          16 7 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 13 2 4 -1.</_>
        <_>
          13 13 2 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          9 14 4 2 -1.</_>
        <_>
          11 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 6 4 -1.</_>
        <_>
          12 12 3 2 2.</_>
        <_>
          15 14 3 2 2.</_></rects>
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
          0 17 2 1 -1.</_>
        <_>
          1 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 3 2 -1.</_>
        <_>
          14 1 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 8 8 8 -1.</_>
        <_>
          2 8 4 4 2.</_>
        <_>
          6 12 4 4 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
