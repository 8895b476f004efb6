<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>DetectorOptions</name>
    <message>
        <source>Frames wider than about 1.5 times this are decimated by an integer factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate of change t: a colour channel changed when max(a,b)/min(a,b) &gt; t</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Added to both values before the ratio, to ignore noise on dark tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Summed change of the changed channels that makes a pixel part of the hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The change threshold is raised to this many noise sigmas of the frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour change that marks a pixel as hand even without a large intensity change (0 switches it off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A channel ratio beyond this marks certain hand (seed of the boundary refinement)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the hand boundary onto the strongest edge (removes soft shadows, keeps pale nails)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Median filter size for filling dark gaps near the hand (odd; 1 = off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pixels near the hand darker than this may be filled by the median</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smallest hand area, as a fraction of the image area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width of the border band that estimates the table without a background frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A narrowing below this fraction of the palm width is taken as the wrist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contact with the image edge longer than this fraction of the palm width marks the forearm side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The palm faces the camera (flips left and right)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaussian smoothing of the hand contour before the tip search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far from the palm centre a fingertip must lie</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gaps shallower than this are taken as touching fingers and extended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far a gap between touching fingers may be extended along the valley</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Index: tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Middle: tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring: tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Little: tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Index: tip to PIP over the tip-to-gap length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Middle: tip to PIP over the tip-to-gap length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring: tip to PIP over the tip-to-gap length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Little: tip to PIP over the tip-to-gap length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Index: tip to DIP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Middle: tip to DIP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring: tip to DIP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Little: tip to DIP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Index: PIP to MCP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Middle: PIP to MCP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ring: PIP to MCP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Little: PIP to MCP over tip to PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCP beyond the level of its open gaps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thumb: tip to IP along its centre line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thumb: tip to MCP along its centre line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far the web between two long fingers is followed beyond the outline&apos;s notch, along the dark slit or crease between them (0 = the web is the notch)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reject implausible hands</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far outside the hand area a joint may lie</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neighbouring MCP joints closer than this overlap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Widest plausible angle between neighbouring long fingers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Narrowest plausible finger, relative to the median width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Widest plausible finger, relative to the median width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest plausible fingertip to the palm centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farthest plausible fingertip from the palm centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest plausible MCP joint to the palm centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Farthest plausible MCP joint from the palm centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A pixel darker than the stored empty table in every channel whose colour differs from the table&apos;s by less than this is a cast shadow, not hand (0 switches it off; not used when the table is estimated from the frame)</source>
        <translation>Ein Pixel, der in jedem Kanal dunkler als der gespeicherte leere Tisch ist und dessen Farbe um weniger als diesen Wert von der des Tisches abweicht, ist ein Schlagschatten, keine Hand (0 schaltet es aus; nicht verwendet, wenn der Tisch aus dem Bild geschätzt wird)</translation>
    </message>
    <message>
        <source>A shadow keeps at least this share of the table&apos;s brightness</source>
        <translation>Ein Schatten behält mindestens diesen Anteil der Helligkeit des Tisches</translation>
    </message>
    <message>
        <source>The colour change must also exceed this many noise sigmas of the chromaticity</source>
        <translation>Die Farbänderung muss auch so viele Rausch-Sigmas der Chromatizität übersteigen</translation>
    </message>
    <message>
        <source>How far a fingertip cap&apos;s apex must rise above the chord of its arc</source>
        <translation>Wie weit der Scheitel einer Fingerkuppe über die Sehne ihres Bogens ragen muss</translation>
    </message>
    <message>
        <source>How far the outline must turn around a fingertip cap</source>
        <translation>Wie stark sich der Umriss um eine Fingerkuppe drehen muss</translation>
    </message>
    <message>
        <source>Weight of the gap-based MCP against the PIP-based one where the gaps are open</source>
        <translation>Gewicht des lückenbasierten MCP gegenüber dem PIP-basierten, wo die Lücken offen sind</translation>
    </message>
    <message>
        <source>Spread of the PIP&apos;s expected place: it moves onto the knuckle&apos;s skin creases within about 3.5 times this (0 = off)</source>
        <translation>Streuung der erwarteten PIP-Lage: es rückt innerhalb von etwa dem 3,5-Fachen auf die Hautfalten des Knöchels (0 = aus)</translation>
    </message>
    <message>
        <source>Shortest plausible little/middle tip-to-MCP length ratio</source>
        <translation>Kleinstes plausibles Längenverhältnis Klein-/Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Longest plausible little/middle tip-to-MCP length ratio</source>
        <translation>Größtes plausibles Längenverhältnis Klein-/Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Shortest plausible index/middle tip-to-MCP length ratio</source>
        <translation>Kleinstes plausibles Längenverhältnis Zeige-/Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Longest plausible index/middle tip-to-MCP length ratio</source>
        <translation>Größtes plausibles Längenverhältnis Zeige-/Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Shortest plausible ring/middle tip-to-MCP length ratio</source>
        <translation>Kleinstes plausibles Längenverhältnis Ring-/Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Longest plausible ring/middle tip-to-MCP length ratio</source>
        <translation>Größtes plausibles Längenverhältnis Ring-/Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Shortest plausible middle finger, tip to MCP</source>
        <translation>Kürzester plausibler Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Longest plausible middle finger, tip to MCP</source>
        <translation>Längster plausibler Mittelfinger, Spitze bis MCP</translation>
    </message>
    <message>
        <source>Widest plausible angle between the thumb (MCP to tip) and the index finger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Longest plausible little/index tip-to-MCP length ratio</source>
        <translation type="unfinished"></translation>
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
        <translation>Chromatizität</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>Grad</translation>
    </message>
    <message>
        <source>fraction</source>
        <translation>Anteil</translation>
    </message>
    <message>
        <source>grey levels</source>
        <translation>Graustufen</translation>
    </message>
    <message>
        <source>of L</source>
        <translation>von L</translation>
    </message>
    <message>
        <source>palm radii</source>
        <translation>Handflächenradien</translation>
    </message>
    <message>
        <source>proc px</source>
        <translation>Verarb.-px</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>ratio</source>
        <translation>Verhältnis</translation>
    </message>
    <message>
        <source>sigma</source>
        <translation>Sigma</translation>
    </message>
    <message>
        <source>weight</source>
        <translation>Gewicht</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no session.json in this folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not valid JSON (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a session file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unsupported session version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>patient_code is missing or invalid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot read the empty-table frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a joint of a stable set has no x/y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot read the frame of a stable set</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::BackgroundDialog</name>
    <message>
        <source>Capture empty table</source>
        <translation>Leeren Tisch aufnehmen</translation>
    </message>
    <message numerus="yes">
        <source>Remove the hand and everything else from the table. Capturing in %n s…</source>
        <translation>
            <numerusform>Entfernen Sie die Hand und alles andere vom Tisch. Aufnahme in %n Sekunde…</numerusform>
            <numerusform>Entfernen Sie die Hand und alles andere vom Tisch. Aufnahme in %n Sekunden…</numerusform>
        </translation>
    </message>
    <message>
        <source>Capturing the empty table — keep it clear…</source>
        <translation>Der leere Tisch wird aufgenommen — bitte frei halten…</translation>
    </message>
</context>
<context>
    <name>fj::ui::CalibrationRunner</name>
    <message>
        <source>A calibration is already running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMS reprojection error: left %1 px, right %2 px, stereo %3 px.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baseline %1 mm; %2 of %3 pairs used; table frame from pair &quot;%4&quot;%5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (not known to lie flat)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rejected pairs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::DetectionPanel</name>
    <message>
        <source>Thumb</source>
        <translation>Daumen</translation>
    </message>
    <message>
        <source>Index</source>
        <translation>Zeigefinger</translation>
    </message>
    <message>
        <source>Middle</source>
        <translation>Mittelfinger</translation>
    </message>
    <message>
        <source>Ring</source>
        <translation>Ringfinger</translation>
    </message>
    <message>
        <source>Little</source>
        <translation>Kleiner Finger</translation>
    </message>
    <message>
        <source>tip</source>
        <translation>Spitze</translation>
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
        <translation>Keine Hand</translation>
    </message>
    <message>
        <source>Hand partly outside the working area</source>
        <translation>Hand teilweise außerhalb des Arbeitsbereichs</translation>
    </message>
    <message>
        <source>Wrong hand</source>
        <translation>Falsche Hand</translation>
    </message>
    <message>
        <source>Detection rejected</source>
        <translation>Erkennung abgelehnt</translation>
    </message>
    <message>
        <source>Moving</source>
        <translation>In Bewegung</translation>
    </message>
    <message>
        <source>Holding still</source>
        <translation>Wird still gehalten</translation>
    </message>
    <message>
        <source>Stable — ready to scan</source>
        <translation>Stabil — bereit zum Scannen</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>Zustand:</translation>
    </message>
    <message>
        <source>Hand:</source>
        <translation>Hand:</translation>
    </message>
    <message>
        <source>Expected hand:</source>
        <translation>Erwartete Hand:</translation>
    </message>
    <message>
        <source>Finger width:</source>
        <translation>Fingerbreite:</translation>
    </message>
    <message>
        <source>Either</source>
        <translation>Beliebig</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Gelenk</translation>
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
        <translation>Konfidenz</translation>
    </message>
    <message>
        <source>Moved (px)</source>
        <translation>Bewegt (px)</translation>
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
        <translation>Die rechte Hand liegt auf, aber dieser Scan ist für die linke Hand.</translation>
    </message>
    <message>
        <source>The left hand is placed, but this scan is for the right hand.</source>
        <translation>Die linke Hand liegt auf, aber dieser Scan ist für die rechte Hand.</translation>
    </message>
</context>
<context>
    <name>fj::ui::EvaluationView</name>
    <message>
        <source>Labels (COCO JSON):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images folder (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty-table frame for all (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fingertip boxes (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subjects table (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-subject empty tables (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Verification on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run evaluation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figures</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a labels file first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The evaluation failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 images evaluated, %2 accepted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the report into folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report saved to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split by label fields (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. mcp_annotators, separated by commas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per-image fields of the labels file by which the results are also split, each split per kind of point (subject, hand and table are split anyway)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::FirstStartWizard</name>
    <message>
        <source>Welcome to FingerJoint</source>
        <translation>Willkommen bei FingerJoint</translation>
    </message>
    <message>
        <source>Where do the images come from?</source>
        <translation>Woher kommen die Bilder?</translation>
    </message>
    <message>
        <source>FingerJoint watches a camera looking down at the table. Without a camera, the demo plays a synthetic hand so that you can try everything.</source>
        <translation>FingerJoint beobachtet eine Kamera, die von oben auf den Tisch blickt. Ohne Kamera zeigt die Demo eine synthetische Hand, damit Sie alles ausprobieren können.</translation>
    </message>
    <message>
        <source>Demo (no camera needed)</source>
        <translation>Demo (keine Kamera nötig)</translation>
    </message>
    <message>
        <source>Camera:</source>
        <translation>Kamera:</translation>
    </message>
    <message>
        <source>No camera was found on this computer (no /dev/video* device). Connect one and start FingerJoint again, or use the demo.</source>
        <translation>Auf diesem Computer wurde keine Kamera gefunden (kein /dev/video*-Gerät). Schließen Sie eine an und starten Sie FingerJoint neu, oder verwenden Sie die Demo.</translation>
    </message>
    <message>
        <source>Capture the empty table</source>
        <translation>Den leeren Tisch aufnehmen</translation>
    </message>
    <message>
        <source>The detector compares every frame with a picture of the empty table. Remove hands and objects from the table, then capture it. It is kept for this camera and its settings.</source>
        <translation>Der Detektor vergleicht jedes Bild mit einem Bild des leeren Tisches. Entfernen Sie Hände und Gegenstände vom Tisch und nehmen Sie ihn dann auf. Das Bild wird für diese Kamera und ihre Einstellungen gespeichert.</translation>
    </message>
    <message>
        <source>Capture empty table…</source>
        <translation>Leeren Tisch aufnehmen…</translation>
    </message>
    <message>
        <source>Place a hand</source>
        <translation>Eine Hand auflegen</translation>
    </message>
    <message>
        <source>Place a hand palm down in the working area, fingers a little apart. The state below follows what the detector sees.</source>
        <translation>Legen Sie eine Hand mit der Handfläche nach unten in den Arbeitsbereich, die Finger etwas auseinander. Der Zustand unten zeigt, was der Detektor sieht.</translation>
    </message>
    <message>
        <source>Waiting for the first frame…</source>
        <translation>Warten auf das erste Bild…</translation>
    </message>
    <message>
        <source>Detected: a %1 hand with all five fingers. You are ready.</source>
        <translation>Erkannt: eine %1 Hand mit allen fünf Fingern. Sie sind bereit.</translation>
    </message>
    <message>
        <source>left</source>
        <translation>linke</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechte</translation>
    </message>
    <message>
        <source>No hand in view yet.</source>
        <translation>Noch keine Hand im Bild.</translation>
    </message>
    <message>
        <source>That is the right hand; this scan is for the left hand.</source>
        <translation>Das ist die rechte Hand; dieser Scan ist für die linke Hand.</translation>
    </message>
    <message>
        <source>That is the left hand; this scan is for the right hand.</source>
        <translation>Das ist die linke Hand; dieser Scan ist für die rechte Hand.</translation>
    </message>
</context>
<context>
    <name>fj::ui::LabellingPrompts</name>
    <message>
        <source>Save Into It</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save As New File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved Labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discard Changes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::LabellingWidget</name>
    <message>
        <source>nothing differs from the table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the hand is too small</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the hand leaves the image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no wrist side found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fewer than five fingertips</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no thumb found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a gap between fingers not found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a joint outside the hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>implausible joint distances</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fingers cross</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCP joints overlap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>implausible finger lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>implausible finger widths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the other hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the background frame has another size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image cannot be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the image format is not supported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+Z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labelling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-fill</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finger Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next Unfinished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1:1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnifier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys (F1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brightness of the display (the image file is not changed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contrast of the display (the image file is not changed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brightness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contrast</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unfinished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Partly labelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flagged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Find (Ctrl+F): name, subject, notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Images&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCP, PIP (thumb IP) and tip: 15 points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All 21 points (DIPs, thumb CMC, wrist)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The points an image needs before it counts as done, in the guided order; the others can still be placed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click to place the point named at the cursor; the next one follows. Drag a point to move it, Ctrl+Shift+drag moves the whole hand. F pre-fills from the detector, Return accepts. F1 lists every key.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>visible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>occluded / estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>detector&apos;s suggestion (not a label yet)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>compare view: the other labels, error &lt; 0.25 / 0.5 / more FW</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Go</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Mouse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>place the point named at the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag a point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move that point only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move the whole hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag a suggestion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>accept it where you drop it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Double-click suggestion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>accept it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag elsewhere, middle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zoom at the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right-click</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>point menu</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arrow keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nudge the current point (Shift: ×10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Visibility</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Detector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finger width: click one edge of the middle finger across its PIP, then the other (Esc cancels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flag for review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove review flag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finger width measurement cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every point is placed. Select a point (keys or list) to place it again, drag a point to move it, or press N for the next unfinished image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set subject code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set hand side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set table colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set background frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear finger width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 selected: drag it, click to place it again, or use V / O / X / Del</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 × %2 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 images done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1/%2 points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zoom %1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1  y %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no labels file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This folder has no images.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This image cannot be read, so it cannot be labelled:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All %1 points placed. N: next unfinished image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place %1 from its suggestion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept the suggestion for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Accept %n suggestion(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n suggestion(s) accepted: drag any point that is off, then N for the next image</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Clear suggestions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The next click places %1 as occluded / estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The next click places %1 as visible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark %1 estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark %1 visible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 no longer absent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark %1 absent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the whole hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two clicks are too close: measure the finger width again (W)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure finger width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finger width %1 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy metadata from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No earlier image has metadata to copy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is the last image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is the first image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every image in the list is done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The thumb has no DIP joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-fill without a background frame: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running the detector…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running the detector with the background frame %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The detector found no joints in %1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to suggest: every point the detector found is already placed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-fill from the detector</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n suggestion(s) from the detector on %1: Return accepts all, A the current one; drag one to move it, Shift+Del clears them</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source> (the detector was unsure: %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Image Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Labels File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>COCO keypoints (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New Labels File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New labels file %1: metadata copied, no points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Labels As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import COCO Keypoints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export COCO Keypoints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Empty-Table Frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n image(s) in %1</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>implausible finger or thumb spread</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::LabellingWindow</name>
    <message>
        <source>FingerJoint Labelling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 – FingerJoint Labelling</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::LiveView</name>
    <message>
        <source>No hand in view</source>
        <translation>Keine Hand im Bild</translation>
    </message>
    <message>
        <source>The object in view is too small to be a hand</source>
        <translation>Das Objekt im Bild ist zu klein für eine Hand</translation>
    </message>
    <message>
        <source>The hand is partly outside the view</source>
        <translation>Die Hand ist teilweise außerhalb des Bildes</translation>
    </message>
    <message>
        <source>The wrist could not be found</source>
        <translation>Das Handgelenk wurde nicht gefunden</translation>
    </message>
    <message>
        <source>Not all five fingertips are visible</source>
        <translation>Nicht alle fünf Fingerspitzen sind sichtbar</translation>
    </message>
    <message>
        <source>The thumb could not be identified</source>
        <translation>Der Daumen wurde nicht erkannt</translation>
    </message>
    <message>
        <source>A gap between two fingers was not found</source>
        <translation>Ein Zwischenraum zwischen zwei Fingern wurde nicht gefunden</translation>
    </message>
    <message>
        <source>A joint lies outside the hand</source>
        <translation>Ein Gelenk liegt außerhalb der Hand</translation>
    </message>
    <message>
        <source>A joint lies implausibly far from the palm</source>
        <translation>Ein Gelenk liegt unplausibel weit von der Handfläche entfernt</translation>
    </message>
    <message>
        <source>Two fingers cross</source>
        <translation>Zwei Finger kreuzen sich</translation>
    </message>
    <message>
        <source>Two knuckles (MCP joints) overlap</source>
        <translation>Zwei Knöchel (MCP-Gelenke) überlappen</translation>
    </message>
    <message>
        <source>Finger lengths are implausible</source>
        <translation>Die Fingerlängen sind unplausibel</translation>
    </message>
    <message>
        <source>Finger widths are implausible</source>
        <translation>Die Fingerbreiten sind unplausibel</translation>
    </message>
    <message>
        <source>The other hand is expected</source>
        <translation>Die andere Hand wird erwartet</translation>
    </message>
    <message>
        <source>The empty-table frame has another size than the camera image</source>
        <translation>Das Bild des leeren Tisches hat eine andere Größe als das Kamerabild</translation>
    </message>
    <message>
        <source>The image cannot be read</source>
        <translation>Das Bild kann nicht gelesen werden</translation>
    </message>
    <message>
        <source>The image format is not supported</source>
        <translation>Das Bildformat wird nicht unterstützt</translation>
    </message>
    <message>
        <source>Unknown problem</source>
        <translation>Unbekanntes Problem</translation>
    </message>
    <message>
        <source>Camera view</source>
        <translation>Kamerabild</translation>
    </message>
    <message>
        <source>No camera image</source>
        <translation>Kein Kamerabild</translation>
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
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::MainWindow</name>
    <message>
        <source>READY TO SCAN</source>
        <translation>BEREIT ZUM SCANNEN</translation>
    </message>
    <message>
        <source>Not ready</source>
        <translation>Nicht bereit</translation>
    </message>
    <message>
        <source>The hand moved: the recorded joint set is no longer current.</source>
        <translation>Die Hand hat sich bewegt: der aufgezeichnete Gelenksatz ist nicht mehr aktuell.</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <source>The table is now estimated from each frame.</source>
        <translation>Der Tisch wird jetzt aus jedem Bild geschätzt.</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>About FingerJoint</source>
        <translation>Über FingerJoint</translation>
    </message>
    <message>
        <source>&lt;b&gt;FingerJoint %1&lt;/b&gt;&lt;p&gt;Finger joint detection for autonomous rheumatoid-arthritis ultrasound scans, after Iversen, Just and Savarimuthu (University of Southern Denmark, Odense University Hospital).&lt;/p&gt;</source>
        <translation>&lt;b&gt;FingerJoint %1&lt;/b&gt;&lt;p&gt;Erkennung von Fingergelenken für autonome Ultraschalluntersuchungen bei rheumatoider Arthritis, nach Iversen, Just und Savarimuthu (Syddansk Universitet, Universitätsklinikum Odense).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>FingerJoint</source>
        <translation>FingerJoint</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New session…</source>
        <translation>&amp;Neue Sitzung…</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>Sitzung ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>Sitzung &amp;speichern</translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation>Sitzung speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Record raw frames</source>
        <translation>&amp;Rohbilder aufnehmen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Source</source>
        <translation>&amp;Quelle</translation>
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
        <translation>&amp;Stereokamera (nebeneinander)…</translation>
    </message>
    <message>
        <source>&amp;Video file…</source>
        <translation>&amp;Videodatei…</translation>
    </message>
    <message>
        <source>&amp;Image folder…</source>
        <translation>&amp;Bildordner…</translation>
    </message>
    <message>
        <source>&amp;Retry source</source>
        <translation>Quelle e&amp;rneut versuchen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Hand area</source>
        <translation>Handfläche</translation>
    </message>
    <message>
        <source>Centre and axes</source>
        <translation>Mitte und Achsen</translation>
    </message>
    <message>
        <source>Fingertips</source>
        <translation>Fingerspitzen</translation>
    </message>
    <message>
        <source>Gaps</source>
        <translation>Zwischenräume</translation>
    </message>
    <message>
        <source>Finger vectors</source>
        <translation>Fingervektoren</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Gelenke</translation>
    </message>
    <message>
        <source>Joint labels</source>
        <translation>Gelenknamen</translation>
    </message>
    <message>
        <source>Working area</source>
        <translation>Arbeitsbereich</translation>
    </message>
    <message>
        <source>Rejection reasons</source>
        <translation>Ablehnungsgründe</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>&amp;Vergrößern</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Fit to window</source>
        <translation>An &amp;Fenster anpassen</translation>
    </message>
    <message>
        <source>&amp;Actual pixels</source>
        <translation>&amp;Originalpixel</translation>
    </message>
    <message>
        <source>&amp;Patient window</source>
        <translation>&amp;Patientenfenster</translation>
    </message>
    <message>
        <source>Patient window, &amp;full screen</source>
        <translation>Patientenfenster, &amp;Vollbild</translation>
    </message>
    <message>
        <source>&amp;Mirror the patient view</source>
        <translation>Patientenansicht &amp;spiegeln</translation>
    </message>
    <message>
        <source>&amp;Spoken prompts</source>
        <translation>Ge&amp;sprochene Hinweise</translation>
    </message>
    <message>
        <source>S&amp;can</source>
        <translation>S&amp;can</translation>
    </message>
    <message>
        <source>Capture &amp;empty table…</source>
        <translation>&amp;Leeren Tisch aufnehmen…</translation>
    </message>
    <message>
        <source>&amp;Forget empty table</source>
        <translation>Leeren Tisch &amp;verwerfen</translation>
    </message>
    <message>
        <source>Either hand</source>
        <translation>Beliebige Hand</translation>
    </message>
    <message>
        <source>&amp;Left hand</source>
        <translation>&amp;Linke Hand</translation>
    </message>
    <message>
        <source>&amp;Right hand</source>
        <translation>&amp;Rechte Hand</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>&amp;Evaluate a labelled dataset…</source>
        <translation>Annotierten Datensatz &amp;auswerten…</translation>
    </message>
    <message>
        <source>Evaluation</source>
        <translation>Auswertung</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;About FingerJoint</source>
        <translation>Ü&amp;ber FingerJoint</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Erkennung</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>camera %1 fps · detection %2 fps · dropped %3</source>
        <translation>Kamera %1 fps · Erkennung %2 fps · verworfen %3</translation>
    </message>
    <message>
        <source>pre %1 · centre %2 · tips %3 · joints %4 · verify %5 · total %6 ms</source>
        <translation>Vorb. %1 · Mitte %2 · Spitzen %3 · Gelenke %4 · Prüfung %5 · gesamt %6 ms</translation>
    </message>
    <message>
        <source>Stable joint set %1 recorded.</source>
        <translation>Stabiler Gelenksatz %1 aufgezeichnet.</translation>
    </message>
    <message>
        <source>%1  %2  %3 joints  (%4 hand)</source>
        <translation>%1  %2  %3 Gelenke  (Hand: %4)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>(no patient code)</source>
        <translation>(kein Patientencode)</translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>Sitzung %1</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Camera device (index such as 0, or a path such as /dev/video2):</source>
        <translation>Kameragerät (Index wie 0 oder Pfad wie /dev/video2):</translation>
    </message>
    <message>
        <source>Stereo camera</source>
        <translation>Stereokamera</translation>
    </message>
    <message>
        <source>Stereo camera device delivering both images side by side:</source>
        <translation>Stereokamera, die beide Bilder nebeneinander liefert:</translation>
    </message>
    <message>
        <source>Open video</source>
        <translation>Video öffnen</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov);;All files (*)</source>
        <translation>Videos (*.avi *.mp4 *.mkv *.mov);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Replay an image folder</source>
        <translation>Bildordner abspielen</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Neue Sitzung</translation>
    </message>
    <message>
        <source>anonymous code, e.g. P0042</source>
        <translation>anonymer Code, z. B. P0042</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>Linke Hand</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>Rechte Hand</translation>
    </message>
    <message>
        <source>Patient code:</source>
        <translation>Patientencode:</translation>
    </message>
    <message>
        <source>Hands to scan:</source>
        <translation>Zu scannende Hände:</translation>
    </message>
    <message>
        <source>Use an anonymous code of letters, digits, &apos;-&apos; and &apos;_&apos; (no names).</source>
        <translation>Verwenden Sie einen anonymen Code aus Buchstaben, Ziffern, &apos;-&apos; und &apos;_&apos; (keine Namen).</translation>
    </message>
    <message>
        <source>Choose at least one hand.</source>
        <translation>Wählen Sie mindestens eine Hand.</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <source>The session could not be opened:
%1</source>
        <translation>Die Sitzung konnte nicht geöffnet werden:
%1</translation>
    </message>
    <message>
        <source>Session saved to %1</source>
        <translation>Sitzung gespeichert in %1</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>Sitzung speichern</translation>
    </message>
    <message>
        <source>The session could not be saved:
%1</source>
        <translation>Die Sitzung konnte nicht gespeichert werden:
%1</translation>
    </message>
    <message>
        <source>Save session into folder</source>
        <translation>Sitzung in Ordner speichern</translation>
    </message>
    <message>
        <source>Stored detector settings were invalid and were reset: %1</source>
        <translation>Die gespeicherten Detektoreinstellungen waren ungültig und wurden zurückgesetzt: %1</translation>
    </message>
    <message>
        <source>Detector settings</source>
        <translation>Detektoreinstellungen</translation>
    </message>
    <message>
        <source>Stability settings</source>
        <translation>Stabilitätseinstellungen</translation>
    </message>
    <message>
        <source>Stored stability settings were invalid and were reset: %1</source>
        <translation>Die gespeicherten Stabilitätseinstellungen waren ungültig und wurden zurückgesetzt: %1</translation>
    </message>
    <message>
        <source>Skipped a file that could not be read: %1</source>
        <translation>Eine Datei, die nicht gelesen werden konnte, wurde übersprungen: %1</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>The session has recorded joint sets that are not saved. Save them?</source>
        <translation>Die Sitzung enthält aufgezeichnete Gelenksätze, die nicht gespeichert sind. Speichern?</translation>
    </message>
    <message>
        <source>&amp;Labelling tool…</source>
        <translation>&amp;Annotationswerkzeug…</translation>
    </message>
</context>
<context>
    <name>fj::ui::PatientWindow</name>
    <message>
        <source>Place your left hand inside the frame</source>
        <translation>Bitte legen Sie Ihre linke Hand in den Rahmen</translation>
    </message>
    <message>
        <source>Place your right hand inside the frame</source>
        <translation>Bitte legen Sie Ihre rechte Hand in den Rahmen</translation>
    </message>
    <message>
        <source>Place your hand inside the frame</source>
        <translation>Bitte legen Sie Ihre Hand in den Rahmen</translation>
    </message>
    <message>
        <source>Move your hand fully inside the frame</source>
        <translation>Bitte schieben Sie die Hand ganz in den Rahmen</translation>
    </message>
    <message>
        <source>Please use your left hand</source>
        <translation>Bitte nehmen Sie Ihre linke Hand</translation>
    </message>
    <message>
        <source>Please use your right hand</source>
        <translation>Bitte nehmen Sie Ihre rechte Hand</translation>
    </message>
    <message>
        <source>Keep your fingers straight and a little apart</source>
        <translation>Halten Sie die Finger gestreckt und etwas auseinander</translation>
    </message>
    <message>
        <source>Spread your fingers a little</source>
        <translation>Spreizen Sie die Finger ein wenig</translation>
    </message>
    <message>
        <source>Hold still</source>
        <translation>Bitte halten Sie die Hand still</translation>
    </message>
    <message numerus="yes">
        <source>Hold still — %n s</source>
        <translation>
            <numerusform>Bitte still halten — noch %n Sekunde</numerusform>
            <numerusform>Bitte still halten — noch %n Sekunden</numerusform>
        </translation>
    </message>
    <message>
        <source>Thank you — keep your hand still while the scan runs</source>
        <translation>Danke — halten Sie die Hand still, während der Scan läuft</translation>
    </message>
    <message>
        <source>FingerJoint — patient view</source>
        <translation>FingerJoint — Patientenansicht</translation>
    </message>
    <message>
        <source>Patient guidance</source>
        <translation>Anleitung für Patienten</translation>
    </message>
    <message>
        <source>Waiting for the camera…</source>
        <translation>Warten auf die Kamera…</translation>
    </message>
</context>
<context>
    <name>fj::ui::Pipeline</name>
    <message>
        <source>Cannot create the recording folder %1.</source>
        <translation>Der Aufnahmeordner %1 kann nicht angelegt werden.</translation>
    </message>
    <message>
        <source>Something is lying in the view (a hand?). Clear the table and capture again.</source>
        <translation>Im Bild liegt etwas (eine Hand?). Räumen Sie den Tisch ab und nehmen Sie erneut auf.</translation>
    </message>
    <message>
        <source>The view changed while the empty table was captured. Keep the table clear and still, then capture again.</source>
        <translation>Das Bild hat sich während der Aufnahme des leeren Tisches verändert. Halten Sie den Tisch frei und ruhig und nehmen Sie erneut auf.</translation>
    </message>
    <message>
        <source>Empty table captured (noise %1 grey levels).</source>
        <translation>Leerer Tisch aufgenommen (Rauschen %1 Graustufen).</translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation>Aufnahme beendet: %1</translation>
    </message>
</context>
<context>
    <name>fj::ui::RobotFrameDialog</name>
    <message>
        <source>Robot base frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rigid transform from the table frame to the robot base frame, as a hand-eye calibration gives it: X_robot = R · X_table + t (rotation R in the first three columns, translation t in mm in the last). OK stores it in the stereo calibration %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R · x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R · y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R · z</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1, column %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The bottom row of a rigid transform is always 0 0 0 1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load from file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A stereo calibration or another OpenCV YAML/JSON file with a 4x4 table_to_robot or transform matrix, or a text file of 16 numbers in 4 rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load robot base frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Transforms (*.yaml *.yml *.json *.xml *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nearest rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replaces a rotation whose values were rounded by the nearest exact rotation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the calibration&apos;s transform.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1, column %2 is empty.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1, column %2: “%3” is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rotation (the first three columns) is not orthonormal: R^T·R differs from the identity by up to %1 (at most %2 is allowed). Its columns must be unit vectors at right angles; if the values were rounded, “Nearest rotation” corrects them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rotation has determinant %1: it mirrors the frame (a left-handed frame), which no robot pose does. Check the signs of its columns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The transform is not rigid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a rotation of %1° about (%2, %3, %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A rigid transform: %1. The robot base&apos;s origin lies at (%2, %3, %4) mm in the table frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file was not loaded (the values above are unchanged): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rotation is too far from a rotation to be corrected (a wrong sign, a swapped or scaled column?): check the values.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::ScanController</name>
    <message>
        <source>No camera or file found (%1). Check the cable or the path, then retry.</source>
        <translation>Keine Kamera oder Datei gefunden (%1). Prüfen Sie Kabel oder Pfad und versuchen Sie es erneut.</translation>
    </message>
    <message>
        <source>Permission denied (%1). Add the user to the &apos;video&apos; group and log in again.</source>
        <translation>Zugriff verweigert (%1). Fügen Sie den Benutzer der Gruppe &apos;video&apos; hinzu und melden Sie sich neu an.</translation>
    </message>
    <message>
        <source>The source could not be opened (%1).</source>
        <translation>Die Quelle konnte nicht geöffnet werden (%1).</translation>
    </message>
    <message>
        <source>The camera stopped delivering images (%1). Retrying…</source>
        <translation>Die Kamera liefert keine Bilder mehr (%1). Neuer Versuch…</translation>
    </message>
    <message>
        <source>A frame could not be read (%1).</source>
        <translation>Ein Bild konnte nicht gelesen werden (%1).</translation>
    </message>
    <message>
        <source>The source holds no images (%1).</source>
        <translation>Die Quelle enthält keine Bilder (%1).</translation>
    </message>
    <message>
        <source>The recording has ended.</source>
        <translation>Die Aufnahme ist zu Ende.</translation>
    </message>
</context>
<context>
    <name>fj::ui::SettingsDialog</name>
    <message>
        <source>Segmentation</source>
        <translation>Segmentierung</translation>
    </message>
    <message>
        <source>Centre and rotation</source>
        <translation>Mitte und Drehung</translation>
    </message>
    <message>
        <source>Tips and gaps</source>
        <translation>Spitzen und Zwischenräume</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Gelenke</translation>
    </message>
    <message>
        <source>Verification</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>%1
Key: %2
Default: %3%4
Range: %5 to %6</source>
        <translation>%1
Schlüssel: %2
Standard: %3%4
Bereich: %5 bis %6</translation>
    </message>
    <message>
        <source>Largest movement that still counts as still</source>
        <translation>Größte Bewegung, die noch als Stillhalten gilt</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>The same for 3D joints (stereo)</source>
        <translation>Dasselbe für 3D-Gelenke (Stereo)</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How long the hand must be held still</source>
        <translation>Wie lange die Hand still gehalten werden muss</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Patient guidance</source>
        <translation>Patientenanleitung</translation>
    </message>
    <message>
        <source>Consecutive detections needed</source>
        <translation>Nötige aufeinanderfolgende Erkennungen</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>As the system (%1)</source>
        <translation>Wie das System (%1)</translation>
    </message>
    <message>
        <source>As the operator window</source>
        <translation>Wie das Bedienfenster</translation>
    </message>
    <message>
        <source>Operator windows:</source>
        <translation>Bedienfenster:</translation>
    </message>
    <message>
        <source>Patient window:</source>
        <translation>Patientenfenster:</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
</context>
<context>
    <name>fj::ui::StereoCalibrationDialog</name>
    <message>
        <source>Stereo calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder of board pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>chessboard:COLSxROWS:SQUAREmm (inner corners) or charuco:COLSxROWS:SQUAREmm:MARKERmm[:DICT] (squares)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a pair named *table*</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Board pairs folder:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Board:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pair lying on the table:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrating...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to save: run the calibration first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save stereo calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration (*.yaml *.yml)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::StereoController</name>
    <message>
        <source>The stereo calibration could not be loaded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There are no scan targets to export yet: load a stereo calibration, start a stereo source and hold the hand still until it is stable.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load a stereo calibration first: the robot base frame is stored in it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot base frame was not applied: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::StereoMode</name>
    <message>
        <source>Save 3D snapshot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load stereo calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration (*.yaml *.yml);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export scan targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stable 3D joint set: %1 usable scan targets, sent to the robot (message %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stable 3D joint set: %1 usable scan targets.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stereo calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stereo calibration %1 loaded (baseline %2 mm): stereo sources are triangulated.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot port %1 in the settings is not a TCP port.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot interface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Publishing scan targets to the robot on %1 port %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped publishing scan targets.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan targets are not published to the robot: %1</source>
        <translation>Scanziele werden nicht an den Roboter gesendet: %1</translation>
    </message>
    <message>
        <source>Scan targets written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load stereo &amp;calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stereo calibration &amp;wizard…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Publish targets to robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E&amp;xport targets…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished">Kamera</translation>
    </message>
    <message>
        <source>Snapshot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The 3D view is unavailable: this display offers no OpenGL 3.2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot base frame saved in %1: the 3D view and the scan targets use it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot base frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load a stereo calibration first: the robot base frame is stored in it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Robot base frame…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The transform from the table frame to the robot base frame (a hand-eye calibration)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::View3dLegend</name>
    <message>
        <source>Joint colours: green, usable and held still for the hold time; yellow, usable but still settling (the hand has not been still long enough, or this joint was seen in too few frames of the hold); red, triangulated but not usable (see the detection panel). Scan targets are sent for the stable set.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>settling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not usable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no hand triangulated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>settling: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not usable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the hand is partly outside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the other hand is placed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>detection not accepted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>moving: the hold starts again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>holding still, %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stable: scan targets ready</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::CompareController</name>
    <message>
        <source>Lines: from each label here to the other point, green &lt; 0.25 FW, amber &lt; 0.5 FW, red beyond.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Running the detector…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crosses: the detector (%1). %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> No finger width: errors in px only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a second labels file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Crosses: %1 (B). %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Second Labels File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cannot be read:

%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>these labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 (A) against %2 (B): %n image(s) in both.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Save the Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report Not Saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report saved to %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::ComparePanel</name>
    <message>
        <source>Detector result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Second labels file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error FW</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>n</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean FW</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max FW</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compute Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per joint: mean and maximum disagreement over all images in both files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as JSON…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare with:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inter-annotator report (whole dataset)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No second labels file chosen.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only in B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a second labels file and compute the report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::HelpOverlay</name>
    <message>
        <source>Labelling keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F1 or ? shows and hides this, Esc closes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::ImageListModel</name>
    <message>
        <source>%1/%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>partly labelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, flagged for review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, image file missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Points</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::LabelCanvas</name>
    <message>
        <source>finger width: now the other edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>finger width: click one edge of the middle finger across its PIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all points placed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>re-place %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1   %2/%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (estimated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 FW</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FW %1 px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a folder of hand images (Ctrl+O)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::LabelDocument</name>
    <message>
        <source>Cannot Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is neither a folder of images nor a labels file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The folder %1 cannot be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels File Not Used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The labels file
%1
cannot be used:

%2

It has not been changed and will not be written to. The images are open without its labels; at the first change you choose a new file for your labels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels file refused (%1): changes go to a new file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New labels file %1 (written at the first change)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was written by another tool: it is read as it is, and you are asked before FingerJoint first saves into it (fields it does not know are kept)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the background frame %1 was not found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>COCO keypoints (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: choose a labels file with Save As (Ctrl+Shift+S)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the Labels to a New File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was not written by FingerJoint. Saving rewrites it in FingerJoint&apos;s layout: fields FingerJoint does not know are kept, and the original is kept as a backup beside it.

Save your changes into this file?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has changed on disk since it was opened (another program or annotator?). Saving replaces those changes with yours; the other version is kept as a backup beside it.

Save your changes into this file?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: use Save (Ctrl+S) or Save As (Ctrl+Shift+S)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the backup could not be written (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels Not Saved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The labels could not be saved to
%1

%2

Your changes are kept in memory. Use Save As (Ctrl+Shift+S) to save them elsewhere.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your latest labels are not saved (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported COCO keypoints to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported CSV to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cannot be imported:

%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no labels for the images of this folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Import the labels of %n image(s) from %1?</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of them already have labels here, which will be replaced.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n labelled image(s) of the file are not in this folder and are skipped.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The import can be undone (Ctrl+Z).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import COCO Keypoints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import labels from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Imported the labels of %n image(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::LabellingActions</name>
    <message>
        <source>&amp;Open Image Folder…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a folder of hand images and its labels file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Labels File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a labels file (COCO keypoints) and the images beside it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New Labels File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start an empty labels file for these images (a second annotator&apos;s pass)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save Now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Labels are saved after every change; this saves at once and asks what autosave would not</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Labels &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the labels to another file and keep saving there</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import COCO Keypoints…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Merge the labels of another COCO keypoints file into these images</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export COCO Keypoints…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write a copy of the labels as COCO keypoints JSON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One row per image and point, for spreadsheets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pre-fill from Detector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the detector on this image and show its points as suggestions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Accept Suggestion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept the suggestion of the current point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept A&amp;ll Suggestions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accept every suggestion of the points still to place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear Suggestions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the detector&apos;s suggestions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-fill New Images A&amp;utomatically</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the detector whenever an image without labels is shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure Finger &amp;Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click both edges of the middle finger across its PIP joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Flag for Review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark this image for a second look</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same &amp;Metadata as Previous Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy subject, hand, table and background from the previous image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the next point in the guided order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Previous Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the previous point in the guided order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Thumb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Index Finger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Middle Finger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Ring Finger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Little Finger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select this finger&apos;s point (same joint as now)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MCP Joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the finger&apos;s MCP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PIP Joint (Thumb: IP)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the finger&apos;s PIP, the thumb&apos;s IP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DIP Joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the finger&apos;s DIP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fingertip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the fingertip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the wrist point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thumb CMC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the thumb&apos;s CMC joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark &amp;Visible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current point is clearly visible (COCO visibility 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark &amp;Occluded / Estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current point is hidden or estimated (ring, sleeve, blur: COCO visibility 1); before placing, the next click places it so</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark A&amp;bsent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current point is not in the image (decided, not forgotten)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Delete Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the current point so that it can be placed again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Previous Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The image before this one in the list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The image after this one in the list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next &amp;Unfinished Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The next image that is not done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P&amp;revious Unfinished Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The previous image that is not done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Find Image…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter the list by file name, subject code or notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom in at the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit to Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Actual Size (1:1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One image pixel per screen pixel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Magnifier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A magnified view with the pixel grid beside the cursor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Point &amp;Names</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the names of the points beside them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Compare View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare the labels with the detector or a second labels file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset Brightness and Contrast</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the image as it is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show all keys over the image</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::MetadataPanel</name>
    <message>
        <source>e.g. P017</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The subject&apos;s code (pseudonymous): never a name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>The table&apos;s colour as written in the labels file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none: the table is estimated from the image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The empty-table frame of this session, relative to the images folder or the labels file&apos;s folder; the detector uses it for pre-filling</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Anything the next reader should know (ring, bandage, blur…)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flagged for review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure (W)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click both edges of the middle finger across its PIP joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Same as Previous Image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy subject, hand, table and background from the image before this one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subject code:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand:</source>
        <translation>Hand:</translation>
    </message>
    <message>
        <source>Table colour:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Background frame:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finger width:</source>
        <translation>Fingerbreite:</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::PointList</name>
    <message>
        <source>Point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optional: not part of the point set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>visible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>absent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>suggested</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to place</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fj::ui::labelling::Skeleton</name>
    <message>
        <source>thumb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>index</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>middle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>little</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Finger joint detection and patient guidance for autonomous rheumatoid-arthritis ultrasound scans.</source>
        <translation>Erkennung von Fingergelenken und Patientenanleitung für autonome Ultraschalluntersuchungen bei rheumatoider Arthritis.</translation>
    </message>
    <message>
        <source>Start with the built-in demo source (a synthetic hand).</source>
        <translation>Mit der eingebauten Demoquelle starten (eine synthetische Hand).</translation>
    </message>
    <message>
        <source>Start with a camera (index or device path).</source>
        <translation>Mit einer Kamera starten (Index oder Gerätepfad).</translation>
    </message>
    <message>
        <source>Start with a video file.</source>
        <translation>Mit einer Videodatei starten.</translation>
    </message>
    <message>
        <source>Start by replaying a folder of images.</source>
        <translation>Mit dem Abspielen eines Bildordners starten.</translation>
    </message>
    <message>
        <source>Replay rate for --images (default 5).</source>
        <translation>Abspielrate für --images (Standard 5).</translation>
    </message>
    <message>
        <source>Quit after this many seconds.</source>
        <translation>Nach so vielen Sekunden beenden.</translation>
    </message>
    <message>
        <source>Save the operator window as PNG when quitting (with --quit-after).</source>
        <translation>Das Bedienfenster beim Beenden als PNG speichern (mit --quit-after).</translation>
    </message>
    <message>
        <source>Save the patient window as PNG when quitting (with --quit-after).</source>
        <translation>Das Patientenfenster beim Beenden als PNG speichern (mit --quit-after).</translation>
    </message>
    <message>
        <source>Show the patient window.</source>
        <translation>Das Patientenfenster anzeigen.</translation>
    </message>
    <message>
        <source>Show the patient window full screen.</source>
        <translation>Das Patientenfenster im Vollbild anzeigen.</translation>
    </message>
    <message>
        <source>User interface language (e.g. da, de, en).</source>
        <translation>Sprache der Benutzeroberfläche (z. B. da, de, en).</translation>
    </message>
</context>
</TS>
