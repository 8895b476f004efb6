<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="da_DK">
<context>
    <name>DetectorOptions</name>
    <message>
        <source>Frames wider than about 1.5 times this are decimated by an integer factor</source>
        <translation>Billeder bredere end ca. 1,5 gange denne værdi nedskaleres med en heltalsfaktor</translation>
    </message>
    <message>
        <source>Rate of change t: a colour channel changed when max(a,b)/min(a,b) &gt; t</source>
        <translation>Ændringsforhold t: en farvekanal er ændret, når max(a,b)/min(a,b) &gt; t</translation>
    </message>
    <message>
        <source>Added to both values before the ratio, to ignore noise on dark tables</source>
        <translation>Lægges til begge værdier før forholdet, så støj på mørke borde ignoreres</translation>
    </message>
    <message>
        <source>Summed change of the changed channels that makes a pixel part of the hand</source>
        <translation>Samlet ændring i de ændrede kanaler, der gør en pixel til en del af hånden</translation>
    </message>
    <message>
        <source>The change threshold is raised to this many noise sigmas of the frame</source>
        <translation>Ændringstærsklen hæves til dette antal støj-sigma for billedet</translation>
    </message>
    <message>
        <source>Colour change that marks a pixel as hand even without a large intensity change (0 switches it off)</source>
        <translation>Farveændring, der markerer en pixel som hånd selv uden stor ændring i lysstyrke (0 slår det fra)</translation>
    </message>
    <message>
        <source>A channel ratio beyond this marks certain hand (seed of the boundary refinement)</source>
        <translation>Et kanalforhold over dette markerer sikker hånd (udgangspunkt for forfiningen af konturen)</translation>
    </message>
    <message>
        <source>Move the hand boundary onto the strongest edge (removes soft shadows, keeps pale nails)</source>
        <translation>Flyt håndens kontur ind på den stærkeste kant (fjerner bløde skygger, bevarer blege negle)</translation>
    </message>
    <message>
        <source>Median filter size for filling dark gaps near the hand (odd; 1 = off)</source>
        <translation>Størrelse af medianfilteret, der udfylder mørke huller nær hånden (ulige; 1 = fra)</translation>
    </message>
    <message>
        <source>Pixels near the hand darker than this may be filled by the median</source>
        <translation>Pixels nær hånden, der er mørkere end dette, kan udfyldes af medianen</translation>
    </message>
    <message>
        <source>Smallest hand area, as a fraction of the image area</source>
        <translation>Mindste håndareal som andel af billedets areal</translation>
    </message>
    <message>
        <source>Width of the border band that estimates the table without a background frame</source>
        <translation>Bredde af randbåndet, der anslår bordet, når der ikke er et baggrundsbillede</translation>
    </message>
    <message>
        <source>A narrowing below this fraction of the palm width is taken as the wrist</source>
        <translation>En indsnævring under denne andel af håndfladens bredde regnes som håndleddet</translation>
    </message>
    <message>
        <source>Contact with the image edge longer than this fraction of the palm width marks the forearm side</source>
        <translation>Kontakt med billedkanten, der er længere end denne andel af håndfladens bredde, markerer underarmens side</translation>
    </message>
    <message>
        <source>The palm faces the camera (flips left and right)</source>
        <translation>Håndfladen vender mod kameraet (bytter om på venstre og højre)</translation>
    </message>
    <message>
        <source>Gaussian smoothing of the hand contour before the tip search</source>
        <translation>Gaussisk udglatning af håndens kontur før søgningen efter fingerspidser</translation>
    </message>
    <message>
        <source>How far from the palm centre a fingertip must lie</source>
        <translation>Hvor langt fra håndfladens midte en fingerspids skal ligge</translation>
    </message>
    <message>
        <source>Gaps shallower than this are taken as touching fingers and extended</source>
        <translation>Mellemrum, der er lavere end dette, regnes som fingre, der rører hinanden, og forlænges</translation>
    </message>
    <message>
        <source>How far a gap between touching fingers may be extended along the valley</source>
        <translation>Hvor langt et mellemrum mellem fingre, der rører hinanden, må forlænges langs furen</translation>
    </message>
    <message>
        <source>Index: tip to PIP</source>
        <translation>Pegefinger: spids til PIP</translation>
    </message>
    <message>
        <source>Middle: tip to PIP</source>
        <translation>Langfinger: spids til PIP</translation>
    </message>
    <message>
        <source>Ring: tip to PIP</source>
        <translation>Ringfinger: spids til PIP</translation>
    </message>
    <message>
        <source>Little: tip to PIP</source>
        <translation>Lillefinger: spids til PIP</translation>
    </message>
    <message>
        <source>Index: tip to PIP over the tip-to-gap length</source>
        <translation>Pegefinger: spids til PIP i forhold til længden fra spids til mellemrum</translation>
    </message>
    <message>
        <source>Middle: tip to PIP over the tip-to-gap length</source>
        <translation>Langfinger: spids til PIP i forhold til længden fra spids til mellemrum</translation>
    </message>
    <message>
        <source>Ring: tip to PIP over the tip-to-gap length</source>
        <translation>Ringfinger: spids til PIP i forhold til længden fra spids til mellemrum</translation>
    </message>
    <message>
        <source>Little: tip to PIP over the tip-to-gap length</source>
        <translation>Lillefinger: spids til PIP i forhold til længden fra spids til mellemrum</translation>
    </message>
    <message>
        <source>Index: tip to DIP over tip to PIP</source>
        <translation>Pegefinger: spids til DIP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>Middle: tip to DIP over tip to PIP</source>
        <translation>Langfinger: spids til DIP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>Ring: tip to DIP over tip to PIP</source>
        <translation>Ringfinger: spids til DIP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>Little: tip to DIP over tip to PIP</source>
        <translation>Lillefinger: spids til DIP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>Index: PIP to MCP over tip to PIP</source>
        <translation>Pegefinger: PIP til MCP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>Middle: PIP to MCP over tip to PIP</source>
        <translation>Langfinger: PIP til MCP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>Ring: PIP to MCP over tip to PIP</source>
        <translation>Ringfinger: PIP til MCP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>Little: PIP to MCP over tip to PIP</source>
        <translation>Lillefinger: PIP til MCP i forhold til spids til PIP</translation>
    </message>
    <message>
        <source>MCP beyond the level of its open gaps</source>
        <translation>MCP ud over niveauet for de åbne mellemrum ved siden af</translation>
    </message>
    <message>
        <source>Thumb: tip to IP along its centre line</source>
        <translation>Tommelfinger: spids til IP langs midterlinjen</translation>
    </message>
    <message>
        <source>Thumb: tip to MCP along its centre line</source>
        <translation>Tommelfinger: spids til MCP langs midterlinjen</translation>
    </message>
    <message>
        <source>How far the web between two long fingers is followed beyond the outline&apos;s notch, along the dark slit or crease between them (0 = the web is the notch)</source>
        <translation>Hvor langt svømmehuden mellem to lange fingre følges ud over omridsets hak, langs den mørke spalte eller fure mellem dem (0 = svømmehuden er hakket)</translation>
    </message>
    <message>
        <source>Reject implausible hands</source>
        <translation>Afvis usandsynlige hænder</translation>
    </message>
    <message>
        <source>How far outside the hand area a joint may lie</source>
        <translation>Hvor langt uden for håndens område et led må ligge</translation>
    </message>
    <message>
        <source>Neighbouring MCP joints closer than this overlap</source>
        <translation>Nabo-MCP-led, der ligger tættere end dette, overlapper</translation>
    </message>
    <message>
        <source>Widest plausible angle between neighbouring long fingers</source>
        <translation>Største sandsynlige vinkel mellem to lange nabofingre</translation>
    </message>
    <message>
        <source>Narrowest plausible finger, relative to the median width</source>
        <translation>Smalleste sandsynlige finger i forhold til medianbredden</translation>
    </message>
    <message>
        <source>Widest plausible finger, relative to the median width</source>
        <translation>Bredeste sandsynlige finger i forhold til medianbredden</translation>
    </message>
    <message>
        <source>Nearest plausible fingertip to the palm centre</source>
        <translation>Nærmeste sandsynlige fingerspids ved håndfladens midte</translation>
    </message>
    <message>
        <source>Farthest plausible fingertip from the palm centre</source>
        <translation>Fjerneste sandsynlige fingerspids fra håndfladens midte</translation>
    </message>
    <message>
        <source>Nearest plausible MCP joint to the palm centre</source>
        <translation>Nærmeste sandsynlige MCP-led ved håndfladens midte</translation>
    </message>
    <message>
        <source>Farthest plausible MCP joint from the palm centre</source>
        <translation>Fjerneste sandsynlige MCP-led fra håndfladens midte</translation>
    </message>
    <message>
        <source>A pixel darker than the stored empty table in every channel whose colour differs from the table&apos;s by less than this is a cast shadow, not hand (0 switches it off; not used when the table is estimated from the frame)</source>
        <translation>En pixel, der er mørkere end det gemte tomme bord i alle kanaler, og hvis farve afviger mindre end dette fra bordets, er en kastet skygge, ikke hånd (0 slår det fra; bruges ikke, når bordet er skønnet ud fra billedet)</translation>
    </message>
    <message>
        <source>A shadow keeps at least this share of the table&apos;s brightness</source>
        <translation>En skygge beholder mindst denne andel af bordets lysstyrke</translation>
    </message>
    <message>
        <source>The colour change must also exceed this many noise sigmas of the chromaticity</source>
        <translation>Farveændringen skal også overstige så mange støj-sigma af kromaticiteten</translation>
    </message>
    <message>
        <source>How far a fingertip cap&apos;s apex must rise above the chord of its arc</source>
        <translation>Hvor langt en fingerspids&apos; top skal rage op over korden af dens bue</translation>
    </message>
    <message>
        <source>How far the outline must turn around a fingertip cap</source>
        <translation>Hvor meget omridset skal dreje rundt om en fingerspids</translation>
    </message>
    <message>
        <source>Weight of the gap-based MCP against the PIP-based one where the gaps are open</source>
        <translation>Vægt af det mellemrumsbaserede MCP mod det PIP-baserede, hvor mellemrummene er åbne</translation>
    </message>
    <message>
        <source>Spread of the PIP&apos;s expected place: it moves onto the knuckle&apos;s skin creases within about 3.5 times this (0 = off)</source>
        <translation>Spredning af PIP-leddets forventede sted: det flyttes ind på knoens hudfolder inden for ca. 3,5 gange dette (0 = fra)</translation>
    </message>
    <message>
        <source>Shortest plausible little/middle tip-to-MCP length ratio</source>
        <translation>Mindste plausible længdeforhold lillefinger/langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Longest plausible little/middle tip-to-MCP length ratio</source>
        <translation>Største plausible længdeforhold lillefinger/langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Shortest plausible index/middle tip-to-MCP length ratio</source>
        <translation>Mindste plausible længdeforhold pegefinger/langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Longest plausible index/middle tip-to-MCP length ratio</source>
        <translation>Største plausible længdeforhold pegefinger/langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Shortest plausible ring/middle tip-to-MCP length ratio</source>
        <translation>Mindste plausible længdeforhold ringfinger/langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Longest plausible ring/middle tip-to-MCP length ratio</source>
        <translation>Største plausible længdeforhold ringfinger/langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Shortest plausible middle finger, tip to MCP</source>
        <translation>Korteste plausible langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Longest plausible middle finger, tip to MCP</source>
        <translation>Længste plausible langfinger, spids til MCP</translation>
    </message>
    <message>
        <source>Widest plausible angle between the thumb (MCP to tip) and the index finger</source>
        <translation>Største plausible vinkel mellem tommelfingeren (MCP til spids) og pegefingeren</translation>
    </message>
    <message>
        <source>Longest plausible little/index tip-to-MCP length ratio</source>
        <translation>Største plausible længdeforhold lillefinger/pegefinger, spids til MCP</translation>
    </message>
</context>
<context>
    <name>DetectorUnits</name>
    <message>
        <source>FW</source>
        <translation>FW</translation>
    </message>
    <message>
        <source>chromaticity</source>
        <translation>kromaticitet</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>grader</translation>
    </message>
    <message>
        <source>fraction</source>
        <translation>andel</translation>
    </message>
    <message>
        <source>grey levels</source>
        <translation>gråtoner</translation>
    </message>
    <message>
        <source>of L</source>
        <translation>af L</translation>
    </message>
    <message>
        <source>palm radii</source>
        <translation>håndfladeradier</translation>
    </message>
    <message>
        <source>proc px</source>
        <translation>beh. px</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>ratio</source>
        <translation>forhold</translation>
    </message>
    <message>
        <source>sigma</source>
        <translation>sigma</translation>
    </message>
    <message>
        <source>weight</source>
        <translation>vægt</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>Kan ikke skrive %1: %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Cannot create the folder %1</source>
        <translation>Kan ikke oprette mappen %1</translation>
    </message>
    <message>
        <source>no session.json in this folder</source>
        <translation>der er ingen session.json i denne mappe</translation>
    </message>
    <message>
        <source>not valid JSON (%1)</source>
        <translation>ikke gyldig JSON (%1)</translation>
    </message>
    <message>
        <source>not a session file</source>
        <translation>ikke en sessionsfil</translation>
    </message>
    <message>
        <source>unsupported session version</source>
        <translation>sessionsversionen understøttes ikke</translation>
    </message>
    <message>
        <source>patient_code is missing or invalid</source>
        <translation>patient_code mangler eller er ugyldig</translation>
    </message>
    <message>
        <source>cannot read the empty-table frame</source>
        <translation>kan ikke læse billedet af det tomme bord</translation>
    </message>
    <message>
        <source>a joint of a stable set has no x/y</source>
        <translation>et led i et stabilt sæt har ingen x/y</translation>
    </message>
    <message>
        <source>cannot read the frame of a stable set</source>
        <translation>kan ikke læse billedet til et stabilt sæt</translation>
    </message>
</context>
<context>
    <name>fj::ui::BackgroundDialog</name>
    <message>
        <source>Capture empty table</source>
        <translation>Optag tomt bord</translation>
    </message>
    <message numerus="yes">
        <source>Remove the hand and everything else from the table. Capturing in %n s…</source>
        <translation>
            <numerusform>Fjern hånden og alt andet fra bordet. Optager om %n sekund…</numerusform>
            <numerusform>Fjern hånden og alt andet fra bordet. Optager om %n sekunder…</numerusform>
        </translation>
    </message>
    <message>
        <source>Capturing the empty table — keep it clear…</source>
        <translation>Optager det tomme bord — hold det frit…</translation>
    </message>
</context>
<context>
    <name>fj::ui::CalibrationRunner</name>
    <message>
        <source>A calibration is already running.</source>
        <translation>En kalibrering kører allerede.</translation>
    </message>
    <message>
        <source>Calibration cancelled.</source>
        <translation>Kalibreringen blev annulleret.</translation>
    </message>
    <message>
        <source>Calibration failed: %1</source>
        <translation>Kalibreringen mislykkedes: %1</translation>
    </message>
    <message>
        <source>RMS reprojection error: left %1 px, right %2 px, stereo %3 px.</source>
        <translation>RMS-reprojektionsfejl: venstre %1 px, højre %2 px, stereo %3 px.</translation>
    </message>
    <message>
        <source>Baseline %1 mm; %2 of %3 pairs used; table frame from pair &quot;%4&quot;%5.</source>
        <translation>Basislinje %1 mm; %2 af %3 par brugt; bordets koordinatsystem fra parret &quot;%4&quot;%5.</translation>
    </message>
    <message>
        <source> (not known to lie flat)</source>
        <translation> (ikke kendt at ligge fladt)</translation>
    </message>
    <message>
        <source>Rejected pairs:</source>
        <translation>Afviste par:</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Advarsel: %1</translation>
    </message>
</context>
<context>
    <name>fj::ui::DetectionPanel</name>
    <message>
        <source>Thumb</source>
        <translation>Tommelfinger</translation>
    </message>
    <message>
        <source>Index</source>
        <translation>Pegefinger</translation>
    </message>
    <message>
        <source>Middle</source>
        <translation>Langfinger</translation>
    </message>
    <message>
        <source>Ring</source>
        <translation>Ringfinger</translation>
    </message>
    <message>
        <source>Little</source>
        <translation>Lillefinger</translation>
    </message>
    <message>
        <source>tip</source>
        <translation>spids</translation>
    </message>
    <message>
        <source>DIP</source>
        <translation>DIP</translation>
    </message>
    <message>
        <source>IP</source>
        <translation>IP</translation>
    </message>
    <message>
        <source>PIP</source>
        <translation>PIP</translation>
    </message>
    <message>
        <source>MCP</source>
        <translation>MCP</translation>
    </message>
    <message>
        <source>No hand</source>
        <translation>Ingen hånd</translation>
    </message>
    <message>
        <source>Hand partly outside the working area</source>
        <translation>Hånden er delvis uden for arbejdsområdet</translation>
    </message>
    <message>
        <source>Wrong hand</source>
        <translation>Forkert hånd</translation>
    </message>
    <message>
        <source>Detection rejected</source>
        <translation>Detektion afvist</translation>
    </message>
    <message>
        <source>Moving</source>
        <translation>I bevægelse</translation>
    </message>
    <message>
        <source>Holding still</source>
        <translation>Holdes stille</translation>
    </message>
    <message>
        <source>Stable — ready to scan</source>
        <translation>Stabil — klar til scanning</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>Tilstand:</translation>
    </message>
    <message>
        <source>Hand:</source>
        <translation>Hånd:</translation>
    </message>
    <message>
        <source>Expected hand:</source>
        <translation>Forventet hånd:</translation>
    </message>
    <message>
        <source>Finger width:</source>
        <translation>Fingerbredde:</translation>
    </message>
    <message>
        <source>Either</source>
        <translation>Begge</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Venstre</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Højre</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Led</translation>
    </message>
    <message>
        <source>x (px)</source>
        <translation>x (px)</translation>
    </message>
    <message>
        <source>y (px)</source>
        <translation>y (px)</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>Sikkerhed</translation>
    </message>
    <message>
        <source>Moved (px)</source>
        <translation>Flyttet (px)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <source>The right hand is placed, but this scan is for the left hand.</source>
        <translation>Den højre hånd er lagt frem, men denne scanning er til den venstre hånd.</translation>
    </message>
    <message>
        <source>The left hand is placed, but this scan is for the right hand.</source>
        <translation>Den venstre hånd er lagt frem, men denne scanning er til den højre hånd.</translation>
    </message>
</context>
<context>
    <name>fj::ui::EvaluationView</name>
    <message>
        <source>Labels (COCO JSON):</source>
        <translation>Annoteringer (COCO JSON):</translation>
    </message>
    <message>
        <source>Images folder (optional):</source>
        <translation>Billedmappe (valgfri):</translation>
    </message>
    <message>
        <source>Empty-table frame for all (optional):</source>
        <translation>Billede af tomt bord til alle (valgfrit):</translation>
    </message>
    <message>
        <source>Fingertip boxes (optional):</source>
        <translation>Fingerspidsbokse (valgfri):</translation>
    </message>
    <message>
        <source>Subjects table (optional):</source>
        <translation>Forsøgspersontabel (valgfri):</translation>
    </message>
    <message>
        <source>Per-subject empty tables (optional):</source>
        <translation>Tomme borde pr. forsøgsperson (valgfri):</translation>
    </message>
    <message>
        <source>Verification on</source>
        <translation>Verificering slået til</translation>
    </message>
    <message>
        <source>Run evaluation</source>
        <translation>Kør evaluering</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuller</translation>
    </message>
    <message>
        <source>Save report…</source>
        <translation>Gem rapport…</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Oversigt</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Figurer</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Gennemse…</translation>
    </message>
    <message>
        <source>Choose a labels file first.</source>
        <translation>Vælg først en annoteringsfil.</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>Indlæser…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Annulleret.</translation>
    </message>
    <message>
        <source>The evaluation failed: %1</source>
        <translation>Evalueringen mislykkedes: %1</translation>
    </message>
    <message>
        <source>%1 of %2: %3</source>
        <translation>%1 af %2: %3</translation>
    </message>
    <message>
        <source>%1 images evaluated, %2 accepted.</source>
        <translation>%1 billeder evalueret, %2 godkendt.</translation>
    </message>
    <message>
        <source>Save the report into folder</source>
        <translation>Gem rapporten i mappen</translation>
    </message>
    <message>
        <source>Report saved to %1</source>
        <translation>Rapporten er gemt i %1</translation>
    </message>
    <message>
        <source>Save report</source>
        <translation>Gem rapport</translation>
    </message>
    <message>
        <source>Split by label fields (optional):</source>
        <translation>Opdel efter etiketfelter (valgfrit):</translation>
    </message>
    <message>
        <source>e.g. mcp_annotators, separated by commas</source>
        <translation>f.eks. mcp_annotators, adskilt med kommaer</translation>
    </message>
    <message>
        <source>Per-image fields of the labels file by which the results are also split, each split per kind of point (subject, hand and table are split anyway)</source>
        <translation>Felter pr. billede i etiketfilen, som resultaterne også opdeles efter, hver opdeling pr. punkttype (person, hånd og bord opdeles altid)</translation>
    </message>
</context>
<context>
    <name>fj::ui::FirstStartWizard</name>
    <message>
        <source>Welcome to FingerJoint</source>
        <translation>Velkommen til FingerJoint</translation>
    </message>
    <message>
        <source>Where do the images come from?</source>
        <translation>Hvor kommer billederne fra?</translation>
    </message>
    <message>
        <source>FingerJoint watches a camera looking down at the table. Without a camera, the demo plays a synthetic hand so that you can try everything.</source>
        <translation>FingerJoint følger et kamera, der ser ned på bordet. Uden kamera viser demoen en syntetisk hånd, så du kan prøve det hele.</translation>
    </message>
    <message>
        <source>Demo (no camera needed)</source>
        <translation>Demo (kræver intet kamera)</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Kamera:</translation>
    </message>
    <message>
        <source>No camera was found on this computer (no /dev/video* device). Connect one and start FingerJoint again, or use the demo.</source>
        <translation>Der blev ikke fundet noget kamera på denne computer (ingen /dev/video*-enhed). Tilslut et, og start FingerJoint igen, eller brug demoen.</translation>
    </message>
    <message>
        <source>Capture the empty table</source>
        <translation>Optag det tomme bord</translation>
    </message>
    <message>
        <source>The detector compares every frame with a picture of the empty table. Remove hands and objects from the table, then capture it. It is kept for this camera and its settings.</source>
        <translation>Detektoren sammenligner hvert billede med et billede af det tomme bord. Fjern hænder og genstande fra bordet, og optag det derefter. Det gemmes for dette kamera og dets indstillinger.</translation>
    </message>
    <message>
        <source>Capture empty table…</source>
        <translation>Optag tomt bord…</translation>
    </message>
    <message>
        <source>Place a hand</source>
        <translation>Læg en hånd frem</translation>
    </message>
    <message>
        <source>Place a hand palm down in the working area, fingers a little apart. The state below follows what the detector sees.</source>
        <translation>Læg en hånd med håndfladen nedad i arbejdsområdet, med fingrene lidt fra hinanden. Tilstanden nedenfor følger det, detektoren ser.</translation>
    </message>
    <message>
        <source>Waiting for the first frame…</source>
        <translation>Venter på det første billede…</translation>
    </message>
    <message>
        <source>Detected: a %1 hand with all five fingers. You are ready.</source>
        <translation>Fundet: en %1 hånd med alle fem fingre. Du er klar.</translation>
    </message>
    <message>
        <source>left</source>
        <translation>venstre</translation>
    </message>
    <message>
        <source>right</source>
        <translation>højre</translation>
    </message>
    <message>
        <source>No hand in view yet.</source>
        <translation>Endnu ingen hånd i billedet.</translation>
    </message>
    <message>
        <source>That is the right hand; this scan is for the left hand.</source>
        <translation>Det er den højre hånd; denne scanning er til den venstre hånd.</translation>
    </message>
    <message>
        <source>That is the left hand; this scan is for the right hand.</source>
        <translation>Det er den venstre hånd; denne scanning er til den højre hånd.</translation>
    </message>
</context>
<context>
    <name>fj::ui::LabellingPrompts</name>
    <message>
        <source>Save Into It</source>
        <translation>Gem i den</translation>
    </message>
    <message>
        <source>Save As New File…</source>
        <translation>Gem som ny fil…</translation>
    </message>
    <message>
        <source>Unsaved Labels</source>
        <translation>Ikke-gemte annoteringer</translation>
    </message>
    <message>
        <source>Save As…</source>
        <translation>Gem som…</translation>
    </message>
    <message>
        <source>Discard Changes</source>
        <translation>Kassér ændringer</translation>
    </message>
</context>
<context>
    <name>fj::ui::LabellingWidget</name>
    <message>
        <source>nothing differs from the table</source>
        <translation>intet adskiller sig fra bordet</translation>
    </message>
    <message>
        <source>the hand is too small</source>
        <translation>hånden er for lille</translation>
    </message>
    <message>
        <source>the hand leaves the image</source>
        <translation>hånden går ud over billedet</translation>
    </message>
    <message>
        <source>no wrist side found</source>
        <translation>håndleddets side blev ikke fundet</translation>
    </message>
    <message>
        <source>fewer than five fingertips</source>
        <translation>færre end fem fingerspidser</translation>
    </message>
    <message>
        <source>no thumb found</source>
        <translation>ingen tommelfinger fundet</translation>
    </message>
    <message>
        <source>a gap between fingers not found</source>
        <translation>et mellemrum mellem fingre blev ikke fundet</translation>
    </message>
    <message>
        <source>a joint outside the hand</source>
        <translation>et led uden for hånden</translation>
    </message>
    <message>
        <source>implausible joint distances</source>
        <translation>usandsynlige ledafstande</translation>
    </message>
    <message>
        <source>fingers cross</source>
        <translation>fingre krydser hinanden</translation>
    </message>
    <message>
        <source>MCP joints overlap</source>
        <translation>MCP-led overlapper</translation>
    </message>
    <message>
        <source>implausible finger lengths</source>
        <translation>usandsynlige fingerlængder</translation>
    </message>
    <message>
        <source>implausible finger widths</source>
        <translation>usandsynlige fingerbredder</translation>
    </message>
    <message>
        <source>the other hand</source>
        <translation>den anden hånd</translation>
    </message>
    <message>
        <source>the background frame has another size</source>
        <translation>baggrundsbilledet har en anden størrelse</translation>
    </message>
    <message>
        <source>the image cannot be read</source>
        <translation>billedet kan ikke læses</translation>
    </message>
    <message>
        <source>the image format is not supported</source>
        <translation>billedformatet understøttes ikke</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Fortryd</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Gentag</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation>Ctrl+Shift+Z</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Fortryd</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Gentag</translation>
    </message>
    <message>
        <source>Labelling</source>
        <translation>Annotering</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Åbn</translation>
    </message>
    <message>
        <source>Pre-fill</source>
        <translation>Forudfyld</translation>
    </message>
    <message>
        <source>Accept All</source>
        <translation>Godkend alle</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Ryd</translation>
    </message>
    <message>
        <source>Finger Width</source>
        <translation>Fingerbredde</translation>
    </message>
    <message>
        <source>Flag</source>
        <translation>Markér</translation>
    </message>
    <message>
        <source>Next Unfinished</source>
        <translation>Næste ufærdige</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Tilpas</translation>
    </message>
    <message>
        <source>1:1</source>
        <translation>1:1</translation>
    </message>
    <message>
        <source>Magnifier</source>
        <translation>Lup</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Sammenlign</translation>
    </message>
    <message>
        <source>Keys (F1)</source>
        <translation>Taster (F1)</translation>
    </message>
    <message>
        <source>Brightness of the display (the image file is not changed)</source>
        <translation>Visningens lysstyrke (billedfilen ændres ikke)</translation>
    </message>
    <message>
        <source>Contrast of the display (the image file is not changed)</source>
        <translation>Visningens kontrast (billedfilen ændres ikke)</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Nulstil</translation>
    </message>
    <message>
        <source>Brightness</source>
        <translation>Lysstyrke</translation>
    </message>
    <message>
        <source>Contrast</source>
        <translation>Kontrast</translation>
    </message>
    <message>
        <source>All images</source>
        <translation>Alle billeder</translation>
    </message>
    <message>
        <source>Unfinished</source>
        <translation>Ufærdige</translation>
    </message>
    <message>
        <source>Not started</source>
        <translation>Ikke påbegyndt</translation>
    </message>
    <message>
        <source>Partly labelled</source>
        <translation>Delvis annoteret</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Færdig</translation>
    </message>
    <message>
        <source>Flagged</source>
        <translation>Markeret</translation>
    </message>
    <message>
        <source>Find (Ctrl+F): name, subject, notes</source>
        <translation>Søg (Ctrl+F): navn, forsøgsperson, noter</translation>
    </message>
    <message>
        <source>&lt;b&gt;Images&lt;/b&gt;</source>
        <translation>&lt;b&gt;Billeder&lt;/b&gt;</translation>
    </message>
    <message>
        <source>MCP, PIP (thumb IP) and tip: 15 points</source>
        <translation>MCP, PIP (tommelfinger IP) og spids: 15 punkter</translation>
    </message>
    <message>
        <source>All 21 points (DIPs, thumb CMC, wrist)</source>
        <translation>Alle 21 punkter (DIP-led, tommelfingerens CMC, håndled)</translation>
    </message>
    <message>
        <source>The points an image needs before it counts as done, in the guided order; the others can still be placed</source>
        <translation>De punkter, et billede skal have for at tælle som færdigt, i den vejledte rækkefølge; de øvrige kan stadig placeres</translation>
    </message>
    <message>
        <source>Click to place the point named at the cursor; the next one follows. Drag a point to move it, Ctrl+Shift+drag moves the whole hand. F pre-fills from the detector, Return accepts. F1 lists every key.</source>
        <translation>Klik for at placere punktet, der er nævnt ved markøren; det næste følger. Træk i et punkt for at flytte det, Ctrl+Shift+træk flytter hele hånden. F forudfylder fra detektoren, Retur godkender. F1 viser alle taster.</translation>
    </message>
    <message>
        <source>visible</source>
        <translation>synlig</translation>
    </message>
    <message>
        <source>occluded / estimated</source>
        <translation>skjult / anslået</translation>
    </message>
    <message>
        <source>detector&apos;s suggestion (not a label yet)</source>
        <translation>detektorens forslag (endnu ikke en annotering)</translation>
    </message>
    <message>
        <source>compare view: the other labels, error &lt; 0.25 / 0.5 / more FW</source>
        <translation>sammenligning: de andre annoteringer, fejl &lt; 0,25 / 0,5 / mere FW</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkter</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Billede</translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation>&amp;Annoteringer</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Rediger</translation>
    </message>
    <message>
        <source>&amp;Point</source>
        <translation>&amp;Punkt</translation>
    </message>
    <message>
        <source>&amp;Go</source>
        <translation>&amp;Gå til</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Vis</translation>
    </message>
    <message>
        <source>Mouse</source>
        <translation>Mus</translation>
    </message>
    <message>
        <source>Click</source>
        <translation>Klik</translation>
    </message>
    <message>
        <source>place the point named at the cursor</source>
        <translation>placer punktet, der er nævnt ved markøren</translation>
    </message>
    <message>
        <source>Drag a point</source>
        <translation>Træk i et punkt</translation>
    </message>
    <message>
        <source>move that point only</source>
        <translation>flyt kun det punkt</translation>
    </message>
    <message>
        <source>Ctrl+Shift+drag</source>
        <translation>Ctrl+Shift+træk</translation>
    </message>
    <message>
        <source>move the whole hand</source>
        <translation>flyt hele hånden</translation>
    </message>
    <message>
        <source>Drag a suggestion</source>
        <translation>Træk i et forslag</translation>
    </message>
    <message>
        <source>accept it where you drop it</source>
        <translation>godkend det, hvor du slipper det</translation>
    </message>
    <message>
        <source>Double-click suggestion</source>
        <translation>Dobbeltklik på forslag</translation>
    </message>
    <message>
        <source>accept it</source>
        <translation>godkend det</translation>
    </message>
    <message>
        <source>Drag elsewhere, middle</source>
        <translation>Træk andetsteds, midterknap</translation>
    </message>
    <message>
        <source>pan</source>
        <translation>panorer</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Hjul</translation>
    </message>
    <message>
        <source>zoom at the cursor</source>
        <translation>zoom ved markøren</translation>
    </message>
    <message>
        <source>Right-click</source>
        <translation>Højreklik</translation>
    </message>
    <message>
        <source>point menu</source>
        <translation>punktmenu</translation>
    </message>
    <message>
        <source>Arrow keys</source>
        <translation>Piletaster</translation>
    </message>
    <message>
        <source>nudge the current point (Shift: ×10)</source>
        <translation>skub det aktuelle punkt (Shift: ×10)</translation>
    </message>
    <message>
        <source>Visibility</source>
        <translation>Synlighed</translation>
    </message>
    <message>
        <source>Detector</source>
        <translation>Detektor</translation>
    </message>
    <message>
        <source>Images</source>
        <translation>Billeder</translation>
    </message>
    <message>
        <source>Edit</source>
        <translation>Rediger</translation>
    </message>
    <message>
        <source>View</source>
        <translation>Vis</translation>
    </message>
    <message>
        <source>Finger width: click one edge of the middle finger across its PIP, then the other (Esc cancels)</source>
        <translation>Fingerbredde: klik på den ene kant af langfingeren ud for PIP-leddet og derefter på den anden (Esc annullerer)</translation>
    </message>
    <message>
        <source>Flag for review</source>
        <translation>Markér til gennemsyn</translation>
    </message>
    <message>
        <source>Remove review flag</source>
        <translation>Fjern markering til gennemsyn</translation>
    </message>
    <message>
        <source>Finger width measurement cancelled</source>
        <translation>Måling af fingerbredde annulleret</translation>
    </message>
    <message>
        <source>Every point is placed. Select a point (keys or list) to place it again, drag a point to move it, or press N for the next unfinished image.</source>
        <translation>Alle punkter er placeret. Vælg et punkt (taster eller liste) for at placere det igen, træk i et punkt for at flytte det, eller tryk N for næste ufærdige billede.</translation>
    </message>
    <message>
        <source>Set subject code</source>
        <translation>Angiv forsøgspersonkode</translation>
    </message>
    <message>
        <source>Set hand side</source>
        <translation>Angiv håndside</translation>
    </message>
    <message>
        <source>Set table colour</source>
        <translation>Angiv bordfarve</translation>
    </message>
    <message>
        <source>Set background frame</source>
        <translation>Angiv baggrundsbillede</translation>
    </message>
    <message>
        <source>Edit notes</source>
        <translation>Rediger noter</translation>
    </message>
    <message>
        <source>Clear finger width</source>
        <translation>Ryd fingerbredde</translation>
    </message>
    <message>
        <source>%1 selected: drag it, click to place it again, or use V / O / X / Del</source>
        <translation>%1 valgt: træk i det, klik for at placere det igen, eller brug V / O / X / Del</translation>
    </message>
    <message>
        <source>Place %1</source>
        <translation>Placer %1</translation>
    </message>
    <message>
        <source>%1 × %2 px</source>
        <translation>%1 × %2 px</translation>
    </message>
    <message>
        <source>cannot be read</source>
        <translation>kan ikke læses</translation>
    </message>
    <message>
        <source>%1 of %2 images done</source>
        <translation>%1 af %2 billeder færdige</translation>
    </message>
    <message>
        <source>%1/%2 points</source>
        <translation>%1/%2 punkter</translation>
    </message>
    <message>
        <source>zoom %1%</source>
        <translation>zoom %1%</translation>
    </message>
    <message>
        <source>x %1  y %2</source>
        <translation>x %1  y %2</translation>
    </message>
    <message>
        <source>no labels file</source>
        <translation>ingen annoteringsfil</translation>
    </message>
    <message>
        <source>saved: %1</source>
        <translation>gemt: %1</translation>
    </message>
    <message>
        <source>not saved</source>
        <translation>ikke gemt</translation>
    </message>
    <message>
        <source>This folder has no images.</source>
        <translation>Denne mappe har ingen billeder.</translation>
    </message>
    <message>
        <source>This image cannot be read, so it cannot be labelled:
%1</source>
        <translation>Dette billede kan ikke læses og kan derfor ikke annoteres:
%1</translation>
    </message>
    <message>
        <source>Move %1</source>
        <translation>Flyt %1</translation>
    </message>
    <message>
        <source>All %1 points placed. N: next unfinished image.</source>
        <translation>Alle %1 punkter er placeret. N: næste ufærdige billede.</translation>
    </message>
    <message>
        <source>Place %1 from its suggestion</source>
        <translation>Placer %1 ud fra forslaget</translation>
    </message>
    <message>
        <source>Accept the suggestion for %1</source>
        <translation>Godkend forslaget til %1</translation>
    </message>
    <message numerus="yes">
        <source>Accept %n suggestion(s)</source>
        <translation>
            <numerusform>Godkend %n forslag</numerusform>
            <numerusform>Godkend %n forslag</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n suggestion(s) accepted: drag any point that is off, then N for the next image</source>
        <translation>
            <numerusform>%n forslag godkendt: træk i et punkt, der sidder forkert, og tryk derefter N for næste billede</numerusform>
            <numerusform>%n forslag godkendt: træk i de punkter, der sidder forkert, og tryk derefter N for næste billede</numerusform>
        </translation>
    </message>
    <message>
        <source>Clear suggestions</source>
        <translation>Ryd forslag</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>Slet %1</translation>
    </message>
    <message>
        <source>The next click places %1 as occluded / estimated</source>
        <translation>Næste klik placerer %1 som skjult / anslået</translation>
    </message>
    <message>
        <source>The next click places %1 as visible</source>
        <translation>Næste klik placerer %1 som synlig</translation>
    </message>
    <message>
        <source>Mark %1 estimated</source>
        <translation>Markér %1 som anslået</translation>
    </message>
    <message>
        <source>Mark %1 visible</source>
        <translation>Markér %1 som synlig</translation>
    </message>
    <message>
        <source>%1 no longer absent</source>
        <translation>%1 ikke længere fraværende</translation>
    </message>
    <message>
        <source>Mark %1 absent</source>
        <translation>Markér %1 som fraværende</translation>
    </message>
    <message>
        <source>Move the whole hand</source>
        <translation>Flyt hele hånden</translation>
    </message>
    <message>
        <source>The two clicks are too close: measure the finger width again (W)</source>
        <translation>De to klik ligger for tæt: mål fingerbredden igen (W)</translation>
    </message>
    <message>
        <source>Measure finger width</source>
        <translation>Mål fingerbredde</translation>
    </message>
    <message>
        <source>Finger width %1 px</source>
        <translation>Fingerbredde %1 px</translation>
    </message>
    <message>
        <source>Copy metadata from %1</source>
        <translation>Kopiér metadata fra %1</translation>
    </message>
    <message>
        <source>No earlier image has metadata to copy</source>
        <translation>Intet tidligere billede har metadata at kopiere</translation>
    </message>
    <message>
        <source>This is the last image</source>
        <translation>Dette er det sidste billede</translation>
    </message>
    <message>
        <source>This is the first image</source>
        <translation>Dette er det første billede</translation>
    </message>
    <message>
        <source>Every image in the list is done</source>
        <translation>Alle billeder på listen er færdige</translation>
    </message>
    <message>
        <source>The thumb has no DIP joint</source>
        <translation>Tommelfingeren har intet DIP-led</translation>
    </message>
    <message>
        <source>Pre-fill without a background frame: %1</source>
        <translation>Forudfyldning uden baggrundsbillede: %1</translation>
    </message>
    <message>
        <source>Running the detector…</source>
        <translation>Kører detektoren…</translation>
    </message>
    <message>
        <source>Running the detector with the background frame %1…</source>
        <translation>Kører detektoren med baggrundsbilledet %1…</translation>
    </message>
    <message>
        <source>The detector found no joints in %1%2</source>
        <translation>Detektoren fandt ingen led i %1%2</translation>
    </message>
    <message>
        <source>Nothing to suggest: every point the detector found is already placed</source>
        <translation>Intet at foreslå: alle punkter, detektoren fandt, er allerede placeret</translation>
    </message>
    <message>
        <source>Pre-fill from the detector</source>
        <translation>Forudfyld fra detektoren</translation>
    </message>
    <message numerus="yes">
        <source>%n suggestion(s) from the detector on %1: Return accepts all, A the current one; drag one to move it, Shift+Del clears them</source>
        <translation>
            <numerusform>%n forslag fra detektoren på %1: Retur godkender alle, A det aktuelle; træk i et for at flytte det, Shift+Del rydder dem</numerusform>
            <numerusform>%n forslag fra detektoren på %1: Retur godkender alle, A det aktuelle; træk i et for at flytte det, Shift+Del rydder dem</numerusform>
        </translation>
    </message>
    <message>
        <source> (the detector was unsure: %1)</source>
        <translation> (detektoren var usikker: %1)</translation>
    </message>
    <message>
        <source>Open Image Folder</source>
        <translation>Åbn billedmappe</translation>
    </message>
    <message>
        <source>Open Labels File</source>
        <translation>Åbn annoteringsfil</translation>
    </message>
    <message>
        <source>COCO keypoints (*.json)</source>
        <translation>COCO-nøglepunkter (*.json)</translation>
    </message>
    <message>
        <source>New Labels File</source>
        <translation>Ny annoteringsfil</translation>
    </message>
    <message>
        <source>New labels file %1: metadata copied, no points</source>
        <translation>Ny annoteringsfil %1: metadata kopieret, ingen punkter</translation>
    </message>
    <message>
        <source>Save Labels As</source>
        <translation>Gem annoteringer som</translation>
    </message>
    <message>
        <source>Import COCO Keypoints</source>
        <translation>Importér COCO-nøglepunkter</translation>
    </message>
    <message>
        <source>Export COCO Keypoints</source>
        <translation>Eksportér COCO-nøglepunkter</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>Eksportér CSV</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Empty-Table Frame</source>
        <translation>Billede af tomt bord</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</source>
        <translation>Billeder (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) in %1</source>
        <translation>
            <numerusform>%n billede i %1</numerusform>
            <numerusform>%n billeder i %1</numerusform>
        </translation>
    </message>
    <message>
        <source>implausible finger or thumb spread</source>
        <translation>usandsynlig spredning af fingrene eller tommelfingeren</translation>
    </message>
</context>
<context>
    <name>fj::ui::LabellingWindow</name>
    <message>
        <source>FingerJoint Labelling</source>
        <translation>FingerJoint-annotering</translation>
    </message>
    <message>
        <source>%1 – FingerJoint Labelling</source>
        <translation>%1 – FingerJoint-annotering</translation>
    </message>
</context>
<context>
    <name>fj::ui::LiveView</name>
    <message>
        <source>No hand in view</source>
        <translation>Ingen hånd i billedet</translation>
    </message>
    <message>
        <source>The object in view is too small to be a hand</source>
        <translation>Genstanden i billedet er for lille til at være en hånd</translation>
    </message>
    <message>
        <source>The hand is partly outside the view</source>
        <translation>Hånden er delvis uden for billedet</translation>
    </message>
    <message>
        <source>The wrist could not be found</source>
        <translation>Håndleddet blev ikke fundet</translation>
    </message>
    <message>
        <source>Not all five fingertips are visible</source>
        <translation>Ikke alle fem fingerspidser er synlige</translation>
    </message>
    <message>
        <source>The thumb could not be identified</source>
        <translation>Tommelfingeren kunne ikke genkendes</translation>
    </message>
    <message>
        <source>A gap between two fingers was not found</source>
        <translation>Et mellemrum mellem to fingre blev ikke fundet</translation>
    </message>
    <message>
        <source>A joint lies outside the hand</source>
        <translation>Et led ligger uden for hånden</translation>
    </message>
    <message>
        <source>A joint lies implausibly far from the palm</source>
        <translation>Et led ligger usandsynligt langt fra håndfladen</translation>
    </message>
    <message>
        <source>Two fingers cross</source>
        <translation>To fingre krydser hinanden</translation>
    </message>
    <message>
        <source>Two knuckles (MCP joints) overlap</source>
        <translation>To knoer (MCP-led) overlapper</translation>
    </message>
    <message>
        <source>Finger lengths are implausible</source>
        <translation>Fingerlængderne er usandsynlige</translation>
    </message>
    <message>
        <source>Finger widths are implausible</source>
        <translation>Fingerbredderne er usandsynlige</translation>
    </message>
    <message>
        <source>The other hand is expected</source>
        <translation>Den anden hånd forventes</translation>
    </message>
    <message>
        <source>The empty-table frame has another size than the camera image</source>
        <translation>Billedet af det tomme bord har en anden størrelse end kamerabilledet</translation>
    </message>
    <message>
        <source>The image cannot be read</source>
        <translation>Billedet kan ikke læses</translation>
    </message>
    <message>
        <source>The image format is not supported</source>
        <translation>Billedformatet understøttes ikke</translation>
    </message>
    <message>
        <source>Unknown problem</source>
        <translation>Ukendt problem</translation>
    </message>
    <message>
        <source>Camera view</source>
        <translation>Kamerabillede</translation>
    </message>
    <message>
        <source>No camera image</source>
        <translation>Intet kamerabillede</translation>
    </message>
    <message>
        <source>IP</source>
        <translation>IP</translation>
    </message>
    <message>
        <source>PIP</source>
        <translation>PIP</translation>
    </message>
    <message>
        <source>MCP</source>
        <translation>MCP</translation>
    </message>
    <message>
        <source>The fingers or the thumb are spread implausibly far</source>
        <translation>Fingrene eller tommelfingeren er spredt usandsynligt langt</translation>
    </message>
</context>
<context>
    <name>fj::ui::MainWindow</name>
    <message>
        <source>READY TO SCAN</source>
        <translation>KLAR TIL SCANNING</translation>
    </message>
    <message>
        <source>Not ready</source>
        <translation>Ikke klar</translation>
    </message>
    <message>
        <source>The hand moved: the recorded joint set is no longer current.</source>
        <translation>Hånden flyttede sig: det registrerede ledsæt er ikke længere aktuelt.</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Optagelse</translation>
    </message>
    <message>
        <source>The table is now estimated from each frame.</source>
        <translation>Bordet anslås nu ud fra hvert billede.</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastaturgenveje</translation>
    </message>
    <message>
        <source>About FingerJoint</source>
        <translation>Om FingerJoint</translation>
    </message>
    <message>
        <source>&lt;b&gt;FingerJoint %1&lt;/b&gt;&lt;p&gt;Finger joint detection for autonomous rheumatoid-arthritis ultrasound scans, after Iversen, Just and Savarimuthu (University of Southern Denmark, Odense University Hospital).&lt;/p&gt;</source>
        <translation>&lt;b&gt;FingerJoint %1&lt;/b&gt;&lt;p&gt;Detektion af fingerled til autonome ultralydsscanninger ved leddegigt, efter Iversen, Just og Savarimuthu (Syddansk Universitet, Odense Universitetshospital).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>FingerJoint</source>
        <translation>FingerJoint</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Filer</translation>
    </message>
    <message>
        <source>&amp;New session…</source>
        <translation>&amp;Ny session…</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>&amp;Åbn session…</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>&amp;Gem session</translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation>Gem session &amp;som…</translation>
    </message>
    <message>
        <source>&amp;Record raw frames</source>
        <translation>&amp;Optag rå billeder</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Afslut</translation>
    </message>
    <message>
        <source>&amp;Source</source>
        <translation>&amp;Kilde</translation>
    </message>
    <message>
        <source>&amp;Demo</source>
        <translation>&amp;Demo</translation>
    </message>
    <message>
        <source>&amp;Camera…</source>
        <translation>&amp;Kamera…</translation>
    </message>
    <message>
        <source>&amp;Stereo camera (side by side)…</source>
        <translation>&amp;Stereokamera (side om side)…</translation>
    </message>
    <message>
        <source>&amp;Video file…</source>
        <translation>&amp;Videofil…</translation>
    </message>
    <message>
        <source>&amp;Image folder…</source>
        <translation>&amp;Billedmappe…</translation>
    </message>
    <message>
        <source>&amp;Retry source</source>
        <translation>&amp;Prøv kilden igen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Vis</translation>
    </message>
    <message>
        <source>Hand area</source>
        <translation>Håndområde</translation>
    </message>
    <message>
        <source>Centre and axes</source>
        <translation>Midte og akser</translation>
    </message>
    <message>
        <source>Fingertips</source>
        <translation>Fingerspidser</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Mellemrum</translation>
    </message>
    <message>
        <source>Finger vectors</source>
        <translation>Fingervektorer</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Led</translation>
    </message>
    <message>
        <source>Joint labels</source>
        <translation>Lednavne</translation>
    </message>
    <message>
        <source>Working area</source>
        <translation>Arbejdsområde</translation>
    </message>
    <message>
        <source>Rejection reasons</source>
        <translation>Afvisningsårsager</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>Zoom &amp;ind</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Zoom &amp;ud</translation>
    </message>
    <message>
        <source>&amp;Fit to window</source>
        <translation>&amp;Tilpas til vinduet</translation>
    </message>
    <message>
        <source>&amp;Actual pixels</source>
        <translation>&amp;Faktiske pixels</translation>
    </message>
    <message>
        <source>&amp;Patient window</source>
        <translation>&amp;Patientvindue</translation>
    </message>
    <message>
        <source>Patient window, &amp;full screen</source>
        <translation>Patientvindue, &amp;fuld skærm</translation>
    </message>
    <message>
        <source>&amp;Mirror the patient view</source>
        <translation>&amp;Spejlvend patientvisningen</translation>
    </message>
    <message>
        <source>&amp;Spoken prompts</source>
        <translation>&amp;Talte beskeder</translation>
    </message>
    <message>
        <source>S&amp;can</source>
        <translation>S&amp;canning</translation>
    </message>
    <message>
        <source>Capture &amp;empty table…</source>
        <translation>Optag &amp;tomt bord…</translation>
    </message>
    <message>
        <source>&amp;Forget empty table</source>
        <translation>&amp;Glem det tomme bord</translation>
    </message>
    <message>
        <source>Either hand</source>
        <translation>Begge hænder</translation>
    </message>
    <message>
        <source>&amp;Left hand</source>
        <translation>&amp;Venstre hånd</translation>
    </message>
    <message>
        <source>&amp;Right hand</source>
        <translation>&amp;Højre hånd</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Værktøjer</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Indstillinger…</translation>
    </message>
    <message>
        <source>&amp;Evaluate a labelled dataset…</source>
        <translation>&amp;Evaluer et annoteret datasæt…</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Evaluering</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hjælp</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastaturgenveje</translation>
    </message>
    <message>
        <source>&amp;About FingerJoint</source>
        <translation>&amp;Om FingerJoint</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>Hovedværktøjslinje</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Detektion</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <source>camera %1 fps · detection %2 fps · dropped %3</source>
        <translation>kamera %1 bps · detektion %2 bps · tabt %3</translation>
    </message>
    <message>
        <source>pre %1 · centre %2 · tips %3 · joints %4 · verify %5 · total %6 ms</source>
        <translation>forbeh. %1 · midte %2 · spidser %3 · led %4 · verif. %5 · i alt %6 ms</translation>
    </message>
    <message>
        <source>Stable joint set %1 recorded.</source>
        <translation>Stabilt ledsæt %1 registreret.</translation>
    </message>
    <message>
        <source>%1  %2  %3 joints  (%4 hand)</source>
        <translation>%1  %2  %3 led  (%4 hånd)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>venstre</translation>
    </message>
    <message>
        <source>right</source>
        <translation>højre</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>ukendt</translation>
    </message>
    <message>
        <source>(no patient code)</source>
        <translation>(ingen patientkode)</translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>Session %1</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Camera device (index such as 0, or a path such as /dev/video2):</source>
        <translation>Kameraenhed (et indeks som 0 eller en sti som /dev/video2):</translation>
    </message>
    <message>
        <source>Stereo camera</source>
        <translation>Stereokamera</translation>
    </message>
    <message>
        <source>Stereo camera device delivering both images side by side:</source>
        <translation>Stereokameraenhed, der leverer begge billeder side om side:</translation>
    </message>
    <message>
        <source>Open video</source>
        <translation>Åbn video</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov);;All files (*)</source>
        <translation>Videoer (*.avi *.mp4 *.mkv *.mov);;Alle filer (*)</translation>
    </message>
    <message>
        <source>Replay an image folder</source>
        <translation>Afspil en billedmappe</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Ny session</translation>
    </message>
    <message>
        <source>anonymous code, e.g. P0042</source>
        <translation>anonym kode, f.eks. P0042</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>Venstre hånd</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>Højre hånd</translation>
    </message>
    <message>
        <source>Patient code:</source>
        <translation>Patientkode:</translation>
    </message>
    <message>
        <source>Hands to scan:</source>
        <translation>Hænder, der skal scannes:</translation>
    </message>
    <message>
        <source>Use an anonymous code of letters, digits, &apos;-&apos; and &apos;_&apos; (no names).</source>
        <translation>Brug en anonym kode af bogstaver, cifre, &apos;-&apos; og &apos;_&apos; (ingen navne).</translation>
    </message>
    <message>
        <source>Choose at least one hand.</source>
        <translation>Vælg mindst én hånd.</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Åbn session</translation>
    </message>
    <message>
        <source>The session could not be opened:
%1</source>
        <translation>Sessionen kunne ikke åbnes:
%1</translation>
    </message>
    <message>
        <source>Session saved to %1</source>
        <translation>Sessionen er gemt i %1</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Gem session</translation>
    </message>
    <message>
        <source>The session could not be saved:
%1</source>
        <translation>Sessionen kunne ikke gemmes:
%1</translation>
    </message>
    <message>
        <source>Save session into folder</source>
        <translation>Gem sessionen i mappen</translation>
    </message>
    <message>
        <source>Stored detector settings were invalid and were reset: %1</source>
        <translation>De gemte detektorindstillinger var ugyldige og er blevet nulstillet: %1</translation>
    </message>
    <message>
        <source>Detector settings</source>
        <translation>Detektorindstillinger</translation>
    </message>
    <message>
        <source>Stability settings</source>
        <translation>Stabilitetsindstillinger</translation>
    </message>
    <message>
        <source>Stored stability settings were invalid and were reset: %1</source>
        <translation>De gemte stabilitetsindstillinger var ugyldige og er blevet nulstillet: %1</translation>
    </message>
    <message>
        <source>Skipped a file that could not be read: %1</source>
        <translation>Sprang en fil over, der ikke kunne læses: %1</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Afslut</translation>
    </message>
    <message>
        <source>The session has recorded joint sets that are not saved. Save them?</source>
        <translation>Sessionen har registrerede ledsæt, der ikke er gemt. Vil du gemme dem?</translation>
    </message>
    <message>
        <source>&amp;Labelling tool…</source>
        <translation>&amp;Annoteringsværktøj…</translation>
    </message>
</context>
<context>
    <name>fj::ui::PatientWindow</name>
    <message>
        <source>Place your left hand inside the frame</source>
        <translation>Læg din venstre hånd inden for rammen</translation>
    </message>
    <message>
        <source>Place your right hand inside the frame</source>
        <translation>Læg din højre hånd inden for rammen</translation>
    </message>
    <message>
        <source>Place your hand inside the frame</source>
        <translation>Læg din hånd inden for rammen</translation>
    </message>
    <message>
        <source>Move your hand fully inside the frame</source>
        <translation>Flyt hånden helt ind i rammen</translation>
    </message>
    <message>
        <source>Please use your left hand</source>
        <translation>Brug venligst din venstre hånd</translation>
    </message>
    <message>
        <source>Please use your right hand</source>
        <translation>Brug venligst din højre hånd</translation>
    </message>
    <message>
        <source>Keep your fingers straight and a little apart</source>
        <translation>Hold fingrene strakte og lidt fra hinanden</translation>
    </message>
    <message>
        <source>Spread your fingers a little</source>
        <translation>Spred fingrene en smule</translation>
    </message>
    <message>
        <source>Hold still</source>
        <translation>Hold hånden stille</translation>
    </message>
    <message numerus="yes">
        <source>Hold still — %n s</source>
        <translation>
            <numerusform>Hold hånden stille — %n sekund</numerusform>
            <numerusform>Hold hånden stille — %n sekunder</numerusform>
        </translation>
    </message>
    <message>
        <source>Thank you — keep your hand still while the scan runs</source>
        <translation>Tak — hold hånden stille, mens scanningen kører</translation>
    </message>
    <message>
        <source>FingerJoint — patient view</source>
        <translation>FingerJoint — patientvisning</translation>
    </message>
    <message>
        <source>Patient guidance</source>
        <translation>Vejledning til patienten</translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation>Venter på kameraet…</translation>
    </message>
</context>
<context>
    <name>fj::ui::Pipeline</name>
    <message>
        <source>Cannot create the recording folder %1.</source>
        <translation>Kan ikke oprette optagemappen %1.</translation>
    </message>
    <message>
        <source>Something is lying in the view (a hand?). Clear the table and capture again.</source>
        <translation>Der ligger noget i billedet (en hånd?). Ryd bordet, og optag igen.</translation>
    </message>
    <message>
        <source>The view changed while the empty table was captured. Keep the table clear and still, then capture again.</source>
        <translation>Billedet ændrede sig, mens det tomme bord blev optaget. Hold bordet frit og stille, og optag igen.</translation>
    </message>
    <message>
        <source>Empty table captured (noise %1 grey levels).</source>
        <translation>Tomt bord optaget (støj %1 gråtoner).</translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation>Optagelsen stoppede: %1</translation>
    </message>
</context>
<context>
    <name>fj::ui::RobotFrameDialog</name>
    <message>
        <source>Robot base frame</source>
        <translation>Robottens basisramme</translation>
    </message>
    <message>
        <source>The rigid transform from the table frame to the robot base frame, as a hand-eye calibration gives it: X_robot = R · X_table + t (rotation R in the first three columns, translation t in mm in the last). OK stores it in the stereo calibration %1.</source>
        <translation>Den stive transformation fra bordets koordinatsystem til robottens basisramme, som en hånd-øje-kalibrering giver den: X_robot = R · X_bord + t (rotationen R i de første tre kolonner, translationen t i mm i den sidste). OK gemmer den i stereokalibreringen %1.</translation>
    </message>
    <message>
        <source>R · x</source>
        <translation>R · x</translation>
    </message>
    <message>
        <source>R · y</source>
        <translation>R · y</translation>
    </message>
    <message>
        <source>R · z</source>
        <translation>R · z</translation>
    </message>
    <message>
        <source>t (mm)</source>
        <translation>t (mm)</translation>
    </message>
    <message>
        <source>Row %1, column %2</source>
        <translation>Række %1, kolonne %2</translation>
    </message>
    <message>
        <source>The bottom row of a rigid transform is always 0 0 0 1.</source>
        <translation>Den nederste række i en stiv transformation er altid 0 0 0 1.</translation>
    </message>
    <message>
        <source>Load from file…</source>
        <translation>Indlæs fra fil…</translation>
    </message>
    <message>
        <source>A stereo calibration or another OpenCV YAML/JSON file with a 4x4 table_to_robot or transform matrix, or a text file of 16 numbers in 4 rows.</source>
        <translation>En stereokalibrering eller en anden OpenCV YAML/JSON-fil med en 4x4-matrix table_to_robot eller transform, eller en tekstfil med 16 tal i 4 rækker.</translation>
    </message>
    <message>
        <source>Load robot base frame</source>
        <translation>Indlæs robottens basisramme</translation>
    </message>
    <message>
        <source>Transforms (*.yaml *.yml *.json *.xml *.txt);;All files (*)</source>
        <translation>Transformationer (*.yaml *.yml *.json *.xml *.txt);;Alle filer (*)</translation>
    </message>
    <message>
        <source>Nearest rotation</source>
        <translation>Nærmeste rotation</translation>
    </message>
    <message>
        <source>Replaces a rotation whose values were rounded by the nearest exact rotation.</source>
        <translation>Erstatter en rotation med afrundede værdier med den nærmeste nøjagtige rotation.</translation>
    </message>
    <message>
        <source>Back to the calibration&apos;s transform.</source>
        <translation>Tilbage til kalibreringens transformation.</translation>
    </message>
    <message>
        <source>Row %1, column %2 is empty.</source>
        <translation>Række %1, kolonne %2 er tom.</translation>
    </message>
    <message>
        <source>Row %1, column %2: “%3” is not a number.</source>
        <translation>Række %1, kolonne %2: “%3” er ikke et tal.</translation>
    </message>
    <message>
        <source>The rotation (the first three columns) is not orthonormal: R^T·R differs from the identity by up to %1 (at most %2 is allowed). Its columns must be unit vectors at right angles; if the values were rounded, “Nearest rotation” corrects them.</source>
        <translation>Rotationen (de første tre kolonner) er ikke ortonormal: R^T·R afviger fra identiteten med op til %1 (højst %2 er tilladt). Kolonnerne skal være enhedsvektorer vinkelret på hinanden; hvis værdierne er afrundede, retter “Nærmeste rotation” dem.</translation>
    </message>
    <message>
        <source>The rotation has determinant %1: it mirrors the frame (a left-handed frame), which no robot pose does. Check the signs of its columns.</source>
        <translation>Rotationen har determinanten %1: den spejler koordinatsystemet (et venstrehåndet system), hvilket ingen robotstilling gør. Kontrollér fortegnene i kolonnerne.</translation>
    </message>
    <message>
        <source>The transform is not rigid.</source>
        <translation>Transformationen er ikke stiv.</translation>
    </message>
    <message>
        <source>no rotation</source>
        <translation>ingen rotation</translation>
    </message>
    <message>
        <source>a rotation of %1° about (%2, %3, %4)</source>
        <translation>en rotation på %1° om (%2, %3, %4)</translation>
    </message>
    <message>
        <source>A rigid transform: %1. The robot base&apos;s origin lies at (%2, %3, %4) mm in the table frame.</source>
        <translation>En stiv transformation: %1. Robotbasens origo ligger i (%2, %3, %4) mm i bordets koordinatsystem.</translation>
    </message>
    <message>
        <source>The file was not loaded (the values above are unchanged): %1</source>
        <translation>Filen blev ikke indlæst (værdierne ovenfor er uændrede): %1</translation>
    </message>
    <message>
        <source>The rotation is too far from a rotation to be corrected (a wrong sign, a swapped or scaled column?): check the values.</source>
        <translation>Matricen er for langt fra en rotation til at kunne rettes (et forkert fortegn, en ombyttet eller skaleret kolonne?): kontrollér værdierne.</translation>
    </message>
</context>
<context>
    <name>fj::ui::ScanController</name>
    <message>
        <source>No camera or file found (%1). Check the cable or the path, then retry.</source>
        <translation>Intet kamera eller ingen fil fundet (%1). Kontrollér kablet eller stien, og prøv igen.</translation>
    </message>
    <message>
        <source>Permission denied (%1). Add the user to the &apos;video&apos; group and log in again.</source>
        <translation>Adgang nægtet (%1). Føj brugeren til gruppen &apos;video&apos;, og log ind igen.</translation>
    </message>
    <message>
        <source>The source could not be opened (%1).</source>
        <translation>Kilden kunne ikke åbnes (%1).</translation>
    </message>
    <message>
        <source>The camera stopped delivering images (%1). Retrying…</source>
        <translation>Kameraet holdt op med at levere billeder (%1). Prøver igen…</translation>
    </message>
    <message>
        <source>A frame could not be read (%1).</source>
        <translation>Et billede kunne ikke læses (%1).</translation>
    </message>
    <message>
        <source>The source holds no images (%1).</source>
        <translation>Kilden indeholder ingen billeder (%1).</translation>
    </message>
    <message>
        <source>The recording has ended.</source>
        <translation>Optagelsen er slut.</translation>
    </message>
</context>
<context>
    <name>fj::ui::SettingsDialog</name>
    <message>
        <source>Segmentation</source>
        <translation>Segmentering</translation>
    </message>
    <message>
        <source>Centre and rotation</source>
        <translation>Midte og rotation</translation>
    </message>
    <message>
        <source>Tips and gaps</source>
        <translation>Spidser og mellemrum</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Led</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Verificering</translation>
    </message>
    <message>
        <source>%1
Key: %2
Default: %3%4
Range: %5 to %6</source>
        <translation>%1
Nøgle: %2
Standard: %3%4
Område: %5 til %6</translation>
    </message>
    <message>
        <source>Largest movement that still counts as still</source>
        <translation>Største bevægelse, der stadig regnes som stilstand</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>The same for 3D joints (stereo)</source>
        <translation>Det samme for 3D-led (stereo)</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How long the hand must be held still</source>
        <translation>Hvor længe hånden skal holdes stille</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Patient guidance</source>
        <translation>Vejledning til patienten</translation>
    </message>
    <message>
        <source>Consecutive detections needed</source>
        <translation>Nødvendige detektioner i træk</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprog</translation>
    </message>
    <message>
        <source>As the system (%1)</source>
        <translation>Som systemet (%1)</translation>
    </message>
    <message>
        <source>As the operator window</source>
        <translation>Som operatørvinduet</translation>
    </message>
    <message>
        <source>Operator windows:</source>
        <translation>Operatørvinduer:</translation>
    </message>
    <message>
        <source>Patient window:</source>
        <translation>Patientvindue:</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Indstillinger</translation>
    </message>
</context>
<context>
    <name>fj::ui::StereoCalibrationDialog</name>
    <message>
        <source>Stereo calibration</source>
        <translation>Stereokalibrering</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Gennemse...</translation>
    </message>
    <message>
        <source>Folder of board pairs</source>
        <translation>Mappe med billedpar af kalibreringspladen</translation>
    </message>
    <message>
        <source>chessboard:COLSxROWS:SQUAREmm (inner corners) or charuco:COLSxROWS:SQUAREmm:MARKERmm[:DICT] (squares)</source>
        <translation>chessboard:KOLONNERxRÆKKER:FELTmm (indre hjørner) eller charuco:KOLONNERxRÆKKER:FELTmm:MARKØRmm[:ORDBOG] (felter)</translation>
    </message>
    <message>
        <source>a pair named *table*</source>
        <translation>et par med navnet *table*</translation>
    </message>
    <message>
        <source>Board pairs folder:</source>
        <translation>Mappe med pladepar:</translation>
    </message>
    <message>
        <source>Board:</source>
        <translation>Plade:</translation>
    </message>
    <message>
        <source>Pair lying on the table:</source>
        <translation>Par der ligger på bordet:</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrér</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>Gem...</translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation>Kalibrerer...</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Færdig</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Mislykkedes</translation>
    </message>
    <message>
        <source>Nothing to save: run the calibration first.</source>
        <translation>Intet at gemme: kør kalibreringen først.</translation>
    </message>
    <message>
        <source>Save stereo calibration</source>
        <translation>Gem stereokalibrering</translation>
    </message>
    <message>
        <source>Calibration (*.yaml *.yml)</source>
        <translation>Kalibrering (*.yaml *.yml)</translation>
    </message>
</context>
<context>
    <name>fj::ui::StereoController</name>
    <message>
        <source>The stereo calibration could not be loaded: %1</source>
        <translation>Stereokalibreringen kunne ikke indlæses: %1</translation>
    </message>
    <message>
        <source>There are no scan targets to export yet: load a stereo calibration, start a stereo source and hold the hand still until it is stable.</source>
        <translation>Der er endnu ingen scanningsmål at eksportere: indlæs en stereokalibrering, start en stereokilde, og hold hånden stille, til den er stabil.</translation>
    </message>
    <message>
        <source>Load a stereo calibration first: the robot base frame is stored in it.</source>
        <translation>Indlæs først en stereokalibrering: robottens basisramme gemmes i den.</translation>
    </message>
    <message>
        <source>The robot base frame was not applied: %1</source>
        <translation>Robottens basisramme blev ikke anvendt: %1</translation>
    </message>
</context>
<context>
    <name>fj::ui::StereoMode</name>
    <message>
        <source>Save 3D snapshot</source>
        <translation>Gem 3D-billede</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-billede (*.png)</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D-visning</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>Kan ikke skrive %1.</translation>
    </message>
    <message>
        <source>Load stereo calibration</source>
        <translation>Indlæs stereokalibrering</translation>
    </message>
    <message>
        <source>Calibration (*.yaml *.yml);;All files (*)</source>
        <translation>Kalibrering (*.yaml *.yml);;Alle filer (*)</translation>
    </message>
    <message>
        <source>Export scan targets</source>
        <translation>Eksportér scanningsmål</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Stable 3D joint set: %1 usable scan targets, sent to the robot (message %2).</source>
        <translation>Stabilt 3D-ledsæt: %1 brugbare scanningsmål, sendt til robotten (besked %2).</translation>
    </message>
    <message>
        <source>Stable 3D joint set: %1 usable scan targets.</source>
        <translation>Stabilt 3D-ledsæt: %1 brugbare scanningsmål.</translation>
    </message>
    <message>
        <source>Stereo calibration</source>
        <translation>Stereokalibrering</translation>
    </message>
    <message>
        <source>Stereo calibration %1 loaded (baseline %2 mm): stereo sources are triangulated.</source>
        <translation>Stereokalibrering %1 indlæst (basislinje %2 mm): stereokilder trianguleres.</translation>
    </message>
    <message>
        <source>The robot port %1 in the settings is not a TCP port.</source>
        <translation>Robotporten %1 i indstillingerne er ikke en TCP-port.</translation>
    </message>
    <message>
        <source>Robot interface</source>
        <translation>Robotgrænseflade</translation>
    </message>
    <message>
        <source>Publishing scan targets to the robot on %1 port %2.</source>
        <translation>Sender scanningsmål til robotten på %1 port %2.</translation>
    </message>
    <message>
        <source>Stopped publishing scan targets.</source>
        <translation>Stoppede med at sende scanningsmål.</translation>
    </message>
    <message>
        <source>Scan targets are not published to the robot: %1</source>
        <translation>Scanningsmål sendes ikke til robotten: %1</translation>
    </message>
    <message>
        <source>Scan targets written to %1.</source>
        <translation>Scanningsmål skrevet til %1.</translation>
    </message>
    <message>
        <source>Load stereo &amp;calibration…</source>
        <translation>Indlæs stereo&amp;kalibrering…</translation>
    </message>
    <message>
        <source>Stereo calibration &amp;wizard…</source>
        <translation>&amp;Guide til stereokalibrering…</translation>
    </message>
    <message>
        <source>&amp;Publish targets to robot</source>
        <translation>&amp;Send mål til robotten</translation>
    </message>
    <message>
        <source>E&amp;xport targets…</source>
        <translation>E&amp;ksportér mål…</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Oppefra</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Fra siden</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Snapshot…</source>
        <translation>Gem billede…</translation>
    </message>
    <message>
        <source>The 3D view is unavailable: this display offers no OpenGL 3.2.</source>
        <translation>3D-visningen er ikke tilgængelig: denne skærm understøtter ikke OpenGL 3.2.</translation>
    </message>
    <message>
        <source>Robot base frame saved in %1: the 3D view and the scan targets use it.</source>
        <translation>Robottens basisramme er gemt i %1: 3D-visningen og scanningsmålene bruger den.</translation>
    </message>
    <message>
        <source>Robot base frame</source>
        <translation>Robottens basisramme</translation>
    </message>
    <message>
        <source>Load a stereo calibration first: the robot base frame is stored in it.</source>
        <translation>Indlæs først en stereokalibrering: robottens basisramme gemmes i den.</translation>
    </message>
    <message>
        <source>&amp;Robot base frame…</source>
        <translation>&amp;Robottens basisramme…</translation>
    </message>
    <message>
        <source>The transform from the table frame to the robot base frame (a hand-eye calibration)</source>
        <translation>Transformationen fra bordets koordinatsystem til robottens basisramme (en hånd-øje-kalibrering)</translation>
    </message>
</context>
<context>
    <name>fj::ui::View3dLegend</name>
    <message>
        <source>Joint colours: green, usable and held still for the hold time; yellow, usable but still settling (the hand has not been still long enough, or this joint was seen in too few frames of the hold); red, triangulated but not usable (see the detection panel). Scan targets are sent for the stable set.</source>
        <translation>Ledfarver: grøn, brugbart og holdt stille i hele holdetiden; gul, brugbart, men endnu ikke faldet til ro (hånden har ikke været stille længe nok, eller leddet er set i for få billeder under holdet); rød, trianguleret, men ikke brugbart (se detektionspanelet). Scanningsmål sendes for det stabile sæt.</translation>
    </message>
    <message>
        <source>stable</source>
        <translation>stabil</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>falder til ro</translation>
    </message>
    <message>
        <source>not usable</source>
        <translation>ikke brugbar</translation>
    </message>
    <message>
        <source>no hand triangulated</source>
        <translation>ingen hånd trianguleret</translation>
    </message>
    <message>
        <source>stable: %1</source>
        <translation>stabile: %1</translation>
    </message>
    <message>
        <source>settling: %1</source>
        <translation>falder til ro: %1</translation>
    </message>
    <message>
        <source>not usable: %1</source>
        <translation>ikke brugbare: %1</translation>
    </message>
    <message>
        <source>no hand</source>
        <translation>ingen hånd</translation>
    </message>
    <message>
        <source>the hand is partly outside</source>
        <translation>hånden er delvist udenfor</translation>
    </message>
    <message>
        <source>the other hand is placed</source>
        <translation>den anden hånd er lagt</translation>
    </message>
    <message>
        <source>detection not accepted</source>
        <translation>detektionen er ikke godkendt</translation>
    </message>
    <message>
        <source>moving: the hold starts again</source>
        <translation>bevægelse: holdet starter forfra</translation>
    </message>
    <message>
        <source>holding still, %1 %</source>
        <translation>holdes stille, %1 %</translation>
    </message>
    <message>
        <source>stable: scan targets ready</source>
        <translation>stabil: scanningsmålene er klar</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::CompareController</name>
    <message>
        <source>Lines: from each label here to the other point, green &lt; 0.25 FW, amber &lt; 0.5 FW, red beyond.</source>
        <translation>Linjer: fra hver annotering her til det andet punkt, grøn &lt; 0,25 FW, gul &lt; 0,5 FW, rød derover.</translation>
    </message>
    <message>
        <source>Running the detector…</source>
        <translation>Kører detektoren…</translation>
    </message>
    <message>
        <source>Crosses: the detector (%1). %2</source>
        <translation>Kryds: detektoren (%1). %2</translation>
    </message>
    <message>
        <source> No finger width: errors in px only.</source>
        <translation> Ingen fingerbredde: fejl kun i px.</translation>
    </message>
    <message>
        <source>Choose a second labels file.</source>
        <translation>Vælg en anden annoteringsfil.</translation>
    </message>
    <message>
        <source>%1 is not in %2</source>
        <translation>%1 findes ikke i %2</translation>
    </message>
    <message>
        <source>Crosses: %1 (B). %2</source>
        <translation>Kryds: %1 (B). %2</translation>
    </message>
    <message>
        <source>Second Labels File</source>
        <translation>Anden annoteringsfil</translation>
    </message>
    <message>
        <source>Labels (*.json)</source>
        <translation>Annoteringer (*.json)</translation>
    </message>
    <message>
        <source>Cannot Compare</source>
        <translation>Kan ikke sammenligne</translation>
    </message>
    <message>
        <source>%1 cannot be read:

%2</source>
        <translation>%1 kan ikke læses:

%2</translation>
    </message>
    <message>
        <source>these labels</source>
        <translation>disse annoteringer</translation>
    </message>
    <message numerus="yes">
        <source>%1 (A) against %2 (B): %n image(s) in both.</source>
        <translation>
            <numerusform>%1 (A) mod %2 (B): %n billede i begge.</numerusform>
            <numerusform>%1 (A) mod %2 (B): %n billeder i begge.</numerusform>
        </translation>
    </message>
    <message>
        <source>Save the Report</source>
        <translation>Gem rapporten</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Report Not Saved</source>
        <translation>Rapporten blev ikke gemt</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 kunne ikke skrives: %2</translation>
    </message>
    <message>
        <source>Report saved to %1</source>
        <translation>Rapporten er gemt i %1</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::ComparePanel</name>
    <message>
        <source>Detector result</source>
        <translation>Detektorresultat</translation>
    </message>
    <message>
        <source>Second labels file</source>
        <translation>Anden annoteringsfil</translation>
    </message>
    <message>
        <source>Choose File…</source>
        <translation>Vælg fil…</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <source>Error px</source>
        <translation>Fejl px</translation>
    </message>
    <message>
        <source>Error FW</source>
        <translation>Fejl FW</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Mean px</source>
        <translation>Middel px</translation>
    </message>
    <message>
        <source>Max px</source>
        <translation>Maks. px</translation>
    </message>
    <message>
        <source>Mean FW</source>
        <translation>Middel FW</translation>
    </message>
    <message>
        <source>Max FW</source>
        <translation>Maks. FW</translation>
    </message>
    <message>
        <source>Compute Report</source>
        <translation>Beregn rapport</translation>
    </message>
    <message>
        <source>Per joint: mean and maximum disagreement over all images in both files</source>
        <translation>Pr. led: gennemsnitlig og største uenighed over alle billeder i begge filer</translation>
    </message>
    <message>
        <source>Save as JSON…</source>
        <translation>Gem som JSON…</translation>
    </message>
    <message>
        <source>Compare with:</source>
        <translation>Sammenlign med:</translation>
    </message>
    <message>
        <source>This image</source>
        <translation>Dette billede</translation>
    </message>
    <message>
        <source>Inter-annotator report (whole dataset)</source>
        <translation>Rapport mellem annotatorer (hele datasættet)</translation>
    </message>
    <message>
        <source>No second labels file chosen.</source>
        <translation>Der er ikke valgt en anden annoteringsfil.</translation>
    </message>
    <message>
        <source>B: %1</source>
        <translation>B: %1</translation>
    </message>
    <message>
        <source>only here</source>
        <translation>kun her</translation>
    </message>
    <message>
        <source>only in B</source>
        <translation>kun i B</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>middel</translation>
    </message>
    <message>
        <source>Choose a second labels file and compute the report.</source>
        <translation>Vælg en anden annoteringsfil, og beregn rapporten.</translation>
    </message>
    <message>
        <source>all</source>
        <translation>alle</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::HelpOverlay</name>
    <message>
        <source>Labelling keys</source>
        <translation>Annoteringstaster</translation>
    </message>
    <message>
        <source>F1 or ? shows and hides this, Esc closes</source>
        <translation>F1 eller ? viser og skjuler dette, Esc lukker</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::ImageListModel</name>
    <message>
        <source>%1/%2</source>
        <translation>%1/%2</translation>
    </message>
    <message>
        <source>done</source>
        <translation>færdig</translation>
    </message>
    <message>
        <source>partly labelled</source>
        <translation>delvis annoteret</translation>
    </message>
    <message>
        <source>not started</source>
        <translation>ikke påbegyndt</translation>
    </message>
    <message>
        <source>, flagged for review</source>
        <translation>, markeret til gennemsyn</translation>
    </message>
    <message>
        <source>, image file missing</source>
        <translation>, billedfilen mangler</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Billede</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Punkter</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::LabelCanvas</name>
    <message>
        <source>finger width: now the other edge</source>
        <translation>fingerbredde: nu den anden kant</translation>
    </message>
    <message>
        <source>finger width: click one edge of the middle finger across its PIP</source>
        <translation>fingerbredde: klik på den ene kant af langfingeren ud for PIP-leddet</translation>
    </message>
    <message>
        <source>all points placed</source>
        <translation>alle punkter placeret</translation>
    </message>
    <message>
        <source>re-place %1</source>
        <translation>placer %1 igen</translation>
    </message>
    <message>
        <source>%1   %2/%3</source>
        <translation>%1   %2/%3</translation>
    </message>
    <message>
        <source> (estimated)</source>
        <translation> (anslået)</translation>
    </message>
    <message>
        <source>%1 FW</source>
        <translation>%1 FW</translation>
    </message>
    <message>
        <source>FW %1 px</source>
        <translation>FW %1 px</translation>
    </message>
    <message>
        <source>Open a folder of hand images (Ctrl+O)</source>
        <translation>Åbn en mappe med håndbilleder (Ctrl+O)</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::LabelDocument</name>
    <message>
        <source>Cannot Open</source>
        <translation>Kan ikke åbne</translation>
    </message>
    <message>
        <source>%1 is neither a folder of images nor a labels file.</source>
        <translation>%1 er hverken en billedmappe eller en annoteringsfil.</translation>
    </message>
    <message>
        <source>The folder %1 cannot be read.</source>
        <translation>Mappen %1 kan ikke læses.</translation>
    </message>
    <message>
        <source>Labels File Not Used</source>
        <translation>Annoteringsfilen bruges ikke</translation>
    </message>
    <message>
        <source>The labels file
%1
cannot be used:

%2

It has not been changed and will not be written to. The images are open without its labels; at the first change you choose a new file for your labels.</source>
        <translation>Annoteringsfilen
%1
kan ikke bruges:

%2

Den er ikke ændret, og der vil ikke blive skrevet til den. Billederne er åbnet uden dens annoteringer; ved den første ændring vælger du en ny fil til dine annoteringer.</translation>
    </message>
    <message>
        <source>Labels file refused (%1): changes go to a new file</source>
        <translation>Annoteringsfilen blev afvist (%1): ændringer gemmes i en ny fil</translation>
    </message>
    <message>
        <source>Labels: %1</source>
        <translation>Annoteringer: %1</translation>
    </message>
    <message>
        <source>New labels file %1 (written at the first change)</source>
        <translation>Ny annoteringsfil %1 (skrives ved første ændring)</translation>
    </message>
    <message>
        <source>%1 was written by another tool: it is read as it is, and you are asked before FingerJoint first saves into it (fields it does not know are kept)</source>
        <translation>%1 er skrevet af et andet værktøj: den læses, som den er, og du bliver spurgt, før FingerJoint første gang gemmer i den (felter, den ikke kender, bevares)</translation>
    </message>
    <message>
        <source>the background frame %1 was not found</source>
        <translation>baggrundsbilledet %1 blev ikke fundet</translation>
    </message>
    <message>
        <source>COCO keypoints (*.json)</source>
        <translation>COCO-nøglepunkter (*.json)</translation>
    </message>
    <message>
        <source>Not saved: choose a labels file with Save As (Ctrl+Shift+S)</source>
        <translation>Ikke gemt: vælg en annoteringsfil med Gem som (Ctrl+Shift+S)</translation>
    </message>
    <message>
        <source>Save the Labels to a New File</source>
        <translation>Gem annoteringerne i en ny fil</translation>
    </message>
    <message>
        <source>Saved to %1</source>
        <translation>Gemt i %1</translation>
    </message>
    <message>
        <source>%1 was not written by FingerJoint. Saving rewrites it in FingerJoint&apos;s layout: fields FingerJoint does not know are kept, and the original is kept as a backup beside it.

Save your changes into this file?</source>
        <translation>%1 er ikke skrevet af FingerJoint. Når du gemmer, skrives den om i FingerJoints format: felter, FingerJoint ikke kender, bevares, og originalen gemmes som sikkerhedskopi ved siden af.

Vil du gemme dine ændringer i denne fil?</translation>
    </message>
    <message>
        <source>%1 has changed on disk since it was opened (another program or annotator?). Saving replaces those changes with yours; the other version is kept as a backup beside it.

Save your changes into this file?</source>
        <translation>%1 er ændret på disken, siden den blev åbnet (et andet program eller en anden annotator?). Når du gemmer, erstattes de ændringer af dine; den anden version gemmes som sikkerhedskopi ved siden af.

Vil du gemme dine ændringer i denne fil?</translation>
    </message>
    <message>
        <source>Not saved: use Save (Ctrl+S) or Save As (Ctrl+Shift+S)</source>
        <translation>Ikke gemt: brug Gem (Ctrl+S) eller Gem som (Ctrl+Shift+S)</translation>
    </message>
    <message>
        <source>Save Labels</source>
        <translation>Gem annoteringer</translation>
    </message>
    <message>
        <source>the backup could not be written (%1)</source>
        <translation>sikkerhedskopien kunne ikke skrives (%1)</translation>
    </message>
    <message>
        <source>Labels Not Saved</source>
        <translation>Annoteringerne blev ikke gemt</translation>
    </message>
    <message>
        <source>The labels could not be saved to
%1

%2

Your changes are kept in memory. Use Save As (Ctrl+Shift+S) to save them elsewhere.</source>
        <translation>Annoteringerne kunne ikke gemmes i
%1

%2

Dine ændringer er bevaret i hukommelsen. Brug Gem som (Ctrl+Shift+S) for at gemme dem et andet sted.</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Ikke gemt: %1</translation>
    </message>
    <message>
        <source>Your latest labels are not saved (%1).</source>
        <translation>Dine seneste annoteringer er ikke gemt (%1).</translation>
    </message>
    <message>
        <source>Export Failed</source>
        <translation>Eksporten mislykkedes</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>%1 kunne ikke skrives: %2</translation>
    </message>
    <message>
        <source>Exported COCO keypoints to %1</source>
        <translation>COCO-nøglepunkter eksporteret til %1</translation>
    </message>
    <message>
        <source>Exported CSV to %1</source>
        <translation>CSV eksporteret til %1</translation>
    </message>
    <message>
        <source>Import Failed</source>
        <translation>Importen mislykkedes</translation>
    </message>
    <message>
        <source>%1 cannot be imported:

%2</source>
        <translation>%1 kan ikke importeres:

%2</translation>
    </message>
    <message>
        <source>Nothing to Import</source>
        <translation>Intet at importere</translation>
    </message>
    <message>
        <source>%1 has no labels for the images of this folder.</source>
        <translation>%1 har ingen annoteringer til billederne i denne mappe.</translation>
    </message>
    <message numerus="yes">
        <source>Import the labels of %n image(s) from %1?</source>
        <translation>
            <numerusform>Vil du importere annoteringerne for %n billede fra %1?</numerusform>
            <numerusform>Vil du importere annoteringerne for %n billeder fra %1?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of them already have labels here, which will be replaced.</source>
        <translation>
            <numerusform>%n af dem har allerede annoteringer her, som vil blive erstattet.</numerusform>
            <numerusform>%n af dem har allerede annoteringer her, som vil blive erstattet.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n labelled image(s) of the file are not in this folder and are skipped.</source>
        <translation>
            <numerusform>%n annoteret billede i filen findes ikke i denne mappe og springes over.</numerusform>
            <numerusform>%n annoterede billeder i filen findes ikke i denne mappe og springes over.</numerusform>
        </translation>
    </message>
    <message>
        <source>The import can be undone (Ctrl+Z).</source>
        <translation>Importen kan fortrydes (Ctrl+Z).</translation>
    </message>
    <message>
        <source>Import COCO Keypoints</source>
        <translation>Importér COCO-nøglepunkter</translation>
    </message>
    <message>
        <source>Import labels from %1</source>
        <translation>Importér annoteringer fra %1</translation>
    </message>
    <message>
        <source>Import labels</source>
        <translation>Importér annoteringer</translation>
    </message>
    <message numerus="yes">
        <source>Imported the labels of %n image(s)</source>
        <translation>
            <numerusform>Annoteringerne for %n billede er importeret</numerusform>
            <numerusform>Annoteringerne for %n billeder er importeret</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::LabellingActions</name>
    <message>
        <source>&amp;Open Image Folder…</source>
        <translation>&amp;Åbn billedmappe…</translation>
    </message>
    <message>
        <source>Open a folder of hand images and its labels file</source>
        <translation>Åbn en mappe med håndbilleder og dens annoteringsfil</translation>
    </message>
    <message>
        <source>Open &amp;Labels File…</source>
        <translation>Åbn &amp;annoteringsfil…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Open a labels file (COCO keypoints) and the images beside it</source>
        <translation>Åbn en annoteringsfil (COCO-nøglepunkter) og billederne ved siden af den</translation>
    </message>
    <message>
        <source>&amp;New Labels File…</source>
        <translation>&amp;Ny annoteringsfil…</translation>
    </message>
    <message>
        <source>Start an empty labels file for these images (a second annotator&apos;s pass)</source>
        <translation>Start en tom annoteringsfil til disse billeder (en anden annotators gennemgang)</translation>
    </message>
    <message>
        <source>&amp;Save Now</source>
        <translation>&amp;Gem nu</translation>
    </message>
    <message>
        <source>Labels are saved after every change; this saves at once and asks what autosave would not</source>
        <translation>Annoteringer gemmes efter hver ændring; dette gemmer med det samme og spørger om det, den automatiske gemning ikke ville</translation>
    </message>
    <message>
        <source>Save Labels &amp;As…</source>
        <translation>Gem annoteringer &amp;som…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation>Ctrl+Shift+S</translation>
    </message>
    <message>
        <source>Save the labels to another file and keep saving there</source>
        <translation>Gem annoteringerne i en anden fil, og fortsæt med at gemme der</translation>
    </message>
    <message>
        <source>&amp;Import COCO Keypoints…</source>
        <translation>&amp;Importér COCO-nøglepunkter…</translation>
    </message>
    <message>
        <source>Merge the labels of another COCO keypoints file into these images</source>
        <translation>Flet annoteringerne fra en anden COCO-nøglepunktsfil ind i disse billeder</translation>
    </message>
    <message>
        <source>&amp;Export COCO Keypoints…</source>
        <translation>&amp;Eksportér COCO-nøglepunkter…</translation>
    </message>
    <message>
        <source>Write a copy of the labels as COCO keypoints JSON</source>
        <translation>Skriv en kopi af annoteringerne som COCO-nøglepunkter i JSON</translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation>Eksportér &amp;CSV…</translation>
    </message>
    <message>
        <source>One row per image and point, for spreadsheets</source>
        <translation>Én række pr. billede og punkt, til regneark</translation>
    </message>
    <message>
        <source>&amp;Pre-fill from Detector</source>
        <translation>&amp;Forudfyld fra detektor</translation>
    </message>
    <message>
        <source>Run the detector on this image and show its points as suggestions</source>
        <translation>Kør detektoren på dette billede, og vis dens punkter som forslag</translation>
    </message>
    <message>
        <source>&amp;Accept Suggestion</source>
        <translation>&amp;Godkend forslag</translation>
    </message>
    <message>
        <source>Accept the suggestion of the current point</source>
        <translation>Godkend forslaget til det aktuelle punkt</translation>
    </message>
    <message>
        <source>Accept A&amp;ll Suggestions</source>
        <translation>Godkend a&amp;lle forslag</translation>
    </message>
    <message>
        <source>Accept every suggestion of the points still to place</source>
        <translation>Godkend alle forslag til de punkter, der mangler at blive placeret</translation>
    </message>
    <message>
        <source>&amp;Clear Suggestions</source>
        <translation>&amp;Ryd forslag</translation>
    </message>
    <message>
        <source>Remove the detector&apos;s suggestions</source>
        <translation>Fjern detektorens forslag</translation>
    </message>
    <message>
        <source>Pre-fill New Images A&amp;utomatically</source>
        <translation>Forudfyld nye billeder a&amp;utomatisk</translation>
    </message>
    <message>
        <source>Run the detector whenever an image without labels is shown</source>
        <translation>Kør detektoren, hver gang et billede uden annoteringer vises</translation>
    </message>
    <message>
        <source>Measure Finger &amp;Width</source>
        <translation>Mål finger&amp;bredde</translation>
    </message>
    <message>
        <source>Click both edges of the middle finger across its PIP joint</source>
        <translation>Klik på begge kanter af langfingeren ud for PIP-leddet</translation>
    </message>
    <message>
        <source>&amp;Flag for Review</source>
        <translation>&amp;Markér til gennemsyn</translation>
    </message>
    <message>
        <source>Mark this image for a second look</source>
        <translation>Markér dette billede, så det bliver set igennem igen</translation>
    </message>
    <message>
        <source>Same &amp;Metadata as Previous Image</source>
        <translation>Samme &amp;metadata som forrige billede</translation>
    </message>
    <message>
        <source>Copy subject, hand, table and background from the previous image</source>
        <translation>Kopiér forsøgsperson, hånd, bord og baggrund fra det forrige billede</translation>
    </message>
    <message>
        <source>&amp;Next Point</source>
        <translation>&amp;Næste punkt</translation>
    </message>
    <message>
        <source>Select the next point in the guided order</source>
        <translation>Vælg det næste punkt i den vejledte rækkefølge</translation>
    </message>
    <message>
        <source>&amp;Previous Point</source>
        <translation>&amp;Forrige punkt</translation>
    </message>
    <message>
        <source>Select the previous point in the guided order</source>
        <translation>Vælg det forrige punkt i den vejledte rækkefølge</translation>
    </message>
    <message>
        <source>&amp;Thumb</source>
        <translation>&amp;Tommelfinger</translation>
    </message>
    <message>
        <source>&amp;Index Finger</source>
        <translation>&amp;Pegefinger</translation>
    </message>
    <message>
        <source>&amp;Middle Finger</source>
        <translation>&amp;Langfinger</translation>
    </message>
    <message>
        <source>&amp;Ring Finger</source>
        <translation>&amp;Ringfinger</translation>
    </message>
    <message>
        <source>&amp;Little Finger</source>
        <translation>L&amp;illefinger</translation>
    </message>
    <message>
        <source>Select this finger&apos;s point (same joint as now)</source>
        <translation>Vælg denne fingers punkt (samme led som nu)</translation>
    </message>
    <message>
        <source>MCP Joint</source>
        <translation>MCP-led</translation>
    </message>
    <message>
        <source>Select the finger&apos;s MCP</source>
        <translation>Vælg fingerens MCP</translation>
    </message>
    <message>
        <source>PIP Joint (Thumb: IP)</source>
        <translation>PIP-led (tommelfinger: IP)</translation>
    </message>
    <message>
        <source>Select the finger&apos;s PIP, the thumb&apos;s IP</source>
        <translation>Vælg fingerens PIP, tommelfingerens IP</translation>
    </message>
    <message>
        <source>DIP Joint</source>
        <translation>DIP-led</translation>
    </message>
    <message>
        <source>Select the finger&apos;s DIP</source>
        <translation>Vælg fingerens DIP</translation>
    </message>
    <message>
        <source>Fingertip</source>
        <translation>Fingerspids</translation>
    </message>
    <message>
        <source>Select the fingertip</source>
        <translation>Vælg fingerspidsen</translation>
    </message>
    <message>
        <source>Wrist</source>
        <translation>Håndled</translation>
    </message>
    <message>
        <source>Select the wrist point</source>
        <translation>Vælg håndledspunktet</translation>
    </message>
    <message>
        <source>Thumb CMC</source>
        <translation>Tommelfingerens CMC</translation>
    </message>
    <message>
        <source>Select the thumb&apos;s CMC joint</source>
        <translation>Vælg tommelfingerens CMC-led</translation>
    </message>
    <message>
        <source>Mark &amp;Visible</source>
        <translation>Markér som &amp;synlig</translation>
    </message>
    <message>
        <source>The current point is clearly visible (COCO visibility 2)</source>
        <translation>Det aktuelle punkt er tydeligt synligt (COCO-synlighed 2)</translation>
    </message>
    <message>
        <source>Mark &amp;Occluded / Estimated</source>
        <translation>Markér som s&amp;kjult / anslået</translation>
    </message>
    <message>
        <source>The current point is hidden or estimated (ring, sleeve, blur: COCO visibility 1); before placing, the next click places it so</source>
        <translation>Det aktuelle punkt er skjult eller anslået (ring, ærme, uskarphed: COCO-synlighed 1); før placering placerer næste klik det sådan</translation>
    </message>
    <message>
        <source>Mark A&amp;bsent</source>
        <translation>Markér som &amp;fraværende</translation>
    </message>
    <message>
        <source>The current point is not in the image (decided, not forgotten)</source>
        <translation>Det aktuelle punkt er ikke i billedet (besluttet, ikke glemt)</translation>
    </message>
    <message>
        <source>&amp;Delete Point</source>
        <translation>&amp;Slet punkt</translation>
    </message>
    <message>
        <source>Remove the current point so that it can be placed again</source>
        <translation>Fjern det aktuelle punkt, så det kan placeres igen</translation>
    </message>
    <message>
        <source>&amp;Previous Image</source>
        <translation>&amp;Forrige billede</translation>
    </message>
    <message>
        <source>The image before this one in the list</source>
        <translation>Billedet før dette på listen</translation>
    </message>
    <message>
        <source>&amp;Next Image</source>
        <translation>&amp;Næste billede</translation>
    </message>
    <message>
        <source>The image after this one in the list</source>
        <translation>Billedet efter dette på listen</translation>
    </message>
    <message>
        <source>Next &amp;Unfinished Image</source>
        <translation>Næste &amp;ufærdige billede</translation>
    </message>
    <message>
        <source>The next image that is not done</source>
        <translation>Det næste billede, der ikke er færdigt</translation>
    </message>
    <message>
        <source>P&amp;revious Unfinished Image</source>
        <translation>Fo&amp;rrige ufærdige billede</translation>
    </message>
    <message>
        <source>The previous image that is not done</source>
        <translation>Det forrige billede, der ikke er færdigt</translation>
    </message>
    <message>
        <source>&amp;Find Image…</source>
        <translation>&amp;Find billede…</translation>
    </message>
    <message>
        <source>Filter the list by file name, subject code or notes</source>
        <translation>Filtrér listen efter filnavn, forsøgspersonkode eller noter</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>Zoom &amp;ind</translation>
    </message>
    <message>
        <source>Zoom in at the cursor</source>
        <translation>Zoom ind ved markøren</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>Zoom &amp;ud</translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation>Zoom ud</translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation>&amp;Tilpas til vinduet</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>Show the whole image</source>
        <translation>Vis hele billedet</translation>
    </message>
    <message>
        <source>&amp;Actual Size (1:1)</source>
        <translation>&amp;Faktisk størrelse (1:1)</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>One image pixel per screen pixel</source>
        <translation>Én billedpixel pr. skærmpixel</translation>
    </message>
    <message>
        <source>&amp;Magnifier</source>
        <translation>&amp;Lup</translation>
    </message>
    <message>
        <source>A magnified view with the pixel grid beside the cursor</source>
        <translation>En forstørret visning med pixelgitter ved siden af markøren</translation>
    </message>
    <message>
        <source>Point &amp;Names</source>
        <translation>Punkt&amp;navne</translation>
    </message>
    <message>
        <source>Show the names of the points beside them</source>
        <translation>Vis punkternes navne ved siden af dem</translation>
    </message>
    <message>
        <source>&amp;Compare View</source>
        <translation>&amp;Sammenligning</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Compare the labels with the detector or a second labels file</source>
        <translation>Sammenlign annoteringerne med detektoren eller en anden annoteringsfil</translation>
    </message>
    <message>
        <source>&amp;Reset Brightness and Contrast</source>
        <translation>&amp;Nulstil lysstyrke og kontrast</translation>
    </message>
    <message>
        <source>Show the image as it is</source>
        <translation>Vis billedet, som det er</translation>
    </message>
    <message>
        <source>&amp;Keyboard Help</source>
        <translation>&amp;Tastaturhjælp</translation>
    </message>
    <message>
        <source>Show all keys over the image</source>
        <translation>Vis alle taster oven på billedet</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::MetadataPanel</name>
    <message>
        <source>e.g. P017</source>
        <translation>f.eks. P017</translation>
    </message>
    <message>
        <source>The subject&apos;s code (pseudonymous): never a name</source>
        <translation>Forsøgspersonens kode (pseudonym): aldrig et navn</translation>
    </message>
    <message>
        <source>not set</source>
        <translation>ikke angivet</translation>
    </message>
    <message>
        <source>left</source>
        <translation>venstre</translation>
    </message>
    <message>
        <source>right</source>
        <translation>højre</translation>
    </message>
    <message>
        <source>The table&apos;s colour as written in the labels file</source>
        <translation>Bordets farve, som den står i annoteringsfilen</translation>
    </message>
    <message>
        <source>none: the table is estimated from the image</source>
        <translation>intet: bordet anslås ud fra billedet</translation>
    </message>
    <message>
        <source>The empty-table frame of this session, relative to the images folder or the labels file&apos;s folder; the detector uses it for pre-filling</source>
        <translation>Billedet af det tomme bord for denne session, relativt til billedmappen eller annoteringsfilens mappe; detektoren bruger det til forudfyldning</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>Vælg…</translation>
    </message>
    <message>
        <source>Anything the next reader should know (ring, bandage, blur…)</source>
        <translation>Alt, hvad den næste læser bør vide (ring, bandage, uskarphed…)</translation>
    </message>
    <message>
        <source>Flagged for review</source>
        <translation>Markeret til gennemsyn</translation>
    </message>
    <message>
        <source>Measure (W)</source>
        <translation>Mål (W)</translation>
    </message>
    <message>
        <source>Click both edges of the middle finger across its PIP joint</source>
        <translation>Klik på begge kanter af langfingeren ud for PIP-leddet</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Ryd</translation>
    </message>
    <message>
        <source>Same as Previous Image</source>
        <translation>Samme som forrige billede</translation>
    </message>
    <message>
        <source>Copy subject, hand, table and background from the image before this one</source>
        <translation>Kopiér forsøgsperson, hånd, bord og baggrund fra billedet før dette</translation>
    </message>
    <message>
        <source>Subject code:</source>
        <translation>Forsøgspersonkode:</translation>
    </message>
    <message>
        <source>Hand:</source>
        <translation>Hånd:</translation>
    </message>
    <message>
        <source>Table colour:</source>
        <translation>Bordfarve:</translation>
    </message>
    <message>
        <source>Background frame:</source>
        <translation>Baggrundsbillede:</translation>
    </message>
    <message>
        <source>Finger width:</source>
        <translation>Fingerbredde:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>Noter:</translation>
    </message>
    <message>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>ikke målt</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::PointList</name>
    <message>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Taster</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Tilstand</translation>
    </message>
    <message>
        <source>Position (px)</source>
        <translation>Position (px)</translation>
    </message>
    <message>
        <source>Optional: not part of the point set</source>
        <translation>Valgfrit: ikke en del af punktsættet</translation>
    </message>
    <message>
        <source>visible</source>
        <translation>synlig</translation>
    </message>
    <message>
        <source>estimated</source>
        <translation>anslået</translation>
    </message>
    <message>
        <source>absent</source>
        <translation>fraværende</translation>
    </message>
    <message>
        <source>suggested</source>
        <translation>foreslået</translation>
    </message>
    <message>
        <source>to place</source>
        <translation>skal placeres</translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::Skeleton</name>
    <message>
        <source>thumb</source>
        <translation>tommelfinger</translation>
    </message>
    <message>
        <source>index</source>
        <translation>pegefinger</translation>
    </message>
    <message>
        <source>middle</source>
        <translation>langfinger</translation>
    </message>
    <message>
        <source>ring</source>
        <translation>ringfinger</translation>
    </message>
    <message>
        <source>little</source>
        <translation>lillefinger</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Finger joint detection and patient guidance for autonomous rheumatoid-arthritis ultrasound scans.</source>
        <translation>Detektion af fingerled og patientvejledning til autonome ultralydsscanninger ved leddegigt.</translation>
    </message>
    <message>
        <source>Start with the built-in demo source (a synthetic hand).</source>
        <translation>Start med den indbyggede demokilde (en syntetisk hånd).</translation>
    </message>
    <message>
        <source>Start with a camera (index or device path).</source>
        <translation>Start med et kamera (indeks eller enhedssti).</translation>
    </message>
    <message>
        <source>Start with a video file.</source>
        <translation>Start med en videofil.</translation>
    </message>
    <message>
        <source>Start by replaying a folder of images.</source>
        <translation>Start med at afspille en mappe med billeder.</translation>
    </message>
    <message>
        <source>Replay rate for --images (default 5).</source>
        <translation>Afspilningshastighed for --images (standard 5).</translation>
    </message>
    <message>
        <source>Quit after this many seconds.</source>
        <translation>Afslut efter dette antal sekunder.</translation>
    </message>
    <message>
        <source>Save the operator window as PNG when quitting (with --quit-after).</source>
        <translation>Gem operatørvinduet som PNG ved afslutning (med --quit-after).</translation>
    </message>
    <message>
        <source>Save the patient window as PNG when quitting (with --quit-after).</source>
        <translation>Gem patientvinduet som PNG ved afslutning (med --quit-after).</translation>
    </message>
    <message>
        <source>Show the patient window.</source>
        <translation>Vis patientvinduet.</translation>
    </message>
    <message>
        <source>Show the patient window full screen.</source>
        <translation>Vis patientvinduet i fuld skærm.</translation>
    </message>
    <message>
        <source>User interface language (e.g. da, de, en).</source>
        <translation>Brugerfladens sprog (f.eks. da, de, en).</translation>
    </message>
</context>
</TS>
