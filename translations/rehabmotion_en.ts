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
        <source>The recording could not be saved: no patient is selected.</source>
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
        <source>The session could not be saved: %1</source>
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
