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
      <stageThreshold>-1.5971512347459793e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -3.3138811588287354e-02</internalNodes>
          <leafValues>
            7.7750462293624878e-01 -5.3308051824569702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 1.3835083693265915e-02</internalNodes>
          <leafValues>
            -3.2366073131561279e-01 7.4293881654739380e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 -6.8936133757233620e-03</internalNodes>
          <leafValues>
            5.5558490753173828e-01 -4.3016371130943298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -5.8829687535762787e-02</internalNodes>
          <leafValues>
            7.0824652910232544e-01 -2.8451365232467651e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 3.2749369740486145e-02</internalNodes>
          <leafValues>
            -3.1144183874130249e-01 7.0293164253234863e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 3.7576489150524139e-02</internalNodes>
          <leafValues>
            -1.7962433397769928e-01 6.4392799139022827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -1.1566468514502048e-02</internalNodes>
          <leafValues>
            5.8032250404357910e-01 -2.8359496593475342e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 -3.6831051111221313e-02</internalNodes>
          <leafValues>
            6.2469941377639771e-01 -2.3682010173797607e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-1.4864938929677010e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 -5.1760934293270111e-02</internalNodes>
          <leafValues>
            5.9449541568756104e-01 -4.1099366545677185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 2.0230028778314590e-02</internalNodes>
          <leafValues>
            -2.5823998451232910e-01 6.0800260305404663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -9.4450276810675859e-04</internalNodes>
          <leafValues>
            3.1184738874435425e-01 -5.3140491247177124e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 -1.2256667949259281e-02</internalNodes>
          <leafValues>
            4.4089978933334351e-01 -3.3846074342727661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 -2.5960624217987061e-02</internalNodes>
          <leafValues>
            6.2086158990859985e-01 -2.3997862637042999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -3.9182538166642189e-03</internalNodes>
          <leafValues>
            3.6639618873596191e-01 -2.7348360419273376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -9.3857593834400177e-02</internalNodes>
          <leafValues>
            6.7897707223892212e-01 -1.7771841585636139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 6.5919016487896442e-03</internalNodes>
          <leafValues>
            -2.3125025629997253e-01 4.3647587299346924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 2.7433358132839203e-02</internalNodes>
          <leafValues>
            -2.1688345074653625e-01 5.1973503828048706e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 1.5291678719222546e-02</internalNodes>
          <leafValues>
            -1.6626562178134918e-01 5.2104336023330688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 -5.2068121731281281e-03</internalNodes>
          <leafValues>
            2.8120633959770203e-01 -2.6993185281753540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -2.2976803593337536e-03</internalNodes>
          <leafValues>
            -7.0485681295394897e-01 1.1966363340616226e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -7.4549932032823563e-03</internalNodes>
          <leafValues>
            3.4253185987472534e-01 -2.0908209681510925e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.3365828245878220e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 1.7508251592516899e-02</internalNodes>
          <leafValues>
            -3.8720673322677612e-01 6.4088946580886841e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 4.5652277767658234e-02</internalNodes>
          <leafValues>
            -3.1032988429069519e-01 5.2877867221832275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 -2.0230314476066269e-05</internalNodes>
          <leafValues>
            2.6267713308334351e-01 -4.9958303570747375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 -1.3122718781232834e-02</internalNodes>
          <leafValues>
            4.0497696399688721e-01 -2.6606419682502747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -5.0480946898460388e-02</internalNodes>
          <leafValues>
            5.2872771024703979e-01 -2.6273089647293091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 2.2379038855433464e-02</internalNodes>
          <leafValues>
            -1.7438799142837524e-01 5.2374660968780518e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 -4.6800956130027771e-02</internalNodes>
          <leafValues>
            5.0764948129653931e-01 -2.5546696782112122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 -2.0305708050727844e-02</internalNodes>
          <leafValues>
            3.6564525961875916e-01 -2.6544383168220520e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 -9.5576308667659760e-02</internalNodes>
          <leafValues>
            4.8514911532402039e-01 -1.7298679053783417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 4.8995451070368290e-03</internalNodes>
          <leafValues>
            -2.7464476227760315e-01 3.4490078687667847e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 7.5893977191299200e-04</internalNodes>
          <leafValues>
            1.6558067500591278e-01 -5.4017293453216553e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -9.5266761491075158e-05</internalNodes>
          <leafValues>
            1.7621998488903046e-01 -3.8829711079597473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 9.8692846950143576e-04</internalNodes>
          <leafValues>
            9.6634812653064728e-02 -6.5687006711959839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 1.5239998698234558e-02</internalNodes>
          <leafValues>
            -2.0796163380146027e-01 3.3193475008010864e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.3414683490991592e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 33 -7.2051480412483215e-02</internalNodes>
          <leafValues>
            5.6407856941223145e-01 -3.7742540240287781e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 4.3653987348079681e-02</internalNodes>
          <leafValues>
            -2.3073107004165649e-01 5.4406261444091797e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 2.5060144253075123e-04</internalNodes>
          <leafValues>
            1.8076190352439880e-01 -6.3962638378143311e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 -7.9480640124529600e-05</internalNodes>
          <leafValues>
            2.0463055372238159e-01 -4.3321934342384338e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 4.2101452127099037e-03</internalNodes>
          <leafValues>
            1.4849020540714264e-01 -6.3236325979232788e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 2.8786571696400642e-02</internalNodes>
          <leafValues>
            -2.5079184770584106e-01 3.8586035370826721e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -6.9269805680960417e-04</internalNodes>
          <leafValues>
            3.2941326498985291e-01 -3.1280952692031860e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1.2116429861634970e-03</internalNodes>
          <leafValues>
            1.0339754074811935e-01 -7.2963947057723999e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 7.7051375992596149e-03</internalNodes>
          <leafValues>
            8.6702421307563782e-02 -7.7143543958663940e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 1.1509528383612633e-02</internalNodes>
          <leafValues>
            -2.1798157691955566e-01 3.5922530293464661e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 4.7370209358632565e-04</internalNodes>
          <leafValues>
            -3.1810882687568665e-01 2.1644361317157745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 -6.9262199103832245e-02</internalNodes>
          <leafValues>
            4.2685642838478088e-01 -1.8431411683559418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 -3.2913165632635355e-03</internalNodes>
          <leafValues>
            -6.3027900457382202e-01 1.1848773062229156e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 3.3894490450620651e-02</internalNodes>
          <leafValues>
            -1.4402000606060028e-01 5.7608407735824585e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 -1.8453187294653617e-05</internalNodes>
          <leafValues>
            2.0366980135440826e-01 -3.4985032677650452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 5.1580008119344711e-02</internalNodes>
          <leafValues>
            -2.3718596994876862e-01 3.3851689100265503e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1.4923999551683664e-03</internalNodes>
          <leafValues>
            2.4639144539833069e-01 -2.9013821482658386e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.4623557478189468e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 49 -3.2978300005197525e-02</internalNodes>
          <leafValues>
            6.1266422271728516e-01 -3.6155834794044495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 2.5740265846252441e-02</internalNodes>
          <leafValues>
            -2.7005952596664429e-01 4.3785783648490906e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -9.0085387229919434e-02</internalNodes>
          <leafValues>
            5.7318353652954102e-01 -1.7326065897941589e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 -2.3709731176495552e-03</internalNodes>
          <leafValues>
            2.4382689595222473e-01 -3.6439394950866699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 53 -1.9864644855260849e-03</internalNodes>
          <leafValues>
            2.4130231142044067e-01 -3.5717931389808655e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 1.5176096931099892e-02</internalNodes>
          <leafValues>
            -1.3334545493125916e-01 4.9238306283950806e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 -1.1084824800491333e-02</internalNodes>
          <leafValues>
            5.1523673534393311e-01 -1.7078644037246704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 8.2457084208726883e-03</internalNodes>
          <leafValues>
            9.2714637517929077e-02 -7.1059405803680420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 1.0463118553161621e-02</internalNodes>
          <leafValues>
            -1.5380439162254333e-01 4.4859671592712402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1.3040377758443356e-02</internalNodes>
          <leafValues>
            4.8472949862480164e-01 -1.6913579404354095e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 -2.8972775908187032e-04</internalNodes>
          <leafValues>
            2.4356330931186676e-01 -2.7287620306015015e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 -1.3093571178615093e-03</internalNodes>
          <leafValues>
            -6.9263154268264771e-01 9.2633374035358429e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -1.2424071133136749e-01</internalNodes>
          <leafValues>
            4.2460137605667114e-01 -1.5679720044136047e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 4.6595884487032890e-03</internalNodes>
          <leafValues>
            -2.1967464685440063e-01 3.5941705107688904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 -9.3465298414230347e-03</internalNodes>
          <leafValues>
            2.9067352414131165e-01 -1.9733110070228577e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 6.6797779873013496e-03</internalNodes>
          <leafValues>
            -2.0801907777786255e-01 3.5622504353523254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 1.8339571543037891e-03</internalNodes>
          <leafValues>
            1.0589198023080826e-01 -6.0645008087158203e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -4.9657053750706837e-05</internalNodes>
          <leafValues>
            1.8509112298488617e-01 -2.8545200824737549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.2776188552379608e-02</internalNodes>
          <leafValues>
            3.4196472167968750e-01 -1.6581030189990997e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 -4.5413961634039879e-03</internalNodes>
          <leafValues>
            2.6338037848472595e-01 -2.5282859802246094e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 1.5374621376395226e-02</internalNodes>
          <leafValues>
            -1.2466812133789062e-01 5.2359169721603394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 2.3180302232503891e-02</internalNodes>
          <leafValues>
            -1.0177756845951080e-01 5.1919126510620117e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>19</maxWeakCount>
      <stageThreshold>-1.3248240128159523e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 70 -1.4829868078231812e-01</internalNodes>
          <leafValues>
            6.2776571512222290e-01 -2.5408253073692322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 -7.3687136173248291e-02</internalNodes>
          <leafValues>
            4.3179237842559814e-01 -2.9075118899345398e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 -1.2708850204944611e-01</internalNodes>
          <leafValues>
            5.2032512426376343e-01 -2.2562488913536072e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 2.7223158394917846e-04</internalNodes>
          <leafValues>
            1.9682778418064117e-01 -5.4773736000061035e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -1.0250765830278397e-02</internalNodes>
          <leafValues>
            3.8848841190338135e-01 -1.8275079131126404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 4.0266707539558411e-02</internalNodes>
          <leafValues>
            -2.6407966017723083e-01 3.5501986742019653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -2.5199776887893677e-01</internalNodes>
          <leafValues>
            4.8931944370269775e-01 -1.5088118612766266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 2.0140720880590379e-04</internalNodes>
          <leafValues>
            1.2762200832366943e-01 -5.1223272085189819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 1.0632634907960892e-01</internalNodes>
          <leafValues>
            -1.8513807654380798e-01 3.5663485527038574e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 -4.3075401335954666e-03</internalNodes>
          <leafValues>
            -7.2136598825454712e-01 7.9422123730182648e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 80 3.9724153466522694e-03</internalNodes>
          <leafValues>
            8.3045832812786102e-02 -7.8332370519638062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 4.3306164443492889e-03</internalNodes>
          <leafValues>
            -1.8093392252922058e-01 3.2241365313529968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 4.3705049902200699e-03</internalNodes>
          <leafValues>
            7.5797751545906067e-02 -6.8843567371368408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 3.2594371587038040e-03</internalNodes>
          <leafValues>
            -1.6597777605056763e-01 3.5288059711456299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -5.6511617731302977e-04</internalNodes>
          <leafValues>
            2.3377667367458344e-01 -2.5816839933395386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 -2.0128882169956341e-05</internalNodes>
          <leafValues>
            1.9319796562194824e-01 -3.4751918911933899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 -1.8393697217106819e-02</internalNodes>
          <leafValues>
            3.3544683456420898e-01 -1.8360291421413422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 4.4534843415021896e-02</internalNodes>
          <leafValues>
            8.3312213420867920e-02 -7.1012431383132935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 1.0958735365420580e-03</internalNodes>
          <leafValues>
            7.8028120100498199e-02 -6.2742292881011963e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>30</maxWeakCount>
      <stageThreshold>-1.4059672616422176e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 88 2.1897755563259125e-02</internalNodes>
          <leafValues>
            -3.4982851147651672e-01 3.6447167396545410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1.4568591723218560e-04</internalNodes>
          <leafValues>
            2.4159990251064301e-01 -3.7282550334930420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 1.6188144683837891e-02</internalNodes>
          <leafValues>
            -2.4984498322010040e-01 3.0997201800346375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 6.0724932700395584e-03</internalNodes>
          <leafValues>
            1.4414767920970917e-01 -6.9345158338546753e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 2.6848688721656799e-03</internalNodes>
          <leafValues>
            -2.5328421592712402e-01 2.8932484984397888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 -1.1375377327203751e-01</internalNodes>
          <leafValues>
            4.1510975360870361e-01 -1.8830855190753937e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 4.3250247836112976e-03</internalNodes>
          <leafValues>
            -2.6715394854545593e-01 3.2780030369758606e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 95 5.4065859876573086e-04</internalNodes>
          <leafValues>
            8.5159100592136383e-02 -5.7191085815429688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 1.5596610319335014e-04</internalNodes>
          <leafValues>
            1.1451606452465057e-01 -4.9644631147384644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 -4.2219687020406127e-04</internalNodes>
          <leafValues>
            1.8427696824073792e-01 -2.9813173413276672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 -5.1349470595596358e-05</internalNodes>
          <leafValues>
            1.7789362370967865e-01 -2.9309022426605225e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 -7.0493426173925400e-03</internalNodes>
          <leafValues>
            2.9448112845420837e-01 -1.8838393688201904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 -2.5177579373121262e-02</internalNodes>
          <leafValues>
            3.7940403819084167e-01 -1.2908573448657990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 -3.5592773556709290e-01</internalNodes>
          <leafValues>
            4.9812978506088257e-01 -1.3132663071155548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 -1.2551444815471768e-03</internalNodes>
          <leafValues>
            2.1128644049167633e-01 -2.3612371087074280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 4.6507496153935790e-04</internalNodes>
          <leafValues>
            1.0965310037136078e-01 -4.1450029611587524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 -7.8633408993482590e-03</internalNodes>
          <leafValues>
            2.6654699444770813e-01 -1.8291367590427399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 -1.9789275527000427e-01</internalNodes>
          <leafValues>
            5.5356401205062866e-01 -8.5853911936283112e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 5.4258689284324646e-02</internalNodes>
          <leafValues>
            -1.7991220951080322e-01 3.4449961781501770e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 -8.1763323396444321e-03</internalNodes>
          <leafValues>
            2.8423020243644714e-01 -1.9428835809230804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 1.4260497875511646e-02</internalNodes>
          <leafValues>
            -1.3484126329421997e-01 3.7084993720054626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 109 -3.1621984671801329e-03</internalNodes>
          <leafValues>
            2.7772203087806702e-01 -1.7757776379585266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -1.9894666038453579e-03</internalNodes>
          <leafValues>
            -4.3822428584098816e-01 1.0513687878847122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 -1.1879220604896545e-02</internalNodes>
          <leafValues>
            3.3937636017799377e-01 -1.5295419096946716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 6.7108292132616043e-03</internalNodes>
          <leafValues>
            7.4523359537124634e-02 -7.1408301591873169e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 2.1867323666810989e-03</internalNodes>
          <leafValues>
            6.5941013395786285e-02 -5.5193477869033813e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 7.9750036820769310e-03</internalNodes>
          <leafValues>
            4.0888231247663498e-02 -8.5380923748016357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 3.3511994406580925e-03</internalNodes>
          <leafValues>
            -1.6849398612976074e-01 2.5039479136466980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -3.8115836214274168e-03</internalNodes>
          <leafValues>
            1.8299952149391174e-01 -2.2344914078712463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 1.0031461715698242e-03</internalNodes>
          <leafValues>
            8.6143545806407928e-02 -4.8561552166938782e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-1.4038329832255840e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 117 7.9253101721405983e-03</internalNodes>
          <leafValues>
            -2.5895521044731140e-01 5.2575755119323730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 -4.4432431459426880e-02</internalNodes>
          <leafValues>
            4.6762552857398987e-01 -1.6078697144985199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -1.0687176883220673e-01</internalNodes>
          <leafValues>
            4.2131257057189941e-01 -1.6918849945068359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 3.3941569924354553e-01</internalNodes>
          <leafValues>
            -2.1968971192836761e-01 4.9235427379608154e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 -7.2474195621907711e-04</internalNodes>
          <leafValues>
            -5.2035301923751831e-01 1.4153844118118286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 9.6791736781597137e-02</internalNodes>
          <leafValues>
            -1.4147496223449707e-01 4.1490653157234192e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1.8297700080438517e-05</internalNodes>
          <leafValues>
            2.1639771759510040e-01 -2.7583280205726624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 7.8890670556575060e-04</internalNodes>
          <leafValues>
            8.0987133085727692e-02 -4.9232667684555054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -4.7417660243809223e-04</internalNodes>
          <leafValues>
            1.3374198973178864e-01 -3.4601971507072449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 7.8609876334667206e-02</internalNodes>
          <leafValues>
            -1.4229197800159454e-01 3.1969928741455078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 126 -1.3914195820689201e-02</internalNodes>
          <leafValues>
            3.8680770993232727e-01 -1.3617131114006042e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 -1.0060753673315048e-02</internalNodes>
          <leafValues>
            2.7000513672828674e-01 -1.7114391922950745e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 -1.1483952403068542e-03</internalNodes>
          <leafValues>
            1.5173757076263428e-01 -3.2924851775169373e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 -3.7377420812845230e-03</internalNodes>
          <leafValues>
            -5.5259042978286743e-01 8.3753637969493866e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 1.1271061375737190e-02</internalNodes>
          <leafValues>
            -8.7379723787307739e-02 4.7103095054626465e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 -3.2436402980238199e-03</internalNodes>
          <leafValues>
            -4.2571124434471130e-01 9.8050475120544434e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 2.6260362938046455e-02</internalNodes>
          <leafValues>
            -1.0122955590486526e-01 4.0409973263740540e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 -2.2118354216217995e-02</internalNodes>
          <leafValues>
            3.7191486358642578e-01 -1.0552253574132919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 -1.4344421215355396e-03</internalNodes>
          <leafValues>
            -4.2895147204399109e-01 9.0133666992187500e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -5.6807249784469604e-03</internalNodes>
          <leafValues>
            2.0289304852485657e-01 -1.9718739390373230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 -2.6723055634647608e-03</internalNodes>
          <leafValues>
            2.2122716903686523e-01 -1.9632808864116669e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 -2.4962785840034485e-01</internalNodes>
          <leafValues>
            5.3918731212615967e-01 -8.0819346010684967e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1.9535273313522339e-03</internalNodes>
          <leafValues>
            -1.8395291268825531e-01 2.2506022453308105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 -9.9189374595880508e-03</internalNodes>
          <leafValues>
            4.9284803867340088e-01 -8.7300986051559448e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 1.9462078344076872e-03</internalNodes>
          <leafValues>
            -1.3732890784740448e-01 3.0448862910270691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 1.8437134567648172e-03</internalNodes>
          <leafValues>
            7.6956704258918762e-02 -5.6743973493576050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -4.0623703598976135e-01</internalNodes>
          <leafValues>
            5.8133918046951294e-01 -7.3190830647945404e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 143 -7.5480071245692670e-05</internalNodes>
          <leafValues>
            1.7497737705707550e-01 -2.2092984616756439e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 -1.3821080327033997e-02</internalNodes>
          <leafValues>
            -6.6657310724258423e-01 5.6751061230897903e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 5.9563787654042244e-03</internalNodes>
          <leafValues>
            -1.3400018215179443e-01 3.0457818508148193e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 -1.3495951890945435e-02</internalNodes>
          <leafValues>
            2.9706859588623047e-01 -1.3696357607841492e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 9.1803558170795441e-03</internalNodes>
          <leafValues>
            4.6680685132741928e-02 -7.7015990018844604e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -8.1269480288028717e-03</internalNodes>
          <leafValues>
            -6.7764562368392944e-01 4.1861597448587418e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 -7.2356509044766426e-03</internalNodes>
          <leafValues>
            4.5242333412170410e-01 -8.7753750383853912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 -1.7858613282442093e-03</internalNodes>
          <leafValues>
            -3.2187744975090027e-01 1.1049040406942368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1.1371645377948880e-03</internalNodes>
          <leafValues>
            8.4134474396705627e-02 -4.0074953436851501e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>37</maxWeakCount>
      <stageThreshold>-1.2870630621910095e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 152 -4.8938967287540436e-02</internalNodes>
          <leafValues>
            4.1014403104782104e-01 -2.7257594466209412e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 1.3739706948399544e-02</internalNodes>
          <leafValues>
            -1.7511726915836334e-01 5.0305670499801636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 -5.2905071061104536e-04</internalNodes>
          <leafValues>
            1.9930526614189148e-01 -3.2666987180709839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 3.8729505613446236e-03</internalNodes>
          <leafValues>
            -2.5139507651329041e-01 2.2916842997074127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -2.2021008771844208e-04</internalNodes>
          <leafValues>
            1.9330020248889923e-01 -3.0420958995819092e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 1.2769758701324463e-02</internalNodes>
          <leafValues>
            -2.1695591509342194e-01 2.9761773347854614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 -8.9698052033782005e-03</internalNodes>
          <leafValues>
            3.6314848065376282e-01 -1.4844915270805359e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 8.0353411613032222e-04</internalNodes>
          <leafValues>
            1.3220228254795074e-01 -4.5688870549201965e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 160 -7.0890150964260101e-03</internalNodes>
          <leafValues>
            2.7183645963668823e-01 -1.7708054184913635e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 -5.2189733833074570e-03</internalNodes>
          <leafValues>
            -6.7540019750595093e-01 8.1126950681209564e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -9.7992029041051865e-03</internalNodes>
          <leafValues>
            2.9504358768463135e-01 -1.3271588087081909e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -5.4800231009721756e-03</internalNodes>
          <leafValues>
            -5.3164881467819214e-01 6.5277263522148132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 2.8486133087426424e-03</internalNodes>
          <leafValues>
            -1.7358505725860596e-01 2.1671245992183685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 -4.2164653539657593e-02</internalNodes>
          <leafValues>
            3.4842064976692200e-01 -1.2200769037008286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -3.7489414680749178e-03</internalNodes>
          <leafValues>
            2.7204945683479309e-01 -1.4080551266670227e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 -1.1612519621849060e-02</internalNodes>
          <leafValues>
            4.6530675888061523e-01 -1.0082478076219559e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -4.8833042383193970e-03</internalNodes>
          <leafValues>
            3.3206975460052490e-01 -1.1003386229276657e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 3.4550754353404045e-03</internalNodes>
          <leafValues>
            7.4921697378158569e-02 -5.6775444746017456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -1.5395300579257309e-05</internalNodes>
          <leafValues>
            1.6012799739837646e-01 -2.7844971418380737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 3.7977872416377068e-03</internalNodes>
          <leafValues>
            7.6525039970874786e-02 -4.3044346570968628e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 -8.3124786615371704e-03</internalNodes>
          <leafValues>
            2.2203613817691803e-01 -1.5344887971878052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 3.4976317547261715e-03</internalNodes>
          <leafValues>
            -1.2543500959873199e-01 2.9982316493988037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 1.4649480581283569e-03</internalNodes>
          <leafValues>
            5.1739271730184555e-02 -6.5787547826766968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 1.1284553445875645e-02</internalNodes>
          <leafValues>
            -1.3861526548862457e-01 2.5139987468719482e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 -7.8546311706304550e-03</internalNodes>
          <leafValues>
            3.3461785316467285e-01 -1.2568007409572601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 1.0381648316979408e-03</internalNodes>
          <leafValues>
            -1.8087527155876160e-01 1.8355877697467804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 177 -7.6966378837823868e-03</internalNodes>
          <leafValues>
            2.8608977794647217e-01 -1.2188591063022614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -8.8571488857269287e-02</internalNodes>
          <leafValues>
            4.8621100187301636e-01 -7.6872557401657104e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 -1.0380625724792480e-02</internalNodes>
          <leafValues>
            1.7844842374324799e-01 -2.5638809800148010e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 3.9886370301246643e-02</internalNodes>
          <leafValues>
            4.6082366257905960e-02 -7.1740674972534180e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 1.1126739904284477e-02</internalNodes>
          <leafValues>
            -1.3487020134925842e-01 2.6398938894271851e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -1.3758522272109985e-01</internalNodes>
          <leafValues>
            3.9440166950225830e-01 -8.9875191450119019e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 4.0437141433358192e-03</internalNodes>
          <leafValues>
            -1.2160853296518326e-01 2.7721276879310608e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 3.1836996786296368e-03</internalNodes>
          <leafValues>
            6.5282121300697327e-02 -5.1366537809371948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 -2.1250722056720406e-05</internalNodes>
          <leafValues>
            1.0514120012521744e-01 -2.8888016939163208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 2.3603886365890503e-03</internalNodes>
          <leafValues>
            6.2352731823921204e-02 -4.6305391192436218e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -1.3003397732973099e-02</internalNodes>
          <leafValues>
            3.0629482865333557e-01 -1.0347910970449448e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>43</maxWeakCount>
      <stageThreshold>-1.2865128852427006e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 1.4142893254756927e-02</internalNodes>
          <leafValues>
            -3.3166831731796265e-01 3.3233234286308289e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 1.0769292712211609e-02</internalNodes>
          <leafValues>
            -1.7262777686119080e-01 4.5178085565567017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 5.7269241660833359e-03</internalNodes>
          <leafValues>
            -1.1973753571510315e-01 4.4005855917930603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -7.8896351624280214e-05</internalNodes>
          <leafValues>
            1.0242976248264313e-01 -4.0862891077995300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 -1.1195448460057378e-03</internalNodes>
          <leafValues>
            -3.8671150803565979e-01 1.2838287651538849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -7.6733622699975967e-03</internalNodes>
          <leafValues>
            3.3307823538780212e-01 -1.4020632207393646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 7.5830088462680578e-04</internalNodes>
          <leafValues>
            -2.0910392701625824e-01 2.0791076123714447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -1.8453187294653617e-05</internalNodes>
          <leafValues>
            1.5548451244831085e-01 -3.4832993149757385e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 195 -5.6566361337900162e-02</internalNodes>
          <leafValues>
            -6.2862867116928101e-01 5.4994285106658936e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 3.6458112299442291e-03</internalNodes>
          <leafValues>
            6.2258295714855194e-02 -5.4461801052093506e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 -3.7690257886424661e-04</internalNodes>
          <leafValues>
            1.2121179699897766e-01 -2.9743674397468567e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 -2.8176795691251755e-02</internalNodes>
          <leafValues>
            3.3233958482742310e-01 -1.2960925698280334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 2.1404805593192577e-03</internalNodes>
          <leafValues>
            -1.7511394619941711e-01 2.3604527115821838e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 5.2396953105926514e-04</internalNodes>
          <leafValues>
            9.4697564840316772e-02 -3.8792160153388977e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 2.2075907327234745e-03</internalNodes>
          <leafValues>
            1.0319010913372040e-01 -3.7393218278884888e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 3.8298731669783592e-03</internalNodes>
          <leafValues>
            -1.2971897423267365e-01 2.6379221677780151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 2.2173723205924034e-02</internalNodes>
          <leafValues>
            -8.2350082695484161e-02 4.5274239778518677e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -1.5125761274248362e-03</internalNodes>
          <leafValues>
            2.6464974880218506e-01 -1.1969964951276779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 7.0375981740653515e-03</internalNodes>
          <leafValues>
            -1.7626038193702698e-01 2.4915137887001038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -7.8104749321937561e-02</internalNodes>
          <leafValues>
            -6.1125433444976807e-01 5.5546961724758148e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 -1.2088180519640446e-03</internalNodes>
          <leafValues>
            -4.5692956447601318e-01 6.8870976567268372e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 -6.5501620993018150e-03</internalNodes>
          <leafValues>
            3.4864622354507446e-01 -9.5582775771617889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 -2.8492556884884834e-02</internalNodes>
          <leafValues>
            3.2862019538879395e-01 -9.7818031907081604e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 1.5024023014120758e-04</internalNodes>
          <leafValues>
            1.1572536081075668e-01 -3.0314508080482483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -1.7311016097664833e-02</internalNodes>
          <leafValues>
            -3.6394268274307251e-01 8.8393896818161011e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 1.3314038515090942e-02</internalNodes>
          <leafValues>
            3.9549559354782104e-02 -7.3006540536880493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 2.3262852337211370e-03</internalNodes>
          <leafValues>
            -1.5634301304817200e-01 1.9405145943164825e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -4.4542446732521057e-02</internalNodes>
          <leafValues>
            2.9141527414321899e-01 -1.2326979637145996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 1.9856109283864498e-03</internalNodes>
          <leafValues>
            -1.3070015609264374e-01 2.3949259519577026e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -8.5104657337069511e-03</internalNodes>
          <leafValues>
            3.1244340538978577e-01 -1.0549474507570267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 -1.6257627867162228e-03</internalNodes>
          <leafValues>
            1.4818075299263000e-01 -2.2742624580860138e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -5.2982813213020563e-04</internalNodes>
          <leafValues>
            -4.0212014317512512e-01 8.2447260618209839e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 -1.7200565707753412e-05</internalNodes>
          <leafValues>
            1.4549584686756134e-01 -2.1374879777431488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 -1.9898767769336700e-01</internalNodes>
          <leafValues>
            3.2947656512260437e-01 -1.0079637169837952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 1.0064761154353619e-02</internalNodes>
          <leafValues>
            -1.2016346305608749e-01 2.7862280607223511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 -2.7014154940843582e-02</internalNodes>
          <leafValues>
            -4.9388730525970459e-01 6.8446688354015350e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 2.3656677454710007e-02</internalNodes>
          <leafValues>
            -8.0182701349258423e-02 4.4495362043380737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 6.6927135922014713e-03</internalNodes>
          <leafValues>
            5.7516634464263916e-02 -5.5294871330261230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 -5.1527145842555910e-05</internalNodes>
          <leafValues>
            1.2759546935558319e-01 -2.3144310712814331e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 3.9768158458173275e-03</internalNodes>
          <leafValues>
            5.7631637901067734e-02 -4.6679025888442993e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -7.6261172071099281e-03</internalNodes>
          <leafValues>
            1.7687058448791504e-01 -1.5239232778549194e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -5.1125409081578255e-03</internalNodes>
          <leafValues>
            2.0247410237789154e-01 -1.4491854608058929e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 229 5.3499601781368256e-02</internalNodes>
          <leafValues>
            -1.0131613165140152e-01 2.8568729758262634e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.3136384878307581e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 230 1.6605075448751450e-02</internalNodes>
          <leafValues>
            -2.2106797993183136e-01 4.8269000649452209e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 -1.0628763586282730e-02</internalNodes>
          <leafValues>
            3.8451153039932251e-01 -1.7971004545688629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 3.4275874495506287e-03</internalNodes>
          <leafValues>
            -1.7777810990810394e-01 2.6722294092178345e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 1.6574960201978683e-02</internalNodes>
          <leafValues>
            -2.0073871314525604e-01 2.1470932662487030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 2.0092674531042576e-03</internalNodes>
          <leafValues>
            -1.5537294745445251e-01 3.2455632090568542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 1.6955589875578880e-02</internalNodes>
          <leafValues>
            1.3041445612907410e-01 -4.0200030803680420e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 7.2313603013753891e-03</internalNodes>
          <leafValues>
            6.1259116977453232e-02 -6.3013464212417603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 -6.1245718970894814e-03</internalNodes>
          <leafValues>
            3.2284465432167053e-01 -1.1061889678239822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 -5.3599831881001592e-04</internalNodes>
          <leafValues>
            -4.5874425768852234e-01 6.8706706166267395e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 -3.9955881220521405e-05</internalNodes>
          <leafValues>
            1.5069732069969177e-01 -2.5686392188072205e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -1.5803400310687721e-04</internalNodes>
          <leafValues>
            1.3063947856426239e-01 -2.8067713975906372e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 8.8897394016385078e-03</internalNodes>
          <leafValues>
            5.9095021337270737e-02 -5.0554978847503662e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 1.3800763990730047e-03</internalNodes>
          <leafValues>
            -1.6241414844989777e-01 2.3066450655460358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -1.3213885948061943e-02</internalNodes>
          <leafValues>
            2.6628196239471436e-01 -1.9162306189537048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 7.9703219234943390e-03</internalNodes>
          <leafValues>
            -8.0532029271125793e-02 4.8449519276618958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -1.4484821818768978e-02</internalNodes>
          <leafValues>
            2.1627210080623627e-01 -2.4917913973331451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 2.8642015531659126e-03</internalNodes>
          <leafValues>
            -1.6180297732353210e-01 2.4907982349395752e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 247 -2.0858666393905878e-03</internalNodes>
          <leafValues>
            2.6447820663452148e-01 -1.3888570666313171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 2.3136107251048088e-02</internalNodes>
          <leafValues>
            -1.4641013741493225e-01 2.5143730640411377e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 1.2930575758218765e-04</internalNodes>
          <leafValues>
            1.0894645005464554e-01 -3.5689473152160645e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 -7.2450526058673859e-03</internalNodes>
          <leafValues>
            -5.5235069990158081e-01 5.2410688251256943e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 -5.7799794012680650e-04</internalNodes>
          <leafValues>
            1.7642761766910553e-01 -1.7271050810813904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 8.0053042620420456e-03</internalNodes>
          <leafValues>
            7.0720411837100983e-02 -5.1067262887954712e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 -6.1829443438909948e-05</internalNodes>
          <leafValues>
            1.2443795800209045e-01 -2.4158531427383423e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 -1.1242222040891647e-02</internalNodes>
          <leafValues>
            -7.2871381044387817e-01 3.6504492163658142e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -8.3776125684380531e-03</internalNodes>
          <leafValues>
            1.7234072089195251e-01 -1.6162143647670746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 7.1166257839649916e-04</internalNodes>
          <leafValues>
            -1.9669252634048462e-01 1.6033436357975006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 7.1350894868373871e-03</internalNodes>
          <leafValues>
            4.6103257685899734e-02 -5.8496135473251343e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -1.7323741316795349e-01</internalNodes>
          <leafValues>
            -7.9064053297042847e-01 2.7631418779492378e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -1.4160228893160820e-02</internalNodes>
          <leafValues>
            -3.8211601972579956e-01 6.5920427441596985e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 -3.8769334554672241e-02</internalNodes>
          <leafValues>
            2.2622801363468170e-01 -1.1407236754894257e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 1.4421087689697742e-03</internalNodes>
          <leafValues>
            -1.6466718912124634e-01 1.8702822923660278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 -3.9438321255147457e-04</internalNodes>
          <leafValues>
            -2.7066409587860107e-01 1.0034462809562683e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 -3.4702690318226814e-03</internalNodes>
          <leafValues>
            2.0639218389987946e-01 -1.2812685966491699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 -4.0796414396027103e-05</internalNodes>
          <leafValues>
            1.2859311699867249e-01 -2.0935703814029694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 265 5.0429895054548979e-04</internalNodes>
          <leafValues>
            9.1213464736938477e-02 -3.0731001496315002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -1.0997336357831955e-03</internalNodes>
          <leafValues>
            1.1034590750932693e-01 -2.2152848541736603e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 8.0060455948114395e-03</internalNodes>
          <leafValues>
            -8.8553778827190399e-02 3.0586513876914978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 1.0713007301092148e-02</internalNodes>
          <leafValues>
            -6.5451852977275848e-02 4.2438465356826782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 3.1439890153706074e-03</internalNodes>
          <leafValues>
            3.9522185921669006e-02 -6.9909077882766724e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 -5.1728198304772377e-03</internalNodes>
          <leafValues>
            2.8360804915428162e-01 -1.0182220488786697e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -3.2920506782829762e-03</internalNodes>
          <leafValues>
            -4.0913355350494385e-01 6.9996118545532227e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 3.6842958070337772e-03</internalNodes>
          <leafValues>
            -9.0160109102725983e-02 2.9087916016578674e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 -3.1596299260854721e-02</internalNodes>
          <leafValues>
            -7.5462359189987183e-01 3.6632921546697617e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 -1.1484695598483086e-02</internalNodes>
          <leafValues>
            -3.9495220780372620e-01 5.2787899971008301e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 3.3207261562347412e-01</internalNodes>
          <leafValues>
            2.8239091858267784e-02 -7.5847470760345459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 4.2027316987514496e-02</internalNodes>
          <leafValues>
            2.3048860952258110e-02 -8.0998218059539795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 -2.1330358460545540e-02</internalNodes>
          <leafValues>
            -8.9925819635391235e-01 1.8438315019011497e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 7.8671297524124384e-04</internalNodes>
          <leafValues>
            -2.0015484094619751e-01 1.1727758496999741e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>51</maxWeakCount>
      <stageThreshold>-1.2295361310243607e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 279 -9.9445842206478119e-03</internalNodes>
          <leafValues>
            3.9993813633918762e-01 -2.7123978734016418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 -3.9164375513792038e-02</internalNodes>
          <leafValues>
            3.3786201477050781e-01 -2.1182915568351746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 -6.0957532696193084e-05</internalNodes>
          <leafValues>
            2.1111047267913818e-01 -2.5366508960723877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 282 6.0213222168385983e-03</internalNodes>
          <leafValues>
            -2.2131505608558655e-01 2.3334199190139771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 283 5.1207710057497025e-03</internalNodes>
          <leafValues>
            -1.6590125858783722e-01 2.9802548885345459e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 284 -7.2791654383763671e-04</internalNodes>
          <leafValues>
            1.8733999133110046e-01 -3.2574635744094849e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 -1.6111503355205059e-03</internalNodes>
          <leafValues>
            -4.6701222658157349e-01 3.3416606485843658e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 285 1.5514928847551346e-02</internalNodes>
          <leafValues>
            -1.6474120318889618e-01 2.6337158679962158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 286 -4.2720213532447815e-03</internalNodes>
          <leafValues>
            3.5423326492309570e-01 -7.9931862652301788e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 287 7.7146955300122499e-04</internalNodes>
          <leafValues>
            6.4703494310379028e-02 -4.6585598587989807e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 288 -5.7800933718681335e-03</internalNodes>
          <leafValues>
            3.5344195365905762e-01 -8.3000972867012024e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 289 2.6906821876764297e-03</internalNodes>
          <leafValues>
            -1.2006562948226929e-01 2.6190146803855896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 -7.2271032258868217e-03</internalNodes>
          <leafValues>
            3.7340775132179260e-01 -8.1517986953258514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 291 -3.1566978432238102e-03</internalNodes>
          <leafValues>
            -3.6934950947761536e-01 8.7038241326808929e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 292 6.7780376411974430e-03</internalNodes>
          <leafValues>
            4.4309206306934357e-02 -5.5895155668258667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 293 2.4737082421779633e-03</internalNodes>
          <leafValues>
            -1.8272446095943451e-01 1.5160861611366272e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 294 -3.8856841623783112e-02</internalNodes>
          <leafValues>
            -4.3748190999031067e-01 7.3278628289699554e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 295 -3.9026039303280413e-04</internalNodes>
          <leafValues>
            -3.1703755259513855e-01 8.7520159780979156e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 296 -1.0326167568564415e-02</internalNodes>
          <leafValues>
            2.2348268330097198e-01 -1.2743552029132843e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 297 2.9801297932863235e-03</internalNodes>
          <leafValues>
            -1.1471220105886459e-01 2.8345957398414612e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 298 -1.5307862777262926e-03</internalNodes>
          <leafValues>
            -2.9256880283355713e-01 9.6000827848911285e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 299 -6.1876261606812477e-03</internalNodes>
          <leafValues>
            2.5872603058815002e-01 -1.0840329527854919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 300 -5.2991228585597128e-05</internalNodes>
          <leafValues>
            1.3428731262683868e-01 -2.2490903735160828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 301 1.5789531171321869e-02</internalNodes>
          <leafValues>
            -9.2164084315299988e-02 3.0027452111244202e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 302 -5.5371975898742676e-01</internalNodes>
          <leafValues>
            4.7722035646438599e-01 -5.5971983820199966e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 303 3.5552661865949631e-03</internalNodes>
          <leafValues>
            -1.3572935760021210e-01 2.1475815773010254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 304 -2.1266184747219086e-02</internalNodes>
          <leafValues>
            -7.5887072086334229e-01 3.2443642616271973e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 305 9.5040473388507962e-04</internalNodes>
          <leafValues>
            -1.2382082641124725e-01 2.0136411488056183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 306 -5.1975292153656483e-03</internalNodes>
          <leafValues>
            3.9050018787384033e-01 -8.8300324976444244e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 307 -4.2606532573699951e-01</internalNodes>
          <leafValues>
            3.6311885714530945e-01 -6.9745197892189026e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 308 -3.9914585649967194e-03</internalNodes>
          <leafValues>
            1.8012234568595886e-01 -1.7558115720748901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 309 -1.6167140565812588e-03</internalNodes>
          <leafValues>
            1.7377229034900665e-01 -1.6165159642696381e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 310 2.1577280014753342e-02</internalNodes>
          <leafValues>
            -1.2171824276447296e-01 2.3046544194221497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 311 -2.1068633941467851e-05</internalNodes>
          <leafValues>
            1.1314430832862854e-01 -2.3835913836956024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 312 2.0131370984017849e-03</internalNodes>
          <leafValues>
            -1.2320800870656967e-01 2.2595421969890594e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 313 -1.5148738026618958e-01</internalNodes>
          <leafValues>
            4.0022397041320801e-01 -6.4379490911960602e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 314 1.3971420703455806e-03</internalNodes>
          <leafValues>
            -1.5426145493984222e-01 1.6280309855937958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -3.2873463630676270e-01</internalNodes>
          <leafValues>
            2.9592835903167725e-01 -9.9289618432521820e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 316 -1.4451264869421721e-03</internalNodes>
          <leafValues>
            1.4389757812023163e-01 -2.3317787051200867e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 317 -2.5404430925846100e-03</internalNodes>
          <leafValues>
            2.3822526633739471e-01 -1.0982331633567810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 318 -1.9083072402281687e-05</internalNodes>
          <leafValues>
            1.2949660420417786e-01 -2.2357766330242157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 319 -5.6274817325174809e-04</internalNodes>
          <leafValues>
            -3.5079804062843323e-01 7.3967508971691132e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 320 -1.1297379620373249e-02</internalNodes>
          <leafValues>
            2.5850713253021240e-01 -9.3999154865741730e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 321 -9.1120209544897079e-03</internalNodes>
          <leafValues>
            -6.0839384794235229e-01 4.0361266583204269e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 322 1.9341625738888979e-03</internalNodes>
          <leafValues>
            -9.2028766870498657e-02 2.4462693929672241e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 323 -1.0314780473709106e-01</internalNodes>
          <leafValues>
            -7.0291292667388916e-01 3.9614655077457428e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 324 1.6215312061831355e-03</internalNodes>
          <leafValues>
            4.8775587230920792e-02 -4.0090188384056091e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 325 -5.3133117035031319e-03</internalNodes>
          <leafValues>
            3.5317930579185486e-01 -6.7461386322975159e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 326 3.9181904867291451e-03</internalNodes>
          <leafValues>
            -6.4452014863491058e-02 3.3196735382080078e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 327 5.5348589085042477e-03</internalNodes>
          <leafValues>
            9.0764150023460388e-02 -2.9882517457008362e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 328 -3.7102769128978252e-03</internalNodes>
          <leafValues>
            3.5923853516578674e-01 -7.8550480306148529e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>59</maxWeakCount>
      <stageThreshold>-1.2246160814538598e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 329 -1.0338030755519867e-01</internalNodes>
          <leafValues>
            3.2257133722305298e-01 -2.4696534872055054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 330 -1.5595979988574982e-02</internalNodes>
          <leafValues>
            3.2865729928016663e-01 -1.5564055740833282e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -1.4870555140078068e-02</internalNodes>
          <leafValues>
            -4.2541122436523438e-01 1.1659326404333115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 332 -2.7922779554501176e-04</internalNodes>
          <leafValues>
            1.4005541801452637e-01 -3.1069099903106689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 333 -2.6311140507459641e-02</internalNodes>
          <leafValues>
            2.9992088675498962e-01 -1.5061758458614349e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 334 2.4539476726204157e-03</internalNodes>
          <leafValues>
            -1.6832040250301361e-01 2.5009191036224365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 335 -7.9131294041872025e-03</internalNodes>
          <leafValues>
            -7.2403484582901001e-01 1.5086784027516842e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 336 6.6271331161260605e-03</internalNodes>
          <leafValues>
            7.3920927941799164e-02 -4.4598731398582458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 337 2.9837556648999453e-03</internalNodes>
          <leafValues>
            -1.1027410626411438e-01 3.0457156896591187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 338 5.1952002104371786e-04</internalNodes>
          <leafValues>
            1.1034020781517029e-01 -4.2970412969589233e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 339 -6.9169783964753151e-03</internalNodes>
          <leafValues>
            -5.9380686283111572e-01 1.9894951954483986e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 340 3.5139553248882294e-02</internalNodes>
          <leafValues>
            5.0615310668945312e-02 -5.8579945564270020e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 341 4.6114725992083549e-03</internalNodes>
          <leafValues>
            -1.0208235681056976e-01 2.7031481266021729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 342 -2.8974262997508049e-02</internalNodes>
          <leafValues>
            -2.9738175868988037e-01 1.0619097203016281e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 343 -2.8798449784517288e-04</internalNodes>
          <leafValues>
            1.2748086452484131e-01 -2.1797524392604828e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 344 -1.7841817811131477e-02</internalNodes>
          <leafValues>
            2.0429682731628418e-01 -1.4774492383003235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 345 3.3765123225748539e-03</internalNodes>
          <leafValues>
            -1.1858297884464264e-01 2.8985279798507690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 346 4.4412959367036819e-02</internalNodes>
          <leafValues>
            -5.2310209721326828e-02 5.1673203706741333e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 347 8.2803179975599051e-04</internalNodes>
          <leafValues>
            7.2943627834320068e-02 -3.8033312559127808e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 348 -3.2883938401937485e-03</internalNodes>
          <leafValues>
            -5.7831889390945435e-01 4.1472721844911575e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 349 -9.2169269919395447e-04</internalNodes>
          <leafValues>
            1.1360599845647812e-01 -2.2764410078525543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 350 -1.1801285669207573e-02</internalNodes>
          <leafValues>
            -7.8345298767089844e-01 3.3114414662122726e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 351 -2.0418509840965271e-01</internalNodes>
          <leafValues>
            5.5554276704788208e-01 -5.1617711782455444e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 352 -3.7399530410766602e-01</internalNodes>
          <leafValues>
            5.7125735282897949e-01 -4.4601857662200928e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 353 1.0797572322189808e-03</internalNodes>
          <leafValues>
            -1.0022053867578506e-01 2.5817108154296875e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 354 1.4305778313428164e-03</internalNodes>
          <leafValues>
            -1.1106882989406586e-01 2.2458359599113464e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 355 2.8472725301980972e-02</internalNodes>
          <leafValues>
            5.2932035177946091e-02 -5.3787755966186523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 356 5.7259085588157177e-03</internalNodes>
          <leafValues>
            -1.6361202299594879e-01 1.6940331459045410e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -4.4906973838806152e-01</internalNodes>
          <leafValues>
            3.4186273813247681e-01 -7.8451946377754211e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 357 -5.4111806093715131e-05</internalNodes>
          <leafValues>
            1.2952460348606110e-01 -2.0038428902626038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 358 3.5865041427314281e-03</internalNodes>
          <leafValues>
            3.9478093385696411e-02 -5.7470965385437012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 359 3.1827143393456936e-03</internalNodes>
          <leafValues>
            -9.5747902989387512e-02 2.6443806290626526e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 360 6.9879377260804176e-03</internalNodes>
          <leafValues>
            -1.1907754093408585e-01 2.0408321917057037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 361 -1.6248326748609543e-02</internalNodes>
          <leafValues>
            -6.9391947984695435e-01 3.5677541047334671e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 362 -1.2512460816651583e-03</internalNodes>
          <leafValues>
            1.7108739912509918e-01 -1.2747716903686523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 363 2.0213355310261250e-03</internalNodes>
          <leafValues>
            -8.8321067392826080e-02 2.4527427554130554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 364 1.6280016861855984e-03</internalNodes>
          <leafValues>
            7.4014365673065186e-02 -2.9777282476425171e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -5.4254502058029175e-01</internalNodes>
          <leafValues>
            4.8357215523719788e-01 -4.2674601078033447e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 366 -6.8005481734871864e-03</internalNodes>
          <leafValues>
            3.2501769065856934e-01 -6.7962080240249634e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 367 2.4871458299458027e-03</internalNodes>
          <leafValues>
            -1.1176220327615738e-01 1.8220795691013336e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 368 1.4132481301203370e-03</internalNodes>
          <leafValues>
            -1.7680318653583527e-01 1.2928424775600433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 369 -1.9595839548856020e-03</internalNodes>
          <leafValues>
            2.4079731106758118e-01 -1.0430688410997391e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 370 -4.9918133299797773e-04</internalNodes>
          <leafValues>
            -3.2014474272727966e-01 7.3512569069862366e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 371 4.3888213112950325e-03</internalNodes>
          <leafValues>
            -4.8200186342000961e-02 4.7342380881309509e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 372 -7.6646707020699978e-03</internalNodes>
          <leafValues>
            -5.3008252382278442e-01 4.0311980992555618e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 373 4.1110403835773468e-03</internalNodes>
          <leafValues>
            -1.2408588081598282e-01 1.7532962560653687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 374 -1.5066871047019958e-01</internalNodes>
          <leafValues>
            1.5777997672557831e-01 -1.3990443944931030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 375 3.0810972675681114e-03</internalNodes>
          <leafValues>
            -8.7364062666893005e-02 2.5484856963157654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 376 -1.2973120901733637e-03</internalNodes>
          <leafValues>
            -2.8993481397628784e-01 8.1571802496910095e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 377 -3.5375684965401888e-03</internalNodes>
          <leafValues>
            1.9450582563877106e-01 -1.1810324341058731e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 378 -1.9326196706970222e-05</internalNodes>
          <leafValues>
            1.1114721745252609e-01 -2.1607497334480286e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 379 -5.1842566579580307e-02</internalNodes>
          <leafValues>
            -9.8645424842834473e-01 1.8991675227880478e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 380 4.6699658036231995e-02</internalNodes>
          <leafValues>
            2.1806644275784492e-02 -6.8606323003768921e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 381 -4.5203659683465958e-03</internalNodes>
          <leafValues>
            2.7580666542053223e-01 -8.3345502614974976e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 382 -3.4212474711239338e-03</internalNodes>
          <leafValues>
            -4.1180843114852905e-01 5.8106657117605209e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 383 1.2342776171863079e-03</internalNodes>
          <leafValues>
            -8.1667385995388031e-02 2.5451096892356873e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 384 -6.8694185756612569e-05</internalNodes>
          <leafValues>
            9.2205584049224854e-02 -2.2271575033664703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 385 1.6274672001600266e-02</internalNodes>
          <leafValues>
            -3.4454740583896637e-02 5.9930503368377686e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 386 -6.5054818987846375e-02</internalNodes>
          <leafValues>
            -4.1170781850814819e-01 5.3926903754472733e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>66</maxWeakCount>
      <stageThreshold>-1.2094478178769350e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 387 -6.9033965468406677e-02</internalNodes>
          <leafValues>
            3.0130770802497864e-01 -2.6545968651771545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 1.2776129879057407e-03</internalNodes>
          <leafValues>
            -2.3775424063205719e-01 2.4718864262104034e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 389 7.1276016533374786e-03</internalNodes>
          <leafValues>
            -1.2702313065528870e-01 3.6894053220748901e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 390 5.4745689034461975e-02</internalNodes>
          <leafValues>
            -1.6730362176895142e-01 2.7340036630630493e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 391 -1.5281053259968758e-02</internalNodes>
          <leafValues>
            2.9805216193199158e-01 -1.2706172466278076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 392 -4.8449306632392108e-04</internalNodes>
          <leafValues>
            1.0716058313846588e-01 -2.9938945174217224e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -4.9957010196521878e-04</internalNodes>
          <leafValues>
            -3.8835537433624268e-01 9.6792951226234436e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 393 -5.8514572679996490e-02</internalNodes>
          <leafValues>
            -3.7909755110740662e-01 7.3336258530616760e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 394 -4.4281166046857834e-03</internalNodes>
          <leafValues>
            1.9882948696613312e-01 -1.3031698763370514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 395 -1.9942070139222778e-05</internalNodes>
          <leafValues>
            1.0060438513755798e-01 -2.4049296975135803e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 396 4.6873679384589195e-03</internalNodes>
          <leafValues>
            4.7019448131322861e-02 -5.1213264465332031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -3.2895755022764206e-02</internalNodes>
          <leafValues>
            -4.4588744640350342e-01 5.4812997579574585e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 397 -7.7556935139000416e-03</internalNodes>
          <leafValues>
            3.0776119232177734e-01 -8.4016934037208557e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 398 -2.2674398496747017e-03</internalNodes>
          <leafValues>
            -3.6815944314002991e-01 6.7861922085285187e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 399 -1.0302762500941753e-02</internalNodes>
          <leafValues>
            -7.9161071777343750e-01 2.5825073942542076e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 400 -1.5354733914136887e-03</internalNodes>
          <leafValues>
            2.7184388041496277e-01 -9.2955328524112701e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 401 -7.0618577301502228e-03</internalNodes>
          <leafValues>
            1.6346050798892975e-01 -1.6278126835823059e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 402 8.1209139898419380e-03</internalNodes>
          <leafValues>
            -6.6006436944007874e-02 3.6412805318832397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 403 4.5508509501814842e-03</internalNodes>
          <leafValues>
            5.6212496012449265e-02 -4.4331037998199463e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 404 -1.9285476810182445e-05</internalNodes>
          <leafValues>
            1.0305733233690262e-01 -2.0067498087882996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 405 -1.1211159639060497e-02</internalNodes>
          <leafValues>
            2.1255038678646088e-01 -1.1963219940662384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 406 1.5080305747687817e-03</internalNodes>
          <leafValues>
            -1.6558939218521118e-01 1.4878681302070618e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 407 -8.5792122408747673e-03</internalNodes>
          <leafValues>
            2.8926110267639160e-01 -9.4468250870704651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 408 -5.7612953241914511e-04</internalNodes>
          <leafValues>
            -3.2137444615364075e-01 7.6111845672130585e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 409 6.4142118208110332e-04</internalNodes>
          <leafValues>
            -1.0685611516237259e-01 2.1106852591037750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 410 2.3681122809648514e-02</internalNodes>
          <leafValues>
            2.9935164377093315e-02 -8.0010229349136353e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 411 -2.7586021460592747e-03</internalNodes>
          <leafValues>
            1.6849091649055481e-01 -1.2655770778656006e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 412 -7.1864924393594265e-03</internalNodes>
          <leafValues>
            -4.5937928557395935e-01 4.7772038727998734e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 413 -1.8655177950859070e-01</internalNodes>
          <leafValues>
            -8.5314196348190308e-01 2.0430808886885643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 414 2.2752708755433559e-03</internalNodes>
          <leafValues>
            -9.1619648039340973e-02 2.3326122760772705e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 415 1.8414773512631655e-04</internalNodes>
          <leafValues>
            7.9887747764587402e-02 -2.7041825652122498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 416 1.5110414475202560e-02</internalNodes>
          <leafValues>
            5.7403113692998886e-02 -3.5075432062149048e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 417 -1.6456046700477600e-01</internalNodes>
          <leafValues>
            -7.5409179925918579e-01 2.5545530021190643e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -7.6907262206077576e-02</internalNodes>
          <leafValues>
            -4.7703653573989868e-01 3.7792749702930450e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 419 1.9474688451737165e-03</internalNodes>
          <leafValues>
            -1.6852095723152161e-01 1.2470249831676483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 420 -4.5035984367132187e-03</internalNodes>
          <leafValues>
            2.7660420536994934e-01 -7.6624579727649689e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 421 1.6772232949733734e-02</internalNodes>
          <leafValues>
            4.9273371696472168e-02 -5.0293558835983276e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 422 3.1687775626778603e-03</internalNodes>
          <leafValues>
            -1.0720138996839523e-01 2.2600249946117401e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 423 1.5968948602676392e-02</internalNodes>
          <leafValues>
            -6.8839073181152344e-02 3.3961933851242065e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 424 -5.1004004490096122e-05</internalNodes>
          <leafValues>
            1.0127810388803482e-01 -2.3373134434223175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 425 2.2108361008577049e-04</internalNodes>
          <leafValues>
            9.5370292663574219e-02 -2.2098720073699951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 426 4.3949052691459656e-02</internalNodes>
          <leafValues>
            3.0683584511280060e-02 -6.1144584417343140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 427 -1.7913632094860077e-02</internalNodes>
          <leafValues>
            1.8503551185131073e-01 -1.1318001151084900e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 428 -3.9267823100090027e-02</internalNodes>
          <leafValues>
            4.6938994526863098e-01 -5.5061485618352890e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 429 -3.2915183692239225e-04</internalNodes>
          <leafValues>
            -2.2729767858982086e-01 1.0259073227643967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 430 5.8768189046531916e-04</internalNodes>
          <leafValues>
            -1.6569769382476807e-01 1.2484069913625717e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 431 5.9552226215600967e-02</internalNodes>
          <leafValues>
            3.3365014940500259e-02 -6.0735934972763062e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 432 -4.1340515017509460e-03</internalNodes>
          <leafValues>
            -4.2423337697982788e-01 4.1100524365901947e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 433 -3.4898929880000651e-04</internalNodes>
          <leafValues>
            -2.1864974498748779e-01 8.4715068340301514e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 434 -9.9799153394997120e-04</internalNodes>
          <leafValues>
            1.0973460972309113e-01 -1.7316374182701111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 435 4.8349336721003056e-03</internalNodes>
          <leafValues>
            -8.3095543086528778e-02 2.6214763522148132e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 436 -3.2739432062953711e-03</internalNodes>
          <leafValues>
            1.6639357805252075e-01 -1.2486587464809418e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 437 5.6586898863315582e-03</internalNodes>
          <leafValues>
            3.1849604099988937e-02 -6.0452848672866821e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 2.3941709659993649e-03</internalNodes>
          <leafValues>
            -7.9084806144237518e-02 2.5758144259452820e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 -8.2955844700336456e-03</internalNodes>
          <leafValues>
            3.9566922187805176e-01 -4.1821841150522232e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 439 1.9256501691415906e-03</internalNodes>
          <leafValues>
            -1.2274864315986633e-01 1.5471526980400085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 440 2.6410299539566040e-01</internalNodes>
          <leafValues>
            -5.6281033903360367e-02 4.6253049373626709e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 441 8.6427852511405945e-03</internalNodes>
          <leafValues>
            4.4340487569570541e-02 -5.1054430007934570e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 442 4.9972403794527054e-03</internalNodes>
          <leafValues>
            -6.7683890461921692e-02 2.7605405449867249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -5.3047831170260906e-03</internalNodes>
          <leafValues>
            -2.3555773496627808e-01 8.8733337819576263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 444 1.0679678060114384e-02</internalNodes>
          <leafValues>
            -6.5069623291492462e-02 3.1445145606994629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 445 2.4804841727018356e-02</internalNodes>
          <leafValues>
            3.7106305360794067e-02 -5.6477451324462891e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 446 8.3057299256324768e-02</internalNodes>
          <leafValues>
            2.6944492012262344e-02 -5.8115243911743164e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 447 -4.0591973811388016e-03</internalNodes>
          <leafValues>
            -3.6935853958129883e-01 4.1160885244607925e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 448 -2.0302385091781616e-01</internalNodes>
          <leafValues>
            -6.5135723352432251e-01 2.5316301733255386e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 449 -2.1954665426164865e-03</internalNodes>
          <leafValues>
            1.8748441338539124e-01 -1.0776139050722122e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>76</maxWeakCount>
      <stageThreshold>-1.1458728834986687e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 450 2.1307531744241714e-02</internalNodes>
          <leafValues>
            -2.3430322110652924e-01 3.1233596801757812e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 451 5.4951636120676994e-03</internalNodes>
          <leafValues>
            -1.3209503889083862e-01 2.9977914690971375e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 331 -8.5133956745266914e-03</internalNodes>
          <leafValues>
            -3.2277098298072815e-01 1.1144255846738815e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 452 -8.6323469877243042e-03</internalNodes>
          <leafValues>
            2.9417091608047485e-01 -1.2613224983215332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 453 -8.6618978530168533e-03</internalNodes>
          <leafValues>
            -5.7502615451812744e-01 2.3945808410644531e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 -9.7249320242553949e-04</internalNodes>
          <leafValues>
            9.4765745103359222e-02 -3.2581114768981934e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 454 -5.0205595791339874e-02</internalNodes>
          <leafValues>
            -2.9509675502777100e-01 1.1237150430679321e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 455 -8.0653009936213493e-03</internalNodes>
          <leafValues>
            2.7745085954666138e-01 -9.8862148821353912e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 456 -1.8296132329851389e-03</internalNodes>
          <leafValues>
            1.2167409807443619e-01 -2.0007920265197754e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 457 2.2455051075667143e-03</internalNodes>
          <leafValues>
            -9.2239536345005035e-02 2.8202709555625916e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 458 -4.4542830437421799e-04</internalNodes>
          <leafValues>
            1.2123075872659683e-01 -2.3999680578708649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 -1.1810481548309326e-02</internalNodes>
          <leafValues>
            3.5806429386138916e-01 -8.1296257674694061e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 -4.8987218178808689e-04</internalNodes>
          <leafValues>
            -3.4215018153190613e-01 6.8744748830795288e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 460 2.5096044410020113e-03</internalNodes>
          <leafValues>
            -9.6429511904716492e-02 2.3631514608860016e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 461 -1.8705301918089390e-03</internalNodes>
          <leafValues>
            -2.8411442041397095e-01 7.7674806118011475e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 462 6.3125514425337315e-03</internalNodes>
          <leafValues>
            8.2326494157314301e-02 -2.7757489681243896e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 463 2.0143557339906693e-03</internalNodes>
          <leafValues>
            -1.5713548660278320e-01 1.3987770676612854e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 464 -4.7107506543397903e-03</internalNodes>
          <leafValues>
            -5.0846999883651733e-01 4.5731443911790848e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 465 -1.1118891090154648e-01</internalNodes>
          <leafValues>
            2.1715252101421356e-01 -1.0962435603141785e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 466 -1.7648356035351753e-02</internalNodes>
          <leafValues>
            3.6081796884536743e-01 -8.9734084904193878e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 467 -9.2032134532928467e-02</internalNodes>
          <leafValues>
            4.5382621884346008e-01 -4.0930129587650299e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 468 2.4620895273983479e-03</internalNodes>
          <leafValues>
            -1.4444924890995026e-01 1.6047637164592743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 469 -3.5399640910327435e-03</internalNodes>
          <leafValues>
            1.6474486887454987e-01 -1.5097129344940186e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 470 -7.7653899788856506e-02</internalNodes>
          <leafValues>
            -7.0549023151397705e-01 2.4550275877118111e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 471 -7.9688876867294312e-03</internalNodes>
          <leafValues>
            -5.6292289495468140e-01 3.5563707351684570e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 472 2.8901761397719383e-03</internalNodes>
          <leafValues>
            -1.4228053390979767e-01 1.6317102313041687e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 3.0566332861781120e-02</internalNodes>
          <leafValues>
            -7.6810501515865326e-02 3.1369197368621826e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 473 1.0224753990769386e-02</internalNodes>
          <leafValues>
            4.3227206915616989e-02 -5.5383479595184326e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 474 -6.0213766992092133e-03</internalNodes>
          <leafValues>
            -4.4681745767593384e-01 3.8757979869842529e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 475 2.1599924657493830e-03</internalNodes>
          <leafValues>
            -9.4234362244606018e-02 2.0504043996334076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 476 -1.8654149025678635e-02</internalNodes>
          <leafValues>
            1.6063925623893738e-01 -1.1661490797996521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 459 7.7506678644567728e-04</internalNodes>
          <leafValues>
            5.8263037353754044e-02 -3.3733430504798889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 477 1.2115700542926788e-01</internalNodes>
          <leafValues>
            3.0237961560487747e-02 -5.7954537868499756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 478 4.8853654414415359e-02</internalNodes>
          <leafValues>
            -1.3060159981250763e-01 1.4636772871017456e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 479 -3.1569047132506967e-04</internalNodes>
          <leafValues>
            1.1190226674079895e-01 -1.9769443571567535e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 2.7447245083749294e-03</internalNodes>
          <leafValues>
            -9.5961302518844604e-02 2.4198314547538757e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 481 5.5692840367555618e-02</internalNodes>
          <leafValues>
            3.1686820089817047e-02 -6.8761676549911499e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 482 3.0703054741024971e-02</internalNodes>
          <leafValues>
            3.6888457834720612e-02 -4.2996668815612793e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 483 -6.8941311910748482e-03</internalNodes>
          <leafValues>
            -5.5782753229141235e-01 2.9833825305104256e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 484 4.0811742655932903e-03</internalNodes>
          <leafValues>
            -8.3243384957313538e-02 2.2960624098777771e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 485 -9.4743501394987106e-03</internalNodes>
          <leafValues>
            -5.3182578086853027e-01 3.5474650561809540e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 486 8.6658284999430180e-04</internalNodes>
          <leafValues>
            -8.7571009993553162e-02 2.2268600761890411e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 487 3.2366655766963959e-02</internalNodes>
          <leafValues>
            3.3821824938058853e-02 -5.9049171209335327e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 488 1.0706215165555477e-02</internalNodes>
          <leafValues>
            3.8195762783288956e-02 -4.3232539296150208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 489 1.2749671936035156e-01</internalNodes>
          <leafValues>
            2.8850760310888290e-02 -5.8135932683944702e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 490 1.7967710737138987e-03</internalNodes>
          <leafValues>
            -1.1410566419363022e-01 1.5694117546081543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 491 1.4671406149864197e-01</internalNodes>
          <leafValues>
            3.5076115280389786e-02 -5.0573450326919556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 492 -8.3263386040925980e-03</internalNodes>
          <leafValues>
            2.6832702755928040e-01 -7.7600345015525818e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 493 -8.0025196075439453e-04</internalNodes>
          <leafValues>
            1.5598954260349274e-01 -1.3573291897773743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 2.0716930739581585e-03</internalNodes>
          <leafValues>
            2.7074377983808517e-02 -6.1821132898330688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 494 -4.9531750846654177e-04</internalNodes>
          <leafValues>
            -2.6029980182647705e-01 6.3861429691314697e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 495 2.0943037234246731e-03</internalNodes>
          <leafValues>
            -9.3477323651313782e-02 1.9405746459960938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 496 8.2999691367149353e-03</internalNodes>
          <leafValues>
            -1.1610759049654007e-01 1.6050998866558075e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 497 -1.7143173608928919e-03</internalNodes>
          <leafValues>
            1.3326007127761841e-01 -1.5788005292415619e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 498 1.5615522861480713e-02</internalNodes>
          <leafValues>
            2.2217577323317528e-02 -7.4211066961288452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 499 -6.3816932961344719e-03</internalNodes>
          <leafValues>
            1.1296571046113968e-01 -1.3987828791141510e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 500 8.3832498639822006e-03</internalNodes>
          <leafValues>
            -6.1508890241384506e-02 2.9613810777664185e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 1.7626383341848850e-03</internalNodes>
          <leafValues>
            6.6904686391353607e-02 -2.5514289736747742e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 501 -3.3514681272208691e-03</internalNodes>
          <leafValues>
            3.0455169081687927e-01 -5.0004221498966217e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 7.6117231510579586e-03</internalNodes>
          <leafValues>
            -6.1892777681350708e-02 2.5314041972160339e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 503 -4.8424350097775459e-03</internalNodes>
          <leafValues>
            1.6217692196369171e-01 -1.0775788873434067e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 504 -1.6224195715039968e-03</internalNodes>
          <leafValues>
            -2.5941559672355652e-01 6.0234680771827698e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 505 2.5001191534101963e-03</internalNodes>
          <leafValues>
            -8.3218149840831757e-02 1.9392126798629761e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 506 -1.2719088792800903e-01</internalNodes>
          <leafValues>
            -5.8512681722640991e-01 2.9427852481603622e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 507 1.2700315564870834e-03</internalNodes>
          <leafValues>
            -8.3391770720481873e-02 1.9227468967437744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 508 2.5736552197486162e-04</internalNodes>
          <leafValues>
            7.4938185513019562e-02 -2.1988913416862488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 509 -3.1770072877407074e-02</internalNodes>
          <leafValues>
            3.3521613478660583e-01 -4.7233663499355316e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 510 1.4171915827319026e-03</internalNodes>
          <leafValues>
            -1.0314479470252991e-01 1.7174617946147919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 511 -4.3829664355143905e-04</internalNodes>
          <leafValues>
            8.2569450139999390e-02 -2.1303923428058624e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 512 -4.4493085145950317e-01</internalNodes>
          <leafValues>
            4.3711981177330017e-01 -4.3639436364173889e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 513 -5.5323177948594093e-03</internalNodes>
          <leafValues>
            2.3786319792270660e-01 -7.1541622281074524e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 514 3.8832332938909531e-03</internalNodes>
          <leafValues>
            -1.5060749650001526e-01 1.4341609179973602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 515 -3.8771158456802368e-01</internalNodes>
          <leafValues>
            4.6699216961860657e-01 -3.5220187157392502e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 516 -2.9572639614343643e-03</internalNodes>
          <leafValues>
            -3.4295058250427246e-01 5.3332652896642685e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 517 -7.5706164352595806e-03</internalNodes>
          <leafValues>
            2.1295616030693054e-01 -7.4525959789752960e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 518 -1.1802619555965066e-03</internalNodes>
          <leafValues>
            1.9917742908000946e-01 -8.3624109625816345e-02</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>81</maxWeakCount>
      <stageThreshold>-1.1659798566251993e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 519 -7.4071422219276428e-02</internalNodes>
          <leafValues>
            2.9084381461143494e-01 -2.0867325365543365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 520 2.1414856892079115e-03</internalNodes>
          <leafValues>
            -1.6786164045333862e-01 3.0621218681335449e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 -3.5744406282901764e-02</internalNodes>
          <leafValues>
            2.0379635691642761e-01 -1.7480026185512543e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 -9.0613175416365266e-05</internalNodes>
          <leafValues>
            4.8880457878112793e-02 -3.5852724313735962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 480 -6.1812540516257286e-03</internalNodes>
          <leafValues>
            3.1577852368354797e-01 -6.2550462782382965e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 521 8.4879286587238312e-03</internalNodes>
          <leafValues>
            -1.1573322117328644e-01 3.1851750612258911e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 522 5.5861407890915871e-03</internalNodes>
          <leafValues>
            -1.2623082101345062e-01 1.9897389411926270e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 523 -4.6799592673778534e-02</internalNodes>
          <leafValues>
            2.4472369253635406e-01 -1.1536530405282974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 524 -5.0961298256879672e-05</internalNodes>
          <leafValues>
            1.2083247303962708e-01 -2.1957245469093323e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 525 -5.7457858929410577e-04</internalNodes>
          <leafValues>
            1.0726183652877808e-01 -2.2473423182964325e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 -1.0909454897046089e-02</internalNodes>
          <leafValues>
            -3.1628668308258057e-01 8.6198285222053528e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 526 2.5575689971446991e-02</internalNodes>
          <leafValues>
            4.2339775711297989e-02 -4.6439903974533081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 527 1.7870035953819752e-03</internalNodes>
          <leafValues>
            -1.0938507318496704e-01 2.2602362930774689e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 528 -4.0254823397845030e-04</internalNodes>
          <leafValues>
            -2.8497427701950073e-01 9.9593572318553925e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 529 -1.5067896129039582e-05</internalNodes>
          <leafValues>
            1.0741455852985382e-01 -1.9986486434936523e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 2.3118071258068085e-03</internalNodes>
          <leafValues>
            5.1947314292192459e-02 -4.4036889076232910e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 530 -1.9635530188679695e-03</internalNodes>
          <leafValues>
            -3.1318768858909607e-01 7.1222916245460510e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 531 1.4037517830729485e-03</internalNodes>
          <leafValues>
            -1.2346675992012024e-01 1.4790497720241547e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 532 1.1846918612718582e-02</internalNodes>
          <leafValues>
            5.3334902971982956e-02 -3.9059260487556458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 3.3521556179039180e-04</internalNodes>
          <leafValues>
            -1.1864352971315384e-01 1.5478634834289551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 534 3.6522664595395327e-03</internalNodes>
          <leafValues>
            4.6082261949777603e-02 -4.3582126498222351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 535 5.3189966827630997e-02</internalNodes>
          <leafValues>
            2.3940131068229675e-02 -6.4920461177825928e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 536 2.2704987786710262e-03</internalNodes>
          <leafValues>
            -7.6847501099109650e-02 2.4033498764038086e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 537 4.4237151741981506e-03</internalNodes>
          <leafValues>
            -5.3429223597049713e-02 3.3497843146324158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 538 -1.5148079255595803e-03</internalNodes>
          <leafValues>
            -2.6029419898986816e-01 6.8845964968204498e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 539 -2.0269185304641724e-02</internalNodes>
          <leafValues>
            3.2179188728332520e-01 -6.0213655233383179e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 540 1.4190636575222015e-02</internalNodes>
          <leafValues>
            3.0115004628896713e-02 -6.3902539014816284e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 541 -7.1990746073424816e-03</internalNodes>
          <leafValues>
            1.8884219229221344e-01 -9.7268395125865936e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 542 -1.1354887858033180e-02</internalNodes>
          <leafValues>
            -5.4058575630187988e-01 3.9263706654310226e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 543 -1.4077462255954742e-03</internalNodes>
          <leafValues>
            1.8638455867767334e-01 -9.8353438079357147e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 544 -3.3149006776511669e-03</internalNodes>
          <leafValues>
            1.4532372355461121e-01 -1.2385825812816620e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 545 4.0568867698311806e-03</internalNodes>
          <leafValues>
            -9.3028761446475983e-02 2.5726056098937988e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 1.2473105452954769e-02</internalNodes>
          <leafValues>
            3.2946582883596420e-02 -6.1709743738174438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 546 -2.3442180827260017e-03</internalNodes>
          <leafValues>
            -2.1355079114437103e-01 7.6012521982192993e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 547 2.9004451353102922e-03</internalNodes>
          <leafValues>
            -1.0319111496210098e-01 1.6510725021362305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 548 3.5334676504135132e-03</internalNodes>
          <leafValues>
            -1.3887305557727814e-01 1.4398832619190216e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 549 5.4152246564626694e-02</internalNodes>
          <leafValues>
            3.7125978618860245e-02 -5.1045000553131104e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 550 4.2366363108158112e-02</internalNodes>
          <leafValues>
            2.1292589604854584e-02 -6.6638982295989990e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 551 -4.3252720497548580e-03</internalNodes>
          <leafValues>
            -5.1652884483337402e-01 2.6901880279183388e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 552 3.1861241906881332e-02</internalNodes>
          <leafValues>
            3.0958751216530800e-02 -4.9312227964401245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 553 5.8935757260769606e-04</internalNodes>
          <leafValues>
            -1.0020407289266586e-01 1.6298556327819824e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 554 -4.2647086083889008e-03</internalNodes>
          <leafValues>
            1.7455695569515228e-01 -1.1262015253305435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 555 4.5491578057408333e-03</internalNodes>
          <leafValues>
            -5.6619629263877869e-02 3.0979895591735840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 556 -4.8695411533117294e-04</internalNodes>
          <leafValues>
            -2.9876565933227539e-01 6.2668725848197937e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -5.5189943313598633e-01</internalNodes>
          <leafValues>
            4.0749514102935791e-01 -4.3457292020320892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 557 -2.7161478996276855e-02</internalNodes>
          <leafValues>
            -7.5615859031677246e-01 2.0894743502140045e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 558 -1.9833100959658623e-03</internalNodes>
          <leafValues>
            1.6091752052307129e-01 -1.1002036929130554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 559 -7.5759924948215485e-04</internalNodes>
          <leafValues>
            -3.4522262215614319e-01 4.0809720754623413e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 560 1.3659481192007661e-03</internalNodes>
          <leafValues>
            -1.4518636465072632e-01 1.1257182061672211e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 561 -3.6406796425580978e-03</internalNodes>
          <leafValues>
            1.8719194829463959e-01 -1.0454200953245163e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 562 3.6791465245187283e-03</internalNodes>
          <leafValues>
            -1.3495425879955292e-01 1.3134178519248962e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 563 1.8952827667817473e-04</internalNodes>
          <leafValues>
            8.4280833601951599e-02 -1.9959096610546112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 564 2.3398816119879484e-03</internalNodes>
          <leafValues>
            -6.6374376416206360e-02 2.4251329898834229e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 565 -2.0291753113269806e-02</internalNodes>
          <leafValues>
            3.7580141425132751e-01 -4.2313039302825928e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 566 -4.8158057034015656e-03</internalNodes>
          <leafValues>
            2.3045842349529266e-01 -8.0555461347103119e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 567 -6.4470791816711426e-01</internalNodes>
          <leafValues>
            4.4777339696884155e-01 -3.5406336188316345e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 568 8.0562932416796684e-03</internalNodes>
          <leafValues>
            -7.5324237346649170e-02 2.2643008828163147e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 569 7.9343356192111969e-03</internalNodes>
          <leafValues>
            2.5861606001853943e-02 -5.6898570060729980e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 570 8.8983178138732910e-02</internalNodes>
          <leafValues>
            -2.9005322605371475e-02 5.4721468687057495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 571 -4.3047890067100525e-03</internalNodes>
          <leafValues>
            1.5111535787582397e-01 -9.8972082138061523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 572 3.3918768167495728e-02</internalNodes>
          <leafValues>
            -8.5852622985839844e-02 1.9911959767341614e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 573 -4.1428930126130581e-04</internalNodes>
          <leafValues>
            1.2075811624526978e-01 -1.4466460049152374e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 574 -3.7388128112070262e-04</internalNodes>
          <leafValues>
            -2.4208776652812958e-01 6.9691710174083710e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 575 -2.7470951899886131e-03</internalNodes>
          <leafValues>
            -3.5960331559181213e-01 3.9352294057607651e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 576 2.5887722149491310e-03</internalNodes>
          <leafValues>
            -6.9428957998752594e-02 2.0994941890239716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 577 -3.9860121905803680e-02</internalNodes>
          <leafValues>
            -4.7218120098114014e-01 3.4500379115343094e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 578 1.7209132201969624e-03</internalNodes>
          <leafValues>
            -9.0773724019527435e-02 1.8370907008647919e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 579 -4.7833076678216457e-04</internalNodes>
          <leafValues>
            -2.7858823537826538e-01 5.8523688465356827e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 580 -2.9664474725723267e-01</internalNodes>
          <leafValues>
            -6.6951817274093628e-01 1.8494483083486557e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 581 -1.8994029611349106e-02</internalNodes>
          <leafValues>
            2.1315732598304749e-01 -8.3661206066608429e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 582 -6.0314983129501343e-02</internalNodes>
          <leafValues>
            -4.0203434228897095e-01 4.3176867067813873e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 583 -2.3834271356463432e-02</internalNodes>
          <leafValues>
            -5.1428973674774170e-01 2.8199581429362297e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 584 -5.3626894950866699e-03</internalNodes>
          <leafValues>
            1.8122087419033051e-01 -8.3371862769126892e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 585 5.7483385317027569e-03</internalNodes>
          <leafValues>
            -1.1604217439889908e-01 1.6481676697731018e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 586 -4.0622269734740257e-03</internalNodes>
          <leafValues>
            2.3899941146373749e-01 -7.7177792787551880e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 587 -4.7203999012708664e-02</internalNodes>
          <leafValues>
            -7.9016226530075073e-01 2.1867362782359123e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 588 1.6158324480056763e-01</internalNodes>
          <leafValues>
            2.6139985769987106e-02 -4.6735626459121704e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 -2.8921087505295873e-04</internalNodes>
          <leafValues>
            8.2054823637008667e-02 -1.6238725185394287e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 589 9.2891991138458252e-02</internalNodes>
          <leafValues>
            -2.8264898806810379e-02 5.7518398761749268e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 590 3.3054012805223465e-02</internalNodes>
          <leafValues>
            2.2242059931159019e-02 -7.9255437850952148e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -1.0257107205688953e-02</internalNodes>
          <leafValues>
            1.3717231154441833e-01 -1.0266830772161484e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>66</maxWeakCount>
      <stageThreshold>-1.1608898584963754e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 591 -2.2370005026459694e-03</internalNodes>
          <leafValues>
            2.7702853083610535e-01 -3.6036813259124756e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 592 -9.4596687704324722e-03</internalNodes>
          <leafValues>
            2.9799282550811768e-01 -2.1173937618732452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 593 -1.4299401082098484e-02</internalNodes>
          <leafValues>
            2.4263820052146912e-01 -1.7986442148685455e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 594 -4.0493205189704895e-02</internalNodes>
          <leafValues>
            2.0521032810211182e-01 -2.1054553985595703e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 595 3.0844120774418116e-03</internalNodes>
          <leafValues>
            -1.4818856120109558e-01 2.6000913977622986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 596 -2.5092942640185356e-02</internalNodes>
          <leafValues>
            -3.0883577466011047e-01 1.6360689699649811e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 365 -4.6811902523040771e-01</internalNodes>
          <leafValues>
            3.2083341479301453e-01 -1.3464152812957764e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 597 5.8884806931018829e-03</internalNodes>
          <leafValues>
            -4.5830868184566498e-02 3.4720981121063232e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 598 6.9422036409378052e-02</internalNodes>
          <leafValues>
            1.2022600276395679e-03 -6.6886848211288452e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 599 -1.6479755868203938e-04</internalNodes>
          <leafValues>
            1.2276551127433777e-01 -2.3449376225471497e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 600 -2.9046792536973953e-02</internalNodes>
          <leafValues>
            -3.6887493729591370e-01 8.0710716545581818e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 601 -2.1702899175579660e-05</internalNodes>
          <leafValues>
            1.1843682825565338e-01 -2.1051517128944397e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 602 -5.9509198181331158e-03</internalNodes>
          <leafValues>
            3.1079488992691040e-01 -8.1221722066402435e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 603 3.2040028600022197e-04</internalNodes>
          <leafValues>
            -1.8228539824485779e-01 1.5404032170772552e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 604 -2.0127627067267895e-03</internalNodes>
          <leafValues>
            -2.6850563287734985e-01 7.4954748153686523e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 605 9.5602124929428101e-02</internalNodes>
          <leafValues>
            3.8241356611251831e-02 -5.8347612619400024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 606 -2.0913445041514933e-04</internalNodes>
          <leafValues>
            -2.4719052016735077e-01 8.3550907671451569e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 438 3.1565076205879450e-03</internalNodes>
          <leafValues>
            -6.8199701607227325e-02 2.8368958830833435e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 607 1.3290995731949806e-02</internalNodes>
          <leafValues>
            -5.2555270493030548e-02 3.8660389184951782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 608 -5.2570644766092300e-03</internalNodes>
          <leafValues>
            2.1330030262470245e-01 -9.1725490987300873e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 609 2.1811563521623611e-02</internalNodes>
          <leafValues>
            -3.5213958472013474e-02 5.4533630609512329e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 610 -1.5512257814407349e-02</internalNodes>
          <leafValues>
            -6.1674588918685913e-01 3.2479032874107361e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 611 2.1528132492676377e-05</internalNodes>
          <leafValues>
            -1.3169462978839874e-01 1.6047106683254242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 612 1.1011991591658443e-04</internalNodes>
          <leafValues>
            6.5903738141059875e-02 -2.8574177622795105e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 613 -1.9285476810182445e-05</internalNodes>
          <leafValues>
            8.4489986300468445e-02 -2.2751773893833160e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 614 -7.4170604348182678e-02</internalNodes>
          <leafValues>
            3.1944665312767029e-01 -6.6547289490699768e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 615 1.5296922065317631e-02</internalNodes>
          <leafValues>
            -1.0474950820207596e-01 1.9176386296749115e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 616 3.4168544225394726e-03</internalNodes>
          <leafValues>
            5.7651739567518234e-02 -3.6453837156295776e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 617 8.9496606960892677e-03</internalNodes>
          <leafValues>
            -5.3496565669775009e-02 3.6242064833641052e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 618 1.4259327203035355e-02</internalNodes>
          <leafValues>
            3.4143485128879547e-02 -5.5534160137176514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 619 2.8801478445529938e-02</internalNodes>
          <leafValues>
            -8.0844014883041382e-02 2.2925575077533722e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 620 3.8499951362609863e-02</internalNodes>
          <leafValues>
            -1.1848865449428558e-01 1.5856125950813293e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 621 -1.3031130656599998e-03</internalNodes>
          <leafValues>
            9.2304490506649017e-02 -1.9704975187778473e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 622 1.7617094516754150e-01</internalNodes>
          <leafValues>
            3.0084310099482536e-02 -5.8945512771606445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 623 -7.9970611259341240e-03</internalNodes>
          <leafValues>
            -6.2632274627685547e-01 2.4294067174196243e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 624 -1.8775644898414612e-01</internalNodes>
          <leafValues>
            -6.6279464960098267e-01 2.1289857104420662e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 625 -1.3440230861306190e-02</internalNodes>
          <leafValues>
            -6.6369229555130005e-01 2.2319659590721130e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 626 6.9261109456419945e-04</internalNodes>
          <leafValues>
            -9.8122760653495789e-02 1.7310073971748352e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 627 -1.9563239812850952e-01</internalNodes>
          <leafValues>
            2.1955624222755432e-01 -8.4313273429870605e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 628 -1.1066670995205641e-03</internalNodes>
          <leafValues>
            1.6744337975978851e-01 -1.4182671904563904e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 629 2.5312211364507675e-03</internalNodes>
          <leafValues>
            -8.4988400340080261e-02 2.0160922408103943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 630 -2.1452475339174271e-03</internalNodes>
          <leafValues>
            2.7880838513374329e-01 -6.1463560909032822e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 631 3.0101006850600243e-03</internalNodes>
          <leafValues>
            5.5175036191940308e-02 -3.1822246313095093e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 632 -5.3255325183272362e-03</internalNodes>
          <leafValues>
            1.1082629859447479e-01 -1.3848176598548889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 633 -1.3015337288379669e-01</internalNodes>
          <leafValues>
            3.5377752780914307e-01 -6.3692621886730194e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 211 -2.6781097054481506e-02</internalNodes>
          <leafValues>
            -3.4697601199150085e-01 6.2144421041011810e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 634 -5.6727211922407150e-03</internalNodes>
          <leafValues>
            1.6905938088893890e-01 -1.2676966190338135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 635 1.4804430305957794e-02</internalNodes>
          <leafValues>
            -7.9659610986709595e-02 2.3021428287029266e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 636 -4.2755212634801865e-03</internalNodes>
          <leafValues>
            1.9475577771663666e-01 -9.4930872321128845e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 637 2.9440538492053747e-03</internalNodes>
          <leafValues>
            -7.7865943312644958e-02 2.1272844076156616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 638 -5.4948523640632629e-02</internalNodes>
          <leafValues>
            -6.8467622995376587e-01 2.8548112139105797e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 639 -9.7634280100464821e-03</internalNodes>
          <leafValues>
            1.8819031119346619e-01 -9.1022171080112457e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 640 -1.5884429740253836e-04</internalNodes>
          <leafValues>
            -1.5923602879047394e-01 1.0974910110235214e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 641 1.7138734459877014e-02</internalNodes>
          <leafValues>
            -1.0050687938928604e-01 1.6096274554729462e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 642 -1.0994763579219580e-03</internalNodes>
          <leafValues>
            -2.3923747241497040e-01 6.8207100033760071e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 643 7.9754320904612541e-04</internalNodes>
          <leafValues>
            -9.8895743489265442e-02 1.5678663551807404e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 644 -9.8661258816719055e-03</internalNodes>
          <leafValues>
            -4.0281915664672852e-01 4.3203592300415039e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 645 3.5488620400428772e-02</internalNodes>
          <leafValues>
            1.3275682926177979e-02 -9.7052484750747681e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 646 7.7010706067085266e-02</internalNodes>
          <leafValues>
            1.0793956927955151e-02 -9.1523176431655884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 647 6.2797674909234047e-03</internalNodes>
          <leafValues>
            2.8450910001993179e-02 -4.3311798572540283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 648 -1.4006120618432760e-03</internalNodes>
          <leafValues>
            1.3079102337360382e-01 -1.0998445004224777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 649 -3.5779297351837158e-02</internalNodes>
          <leafValues>
            3.6614674329757690e-01 -3.9391275495290756e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 66 -1.7859074432635680e-05</internalNodes>
          <leafValues>
            9.2393741011619568e-02 -1.6905166208744049e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 650 -1.9126471597701311e-03</internalNodes>
          <leafValues>
            1.5762294828891754e-01 -1.0623654723167419e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 651 7.8641034662723541e-02</internalNodes>
          <leafValues>
            4.0080927312374115e-02 -4.7023183107376099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 652 3.2839712221175432e-03</internalNodes>
          <leafValues>
            3.2552074640989304e-02 -3.9510664343833923e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-1.3998158611357212e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 653 -1.2835385277867317e-02</internalNodes>
          <leafValues>
            6.6623878479003906e-01 -2.7494260668754578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 654 -1.2660712003707886e-02</internalNodes>
          <leafValues>
            4.5631703734397888e-01 -2.4582700431346893e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 655 1.6628815792500973e-03</internalNodes>
          <leafValues>
            -1.7321349680423737e-01 5.2952933311462402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 656 2.6597296819090843e-03</internalNodes>
          <leafValues>
            -1.4311954379081726e-01 5.3653043508529663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 657 -3.3156424760818481e-02</internalNodes>
          <leafValues>
            -4.6800845861434937e-01 1.5139034390449524e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 658 7.5136660598218441e-04</internalNodes>
          <leafValues>
            -3.0386453866958618e-01 2.9244646430015564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 659 -9.9864490330219269e-03</internalNodes>
          <leafValues>
            2.9976549744606018e-01 -2.2649499773979187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 660 4.7886059619486332e-03</internalNodes>
          <leafValues>
            -1.3698227703571320e-01 4.4748577475547791e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 661 -7.6857642270624638e-03</internalNodes>
          <leafValues>
            4.3861374258995056e-01 -1.3004177808761597e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 662 -4.0313458885066211e-04</internalNodes>
          <leafValues>
            2.5859695672988892e-01 -1.9790798425674438e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 663 1.4714607968926430e-03</internalNodes>
          <leafValues>
            -1.5248331427574158e-01 4.2085883021354675e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 664 -1.9472003914415836e-03</internalNodes>
          <leafValues>
            4.9176642298698425e-01 -8.8632278144359589e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 665 -8.6392173543572426e-03</internalNodes>
          <leafValues>
            3.7509140372276306e-01 -1.2288924306631088e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 666 1.1379923671483994e-03</internalNodes>
          <leafValues>
            -1.2285030633211136e-01 3.6017984151840210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 667 6.1854254454374313e-04</internalNodes>
          <leafValues>
            -2.0083157718181610e-01 2.2982905805110931e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 668 3.6716344952583313e-01</internalNodes>
          <leafValues>
            5.3959708660840988e-02 -6.0374510288238525e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 669 -5.5292365141212940e-04</internalNodes>
          <leafValues>
            1.6702474653720856e-01 -2.5115016102790833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 418 -2.6982303708791733e-02</internalNodes>
          <leafValues>
            -2.6238462328910828e-01 1.4363144338130951e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 670 -6.7714463511947542e-05</internalNodes>
          <leafValues>
            2.0015925168991089e-01 -2.0593936741352081e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 671 4.3286457657814026e-03</internalNodes>
          <leafValues>
            -9.4907104969024658e-02 4.0127393603324890e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 672 -4.9344385042786598e-03</internalNodes>
          <leafValues>
            3.9173510670661926e-01 -1.3235050439834595e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 673 1.6698897816240788e-03</internalNodes>
          <leafValues>
            -1.1035580933094025e-01 3.1832116842269897e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 674 9.7386003471910954e-04</internalNodes>
          <leafValues>
            -1.4890930056571960e-01 2.4286423623561859e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 675 -8.9053343981504440e-04</internalNodes>
          <leafValues>
            3.6959895491600037e-01 -1.0359565913677216e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 676 9.4494398217648268e-04</internalNodes>
          <leafValues>
            -6.6493071615695953e-02 4.7055885195732117e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 677 -1.6153322532773018e-02</internalNodes>
          <leafValues>
            3.8033911585807800e-01 -8.9604541659355164e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 678 2.2337641566991806e-03</internalNodes>
          <leafValues>
            -2.3542527854442596e-01 1.5228420495986938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 679 7.9250865383073688e-04</internalNodes>
          <leafValues>
            -1.3790126144886017e-01 2.5487822294235229e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>56</maxWeakCount>
      <stageThreshold>-1.2892475053668022e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 680 -1.4465108513832092e-02</internalNodes>
          <leafValues>
            2.4426396191120148e-01 -3.9121952652931213e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 681 -1.9888332113623619e-02</internalNodes>
          <leafValues>
            4.4632095098495483e-01 -1.7762650549411774e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 682 8.5641839541494846e-04</internalNodes>
          <leafValues>
            -3.2042545080184937e-01 2.1345388889312744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 388 2.0431443117558956e-03</internalNodes>
          <leafValues>
            -2.4675020575523376e-01 2.8718212246894836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 683 6.9250678643584251e-03</internalNodes>
          <leafValues>
            -1.1726583540439606e-01 3.8642543554306030e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 684 -1.1367855221033096e-01</internalNodes>
          <leafValues>
            -4.0113434195518494e-01 1.5083199739456177e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 685 7.1277640759944916e-02</internalNodes>
          <leafValues>
            -1.9180253148078918e-01 2.1628198027610779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 686 3.2275258563458920e-03</internalNodes>
          <leafValues>
            -8.6967952549457550e-02 3.6220130324363708e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 687 1.6122959554195404e-02</internalNodes>
          <leafValues>
            5.8928642421960831e-02 -4.8777228593826294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 688 6.9502852857112885e-02</internalNodes>
          <leafValues>
            5.0630602985620499e-02 -6.5943950414657593e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 689 -1.4558452367782593e-01</internalNodes>
          <leafValues>
            -7.9843908548355103e-01 1.9030960276722908e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 690 -3.8859401829540730e-03</internalNodes>
          <leafValues>
            3.0211943387985229e-01 -1.0786198079586029e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 691 1.7614064272493124e-03</internalNodes>
          <leafValues>
            -1.0027881711721420e-01 2.5740477442741394e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 692 4.1711470112204552e-03</internalNodes>
          <leafValues>
            -9.3487389385700226e-02 3.1210908293724060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 693 -3.5281613236293197e-04</internalNodes>
          <leafValues>
            1.3018937408924103e-01 -2.1275629103183746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 694 6.4793787896633148e-03</internalNodes>
          <leafValues>
            6.1793729662895203e-02 -4.6596705913543701e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 315 -5.4740464687347412e-01</internalNodes>
          <leafValues>
            4.0911766886711121e-01 -6.9257766008377075e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 695 -4.7131311148405075e-03</internalNodes>
          <leafValues>
            1.4378890395164490e-01 -2.9855167865753174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 696 7.3346737772226334e-03</internalNodes>
          <leafValues>
            -8.2533366978168488e-02 3.2404369115829468e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 697 -2.9938542284071445e-03</internalNodes>
          <leafValues>
            2.1973150968551636e-01 -1.2402101606130600e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 698 9.1178968548774719e-02</internalNodes>
          <leafValues>
            6.4889550209045410e-02 -3.6380216479301453e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 699 3.0977351125329733e-03</internalNodes>
          <leafValues>
            -1.8494950234889984e-01 1.2514194846153259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 700 -3.5531885921955109e-02</internalNodes>
          <leafValues>
            -6.5499913692474365e-01 4.1904889047145844e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 701 -3.6627136170864105e-02</internalNodes>
          <leafValues>
            -8.0629932880401611e-01 2.2728038951754570e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 702 -3.5687050223350525e-01</internalNodes>
          <leafValues>
            5.2076226472854614e-01 -5.7897835969924927e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 703 -2.4453252553939819e-02</internalNodes>
          <leafValues>
            -2.9339361190795898e-01 9.4718083739280701e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -3.0411106348037720e-01</internalNodes>
          <leafValues>
            2.5940406322479248e-01 -9.8477259278297424e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 704 -1.6913154395297170e-03</internalNodes>
          <leafValues>
            1.5599545836448669e-01 -1.9815868139266968e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 443 -1.8911795690655708e-02</internalNodes>
          <leafValues>
            -3.7062793970108032e-01 6.6630251705646515e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 705 1.7375428229570389e-02</internalNodes>
          <leafValues>
            5.6521471589803696e-02 -3.7766462564468384e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 706 -2.0869018044322729e-05</internalNodes>
          <leafValues>
            1.0980332642793655e-01 -2.0430092513561249e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 707 2.2440310567617416e-03</internalNodes>
          <leafValues>
            -7.3552459478378296e-02 3.5694611072540283e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 290 1.8788732588291168e-02</internalNodes>
          <leafValues>
            -2.9955159872770309e-02 6.0591387748718262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 708 2.8219446539878845e-02</internalNodes>
          <leafValues>
            2.8917439281940460e-02 -8.6669915914535522e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 709 3.0094321118667722e-04</internalNodes>
          <leafValues>
            -8.6670599877834320e-02 2.7745240926742554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 710 1.1805938556790352e-02</internalNodes>
          <leafValues>
            3.7165094166994095e-02 -6.4808708429336548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 711 2.5166047271341085e-03</internalNodes>
          <leafValues>
            -7.8293740749359131e-02 2.7782240509986877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 712 -3.7331765051931143e-03</internalNodes>
          <leafValues>
            3.2769060134887695e-01 -7.7146783471107483e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 713 -6.2821207393426448e-05</internalNodes>
          <leafValues>
            1.5789157152175903e-01 -1.3995505869388580e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 714 -1.5564830391667783e-04</internalNodes>
          <leafValues>
            1.0106512904167175e-01 -2.3654137551784515e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 715 3.8032170850783587e-03</internalNodes>
          <leafValues>
            -7.7359527349472046e-02 2.7834355831146240e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 716 -5.1312269642949104e-03</internalNodes>
          <leafValues>
            2.0634523034095764e-01 -1.1338260769844055e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 717 -5.8691896498203278e-02</internalNodes>
          <leafValues>
            -6.0715162754058838e-01 3.6698911339044571e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 718 1.0909117013216019e-01</internalNodes>
          <leafValues>
            -7.7912315726280212e-02 2.4933855235576630e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 719 -6.9480709498748183e-05</internalNodes>
          <leafValues>
            1.3022010028362274e-01 -1.6232690215110779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 720 5.8902174234390259e-02</internalNodes>
          <leafValues>
            4.1729964315891266e-02 -5.2217990159988403e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 721 -1.9083072402281687e-05</internalNodes>
          <leafValues>
            9.6189826726913452e-02 -2.1652169525623322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 722 7.0219137705862522e-03</internalNodes>
          <leafValues>
            -5.9901021420955658e-02 3.6070856451988220e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 723 -2.2348693013191223e-01</internalNodes>
          <leafValues>
            3.4240150451660156e-01 -7.5731687247753143e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 724 -1.5831121709197760e-03</internalNodes>
          <leafValues>
            1.7006805539131165e-01 -1.7780810594558716e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 725 -2.0253745838999748e-02</internalNodes>
          <leafValues>
            2.5600299239158630e-01 -9.9252633750438690e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 726 4.6126917004585266e-03</internalNodes>
          <leafValues>
            3.6315020173788071e-02 -6.6183090209960938e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 727 -8.7509997189044952e-02</internalNodes>
          <leafValues>
            -6.7037057876586914e-01 2.4522405117750168e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 728 1.7199738649651408e-03</internalNodes>
          <leafValues>
            -1.8583074212074280e-01 1.0549047589302063e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 729 -4.9372939392924309e-03</internalNodes>
          <leafValues>
            2.1176730096340179e-01 -9.9927149713039398e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 533 6.9177814293652773e-04</internalNodes>
          <leafValues>
            -9.9431589245796204e-02 2.1109989285469055e-01</leafValues></_></weakClassifiers></_>
    <_>
      <maxWeakCount>49</maxWeakCount>
      <stageThreshold>-1.2706435993313789e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 730 -3.7547562271356583e-02</internalNodes>
          <leafValues>
            3.8231632113456726e-01 -2.5647452473640442e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 731 -2.8395060449838638e-02</internalNodes>
          <leafValues>
            4.2187386751174927e-01 -1.9125230610370636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 732 -3.4293853677809238e-03</internalNodes>
          <leafValues>
            2.8406751155853271e-01 -1.6399015486240387e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 733 6.4597502350807190e-03</internalNodes>
          <leafValues>
            -2.1159808337688446e-01 3.4988719224929810e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 734 -2.4618227034807205e-02</internalNodes>
          <leafValues>
            4.4498610496520996e-01 -9.8887607455253601e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 735 -1.8514911644160748e-03</internalNodes>
          <leafValues>
            1.9274418056011200e-01 -2.0578087866306305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 -2.8911020606756210e-02</internalNodes>
          <leafValues>
            -4.4268006086349487e-01 1.1159159243106842e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 736 3.7698899395763874e-03</internalNodes>
          <leafValues>
            -1.1087272316217422e-01 3.5846760869026184e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 737 1.2091639451682568e-02</internalNodes>
          <leafValues>
            -7.3816165328025818e-02 4.0522682666778564e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 -2.6816274970769882e-02</internalNodes>
          <leafValues>
            5.5451697111129761e-01 -9.4727113842964172e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 738 -8.9392751455307007e-02</internalNodes>
          <leafValues>
            6.1063516139984131e-01 -3.6998659372329712e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 739 -5.2229850552976131e-04</internalNodes>
          <leafValues>
            -3.8025116920471191e-01 9.8845690488815308e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 740 -7.5153388024773449e-05</internalNodes>
          <leafValues>
            1.2997087836265564e-01 -2.2010524570941925e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 741 -4.5996092259883881e-02</internalNodes>
          <leafValues>
            -7.3317688703536987e-01 4.9611486494541168e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 742 -4.1135754436254501e-03</internalNodes>
          <leafValues>
            -5.1102721691131592e-01 5.0859991461038589e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 743 -8.4445206448435783e-03</internalNodes>
          <leafValues>
            2.0619407296180725e-01 -1.2704791128635406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 744 2.8908249735832214e-01</internalNodes>
          <leafValues>
            -8.3559341728687286e-02 4.4505286216735840e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 745 -1.2288239598274231e-01</internalNodes>
          <leafValues>
            2.6232463121414185e-01 -1.0699019581079483e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 746 -6.3691975083202124e-04</internalNodes>
          <leafValues>
            1.0662867128849030e-01 -2.4958722293376923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 747 5.7215094566345215e-03</internalNodes>
          <leafValues>
            -9.1439321637153625e-02 2.8484523296356201e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 748 -8.2812551409006119e-03</internalNodes>
          <leafValues>
            2.3541234433650970e-01 -1.0382819175720215e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 749 -7.5746595859527588e-02</internalNodes>
          <leafValues>
            1.4504033327102661e-01 -1.7400008440017700e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 750 2.3793936707079411e-03</internalNodes>
          <leafValues>
            -8.9699573814868927e-02 3.3183205127716064e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 751 -3.4457610454410315e-03</internalNodes>
          <leafValues>
            2.2049652040004730e-01 -1.0958579927682877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 752 6.3159683486446738e-04</internalNodes>
          <leafValues>
            -1.8340227007865906e-01 1.3118973374366760e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 753 -9.6458187326788902e-03</internalNodes>
          <leafValues>
            2.6241761445999146e-01 -1.1067394912242889e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 502 -2.2100770846009254e-02</internalNodes>
          <leafValues>
            4.1268759965896606e-01 -5.9888791292905807e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 754 -8.6801929865032434e-04</internalNodes>
          <leafValues>
            -3.3700746297836304e-01 7.5043104588985443e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 755 4.3056477443315089e-04</internalNodes>
          <leafValues>
            -1.2760087847709656e-01 2.0444610714912415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 756 -3.4812325239181519e-01</internalNodes>
          <leafValues>
            6.0877269506454468e-01 -3.8712937384843826e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 757 -8.7718721479177475e-03</internalNodes>
          <leafValues>
            -5.3689646720886230e-01 5.1954958587884903e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 758 2.3798113688826561e-03</internalNodes>
          <leafValues>
            -1.0838971287012100e-01 2.1972900629043579e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 759 6.5874111896846443e-05</internalNodes>
          <leafValues>
            -1.7037627100944519e-01 1.3209353387355804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 760 -1.4593769609928131e-01</internalNodes>
          <leafValues>
            2.4573244154453278e-01 -9.2141404747962952e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 761 -6.4881742000579834e-03</internalNodes>
          <leafValues>
            2.3438756167888641e-01 -1.0474714636802673e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 762 -3.2054441981017590e-03</internalNodes>
          <leafValues>
            2.6458743214607239e-01 -9.7846210002899170e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 763 1.0607890784740448e-01</internalNodes>
          <leafValues>
            2.8929714113473892e-02 -8.7884533405303955e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 764 -3.0633788555860519e-03</internalNodes>
          <leafValues>
            2.2452187538146973e-01 -1.1231987178325653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 765 -6.8504203227348626e-05</internalNodes>
          <leafValues>
            1.1716704815626144e-01 -2.0839095115661621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 766 1.7028902657330036e-03</internalNodes>
          <leafValues>
            -9.0071432292461395e-02 2.6827982068061829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -6.4085848862305284e-05</internalNodes>
          <leafValues>
            1.1383067816495895e-01 -2.0311814546585083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 767 1.3168764300644398e-02</internalNodes>
          <leafValues>
            -8.1367731094360352e-02 3.2342404127120972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 768 -6.5704002045094967e-03</internalNodes>
          <leafValues>
            2.7431362867355347e-01 -7.6030761003494263e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 769 -5.8578383177518845e-03</internalNodes>
          <leafValues>
            -5.0976860523223877e-01 4.3235223740339279e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 770 -2.5589540600776672e-02</internalNodes>
          <leafValues>
            1.9734592735767365e-01 -1.0519511252641678e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 771 5.9006344527006149e-03</internalNodes>
          <leafValues>
            -1.5370196104049683e-01 1.5261405706405640e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 772 -7.1827359497547150e-03</internalNodes>
          <leafValues>
            3.1092405319213867e-01 -9.4569765031337738e-02</leafValues></_>
        <_>
          <internalNodes>
            0 -1 773 -5.8450255892239511e-05</internalNodes>
          <leafValues>
            1.5514220297336578e-01 -1.7549493908882141e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 774 4.2932317592203617e-03</internalNodes>
          <leafValues>
            -1.0379923135042191e-01 2.1123670041561127e-01</leafValues></_></weakClassifiers></_></stages>
  <features>
    <_>
      <rects>
        <_>
          1 0 10 10 -1.</_>
        <_>
          6 0 5 5 2.</_>
        <_>
          1 5 5 5 2.</_></rects>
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
          4 6 4 12 -1.</_>
        <_>
          4 6 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 19 -1.</_>
        <_>
          14 1 3 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 8 7 -1.</_>
        <_>
          12 7 4 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 6 12 -1.</_>
        <_>
          0 8 3 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 4 10 -1.</_>
        <_>
          1 5 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 12 6 -1.</_>
        <_>
          5 3 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 4 11 -1.</_>
        <_>
          0 9 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 7 4 -1.</_>
        <_>
          7 14 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 4 12 -1.</_>
        <_>
          1 6 2 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 15 4 -1.</_>
        <_>
          4 2 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 4 6 -1.</_>
        <_>
          4 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 16 7 4 -1.</_>
        <_>
          2 18 7 2 2.</_></rects>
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
          0 1 8 6 -1.</_>
        <_>
          4 1 4 3 2.</_>
        <_>
          0 4 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 6 8 -1.</_>
        <_>
          5 1 3 8 2.</_></rects>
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
          15 10 4 10 -1.</_>
        <_>
          17 10 2 5 2.</_>
        <_>
          15 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 9 -1.</_>
        <_>
          0 0 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 10 12 -1.</_>
        <_>
          15 0 5 6 2.</_>
        <_>
          10 6 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 4 2 -1.</_>
        <_>
          9 14 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 4 10 -1.</_>
        <_>
          2 4 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 2 6 17 -1.</_>
        <_>
          14 2 3 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 9 -1.</_>
        <_>
          14 4 3 9 2.</_></rects>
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
          5 3 4 17 -1.</_>
        <_>
          5 3 2 17 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 20 7 -1.</_>
        <_>
          5 12 10 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 6 7 -1.</_>
        <_>
          10 13 3 7 2.</_></rects>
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
          8 14 5 2 -1.</_>
        <_>
          8 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 1 3 -1.</_>
        <_>
          8 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 5 8 -1.</_>
        <_>
          0 16 5 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 10 12 -1.</_>
        <_>
          5 0 5 6 2.</_>
        <_>
          0 6 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 18 -1.</_>
        <_>
          0 2 2 18 2.</_></rects>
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
          6 14 5 2 -1.</_>
        <_>
          6 15 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 9 3 -1.</_>
        <_>
          4 13 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 10 -1.</_>
        <_>
          12 15 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 3 4 -1.</_>
        <_>
          12 16 3 2 2.</_></rects>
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
          3 11 11 3 -1.</_>
        <_>
          3 12 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 8 6 -1.</_>
        <_>
          16 1 4 3 2.</_>
        <_>
          12 4 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 4 3 -1.</_>
        <_>
          12 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 16 6 -1.</_>
        <_>
          0 3 16 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 5 3 -1.</_>
        <_>
          3 12 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 13 4 -1.</_>
        <_>
          3 2 13 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 14 16 -1.</_>
        <_>
          0 12 14 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 7 4 -1.</_>
        <_>
          9 12 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 12 -1.</_>
        <_>
          4 1 3 6 2.</_>
        <_>
          1 7 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 10 8 -1.</_>
        <_>
          15 2 5 4 2.</_>
        <_>
          10 6 5 4 2.</_></rects>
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
          6 5 2 14 -1.</_>
        <_>
          6 5 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 8 4 -1.</_>
        <_>
          7 13 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 12 -1.</_>
        <_>
          2 8 2 6 2.</_>
        <_>
          0 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 4 10 -1.</_>
        <_>
          2 10 2 5 2.</_>
        <_>
          0 15 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 3 3 12 -1.</_>
        <_>
          7 3 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 8 4 -1.</_>
        <_>
          14 0 4 2 2.</_>
        <_>
          10 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 6 8 -1.</_>
        <_>
          17 0 3 4 2.</_>
        <_>
          14 4 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 5 2 -1.</_>
        <_>
          8 16 5 1 2.</_></rects>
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
          3 0 10 20 -1.</_>
        <_>
          3 5 10 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 4 5 -1.</_>
        <_>
          15 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 4 -1.</_>
        <_>
          0 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 10 4 -1.</_>
        <_>
          3 3 10 2 2.</_></rects>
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
          7 14 1 2 -1.</_>
        <_>
          7 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 11 -1.</_>
        <_>
          16 0 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 4 10 -1.</_>
        <_>
          3 1 2 5 2.</_>
        <_>
          1 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 10 -1.</_>
        <_>
          16 10 4 5 2.</_>
        <_>
          12 15 4 5 2.</_></rects>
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
          2 4 8 15 -1.</_>
        <_>
          2 4 4 15 2.</_></rects>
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
          12 14 1 2 -1.</_>
        <_>
          12 15 1 1 2.</_></rects>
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
          11 5 8 13 -1.</_>
        <_>
          11 5 4 13 2.</_></rects>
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
          12 12 1 2 -1.</_>
        <_>
          12 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 7 14 -1.</_>
        <_>
          4 8 7 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 6 -1.</_>
        <_>
          8 0 1 6 3.</_></rects>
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
          3 18 11 2 -1.</_>
        <_>
          3 19 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 11 3 4 -1.</_>
        <_>
          4 12 3 2 2.</_></rects>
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
          3 15 4 2 -1.</_>
        <_>
          3 15 2 2 2.</_></rects>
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
          0 8 13 6 -1.</_>
        <_>
          0 10 13 2 3.</_></rects>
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
          0 0 6 7 -1.</_>
        <_>
          0 0 3 7 2.</_></rects>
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
          0 9 4 10 -1.</_>
        <_>
          0 14 4 5 2.</_></rects>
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
          10 17 4 3 -1.</_>
        <_>
          10 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 2 8 18 -1.</_>
        <_>
          12 2 4 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 9 6 3 -1.</_>
        <_>
          12 9 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 12 2 2 -1.</_>
        <_>
          12 12 1 1 2.</_>
        <_>
          11 13 1 1 2.</_></rects>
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
          5 14 4 2 -1.</_>
        <_>
          5 14 2 2 2.</_></rects>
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
          0 0 15 2 -1.</_>
        <_>
          0 1 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 5 4 12 -1.</_>
        <_>
          1 5 2 12 2.</_></rects>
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
          9 10 4 4 -1.</_>
        <_>
          9 12 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 12 2 2 -1.</_>
        <_>
          7 12 1 1 2.</_>
        <_>
          6 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 4 6 -1.</_>
        <_>
          3 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 15 12 -1.</_>
        <_>
          3 7 15 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 3 8 14 -1.</_>
        <_>
          2 10 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 18 15 2 -1.</_>
        <_>
          5 18 5 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 9 4 -1.</_>
        <_>
          5 2 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 1 10 2 -1.</_>
        <_>
          9 2 10 1 2.</_></rects>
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
          16 8 4 12 -1.</_>
        <_>
          18 8 2 6 2.</_>
        <_>
          16 14 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 5 4 -1.</_>
        <_>
          3 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 4 5 -1.</_>
        <_>
          9 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 14 6 6 -1.</_>
        <_>
          9 14 3 3 2.</_>
        <_>
          6 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 4 6 -1.</_>
        <_>
          6 4 2 6 2.</_></rects>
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
          0 2 2 9 -1.</_>
        <_>
          0 2 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 18 -1.</_>
        <_>
          16 2 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 12 10 -1.</_>
        <_>
          7 0 6 5 2.</_>
        <_>
          1 5 6 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 20 16 -1.</_>
        <_>
          5 4 10 16 2.</_></rects>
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
          0 3 6 17 -1.</_>
        <_>
          0 3 3 17 2.</_></rects>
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
          9 12 3 4 -1.</_>
        <_>
          9 14 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 19 12 -1.</_>
        <_>
          0 14 19 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 6 -1.</_>
        <_>
          0 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 8 4 -1.</_>
        <_>
          9 2 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 2 14 -1.</_>
        <_>
          6 2 1 14 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 3 -1.</_>
        <_>
          0 9 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 4 6 -1.</_>
        <_>
          4 1 2 3 2.</_>
        <_>
          2 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 9 10 3 -1.</_>
        <_>
          2 10 10 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 9 4 -1.</_>
        <_>
          6 2 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 18 10 2 -1.</_>
        <_>
          9 18 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 6 1 -1.</_>
        <_>
          10 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 6 4 -1.</_>
        <_>
          3 16 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 11 2 -1.</_>
        <_>
          0 2 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 11 16 -1.</_>
        <_>
          3 9 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 12 2 -1.</_>
        <_>
          2 7 12 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 3 8 -1.</_>
        <_>
          18 6 1 8 3.</_></rects>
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
          4 13 2 3 -1.</_>
        <_>
          4 14 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 9 18 -1.</_>
        <_>
          4 7 3 6 9.</_></rects>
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
          0 1 7 3 -1.</_>
        <_>
          0 2 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 10 6 10 -1.</_>
        <_>
          13 10 3 5 2.</_>
        <_>
          10 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 1 6 6 -1.</_>
        <_>
          4 1 3 3 2.</_>
        <_>
          1 4 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 3 8 -1.</_>
        <_>
          6 4 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 9 -1.</_>
        <_>
          6 0 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 4 -1.</_>
        <_>
          18 2 2 2 2.</_>
        <_>
          16 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 7 3 -1.</_>
        <_>
          0 11 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 3 -1.</_>
        <_>
          18 0 1 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          1 12 4 8 -1.</_>
        <_>
          3 12 2 4 2.</_>
        <_>
          1 16 2 4 2.</_></rects>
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
          0 9 5 6 -1.</_>
        <_>
          0 12 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 4 1 -1.</_>
        <_>
          4 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 16 14 4 -1.</_>
        <_>
          6 18 14 2 2.</_></rects>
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
          8 12 1 3 -1.</_>
        <_>
          8 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 3 6 -1.</_>
        <_>
          13 17 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 2 20 -1.</_>
        <_>
          16 0 1 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 3 15 -1.</_>
        <_>
          11 0 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 11 2 -1.</_>
        <_>
          3 5 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 12 6 -1.</_>
        <_>
          4 4 12 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 15 4 3 -1.</_>
        <_>
          2 15 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 8 2 -1.</_>
        <_>
          5 18 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 4 6 -1.</_>
        <_>
          4 14 2 3 2.</_>
        <_>
          2 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 5 3 -1.</_>
        <_>
          11 14 5 1 3.</_></rects>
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
          3 0 3 10 -1.</_>
        <_>
          4 0 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 4 18 -1.</_>
        <_>
          1 2 2 18 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 9 -1.</_>
        <_>
          1 7 2 9 2.</_></rects>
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
          10 1 10 4 -1.</_>
        <_>
          15 1 5 2 2.</_>
        <_>
          10 3 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 6 -1.</_>
        <_>
          15 0 3 3 2.</_>
        <_>
          12 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 9 4 4 -1.</_>
        <_>
          10 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 6 12 -1.</_>
        <_>
          4 9 6 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 16 4 -1.</_>
        <_>
          5 2 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 4 13 -1.</_>
        <_>
          3 5 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 18 4 -1.</_>
        <_>
          9 12 9 2 2.</_>
        <_>
          0 14 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 12 -1.</_>
        <_>
          18 0 2 6 2.</_>
        <_>
          16 6 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 12 18 7 -1.</_>
        <_>
          7 12 6 7 3.</_></rects>
      <tilted>0</tilted></_>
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
          7 3 3 4 -1.</_>
        <_>
          8 3 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 4 2 -1.</_>
        <_>
          9 15 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 3 3 -1.</_>
        <_>
          0 13 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 8 4 -1.</_>
        <_>
          5 0 4 2 2.</_>
        <_>
          1 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 4 -1.</_>
        <_>
          16 2 3 2 2.</_>
        <_>
          13 4 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 2 8 -1.</_>
        <_>
          3 12 1 4 2.</_>
        <_>
          2 16 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 5 2 -1.</_>
        <_>
          9 14 5 1 2.</_></rects>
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
          13 1 6 4 -1.</_>
        <_>
          16 1 3 2 2.</_>
        <_>
          13 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 14 4 3 -1.</_>
        <_>
          12 14 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 12 7 2 -1.</_>
        <_>
          7 13 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 11 5 8 -1.</_>
        <_>
          7 15 5 4 2.</_></rects>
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
          4 13 4 2 -1.</_>
        <_>
          4 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 17 15 3 -1.</_>
        <_>
          8 17 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 5 9 2 -1.</_>
        <_>
          3 6 9 1 2.</_></rects>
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
          0 0 4 1 -1.</_>
        <_>
          0 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 1 12 2 -1.</_>
        <_>
          14 1 6 1 2.</_>
        <_>
          8 2 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 6 -1.</_>
        <_>
          5 0 3 3 2.</_>
        <_>
          2 3 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 2 4 -1.</_>
        <_>
          4 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 8 4 -1.</_>
        <_>
          4 18 8 2 2.</_></rects>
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
          7 15 3 2 -1.</_>
        <_>
          8 15 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 2 10 -1.</_>
        <_>
          2 0 1 5 2.</_>
        <_>
          1 5 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 11 12 -1.</_>
        <_>
          8 9 11 6 2.</_></rects>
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
          19 0 1 20 -1.</_>
        <_>
          19 10 1 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 7 4 -1.</_>
        <_>
          0 7 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 9 2 -1.</_>
        <_>
          4 8 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 11 16 -1.</_>
        <_>
          3 8 11 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 2 9 -1.</_>
        <_>
          14 14 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 5 2 15 -1.</_>
        <_>
          18 5 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 2 9 -1.</_>
        <_>
          5 9 1 9 2.</_></rects>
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
          5 13 1 2 -1.</_>
        <_>
          5 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 12 -1.</_>
        <_>
          5 1 10 12 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 2 6 4 -1.</_>
        <_>
          4 4 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 6 6 -1.</_>
        <_>
          4 0 2 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 8 -1.</_>
        <_>
          2 0 2 4 2.</_>
        <_>
          0 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 5 4 -1.</_>
        <_>
          0 5 5 2 2.</_></rects>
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
          4 0 3 8 -1.</_>
        <_>
          5 0 1 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 7 4 9 -1.</_>
        <_>
          7 7 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 10 11 8 -1.</_>
        <_>
          9 12 11 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 12 16 -1.</_>
        <_>
          3 4 6 16 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 2 18 -1.</_>
        <_>
          0 1 1 18 2.</_></rects>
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
          6 18 11 2 -1.</_>
        <_>
          6 19 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 4 3 12 -1.</_>
        <_>
          3 10 3 6 2.</_></rects>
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
          0 0 20 1 -1.</_>
        <_>
          0 0 10 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 9 3 -1.</_>
        <_>
          0 10 9 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 2 2 10 -1.</_>
        <_>
          3 2 1 5 2.</_>
        <_>
          2 7 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 15 3 1 -1.</_>
        <_>
          9 15 1 1 3.</_></rects>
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
          9 11 1 4 -1.</_>
        <_>
          9 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 17 3 -1.</_>
        <_>
          0 11 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 4 2 -1.</_>
        <_>
          13 14 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 4 11 -1.</_>
        <_>
          16 1 2 11 2.</_></rects>
      <tilted>0</tilted></_>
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
          0 0 8 6 -1.</_>
        <_>
          0 3 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 6 1 -1.</_>
        <_>
          14 7 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 8 1 -1.</_>
        <_>
          4 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 8 14 12 -1.</_>
        <_>
          5 14 14 6 2.</_></rects>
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
          0 2 5 3 -1.</_>
        <_>
          0 3 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 16 2 3 -1.</_>
        <_>
          4 16 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 13 6 1 -1.</_>
        <_>
          10 13 3 1 2.</_></rects>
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
          0 0 5 3 -1.</_>
        <_>
          0 1 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 19 8 -1.</_>
        <_>
          0 12 19 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 9 1 -1.</_>
        <_>
          8 15 3 1 3.</_></rects>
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
          0 0 6 20 -1.</_>
        <_>
          2 0 2 20 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 4 1 16 -1.</_>
        <_>
          19 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 1 6 11 -1.</_>
        <_>
          14 1 3 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 16 6 3 -1.</_>
        <_>
          11 16 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 1 3 -1.</_>
        <_>
          5 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 12 1 -1.</_>
        <_>
          9 19 6 1 2.</_></rects>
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
          6 12 1 3 -1.</_>
        <_>
          6 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 4 4 4 -1.</_>
        <_>
          6 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 4 8 -1.</_>
        <_>
          2 4 2 4 2.</_>
        <_>
          0 8 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 4 -1.</_>
        <_>
          3 0 2 2 2.</_>
        <_>
          1 2 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 1 4 -1.</_>
        <_>
          1 8 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 2 7 -1.</_>
        <_>
          1 7 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 2 -1.</_>
        <_>
          0 0 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 15 4 4 -1.</_>
        <_>
          15 15 2 2 2.</_>
        <_>
          13 17 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 3 19 -1.</_>
        <_>
          16 1 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 8 4 -1.</_>
        <_>
          0 4 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 20 16 -1.</_>
        <_>
          10 1 10 8 2.</_>
        <_>
          0 9 10 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 6 -1.</_>
        <_>
          7 0 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 15 15 2 -1.</_>
        <_>
          1 16 15 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 9 4 3 -1.</_>
        <_>
          13 9 2 3 2.</_></rects>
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
          0 4 6 15 -1.</_>
        <_>
          2 4 2 15 3.</_></rects>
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
          0 9 5 8 -1.</_>
        <_>
          0 13 5 4 2.</_></rects>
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
          9 12 4 4 -1.</_>
        <_>
          9 14 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 8 6 -1.</_>
        <_>
          15 0 4 3 2.</_>
        <_>
          11 3 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 16 4 4 -1.</_>
        <_>
          15 16 2 2 2.</_>
        <_>
          13 18 2 2 2.</_></rects>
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
          13 0 4 4 -1.</_>
        <_>
          15 0 2 2 2.</_>
        <_>
          13 2 2 2 2.</_></rects>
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
          6 19 9 1 -1.</_>
        <_>
          9 19 3 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 13 3 -1.</_>
        <_>
          0 10 13 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 12 -1.</_>
        <_>
          6 0 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 7 6 -1.</_>
        <_>
          4 8 7 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 3 10 -1.</_>
        <_>
          8 15 3 5 2.</_></rects>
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
          2 0 4 8 -1.</_>
        <_>
          4 0 2 4 2.</_>
        <_>
          2 4 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 4 5 -1.</_>
        <_>
          1 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 11 3 -1.</_>
        <_>
          2 11 11 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 12 8 -1.</_>
        <_>
          8 9 12 4 2.</_></rects>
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
          16 7 4 7 -1.</_>
        <_>
          16 7 2 7 2.</_></rects>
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
          5 4 9 2 -1.</_>
        <_>
          5 5 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 7 -1.</_>
        <_>
          9 0 2 7 3.</_></rects>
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
          4 19 8 1 -1.</_>
        <_>
          6 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 15 12 -1.</_>
        <_>
          5 4 5 4 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 20 -1.</_>
        <_>
          1 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 9 5 4 -1.</_>
        <_>
          8 11 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 17 10 -1.</_>
        <_>
          3 12 17 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 2 2 -1.</_>
        <_>
          5 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 6 8 -1.</_>
        <_>
          2 7 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 6 16 -1.</_>
        <_>
          3 8 6 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 4 4 -1.</_>
        <_>
          11 13 2 4 2.</_></rects>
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
          2 11 6 1 -1.</_>
        <_>
          2 11 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 6 4 12 -1.</_>
        <_>
          8 9 4 6 2.</_></rects>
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
          14 11 1 3 -1.</_>
        <_>
          14 12 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 6 6 -1.</_>
        <_>
          17 14 3 3 2.</_>
        <_>
          14 17 3 3 2.</_></rects>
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
          16 9 4 3 -1.</_>
        <_>
          17 9 2 3 2.</_></rects>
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
          5 14 2 3 -1.</_>
        <_>
          5 15 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 6 2 -1.</_>
        <_>
          7 0 3 1 2.</_>
        <_>
          4 1 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 1 6 2 -1.</_>
        <_>
          5 1 3 1 2.</_>
        <_>
          2 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 1 -1.</_>
        <_>
          4 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 6 2 -1.</_>
        <_>
          4 0 3 1 2.</_>
        <_>
          1 1 3 1 2.</_></rects>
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
          0 4 4 12 -1.</_>
        <_>
          1 4 2 12 2.</_></rects>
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
          7 14 7 2 -1.</_>
        <_>
          7 15 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 8 -1.</_>
        <_>
          16 3 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 18 6 2 -1.</_>
        <_>
          9 18 2 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 12 -1.</_>
        <_>
          12 0 1 12 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 4 14 -1.</_>
        <_>
          3 0 2 14 2.</_></rects>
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
          12 12 2 2 -1.</_>
        <_>
          13 12 1 1 2.</_>
        <_>
          12 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 3 9 -1.</_>
        <_>
          13 0 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 14 4 -1.</_>
        <_>
          7 13 7 2 2.</_>
        <_>
          0 15 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 1 2 8 -1.</_>
        <_>
          17 1 1 4 2.</_>
        <_>
          16 5 1 4 2.</_></rects>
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
          8 11 7 2 -1.</_>
        <_>
          8 12 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 9 4 -1.</_>
        <_>
          3 2 9 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 9 2 -1.</_>
        <_>
          5 2 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 8 8 -1.</_>
        <_>
          4 1 4 4 2.</_>
        <_>
          0 5 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 2 -1.</_>
        <_>
          18 0 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 13 10 2 -1.</_>
        <_>
          8 13 5 1 2.</_>
        <_>
          3 14 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 4 4 -1.</_>
        <_>
          5 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 4 8 -1.</_>
        <_>
          6 1 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 18 3 -1.</_>
        <_>
          6 1 6 1 9.</_></rects>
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
          10 18 4 2 -1.</_>
        <_>
          11 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 6 2 -1.</_>
        <_>
          7 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 9 6 -1.</_>
        <_>
          0 9 9 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 10 4 -1.</_>
        <_>
          1 8 10 2 2.</_></rects>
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
          4 13 4 3 -1.</_>
        <_>
          4 14 4 1 3.</_></rects>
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
          0 10 16 8 -1.</_>
        <_>
          0 14 16 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 6 4 -1.</_>
        <_>
          9 0 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 4 -1.</_>
        <_>
          4 16 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 6 1 -1.</_>
        <_>
          4 19 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 3 6 -1.</_>
        <_>
          6 0 1 6 3.</_></rects>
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
          0 0 10 2 -1.</_>
        <_>
          5 0 5 1 2.</_>
        <_>
          0 1 5 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 6 11 -1.</_>
        <_>
          15 5 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 4 3 -1.</_>
        <_>
          12 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 6 2 12 -1.</_>
        <_>
          9 9 2 6 2.</_></rects>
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
          17 14 2 4 -1.</_>
        <_>
          18 14 1 2 2.</_>
        <_>
          17 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 4 3 -1.</_>
        <_>
          0 4 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 8 4 -1.</_>
        <_>
          4 0 4 2 2.</_>
        <_>
          0 2 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 18 17 -1.</_>
        <_>
          0 2 9 17 2.</_></rects>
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
          0 0 6 1 -1.</_>
        <_>
          0 0 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 9 2 -1.</_>
        <_>
          10 3 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 2 1 -1.</_>
        <_>
          4 13 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 3 19 -1.</_>
        <_>
          4 1 1 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 8 6 11 -1.</_>
        <_>
          14 8 2 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 11 2 8 -1.</_>
        <_>
          18 11 1 4 2.</_>
        <_>
          17 15 1 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 7 -1.</_>
        <_>
          8 0 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 18 4 2 -1.</_>
        <_>
          13 18 2 2 2.</_></rects>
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
          6 19 8 1 -1.</_>
        <_>
          8 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 8 9 -1.</_>
        <_>
          12 13 8 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 7 16 -1.</_>
        <_>
          0 4 7 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 16 3 4 -1.</_>
        <_>
          8 18 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 10 2 10 -1.</_>
        <_>
          3 10 1 5 2.</_>
        <_>
          2 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 18 6 -1.</_>
        <_>
          0 4 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 2 4 9 -1.</_>
        <_>
          16 2 2 9 2.</_></rects>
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
          6 11 6 9 -1.</_>
        <_>
          8 14 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 4 -1.</_>
        <_>
          7 0 4 4 2.</_></rects>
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
          2 11 7 3 -1.</_>
        <_>
          2 12 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 9 -1.</_>
        <_>
          18 7 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 11 7 3 -1.</_>
        <_>
          1 12 7 1 3.</_></rects>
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
          2 12 2 6 -1.</_>
        <_>
          3 12 1 3 2.</_>
        <_>
          2 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 8 -1.</_>
        <_>
          2 0 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 4 6 -1.</_>
        <_>
          5 1 2 3 2.</_>
        <_>
          3 4 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 5 3 -1.</_>
        <_>
          1 4 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 2 2 -1.</_>
        <_>
          4 14 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 4 12 -1.</_>
        <_>
          6 11 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 5 3 4 -1.</_>
        <_>
          9 7 3 2 2.</_></rects>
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
          12 14 3 1 -1.</_>
        <_>
          13 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 14 1 6 -1.</_>
        <_>
          13 16 1 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 1 4 18 -1.</_>
        <_>
          13 1 2 18 2.</_></rects>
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
          6 12 6 3 -1.</_>
        <_>
          8 13 2 1 9.</_></rects>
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
          17 7 3 5 -1.</_>
        <_>
          18 7 1 5 3.</_></rects>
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
          0 1 20 4 -1.</_>
        <_>
          0 3 20 2 2.</_></rects>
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
          5 8 6 6 -1.</_>
        <_>
          5 10 6 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 3 12 -1.</_>
        <_>
          7 8 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 2 6 5 -1.</_>
        <_>
          8 2 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 3 4 -1.</_>
        <_>
          6 3 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 4 6 -1.</_>
        <_>
          3 0 2 3 2.</_>
        <_>
          1 3 2 3 2.</_></rects>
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
          6 14 2 2 -1.</_>
        <_>
          7 14 1 1 2.</_>
        <_>
          6 15 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 9 4 -1.</_>
        <_>
          14 9 3 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 10 6 10 -1.</_>
        <_>
          17 10 3 5 2.</_>
        <_>
          14 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 6 5 -1.</_>
        <_>
          10 15 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 14 1 3 -1.</_>
        <_>
          14 15 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 13 4 3 -1.</_>
        <_>
          11 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 13 8 4 -1.</_>
        <_>
          9 13 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 3 4 -1.</_>
        <_>
          0 10 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          19 0 1 4 -1.</_>
        <_>
          19 1 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 15 4 4 -1.</_>
        <_>
          5 15 2 4 2.</_></rects>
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
          9 0 11 2 -1.</_>
        <_>
          9 1 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 3 7 -1.</_>
        <_>
          7 0 1 7 3.</_></rects>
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
          0 11 5 4 -1.</_>
        <_>
          0 13 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 20 9 -1.</_>
        <_>
          5 0 10 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 13 -1.</_>
        <_>
          4 0 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 2 8 4 -1.</_>
        <_>
          7 2 4 2 2.</_>
        <_>
          3 4 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 16 1 -1.</_>
        <_>
          0 0 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 8 4 -1.</_>
        <_>
          8 5 4 2 2.</_>
        <_>
          4 7 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 8 4 -1.</_>
        <_>
          9 1 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 6 9 -1.</_>
        <_>
          14 13 2 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 3 -1.</_>
        <_>
          0 8 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 5 8 15 -1.</_>
        <_>
          11 10 8 5 3.</_></rects>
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
          0 2 4 7 -1.</_>
        <_>
          0 2 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 1 4 4 -1.</_>
        <_>
          15 1 2 2 2.</_>
        <_>
          13 3 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 3 10 -1.</_>
        <_>
          1 6 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 5 3 -1.</_>
        <_>
          0 2 5 1 3.</_></rects>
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
          13 14 4 6 -1.</_>
        <_>
          15 14 2 3 2.</_>
        <_>
          13 17 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 4 4 -1.</_>
        <_>
          3 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 4 4 -1.</_>
        <_>
          1 11 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 3 4 -1.</_>
        <_>
          6 13 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 14 3 1 -1.</_>
        <_>
          10 14 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 16 4 4 -1.</_>
        <_>
          14 16 2 2 2.</_>
        <_>
          12 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 3 3 -1.</_>
        <_>
          14 13 1 1 9.</_></rects>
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
          5 5 9 2 -1.</_>
        <_>
          5 6 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 0 4 5 -1.</_>
        <_>
          10 0 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 8 19 -1.</_>
        <_>
          12 0 4 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 6 4 -1.</_>
        <_>
          0 3 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 15 3 -1.</_>
        <_>
          5 5 5 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 12 4 5 -1.</_>
        <_>
          12 12 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 9 2 -1.</_>
        <_>
          0 2 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 10 6 10 -1.</_>
        <_>
          15 10 2 10 3.</_></rects>
      <tilted>0</tilted></_>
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
          0 18 13 2 -1.</_>
        <_>
          0 19 13 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 1 5 3 -1.</_>
        <_>
          15 2 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 3 6 -1.</_>
        <_>
          4 0 1 6 3.</_></rects>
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
          14 0 6 20 -1.</_>
        <_>
          16 0 2 20 3.</_></rects>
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
          0 6 20 14 -1.</_>
        <_>
          0 13 20 7 2.</_></rects>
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
          16 6 4 5 -1.</_>
        <_>
          17 6 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 6 8 -1.</_>
        <_>
          16 12 2 8 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 7 8 8 -1.</_>
        <_>
          16 7 4 4 2.</_>
        <_>
          12 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 3 4 -1.</_>
        <_>
          3 0 1 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 6 2 14 -1.</_>
        <_>
          19 6 1 7 2.</_>
        <_>
          18 13 1 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 10 -1.</_>
        <_>
          5 0 1 10 3.</_></rects>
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
          2 18 11 2 -1.</_>
        <_>
          2 19 11 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 6 1 -1.</_>
        <_>
          11 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 11 20 8 -1.</_>
        <_>
          10 11 10 4 2.</_>
        <_>
          0 15 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 3 7 2 -1.</_>
        <_>
          5 4 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 19 9 -1.</_>
        <_>
          0 5 19 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 5 10 4 -1.</_>
        <_>
          7 7 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 2 4 4 -1.</_>
        <_>
          10 3 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 12 1 3 -1.</_>
        <_>
          4 13 1 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 12 2 8 -1.</_>
        <_>
          3 14 2 4 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 13 4 2 -1.</_>
        <_>
          3 13 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 6 6 4 -1.</_>
        <_>
          1 7 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 8 6 -1.</_>
        <_>
          5 12 8 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 9 8 8 -1.</_>
        <_>
          7 13 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 4 2 -1.</_>
        <_>
          7 0 2 1 2.</_>
        <_>
          5 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 3 4 6 -1.</_>
        <_>
          3 3 2 3 2.</_>
        <_>
          1 6 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 2 12 -1.</_>
        <_>
          3 0 1 6 2.</_>
        <_>
          2 6 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 12 3 3 -1.</_>
        <_>
          11 13 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 6 4 -1.</_>
        <_>
          13 6 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 14 18 6 -1.</_>
        <_>
          2 17 18 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 7 3 4 -1.</_>
        <_>
          16 8 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 10 2 2 -1.</_>
        <_>
          13 10 1 1 2.</_>
        <_>
          12 11 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 14 8 6 -1.</_>
        <_>
          5 14 4 6 2.</_></rects>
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
          7 13 3 4 -1.</_>
        <_>
          7 15 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 1 14 19 -1.</_>
        <_>
          6 1 7 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 3 12 -1.</_>
        <_>
          7 9 3 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 7 4 -1.</_>
        <_>
          7 8 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 11 18 -1.</_>
        <_>
          3 9 11 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 7 4 -1.</_>
        <_>
          5 11 7 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 6 3 11 -1.</_>
        <_>
          18 6 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 4 2 6 -1.</_>
        <_>
          18 4 1 3 2.</_>
        <_>
          17 7 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 16 5 -1.</_>
        <_>
          4 0 8 5 2.</_></rects>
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
          2 2 4 6 -1.</_>
        <_>
          4 2 2 3 2.</_>
        <_>
          2 5 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 4 8 -1.</_>
        <_>
          0 11 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 0 4 20 -1.</_>
        <_>
          14 0 2 20 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 16 4 1 -1.</_>
        <_>
          5 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 10 4 4 -1.</_>
        <_>
          8 12 4 2 2.</_></rects>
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
          9 19 6 1 -1.</_>
        <_>
          11 19 2 1 3.</_></rects>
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
          10 16 2 2 -1.</_>
        <_>
          10 17 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 0 4 1 -1.</_>
        <_>
          16 0 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 15 4 4 -1.</_>
        <_>
          10 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 15 10 1 -1.</_>
        <_>
          7 15 5 1 2.</_></rects>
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
          1 13 5 3 -1.</_>
        <_>
          1 14 5 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 7 6 12 -1.</_>
        <_>
          15 7 2 12 3.</_></rects>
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
          17 0 2 6 -1.</_>
        <_>
          18 0 1 3 2.</_>
        <_>
          17 3 1 3 2.</_></rects>
      <tilted>0</tilted></_>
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
          3 17 8 3 -1.</_>
        <_>
          5 17 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 7 3 -1.</_>
        <_>
          13 3 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 16 3 -1.</_>
        <_>
          4 1 16 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 7 3 -1.</_>
        <_>
          0 1 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 2 3 -1.</_>
        <_>
          2 13 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 9 2 -1.</_>
        <_>
          10 2 9 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 3 6 -1.</_>
        <_>
          11 2 3 2 3.</_></rects>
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
          9 14 3 6 -1.</_>
        <_>
          9 17 3 3 2.</_></rects>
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
          0 6 15 6 -1.</_>
        <_>
          0 8 15 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 7 6 9 -1.</_>
        <_>
          12 7 2 9 3.</_></rects>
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
          0 8 7 8 -1.</_>
        <_>
          0 10 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 1 -1.</_>
        <_>
          9 9 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 4 9 -1.</_>
        <_>
          8 7 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 10 8 3 -1.</_>
        <_>
          4 10 4 3 2.</_></rects>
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
          0 0 4 6 -1.</_>
        <_>
          1 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 3 8 -1.</_>
        <_>
          1 1 1 8 3.</_></rects>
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
          13 7 4 3 -1.</_>
        <_>
          13 7 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 6 5 12 -1.</_>
        <_>
          4 9 5 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 8 6 8 -1.</_>
        <_>
          6 10 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 13 2 2 -1.</_>
        <_>
          7 13 1 1 2.</_>
        <_>
          6 14 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 4 2 -1.</_>
        <_>
          5 0 2 1 2.</_>
        <_>
          3 1 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 15 4 5 -1.</_>
        <_>
          11 15 2 5 2.</_></rects>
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
          0 0 12 18 -1.</_>
        <_>
          4 6 4 6 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 2 9 -1.</_>
        <_>
          4 7 2 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 3 12 -1.</_>
        <_>
          5 0 1 12 3.</_></rects>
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
          2 12 4 8 -1.</_>
        <_>
          3 12 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 12 8 -1.</_>
        <_>
          0 11 12 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 9 1 6 -1.</_>
        <_>
          6 12 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 14 3 1 -1.</_>
        <_>
          6 14 1 1 3.</_></rects>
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
          10 11 3 8 -1.</_>
        <_>
          10 13 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 14 5 6 -1.</_>
        <_>
          4 17 5 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 6 2 -1.</_>
        <_>
          12 17 2 2 3.</_></rects>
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
          6 0 14 20 -1.</_>
        <_>
          13 0 7 10 2.</_>
        <_>
          6 10 7 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 19 14 1 -1.</_>
        <_>
          6 19 7 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 6 9 -1.</_>
        <_>
          14 14 6 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 11 4 9 -1.</_>
        <_>
          16 11 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 9 2 9 -1.</_>
        <_>
          17 9 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 6 5 -1.</_>
        <_>
          13 12 3 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 7 1 12 -1.</_>
        <_>
          9 10 1 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 17 3 -1.</_>
        <_>
          1 3 17 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 13 8 -1.</_>
        <_>
          2 16 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 10 8 -1.</_>
        <_>
          2 4 5 8 2.</_></rects>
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
          8 12 4 8 -1.</_>
        <_>
          8 14 4 4 2.</_></rects>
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
          12 12 8 8 -1.</_>
        <_>
          16 12 4 4 2.</_>
        <_>
          12 16 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 7 12 -1.</_>
        <_>
          0 5 7 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 12 4 6 -1.</_>
        <_>
          17 12 2 3 2.</_>
        <_>
          15 15 2 3 2.</_></rects>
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
          1 10 2 10 -1.</_>
        <_>
          2 10 1 5 2.</_>
        <_>
          1 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 4 20 -1.</_>
        <_>
          2 0 2 10 2.</_>
        <_>
          0 10 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 1 6 -1.</_>
        <_>
          14 15 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 6 6 -1.</_>
        <_>
          6 14 6 3 2.</_></rects>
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
          14 12 2 8 -1.</_>
        <_>
          14 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 4 1 -1.</_>
        <_>
          11 11 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 12 3 3 -1.</_>
        <_>
          15 13 1 1 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          12 0 6 20 -1.</_>
        <_>
          15 0 3 10 2.</_>
        <_>
          12 10 3 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 13 2 2 -1.</_>
        <_>
          9 13 1 1 2.</_>
        <_>
          8 14 1 1 2.</_></rects>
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
          12 2 6 1 -1.</_>
        <_>
          12 2 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 19 9 1 -1.</_>
        <_>
          7 19 3 1 3.</_></rects>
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
          5 14 1 4 -1.</_>
        <_>
          5 15 1 2 2.</_></rects>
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
          5 15 4 1 -1.</_>
        <_>
          5 15 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 1 8 10 -1.</_>
        <_>
          5 6 8 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 4 8 12 -1.</_>
        <_>
          8 4 4 6 2.</_>
        <_>
          4 10 4 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 0 2 4 -1.</_>
        <_>
          18 2 2 2 2.</_></rects>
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
          2 10 12 4 -1.</_>
        <_>
          2 11 12 2 2.</_></rects>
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
          0 10 20 10 -1.</_>
        <_>
          0 15 20 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 11 6 4 -1.</_>
        <_>
          9 13 6 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 0 10 20 -1.</_>
        <_>
          6 0 5 10 2.</_>
        <_>
          1 10 5 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 0 4 6 -1.</_>
        <_>
          7 0 2 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 9 11 -1.</_>
        <_>
          14 9 3 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 5 4 -1.</_>
        <_>
          0 15 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 8 4 3 -1.</_>
        <_>
          8 8 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 1 12 19 -1.</_>
        <_>
          4 1 4 19 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 6 1 -1.</_>
        <_>
          1 16 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 0 4 4 -1.</_>
        <_>
          11 1 4 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 14 2 4 -1.</_>
        <_>
          2 14 1 2 2.</_>
        <_>
          1 16 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 12 8 3 -1.</_>
        <_>
          0 13 8 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 9 -1.</_>
        <_>
          7 1 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 0 16 7 -1.</_>
        <_>
          7 0 8 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 3 6 4 -1.</_>
        <_>
          16 3 2 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 4 16 4 -1.</_>
        <_>
          10 4 8 2 2.</_>
        <_>
          2 6 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 4 10 4 -1.</_>
        <_>
          10 4 5 2 2.</_>
        <_>
          5 6 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 6 4 8 -1.</_>
        <_>
          16 6 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 6 10 -1.</_>
        <_>
          13 9 2 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 5 2 15 -1.</_>
        <_>
          17 5 1 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 7 7 3 -1.</_>
        <_>
          4 8 7 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 14 18 6 -1.</_>
        <_>
          9 14 9 3 2.</_>
        <_>
          0 17 9 3 2.</_></rects>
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
          0 12 4 3 -1.</_>
        <_>
          1 12 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 4 9 -1.</_>
        <_>
          5 0 2 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 12 2 8 -1.</_>
        <_>
          2 12 1 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 1 6 16 -1.</_>
        <_>
          13 1 2 16 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 5 4 -1.</_>
        <_>
          0 14 5 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 19 8 1 -1.</_>
        <_>
          2 19 4 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 3 16 1 -1.</_>
        <_>
          4 3 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 7 2 12 -1.</_>
        <_>
          8 11 2 4 3.</_></rects>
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
          0 4 3 3 -1.</_>
        <_>
          0 5 3 1 3.</_></rects>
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
          16 0 4 10 -1.</_>
        <_>
          16 0 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 3 5 -1.</_>
        <_>
          1 9 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 10 4 5 -1.</_>
        <_>
          2 10 2 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 9 8 8 -1.</_>
        <_>
          0 13 8 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 4 2 -1.</_>
        <_>
          11 9 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 17 9 3 -1.</_>
        <_>
          3 17 3 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 5 4 10 -1.</_>
        <_>
          16 5 2 10 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 3 11 -1.</_>
        <_>
          17 5 1 11 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 2 3 -1.</_>
        <_>
          9 4 1 3 2.</_></rects>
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
          8 6 6 5 -1.</_>
        <_>
          10 6 2 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 3 18 -1.</_>
        <_>
          1 2 1 18 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 18 4 2 -1.</_>
        <_>
          4 18 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 4 2 4 -1.</_>
        <_>
          10 6 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 1 17 15 -1.</_>
        <_>
          3 6 17 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 11 3 4 -1.</_>
        <_>
          5 13 3 2 2.</_></rects>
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
          17 7 3 7 -1.</_>
        <_>
          18 7 1 7 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 7 3 10 -1.</_>
        <_>
          18 7 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 6 6 1 -1.</_>
        <_>
          15 6 2 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 9 4 3 -1.</_>
        <_>
          9 9 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 9 4 4 -1.</_>
        <_>
          11 9 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 19 2 1 -1.</_>
        <_>
          8 19 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 4 4 11 -1.</_>
        <_>
          2 4 2 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 6 10 8 -1.</_>
        <_>
          5 8 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 8 3 5 -1.</_>
        <_>
          2 8 1 5 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 12 4 -1.</_>
        <_>
          8 0 6 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 4 15 -1.</_>
        <_>
          1 5 2 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 13 12 1 -1.</_>
        <_>
          7 13 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 3 9 -1.</_>
        <_>
          1 7 1 9 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 11 9 9 -1.</_>
        <_>
          6 14 3 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 10 19 10 -1.</_>
        <_>
          0 15 19 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 5 6 1 -1.</_>
        <_>
          13 5 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 10 6 6 -1.</_>
        <_>
          8 10 3 3 2.</_>
        <_>
          5 13 3 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 8 8 -1.</_>
        <_>
          4 8 4 4 2.</_>
        <_>
          0 12 4 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 7 20 10 -1.</_>
        <_>
          10 7 10 5 2.</_>
        <_>
          0 12 10 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          18 1 2 10 -1.</_>
        <_>
          19 1 1 5 2.</_>
        <_>
          18 6 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 7 4 8 -1.</_>
        <_>
          2 7 2 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 5 3 10 -1.</_>
        <_>
          17 5 1 10 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 11 1 6 -1.</_>
        <_>
          14 14 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 8 4 8 -1.</_>
        <_>
          13 8 2 4 2.</_>
        <_>
          11 12 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 5 4 7 -1.</_>
        <_>
          4 5 2 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 10 4 -1.</_>
        <_>
          1 17 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 16 8 4 -1.</_>
        <_>
          1 17 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 6 16 9 -1.</_>
        <_>
          0 9 16 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 8 10 6 -1.</_>
        <_>
          2 10 10 2 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 4 6 -1.</_>
        <_>
          5 16 4 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 0 8 5 -1.</_>
        <_>
          7 0 4 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 15 9 -1.</_>
        <_>
          5 5 5 3 9.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 4 13 8 -1.</_>
        <_>
          0 6 13 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 15 4 4 -1.</_>
        <_>
          4 15 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 0 18 1 -1.</_>
        <_>
          2 0 9 1 2.</_></rects>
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
          3 2 2 4 -1.</_>
        <_>
          4 2 1 2 2.</_>
        <_>
          3 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 2 18 -1.</_>
        <_>
          1 2 1 9 2.</_>
        <_>
          0 11 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 9 6 1 -1.</_>
        <_>
          5 9 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 0 2 19 -1.</_>
        <_>
          8 0 1 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 2 4 -1.</_>
        <_>
          2 2 1 2 2.</_>
        <_>
          1 4 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 2 6 2 -1.</_>
        <_>
          3 2 3 1 2.</_>
        <_>
          0 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 17 1 2 -1.</_>
        <_>
          10 18 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 1 4 -1.</_>
        <_>
          11 13 1 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          15 2 3 14 -1.</_>
        <_>
          16 2 1 14 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          17 1 2 9 -1.</_>
        <_>
          17 1 1 9 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 12 6 -1.</_>
        <_>
          13 10 6 3 2.</_>
        <_>
          7 13 6 3 2.</_></rects>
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
          4 15 2 2 -1.</_>
        <_>
          4 16 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 8 9 -1.</_>
        <_>
          0 11 8 3 3.</_></rects>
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
          0 10 2 10 -1.</_>
        <_>
          1 10 1 5 2.</_>
        <_>
          0 15 1 5 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 12 15 -1.</_>
        <_>
          4 5 4 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 4 4 -1.</_>
        <_>
          2 13 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 7 7 12 -1.</_>
        <_>
          5 10 7 6 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 11 2 3 -1.</_>
        <_>
          11 11 1 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 13 20 2 -1.</_>
        <_>
          0 13 10 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 6 7 8 -1.</_>
        <_>
          7 8 7 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 19 12 1 -1.</_>
        <_>
          6 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 6 13 -1.</_>
        <_>
          2 5 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 4 6 13 -1.</_>
        <_>
          16 4 2 13 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 0 6 2 -1.</_>
        <_>
          10 1 6 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 6 6 2 -1.</_>
        <_>
          14 6 3 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          14 7 4 13 -1.</_>
        <_>
          14 7 2 13 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 7 2 6 -1.</_>
        <_>
          3 7 1 6 2.</_></rects>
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
          2 13 4 6 -1.</_>
        <_>
          4 13 2 3 2.</_>
        <_>
          2 16 2 3 2.</_></rects>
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
          9 11 3 1 -1.</_>
        <_>
          10 11 1 1 3.</_></rects>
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
          4 16 15 4 -1.</_>
        <_>
          4 17 15 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 1 4 4 -1.</_>
        <_>
          8 1 2 4 2.</_></rects>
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
          4 1 16 19 -1.</_>
        <_>
          8 1 8 19 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 6 18 -1.</_>
        <_>
          0 6 6 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 10 2 6 -1.</_>
        <_>
          7 13 2 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 4 4 11 -1.</_>
        <_>
          17 4 2 11 2.</_></rects>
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
          0 0 18 15 -1.</_>
        <_>
          0 0 9 15 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 8 4 2 -1.</_>
        <_>
          1 8 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 19 12 1 -1.</_>
        <_>
          9 19 4 1 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          11 10 4 2 -1.</_>
        <_>
          11 10 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          6 11 12 3 -1.</_>
        <_>
          6 11 6 3 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          8 14 3 3 -1.</_>
        <_>
          9 14 1 3 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 19 4 1 -1.</_>
        <_>
          10 19 2 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 0 14 14 -1.</_>
        <_>
          4 7 14 7 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 5 8 2 -1.</_>
        <_>
          0 6 8 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 2 6 2 -1.</_>
        <_>
          16 2 3 1 2.</_>
        <_>
          13 3 3 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 12 2 1 -1.</_>
        <_>
          13 12 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          0 0 11 18 -1.</_>
        <_>
          0 6 11 6 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 6 2 11 -1.</_>
        <_>
          2 6 1 11 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          16 3 4 4 -1.</_>
        <_>
          18 3 2 2 2.</_>
        <_>
          16 5 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          10 1 10 8 -1.</_>
        <_>
          10 3 10 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          9 4 3 16 -1.</_>
        <_>
          9 8 3 8 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          5 13 2 1 -1.</_>
        <_>
          5 13 1 1 2.</_></rects>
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
          1 1 4 8 -1.</_>
        <_>
          3 1 2 4 2.</_>
        <_>
          1 5 2 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          1 2 4 4 -1.</_>
        <_>
          3 2 2 2 2.</_>
        <_>
          1 4 2 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          7 0 3 15 -1.</_>
        <_>
          8 0 1 15 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          4 1 12 4 -1.</_>
        <_>
          8 1 4 4 3.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          13 8 6 4 -1.</_>
        <_>
          13 8 3 4 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 13 16 2 -1.</_>
        <_>
          6 13 8 2 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          3 16 2 1 -1.</_>
        <_>
          3 16 1 1 2.</_></rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>
          2 11 2 9 -1.</_>
        <_>
          2 11 1 9 2.</_></rects>
      <tilted>0</tilted></_></features></cascade>
</opencv_storage>
