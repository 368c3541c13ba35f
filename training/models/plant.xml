<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>15</width>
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
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.2834564112126827e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 5.6800276041030884e-02</internalNodes>
          <leafValues>
            -4.5573770999908447e-01 7.1282052993774414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 5.5118981748819351e-02</internalNodes>
          <leafValues>
            -4.4534349441528320e-01 6.1471760272979736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -4.1279807686805725e-02</internalNodes>
          <leafValues>
            5.8866411447525024e-01 -1.9660934805870056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -7.0376880466938019e-02</internalNodes>
          <leafValues>
            4.5850697159767151e-01 -2.7642723917961121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -7.1241991827264428e-04</internalNodes>
          <leafValues>
            -5.9247326850891113e-01 1.8335038423538208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 6.4731552265584469e-04</internalNodes>
          <leafValues>
            2.4538464844226837e-01 -6.4073520898818970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 5.2799275144934654e-03</internalNodes>
          <leafValues>
            5.4940838366746902e-02 -7.2306805849075317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 2.3527652025222778e-02</internalNodes>
          <leafValues>
            -2.9366022348403931e-01 2.9216673970222473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -1.7895575612783432e-02</internalNodes>
          <leafValues>
            5.5441075563430786e-01 -1.6987156867980957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -8.5918419063091278e-04</internalNodes>
          <leafValues>
            -6.5376502275466919e-01 1.3543799519538879e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.3839522898197174e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 9 4.1115343570709229e-02</internalNodes>
          <leafValues>
            -4.6736904978752136e-01 6.1827331781387329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 1.6694892197847366e-02</internalNodes>
          <leafValues>
            -4.6326044201850891e-01 4.0045157074928284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -1.3304335065186024e-02</internalNodes>
          <leafValues>
            3.8285136222839355e-01 -3.3467325568199158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 2.9361653327941895e-01</internalNodes>
          <leafValues>
            -1.3342073559761047e-01 6.9678264856338501e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 -3.1849779188632965e-02</internalNodes>
          <leafValues>
            3.6033272743225098e-01 -2.8925821185112000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 7.0396496448665857e-04</internalNodes>
          <leafValues>
            1.5314032137393951e-01 -5.6092947721481323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 -7.6030287891626358e-04</internalNodes>
          <leafValues>
            -5.3155869245529175e-01 1.2687894701957703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -1.5482529066503048e-02</internalNodes>
          <leafValues>
            4.5131394267082214e-01 -2.0423623919487000e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -1.5079639852046967e-02</internalNodes>
          <leafValues>
            4.9636077880859375e-01 -1.9386374950408936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1.0602621361613274e-02</internalNodes>
          <leafValues>
            -1.1491422355175018e-01 5.2344959974288940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -7.2384148370474577e-04</internalNodes>
          <leafValues>
            -5.9115558862686157e-01 1.3374792039394379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 5.1396414637565613e-03</internalNodes>
          <leafValues>
            1.0876015573740005e-01 -5.8365440368652344e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 -1.3471959158778191e-02</internalNodes>
          <leafValues>
            3.7939062714576721e-01 -1.7656621336936951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 9.5061678439378738e-04</internalNodes>
          <leafValues>
            1.2781088054180145e-01 -5.5685484409332275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 2.0858744159340858e-02</internalNodes>
          <leafValues>
            -1.8837158381938934e-01 3.7458497285842896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -1.8488287925720215e-01</internalNodes>
          <leafValues>
            4.7409904003143311e-01 -1.5266005694866180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -4.7840899787843227e-03</internalNodes>
          <leafValues>
            -5.4493254423141479e-01 1.2423414736986160e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.4164503291249275e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 -3.6423765122890472e-02</internalNodes>
          <leafValues>
            4.3119868636131287e-01 -4.4433164596557617e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -3.0872341245412827e-02</internalNodes>
          <leafValues>
            4.0895259380340576e-01 -4.5488229393959045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 2.4834018200635910e-02</internalNodes>
          <leafValues>
            -2.2315049171447754e-01 5.1309919357299805e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 -1.5141239389777184e-02</internalNodes>
          <leafValues>
            5.0846290588378906e-01 -2.3116478323936462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 -1.1937157250940800e-02</internalNodes>
          <leafValues>
            3.4432122111320496e-01 -2.7197828888893127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 7.3231989517807961e-04</internalNodes>
          <leafValues>
            1.6613651812076569e-01 -5.1166212558746338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 1.1613316833972931e-02</internalNodes>
          <leafValues>
            -2.0565316081047058e-01 4.2565432190895081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 -1.6497250646352768e-02</internalNodes>
          <leafValues>
            3.6571860313415527e-01 -1.6124750673770905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 8.7019670754671097e-03</internalNodes>
          <leafValues>
            -2.0251449942588806e-01 4.1025760769844055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 -6.3971285708248615e-03</internalNodes>
          <leafValues>
            3.8384634256362915e-01 -2.1493972837924957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 5.3191357851028442e-01</internalNodes>
          <leafValues>
            -7.8644990921020508e-02 8.3540272712707520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -5.7538028340786695e-04</internalNodes>
          <leafValues>
            -4.2031112313270569e-01 1.6547536849975586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 9.9819079041481018e-03</internalNodes>
          <leafValues>
            -2.7990353107452393e-01 2.3813286423683167e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 9.3512441962957382e-03</internalNodes>
          <leafValues>
            1.0394454002380371e-01 -5.6068205833435059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1.5764018893241882e-01</internalNodes>
          <leafValues>
            -1.4595530927181244e-01 4.3305471539497375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -6.1950748786330223e-03</internalNodes>
          <leafValues>
            2.5278136134147644e-01 -2.1600373089313507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 -2.1282789111137390e-01</internalNodes>
          <leafValues>
            -7.5597846508026123e-01 7.3538631200790405e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -9.1174087719991803e-04</internalNodes>
          <leafValues>
            -6.0272938013076782e-01 6.5086357295513153e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.3234216906130314e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 42 9.4878170639276505e-03</internalNodes>
          <leafValues>
            -4.5078158378601074e-01 2.9369667172431946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 5.4990507662296295e-02</internalNodes>
          <leafValues>
            -2.4632981419563293e-01 5.1050776243209839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 2.3897293210029602e-01</internalNodes>
          <leafValues>
            1.2362135201692581e-01 -8.2759827375411987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 2.6895437389612198e-02</internalNodes>
          <leafValues>
            -1.6361023485660553e-01 4.8367470502853394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 -4.5627392828464508e-03</internalNodes>
          <leafValues>
            2.0447339117527008e-01 -3.5810962319374084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 8.4731709212064743e-03</internalNodes>
          <leafValues>
            -1.1569704860448837e-01 5.5929309129714966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.6750078648328781e-02</internalNodes>
          <leafValues>
            5.0768291950225830e-01 -1.8209548294544220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 4.2613651603460312e-03</internalNodes>
          <leafValues>
            -1.0409934073686600e-01 4.0528717637062073e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 -3.8248593918979168e-03</internalNodes>
          <leafValues>
            3.9228624105453491e-01 -1.6082999110221863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -3.1289279460906982e-02</internalNodes>
          <leafValues>
            4.0781566500663757e-01 -1.2619803845882416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -1.7718411982059479e-02</internalNodes>
          <leafValues>
            3.2854658365249634e-01 -2.3418217897415161e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -2.8671275358647108e-03</internalNodes>
          <leafValues>
            3.9453268051147461e-01 -1.2457390874624252e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 3.3901373390108347e-03</internalNodes>
          <leafValues>
            -1.6081103682518005e-01 3.5906070470809937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 6.6094445064663887e-03</internalNodes>
          <leafValues>
            -1.0253210365772247e-01 4.4969627261161804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -3.9994213730096817e-03</internalNodes>
          <leafValues>
            4.1895273327827454e-01 -1.1856288462877274e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 -2.3524947464466095e-01</internalNodes>
          <leafValues>
            -5.8755457401275635e-01 9.3084335327148438e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 -5.2876535803079605e-02</internalNodes>
          <leafValues>
            -7.6918947696685791e-01 4.2067129164934158e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -5.6879306212067604e-03</internalNodes>
          <leafValues>
            -5.1562249660491943e-01 6.3864812254905701e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -4.2879232205450535e-03</internalNodes>
          <leafValues>
            1.9438385963439941e-01 -2.0765975117683411e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.2379026412963867e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 60 -7.5871810317039490e-02</internalNodes>
          <leafValues>
            4.3750000000000000e-01 -3.1854838132858276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -6.9775730371475220e-02</internalNodes>
          <leafValues>
            3.5199159383773804e-01 -3.1482410430908203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -9.8080839961767197e-04</internalNodes>
          <leafValues>
            -5.8669221401214600e-01 1.4074966311454773e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -6.2725646421313286e-04</internalNodes>
          <leafValues>
            -4.3425965309143066e-01 1.8253108859062195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 -8.5448622703552246e-03</internalNodes>
          <leafValues>
            -6.0327923297882080e-01 9.9200800061225891e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 5.9543718816712499e-04</internalNodes>
          <leafValues>
            1.2262979894876480e-01 -5.4398304224014282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -5.4627959616482258e-04</internalNodes>
          <leafValues>
            -5.2766531705856323e-01 1.3070577383041382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 1.3401629403233528e-02</internalNodes>
          <leafValues>
            -1.9467017054557800e-01 3.8305097818374634e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.5092290937900543e-02</internalNodes>
          <leafValues>
            2.4611440300941467e-01 -2.4610178172588348e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 -9.3058478087186813e-03</internalNodes>
          <leafValues>
            -5.8923316001892090e-01 7.8954592347145081e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 5.3920755162835121e-03</internalNodes>
          <leafValues>
            1.0447308421134949e-01 -6.2249004840850830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 5.0990223884582520e-02</internalNodes>
          <leafValues>
            -1.7763747274875641e-01 3.6344850063323975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 1.9641384482383728e-02</internalNodes>
          <leafValues>
            -1.4390176534652710e-01 4.7239050269126892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -7.1609666338190436e-04</internalNodes>
          <leafValues>
            -3.9762577414512634e-01 1.6915529966354370e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 7.9718409106135368e-03</internalNodes>
          <leafValues>
            -2.1938964724540710e-01 2.2420430183410645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 9.2511177062988281e-03</internalNodes>
          <leafValues>
            -1.4785288274288177e-01 3.6685806512832642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 5.4903281852602959e-04</internalNodes>
          <leafValues>
            1.2467402964830399e-01 -3.9098522067070007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 1.4568904589395970e-04</internalNodes>
          <leafValues>
            1.7043021321296692e-01 -2.7982646226882935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 9.6603715792298317e-03</internalNodes>
          <leafValues>
            -1.2012111395597458e-01 4.4868791103363037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -3.1773676164448261e-03</internalNodes>
          <leafValues>
            3.6578264832496643e-01 -1.3661694526672363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 1.4969262480735779e-01</internalNodes>
          <leafValues>
            -1.9849275052547455e-01 2.5048136711120605e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.2273696921765804e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 80 -5.4124772548675537e-02</internalNodes>
          <leafValues>
            4.1070535778999329e-01 -2.0519870519638062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 -6.7216326715424657e-04</internalNodes>
          <leafValues>
            -5.8849537372589111e-01 1.2752519547939301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 8.0817134585231543e-04</internalNodes>
          <leafValues>
            1.1428091675043106e-01 -7.0399200916290283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 -1.6136080026626587e-02</internalNodes>
          <leafValues>
            2.7299404144287109e-01 -2.7912670373916626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -9.3940207734704018e-03</internalNodes>
          <leafValues>
            2.4149660766124725e-01 -2.2351951897144318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -1.5202995855361223e-03</internalNodes>
          <leafValues>
            -7.0607948303222656e-01 5.6314531713724136e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -6.7564798519015312e-04</internalNodes>
          <leafValues>
            -4.1313913464546204e-01 1.1683227866888046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 1.3321544975042343e-03</internalNodes>
          <leafValues>
            7.3433332145214081e-02 -5.1442480087280273e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 -1.7918866127729416e-02</internalNodes>
          <leafValues>
            2.2709496319293976e-01 -2.2337019443511963e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -1.7579149454832077e-02</internalNodes>
          <leafValues>
            3.0910316109657288e-01 -1.6443668305873871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 1.4485847949981689e-01</internalNodes>
          <leafValues>
            -8.8654428720474243e-02 7.0855116844177246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 -5.9421034529805183e-03</internalNodes>
          <leafValues>
            2.6957595348358154e-01 -1.5218159556388855e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 1.1989086866378784e-02</internalNodes>
          <leafValues>
            -1.2608259916305542e-01 3.7436756491661072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 1.5144605189561844e-02</internalNodes>
          <leafValues>
            -1.0607387870550156e-01 3.8280099630355835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.3590918388217688e-03</internalNodes>
          <leafValues>
            -6.7565119266510010e-01 7.0170924067497253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 2.3593204095959663e-03</internalNodes>
          <leafValues>
            -2.9222720861434937e-01 1.2195025384426117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 -3.2219953835010529e-02</internalNodes>
          <leafValues>
            6.1966305971145630e-01 -7.0160582661628723e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 6.9411983713507652e-03</internalNodes>
          <leafValues>
            1.0057065635919571e-01 -4.6275532245635986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -2.7387426234781742e-03</internalNodes>
          <leafValues>
            -3.1486693024635315e-01 1.2556958198547363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 5.2905786782503128e-02</internalNodes>
          <leafValues>
            7.2339609265327454e-02 -4.9604710936546326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 7.0734107866883278e-03</internalNodes>
          <leafValues>
            7.6134711503982544e-02 -4.7003015875816345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -2.9100440442562103e-03</internalNodes>
          <leafValues>
            -3.1449785828590393e-01 1.3922539353370667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -2.1449364721775055e-02</internalNodes>
          <leafValues>
            2.6600790023803711e-01 -2.0478673279285431e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 4.6231549233198166e-02</internalNodes>
          <leafValues>
            -9.8257936537265778e-02 4.1362985968589783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -9.7787976264953613e-02</internalNodes>
          <leafValues>
            3.5104519128799438e-01 -9.2220440506935120e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -4.2164805345237255e-03</internalNodes>
          <leafValues>
            2.8469333052635193e-01 -1.2861374020576477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 1.0317862033843994e-01</internalNodes>
          <leafValues>
            4.5897260308265686e-02 -7.6671826839447021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 -2.4073313921689987e-02</internalNodes>
          <leafValues>
            3.6698350310325623e-01 -1.0684017837047577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1.1429600417613983e-03</internalNodes>
          <leafValues>
            1.2314370274543762e-01 -2.8932785987854004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 3.1424936605617404e-04</internalNodes>
          <leafValues>
            1.1905059963464737e-01 -2.8560805320739746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -1.1522900313138962e-03</internalNodes>
          <leafValues>
            -4.4043537974357605e-01 6.7823931574821472e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -1.6110740602016449e-02</internalNodes>
          <leafValues>
            3.4145066142082214e-01 -9.3034975230693817e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -2.8223609551787376e-03</internalNodes>
          <leafValues>
            2.2676569223403931e-01 -1.3061255216598511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 -9.6535980701446533e-03</internalNodes>
          <leafValues>
            2.7200976014137268e-01 -1.0850095003843307e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>42</maxWeakCount>
      <stageThreshold>-1.2860620655119419e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 113 1.7376892268657684e-02</internalNodes>
          <leafValues>
            -2.7873098850250244e-01 2.9577463865280151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 7.4542298913002014e-02</internalNodes>
          <leafValues>
            -2.9276144504547119e-01 2.2588828206062317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 8.9024042245000601e-04</internalNodes>
          <leafValues>
            1.1426970362663269e-01 -5.3755033016204834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 2.5918796658515930e-02</internalNodes>
          <leafValues>
            -2.5992482900619507e-01 2.5116193294525146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 6.6212855745106936e-04</internalNodes>
          <leafValues>
            7.8119084239006042e-02 -5.2937459945678711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 3.9987533818930387e-04</internalNodes>
          <leafValues>
            1.2359177321195602e-01 -3.5222601890563965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -9.0828873217105865e-03</internalNodes>
          <leafValues>
            1.6254596412181854e-01 -2.8109306097030640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -2.0231142640113831e-02</internalNodes>
          <leafValues>
            3.3172214031219482e-01 -1.7550426721572876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -2.2912822663784027e-02</internalNodes>
          <leafValues>
            3.6168324947357178e-01 -1.2600775063037872e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -1.1829873546957970e-02</internalNodes>
          <leafValues>
            3.0356806516647339e-01 -1.3272602856159210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -1.3082807883620262e-02</internalNodes>
          <leafValues>
            3.0313846468925476e-01 -1.4762307703495026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 5.6742811575531960e-03</internalNodes>
          <leafValues>
            -1.2400294095277786e-01 3.6907494068145752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -9.4810535665601492e-04</internalNodes>
          <leafValues>
            -4.1913592815399170e-01 1.1903394013643265e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -5.9981616213917732e-03</internalNodes>
          <leafValues>
            -5.3459930419921875e-01 6.4535483717918396e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 -2.5889026001095772e-03</internalNodes>
          <leafValues>
            -5.0018042325973511e-01 6.9735184311866760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -2.1964048501104116e-03</internalNodes>
          <leafValues>
            3.0926987528800964e-01 -1.2533544003963470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 9.2200253857299685e-04</internalNodes>
          <leafValues>
            8.8040344417095184e-02 -3.8914987444877625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 4.2013429105281830e-02</internalNodes>
          <leafValues>
            -1.1354659497737885e-01 3.2720041275024414e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -2.1532058715820312e-02</internalNodes>
          <leafValues>
            2.6400944590568542e-01 -1.5282417833805084e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 7.7054272405803204e-03</internalNodes>
          <leafValues>
            8.1705369055271149e-02 -4.9900314211845398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 2.2112274169921875e-01</internalNodes>
          <leafValues>
            -9.3441940844058990e-02 3.6264958977699280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -1.6112055163830519e-03</internalNodes>
          <leafValues>
            1.7850370705127716e-01 -2.2309090197086334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 7.8230374492704868e-04</internalNodes>
          <leafValues>
            6.8676128983497620e-02 -4.1200649738311768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -6.5219798125326633e-04</internalNodes>
          <leafValues>
            -3.7700638175010681e-01 9.3292869627475739e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -2.5978747010231018e-01</internalNodes>
          <leafValues>
            -6.0404747724533081e-01 5.3039714694023132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 8.1695541739463806e-03</internalNodes>
          <leafValues>
            -9.1620378196239471e-02 3.8276609778404236e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -2.6764054782688618e-03</internalNodes>
          <leafValues>
            2.8326195478439331e-01 -1.0694859921932220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 8.5477288812398911e-03</internalNodes>
          <leafValues>
            -8.8709704577922821e-02 3.6431479454040527e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 -5.0267046317458153e-03</internalNodes>
          <leafValues>
            1.7168445885181427e-01 -1.7590788006782532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 -6.9897389039397240e-04</internalNodes>
          <leafValues>
            -4.3939369916915894e-01 7.4895299971103668e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -2.6859488338232040e-02</internalNodes>
          <leafValues>
            4.2600914835929871e-01 -8.3915166556835175e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 -1.5645666047930717e-02</internalNodes>
          <leafValues>
            1.6915498673915863e-01 -1.9775772094726562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 4.4351834803819656e-03</internalNodes>
          <leafValues>
            7.1919254958629608e-02 -4.5207113027572632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 3.4290738403797150e-04</internalNodes>
          <leafValues>
            1.0765897482633591e-01 -2.5521540641784668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 9.7629753872752190e-03</internalNodes>
          <leafValues>
            -7.1658842265605927e-02 3.9189007878303528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 7.1143344044685364e-02</internalNodes>
          <leafValues>
            -3.9008114486932755e-02 6.5070974826812744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -6.6854781471192837e-04</internalNodes>
          <leafValues>
            -3.1913906335830688e-01 9.1420166194438934e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 3.2038888894021511e-03</internalNodes>
          <leafValues>
            -9.9851660430431366e-02 2.5990420579910278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 3.4428574144840240e-03</internalNodes>
          <leafValues>
            -1.2746936082839966e-01 2.1903309226036072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 9.9140703678131104e-03</internalNodes>
          <leafValues>
            -1.3143350183963776e-01 2.1610265970230103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -1.2958103790879250e-02</internalNodes>
          <leafValues>
            3.5854801535606384e-01 -7.9166620969772339e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -5.2807922475039959e-04</internalNodes>
          <leafValues>
            -2.7860286831855774e-01 1.1307054013013840e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-1.2194987051188946e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 151 -9.3809776008129120e-03</internalNodes>
          <leafValues>
            4.0628066658973694e-01 -2.0898535847663879e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 -2.2600268945097923e-02</internalNodes>
          <leafValues>
            2.4865025281906128e-01 -2.6316782832145691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -1.9552765414118767e-02</internalNodes>
          <leafValues>
            3.1955569982528687e-01 -2.0188631117343903e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 1.1145862750709057e-02</internalNodes>
          <leafValues>
            -2.4637992680072784e-01 1.6348402202129364e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 1.6993361711502075e-01</internalNodes>
          <leafValues>
            -4.3395765125751495e-02 7.8819751739501953e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 1.6784099861979485e-02</internalNodes>
          <leafValues>
            -1.5330326557159424e-01 2.7529674768447876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -1.7083846032619476e-02</internalNodes>
          <leafValues>
            3.8846385478973389e-01 -6.9245278835296631e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -8.1630814820528030e-03</internalNodes>
          <leafValues>
            3.4269797801971436e-01 -1.1903409659862518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 2.3810879793018103e-03</internalNodes>
          <leafValues>
            -2.4606275558471680e-01 1.4902244508266449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -1.5773837221786380e-03</internalNodes>
          <leafValues>
            3.0314925312995911e-01 -1.1219562590122223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 4.5203603804111481e-03</internalNodes>
          <leafValues>
            -1.2894302606582642e-01 3.4555613994598389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 9.5058372244238853e-04</internalNodes>
          <leafValues>
            6.7109443247318268e-02 -6.0694336891174316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 7.1527818217873573e-03</internalNodes>
          <leafValues>
            -1.2680995464324951e-01 2.8225085139274597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 3.2215882092714310e-03</internalNodes>
          <leafValues>
            -1.1599830538034439e-01 2.9454788565635681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -7.9984348267316818e-03</internalNodes>
          <leafValues>
            1.7280641198158264e-01 -2.0674721896648407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 3.6526005715131760e-04</internalNodes>
          <leafValues>
            1.2010367214679718e-01 -3.1683725118637085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -3.4921974292956293e-04</internalNodes>
          <leafValues>
            -3.2781437039375305e-01 1.0191750526428223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 4.5351840555667877e-02</internalNodes>
          <leafValues>
            -1.7851245403289795e-01 1.7909474670886993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -9.2017510905861855e-03</internalNodes>
          <leafValues>
            2.6597398519515991e-01 -1.2136984616518021e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 -4.6142870560288429e-03</internalNodes>
          <leafValues>
            2.9565235972404480e-01 -9.4921216368675232e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 4.1560173034667969e-01</internalNodes>
          <leafValues>
            -5.7307612150907516e-02 4.7241914272308350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -1.2298278510570526e-02</internalNodes>
          <leafValues>
            2.6227274537086487e-01 -1.1880635470151901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -7.7310751657932997e-04</internalNodes>
          <leafValues>
            -4.0829873085021973e-01 6.2975384294986725e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 1.2818271061405540e-03</internalNodes>
          <leafValues>
            4.6540249139070511e-02 -5.8732247352600098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 -1.5800155699253082e-02</internalNodes>
          <leafValues>
            1.8431818485260010e-01 -1.4756049215793610e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 9.7101684659719467e-03</internalNodes>
          <leafValues>
            -9.7107008099555969e-02 2.9328396916389465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 4.9760276451706886e-03</internalNodes>
          <leafValues>
            -1.6034129261970520e-01 1.5221320092678070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 1.2664168141782284e-02</internalNodes>
          <leafValues>
            -9.9350750446319580e-02 2.8886133432388306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 2.1217562258243561e-02</internalNodes>
          <leafValues>
            5.6694578379392624e-02 -4.5955514907836914e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -7.0437081158161163e-03</internalNodes>
          <leafValues>
            -3.6837741732597351e-01 7.8680671751499176e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 -6.5213362686336040e-03</internalNodes>
          <leafValues>
            -4.5737886428833008e-01 5.3134649991989136e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 9.3657627701759338e-02</internalNodes>
          <leafValues>
            6.9518186151981354e-02 -3.7771683931350708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -4.7666821628808975e-03</internalNodes>
          <leafValues>
            2.0096354186534882e-01 -1.2484966963529587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 5.3871851414442062e-02</internalNodes>
          <leafValues>
            -4.1048686951398849e-02 5.6959414482116699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 -9.9915564060211182e-03</internalNodes>
          <leafValues>
            2.2000338137149811e-01 -1.1438551545143127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 2.7761948294937611e-03</internalNodes>
          <leafValues>
            -6.8386942148208618e-02 3.4391507506370544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -2.1018597763031721e-03</internalNodes>
          <leafValues>
            3.8477477431297302e-01 -6.1639025807380676e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -2.7679168852046132e-04</internalNodes>
          <leafValues>
            -2.6467096805572510e-01 1.0511366277933121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 1.3450991362333298e-02</internalNodes>
          <leafValues>
            -1.2146277725696564e-01 2.2177243232727051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 6.2589244917035103e-03</internalNodes>
          <leafValues>
            5.1541376858949661e-02 -4.9788725376129150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -6.6239386796951294e-02</internalNodes>
          <leafValues>
            -5.4672366380691528e-01 3.7793420255184174e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 8.3910231478512287e-04</internalNodes>
          <leafValues>
            -1.1044035106897354e-01 2.1977213025093079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -7.8888679854571819e-04</internalNodes>
          <leafValues>
            -3.5720983147621155e-01 7.1998596191406250e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 -8.0989636480808258e-03</internalNodes>
          <leafValues>
            2.1714612841606140e-01 -1.0740845650434494e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 5.7684071362018585e-03</internalNodes>
          <leafValues>
            -1.1062078177928925e-01 2.2822953760623932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -1.9525340758264065e-03</internalNodes>
          <leafValues>
            1.7099241912364960e-01 -1.3148976862430573e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -3.7577703595161438e-02</internalNodes>
          <leafValues>
            5.9459710121154785e-01 -3.9498977363109589e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-1.2499705981463194e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 191 -3.2959438860416412e-02</internalNodes>
          <leafValues>
            3.1129032373428345e-01 -2.1931818127632141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -2.8518941253423691e-02</internalNodes>
          <leafValues>
            2.5785821676254272e-01 -2.1963284909725189e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 -3.4046806395053864e-03</internalNodes>
          <leafValues>
            1.5803897380828857e-01 -2.9454299807548523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 4.8209950327873230e-02</internalNodes>
          <leafValues>
            -9.7875885665416718e-02 4.0200129151344299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 1.2010465376079082e-02</internalNodes>
          <leafValues>
            1.2244077026844025e-01 -5.8432251214981079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 -1.2133000418543816e-02</internalNodes>
          <leafValues>
            -4.6246489882469177e-01 3.1073905527591705e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 1.2425002641975880e-02</internalNodes>
          <leafValues>
            7.9551592469215393e-02 -4.5936203002929688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 1.6648829914629459e-03</internalNodes>
          <leafValues>
            -1.8616370856761932e-01 1.7533835768699646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 8.9268814772367477e-03</internalNodes>
          <leafValues>
            3.5506162792444229e-02 -4.1721212863922119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -7.0610367693006992e-03</internalNodes>
          <leafValues>
            3.0726686120033264e-01 -7.8892461955547333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -7.1366643533110619e-04</internalNodes>
          <leafValues>
            -3.6575302481651306e-01 8.6860001087188721e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 6.0240522725507617e-04</internalNodes>
          <leafValues>
            6.3639231026172638e-02 -3.8151869177818298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 1.6388643532991409e-02</internalNodes>
          <leafValues>
            -1.6832078993320465e-01 1.6452403366565704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 2.9515139758586884e-03</internalNodes>
          <leafValues>
            -1.6695791482925415e-01 2.0649413764476776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 1.2702724337577820e-01</internalNodes>
          <leafValues>
            -6.4196154475212097e-02 5.0496506690979004e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -9.6609899774193764e-03</internalNodes>
          <leafValues>
            1.7802770435810089e-01 -1.3405625522136688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 8.7094485759735107e-02</internalNodes>
          <leafValues>
            -4.2726106941699982e-02 7.9223990440368652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -2.8441485483199358e-03</internalNodes>
          <leafValues>
            2.8381153941154480e-01 -8.5605122148990631e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 2.5166685227304697e-03</internalNodes>
          <leafValues>
            -7.3001630604267120e-02 3.0233424901962280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -5.7573728263378143e-03</internalNodes>
          <leafValues>
            2.7989083528518677e-01 -1.0975290834903717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 1.1251077055931091e-02</internalNodes>
          <leafValues>
            -1.6227373480796814e-01 1.6392377018928528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 -3.4934054128825665e-03</internalNodes>
          <leafValues>
            1.6054110229015350e-01 -1.7353767156600952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 5.2513153059408069e-04</internalNodes>
          <leafValues>
            1.4536803960800171e-01 -2.4842810630798340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -4.2880950495600700e-03</internalNodes>
          <leafValues>
            -6.5136647224426270e-01 2.8866343200206757e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 4.2220340110361576e-03</internalNodes>
          <leafValues>
            -7.8954629600048065e-02 2.9491373896598816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 1.2365160509943962e-03</internalNodes>
          <leafValues>
            -1.4148318767547607e-01 1.6104719042778015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -2.2862388868816197e-04</internalNodes>
          <leafValues>
            -2.0208048820495605e-01 1.2028731405735016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 1.7897017823997885e-04</internalNodes>
          <leafValues>
            1.4374209940433502e-01 -1.6038490831851959e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -4.6166330575942993e-03</internalNodes>
          <leafValues>
            -3.9389559626579285e-01 5.4240331053733826e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -6.8282447755336761e-03</internalNodes>
          <leafValues>
            2.8200772404670715e-01 -8.2562677562236786e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -6.0590535402297974e-02</internalNodes>
          <leafValues>
            -6.4164710044860840e-01 3.9031125605106354e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 8.1756394356489182e-03</internalNodes>
          <leafValues>
            -1.0883020609617233e-01 1.9602560997009277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 2.8808848001062870e-03</internalNodes>
          <leafValues>
            -1.3320663571357727e-01 1.5844751894474030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -2.1936460398137569e-03</internalNodes>
          <leafValues>
            1.4615474641323090e-01 -1.5404468774795532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 3.8101600948721170e-03</internalNodes>
          <leafValues>
            -1.2944649159908295e-01 1.6136060655117035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 8.4514260292053223e-02</internalNodes>
          <leafValues>
            4.2609993368387222e-02 -4.9251717329025269e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 -3.5687321797013283e-03</internalNodes>
          <leafValues>
            1.1202295869588852e-01 -1.8563018739223480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 2.9595318483188748e-04</internalNodes>
          <leafValues>
            9.3017704784870148e-02 -2.2615495324134827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -7.4704625876620412e-04</internalNodes>
          <leafValues>
            -3.4261998534202576e-01 6.6572189331054688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 6.2513081356883049e-03</internalNodes>
          <leafValues>
            -9.5851637423038483e-02 2.2015444934368134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 3.1378527637571096e-03</internalNodes>
          <leafValues>
            -8.5006937384605408e-02 2.3834757506847382e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -4.1563581675291061e-02</internalNodes>
          <leafValues>
            5.0127869844436646e-01 -3.9373066276311874e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 2.0852552552241832e-04</internalNodes>
          <leafValues>
            1.1452069878578186e-01 -1.7559911310672760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -2.5050813332200050e-02</internalNodes>
          <leafValues>
            3.8418883085250854e-01 -5.9935495257377625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -9.4991922378540039e-03</internalNodes>
          <leafValues>
            -3.6570352315902710e-01 6.1066579073667526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -2.3951619863510132e-02</internalNodes>
          <leafValues>
            2.8889849781990051e-01 -7.8312672674655914e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 2.8020042926073074e-02</internalNodes>
          <leafValues>
            2.9553769156336784e-02 -7.4399441480636597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 5.2825165912508965e-03</internalNodes>
          <leafValues>
            -8.4159396588802338e-02 2.3657682538032532e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 7.1877941489219666e-02</internalNodes>
          <leafValues>
            2.3558083921670914e-02 -8.0430519580841064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -4.2618051171302795e-02</internalNodes>
          <leafValues>
            5.5390048027038574e-01 -3.5376690328121185e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 -2.7404455468058586e-03</internalNodes>
          <leafValues>
            -3.5485354065895081e-01 5.7506538927555084e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -4.1556682437658310e-02</internalNodes>
          <leafValues>
            -7.7309072017669678e-01 2.0763125270605087e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -1.7249382799491286e-03</internalNodes>
          <leafValues>
            1.9899064302444458e-01 -9.4588331878185272e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 1.8456120742484927e-03</internalNodes>
          <leafValues>
            -1.1711159348487854e-01 1.9280607998371124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -2.8213770128786564e-03</internalNodes>
          <leafValues>
            -4.5643198490142822e-01 4.0876995772123337e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 1.5643492341041565e-02</internalNodes>
          <leafValues>
            -1.0036873817443848e-01 2.0334714651107788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 3.4318049438297749e-04</internalNodes>
          <leafValues>
            1.0768017917871475e-01 -2.0174425840377808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 1.1683013290166855e-03</internalNodes>
          <leafValues>
            -9.5983855426311493e-02 1.9677704572677612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 3.5066366195678711e-02</internalNodes>
          <leafValues>
            4.4776096940040588e-02 -4.5316243171691895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 1.5308260917663574e-03</internalNodes>
          <leafValues>
            3.1839858740568161e-02 -5.2195876836776733e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 1.4629086852073669e-01</internalNodes>
          <leafValues>
            -6.2563493847846985e-02 2.7775388956069946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -4.0692323818802834e-03</internalNodes>
          <leafValues>
            1.2837234139442444e-01 -1.5837313234806061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 9.0603251010179520e-03</internalNodes>
          <leafValues>
            3.1916983425617218e-02 -6.4601457118988037e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>75</maxWeakCount>
      <stageThreshold>-1.1947603411972523e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 248 8.8217109441757202e-03</internalNodes>
          <leafValues>
            -1.7045454680919647e-01 2.4193547666072845e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 4.0540266782045364e-03</internalNodes>
          <leafValues>
            -2.7858474850654602e-01 1.7083457112312317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 9.5655152108520269e-04</internalNodes>
          <leafValues>
            6.7688874900341034e-02 -5.2074474096298218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -4.9360946286469698e-04</internalNodes>
          <leafValues>
            -3.6658576130867004e-01 1.5762700140476227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 9.1840066015720367e-03</internalNodes>
          <leafValues>
            -1.8182870745658875e-01 1.7648142576217651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 7.8712099790573120e-01</internalNodes>
          <leafValues>
            -7.6181434094905853e-02 5.5731105804443359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -8.1885933876037598e-02</internalNodes>
          <leafValues>
            1.3632093369960785e-01 -2.3709014058113098e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 9.8868161439895630e-03</internalNodes>
          <leafValues>
            3.8783833384513855e-02 -6.3064002990722656e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -9.6050472930073738e-03</internalNodes>
          <leafValues>
            -4.4704338908195496e-01 5.5252075195312500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -1.1992286890745163e-02</internalNodes>
          <leafValues>
            1.7381395399570465e-01 -1.7594008147716522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -7.8667211346328259e-04</internalNodes>
          <leafValues>
            -3.8493278622627258e-01 8.9009933173656464e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -6.3592377118766308e-03</internalNodes>
          <leafValues>
            1.9245116412639618e-01 -1.3470867276191711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 -1.3422238826751709e-01</internalNodes>
          <leafValues>
            3.3622077107429504e-01 -9.2724271118640900e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 1.0781130194664001e-01</internalNodes>
          <leafValues>
            -9.6129983663558960e-02 2.6365494728088379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -1.4671126846224070e-03</internalNodes>
          <leafValues>
            -5.2397912740707397e-01 4.7936752438545227e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -2.2231113165616989e-02</internalNodes>
          <leafValues>
            1.8592262268066406e-01 -1.4871117472648621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 2.5867184740491211e-04</internalNodes>
          <leafValues>
            1.2856315076351166e-01 -1.8535211682319641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 5.0226959865540266e-04</internalNodes>
          <leafValues>
            7.9824008047580719e-02 -2.9651412367820740e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -6.4500244334340096e-03</internalNodes>
          <leafValues>
            2.3165605962276459e-01 -9.3510821461677551e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 1.1226687580347061e-01</internalNodes>
          <leafValues>
            4.6316187828779221e-02 -4.5749065279960632e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -1.3819793239235878e-03</internalNodes>
          <leafValues>
            -4.4436746835708618e-01 4.1224032640457153e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -4.2777149938046932e-03</internalNodes>
          <leafValues>
            -2.9583695530891418e-01 6.1490107327699661e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 1.1265333741903305e-02</internalNodes>
          <leafValues>
            -6.2592782080173492e-02 3.0040410161018372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -2.2388189099729061e-03</internalNodes>
          <leafValues>
            2.2299322485923767e-01 -1.0085684806108475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 9.4424672424793243e-03</internalNodes>
          <leafValues>
            3.8075339049100876e-02 -6.1746996641159058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 -5.0594117492437363e-03</internalNodes>
          <leafValues>
            1.2211460620164871e-01 -1.6116671264171600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 9.7422255203127861e-04</internalNodes>
          <leafValues>
            5.1737666130065918e-02 -3.9497756958007812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 6.1308550648391247e-03</internalNodes>
          <leafValues>
            -9.4316817820072174e-02 2.3070313036441803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -1.9316857680678368e-02</internalNodes>
          <leafValues>
            3.7917539477348328e-01 -6.5192349255084991e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -3.8940832018852234e-03</internalNodes>
          <leafValues>
            2.3569440841674805e-01 -1.0131030529737473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -6.8888964597135782e-04</internalNodes>
          <leafValues>
            -2.9920244216918945e-01 6.9627158343791962e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 2.6118862442672253e-03</internalNodes>
          <leafValues>
            -9.8230406641960144e-02 2.0884442329406738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 2.0386761752888560e-04</internalNodes>
          <leafValues>
            9.3048147857189178e-02 -2.3688490688800812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 3.8942578248679638e-03</internalNodes>
          <leafValues>
            -9.2899084091186523e-02 2.2079773247241974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 -2.9357159510254860e-03</internalNodes>
          <leafValues>
            1.2642818689346313e-01 -1.7573079466819763e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 3.9946887642145157e-02</internalNodes>
          <leafValues>
            -9.8089680075645447e-02 2.2983914613723755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.5179781951010227e-03</internalNodes>
          <leafValues>
            2.6444834470748901e-01 -8.3312198519706726e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -6.9993138313293457e-02</internalNodes>
          <leafValues>
            -4.7169992327690125e-01 5.3523272275924683e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 1.7501258850097656e-01</internalNodes>
          <leafValues>
            3.7730306386947632e-02 -5.3861075639724731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 7.1858610026538372e-03</internalNodes>
          <leafValues>
            -9.1852158308029175e-02 2.4038799107074738e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -3.2653806265443563e-03</internalNodes>
          <leafValues>
            1.7566369473934174e-01 -1.2013182789087296e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -5.0711201038211584e-04</internalNodes>
          <leafValues>
            -2.7090305089950562e-01 7.2052046656608582e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 -2.7188723906874657e-02</internalNodes>
          <leafValues>
            2.0523995161056519e-01 -1.0213403403759003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 1.1583566665649414e-02</internalNodes>
          <leafValues>
            -7.5610816478729248e-02 3.0057114362716675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 8.1065753474831581e-03</internalNodes>
          <leafValues>
            -8.0319568514823914e-02 2.5030526518821716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 -1.4180481433868408e-02</internalNodes>
          <leafValues>
            -5.7644653320312500e-01 3.0849708244204521e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -9.3945255503058434e-04</internalNodes>
          <leafValues>
            -3.2795387506484985e-01 4.8225756734609604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 -1.6181084513664246e-01</internalNodes>
          <leafValues>
            1.8687705695629120e-01 -8.6608484387397766e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 1.5823316061869264e-04</internalNodes>
          <leafValues>
            1.4075095951557159e-01 -1.3121615350246429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 -6.4286235719919205e-03</internalNodes>
          <leafValues>
            1.7129358649253845e-01 -1.2657631933689117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -3.4227271098643541e-03</internalNodes>
          <leafValues>
            1.9323576986789703e-01 -1.0158476233482361e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 3.8796728476881981e-03</internalNodes>
          <leafValues>
            -9.6822023391723633e-02 2.3239120841026306e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 -7.4633965268731117e-03</internalNodes>
          <leafValues>
            1.6701348125934601e-01 -1.1858218163251877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 4.2462590499781072e-04</internalNodes>
          <leafValues>
            9.8722703754901886e-02 -2.0029942691326141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -2.5289232144132257e-04</internalNodes>
          <leafValues>
            -1.9478072226047516e-01 9.9395751953125000e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 2.0314163994044065e-03</internalNodes>
          <leafValues>
            -1.1855135113000870e-01 1.4880141615867615e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -2.1383538842201233e-03</internalNodes>
          <leafValues>
            -5.7038831710815430e-01 2.9964528977870941e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 -1.3160132803022861e-03</internalNodes>
          <leafValues>
            2.2167345881462097e-01 -8.2300759851932526e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 -1.0620728135108948e-03</internalNodes>
          <leafValues>
            -3.4723269939422607e-01 5.5249102413654327e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 7.4721872806549072e-04</internalNodes>
          <leafValues>
            -1.3359802961349487e-01 1.3539460301399231e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -1.8554735928773880e-02</internalNodes>
          <leafValues>
            -7.8464472293853760e-01 2.3699562996625900e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 1.7618172569200397e-04</internalNodes>
          <leafValues>
            8.3064444363117218e-02 -2.1134559810161591e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 1.0549120604991913e-02</internalNodes>
          <leafValues>
            -7.2076052427291870e-02 2.3229946196079254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 4.1578661650419235e-02</internalNodes>
          <leafValues>
            2.2960709407925606e-02 -7.3929232358932495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 6.7877913825213909e-03</internalNodes>
          <leafValues>
            -9.2582546174526215e-02 1.7980365455150604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 -4.2820172384381294e-03</internalNodes>
          <leafValues>
            1.8488182127475739e-01 -9.5017619431018829e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -2.5306519120931625e-02</internalNodes>
          <leafValues>
            3.7959408760070801e-01 -4.6932425349950790e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 -1.8603745847940445e-02</internalNodes>
          <leafValues>
            2.8704696893692017e-01 -6.5763063728809357e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -3.4163487725891173e-04</internalNodes>
          <leafValues>
            -2.1593329310417175e-01 8.4213614463806152e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 2.6559401303529739e-02</internalNodes>
          <leafValues>
            3.4571330994367599e-02 -5.0054556131362915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 1.1545550078153610e-03</internalNodes>
          <leafValues>
            4.1375234723091125e-02 -3.4173747897148132e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 1.8142655491828918e-02</internalNodes>
          <leafValues>
            -1.0670697689056396e-01 1.4187479019165039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 1.5549391508102417e-02</internalNodes>
          <leafValues>
            -1.6834276914596558e-01 8.8735580444335938e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 1.4273770153522491e-02</internalNodes>
          <leafValues>
            -7.0725873112678528e-02 2.4731495976448059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 -3.6474345251917839e-03</internalNodes>
          <leafValues>
            2.0118771493434906e-01 -8.6891047656536102e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>89</maxWeakCount>
      <stageThreshold>-1.1428801305592060e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 230 4.9366392195224762e-02</internalNodes>
          <leafValues>
            -9.7392015159130096e-02 4.3772894144058228e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 9.2042022151872516e-04</internalNodes>
          <leafValues>
            -2.5883215665817261e-01 1.3855570554733276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 3.4941270947456360e-02</internalNodes>
          <leafValues>
            -1.3451406359672546e-01 2.5028404593467712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -1.0952842421829700e-03</internalNodes>
          <leafValues>
            1.0923719406127930e-01 -2.3479634523391724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 8.3270808681845665e-03</internalNodes>
          <leafValues>
            8.5762754082679749e-02 -4.1969081759452820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 9.0640280395746231e-03</internalNodes>
          <leafValues>
            -9.9990420043468475e-02 2.6746717095375061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 4.0197381749749184e-03</internalNodes>
          <leafValues>
            -1.3600319623947144e-02 -5.2058571577072144e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.0774031281471252e-02</internalNodes>
          <leafValues>
            1.8566936254501343e-01 -1.4469298720359802e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 4.5843976549804211e-03</internalNodes>
          <leafValues>
            -9.2505164444446564e-02 2.4771238863468170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 6.9893267937004566e-03</internalNodes>
          <leafValues>
            -8.1584148108959198e-02 2.6170116662979126e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -6.1096977442502975e-03</internalNodes>
          <leafValues>
            -2.6301801204681396e-01 9.4425171613693237e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 -3.4314184449613094e-03</internalNodes>
          <leafValues>
            -2.8620037436485291e-01 5.7481583207845688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 2.2109989076852798e-03</internalNodes>
          <leafValues>
            -1.3311238586902618e-01 1.4873981475830078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -8.6542833596467972e-03</internalNodes>
          <leafValues>
            2.5157183408737183e-01 -8.7801821529865265e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 9.8296795040369034e-03</internalNodes>
          <leafValues>
            -9.1238796710968018e-02 2.5406214594841003e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1.5248956624418497e-03</internalNodes>
          <leafValues>
            -3.9164498448371887e-01 6.2327332794666290e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 4.4910598546266556e-02</internalNodes>
          <leafValues>
            -5.7887624949216843e-02 3.9250278472900391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 1.1170326732099056e-02</internalNodes>
          <leafValues>
            -8.2030475139617920e-02 2.2587673366069794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 9.6309836953878403e-03</internalNodes>
          <leafValues>
            -8.0056212842464447e-02 2.3032386600971222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 329 -2.4931120872497559e-01</internalNodes>
          <leafValues>
            3.1883534789085388e-01 -7.4600338935852051e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 3.3981769229285419e-04</internalNodes>
          <leafValues>
            -1.2350644171237946e-01 1.6442413628101349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -1.9504467025399208e-02</internalNodes>
          <leafValues>
            2.6577448844909668e-01 -7.7714465558528900e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 1.2942128814756870e-03</internalNodes>
          <leafValues>
            5.4909951984882355e-02 -3.8978669047355652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 7.2169434279203415e-03</internalNodes>
          <leafValues>
            -8.4751695394515991e-02 2.2947432100772858e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 9.1837912797927856e-02</internalNodes>
          <leafValues>
            2.9730159789323807e-02 -6.9714140892028809e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 1.4484447892755270e-03</internalNodes>
          <leafValues>
            3.3756092190742493e-02 -4.6586030721664429e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 1.0305686853826046e-02</internalNodes>
          <leafValues>
            -6.4249388873577118e-02 2.7084153890609741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 7.1678549051284790e-02</internalNodes>
          <leafValues>
            -3.4144327044487000e-02 5.3514063358306885e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 -2.2753497585654259e-02</internalNodes>
          <leafValues>
            2.1870736777782440e-01 -9.3971967697143555e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 4.3496884405612946e-02</internalNodes>
          <leafValues>
            6.4325422048568726e-02 -2.8904610872268677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -1.2420541606843472e-03</internalNodes>
          <leafValues>
            -4.1472756862640381e-01 3.9260558784008026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 -1.9314407836645842e-03</internalNodes>
          <leafValues>
            3.2807782292366028e-01 -5.7404406368732452e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 -1.3107703998684883e-02</internalNodes>
          <leafValues>
            -4.1820845007896423e-01 4.4843338429927826e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 6.2648102175444365e-04</internalNodes>
          <leafValues>
            7.6565921306610107e-02 -2.2203557193279266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 1.0012729093432426e-02</internalNodes>
          <leafValues>
            -8.7479785084724426e-02 2.0638729631900787e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 -1.3654739595949650e-03</internalNodes>
          <leafValues>
            1.5766473114490509e-01 -1.0748246312141418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 5.5277511477470398e-02</internalNodes>
          <leafValues>
            -3.1210323795676231e-02 5.6098753213882446e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -3.8117798976600170e-03</internalNodes>
          <leafValues>
            1.1071591824293137e-01 -1.6008676588535309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -7.3139218147844076e-04</internalNodes>
          <leafValues>
            -3.1693151593208313e-01 6.2060561031103134e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 2.6152469217777252e-04</internalNodes>
          <leafValues>
            8.8515982031822205e-02 -2.4484398961067200e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -4.1454313322901726e-03</internalNodes>
          <leafValues>
            2.0765344798564911e-01 -8.9906059205532074e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -3.1023307237774134e-03</internalNodes>
          <leafValues>
            1.9525220990180969e-01 -9.8051391541957855e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 -4.2771585285663605e-03</internalNodes>
          <leafValues>
            1.6501390933990479e-01 -1.3182751834392548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -3.4505070652812719e-04</internalNodes>
          <leafValues>
            -2.2050806879997253e-01 8.3465926349163055e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 1.2292545288801193e-03</internalNodes>
          <leafValues>
            -5.6709308177232742e-02 3.2261538505554199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 5.9870500117540359e-03</internalNodes>
          <leafValues>
            4.5449551194906235e-02 -3.6264020204544067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -4.4130631722509861e-03</internalNodes>
          <leafValues>
            1.1136923730373383e-01 -1.4977386593818665e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 2.7937494218349457e-02</internalNodes>
          <leafValues>
            3.1500302255153656e-02 -5.7113987207412720e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 4.2147804051637650e-03</internalNodes>
          <leafValues>
            -1.0335070639848709e-01 1.5729117393493652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -9.4008669257164001e-03</internalNodes>
          <leafValues>
            -3.2045111060142517e-01 4.9371097236871719e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -3.7317854003049433e-04</internalNodes>
          <leafValues>
            -2.2180373966693878e-01 7.8968204557895660e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -1.6854505520313978e-03</internalNodes>
          <leafValues>
            1.8730399012565613e-01 -9.5672026276588440e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 7.8057183418422937e-04</internalNodes>
          <leafValues>
            -9.6804566681385040e-02 1.6106382012367249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 -1.1746111512184143e-01</internalNodes>
          <leafValues>
            1.8919126689434052e-01 -7.9764857888221741e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 -1.1842549592256546e-01</internalNodes>
          <leafValues>
            -7.7607744932174683e-01 1.9696602597832680e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 -2.0890697487629950e-04</internalNodes>
          <leafValues>
            -1.1824025958776474e-01 1.3097976148128510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 4.9608228728175163e-03</internalNodes>
          <leafValues>
            -8.7030448019504547e-02 1.7843952775001526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 5.1163164898753166e-03</internalNodes>
          <leafValues>
            3.7570692598819733e-02 -4.7936692833900452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 -3.5532112233340740e-03</internalNodes>
          <leafValues>
            -3.0274173617362976e-01 4.9895014613866806e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 -5.2296221838332713e-05</internalNodes>
          <leafValues>
            -1.3584975898265839e-01 1.1111798882484436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -7.0165153592824936e-03</internalNodes>
          <leafValues>
            -2.3816739022731781e-01 6.9800339639186859e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -1.2255454063415527e-01</internalNodes>
          <leafValues>
            2.9977607727050781e-01 -5.5360402911901474e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 6.3621264416724443e-04</internalNodes>
          <leafValues>
            -1.0452469438314438e-01 1.6211384534835815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -1.7258911393582821e-03</internalNodes>
          <leafValues>
            -3.8137531280517578e-01 3.9875656366348267e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 1.7288571689277887e-03</internalNodes>
          <leafValues>
            -9.9497266113758087e-02 1.8359504640102386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 6.6788204014301300e-02</internalNodes>
          <leafValues>
            2.4158732965588570e-02 -5.8754724264144897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 2.7955661062151194e-03</internalNodes>
          <leafValues>
            -6.8534769117832184e-02 2.3403339087963104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 -7.7944016084074974e-03</internalNodes>
          <leafValues>
            1.7233115434646606e-01 -1.1640165746212006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 -4.9838386476039886e-02</internalNodes>
          <leafValues>
            -3.4801712632179260e-01 4.7730095684528351e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -1.6947109252214432e-02</internalNodes>
          <leafValues>
            1.1727676540613174e-01 -1.4440645277500153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 3.4987944364547729e-01</internalNodes>
          <leafValues>
            -2.1261606365442276e-02 8.7106949090957642e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 6.0447296127676964e-03</internalNodes>
          <leafValues>
            -6.2453798949718475e-02 2.2763605415821075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -1.6124811954796314e-03</internalNodes>
          <leafValues>
            2.2726732492446899e-01 -6.7990154027938843e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 3.1580548966303468e-04</internalNodes>
          <leafValues>
            6.3647143542766571e-02 -2.4255205690860748e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 -7.4945688247680664e-03</internalNodes>
          <leafValues>
            2.5309130549430847e-01 -6.2181912362575531e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 3.1987527012825012e-01</internalNodes>
          <leafValues>
            -5.6007217615842819e-02 2.5814479589462280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 1.9125479739159346e-03</internalNodes>
          <leafValues>
            -1.3620871305465698e-01 1.2445701658725739e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 -6.9256480783224106e-03</internalNodes>
          <leafValues>
            1.9299492239952087e-01 -9.3886874616146088e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 3.3712995355017483e-04</internalNodes>
          <leafValues>
            1.2061978131532669e-01 -1.3355892896652222e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -1.4738562749698758e-03</internalNodes>
          <leafValues>
            -3.2882907986640930e-01 5.2110992372035980e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -9.8889335989952087e-02</internalNodes>
          <leafValues>
            -4.8910197615623474e-01 2.7942111715674400e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 1.4027278870344162e-02</internalNodes>
          <leafValues>
            -4.5433435589075089e-02 3.3382365107536316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 -6.9776013493537903e-02</internalNodes>
          <leafValues>
            -6.2047547101974487e-01 2.6028688997030258e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 5.9657264500856400e-04</internalNodes>
          <leafValues>
            4.9430578947067261e-02 -2.7021077275276184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 3.0696865171194077e-02</internalNodes>
          <leafValues>
            2.6291394606232643e-02 -4.9258685111999512e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 2.2145863622426987e-03</internalNodes>
          <leafValues>
            -1.8742716312408447e-01 7.1365833282470703e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 2.5888546369969845e-03</internalNodes>
          <leafValues>
            -6.4111709594726562e-02 2.4430945515632629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -4.9353312700986862e-02</internalNodes>
          <leafValues>
            6.9269734621047974e-01 -2.2111935541033745e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 1.9192988984286785e-03</internalNodes>
          <leafValues>
            4.2039316147565842e-02 -4.3650904297828674e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>95</maxWeakCount>
      <stageThreshold>-1.0951481871306896e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 386 8.9664869010448456e-02</internalNodes>
          <leafValues>
            -1.3693784177303314e-01 2.6542603969573975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 387 4.6648878604173660e-02</internalNodes>
          <leafValues>
            -1.0823175311088562e-01 3.4445619583129883e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 -1.6282431781291962e-02</internalNodes>
          <leafValues>
            1.9027784466743469e-01 -2.2108149528503418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 -9.4210319221019745e-03</internalNodes>
          <leafValues>
            2.2813625633716583e-01 -9.1923311352729797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 9.1840990353375673e-04</internalNodes>
          <leafValues>
            4.5401856303215027e-02 -3.4281837940216064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 -2.5969780981540680e-03</internalNodes>
          <leafValues>
            2.0930768549442291e-01 -1.0058687627315521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 9.8080281168222427e-03</internalNodes>
          <leafValues>
            -6.9586507976055145e-02 2.8748399019241333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 1.3496439903974533e-02</internalNodes>
          <leafValues>
            -1.9100417196750641e-01 1.4110359549522400e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -6.1746151186525822e-04</internalNodes>
          <leafValues>
            -2.7996543049812317e-01 9.7013734281063080e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -9.8393335938453674e-03</internalNodes>
          <leafValues>
            1.7470878362655640e-01 -1.1564558744430542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -3.1232153996825218e-02</internalNodes>
          <leafValues>
            2.4953342974185944e-01 -1.0628350824117661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -2.4180936161428690e-03</internalNodes>
          <leafValues>
            2.0670747756958008e-01 -8.2101978361606598e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 -5.3791096433997154e-04</internalNodes>
          <leafValues>
            2.5291001796722412e-01 -8.6709551513195038e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 6.5334632992744446e-02</internalNodes>
          <leafValues>
            3.8770891726016998e-02 -3.9648360013961792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -1.2213308364152908e-03</internalNodes>
          <leafValues>
            -3.7090566754341125e-01 4.0617585182189941e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 7.9670287668704987e-03</internalNodes>
          <leafValues>
            -1.2836112082004547e-01 1.2131661176681519e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -6.1138798482716084e-03</internalNodes>
          <leafValues>
            1.6337633132934570e-01 -1.0543793439865112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 2.0542615652084351e-01</internalNodes>
          <leafValues>
            -4.1460774838924408e-02 5.4192787408828735e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 7.5831064023077488e-03</internalNodes>
          <leafValues>
            -6.8920455873012543e-02 2.3352916538715363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 1.0018254816532135e-01</internalNodes>
          <leafValues>
            -3.5292800515890121e-02 4.7297406196594238e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -6.4238812774419785e-03</internalNodes>
          <leafValues>
            1.2632147967815399e-01 -1.5216179192066193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 1.0693650692701340e-02</internalNodes>
          <leafValues>
            -6.1080444604158401e-02 2.7525082230567932e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 9.5751602202653885e-03</internalNodes>
          <leafValues>
            -7.9444974660873413e-02 2.3184379935264587e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 2.3259720182977617e-04</internalNodes>
          <leafValues>
            8.7653122842311859e-02 -1.8636798858642578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -1.6106027760542929e-04</internalNodes>
          <leafValues>
            -2.1123011410236359e-01 1.0984944552183151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 7.7805221080780029e-02</internalNodes>
          <leafValues>
            2.7421446517109871e-02 -5.7089465856552124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -5.5793724954128265e-02</internalNodes>
          <leafValues>
            2.0957417786121368e-01 -8.8814258575439453e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 2.1890013886149973e-04</internalNodes>
          <leafValues>
            1.2733688950538635e-01 -1.3137130439281464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 2.9063555411994457e-03</internalNodes>
          <leafValues>
            -1.0745979100465775e-01 1.5982496738433838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -6.8553391611203551e-04</internalNodes>
          <leafValues>
            -2.7289327979087830e-01 5.3855486214160919e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 1.5219397027976811e-04</internalNodes>
          <leafValues>
            8.9851982891559601e-02 -2.0169505476951599e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -2.6428218930959702e-02</internalNodes>
          <leafValues>
            3.5217097401618958e-01 -4.7111138701438904e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 4.1580341756343842e-02</internalNodes>
          <leafValues>
            -3.4774936735630035e-02 4.3864539265632629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 -2.4508135393261909e-03</internalNodes>
          <leafValues>
            1.9366176426410675e-01 -8.2947283983230591e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 -9.7551971673965454e-02</internalNodes>
          <leafValues>
            2.2056613862514496e-01 -7.7156513929367065e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 -7.2210291400551796e-03</internalNodes>
          <leafValues>
            -3.5116386413574219e-01 4.9465544521808624e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 -6.6126575693488121e-03</internalNodes>
          <leafValues>
            1.8013274669647217e-01 -9.1262377798557281e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 4.0109422989189625e-03</internalNodes>
          <leafValues>
            3.9518307894468307e-02 -4.0396961569786072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 8.5702165961265564e-04</internalNodes>
          <leafValues>
            -1.1561765521764755e-01 1.4755801856517792e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 -4.3229360133409500e-02</internalNodes>
          <leafValues>
            -2.7880638837814331e-01 5.9120606631040573e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 3.2138871029019356e-03</internalNodes>
          <leafValues>
            -1.4099279046058655e-01 1.2860584259033203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 1.3211284764111042e-02</internalNodes>
          <leafValues>
            -1.1972385644912720e-01 1.4058014750480652e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 -2.5072749704122543e-03</internalNodes>
          <leafValues>
            1.1973228305578232e-01 -1.5753751993179321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 1.8253363668918610e-04</internalNodes>
          <leafValues>
            9.0986996889114380e-02 -1.6611647605895996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 -1.1723454808816314e-03</internalNodes>
          <leafValues>
            -3.1254366040229797e-01 5.1945630460977554e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 1.3577612116932869e-03</internalNodes>
          <leafValues>
            4.6407960355281830e-02 -3.3103266358375549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -1.4186913613229990e-03</internalNodes>
          <leafValues>
            1.2003359198570251e-01 -1.2515968084335327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 8.3185555413365364e-03</internalNodes>
          <leafValues>
            -7.5538344681262970e-02 2.1446532011032104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 5.4747015237808228e-02</internalNodes>
          <leafValues>
            2.4436200037598610e-02 -6.1353117227554321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 -1.3022471102885902e-04</internalNodes>
          <leafValues>
            -1.4903420209884644e-01 9.0617984533309937e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 1.0209736647084355e-03</internalNodes>
          <leafValues>
            -9.4868458807468414e-02 1.4602062106132507e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 5.1961831748485565e-02</internalNodes>
          <leafValues>
            2.8163183480501175e-02 -4.5288050174713135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 -5.1269628107547760e-02</internalNodes>
          <leafValues>
            -5.7180649042129517e-01 2.1093809977173805e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 2.8253735508769751e-03</internalNodes>
          <leafValues>
            -8.0062046647071838e-02 1.8240007758140564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -7.2442442178726196e-02</internalNodes>
          <leafValues>
            -6.8811929225921631e-01 2.0180240273475647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -1.3590199872851372e-02</internalNodes>
          <leafValues>
            2.4863441288471222e-01 -5.7567674666643143e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 1.5595404431223869e-02</internalNodes>
          <leafValues>
            -5.3137995302677155e-02 2.7774131298065186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 1.4424517285078764e-03</internalNodes>
          <leafValues>
            4.0497966110706329e-02 -3.6029210686683655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -4.3725013732910156e-02</internalNodes>
          <leafValues>
            -3.6533471941947937e-01 3.5984281450510025e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 -4.1303992271423340e-02</internalNodes>
          <leafValues>
            5.5617660284042358e-01 -2.6266064494848251e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 1.0579052381217480e-02</internalNodes>
          <leafValues>
            3.6365922540426254e-02 -3.8928994536399841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 -3.9421439170837402e-02</internalNodes>
          <leafValues>
            -4.9919199943542480e-01 2.3514091968536377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 1.6369255259633064e-02</internalNodes>
          <leafValues>
            2.1972559392452240e-02 -5.8116728067398071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 6.3016200438141823e-03</internalNodes>
          <leafValues>
            -7.0480972528457642e-02 2.1196781098842621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 7.9369125887751579e-03</internalNodes>
          <leafValues>
            3.6373604089021683e-02 -3.9516997337341309e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 8.0627767601981759e-04</internalNodes>
          <leafValues>
            -1.0825084149837494e-01 1.3292127847671509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 -3.4538353793323040e-03</internalNodes>
          <leafValues>
            1.0901385545730591e-01 -1.4012600481510162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 2.0262823090888560e-04</internalNodes>
          <leafValues>
            1.1502785235643387e-01 -1.5053731203079224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 -7.0206746459007263e-03</internalNodes>
          <leafValues>
            -2.3404607176780701e-01 5.8318443596363068e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -6.6716444492340088e-01</internalNodes>
          <leafValues>
            -8.6553329229354858e-01 1.4768935739994049e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -2.4999990127980709e-03</internalNodes>
          <leafValues>
            1.2529142200946808e-01 -1.1712847650051117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 2.0071327686309814e-02</internalNodes>
          <leafValues>
            5.1170419901609421e-02 -2.9329058527946472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 450 -1.1070236563682556e-02</internalNodes>
          <leafValues>
            3.0039569735527039e-01 -5.4589450359344482e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 1.9454224407672882e-01</internalNodes>
          <leafValues>
            -1.7065050080418587e-02 7.5387787818908691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 2.8983963420614600e-04</internalNodes>
          <leafValues>
            9.5379129052162170e-02 -1.6581264138221741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -1.0282480157911777e-02</internalNodes>
          <leafValues>
            2.0606148242950439e-01 -7.0988558232784271e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -1.6027177916839719e-03</internalNodes>
          <leafValues>
            2.8981119394302368e-01 -4.2668990790843964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -3.2147369347512722e-03</internalNodes>
          <leafValues>
            7.7792689204216003e-02 -1.8186630308628082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 1.6783554106950760e-02</internalNodes>
          <leafValues>
            2.4456355720758438e-02 -5.6830644607543945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 1.2813227949663997e-03</internalNodes>
          <leafValues>
            -7.1556091308593750e-02 1.9771634042263031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 2.5800731964409351e-03</internalNodes>
          <leafValues>
            3.8978442549705505e-02 -3.7051239609718323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 3.6752908490598202e-03</internalNodes>
          <leafValues>
            -7.7425636351108551e-02 1.7816366255283356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 8.8655419647693634e-02</internalNodes>
          <leafValues>
            2.2612961009144783e-02 -6.1190712451934814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 1.3544654939323664e-03</internalNodes>
          <leafValues>
            -8.1296622753143311e-02 1.6258418560028076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 4.4748629443347454e-03</internalNodes>
          <leafValues>
            6.1416704207658768e-02 -2.3357281088829041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 1.8836942035704851e-03</internalNodes>
          <leafValues>
            -1.0830354690551758e-01 1.2694545090198517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 -3.0756840715184808e-04</internalNodes>
          <leafValues>
            -1.8568669259548187e-01 7.8086629509925842e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 4.9404113087803125e-04</internalNodes>
          <leafValues>
            1.1204173415899277e-01 -1.1898864060640335e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -6.1258039204403758e-04</internalNodes>
          <leafValues>
            1.0895364731550217e-01 -1.2810771167278290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 1.7065498232841492e-01</internalNodes>
          <leafValues>
            1.9200403243303299e-02 -7.9188686609268188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 1.6307471320033073e-02</internalNodes>
          <leafValues>
            -4.8148013651371002e-02 2.7323734760284424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 -3.0683064833283424e-03</internalNodes>
          <leafValues>
            1.3470606505870819e-01 -1.0496175289154053e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 7.9091750085353851e-03</internalNodes>
          <leafValues>
            -9.6440225839614868e-02 1.3631989061832428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -5.2033957093954086e-02</internalNodes>
          <leafValues>
            -4.0253716707229614e-01 3.3703982830047607e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 2.4562004953622818e-02</internalNodes>
          <leafValues>
            2.3353217169642448e-02 -5.3616511821746826e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>96</maxWeakCount>
      <stageThreshold>-1.0611057309433818e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 472 2.6312499539926648e-04</internalNodes>
          <leafValues>
            1.3711702823638916e-01 -2.7056491374969482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 -6.2612015753984451e-03</internalNodes>
          <leafValues>
            2.4386677145957947e-01 -1.2870183587074280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -1.0303545743227005e-02</internalNodes>
          <leafValues>
            2.0497457683086395e-01 -1.4267513155937195e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 2.7062355075031519e-03</internalNodes>
          <leafValues>
            -2.4527984857559204e-01 1.0852823406457901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 5.3732726722955704e-02</internalNodes>
          <leafValues>
            -6.9806411862373352e-02 2.7888128161430359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 4.3974258005619049e-02</internalNodes>
          <leafValues>
            -6.4619623124599457e-02 4.6590012311935425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 -2.8467387892305851e-04</internalNodes>
          <leafValues>
            -1.9996163249015808e-01 1.9070397317409515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 -1.5039049088954926e-02</internalNodes>
          <leafValues>
            -4.3523347377777100e-01 2.4385642260313034e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 1.7530541867017746e-02</internalNodes>
          <leafValues>
            6.9201201200485229e-02 -3.3833298087120056e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -1.1718664318323135e-03</internalNodes>
          <leafValues>
            1.4796385169029236e-01 -1.2190753221511841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -6.2638223171234131e-03</internalNodes>
          <leafValues>
            2.3235473036766052e-01 -6.6506356000900269e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 3.8585737347602844e-03</internalNodes>
          <leafValues>
            -1.2884716689586639e-01 2.2107954323291779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 1.2213216722011566e-01</internalNodes>
          <leafValues>
            -3.4418284893035889e-02 5.6693679094314575e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -2.2847130894660950e-03</internalNodes>
          <leafValues>
            1.6934549808502197e-01 -1.0458192229270935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 -9.6823612693697214e-04</internalNodes>
          <leafValues>
            -2.5942814350128174e-01 6.2733568251132965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 6.2814624980092049e-03</internalNodes>
          <leafValues>
            -1.3436064124107361e-01 1.4353209733963013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 2.1161530166864395e-03</internalNodes>
          <leafValues>
            3.6342747509479523e-02 -5.7364571094512939e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 -1.2962607434019446e-03</internalNodes>
          <leafValues>
            1.2552990019321442e-01 -1.4470678567886353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -6.9740563631057739e-03</internalNodes>
          <leafValues>
            2.2444704174995422e-01 -8.2130864262580872e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 1.4054421335458755e-03</internalNodes>
          <leafValues>
            -8.9809887111186981e-02 2.1666026115417480e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 3.0464062001556158e-04</internalNodes>
          <leafValues>
            8.7150543928146362e-02 -2.1612697839736938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 -1.4020720124244690e-01</internalNodes>
          <leafValues>
            3.0831307172775269e-01 -5.4209481924772263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 -6.5965694375336170e-03</internalNodes>
          <leafValues>
            1.4573933184146881e-01 -1.4253188669681549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -4.8503307625651360e-03</internalNodes>
          <leafValues>
            -3.4519556164741516e-01 5.3254209458827972e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 -2.8258534148335457e-03</internalNodes>
          <leafValues>
            -3.7431737780570984e-01 3.9268594235181808e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 3.5351788997650146e-01</internalNodes>
          <leafValues>
            -3.8564711809158325e-02 4.3248933553695679e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 -3.4150644205510616e-04</internalNodes>
          <leafValues>
            -2.0269833505153656e-01 9.3373589217662811e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -2.1533633116632700e-03</internalNodes>
          <leafValues>
            3.3927029371261597e-01 -4.4841792434453964e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -1.9342652522027493e-03</internalNodes>
          <leafValues>
            2.1234560012817383e-01 -7.1600861847400665e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 -4.6827995777130127e-01</internalNodes>
          <leafValues>
            5.8515161275863647e-01 -3.4073922783136368e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 3.4079458564519882e-02</internalNodes>
          <leafValues>
            3.4348603338003159e-02 -5.4437023401260376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 1.3148812577128410e-03</internalNodes>
          <leafValues>
            -5.6013941764831543e-02 2.9186755418777466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 2.6726471260190010e-03</internalNodes>
          <leafValues>
            2.2445024922490120e-02 -7.0784044265747070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 1.7519537359476089e-02</internalNodes>
          <leafValues>
            2.9837092384696007e-02 -4.4649082422256470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -3.8002105429768562e-04</internalNodes>
          <leafValues>
            -2.0367968082427979e-01 7.0395298302173615e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 1.0743407532572746e-02</internalNodes>
          <leafValues>
            -8.6307547986507416e-02 1.8924474716186523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -6.4489180222153664e-03</internalNodes>
          <leafValues>
            1.7341350018978119e-01 -1.2122718244791031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -2.3473557084798813e-03</internalNodes>
          <leafValues>
            1.1895262449979782e-01 -1.2784504890441895e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 8.2408189773559570e-03</internalNodes>
          <leafValues>
            3.3457700163125992e-02 -4.3341943621635437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 7.2720199823379517e-03</internalNodes>
          <leafValues>
            -8.0293245613574982e-02 1.8823689222335815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 2.2607583552598953e-02</internalNodes>
          <leafValues>
            -3.5184007138013840e-02 3.7207040190696716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -6.6107898950576782e-02</internalNodes>
          <leafValues>
            -4.6738609671592712e-01 3.4953370690345764e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 -1.0832910425961018e-02</internalNodes>
          <leafValues>
            2.1761693060398102e-01 -7.4009582400321960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 -1.1460095411166549e-03</internalNodes>
          <leafValues>
            1.3926739990711212e-01 -1.0742833465337753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 5.5956290452741086e-05</internalNodes>
          <leafValues>
            1.0741981863975525e-01 -1.5862138569355011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 -2.8005838394165039e-03</internalNodes>
          <leafValues>
            4.0630814433097839e-01 -3.9244141429662704e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -2.4257937911897898e-04</internalNodes>
          <leafValues>
            -1.7363396286964417e-01 8.7244637310504913e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -8.3085767924785614e-02</internalNodes>
          <leafValues>
            -5.8829391002655029e-01 2.3521099239587784e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 3.1031309626996517e-03</internalNodes>
          <leafValues>
            -5.3121052682399750e-02 2.7347576618194580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 2.8429361991584301e-03</internalNodes>
          <leafValues>
            -8.0558627843856812e-02 1.8651694059371948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 -8.6374739184975624e-03</internalNodes>
          <leafValues>
            -7.2515904903411865e-01 1.7937852069735527e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 3.3377599716186523e-01</internalNodes>
          <leafValues>
            -3.0145443975925446e-02 4.8243099451065063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 6.4197421073913574e-02</internalNodes>
          <leafValues>
            2.9931772500276566e-02 -4.5749148726463318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -5.6104809045791626e-02</internalNodes>
          <leafValues>
            -8.7819176912307739e-01 1.2718667276203632e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -1.0543858632445335e-02</internalNodes>
          <leafValues>
            2.6311939954757690e-01 -5.8659140020608902e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 2.4341710377484560e-03</internalNodes>
          <leafValues>
            -1.1439392715692520e-01 1.2528701126575470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 519 -1.3410588144324720e-04</internalNodes>
          <leafValues>
            -1.5783111751079559e-01 9.5622390508651733e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 -2.6060200980282389e-05</internalNodes>
          <leafValues>
            -1.3652819395065308e-01 1.0532817989587784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 4.6413931995630264e-03</internalNodes>
          <leafValues>
            -8.0167211592197418e-02 1.7752724885940552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 2.6485795155167580e-02</internalNodes>
          <leafValues>
            3.1141120940446854e-02 -5.0440472364425659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 2.6313040871173143e-03</internalNodes>
          <leafValues>
            -7.7957667410373688e-02 1.7868065834045410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -1.0438365861773491e-03</internalNodes>
          <leafValues>
            1.7642669379711151e-01 -7.4225433170795441e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 1.0089797433465719e-03</internalNodes>
          <leafValues>
            4.2444992810487747e-02 -3.2566538453102112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -2.1122074685990810e-03</internalNodes>
          <leafValues>
            1.3220500946044922e-01 -9.3086168169975281e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 8.0134514719247818e-03</internalNodes>
          <leafValues>
            -5.8553099632263184e-02 2.4364510178565979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 1.0485956445336342e-02</internalNodes>
          <leafValues>
            -6.2185820192098618e-02 2.0479343831539154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 -1.2233466841280460e-03</internalNodes>
          <leafValues>
            1.4381286501884460e-01 -9.3283012509346008e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 -2.7951325755566359e-03</internalNodes>
          <leafValues>
            -6.1018848419189453e-01 2.2012129426002502e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 4.2413426563143730e-03</internalNodes>
          <leafValues>
            -1.8488386273384094e-01 6.9878950715065002e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 5.8631057618185878e-04</internalNodes>
          <leafValues>
            7.5233772397041321e-02 -1.8426170945167542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -2.1657340403180569e-04</internalNodes>
          <leafValues>
            -1.6162487864494324e-01 8.1397458910942078e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 2.0734111312776804e-03</internalNodes>
          <leafValues>
            -1.1294985562562943e-01 1.3003796339035034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 4.0044926106929779e-02</internalNodes>
          <leafValues>
            -4.9421243369579315e-02 2.6661983132362366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 3.3512571826577187e-03</internalNodes>
          <leafValues>
            3.3006068319082260e-02 -4.3934413790702820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 -3.5437033511698246e-03</internalNodes>
          <leafValues>
            1.5640880167484283e-01 -8.4596544504165649e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 -3.7421588785946369e-03</internalNodes>
          <leafValues>
            7.0902369916439056e-02 -1.8587747216224670e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 -1.3899267651140690e-03</internalNodes>
          <leafValues>
            1.6601981222629547e-01 -7.8825950622558594e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -1.1787368357181549e-01</internalNodes>
          <leafValues>
            5.2340078353881836e-01 -2.4272432550787926e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -6.5002426505088806e-02</internalNodes>
          <leafValues>
            -7.3815762996673584e-01 2.1087137982249260e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 1.8891890347003937e-01</internalNodes>
          <leafValues>
            -2.2185025736689568e-02 7.1078878641128540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 -2.0100141409784555e-04</internalNodes>
          <leafValues>
            -1.6469639539718628e-01 8.8211789727210999e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 1.7353391740471125e-03</internalNodes>
          <leafValues>
            -7.3064438998699188e-02 1.7635102570056915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -7.7673548366874456e-04</internalNodes>
          <leafValues>
            -3.5296452045440674e-01 3.6507148295640945e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 7.8438818454742432e-03</internalNodes>
          <leafValues>
            3.4225288778543472e-02 -3.5895043611526489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -2.5037755258381367e-03</internalNodes>
          <leafValues>
            1.3188590109348297e-01 -9.3821033835411072e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 2.0795626915059984e-04</internalNodes>
          <leafValues>
            1.0310147702693939e-01 -1.5209163725376129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -1.2835192028433084e-03</internalNodes>
          <leafValues>
            1.3306665420532227e-01 -1.0544830560684204e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 6.7867793142795563e-02</internalNodes>
          <leafValues>
            -2.3539869114756584e-02 5.2144628763198853e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -4.4916756451129913e-03</internalNodes>
          <leafValues>
            -6.6932803392410278e-01 2.3200118914246559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 -6.2203109264373779e-03</internalNodes>
          <leafValues>
            1.7586162686347961e-01 -7.3440216481685638e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 -3.0232083797454834e-01</internalNodes>
          <leafValues>
            5.4397994279861450e-01 -2.2148977965116501e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 -3.1139696016907692e-02</internalNodes>
          <leafValues>
            4.9666586518287659e-01 -2.2870153188705444e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -9.2866607010364532e-03</internalNodes>
          <leafValues>
            -1.8569986522197723e-01 6.7033447325229645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 5.7911924086511135e-03</internalNodes>
          <leafValues>
            -8.8848106563091278e-02 1.4294746518135071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 3.7454329431056976e-03</internalNodes>
          <leafValues>
            -1.1850304901599884e-01 1.1979909241199493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -6.4925304614007473e-03</internalNodes>
          <leafValues>
            -1.9073595106601715e-01 7.4040152132511139e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1358431894332170e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 555 -4.8489989712834358e-03</internalNodes>
          <leafValues>
            1.9435104727745056e-01 -1.9101123511791229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -1.6042493283748627e-02</internalNodes>
          <leafValues>
            2.3423145711421967e-01 -1.1608582735061646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -5.6706396862864494e-03</internalNodes>
          <leafValues>
            1.9601839780807495e-01 -1.2825816869735718e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 1.2194213271141052e-01</internalNodes>
          <leafValues>
            -1.0335709899663925e-01 3.9520436525344849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -9.9757127463817596e-03</internalNodes>
          <leafValues>
            1.4377760887145996e-01 -2.0486670732498169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 9.8864384926855564e-04</internalNodes>
          <leafValues>
            6.4684994518756866e-02 -3.2225856184959412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 -1.3280150596983731e-04</internalNodes>
          <leafValues>
            -1.8150001764297485e-01 1.1127615720033646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 3.3990986645221710e-02</internalNodes>
          <leafValues>
            -4.9202818423509598e-02 3.9952433109283447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 -3.6418455420061946e-04</internalNodes>
          <leafValues>
            -1.9438543915748596e-01 1.0145336389541626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -1.8067404162138700e-03</internalNodes>
          <leafValues>
            2.9595980048179626e-01 -5.9497527778148651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 4.1282758116722107e-02</internalNodes>
          <leafValues>
            5.9154726564884186e-02 -3.1355702877044678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -3.3746552653610706e-03</internalNodes>
          <leafValues>
            1.3747668266296387e-01 -1.0725565999746323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 6.7911576479673386e-03</internalNodes>
          <leafValues>
            -8.7226361036300659e-02 2.5007057189941406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 1.4636875130236149e-03</internalNodes>
          <leafValues>
            -5.1283609122037888e-02 2.8155142068862915e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 -2.6824823580682278e-03</internalNodes>
          <leafValues>
            3.9091110229492188e-01 -3.9643011987209320e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 9.3898642808198929e-03</internalNodes>
          <leafValues>
            5.4870117455720901e-02 -2.7867713570594788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -5.2865403704345226e-03</internalNodes>
          <leafValues>
            -1.9298127293586731e-01 8.5750170052051544e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -2.3335877805948257e-02</internalNodes>
          <leafValues>
            4.2319673299789429e-01 -2.7429195120930672e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 3.9638765156269073e-03</internalNodes>
          <leafValues>
            5.2341885864734650e-02 -2.7789816260337830e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 1.0968548059463501e-01</internalNodes>
          <leafValues>
            -4.4491592794656754e-02 3.3847805857658386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 -9.9926833063364029e-03</internalNodes>
          <leafValues>
            1.8447445333003998e-01 -1.0956137627363205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 1.9271760247647762e-03</internalNodes>
          <leafValues>
            2.9162738472223282e-02 -4.4470277428627014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 -1.4157181140035391e-03</internalNodes>
          <leafValues>
            1.0045984387397766e-01 -1.3732874393463135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 2.8319098055362701e-04</internalNodes>
          <leafValues>
            1.1419937014579773e-01 -1.2883754074573517e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 5.0509133143350482e-04</internalNodes>
          <leafValues>
            -1.2648820877075195e-01 1.4856560528278351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -6.9234399124979973e-03</internalNodes>
          <leafValues>
            2.3912851512432098e-01 -6.9577395915985107e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 -7.4900658801198006e-03</internalNodes>
          <leafValues>
            2.1217386424541473e-01 -7.2023585438728333e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -1.7663696780800819e-04</internalNodes>
          <leafValues>
            -1.5717548131942749e-01 8.9211545884609222e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 9.5556154847145081e-03</internalNodes>
          <leafValues>
            1.8956940621137619e-02 -6.6446590423583984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -2.2771526128053665e-03</internalNodes>
          <leafValues>
            9.3008108437061310e-02 -1.4895199239253998e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 8.5854701697826385e-02</internalNodes>
          <leafValues>
            -1.0062424093484879e-01 1.6291311383247375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 4.4473055750131607e-03</internalNodes>
          <leafValues>
            -2.1583265066146851e-01 7.8024648129940033e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 5.6279776617884636e-04</internalNodes>
          <leafValues>
            -7.3558107018470764e-02 1.9199427962303162e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -1.3024004176259041e-02</internalNodes>
          <leafValues>
            2.2670373320579529e-01 -6.4811430871486664e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -8.6497690062969923e-04</internalNodes>
          <leafValues>
            -3.3299323916435242e-01 4.2899657040834427e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 -2.6911376044154167e-03</internalNodes>
          <leafValues>
            2.0045600831508636e-01 -7.3117412626743317e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 -5.9876441955566406e-03</internalNodes>
          <leafValues>
            8.1479638814926147e-02 -1.8413865566253662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -2.2368721663951874e-02</internalNodes>
          <leafValues>
            -3.1858968734741211e-01 4.3048910796642303e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -5.1163425669074059e-03</internalNodes>
          <leafValues>
            1.2045908719301224e-01 -1.1210568994283676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 1.0312424972653389e-02</internalNodes>
          <leafValues>
            -6.9246627390384674e-02 2.0633517205715179e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 1.1214804835617542e-03</internalNodes>
          <leafValues>
            -7.4915789067745209e-02 1.9605925679206848e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 -7.7198463259264827e-04</internalNodes>
          <leafValues>
            -3.9936736226081848e-01 3.5106182098388672e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 2.1489012241363525e-01</internalNodes>
          <leafValues>
            -4.3943904340267181e-02 3.0957689881324768e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -1.8864369392395020e-01</internalNodes>
          <leafValues>
            -3.4891223907470703e-01 3.7113841623067856e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 3.4733965992927551e-02</internalNodes>
          <leafValues>
            3.4735251218080521e-02 -3.4444147348403931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 1.1854546610265970e-03</internalNodes>
          <leafValues>
            3.6566302180290222e-02 -3.3134844899177551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 5.6788168149068952e-04</internalNodes>
          <leafValues>
            -8.3154067397117615e-02 1.4190211892127991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 2.7155890129506588e-03</internalNodes>
          <leafValues>
            5.2497956901788712e-02 -2.8478530049324036e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 -7.2371423244476318e-02</internalNodes>
          <leafValues>
            -6.1079818010330200e-01 1.8969545140862465e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 -3.0285855755209923e-03</internalNodes>
          <leafValues>
            1.3357292115688324e-01 -9.0561002492904663e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 591 5.4326608777046204e-02</internalNodes>
          <leafValues>
            -1.7218086868524551e-02 7.5843858718872070e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 1.4966577291488647e-03</internalNodes>
          <leafValues>
            -6.6667735576629639e-02 1.7435054481029510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 3.9402623660862446e-03</internalNodes>
          <leafValues>
            -6.7058585584163666e-02 1.8443155288696289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 1.4643237227573991e-04</internalNodes>
          <leafValues>
            7.9681158065795898e-02 -1.7524471879005432e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 1.2600792106240988e-03</internalNodes>
          <leafValues>
            -1.0287286341190338e-01 1.1742191016674042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 1.7319666221737862e-04</internalNodes>
          <leafValues>
            1.2915520370006561e-01 -1.7942495644092560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 1.1994409374892712e-02</internalNodes>
          <leafValues>
            -5.5263541638851166e-02 2.3315013945102692e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -1.0859431698918343e-02</internalNodes>
          <leafValues>
            -2.9361289739608765e-01 4.8789914697408676e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 1.8309911247342825e-03</internalNodes>
          <leafValues>
            -6.9754391908645630e-02 2.0508183538913727e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 9.3419628683477640e-05</internalNodes>
          <leafValues>
            -1.0940185189247131e-01 1.2433543801307678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 2.8036430478096008e-02</internalNodes>
          <leafValues>
            -3.8732189685106277e-02 3.2209718227386475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.9349444482941180e-04</internalNodes>
          <leafValues>
            -1.3971337676048279e-01 8.9164130389690399e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -7.7237514778971672e-03</internalNodes>
          <leafValues>
            1.8056751787662506e-01 -7.4977613985538483e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 1.0170614346861839e-02</internalNodes>
          <leafValues>
            2.3111391812562943e-02 -5.5099362134933472e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 6.9283915217965841e-04</internalNodes>
          <leafValues>
            -1.1022542417049408e-01 1.2538088858127594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 1.2840659357607365e-02</internalNodes>
          <leafValues>
            -9.3154720962047577e-02 1.6235032677650452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 4.8762813210487366e-02</internalNodes>
          <leafValues>
            3.5243161022663116e-02 -4.0541315078735352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 3.8573758210986853e-03</internalNodes>
          <leafValues>
            -7.6882086694240570e-02 1.8477787077426910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 -2.3475594818592072e-02</internalNodes>
          <leafValues>
            3.0967402458190918e-01 -4.1495077311992645e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 7.5173412915319204e-04</internalNodes>
          <leafValues>
            4.8937276005744934e-02 -2.6644706726074219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -5.4384151007980108e-04</internalNodes>
          <leafValues>
            -2.6837408542633057e-01 7.3519207537174225e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 -3.4335486590862274e-02</internalNodes>
          <leafValues>
            3.5530728101730347e-01 -3.6293521523475647e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 9.9991285242140293e-04</internalNodes>
          <leafValues>
            -8.1968158483505249e-02 1.4150236546993256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 -4.8468564637005329e-03</internalNodes>
          <leafValues>
            -3.9416420459747314e-01 3.0617013573646545e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 4.7471940517425537e-02</internalNodes>
          <leafValues>
            1.2565089389681816e-02 -8.7314653396606445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 1.9509155303239822e-02</internalNodes>
          <leafValues>
            1.6829127445816994e-02 -6.1510616540908813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 -8.8962307199835777e-03</internalNodes>
          <leafValues>
            -7.5984883308410645e-01 1.2541534379124641e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -6.6079787909984589e-02</internalNodes>
          <leafValues>
            -7.0659810304641724e-01 1.3421267271041870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 2.2422835230827332e-02</internalNodes>
          <leafValues>
            9.7930058836936951e-02 -1.2581615149974823e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 -5.4177936166524887e-02</internalNodes>
          <leafValues>
            -3.4739598631858826e-01 3.8705736398696899e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 8.7844178779050708e-04</internalNodes>
          <leafValues>
            -7.3147706687450409e-02 1.8820096552371979e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 5.3552198223769665e-03</internalNodes>
          <leafValues>
            2.7101553976535797e-02 -4.3041753768920898e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 -1.6711410135030746e-02</internalNodes>
          <leafValues>
            -3.1979188323020935e-01 3.7072293460369110e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 -2.4609926342964172e-01</internalNodes>
          <leafValues>
            2.9919439554214478e-01 -4.6812411397695541e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 -1.8465159228071570e-03</internalNodes>
          <leafValues>
            1.7090675234794617e-01 -8.4743559360504150e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -5.8455835096538067e-04</internalNodes>
          <leafValues>
            -2.3101463913917542e-01 5.3470306098461151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -7.0855200290679932e-02</internalNodes>
          <leafValues>
            -2.4890880286693573e-01 4.5870207250118256e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 3.8134069181978703e-03</internalNodes>
          <leafValues>
            -8.6306706070899963e-02 1.4782673120498657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -3.4446627832949162e-03</internalNodes>
          <leafValues>
            -2.3995327949523926e-01 5.1729664206504822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 1.4843563549220562e-03</internalNodes>
          <leafValues>
            -7.0389173924922943e-02 1.8513919413089752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 -1.4836031477898359e-03</internalNodes>
          <leafValues>
            8.7471723556518555e-02 -1.4814153313636780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 8.8244363665580750e-02</internalNodes>
          <leafValues>
            2.0811896771192551e-02 -6.3256537914276123e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 2.5577683118171990e-04</internalNodes>
          <leafValues>
            7.5930215418338776e-02 -1.6633643209934235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 6.0574058443307877e-03</internalNodes>
          <leafValues>
            -1.2110968679189682e-01 1.0801824182271957e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.1667108628898859e-03</internalNodes>
          <leafValues>
            1.1435265839099884e-01 -1.3146235048770905e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -3.2921717502176762e-04</internalNodes>
          <leafValues>
            -1.8536399304866791e-01 6.9547303020954132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 8.0206664279103279e-03</internalNodes>
          <leafValues>
            1.9023232161998749e-02 -5.6584560871124268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 2.6661220472306013e-03</internalNodes>
          <leafValues>
            -7.4505515396595001e-02 1.6560314595699310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -2.6683886535465717e-03</internalNodes>
          <leafValues>
            1.5860678255558014e-01 -9.9125392735004425e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 -1.5178799629211426e-01</internalNodes>
          <leafValues>
            -4.6541571617126465e-01 2.8140146285295486e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0627084085717797e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 632 -6.6837063059210777e-03</internalNodes>
          <leafValues>
            2.1232368052005768e-01 -1.7301875352859497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -2.4491187185049057e-02</internalNodes>
          <leafValues>
            2.3279774188995361e-01 -1.0520375519990921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 2.5363406166434288e-03</internalNodes>
          <leafValues>
            -1.3688763976097107e-01 1.6470929980278015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 5.1235998980700970e-03</internalNodes>
          <leafValues>
            -1.0672892630100250e-01 2.0228552818298340e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 7.2418351192027330e-04</internalNodes>
          <leafValues>
            7.4716679751873016e-02 -3.1366446614265442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -3.4427801147103310e-03</internalNodes>
          <leafValues>
            1.2368731200695038e-01 -1.2879516184329987e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 -2.6188502088189125e-03</internalNodes>
          <leafValues>
            1.6012133657932281e-01 -1.1335897445678711e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 1.6521026194095612e-01</internalNodes>
          <leafValues>
            -2.8103232383728027e-02 3.8181042671203613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -5.8443602174520493e-03</internalNodes>
          <leafValues>
            1.5072450041770935e-01 -1.2540207803249359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 2.2483537904918194e-03</internalNodes>
          <leafValues>
            5.4271791130304337e-02 -2.4718976020812988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -2.7038790285587311e-02</internalNodes>
          <leafValues>
            4.3424832820892334e-01 -2.2116728127002716e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 4.3436558917164803e-03</internalNodes>
          <leafValues>
            -6.0708954930305481e-02 2.4345283210277557e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 2.7255022432655096e-03</internalNodes>
          <leafValues>
            -7.5734168291091919e-02 2.2949506342411041e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 3.1442872714251280e-03</internalNodes>
          <leafValues>
            3.0195249244570732e-02 -4.4280871748924255e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 5.2548050880432129e-03</internalNodes>
          <leafValues>
            -7.9657569527626038e-02 1.5873710811138153e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 -2.2110778838396072e-02</internalNodes>
          <leafValues>
            2.1066063642501831e-01 -8.4553226828575134e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 -3.9856140501797199e-03</internalNodes>
          <leafValues>
            1.3334114849567413e-01 -1.1470114439725876e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 -1.3498568907380104e-02</internalNodes>
          <leafValues>
            -3.2016271352767944e-01 4.7913588583469391e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 -8.8950461940839887e-04</internalNodes>
          <leafValues>
            -3.2624134421348572e-01 4.1655883193016052e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 1.3914244249463081e-02</internalNodes>
          <leafValues>
            -5.2546475082635880e-02 2.6774930953979492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 1.7544784350320697e-03</internalNodes>
          <leafValues>
            -1.0599109530448914e-01 1.4305110275745392e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -1.8053669482469559e-02</internalNodes>
          <leafValues>
            2.7607560157775879e-01 -4.8340529203414917e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 7.4706645682454109e-03</internalNodes>
          <leafValues>
            2.0406365394592285e-02 -6.7219126224517822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 -2.0779226906597614e-04</internalNodes>
          <leafValues>
            -1.6045463085174561e-01 7.6697871088981628e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -7.3921476723626256e-04</internalNodes>
          <leafValues>
            -2.4141177535057068e-01 5.3726576268672943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -1.0099846869707108e-02</internalNodes>
          <leafValues>
            2.1723237633705139e-01 -6.2418304383754730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 -6.0451063327491283e-03</internalNodes>
          <leafValues>
            1.8080890178680420e-01 -7.2723351418972015e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 -5.6042466312646866e-03</internalNodes>
          <leafValues>
            9.7751118242740631e-02 -1.4918687939643860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 6.8743975134566426e-04</internalNodes>
          <leafValues>
            4.4468779116868973e-02 -2.7818417549133301e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -2.4001783458516002e-04</internalNodes>
          <leafValues>
            -2.1321801841259003e-01 8.9450091123580933e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -3.2929264008998871e-02</internalNodes>
          <leafValues>
            4.1158607602119446e-01 -3.2484173774719238e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 5.1525577902793884e-02</internalNodes>
          <leafValues>
            3.2242715358734131e-02 -4.3261441588401794e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 3.2981226686388254e-03</internalNodes>
          <leafValues>
            -7.9524911940097809e-02 1.5967547893524170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 3.4847632050514221e-03</internalNodes>
          <leafValues>
            -7.4601776897907257e-02 1.7003802955150604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 1.1553714284673333e-03</internalNodes>
          <leafValues>
            -9.9053248763084412e-02 1.4788433909416199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 1.2331545585766435e-03</internalNodes>
          <leafValues>
            3.6506075412034988e-02 -3.6684501171112061e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 1.2084858119487762e-01</internalNodes>
          <leafValues>
            -2.3220229893922806e-02 6.0794562101364136e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 1.4213260146789253e-04</internalNodes>
          <leafValues>
            -9.9317163228988647e-02 1.2516601383686066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -1.5420878306031227e-02</internalNodes>
          <leafValues>
            2.4593132734298706e-01 -5.1257699728012085e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 7.4566910043358803e-03</internalNodes>
          <leafValues>
            2.0909095183014870e-02 -6.2377250194549561e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 8.2292715087532997e-03</internalNodes>
          <leafValues>
            -6.0454837977886200e-02 2.1770714223384857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 6.8162046372890472e-02</internalNodes>
          <leafValues>
            1.9402682781219482e-02 -6.2040692567825317e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -2.3498460650444031e-03</internalNodes>
          <leafValues>
            -4.9318668246269226e-01 2.2682607173919678e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 1.8834911752492189e-03</internalNodes>
          <leafValues>
            -9.6919335424900055e-02 1.2739309668540955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 -2.3972475901246071e-04</internalNodes>
          <leafValues>
            -1.6006842255592346e-01 7.6493509113788605e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 6.0018710792064667e-02</internalNodes>
          <leafValues>
            -5.0130736082792282e-02 2.5080293416976929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.0520750656723976e-03</internalNodes>
          <leafValues>
            -4.3161818385124207e-01 2.7634054422378540e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 2.1171327680349350e-03</internalNodes>
          <leafValues>
            -4.3264359235763550e-02 2.7891477942466736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 -3.5821150522679090e-03</internalNodes>
          <leafValues>
            1.2457554042339325e-01 -9.7701251506805420e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 6.6241033375263214e-02</internalNodes>
          <leafValues>
            2.3620028048753738e-02 -4.7321480512619019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 -1.6164798289537430e-02</internalNodes>
          <leafValues>
            -7.8812980651855469e-01 1.3829198665916920e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 1.8238289281725883e-02</internalNodes>
          <leafValues>
            -2.7673071250319481e-02 4.8276492953300476e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 2.9180940240621567e-02</internalNodes>
          <leafValues>
            2.3675767704844475e-02 -5.1975888013839722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 3.9933804422616959e-02</internalNodes>
          <leafValues>
            6.0299143195152283e-02 -1.8811726570129395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 1.6967038391157985e-04</internalNodes>
          <leafValues>
            9.2072218656539917e-02 -1.1909511685371399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 1.9368116045370698e-03</internalNodes>
          <leafValues>
            -1.2388895452022552e-01 1.2176714837551117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 -9.3299858272075653e-03</internalNodes>
          <leafValues>
            1.8240311741828918e-01 -7.2170771658420563e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 1.3595446944236755e-04</internalNodes>
          <leafValues>
            8.3898238837718964e-02 -1.3306203484535217e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 2.0794172305613756e-03</internalNodes>
          <leafValues>
            -7.4144683778285980e-02 1.5407428145408630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 680 -7.8894775360822678e-03</internalNodes>
          <leafValues>
            1.8066701292991638e-01 -7.9517632722854614e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -3.6283599911257625e-04</internalNodes>
          <leafValues>
            -2.3604694008827209e-01 5.2020601928234100e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -2.6667066849768162e-03</internalNodes>
          <leafValues>
            1.1171746253967285e-01 -1.0236734896898270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 1.2217301409691572e-03</internalNodes>
          <leafValues>
            -1.2869444489479065e-01 8.6607858538627625e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 1.4374932646751404e-01</internalNodes>
          <leafValues>
            -6.7817740142345428e-02 2.1688178181648254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -6.7742140963673592e-03</internalNodes>
          <leafValues>
            1.2780268490314484e-01 -8.4848925471305847e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 1.1488671600818634e-01</internalNodes>
          <leafValues>
            -3.3032100647687912e-02 3.3431059122085571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 2.3294427592190914e-05</internalNodes>
          <leafValues>
            1.0549236088991165e-01 -1.0830511897802353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 5.7908310554921627e-04</internalNodes>
          <leafValues>
            -8.6695805191993713e-02 1.2987999618053436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 -1.9941646605730057e-03</internalNodes>
          <leafValues>
            1.1324481666088104e-01 -1.0320081561803818e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 1.2390616536140442e-01</internalNodes>
          <leafValues>
            2.6372572407126427e-02 -4.2570292949676514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 3.4762449562549591e-02</internalNodes>
          <leafValues>
            2.4035150185227394e-02 -4.2289069294929504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 2.2567072883248329e-03</internalNodes>
          <leafValues>
            -3.9725869894027710e-02 2.8193882107734680e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 -1.7235919367522001e-03</internalNodes>
          <leafValues>
            -4.9866214394569397e-01 2.3769969120621681e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 7.1888475213199854e-04</internalNodes>
          <leafValues>
            -8.3546832203865051e-02 1.3174968957901001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 1.0078439489006996e-02</internalNodes>
          <leafValues>
            3.6750700324773788e-02 -3.0755609273910522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -1.8491871654987335e-02</internalNodes>
          <leafValues>
            -5.3170293569564819e-01 1.9333180040121078e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 -4.4293832033872604e-03</internalNodes>
          <leafValues>
            1.9205272197723389e-01 -6.1436716467142105e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 7.1984180249273777e-04</internalNodes>
          <leafValues>
            6.9512069225311279e-02 -1.6811239719390869e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 1.1425167322158813e-02</internalNodes>
          <leafValues>
            8.3541631698608398e-02 -1.4187100529670715e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 -2.2939831018447876e-02</internalNodes>
          <leafValues>
            -5.7001793384552002e-01 2.2312717512249947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 1.7088836466427892e-04</internalNodes>
          <leafValues>
            7.7885888516902924e-02 -1.4467495679855347e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 1.4599075540900230e-02</internalNodes>
          <leafValues>
            -2.9777150601148605e-02 3.7229880690574646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 -2.2231708862818778e-04</internalNodes>
          <leafValues>
            -1.4942176640033722e-01 7.6617054641246796e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 9.9982856772840023e-04</internalNodes>
          <leafValues>
            -6.1913620680570602e-02 1.8596394360065460e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -7.8595671802759171e-03</internalNodes>
          <leafValues>
            -5.8144921064376831e-01 1.8936702981591225e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -3.6697331815958023e-02</internalNodes>
          <leafValues>
            -4.3699407577514648e-01 2.1611878648400307e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 -4.0361806750297546e-03</internalNodes>
          <leafValues>
            1.5842194855213165e-01 -7.1622706949710846e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 2.3672878742218018e-03</internalNodes>
          <leafValues>
            -6.9110304117202759e-02 1.6820283234119415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 2.4111759848892689e-03</internalNodes>
          <leafValues>
            -1.5653270483016968e-01 7.3522135615348816e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 2.5333095341920853e-02</internalNodes>
          <leafValues>
            -4.8754394054412842e-02 2.5698113441467285e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 -1.0574362240731716e-02</internalNodes>
          <leafValues>
            -4.4348496198654175e-01 2.8891259804368019e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 -3.5746262874454260e-03</internalNodes>
          <leafValues>
            -4.6306464076042175e-01 2.3172279819846153e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 -4.4217944378033280e-04</internalNodes>
          <leafValues>
            1.5527486801147461e-01 -7.0515558123588562e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 6.2022996135056019e-03</internalNodes>
          <leafValues>
            2.3971350863575935e-02 -5.3347003459930420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 -2.2627557627856731e-03</internalNodes>
          <leafValues>
            1.3266824185848236e-01 -8.0750964581966400e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 3.2175648957490921e-02</internalNodes>
          <leafValues>
            -1.8087038770318031e-02 5.7813435792922974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 9.8196510225534439e-04</internalNodes>
          <leafValues>
            4.5764777809381485e-02 -2.4334070086479187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 -9.6565915737301111e-04</internalNodes>
          <leafValues>
            1.3197216391563416e-01 -8.6131870746612549e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 3.2760515809059143e-02</internalNodes>
          <leafValues>
            5.4287474602460861e-02 -1.9691357016563416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 1.7419755458831787e-01</internalNodes>
          <leafValues>
            -2.0069014281034470e-02 5.8736455440521240e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1570724069606513e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 717 3.0194525606930256e-03</internalNodes>
          <leafValues>
            -1.6561314463615417e-01 1.8476727604866028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 -4.5309305191040039e-02</internalNodes>
          <leafValues>
            1.9387985765933990e-01 -1.4093536138534546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -3.3307881094515324e-03</internalNodes>
          <leafValues>
            1.4482937753200531e-01 -1.4946308732032776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 -5.6657977402210236e-02</internalNodes>
          <leafValues>
            3.6829122900962830e-01 -9.9832601845264435e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 6.5410897135734558e-02</internalNodes>
          <leafValues>
            -5.1944598555564880e-02 2.6047897338867188e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 -3.8699045777320862e-02</internalNodes>
          <leafValues>
            -3.7962141633033752e-01 4.8912793397903442e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 1.0275894310325384e-03</internalNodes>
          <leafValues>
            6.9040782749652863e-02 -2.5157508254051208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 653 -2.1151331020519137e-04</internalNodes>
          <leafValues>
            -2.2492294013500214e-01 7.8608252108097076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 3.8239870220422745e-02</internalNodes>
          <leafValues>
            -2.7019695844501257e-03 5.0811672210693359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 1.7558600520715117e-03</internalNodes>
          <leafValues>
            -1.5549248456954956e-01 1.3276022672653198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -5.0013713538646698e-02</internalNodes>
          <leafValues>
            2.1877115964889526e-01 -9.2661000788211823e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -1.3341147452592850e-02</internalNodes>
          <leafValues>
            -3.9125537872314453e-01 5.4041996598243713e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 1.0032005608081818e-02</internalNodes>
          <leafValues>
            -7.2850219905376434e-02 1.8957234919071198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 1.7285451292991638e-02</internalNodes>
          <leafValues>
            -4.2760822921991348e-02 4.6654579043388367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 2.5401055812835693e-02</internalNodes>
          <leafValues>
            -1.0067290812730789e-01 1.2278662621974945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -8.0055873841047287e-03</internalNodes>
          <leafValues>
            2.2876141965389252e-01 -8.6445398628711700e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -6.6320871701464057e-04</internalNodes>
          <leafValues>
            -2.6765409111976624e-01 5.1213447004556656e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -5.5620365310460329e-04</internalNodes>
          <leafValues>
            -2.4508276581764221e-01 5.8306552469730377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 2.7812848566100001e-04</internalNodes>
          <leafValues>
            7.2208285331726074e-02 -1.9646862149238586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 730 -1.2952184770256281e-03</internalNodes>
          <leafValues>
            1.1929243057966232e-01 -1.1932470649480820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 2.0551929992507212e-05</internalNodes>
          <leafValues>
            8.3373196423053741e-02 -1.5261478722095490e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 9.3500496586784720e-04</internalNodes>
          <leafValues>
            -9.7889341413974762e-02 1.6155390441417694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -7.9537807032465935e-03</internalNodes>
          <leafValues>
            2.0435908436775208e-01 -6.7441768944263458e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 2.5197278708219528e-02</internalNodes>
          <leafValues>
            3.7869393825531006e-02 -3.4462338685989380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -6.6039562225341797e-02</internalNodes>
          <leafValues>
            -3.4013518691062927e-01 3.3237241208553314e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 1.1293818242847919e-03</internalNodes>
          <leafValues>
            -1.3379544019699097e-01 9.9081389605998993e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 1.6266331076622009e-02</internalNodes>
          <leafValues>
            -4.8046141862869263e-02 2.5859731435775757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 -9.6921091899275780e-03</internalNodes>
          <leafValues>
            2.0378723740577698e-01 -5.4737184196710587e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 9.1533700469881296e-04</internalNodes>
          <leafValues>
            -8.8331662118434906e-02 1.5229651331901550e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -6.6012563183903694e-03</internalNodes>
          <leafValues>
            1.0647594183683395e-01 -1.1895776540040970e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 -4.4878400862216949e-02</internalNodes>
          <leafValues>
            -2.6104104518890381e-01 4.3056901544332504e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 2.4519424885511398e-02</internalNodes>
          <leafValues>
            3.0879508703947067e-02 -3.8998267054557800e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -5.9107309207320213e-03</internalNodes>
          <leafValues>
            -3.8868358731269836e-01 3.0325399711728096e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 2.3712977766990662e-01</internalNodes>
          <leafValues>
            8.8590839877724648e-03 -9.8622137308120728e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -2.2631706669926643e-03</internalNodes>
          <leafValues>
            -5.1920223236083984e-01 1.8602631986141205e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -8.1005711108446121e-03</internalNodes>
          <leafValues>
            2.1974571049213409e-01 -5.2622444927692413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 -1.2413405347615480e-03</internalNodes>
          <leafValues>
            1.2178236246109009e-01 -1.2796333432197571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 8.6760311387479305e-04</internalNodes>
          <leafValues>
            7.9798944294452667e-02 -1.5275059640407562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 4.6399532584473491e-04</internalNodes>
          <leafValues>
            -9.6508190035820007e-02 1.2003780156373978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 -6.0531264171004295e-03</internalNodes>
          <leafValues>
            2.0721662044525146e-01 -5.3319569677114487e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -4.9453735351562500e-02</internalNodes>
          <leafValues>
            -2.6263934373855591e-01 4.9301661550998688e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -3.2811374403536320e-03</internalNodes>
          <leafValues>
            3.1163811683654785e-01 -4.0246199816465378e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 1.0832480620592833e-03</internalNodes>
          <leafValues>
            2.9998980462551117e-02 -3.8045519590377808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 -2.4208076298236847e-02</internalNodes>
          <leafValues>
            -5.2273374795913696e-01 1.9223112612962723e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 -9.8742879927158356e-03</internalNodes>
          <leafValues>
            1.7339947819709778e-01 -6.2934815883636475e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -7.5425661634653807e-04</internalNodes>
          <leafValues>
            -2.9120257496833801e-01 3.7471830844879150e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 4.1422359645366669e-03</internalNodes>
          <leafValues>
            3.8815777748823166e-02 -2.5716501474380493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 2.8906023502349854e-01</internalNodes>
          <leafValues>
            -1.8653636798262596e-02 7.0262140035629272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 3.6712104920297861e-03</internalNodes>
          <leafValues>
            -2.5170503184199333e-02 3.8172611594200134e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 3.2432384788990021e-02</internalNodes>
          <leafValues>
            2.0629668608307838e-02 -5.1206326484680176e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -9.4237206503748894e-03</internalNodes>
          <leafValues>
            1.4379411935806274e-01 -7.2016045451164246e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 -4.9070298671722412e-02</internalNodes>
          <leafValues>
            -3.7446907162666321e-01 3.3432371914386749e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 3.0331598594784737e-02</internalNodes>
          <leafValues>
            2.0150417461991310e-02 -5.9660047292709351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 6.4922112505882978e-04</internalNodes>
          <leafValues>
            -8.6581625044345856e-02 1.3995717465877533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -4.5557672274298966e-04</internalNodes>
          <leafValues>
            1.5540435910224915e-01 -8.5771866142749786e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 2.5825243210420012e-04</internalNodes>
          <leafValues>
            -8.9448526501655579e-02 1.3253091275691986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -1.0520230233669281e-01</internalNodes>
          <leafValues>
            -6.6610300540924072e-01 1.5320664271712303e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 2.3183033044915646e-04</internalNodes>
          <leafValues>
            5.8174300938844681e-02 -1.7573721706867218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 1.8090798985213041e-03</internalNodes>
          <leafValues>
            -1.0339820384979248e-01 1.0485357791185379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 2.0504042040556669e-03</internalNodes>
          <leafValues>
            -1.1989374458789825e-01 1.1093563586473465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 2.1062453743070364e-03</internalNodes>
          <leafValues>
            -7.3329426348209381e-02 1.5802195668220520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 -1.4854500477667898e-04</internalNodes>
          <leafValues>
            -1.4293733239173889e-01 7.8397527337074280e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 2.6304824859835207e-04</internalNodes>
          <leafValues>
            9.5230862498283386e-02 -1.5455193817615509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 1.7750136554241180e-01</internalNodes>
          <leafValues>
            4.7865502536296844e-02 -2.5032407045364380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 9.9984019994735718e-02</internalNodes>
          <leafValues>
            1.0284057818353176e-02 -8.1951051950454712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -2.6512183248996735e-03</internalNodes>
          <leafValues>
            1.3896964490413666e-01 -8.2717597484588623e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 -8.3424843614920974e-04</internalNodes>
          <leafValues>
            1.6374686360359192e-01 -8.3459250628948212e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 -2.3602090775966644e-02</internalNodes>
          <leafValues>
            3.7144851684570312e-01 -2.8945691883563995e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 -5.5816641543060541e-04</internalNodes>
          <leafValues>
            -2.3575153946876526e-01 4.9260906875133514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -5.0198333337903023e-03</internalNodes>
          <leafValues>
            1.4891047775745392e-01 -7.6182082295417786e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 -1.6226193401962519e-03</internalNodes>
          <leafValues>
            -3.7334090471267700e-01 3.2171867787837982e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 2.5989226996898651e-03</internalNodes>
          <leafValues>
            6.8741559982299805e-02 -1.7546850442886353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 775 2.4290331566589884e-05</internalNodes>
          <leafValues>
            1.1043561249971390e-01 -1.0520079731941223e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 -2.4130292236804962e-02</internalNodes>
          <leafValues>
            3.5913908481597900e-01 -3.6456517875194550e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 2.2797677665948868e-03</internalNodes>
          <leafValues>
            -3.8350127637386322e-02 2.9551580548286438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 3.3052545040845871e-04</internalNodes>
          <leafValues>
            6.1548974364995956e-02 -1.9273133575916290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 776 3.5077996551990509e-02</internalNodes>
          <leafValues>
            4.0371384471654892e-02 -2.6022505760192871e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 777 1.7495400970801711e-04</internalNodes>
          <leafValues>
            8.9695170521736145e-02 -1.2873353064060211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 -1.5619508922100067e-03</internalNodes>
          <leafValues>
            2.1790014207363129e-01 -5.0901465117931366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 778 -5.7021379470825195e-02</internalNodes>
          <leafValues>
            -7.1361404657363892e-01 1.5000377781689167e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 779 -1.9100809004157782e-03</internalNodes>
          <leafValues>
            -4.3764901161193848e-01 2.2577479481697083e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 780 -2.6284746825695038e-02</internalNodes>
          <leafValues>
            2.2157813608646393e-01 -5.0032652914524078e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 781 1.4262937009334564e-02</internalNodes>
          <leafValues>
            4.1380271315574646e-02 -2.5805670022964478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 782 -8.9400209253653884e-04</internalNodes>
          <leafValues>
            1.9375224411487579e-01 -5.6490946561098099e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -4.9712945474311709e-04</internalNodes>
          <leafValues>
            -2.1145771443843842e-01 4.8619840294122696e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 783 1.2656447943300009e-03</internalNodes>
          <leafValues>
            -8.0628439784049988e-02 1.2950159609317780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -1.1931855231523514e-02</internalNodes>
          <leafValues>
            2.5526055693626404e-01 -4.7137700021266937e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 784 -6.2502190470695496e-02</internalNodes>
          <leafValues>
            -8.2811015844345093e-01 1.7536735162138939e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 785 1.0896384716033936e-02</internalNodes>
          <leafValues>
            -6.7617833614349365e-02 1.8017801642417908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 786 -7.0600500330328941e-03</internalNodes>
          <leafValues>
            2.3241961002349854e-01 -4.8051133751869202e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 787 -2.8941330965608358e-03</internalNodes>
          <leafValues>
            1.3661453127861023e-01 -7.3405176401138306e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 788 -1.7215880751609802e-01</internalNodes>
          <leafValues>
            -6.0551208257675171e-01 1.7173411324620247e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 1.4050900936126709e-02</internalNodes>
          <leafValues>
            -5.3861286491155624e-02 2.0568375289440155e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 789 5.9588616713881493e-03</internalNodes>
          <leafValues>
            4.1134588420391083e-02 -2.4314860999584198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 790 -1.9932650029659271e-02</internalNodes>
          <leafValues>
            -3.7986174225807190e-01 2.6785731315612793e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 791 -3.0832886695861816e-03</internalNodes>
          <leafValues>
            2.6239514350891113e-01 -4.1438072919845581e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 792 -3.8145377766340971e-04</internalNodes>
          <leafValues>
            -1.2468177825212479e-01 9.2111259698867798e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 793 4.3048691004514694e-02</internalNodes>
          <leafValues>
            2.2379430010914803e-02 -4.9409475922584534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 794 -7.1202695835381746e-04</internalNodes>
          <leafValues>
            1.0398576408624649e-01 -1.0347784310579300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 795 6.9407321512699127e-02</internalNodes>
          <leafValues>
            -3.2061610370874405e-02 3.3444547653198242e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.0364816403016448e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 796 -1.9296884536743164e-02</internalNodes>
          <leafValues>
            1.9134774804115295e-01 -1.2791991233825684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 797 -8.1802898785099387e-04</internalNodes>
          <leafValues>
            2.6971021294593811e-01 -7.7758565545082092e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 798 3.2804680522531271e-03</internalNodes>
          <leafValues>
            -2.1825695037841797e-01 6.8329289555549622e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 5.6794419884681702e-02</internalNodes>
          <leafValues>
            -4.2227402329444885e-02 3.2400757074356079e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 799 -1.4918820932507515e-02</internalNodes>
          <leafValues>
            1.4131873846054077e-01 -1.7224378883838654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 800 -3.7882961332798004e-03</internalNodes>
          <leafValues>
            1.3764005899429321e-01 -1.5231716632843018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 801 4.4533424079418182e-02</internalNodes>
          <leafValues>
            -1.3789351284503937e-01 1.5055662393569946e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 802 -4.5353509485721588e-03</internalNodes>
          <leafValues>
            1.8612177670001984e-01 -1.2401901185512543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 1.0716589167714119e-03</internalNodes>
          <leafValues>
            2.7660092338919640e-02 -4.5136016607284546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 803 1.2643936090171337e-02</internalNodes>
          <leafValues>
            -2.6222642511129379e-02 3.0454471707344055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 804 5.4823799291625619e-04</internalNodes>
          <leafValues>
            7.1815662086009979e-02 -1.9662927091121674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 805 5.2654696628451347e-04</internalNodes>
          <leafValues>
            -9.7589522600173950e-02 1.7918002605438232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 -6.8950224667787552e-03</internalNodes>
          <leafValues>
            1.8091922998428345e-01 -8.0812893807888031e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 806 6.0853987932205200e-02</internalNodes>
          <leafValues>
            -3.0778696760535240e-02 4.4019943475723267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 807 3.8235757965594530e-03</internalNodes>
          <leafValues>
            -5.2080847322940826e-02 2.7397412061691284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 808 2.1806729491800070e-03</internalNodes>
          <leafValues>
            -1.1145233362913132e-01 1.1477678269147873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 809 6.1642620712518692e-03</internalNodes>
          <leafValues>
            5.8774717152118683e-02 -2.5397023558616638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 810 1.6647801967337728e-03</internalNodes>
          <leafValues>
            1.5347361564636230e-02 -4.4855168461799622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 811 -2.0911881700158119e-02</internalNodes>
          <leafValues>
            1.6846637427806854e-01 -6.9241799414157867e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 812 -3.4286771551705897e-04</internalNodes>
          <leafValues>
            -1.7301739752292633e-01 7.0684239268302917e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 813 1.9617091864347458e-02</internalNodes>
          <leafValues>
            1.7796441912651062e-02 -7.9314345121383667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 2.5218506925739348e-04</internalNodes>
          <leafValues>
            7.9347304999828339e-02 -1.4072793722152710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 814 -2.1178816678002477e-04</internalNodes>
          <leafValues>
            -1.9818204641342163e-01 8.1423796713352203e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 815 1.8623406067490578e-03</internalNodes>
          <leafValues>
            -4.7734729945659637e-02 2.4055022001266479e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 816 -4.0886383503675461e-03</internalNodes>
          <leafValues>
            1.5247251093387604e-01 -8.2633554935455322e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 -2.5286257732659578e-04</internalNodes>
          <leafValues>
            -1.6940283775329590e-01 9.1203294694423676e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 817 9.9398137535899878e-05</internalNodes>
          <leafValues>
            8.7411016225814819e-02 -1.4264011383056641e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 818 4.0984200313687325e-03</internalNodes>
          <leafValues>
            -1.1038674414157867e-01 1.1753197759389877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 819 -1.5147984959185123e-03</internalNodes>
          <leafValues>
            2.4458995461463928e-01 -4.5942809432744980e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 1.9927332177758217e-03</internalNodes>
          <leafValues>
            2.1044818684458733e-02 -5.2728259563446045e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 820 2.7177147567272186e-03</internalNodes>
          <leafValues>
            -4.2271848767995834e-02 2.5942230224609375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 821 5.2352696657180786e-03</internalNodes>
          <leafValues>
            3.7487406283617020e-02 -3.0932742357254028e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 822 1.0655706282705069e-03</internalNodes>
          <leafValues>
            -1.0324671864509583e-01 1.5835539996623993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 823 -1.7075601965188980e-02</internalNodes>
          <leafValues>
            -3.6863243579864502e-01 3.3028304576873779e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 824 -8.0737925600260496e-04</internalNodes>
          <leafValues>
            2.3086373507976532e-01 -6.8079821765422821e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 825 5.5790646001696587e-03</internalNodes>
          <leafValues>
            -7.9659290611743927e-02 1.5505836904048920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 826 3.3601008355617523e-02</internalNodes>
          <leafValues>
            3.2481372356414795e-02 -3.7894487380981445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 827 1.2636948376893997e-02</internalNodes>
          <leafValues>
            -4.6926025301218033e-02 2.4222299456596375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 828 4.8413056880235672e-02</internalNodes>
          <leafValues>
            1.5984933823347092e-02 -7.3854380846023560e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 829 -2.2095151245594025e-02</internalNodes>
          <leafValues>
            -5.2911543846130371e-01 1.6731012612581253e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 830 1.4005646109580994e-02</internalNodes>
          <leafValues>
            -5.7211033999919891e-02 1.9708625972270966e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 831 -3.3479094505310059e-02</internalNodes>
          <leafValues>
            4.8671993613243103e-01 -2.0751530304551125e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 832 8.4932908066548407e-05</internalNodes>
          <leafValues>
            -9.2055514454841614e-02 1.1797763407230377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 833 -2.9428491834551096e-03</internalNodes>
          <leafValues>
            -2.8356775641441345e-01 3.7462785840034485e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 834 -2.7810975443571806e-03</internalNodes>
          <leafValues>
            1.9399271905422211e-01 -6.8737618625164032e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 835 -4.5001544058322906e-03</internalNodes>
          <leafValues>
            1.9393616914749146e-01 -8.2729838788509369e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 836 5.1601165905594826e-03</internalNodes>
          <leafValues>
            3.4521155059337616e-02 -3.5867130756378174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 4.1591972694732249e-04</internalNodes>
          <leafValues>
            -1.2400381267070770e-01 9.8265126347541809e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 837 -4.3288096785545349e-03</internalNodes>
          <leafValues>
            -1.5221677720546722e-01 7.5018137693405151e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 838 -2.0499831065535545e-02</internalNodes>
          <leafValues>
            2.4217192828655243e-01 -5.0216723233461380e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 839 3.5601031035184860e-02</internalNodes>
          <leafValues>
            3.0181497335433960e-02 -4.5428159832954407e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 840 -8.5916451644152403e-04</internalNodes>
          <leafValues>
            1.1554017663002014e-01 -1.0550431162118912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 841 1.9743956625461578e-01</internalNodes>
          <leafValues>
            -2.7830392122268677e-02 3.7463584542274475e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 842 1.6407549264840782e-04</internalNodes>
          <leafValues>
            1.2044527381658554e-01 -1.1798537522554398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 843 1.8821947276592255e-01</internalNodes>
          <leafValues>
            1.2992841191589832e-02 -9.5170617103576660e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 -7.7972183935344219e-03</internalNodes>
          <leafValues>
            8.3720505237579346e-02 -1.3454470038414001e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 844 -9.4960117712616920e-04</internalNodes>
          <leafValues>
            -1.7281129956245422e-01 6.5075352787971497e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 845 3.3328287303447723e-02</internalNodes>
          <leafValues>
            1.3371941633522511e-02 -7.6367956399917603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 846 1.9598021171987057e-03</internalNodes>
          <leafValues>
            -4.0709406137466431e-02 2.6592835783958435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 847 1.7185163497924805e-01</internalNodes>
          <leafValues>
            -1.9461536779999733e-02 5.2872723340988159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 1.7478739027865231e-04</internalNodes>
          <leafValues>
            7.9743795096874237e-02 -1.3385497033596039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 848 -2.5514596927678213e-05</internalNodes>
          <leafValues>
            -1.2738993763923645e-01 8.6644135415554047e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 849 -2.7826689183712006e-02</internalNodes>
          <leafValues>
            3.4557640552520752e-01 -3.2892979681491852e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 -4.8048759344965219e-04</internalNodes>
          <leafValues>
            -1.8676440417766571e-01 5.5991861969232559e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 850 2.0218124613165855e-02</internalNodes>
          <leafValues>
            2.0896244794130325e-02 -4.7235238552093506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 851 -1.9924534484744072e-02</internalNodes>
          <leafValues>
            -1.8974392116069794e-01 5.1025576889514923e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 852 -1.3580870581790805e-03</internalNodes>
          <leafValues>
            1.1492461711168289e-01 -8.9577928185462952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 853 4.3433758616447449e-01</internalNodes>
          <leafValues>
            -3.2843429595232010e-02 3.5345876216888428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 854 2.9357997700572014e-03</internalNodes>
          <leafValues>
            -2.8599120676517487e-02 3.2375186681747437e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 1.7912903800606728e-02</internalNodes>
          <leafValues>
            -3.3400952816009521e-02 3.0452337861061096e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 856 5.4035253822803497e-02</internalNodes>
          <leafValues>
            2.7150321751832962e-02 -4.3077963590621948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 857 1.0069113969802856e-01</internalNodes>
          <leafValues>
            -2.3094676434993744e-02 5.1617455482482910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 858 2.6822512154467404e-05</internalNodes>
          <leafValues>
            8.9900143444538116e-02 -1.2867672741413116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 859 -2.7644999325275421e-02</internalNodes>
          <leafValues>
            2.3823140561580658e-01 -5.4207168519496918e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 860 2.4355933070182800e-02</internalNodes>
          <leafValues>
            3.2374467700719833e-02 -3.6367917060852051e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 861 3.9407430449500680e-04</internalNodes>
          <leafValues>
            7.4136175215244293e-02 -1.5045869350433350e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 862 -4.9592271447181702e-02</internalNodes>
          <leafValues>
            -4.0052619576454163e-01 2.6000101119279861e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 863 -4.6060286462306976e-02</internalNodes>
          <leafValues>
            1.7822834849357605e-01 -5.7480305433273315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 864 3.6251314450055361e-03</internalNodes>
          <leafValues>
            -6.2619514763355255e-02 1.5390469133853912e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 865 -8.3094267174601555e-03</internalNodes>
          <leafValues>
            1.2751889228820801e-01 -7.9926826059818268e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 866 -1.2313713086768985e-03</internalNodes>
          <leafValues>
            -3.1314164400100708e-01 3.5529043525457382e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 867 1.2930222786962986e-02</internalNodes>
          <leafValues>
            -3.8772538304328918e-02 2.3249861598014832e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 868 9.7190756350755692e-03</internalNodes>
          <leafValues>
            -4.7626022249460220e-02 2.1591992676258087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 869 3.1868435442447662e-02</internalNodes>
          <leafValues>
            2.3314330726861954e-02 -4.5661556720733643e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 870 -2.1391592919826508e-02</internalNodes>
          <leafValues>
            -3.8416361808776855e-01 2.3966763168573380e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 871 4.4046444818377495e-03</internalNodes>
          <leafValues>
            7.3592469096183777e-02 -1.5016935765743256e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 872 -7.0831701159477234e-03</internalNodes>
          <leafValues>
            1.7103333771228790e-01 -6.4444236457347870e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 873 3.7381381262093782e-03</internalNodes>
          <leafValues>
            -7.8846544027328491e-02 1.5776948630809784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 -1.6561320424079895e-01</internalNodes>
          <leafValues>
            2.8938576579093933e-01 -4.0248148143291473e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -7.6199299655854702e-04</internalNodes>
          <leafValues>
            1.2408979982137680e-01 -9.5569133758544922e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 874 8.3918968448415399e-04</internalNodes>
          <leafValues>
            -8.5670620203018188e-02 1.2489774823188782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 875 -4.3218703940510750e-03</internalNodes>
          <leafValues>
            -2.7232119441032410e-01 3.6560680717229843e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 876 2.6202421635389328e-02</internalNodes>
          <leafValues>
            2.4410221725702286e-02 -3.7738934159278870e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 855 -2.4598743766546249e-02</internalNodes>
          <leafValues>
            2.8260475397109985e-01 -3.5085808485746384e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 877 6.9669418036937714e-02</internalNodes>
          <leafValues>
            2.2609611973166466e-02 -4.6717184782028198e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 878 -2.2110015153884888e-02</internalNodes>
          <leafValues>
            -4.8005867004394531e-01 1.8817210569977760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 879 9.2368852347135544e-03</internalNodes>
          <leafValues>
            -1.9101856276392937e-02 5.0850254297256470e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 880 6.9858700037002563e-02</internalNodes>
          <leafValues>
            -1.9378712400794029e-02 4.7235539555549622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 881 -8.4908474236726761e-03</internalNodes>
          <leafValues>
            -7.7478182315826416e-01 1.2976913712918758e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 882 -6.5309938509017229e-04</internalNodes>
          <leafValues>
            -1.9820323586463928e-01 4.6687260270118713e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>100</maxWeakCount>
      <stageThreshold>-1.1423616592073813e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 883 -1.3101836666464806e-02</internalNodes>
          <leafValues>
            1.5210139751434326e-01 -1.5189872682094574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 884 8.1368666142225266e-03</internalNodes>
          <leafValues>
            -1.4663085341453552e-01 1.6662268340587616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 7.8821673989295959e-02</internalNodes>
          <leafValues>
            -4.9016084522008896e-02 4.3401324748992920e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 885 -8.1076249480247498e-03</internalNodes>
          <leafValues>
            1.0057231783866882e-01 -2.6067259907722473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 886 1.7666390631347895e-03</internalNodes>
          <leafValues>
            -6.5806902945041656e-02 2.3304924368858337e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 887 2.1329309674911201e-04</internalNodes>
          <leafValues>
            5.5962733924388885e-02 -2.2374463081359863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 888 1.0968981077894568e-03</internalNodes>
          <leafValues>
            -1.2673652172088623e-01 1.3177035748958588e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -2.2539172321557999e-02</internalNodes>
          <leafValues>
            3.5807976126670837e-01 1.4219334116205573e-03</leafValues></_>
        <_>
          <internalNodes>
            0 -1 889 1.5262141823768616e-03</internalNodes>
          <leafValues>
            2.3490693420171738e-02 -4.2087668180465698e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 890 1.0413257405161858e-03</internalNodes>
          <leafValues>
            -7.7290847897529602e-02 1.6340486705303192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 891 2.8953064233064651e-02</internalNodes>
          <leafValues>
            -7.0334970951080322e-02 3.8091003894805908e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 892 2.2804819309385493e-05</internalNodes>
          <leafValues>
            8.9925929903984070e-02 -1.4853814244270325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -1.2572666164487600e-03</internalNodes>
          <leafValues>
            2.5613656640052795e-01 -3.7712357938289642e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 893 -4.7784607158973813e-04</internalNodes>
          <leafValues>
            -2.0457872748374939e-01 5.5888522416353226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 894 1.9240166293457150e-03</internalNodes>
          <leafValues>
            1.7162766307592392e-02 -4.5781907439231873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 895 8.8238097727298737e-02</internalNodes>
          <leafValues>
            1.7254130914807320e-02 -6.0444825887680054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -9.9401269108057022e-03</internalNodes>
          <leafValues>
            -3.3702281117439270e-01 3.0456293374300003e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 896 1.6342538874596357e-03</internalNodes>
          <leafValues>
            -8.8471457362174988e-02 1.2424585223197937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 897 -1.5438490663655102e-04</internalNodes>
          <leafValues>
            -1.3364435732364655e-01 9.3592591583728790e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 898 4.7314539551734924e-03</internalNodes>
          <leafValues>
            -7.4242062866687775e-02 1.5228475630283356e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 899 1.5119177103042603e-01</internalNodes>
          <leafValues>
            -3.9365705102682114e-02 2.7622681856155396e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 900 -5.5894576944410801e-03</internalNodes>
          <leafValues>
            1.9963172078132629e-01 -7.6080977916717529e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.3284604065120220e-03</internalNodes>
          <leafValues>
            2.8712486848235130e-02 -4.6703287959098816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 901 2.9237580019980669e-03</internalNodes>
          <leafValues>
            -6.0163062065839767e-02 2.0702941715717316e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 902 -1.7798903863877058e-03</internalNodes>
          <leafValues>
            1.7170442640781403e-01 -7.6912112534046173e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 903 1.4012549072504044e-02</internalNodes>
          <leafValues>
            -4.9876321107149124e-02 2.3240226507186890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 904 -4.7906845808029175e-02</internalNodes>
          <leafValues>
            4.9419590830802917e-01 -2.8629211708903313e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 905 -7.6498083770275116e-02</internalNodes>
          <leafValues>
            -6.9967597723007202e-01 1.7779970541596413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 906 4.0321566164493561e-02</internalNodes>
          <leafValues>
            -3.3830210566520691e-02 3.5297343134880066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -7.4951490387320518e-04</internalNodes>
          <leafValues>
            -2.5649285316467285e-01 4.8963330686092377e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 1.9296642858535051e-03</internalNodes>
          <leafValues>
            3.2408159226179123e-02 -3.5818397998809814e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 1.7217936692759395e-04</internalNodes>
          <leafValues>
            7.5170278549194336e-02 -1.4004595577716827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 907 1.6847410006448627e-03</internalNodes>
          <leafValues>
            -1.0202229022979736e-01 1.3865326344966888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 908 1.7695191502571106e-01</internalNodes>
          <leafValues>
            -3.6933798342943192e-02 3.3050143718719482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 909 2.4128958582878113e-02</internalNodes>
          <leafValues>
            -2.5341153144836426e-02 4.3810182809829712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 910 9.4117261469364166e-03</internalNodes>
          <leafValues>
            -5.0871025770902634e-02 2.2140416502952576e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 911 8.0514177680015564e-03</internalNodes>
          <leafValues>
            -1.4202462136745453e-01 8.6101375520229340e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 912 -1.1725521180778742e-03</internalNodes>
          <leafValues>
            -3.3486971259117126e-01 2.9222398996353149e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 913 8.6156360339373350e-04</internalNodes>
          <leafValues>
            -8.4527812898159027e-02 1.4444196224212646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 914 5.2759766578674316e-02</internalNodes>
          <leafValues>
            1.6171935945749283e-02 -6.0338938236236572e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 915 7.7914642170071602e-03</internalNodes>
          <leafValues>
            4.1496589779853821e-02 -2.5872060656547546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 916 8.8507728651165962e-04</internalNodes>
          <leafValues>
            -9.2958725988864899e-02 1.2888213992118835e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -2.2182238171808422e-04</internalNodes>
          <leafValues>
            -1.5355831384658813e-01 6.2628969550132751e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 917 -3.6878652870655060e-02</internalNodes>
          <leafValues>
            2.7706795930862427e-01 -3.7176664918661118e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 918 -5.0578510854393244e-04</internalNodes>
          <leafValues>
            1.2101884931325912e-01 -8.6942091584205627e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 919 -1.2525664642453194e-03</internalNodes>
          <leafValues>
            1.3110783696174622e-01 -8.3811350166797638e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 1.2712076306343079e-02</internalNodes>
          <leafValues>
            -5.7294242084026337e-02 2.1287378668785095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 920 -2.6317860931158066e-02</internalNodes>
          <leafValues>
            2.2010566294193268e-01 -4.9493305385112762e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 921 -2.2303673904389143e-03</internalNodes>
          <leafValues>
            -2.3010623455047607e-01 5.1984213292598724e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 922 -2.4526327848434448e-02</internalNodes>
          <leafValues>
            5.2812987565994263e-01 -2.0750101655721664e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 923 -1.1818161001428962e-03</internalNodes>
          <leafValues>
            -1.3405236601829529e-01 8.1545449793338776e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 924 -5.4853258188813925e-04</internalNodes>
          <leafValues>
            -1.9341608881950378e-01 5.5242095142602921e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 925 2.8470760211348534e-02</internalNodes>
          <leafValues>
            -2.8343629091978073e-02 3.9524999260902405e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 926 3.2000627368688583e-02</internalNodes>
          <leafValues>
            2.2167868912220001e-02 -4.9028351902961731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 927 7.9753529280424118e-03</internalNodes>
          <leafValues>
            -6.5325304865837097e-02 1.5683744847774506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 928 -1.9233797211199999e-03</internalNodes>
          <leafValues>
            1.3039806485176086e-01 -8.0270819365978241e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 929 -3.0809309333562851e-02</internalNodes>
          <leafValues>
            -6.0037720203399658e-01 1.5222315676510334e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 930 -1.2095108628273010e-01</internalNodes>
          <leafValues>
            -5.0443679094314575e-01 1.8982142210006714e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 931 5.4752245545387268e-02</internalNodes>
          <leafValues>
            1.1705720797181129e-02 -7.0727533102035522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 932 4.2136505246162415e-02</internalNodes>
          <leafValues>
            1.2707909569144249e-02 -6.6132831573486328e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 5.1803970709443092e-03</internalNodes>
          <leafValues>
            -5.9942476451396942e-02 1.9450388848781586e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 933 -1.3573768734931946e-01</internalNodes>
          <leafValues>
            5.2703326940536499e-01 -1.7953036352992058e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 934 2.4165045469999313e-02</internalNodes>
          <leafValues>
            1.6052799299359322e-02 -7.5790137052536011e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 935 2.8249248862266541e-02</internalNodes>
          <leafValues>
            2.0666465163230896e-02 -4.0569689869880676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 936 -4.6854835818521678e-04</internalNodes>
          <leafValues>
            9.1694794595241547e-02 -1.0394839942455292e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 937 3.4640794619917870e-03</internalNodes>
          <leafValues>
            -5.7223029434680939e-02 1.8499538302421570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 938 7.1775935590267181e-02</internalNodes>
          <leafValues>
            1.2635632418096066e-02 -7.2392100095748901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 939 -3.6496575921773911e-04</internalNodes>
          <leafValues>
            -1.2642481923103333e-01 7.5509317219257355e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 940 8.5010387003421783e-02</internalNodes>
          <leafValues>
            1.4950591139495373e-02 -7.1175163984298706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 941 4.1758918762207031e-01</internalNodes>
          <leafValues>
            1.0187104344367981e-02 -7.3353695869445801e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 942 2.1001952700316906e-03</internalNodes>
          <leafValues>
            2.2042309865355492e-02 -3.8400819897651672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 943 4.7862939536571503e-03</internalNodes>
          <leafValues>
            -5.2917487919330597e-02 1.8910916149616241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 2.1696556359529495e-02</internalNodes>
          <leafValues>
            -1.2678246200084686e-01 9.0581722557544708e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 944 1.7449615895748138e-01</internalNodes>
          <leafValues>
            1.4021364040672779e-02 -7.1787995100021362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 945 2.7960096485912800e-04</internalNodes>
          <leafValues>
            5.9193026274442673e-02 -1.6786383092403412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 946 -7.6662690844386816e-04</internalNodes>
          <leafValues>
            1.0681822896003723e-01 -9.5634914934635162e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 3.6307531991042197e-04</internalNodes>
          <leafValues>
            -8.9971669018268585e-02 1.1606078594923019e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 947 4.4145779684185982e-03</internalNodes>
          <leafValues>
            -6.3567176461219788e-02 1.5578663349151611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 948 -2.8035842115059495e-04</internalNodes>
          <leafValues>
            -1.3959658145904541e-01 7.3514424264431000e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 949 -1.6034577856771648e-04</internalNodes>
          <leafValues>
            -1.4392334222793579e-01 8.0954916775226593e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 950 -8.6085721850395203e-03</internalNodes>
          <leafValues>
            2.3956781625747681e-01 -4.8224832862615585e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -7.7848389744758606e-02</internalNodes>
          <leafValues>
            -3.6159381270408630e-01 3.0655935406684875e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 951 4.4058924540877342e-03</internalNodes>
          <leafValues>
            -6.3787899911403656e-02 1.5804639458656311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 952 4.7150366008281708e-03</internalNodes>
          <leafValues>
            -1.6234889626502991e-01 7.6673440635204315e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 953 -6.5381815657019615e-03</internalNodes>
          <leafValues>
            1.1892683058977127e-01 -9.4082407653331757e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 954 -3.5863295197486877e-02</internalNodes>
          <leafValues>
            -3.1175366044044495e-01 3.9919715374708176e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 4.6265363926067948e-04</internalNodes>
          <leafValues>
            9.3088828027248383e-02 -1.1229631304740906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 955 3.9901211857795715e-03</internalNodes>
          <leafValues>
            -9.5933698117733002e-02 1.0727462917566299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 956 4.0454692207276821e-03</internalNodes>
          <leafValues>
            -8.4281586110591888e-02 1.3155771791934967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 957 -3.9999507367610931e-02</internalNodes>
          <leafValues>
            9.6391767263412476e-02 -1.1195096373558044e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 958 3.0801878310739994e-03</internalNodes>
          <leafValues>
            -5.7643819600343704e-02 1.8748274445533752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 959 -2.4922653101384640e-03</internalNodes>
          <leafValues>
            -3.6753889918327332e-01 3.1090045347809792e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 1.8655613530427217e-04</internalNodes>
          <leafValues>
            6.0781225562095642e-02 -1.7273004353046417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 960 -3.4072675043717027e-04</internalNodes>
          <leafValues>
            -1.4126025140285492e-01 7.1945667266845703e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 961 -2.0116753876209259e-03</internalNodes>
          <leafValues>
            5.4692197591066360e-02 -1.7431262135505676e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 962 3.5679149627685547e-01</internalNodes>
          <leafValues>
            -1.4112613163888454e-02 8.6408841609954834e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 963 -1.7743326723575592e-02</internalNodes>
          <leafValues>
            -4.1664406657218933e-01 2.7669783681631088e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 2.8081533964723349e-03</internalNodes>
          <leafValues>
            1.9936075434088707e-02 -4.2930862307548523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 964 1.2256307527422905e-03</internalNodes>
          <leafValues>
            -1.0636544227600098e-01 9.6328742802143097e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 965 7.2164209559559822e-03</internalNodes>
          <leafValues>
            3.4443214535713196e-02 -2.9105827212333679e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          0 6 8 14 -1.</_>
        <_>
          0 6 4 7 2.</_>
        <_>
          4 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 8 11 -1.</_>
        <_>
          11 2 4 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 8 7 -1.</_>
        <_>
          11 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 14 -1.</_>
        <_>
          5 3 4 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 19 3 1 -1.</_>
        <_>
          13 19 1 1 3.</_></rects>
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
          1 4 8 12 -1.</_>
        <_>
          1 10 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 6 4 -1.</_>
        <_>
          8 11 6 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          1 8 8 12 -1.</_>
        <_>
          1 8 4 6 2.</_>
        <_>
          5 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 8 5 -1.</_>
        <_>
          11 4 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 7 6 -1.</_>
        <_>
          2 3 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 15 6 -1.</_>
        <_>
          5 15 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 8 -1.</_>
        <_>
          4 1 4 8 2.</_></rects>
      <tilted>0</tilted></_>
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
          7 12 6 8 -1.</_>
        <_>
          7 12 3 4 2.</_>
        <_>
          10 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 8 6 -1.</_>
        <_>
          0 12 4 3 2.</_>
        <_>
          4 15 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 14 -1.</_>
        <_>
          7 1 1 14 3.</_></rects>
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
          0 0 1 8 -1.</_>
        <_>
          0 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 14 -1.</_>
        <_>
          7 3 1 14 3.</_></rects>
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
          0 2 14 8 -1.</_>
        <_>
          0 6 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 10 16 -1.</_>
        <_>
          2 5 10 8 2.</_></rects>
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
          6 8 8 12 -1.</_>
        <_>
          6 8 4 6 2.</_>
        <_>
          10 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 8 -1.</_>
        <_>
          4 2 4 8 2.</_></rects>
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
          8 11 5 4 -1.</_>
        <_>
          7 12 5 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          1 19 3 1 -1.</_>
        <_>
          2 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 3 14 -1.</_>
        <_>
          6 3 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 4 -1.</_>
        <_>
          9 11 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 13 -1.</_>
        <_>
          7 3 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 5 -1.</_>
        <_>
          6 9 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 12 12 -1.</_>
        <_>
          5 12 4 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 6 7 -1.</_>
        <_>
          12 1 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 2 6 -1.</_>
        <_>
          13 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 15 18 -1.</_>
        <_>
          5 2 5 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 6 4 -1.</_>
        <_>
          5 11 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 14 6 -1.</_>
        <_>
          7 13 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 2 1 -1.</_>
        <_>
          14 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 8 4 -1.</_>
        <_>
          11 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 6 10 -1.</_>
        <_>
          2 9 3 5 2.</_>
        <_>
          5 14 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 14 8 -1.</_>
        <_>
          8 12 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 4 5 -1.</_>
        <_>
          11 12 2 5 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 3 3 6 -1.</_>
        <_>
          7 3 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 11 -1.</_>
        <_>
          7 2 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 2 3 4 -1.</_>
        <_>
          9 2 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 6 8 -1.</_>
        <_>
          5 16 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 9 -1.</_>
        <_>
          5 12 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 3 2 -1.</_>
        <_>
          5 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 3 5 -1.</_>
        <_>
          5 2 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 4 4 -1.</_>
        <_>
          5 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 4 2 -1.</_>
        <_>
          9 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 14 20 -1.</_>
        <_>
          0 0 7 10 2.</_>
        <_>
          7 10 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 10 2 -1.</_>
        <_>
          8 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 1 6 -1.</_>
        <_>
          0 5 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 4 14 -1.</_>
        <_>
          11 5 2 7 2.</_>
        <_>
          13 12 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 8 14 -1.</_>
        <_>
          6 6 4 7 2.</_>
        <_>
          10 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 8 10 -1.</_>
        <_>
          4 2 4 10 2.</_></rects>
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
          7 19 3 1 -1.</_>
        <_>
          8 19 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 6 -1.</_>
        <_>
          13 2 2 2 3.</_></rects>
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
          3 12 4 6 -1.</_>
        <_>
          3 12 2 3 2.</_>
        <_>
          5 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 6 -1.</_>
        <_>
          6 3 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 1 9 -1.</_>
        <_>
          14 4 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 4 -1.</_>
        <_>
          1 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 8 9 -1.</_>
        <_>
          4 11 4 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 4 6 -1.</_>
        <_>
          10 12 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 4 1 -1.</_>
        <_>
          9 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 17 -1.</_>
        <_>
          13 0 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 3 10 -1.</_>
        <_>
          9 1 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 2 2 -1.</_>
        <_>
          6 17 1 1 2.</_>
        <_>
          7 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 1 2 -1.</_>
        <_>
          6 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 4 5 -1.</_>
        <_>
          7 4 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 2 4 -1.</_>
        <_>
          7 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 13 18 -1.</_>
        <_>
          2 11 13 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 6 10 -1.</_>
        <_>
          7 9 3 5 2.</_>
        <_>
          10 14 3 5 2.</_></rects>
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
          5 0 10 6 -1.</_>
        <_>
          5 3 10 3 2.</_></rects>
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
          12 18 2 2 -1.</_>
        <_>
          12 18 1 1 2.</_>
        <_>
          13 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 3 1 -1.</_>
        <_>
          13 18 1 1 3.</_></rects>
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
          0 2 6 6 -1.</_>
        <_>
          3 2 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 7 4 -1.</_>
        <_>
          7 10 7 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 9 5 6 -1.</_>
        <_>
          6 11 5 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 10 -1.</_>
        <_>
          7 9 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 11 -1.</_>
        <_>
          7 3 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 13 -1.</_>
        <_>
          8 3 1 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 2 1 -1.</_>
        <_>
          2 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 1 16 -1.</_>
        <_>
          7 11 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 5 -1.</_>
        <_>
          10 12 2 5 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 0 1 10 -1.</_>
        <_>
          0 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 8 3 -1.</_>
        <_>
          8 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 1 10 -1.</_>
        <_>
          14 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 10 -1.</_>
        <_>
          14 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 7 8 -1.</_>
        <_>
          0 4 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 9 8 -1.</_>
        <_>
          3 5 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 8 12 -1.</_>
        <_>
          4 7 8 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 3 1 -1.</_>
        <_>
          9 5 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 8 -1.</_>
        <_>
          1 3 6 4 2.</_>
        <_>
          7 7 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 9 4 -1.</_>
        <_>
          3 8 9 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 0 10 2 -1.</_>
        <_>
          5 1 10 1 2.</_></rects>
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
          0 12 2 2 -1.</_>
        <_>
          0 12 1 1 2.</_>
        <_>
          1 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 2 9 -1.</_>
        <_>
          7 14 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 3 3 -1.</_>
        <_>
          7 4 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 3 7 -1.</_>
        <_>
          6 4 1 7 3.</_></rects>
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
          5 0 10 12 -1.</_>
        <_>
          10 0 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 16 -1.</_>
        <_>
          0 3 3 8 2.</_>
        <_>
          3 11 3 8 2.</_></rects>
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
          1 0 13 6 -1.</_>
        <_>
          1 3 13 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 8 2 -1.</_>
        <_>
          11 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 5 -1.</_>
        <_>
          4 13 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 6 -1.</_>
        <_>
          9 14 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 3 11 -1.</_>
        <_>
          8 1 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 5 -1.</_>
        <_>
          8 3 1 5 3.</_></rects>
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
          14 0 1 6 -1.</_>
        <_>
          14 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 2 4 -1.</_>
        <_>
          1 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 2 3 -1.</_>
        <_>
          8 4 1 3 2.</_></rects>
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
          5 2 7 10 -1.</_>
        <_>
          5 7 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 4 8 -1.</_>
        <_>
          8 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 9 -1.</_>
        <_>
          14 3 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 15 8 -1.</_>
        <_>
          5 12 5 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 6 1 -1.</_>
        <_>
          5 11 3 1 2.</_></rects>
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
          1 6 12 9 -1.</_>
        <_>
          7 6 6 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 2 3 -1.</_>
        <_>
          6 4 2 1 3.</_></rects>
      <tilted>1</tilted></_>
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
          4 3 3 5 -1.</_>
        <_>
          5 3 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 8 -1.</_>
        <_>
          2 1 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 2 7 -1.</_>
        <_>
          13 10 1 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 1 6 18 -1.</_>
        <_>
          9 1 3 9 2.</_>
        <_>
          12 10 3 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 1 8 -1.</_>
        <_>
          14 5 1 4 2.</_></rects>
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
          9 3 2 16 -1.</_>
        <_>
          9 3 1 8 2.</_>
        <_>
          10 11 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 2 9 -1.</_>
        <_>
          7 12 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 2 2 -1.</_>
        <_>
          6 16 1 1 2.</_>
        <_>
          7 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 4 3 -1.</_>
        <_>
          6 3 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 2 9 -1.</_>
        <_>
          8 3 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 3 6 -1.</_>
        <_>
          6 15 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 1 9 -1.</_>
        <_>
          7 14 1 3 3.</_></rects>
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
          4 16 7 4 -1.</_>
        <_>
          4 18 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 7 6 -1.</_>
        <_>
          4 3 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 4 7 -1.</_>
        <_>
          8 10 2 7 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 4 12 -1.</_>
        <_>
          12 0 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 13 12 3 -1.</_>
        <_>
          5 14 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 8 6 -1.</_>
        <_>
          1 14 4 3 2.</_>
        <_>
          5 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 1 12 -1.</_>
        <_>
          10 14 1 6 2.</_></rects>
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
          7 11 1 8 -1.</_>
        <_>
          7 15 1 4 2.</_></rects>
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
          5 3 3 5 -1.</_>
        <_>
          6 3 1 5 3.</_></rects>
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
          9 3 3 1 -1.</_>
        <_>
          10 4 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 8 -1.</_>
        <_>
          3 1 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 2 2 -1.</_>
        <_>
          7 17 1 1 2.</_>
        <_>
          8 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 14 10 -1.</_>
        <_>
          1 11 14 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 8 -1.</_>
        <_>
          7 0 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 3 3 -1.</_>
        <_>
          9 4 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 15 6 -1.</_>
        <_>
          5 16 5 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 8 6 -1.</_>
        <_>
          3 16 8 2 3.</_></rects>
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
          8 9 6 4 -1.</_>
        <_>
          7 10 6 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 8 10 2 -1.</_>
        <_>
          2 8 10 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 1 4 10 -1.</_>
        <_>
          13 1 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 6 4 -1.</_>
        <_>
          10 14 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 19 14 1 -1.</_>
        <_>
          8 19 7 1 2.</_></rects>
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
          1 3 12 12 -1.</_>
        <_>
          1 3 6 6 2.</_>
        <_>
          7 9 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 2 7 -1.</_>
        <_>
          6 1 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 8 -1.</_>
        <_>
          11 9 2 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 13 6 7 -1.</_>
        <_>
          5 13 2 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 4 2 -1.</_>
        <_>
          3 4 2 1 2.</_>
        <_>
          5 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 2 2 -1.</_>
        <_>
          4 4 1 1 2.</_>
        <_>
          5 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 8 4 -1.</_>
        <_>
          5 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 6 3 -1.</_>
        <_>
          5 5 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 5 1 2 -1.</_>
        <_>
          7 5 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 14 2 2 -1.</_>
        <_>
          1 14 1 1 2.</_>
        <_>
          2 15 1 1 2.</_></rects>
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
          1 1 2 11 -1.</_>
        <_>
          2 1 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 4 4 -1.</_>
        <_>
          10 12 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 10 6 8 -1.</_>
        <_>
          7 10 3 4 2.</_>
        <_>
          10 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 7 6 -1.</_>
        <_>
          5 3 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 8 2 -1.</_>
        <_>
          5 10 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 7 8 -1.</_>
        <_>
          4 6 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 1 12 -1.</_>
        <_>
          0 6 1 6 2.</_></rects>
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
          2 19 12 1 -1.</_>
        <_>
          8 19 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 3 10 -1.</_>
        <_>
          1 10 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 5 1 10 -1.</_>
        <_>
          14 10 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 10 2 -1.</_>
        <_>
          3 6 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 20 -1.</_>
        <_>
          3 0 2 10 2.</_>
        <_>
          5 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 8 1 -1.</_>
        <_>
          10 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 6 6 -1.</_>
        <_>
          10 10 2 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 14 -1.</_>
        <_>
          2 0 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 2 8 -1.</_>
        <_>
          8 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 4 6 -1.</_>
        <_>
          2 10 2 3 2.</_>
        <_>
          4 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 3 1 -1.</_>
        <_>
          6 4 1 1 3.</_></rects>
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
          1 5 14 8 -1.</_>
        <_>
          1 9 14 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 1 12 -1.</_>
        <_>
          7 11 1 4 3.</_></rects>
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
          8 12 4 4 -1.</_>
        <_>
          8 12 2 2 2.</_>
        <_>
          10 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 1 6 -1.</_>
        <_>
          7 16 1 2 3.</_></rects>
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
          8 14 2 2 -1.</_>
        <_>
          8 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 8 -1.</_>
        <_>
          14 2 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 2 8 -1.</_>
        <_>
          8 6 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 10 6 -1.</_>
        <_>
          3 3 5 3 2.</_>
        <_>
          8 6 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 18 -1.</_>
        <_>
          2 1 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 8 3 -1.</_>
        <_>
          4 14 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 4 3 -1.</_>
        <_>
          6 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 2 13 -1.</_>
        <_>
          12 2 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 14 8 -1.</_>
        <_>
          0 2 7 4 2.</_>
        <_>
          7 6 7 4 2.</_></rects>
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
          8 17 2 2 -1.</_>
        <_>
          8 17 1 1 2.</_>
        <_>
          9 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 7 6 -1.</_>
        <_>
          5 3 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 3 1 -1.</_>
        <_>
          11 6 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 10 8 2 -1.</_>
        <_>
          3 10 8 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 16 2 2 -1.</_>
        <_>
          6 17 2 1 2.</_></rects>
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
          2 14 10 2 -1.</_>
        <_>
          2 14 5 1 2.</_>
        <_>
          7 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 10 3 -1.</_>
        <_>
          2 6 10 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 8 1 9 -1.</_>
        <_>
          0 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 4 3 -1.</_>
        <_>
          6 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 4 6 -1.</_>
        <_>
          0 14 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 2 1 -1.</_>
        <_>
          1 15 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 13 4 7 -1.</_>
        <_>
          6 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 1 -1.</_>
        <_>
          7 3 1 1 3.</_></rects>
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
          13 13 2 4 -1.</_>
        <_>
          13 13 1 2 2.</_>
        <_>
          14 15 1 2 2.</_></rects>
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
          6 15 1 2 -1.</_>
        <_>
          6 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 4 1 -1.</_>
        <_>
          8 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 8 2 -1.</_>
        <_>
          7 6 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 2 1 -1.</_>
        <_>
          14 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 15 3 -1.</_>
        <_>
          5 16 5 1 9.</_></rects>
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
          2 12 6 2 -1.</_>
        <_>
          2 12 6 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 9 6 3 -1.</_>
        <_>
          9 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 4 7 -1.</_>
        <_>
          13 3 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 15 9 -1.</_>
        <_>
          5 14 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 12 -1.</_>
        <_>
          5 0 5 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 8 -1.</_>
        <_>
          14 4 1 4 2.</_></rects>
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
          0 1 1 2 -1.</_>
        <_>
          0 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 2 4 -1.</_>
        <_>
          9 13 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 2 9 12 -1.</_>
        <_>
          3 5 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 15 11 -1.</_>
        <_>
          5 9 5 11 3.</_></rects>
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
          10 10 4 6 -1.</_>
        <_>
          8 12 4 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          4 3 8 2 -1.</_>
        <_>
          4 4 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 14 10 -1.</_>
        <_>
          0 4 7 5 2.</_>
        <_>
          7 9 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 8 -1.</_>
        <_>
          0 5 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 4 3 -1.</_>
        <_>
          4 3 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 6 4 1 -1.</_>
        <_>
          5 6 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 6 -1.</_>
        <_>
          0 6 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 13 -1.</_>
        <_>
          2 1 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 3 1 -1.</_>
        <_>
          1 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 1 6 -1.</_>
        <_>
          6 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 2 3 3 -1.</_>
        <_>
          8 2 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 3 3 -1.</_>
        <_>
          8 4 1 3 3.</_></rects>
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
          7 12 4 2 -1.</_>
        <_>
          7 12 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 8 -1.</_>
        <_>
          1 7 12 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          4 0 6 14 -1.</_>
        <_>
          4 0 3 7 2.</_>
        <_>
          7 7 3 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 9 9 -1.</_>
        <_>
          6 8 3 3 9.</_></rects>
      <tilted>0</tilted></_>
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
          5 7 3 4 -1.</_>
        <_>
          6 7 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 4 12 -1.</_>
        <_>
          9 8 2 6 2.</_>
        <_>
          11 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 8 6 -1.</_>
        <_>
          7 12 4 3 2.</_>
        <_>
          11 15 4 3 2.</_></rects>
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
          14 9 1 8 -1.</_>
        <_>
          14 11 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 2 2 -1.</_>
        <_>
          13 16 1 1 2.</_>
        <_>
          14 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 11 15 -1.</_>
        <_>
          2 9 11 5 3.</_></rects>
      <tilted>0</tilted></_>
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
          5 11 5 6 -1.</_>
        <_>
          5 13 5 2 3.</_></rects>
      <tilted>0</tilted></_>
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
          2 16 6 2 -1.</_>
        <_>
          4 16 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 2 19 -1.</_>
        <_>
          4 0 1 19 2.</_></rects>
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
          9 1 6 4 -1.</_>
        <_>
          9 1 3 2 2.</_>
        <_>
          12 3 3 2 2.</_></rects>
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
          6 0 1 4 -1.</_>
        <_>
          6 1 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 2 -1.</_>
        <_>
          14 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 6 3 6 -1.</_>
        <_>
          12 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 1 6 -1.</_>
        <_>
          2 13 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 6 6 -1.</_>
        <_>
          8 14 3 3 2.</_>
        <_>
          11 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 11 4 -1.</_>
        <_>
          4 5 11 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 5 3 -1.</_>
        <_>
          3 5 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 16 9 2 -1.</_>
        <_>
          4 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 2 -1.</_>
        <_>
          6 13 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 5 9 4 -1.</_>
        <_>
          4 7 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 2 2 -1.</_>
        <_>
          7 16 1 1 2.</_>
        <_>
          8 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 4 4 -1.</_>
        <_>
          5 4 2 4 2.</_></rects>
      <tilted>1</tilted></_>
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
          0 13 8 7 -1.</_>
        <_>
          4 13 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 11 -1.</_>
        <_>
          11 0 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 4 10 -1.</_>
        <_>
          7 1 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 3 2 -1.</_>
        <_>
          7 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 8 1 -1.</_>
        <_>
          9 11 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 9 8 -1.</_>
        <_>
          2 8 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 8 1 -1.</_>
        <_>
          6 11 4 1 2.</_></rects>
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
          9 14 4 1 -1.</_>
        <_>
          9 14 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 4 14 -1.</_>
        <_>
          2 1 2 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 3 1 -1.</_>
        <_>
          10 3 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 3 3 2 -1.</_>
        <_>
          12 4 1 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          12 8 3 2 -1.</_>
        <_>
          12 8 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 4 3 10 -1.</_>
        <_>
          10 9 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 3 3 -1.</_>
        <_>
          6 4 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 12 -1.</_>
        <_>
          6 2 1 12 3.</_></rects>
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
          6 4 3 12 -1.</_>
        <_>
          7 4 1 12 3.</_></rects>
      <tilted>0</tilted></_>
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
          4 2 8 15 -1.</_>
        <_>
          4 7 8 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 1 6 -1.</_>
        <_>
          2 7 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 9 4 -1.</_>
        <_>
          3 13 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 3 -1.</_>
        <_>
          3 4 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 1 6 7 -1.</_>
        <_>
          9 3 2 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 1 3 3 -1.</_>
        <_>
          4 2 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 9 4 6 -1.</_>
        <_>
          11 10 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 6 -1.</_>
        <_>
          7 14 4 3 2.</_>
        <_>
          11 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 2 2 -1.</_>
        <_>
          9 4 1 1 2.</_>
        <_>
          10 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 1 9 -1.</_>
        <_>
          14 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 3 3 -1.</_>
        <_>
          1 17 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 3 14 -1.</_>
        <_>
          8 3 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 3 2 -1.</_>
        <_>
          8 5 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 1 15 -1.</_>
        <_>
          6 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 14 3 3 -1.</_>
        <_>
          11 15 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 16 9 4 -1.</_>
        <_>
          5 16 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 8 3 -1.</_>
        <_>
          10 17 4 3 2.</_></rects>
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
          2 3 2 2 -1.</_>
        <_>
          2 3 1 1 2.</_>
        <_>
          3 4 1 1 2.</_></rects>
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
          4 0 8 4 -1.</_>
        <_>
          4 1 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 2 13 -1.</_>
        <_>
          13 0 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 1 4 -1.</_>
        <_>
          12 16 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 15 4 5 -1.</_>
        <_>
          8 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 2 6 -1.</_>
        <_>
          11 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 11 12 -1.</_>
        <_>
          3 5 11 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 3 4 6 -1.</_>
        <_>
          9 5 4 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 4 4 9 -1.</_>
        <_>
          4 7 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 8 4 -1.</_>
        <_>
          7 16 4 2 2.</_>
        <_>
          11 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 3 1 -1.</_>
        <_>
          7 16 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 10 -1.</_>
        <_>
          0 8 1 5 2.</_>
        <_>
          1 13 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 1 2 -1.</_>
        <_>
          11 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 1 12 -1.</_>
        <_>
          14 7 1 6 2.</_></rects>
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
          1 1 2 6 -1.</_>
        <_>
          1 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 3 1 -1.</_>
        <_>
          8 17 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 3 3 6 -1.</_>
        <_>
          8 5 3 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          5 8 4 10 -1.</_>
        <_>
          6 8 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 10 -1.</_>
        <_>
          3 1 3 5 2.</_>
        <_>
          6 6 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 6 -1.</_>
        <_>
          0 4 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 11 15 -1.</_>
        <_>
          1 5 11 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 4 3 -1.</_>
        <_>
          6 14 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 1 -1.</_>
        <_>
          4 3 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 3 3 -1.</_>
        <_>
          5 2 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 4 2 13 -1.</_>
        <_>
          12 4 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 3 9 -1.</_>
        <_>
          8 10 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 3 2 -1.</_>
        <_>
          6 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 3 1 -1.</_>
        <_>
          8 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 6 5 -1.</_>
        <_>
          7 4 2 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 2 3 4 -1.</_>
        <_>
          8 2 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 2 6 -1.</_>
        <_>
          11 4 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 1 4 4 -1.</_>
        <_>
          10 2 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 10 -1.</_>
        <_>
          7 13 1 5 2.</_></rects>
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
          1 17 12 1 -1.</_>
        <_>
          5 17 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 1 2 -1.</_>
        <_>
          1 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 8 10 -1.</_>
        <_>
          1 9 4 5 2.</_>
        <_>
          5 14 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 8 8 -1.</_>
        <_>
          3 7 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 7 6 -1.</_>
        <_>
          4 5 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 1 10 -1.</_>
        <_>
          11 15 1 5 2.</_></rects>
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
          5 3 3 3 -1.</_>
        <_>
          4 4 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 18 -1.</_>
        <_>
          1 2 2 9 2.</_>
        <_>
          3 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 6 -1.</_>
        <_>
          9 11 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 5 2 11 -1.</_>
        <_>
          13 5 1 11 2.</_></rects>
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
          8 5 2 1 -1.</_>
        <_>
          9 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 12 8 -1.</_>
        <_>
          2 4 6 4 2.</_>
        <_>
          8 8 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 2 2 -1.</_>
        <_>
          12 14 1 1 2.</_>
        <_>
          13 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 11 -1.</_>
        <_>
          13 0 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 4 6 -1.</_>
        <_>
          7 4 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 8 -1.</_>
        <_>
          4 15 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 3 4 -1.</_>
        <_>
          12 2 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 11 4 8 -1.</_>
        <_>
          5 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 6 4 -1.</_>
        <_>
          5 2 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 5 -1.</_>
        <_>
          7 3 1 5 3.</_></rects>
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
          2 4 12 2 -1.</_>
        <_>
          8 4 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 8 6 -1.</_>
        <_>
          4 8 8 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 14 4 2 -1.</_>
        <_>
          6 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 1 6 -1.</_>
        <_>
          8 15 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 1 2 -1.</_>
        <_>
          13 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 4 6 -1.</_>
        <_>
          12 11 2 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 11 3 6 -1.</_>
        <_>
          13 12 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 3 4 1 -1.</_>
        <_>
          6 3 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 9 12 -1.</_>
        <_>
          1 5 9 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 3 7 -1.</_>
        <_>
          5 1 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 6 -1.</_>
        <_>
          0 4 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 8 -1.</_>
        <_>
          2 6 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 2 15 -1.</_>
        <_>
          11 1 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 12 6 -1.</_>
        <_>
          5 13 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 4 4 -1.</_>
        <_>
          6 10 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 2 14 -1.</_>
        <_>
          2 4 1 14 2.</_></rects>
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
          0 0 4 16 -1.</_>
        <_>
          0 4 4 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 9 3 -1.</_>
        <_>
          3 5 9 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 0 10 4 -1.</_>
        <_>
          5 0 5 2 2.</_>
        <_>
          10 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 1 3 -1.</_>
        <_>
          14 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 3 6 -1.</_>
        <_>
          12 6 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 10 6 -1.</_>
        <_>
          1 4 5 3 2.</_>
        <_>
          6 7 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 4 9 -1.</_>
        <_>
          6 10 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 1 3 -1.</_>
        <_>
          6 6 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 11 14 4 -1.</_>
        <_>
          0 11 7 2 2.</_>
        <_>
          7 13 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 3 5 -1.</_>
        <_>
          13 13 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 16 6 4 -1.</_>
        <_>
          4 17 6 2 2.</_></rects>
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
          2 1 6 2 -1.</_>
        <_>
          4 3 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 1 6 3 -1.</_>
        <_>
          2 2 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 1 1 10 -1.</_>
        <_>
          14 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 2 18 -1.</_>
        <_>
          7 1 1 9 2.</_>
        <_>
          8 10 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 1 6 -1.</_>
        <_>
          1 12 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 12 4 3 -1.</_>
        <_>
          5 13 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 9 1 6 -1.</_>
        <_>
          14 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 2 6 -1.</_>
        <_>
          1 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 7 2 12 -1.</_>
        <_>
          6 11 2 4 3.</_></rects>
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
          7 4 1 10 -1.</_>
        <_>
          7 9 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 19 -1.</_>
        <_>
          5 0 5 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 8 1 -1.</_>
        <_>
          5 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 14 -1.</_>
        <_>
          0 8 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 3 3 -1.</_>
        <_>
          2 4 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 20 -1.</_>
        <_>
          12 10 3 10 2.</_></rects>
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
          9 2 2 2 -1.</_>
        <_>
          9 2 1 1 2.</_>
        <_>
          10 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 1 16 -1.</_>
        <_>
          7 4 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 1 6 -1.</_>
        <_>
          7 9 1 3 2.</_></rects>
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
          13 16 1 3 -1.</_>
        <_>
          13 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 2 3 -1.</_>
        <_>
          3 5 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 8 -1.</_>
        <_>
          5 0 4 4 2.</_>
        <_>
          9 4 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 15 4 2 -1.</_>
        <_>
          4 15 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 2 9 -1.</_>
        <_>
          4 8 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 4 5 -1.</_>
        <_>
          5 13 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 2 2 -1.</_>
        <_>
          5 15 1 1 2.</_>
        <_>
          6 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 5 2 -1.</_>
        <_>
          4 13 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 12 1 2 -1.</_>
        <_>
          8 12 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 13 9 6 -1.</_>
        <_>
          0 15 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 5 3 -1.</_>
        <_>
          2 3 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 13 6 3 -1.</_>
        <_>
          4 13 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 12 -1.</_>
        <_>
          0 5 2 6 2.</_>
        <_>
          2 11 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 2 -1.</_>
        <_>
          5 7 2 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          6 16 3 2 -1.</_>
        <_>
          6 17 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 9 2 -1.</_>
        <_>
          4 4 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 16 6 4 -1.</_>
        <_>
          10 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 8 1 -1.</_>
        <_>
          10 13 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 9 10 -1.</_>
        <_>
          3 8 9 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 1 9 -1.</_>
        <_>
          7 13 1 3 3.</_></rects>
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
          1 18 14 2 -1.</_>
        <_>
          8 18 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 2 6 -1.</_>
        <_>
          2 3 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 3 6 -1.</_>
        <_>
          6 1 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 3 8 -1.</_>
        <_>
          7 14 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 2 6 -1.</_>
        <_>
          5 11 1 6 2.</_></rects>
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
          2 15 6 5 -1.</_>
        <_>
          5 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 4 2 -1.</_>
        <_>
          7 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 6 2 2 -1.</_>
        <_>
          7 6 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 2 2 -1.</_>
        <_>
          7 15 1 1 2.</_>
        <_>
          8 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 7 10 -1.</_>
        <_>
          4 6 7 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 8 -1.</_>
        <_>
          5 2 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 2 6 -1.</_>
        <_>
          0 8 1 3 2.</_>
        <_>
          1 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 12 6 -1.</_>
        <_>
          4 16 4 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 2 2 -1.</_>
        <_>
          10 4 1 1 2.</_>
        <_>
          11 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 2 2 -1.</_>
        <_>
          9 5 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 9 12 -1.</_>
        <_>
          6 1 3 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 13 4 -1.</_>
        <_>
          0 3 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 2 2 -1.</_>
        <_>
          3 3 1 1 2.</_>
        <_>
          4 4 1 1 2.</_></rects>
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
          1 1 2 14 -1.</_>
        <_>
          1 1 1 7 2.</_>
        <_>
          2 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 6 6 -1.</_>
        <_>
          10 14 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 6 -1.</_>
        <_>
          9 14 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 18 -1.</_>
        <_>
          3 2 1 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 4 -1.</_>
        <_>
          0 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 2 6 3 -1.</_>
        <_>
          2 3 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          1 2 14 6 -1.</_>
        <_>
          1 2 7 3 2.</_>
        <_>
          8 5 7 3 2.</_></rects>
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
          2 5 2 2 -1.</_>
        <_>
          2 5 1 1 2.</_>
        <_>
          3 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 1 3 -1.</_>
        <_>
          0 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 6 3 -1.</_>
        <_>
          5 4 2 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 2 2 4 -1.</_>
        <_>
          4 2 1 2 2.</_>
        <_>
          5 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 3 4 -1.</_>
        <_>
          6 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 1 4 -1.</_>
        <_>
          12 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 9 15 -1.</_>
        <_>
          2 9 9 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 6 12 -1.</_>
        <_>
          4 1 3 6 2.</_>
        <_>
          7 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 13 4 7 -1.</_>
        <_>
          8 13 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 3 -1.</_>
        <_>
          8 1 2 3 2.</_></rects>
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
          1 1 1 3 -1.</_>
        <_>
          1 2 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 1 2 -1.</_>
        <_>
          1 3 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 4 -1.</_>
        <_>
          9 4 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 4 3 2 -1.</_>
        <_>
          9 4 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 2 -1.</_>
        <_>
          9 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 4 2 -1.</_>
        <_>
          5 7 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 2 3 -1.</_>
        <_>
          6 2 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 15 8 4 -1.</_>
        <_>
          6 15 4 2 2.</_>
        <_>
          10 17 4 2 2.</_></rects>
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
          12 16 2 2 -1.</_>
        <_>
          12 16 1 1 2.</_>
        <_>
          13 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 6 4 -1.</_>
        <_>
          10 6 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 3 2 -1.</_>
        <_>
          6 18 3 1 2.</_></rects>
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
          11 7 4 8 -1.</_>
        <_>
          11 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 9 8 -1.</_>
        <_>
          4 5 9 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 1 4 -1.</_>
        <_>
          14 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 17 6 3 -1.</_>
        <_>
          7 18 2 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 1 18 -1.</_>
        <_>
          7 6 1 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 2 2 -1.</_>
        <_>
          8 5 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 9 3 -1.</_>
        <_>
          4 11 3 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 4 9 -1.</_>
        <_>
          5 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 6 6 -1.</_>
        <_>
          5 16 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 1 3 -1.</_>
        <_>
          1 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 3 4 -1.</_>
        <_>
          9 5 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 5 3 1 -1.</_>
        <_>
          3 6 1 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 14 6 2 -1.</_>
        <_>
          5 14 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 2 2 -1.</_>
        <_>
          5 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 3 2 -1.</_>
        <_>
          8 15 3 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 15 8 5 -1.</_>
        <_>
          8 15 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 3 5 -1.</_>
        <_>
          12 13 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 5 15 10 -1.</_>
        <_>
          0 10 15 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 3 4 -1.</_>
        <_>
          13 5 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 3 2 12 -1.</_>
        <_>
          6 9 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 3 3 -1.</_>
        <_>
          11 14 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 4 2 15 -1.</_>
        <_>
          11 4 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 1 -1.</_>
        <_>
          8 0 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 12 4 -1.</_>
        <_>
          2 18 12 2 2.</_></rects>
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
          2 2 4 4 -1.</_>
        <_>
          2 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 11 10 -1.</_>
        <_>
          2 6 11 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 1 20 -1.</_>
        <_>
          7 5 1 10 2.</_></rects>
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
          3 5 2 2 -1.</_>
        <_>
          3 5 1 1 2.</_>
        <_>
          4 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 14 6 -1.</_>
        <_>
          1 1 7 3 2.</_>
        <_>
          8 4 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 3 4 -1.</_>
        <_>
          7 8 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 2 2 -1.</_>
        <_>
          10 5 1 1 2.</_>
        <_>
          11 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 2 12 -1.</_>
        <_>
          0 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 1 14 -1.</_>
        <_>
          0 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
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
          5 15 6 2 -1.</_>
        <_>
          5 15 3 1 2.</_>
        <_>
          8 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 11 3 6 -1.</_>
        <_>
          6 13 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 12 11 8 -1.</_>
        <_>
          3 14 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 17 1 2 -1.</_>
        <_>
          2 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 8 1 9 -1.</_>
        <_>
          7 11 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 3 2 -1.</_>
        <_>
          6 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 14 1 4 -1.</_>
        <_>
          7 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 5 2 -1.</_>
        <_>
          5 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 3 5 -1.</_>
        <_>
          11 12 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 3 -1.</_>
        <_>
          14 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 3 1 -1.</_>
        <_>
          6 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 1 -1.</_>
        <_>
          8 8 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 0 6 11 -1.</_>
        <_>
          12 0 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 2 6 -1.</_>
        <_>
          13 5 1 6 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 2 3 5 -1.</_>
        <_>
          7 2 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 1 2 -1.</_>
        <_>
          14 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 2 2 3 -1.</_>
        <_>
          8 2 1 3 2.</_></rects>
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
          11 3 3 4 -1.</_>
        <_>
          10 4 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 1 2 6 -1.</_>
        <_>
          9 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 16 15 3 -1.</_>
        <_>
          5 17 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 8 -1.</_>
        <_>
          3 0 3 4 2.</_>
        <_>
          6 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 1 9 -1.</_>
        <_>
          8 12 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 3 1 -1.</_>
        <_>
          6 6 1 1 3.</_></rects>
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
          7 14 1 6 -1.</_>
        <_>
          7 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 3 6 -1.</_>
        <_>
          13 2 1 6 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 5 2 4 -1.</_>
        <_>
          8 5 1 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 6 2 4 -1.</_>
        <_>
          4 6 1 2 2.</_>
        <_>
          5 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 1 4 -1.</_>
        <_>
          0 8 1 2 2.</_></rects>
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
          0 0 1 8 -1.</_>
        <_>
          0 2 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 3 6 -1.</_>
        <_>
          0 12 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 9 9 -1.</_>
        <_>
          3 8 9 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 3 6 5 -1.</_>
        <_>
          9 5 2 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 8 4 -1.</_>
        <_>
          7 14 4 2 2.</_>
        <_>
          11 16 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 2 5 -1.</_>
        <_>
          11 13 1 5 2.</_></rects>
      <tilted>1</tilted></_>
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
          12 6 3 7 -1.</_>
        <_>
          13 7 1 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 15 4 1 -1.</_>
        <_>
          6 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 1 4 -1.</_>
        <_>
          2 15 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 11 2 9 -1.</_>
        <_>
          11 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 5 4 -1.</_>
        <_>
          8 2 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 11 1 4 -1.</_>
        <_>
          12 12 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 4 9 -1.</_>
        <_>
          7 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 3 9 -1.</_>
        <_>
          7 14 1 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 9 1 -1.</_>
        <_>
          4 13 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 17 4 1 -1.</_>
        <_>
          8 17 2 1 2.</_></rects>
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
          13 6 2 4 -1.</_>
        <_>
          12 7 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 14 12 -1.</_>
        <_>
          0 6 14 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 17 8 1 -1.</_>
        <_>
          8 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 8 14 -1.</_>
        <_>
          4 2 4 7 2.</_>
        <_>
          8 9 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 8 -1.</_>
        <_>
          0 4 2 4 2.</_>
        <_>
          2 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 1 4 -1.</_>
        <_>
          14 6 1 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 8 -1.</_>
        <_>
          10 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 1 8 -1.</_>
        <_>
          8 4 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 2 8 8 -1.</_>
        <_>
          5 2 4 4 2.</_>
        <_>
          9 6 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 10 5 -1.</_>
        <_>
          5 15 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 2 13 -1.</_>
        <_>
          5 7 1 13 2.</_></rects>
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
          7 6 3 3 -1.</_>
        <_>
          8 6 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 12 4 -1.</_>
        <_>
          4 3 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 2 8 -1.</_>
        <_>
          2 16 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 4 -1.</_>
        <_>
          8 10 4 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 1 2 7 -1.</_>
        <_>
          12 1 1 7 2.</_></rects>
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
          2 3 2 6 -1.</_>
        <_>
          3 3 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 2 8 -1.</_>
        <_>
          6 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 15 3 -1.</_>
        <_>
          5 14 5 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 20 -1.</_>
        <_>
          13 0 1 10 2.</_>
        <_>
          14 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 5 3 -1.</_>
        <_>
          2 4 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          5 2 3 2 -1.</_>
        <_>
          6 2 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 2 2 -1.</_>
        <_>
          7 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 4 -1.</_>
        <_>
          14 2 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 3 4 -1.</_>
        <_>
          13 4 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 6 -1.</_>
        <_>
          9 5 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 17 8 3 -1.</_>
        <_>
          11 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 12 -1.</_>
        <_>
          14 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 3 5 -1.</_>
        <_>
          13 2 1 5 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 6 3 2 -1.</_>
        <_>
          12 7 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 13 3 4 -1.</_>
        <_>
          6 14 3 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          5 17 3 1 -1.</_>
        <_>
          6 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 15 2 2 -1.</_>
        <_>
          6 15 1 1 2.</_>
        <_>
          7 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 8 8 3 -1.</_>
        <_>
          2 9 8 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 16 8 4 -1.</_>
        <_>
          0 16 4 2 2.</_>
        <_>
          4 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 4 -1.</_>
        <_>
          0 2 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 6 3 -1.</_>
        <_>
          2 6 6 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 2 5 6 -1.</_>
        <_>
          7 4 5 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 17 3 3 -1.</_>
        <_>
          7 18 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 6 4 -1.</_>
        <_>
          8 15 3 2 2.</_>
        <_>
          11 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 6 1 -1.</_>
        <_>
          11 15 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 4 1 -1.</_>
        <_>
          1 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 8 -1.</_>
        <_>
          4 15 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 4 3 -1.</_>
        <_>
          3 4 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 6 3 -1.</_>
        <_>
          4 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 5 6 -1.</_>
        <_>
          0 9 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 2 7 -1.</_>
        <_>
          13 1 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 1 3 -1.</_>
        <_>
          14 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 9 5 -1.</_>
        <_>
          8 15 3 5 3.</_></rects>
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
          6 9 4 3 -1.</_>
        <_>
          7 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 6 -1.</_>
        <_>
          10 4 3 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 13 2 3 -1.</_>
        <_>
          12 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 2 5 -1.</_>
        <_>
          13 4 1 5 2.</_></rects>
      <tilted>1</tilted></_>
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
          1 6 14 10 -1.</_>
        <_>
          1 6 7 5 2.</_>
        <_>
          8 11 7 5 2.</_></rects>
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
          0 14 8 6 -1.</_>
        <_>
          0 14 4 3 2.</_>
        <_>
          4 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 2 4 -1.</_>
        <_>
          13 6 1 2 2.</_>
        <_>
          14 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 3 5 -1.</_>
        <_>
          7 4 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 2 14 -1.</_>
        <_>
          4 6 1 14 2.</_></rects>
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
          0 4 12 15 -1.</_>
        <_>
          4 9 4 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 3 12 -1.</_>
        <_>
          6 7 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 6 8 -1.</_>
        <_>
          4 14 6 4 2.</_></rects>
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
          13 8 1 8 -1.</_>
        <_>
          13 12 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 3 4 -1.</_>
        <_>
          6 14 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 2 9 6 -1.</_>
        <_>
          6 4 3 2 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 14 1 -1.</_>
        <_>
          8 16 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 2 2 -1.</_>
        <_>
          3 4 1 1 2.</_>
        <_>
          4 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 17 2 2 -1.</_>
        <_>
          13 17 1 1 2.</_>
        <_>
          14 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 15 4 4 -1.</_>
        <_>
          10 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 3 3 -1.</_>
        <_>
          3 10 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 2 12 -1.</_>
        <_>
          11 0 1 6 2.</_>
        <_>
          12 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 3 3 3 -1.</_>
        <_>
          10 3 1 3 3.</_></rects>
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
          2 9 3 4 -1.</_>
        <_>
          3 9 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 2 2 -1.</_>
        <_>
          11 1 1 1 2.</_>
        <_>
          12 2 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 5 2 -1.</_>
        <_>
          3 4 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 0 1 3 -1.</_>
        <_>
          11 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 1 3 -1.</_>
        <_>
          11 6 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 2 4 -1.</_>
        <_>
          12 9 1 2 2.</_>
        <_>
          13 11 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 4 8 -1.</_>
        <_>
          5 1 2 4 2.</_>
        <_>
          7 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 3 2 -1.</_>
        <_>
          8 6 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 1 10 -1.</_>
        <_>
          7 12 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 2 2 -1.</_>
        <_>
          10 3 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 15 2 4 -1.</_>
        <_>
          0 15 1 2 2.</_>
        <_>
          1 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 2 1 -1.</_>
        <_>
          9 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 18 3 1 -1.</_>
        <_>
          7 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 9 1 -1.</_>
        <_>
          4 16 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 17 4 2 -1.</_>
        <_>
          3 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 2 2 -1.</_>
        <_>
          10 1 2 1 2.</_></rects>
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
          1 14 10 2 -1.</_>
        <_>
          6 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 4 9 -1.</_>
        <_>
          6 12 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 6 3 -1.</_>
        <_>
          6 16 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 8 6 -1.</_>
        <_>
          4 3 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 1 10 -1.</_>
        <_>
          1 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 4 2 12 -1.</_>
        <_>
          8 7 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 10 10 -1.</_>
        <_>
          3 7 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 5 4 -1.</_>
        <_>
          9 5 5 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 10 2 8 -1.</_>
        <_>
          12 10 1 8 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 13 1 6 -1.</_>
        <_>
          7 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 2 4 12 -1.</_>
        <_>
          9 5 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 4 3 -1.</_>
        <_>
          3 6 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 3 5 2 -1.</_>
        <_>
          3 3 5 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 13 12 7 -1.</_>
        <_>
          5 13 6 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 9 3 -1.</_>
        <_>
          5 15 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 2 9 -1.</_>
        <_>
          2 1 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 1 2 -1.</_>
        <_>
          6 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 2 4 -1.</_>
        <_>
          6 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 2 10 -1.</_>
        <_>
          13 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 14 8 -1.</_>
        <_>
          1 4 7 4 2.</_>
        <_>
          8 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 8 -1.</_>
        <_>
          0 9 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 3 5 -1.</_>
        <_>
          9 1 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 3 1 -1.</_>
        <_>
          9 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 4 18 -1.</_>
        <_>
          11 2 2 9 2.</_>
        <_>
          13 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 4 4 -1.</_>
        <_>
          6 5 2 4 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 17 1 2 -1.</_>
        <_>
          13 17 1 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 11 11 6 -1.</_>
        <_>
          2 13 11 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 2 2 -1.</_>
        <_>
          1 16 1 1 2.</_>
        <_>
          2 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 8 4 -1.</_>
        <_>
          0 13 4 2 2.</_>
        <_>
          4 15 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 1 8 -1.</_>
        <_>
          6 11 1 4 2.</_></rects>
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
          6 15 1 4 -1.</_>
        <_>
          6 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 2 -1.</_>
        <_>
          5 1 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 12 6 -1.</_>
        <_>
          3 2 12 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 3 4 2 -1.</_>
        <_>
          10 3 2 1 2.</_>
        <_>
          12 4 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 18 2 2 -1.</_>
        <_>
          13 18 1 1 2.</_>
        <_>
          14 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 2 12 -1.</_>
        <_>
          10 1 1 6 2.</_>
        <_>
          11 7 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 3 7 -1.</_>
        <_>
          12 11 1 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 1 2 11 -1.</_>
        <_>
          3 1 1 11 2.</_></rects>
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
          6 4 2 2 -1.</_>
        <_>
          6 4 1 1 2.</_>
        <_>
          7 5 1 1 2.</_></rects>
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
          3 4 8 4 -1.</_>
        <_>
          3 6 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 4 2 6 -1.</_>
        <_>
          11 6 2 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 2 3 4 -1.</_>
        <_>
          10 3 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 5 2 1 -1.</_>
        <_>
          8 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 4 9 -1.</_>
        <_>
          11 13 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 1 2 -1.</_>
        <_>
          12 1 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 6 3 -1.</_>
        <_>
          7 15 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 2 12 -1.</_>
        <_>
          10 7 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 4 2 -1.</_>
        <_>
          8 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 1 3 -1.</_>
        <_>
          13 1 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 3 -1.</_>
        <_>
          13 1 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 8 17 -1.</_>
        <_>
          8 3 4 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 6 6 -1.</_>
        <_>
          6 2 6 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 17 6 2 -1.</_>
        <_>
          12 17 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 9 2 -1.</_>
        <_>
          6 18 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 4 6 -1.</_>
        <_>
          5 13 2 3 2.</_>
        <_>
          7 16 2 3 2.</_></rects>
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
          6 11 1 4 -1.</_>
        <_>
          6 11 1 2 2.</_></rects>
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
          2 4 8 8 -1.</_>
        <_>
          2 4 4 4 2.</_>
        <_>
          6 8 4 4 2.</_></rects>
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
          3 0 4 8 -1.</_>
        <_>
          3 0 2 4 2.</_>
        <_>
          5 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 15 2 2 -1.</_>
        <_>
          12 15 1 1 2.</_>
        <_>
          13 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 5 3 8 -1.</_>
        <_>
          11 6 1 8 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 3 4 5 -1.</_>
        <_>
          8 4 2 5 2.</_></rects>
      <tilted>1</tilted></_>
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
          2 17 4 2 -1.</_>
        <_>
          4 17 2 2 2.</_></rects>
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
          4 0 3 8 -1.</_>
        <_>
          5 0 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 3 2 -1.</_>
        <_>
          5 3 1 2 3.</_></rects>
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
          0 8 5 12 -1.</_>
        <_>
          0 12 5 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 8 2 -1.</_>
        <_>
          4 14 4 1 2.</_>
        <_>
          8 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 3 3 -1.</_>
        <_>
          11 5 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 8 4 2 -1.</_>
        <_>
          10 8 2 1 2.</_>
        <_>
          12 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 5 1 6 -1.</_>
        <_>
          8 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 4 6 -1.</_>
        <_>
          5 7 4 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 12 -1.</_>
        <_>
          1 1 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 3 8 -1.</_>
        <_>
          7 14 3 4 2.</_></rects>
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
          11 6 2 2 -1.</_>
        <_>
          11 6 1 1 2.</_>
        <_>
          12 7 1 1 2.</_></rects>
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
          3 2 7 6 -1.</_>
        <_>
          3 5 7 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 7 6 4 -1.</_>
        <_>
          5 7 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 15 7 -1.</_>
        <_>
          5 13 5 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 6 1 -1.</_>
        <_>
          5 14 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 8 6 -1.</_>
        <_>
          7 11 4 3 2.</_>
        <_>
          11 14 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 4 2 -1.</_>
        <_>
          6 17 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 1 4 -1.</_>
        <_>
          8 17 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 4 4 -1.</_>
        <_>
          6 11 4 2 2.</_></rects>
      <tilted>1</tilted></_>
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
          11 4 4 8 -1.</_>
        <_>
          11 8 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 1 12 -1.</_>
        <_>
          14 8 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 2 2 -1.</_>
        <_>
          0 16 1 1 2.</_>
        <_>
          1 17 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 2 9 -1.</_>
        <_>
          13 9 1 9 2.</_></rects>
      <tilted>1</tilted></_>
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
          10 14 2 3 -1.</_>
        <_>
          10 15 2 1 3.</_></rects>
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
          4 6 1 3 -1.</_>
        <_>
          4 7 1 1 3.</_></rects>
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
          6 17 2 2 -1.</_>
        <_>
          6 18 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 11 -1.</_>
        <_>
          10 6 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 2 1 -1.</_>
        <_>
          10 5 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 3 1 3 -1.</_>
        <_>
          3 4 1 1 3.</_></rects>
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
          0 3 2 8 -1.</_>
        <_>
          0 7 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 3 3 -1.</_>
        <_>
          11 4 3 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          11 5 2 2 -1.</_>
        <_>
          11 5 1 1 2.</_>
        <_>
          12 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 4 -1.</_>
        <_>
          13 3 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          2 5 12 1 -1.</_>
        <_>
          8 5 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 4 -1.</_>
        <_>
          12 1 1 4 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 2 15 4 -1.</_>
        <_>
          0 3 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 3 5 -1.</_>
        <_>
          6 15 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 2 13 -1.</_>
        <_>
          7 5 1 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 6 5 3 -1.</_>
        <_>
          2 7 5 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 1 1 4 -1.</_>
        <_>
          13 3 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 2 4 -1.</_>
        <_>
          2 14 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 6 1 -1.</_>
        <_>
          2 17 2 1 3.</_></rects>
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
          6 15 3 1 -1.</_>
        <_>
          7 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 8 -1.</_>
        <_>
          0 5 4 4 2.</_>
        <_>
          4 9 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 2 8 -1.</_>
        <_>
          4 7 2 4 2.</_></rects>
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
          9 15 2 2 -1.</_>
        <_>
          9 15 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          4 11 5 9 -1.</_>
        <_>
          4 14 5 3 3.</_></rects>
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
          4 14 6 6 -1.</_>
        <_>
          4 16 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 5 2 12 -1.</_>
        <_>
          13 5 1 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 14 2 -1.</_>
        <_>
          1 12 7 1 2.</_>
        <_>
          8 13 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 2 2 -1.</_>
        <_>
          4 3 1 1 2.</_>
        <_>
          5 4 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 8 5 6 -1.</_>
        <_>
          7 10 5 2 3.</_></rects>
      <tilted>1</tilted></_>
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
          0 18 14 2 -1.</_>
        <_>
          0 19 14 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 12 2 -1.</_>
        <_>
          3 13 6 1 2.</_>
        <_>
          9 14 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 3 12 -1.</_>
        <_>
          0 8 3 6 2.</_></rects>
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
          6 1 9 15 -1.</_>
        <_>
          9 6 3 5 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 5 2 2 -1.</_>
        <_>
          5 5 1 1 2.</_>
        <_>
          6 6 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 3 -1.</_>
        <_>
          5 1 4 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 0 5 6 -1.</_>
        <_>
          7 2 5 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 20 -1.</_>
        <_>
          13 10 2 10 2.</_></rects>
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
          8 11 4 5 -1.</_>
        <_>
          9 12 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 0 1 14 -1.</_>
        <_>
          12 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 2 20 -1.</_>
        <_>
          12 0 1 10 2.</_>
        <_>
          13 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 14 -1.</_>
        <_>
          6 0 2 7 2.</_>
        <_>
          8 7 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 4 15 -1.</_>
        <_>
          1 10 4 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 3 2 3 -1.</_>
        <_>
          3 4 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 14 6 5 -1.</_>
        <_>
          9 14 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 17 2 2 -1.</_>
        <_>
          9 17 1 1 2.</_>
        <_>
          10 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 6 3 -1.</_>
        <_>
          3 12 6 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 7 3 -1.</_>
        <_>
          4 11 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 2 6 -1.</_>
        <_>
          9 11 2 2 3.</_></rects>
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
          3 4 4 3 -1.</_>
        <_>
          4 5 2 3 2.</_></rects>
      <tilted>1</tilted></_>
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
          5 2 3 7 -1.</_>
        <_>
          6 2 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 3 2 6 -1.</_>
        <_>
          12 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 2 7 -1.</_>
        <_>
          1 12 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 12 4 -1.</_>
        <_>
          2 5 12 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 8 8 -1.</_>
        <_>
          1 3 4 4 2.</_>
        <_>
          5 7 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 4 1 -1.</_>
        <_>
          7 9 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 2 -1.</_>
        <_>
          8 7 2 1 2.</_>
        <_>
          10 8 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 4 5 -1.</_>
        <_>
          12 12 2 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 19 3 1 -1.</_>
        <_>
          10 19 1 1 3.</_></rects>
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
          3 0 4 6 -1.</_>
        <_>
          3 3 4 3 2.</_></rects>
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
          8 0 6 8 -1.</_>
        <_>
          8 4 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 4 1 -1.</_>
        <_>
          9 12 2 1 2.</_></rects>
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
          12 0 2 8 -1.</_>
        <_>
          12 4 2 4 2.</_></rects>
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
          7 16 2 4 -1.</_>
        <_>
          7 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 2 8 -1.</_>
        <_>
          13 9 1 8 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 18 3 2 -1.</_>
        <_>
          7 18 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 2 2 -1.</_>
        <_>
          0 13 1 1 2.</_>
        <_>
          1 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 6 10 -1.</_>
        <_>
          6 0 3 5 2.</_>
        <_>
          9 5 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 0 2 10 -1.</_>
        <_>
          14 0 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 3 -1.</_>
        <_>
          12 0 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 3 -1.</_>
        <_>
          12 1 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          3 15 12 3 -1.</_>
        <_>
          7 16 4 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 9 2 -1.</_>
        <_>
          7 16 3 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 3 1 -1.</_>
        <_>
          7 4 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 3 1 -1.</_>
        <_>
          7 5 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 5 3 -1.</_>
        <_>
          4 13 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 7 3 -1.</_>
        <_>
          4 13 7 1 3.</_></rects>
      <tilted>0</tilted></_>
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
          6 13 3 4 -1.</_>
        <_>
          5 14 3 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 14 1 6 -1.</_>
        <_>
          6 17 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 6 6 -1.</_>
        <_>
          4 10 6 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          8 12 4 2 -1.</_>
        <_>
          8 12 4 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 3 -1.</_>
        <_>
          13 3 1 3 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 0 4 13 -1.</_>
        <_>
          12 0 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 2 2 -1.</_>
        <_>
          1 15 1 1 2.</_>
        <_>
          2 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 4 1 -1.</_>
        <_>
          6 16 2 1 2.</_></rects>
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
          0 3 1 12 -1.</_>
        <_>
          0 9 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 1 10 -1.</_>
        <_>
          1 9 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 3 10 -1.</_>
        <_>
          13 3 1 10 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          9 17 4 1 -1.</_>
        <_>
          11 17 2 1 2.</_></rects>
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
          4 2 2 8 -1.</_>
        <_>
          4 6 2 4 2.</_></rects>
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
          6 10 3 3 -1.</_>
        <_>
          6 11 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 5 1 6 -1.</_>
        <_>
          6 7 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 18 3 1 -1.</_>
        <_>
          2 18 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 2 4 -1.</_>
        <_>
          5 15 2 2 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 1 11 3 -1.</_>
        <_>
          0 2 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 7 3 -1.</_>
        <_>
          2 5 7 1 3.</_></rects>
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
          3 2 4 3 -1.</_>
        <_>
          4 3 2 3 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 8 -1.</_>
        <_>
          0 0 5 4 2.</_>
        <_>
          5 4 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 15 7 4 -1.</_>
        <_>
          0 16 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 6 1 -1.</_>
        <_>
          9 3 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 3 5 10 -1.</_>
        <_>
          6 8 5 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 2 -1.</_>
        <_>
          9 6 2 1 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          10 8 2 7 -1.</_>
        <_>
          11 8 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 4 1 -1.</_>
        <_>
          7 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 10 4 3 -1.</_>
        <_>
          7 10 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 9 8 1 -1.</_>
        <_>
          1 9 4 1 2.</_></rects>
      <tilted>1</tilted></_>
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
          6 0 4 9 -1.</_>
        <_>
          6 3 4 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 10 16 -1.</_>
        <_>
          4 8 10 8 2.</_></rects>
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
          8 11 6 4 -1.</_>
        <_>
          8 11 3 2 2.</_>
        <_>
          11 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 4 2 16 -1.</_>
        <_>
          7 12 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 3 1 -1.</_>
        <_>
          1 17 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 16 8 1 -1.</_>
        <_>
          2 16 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 4 3 2 -1.</_>
        <_>
          13 5 1 2 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          14 1 1 6 -1.</_>
        <_>
          14 3 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 1 4 -1.</_>
        <_>
          14 1 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 6 4 -1.</_>
        <_>
          2 13 3 2 2.</_>
        <_>
          5 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 2 4 9 -1.</_>
        <_>
          12 3 2 9 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          6 7 1 12 -1.</_>
        <_>
          6 13 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 2 16 -1.</_>
        <_>
          5 4 1 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 8 4 9 -1.</_>
        <_>
          5 8 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 10 4 -1.</_>
        <_>
          0 15 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 9 -1.</_>
        <_>
          9 9 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 6 7 -1.</_>
        <_>
          9 9 2 7 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 4 2 5 -1.</_>
        <_>
          12 4 1 5 2.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          7 9 1 2 -1.</_>
        <_>
          7 10 1 1 2.</_></rects>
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
          2 0 11 6 -1.</_>
        <_>
          2 3 11 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 13 12 -1.</_>
        <_>
          1 5 13 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 3 2 3 -1.</_>
        <_>
          12 4 2 1 3.</_></rects>
      <tilted>1</tilted></_>
    <_>
      <rects>
        <_>
          12 3 2 8 -1.</_>
        <_>
          13 3 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 2 10 -1.</_>
        <_>
          13 1 1 5 2.</_>
        <_>
          14 6 1 5 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
