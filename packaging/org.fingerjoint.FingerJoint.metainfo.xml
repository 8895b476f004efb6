<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.fingerjoint.FingerJoint</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>FingerJoint</name>
  <summary>Finger joint detection for autonomous ultrasound scans</summary>
  <summary xml:lang="da">Registrering af fingerled til automatiske ultralydsskanninger</summary>
  <summary xml:lang="de">Erkennung der Fingergelenke für autonome Ultraschall-Scans</summary>
  <description>
    <p>
      FingerJoint finds the hand, the fingertips, the gaps between the fingers and the MCP, PIP and
      DIP joints of all five fingers in the images of a camera looking down at a table. It guides the
      patient until the hand is still, triangulates the joints from a stereo camera and hands a robot
      arm the targets where it lays the ultrasound probe along each finger.
    </p>
    <p>
      Clinicians also use it to label ground-truth joints on photos and to measure how accurate and
      fast the detector is.
    </p>
  </description>
  <launchable type="desktop-id">org.fingerjoint.FingerJoint.desktop</launchable>
  <url type="homepage">https://example.invalid/fingerjoint</url>
  <developer_name>The FingerJoint developers</developer_name>
  <provides>
    <binary>fingerjoint</binary>
    <binary>fingerjoint-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14">
      <description>
        <p>First release: detector, patient guidance, labelling, evaluation and stereo.</p>
      </description>
    </release>
  </releases>
</component>
