<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>main</name>
    <message>
        <source>RehabMotion workstation: joint range of motion with wearable inertial sensors.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use this SQLite database file instead of the default.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save a screenshot of the window to this PNG file and quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How long to run before taking the screenshot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--speed needs a factor above 0 and at most 1000, not &apos;%1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot replay %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown --source &apos;%1&apos;: use sim or ble (or --replay FILE).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the samples come from: sim (the simulated suit, the default) or ble (Bluetooth LE: RehabMotion nodes and WitMotion sensors).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay this raw recording (docs/formats.md) instead of a live source.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed factor (with --replay); 1 is real time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay the stored session with this id (the sessions table&apos;s key) from the database instead of a live source.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::BleSource</name>
    <message numerus="yes">
        <source>Bluetooth LE nodes (%n connected)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Bluetooth nodes sample at 50, 100 or 200 Hz, not %1 Hz.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth is switched off. Switch it on to use the sensor nodes; the simulated suit and replay work without it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Bluetooth adapter was found (%1). Plug in or enable a Bluetooth LE adapter to use the sensor nodes; the simulated suit and replay work without one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This program may not use Bluetooth. Allow it in the system&apos;s privacy settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Bluetooth scan failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor nodes were found. Switch the nodes on, keep them within a few metres, and start again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 sent unusable device information (%2); its samples are ignored.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::NodeConnection</name>
    <message>
        <source>no data for %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting took longer than %1 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::QtNodeLink</name>
    <message>
        <source>the device disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device does not offer the expected service %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the service could not be opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GATT error %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the stream characteristic is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the stream characteristic cannot notify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the device info characteristic is missing</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::ReplaySource</name>
    <message>
        <source>Node %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Replay of %1 (%n nodes, x%2)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, simulated data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The replay speed must be a positive factor (1 = as recorded).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording holds no samples to replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample %1 belongs to node %2, which the recording does not declare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample %1 (node %2) is out of time order; the recording cannot be replayed.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::SensorSource</name>
    <message>
        <source>discovered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Node %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::SimulatedSuit</name>
    <message numerus="yes">
        <source>Simulated sensor suit (%n nodes, simulated data)</source>
        <translation>
            <numerusform>Simulated sensor suit (%n node, simulated data)</numerusform>
            <numerusform>Simulated sensor suit (%n nodes, simulated data)</numerusform>
        </translation>
    </message>
    <message>
        <source>Sim %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulated suit needs at least one node, a positive sampling rate and a positive time scale.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulated radio needs a packet loss below 100 % and non-negative latency and jitter.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::session::StoredReplay</name>
    <message>
        <source>Cannot replay session %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>session %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot replay session %1: node %2 sits on &apos;%3&apos;, a segment this program does not know.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 holds no raw samples to replay (it was recorded before recordings kept them, or nothing was committed).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::AngleChart</name>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left elbow flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right elbow flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left wrist flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right wrist flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left knee flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right knee flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left ankle dorsiflexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right ankle dorsiflexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (Table 1 limits dashed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spine flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spine lateral bending (right +)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spine axial rotation (right +)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck lateral bending (right +)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck axial rotation (right +)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder internal rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder internal rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left hip flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left hip abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left hip internal rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right hip flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right hip abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right hip internal rotation</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::MagCalibrationDialog</name>
    <message>
        <source> (simulated node)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate magnetometer: %1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Node: %1%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotate the sensor slowly around all axes, away from metal, until the bar is full; then press Finish.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Try again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Directions covered: %1 % (%2 readings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated. Hard iron: (%1, %2, %3) µT. Field strength: %4 µT. Spread of the field strength: %5 % raw -&gt; %6 % corrected. Directions covered: %7 %. Condition number: %8.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stored and applied to the running session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied to the running session, but it could not be stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::MainWindow</name>
    <message>
        <source>Baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pre-treatment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Post-treatment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New patient...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create a patient record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start recording a session for the selected patient (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop recording and save the session (Ctrl+T)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export session summary (CSV)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the ranges of the selected session to a CSV file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About RehabMotion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient whose session is recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session kind: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The joint angle drawn in the chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint angle:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Largest ranges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions of this patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The skeleton could not be sized for a height of %1 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create or choose a patient before recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor data is arriving; check the sensor source.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated exercise circuit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Free exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session saved (%1 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a session in the list first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export session summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>● REC %1:%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create a patient to record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About RehabMotion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;RehabMotion %1&lt;/h3&gt;&lt;p&gt;Joint range-of-motion measurement with wearable inertial sensors, after Chen et al., &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot; (2015).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Eigen. Not a certified medical device.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SIMULATED DATA: %1. Nothing shown here is a measurement of a patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor source: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Sensors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show or hide the sensor nodes and their calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (interrupted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (recording)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording could not be started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session could not be saved completely: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gyroscope bias of some nodes could not be stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1. Replay it with: rehabmotion --replay-session %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::NodePanel</name>
    <message>
        <source>Sensors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate magnetometer...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Collect magnetometer readings while the selected node is turned in all directions, and fit its hard- and soft-iron correction</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::NodeStatusModel</name>
    <message>
        <source>Node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Packet loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Battery</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>–</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::PatientDialog</name>
    <message>
        <source>New patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. P-2026-0042</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Known</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Body height sets the segment lengths of the skeleton.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
