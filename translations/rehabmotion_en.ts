<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>main</name>
    <message>
        <source>An operation failed and was abandoned (%1). The workstation keeps running; what is stored is kept.</source>
        <translation type="unfinished"></translation>
    </message>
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
    <message>
        <source>Read and write the settings in this file instead of the default one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the program in this language (en, zh_CN or de) instead of the one in the settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the window on this page.</source>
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
    <message>
        <source>A node blinks for 1 to 30 seconds, not %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>WitMotion sensors have no light to blink; find node %1 by moving it and watching its row.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Node %1 is not connected; it can blink once it streams.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Node %1 has not been found yet.</source>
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
        <source>Simulated sensor suit (%n nodes)</source>
        <translation>
            <numerusform>Simulated sensor suit (%n node)</numerusform>
            <numerusform>Simulated sensor suit (%n nodes)</numerusform>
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
    <message>
        <source>The simulated suit has no node %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A node blinks for 1 to 30 seconds, not %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::motion</name>
    <message>
        <source>the angular rate gyr_%1 = %2 lies outside the sensor&apos;s full scale (+-2000 deg/s = +-34.9 rad/s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the acceleration acc_%1 = %2 lies outside the sensor&apos;s full scale (+-16 g = +-156.9 m/s^2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the magnetic field mag_%1 = %2 lies outside the sensor&apos;s full scale (+-4912 uT).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sampling rate %1 Hz is outside %2-%3 Hz, the rates an inertial node delivers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the time %1 s is not a finite session time (at most %2 s from zero).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the line is longer than %1 bytes; a raw recording&apos;s lines are about 100 bytes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the recording is larger than %1 MiB, the largest this program reads.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The raw recording could not be read to its end (read error after line %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this is not a RehabMotion raw recording: it must start with the line &apos;# rehabmotion-raw 1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a second &apos;# rehabmotion-raw&apos; line.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the version line must read &apos;# rehabmotion-raw 1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw format version %1 is not supported (this program reads version 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a second &apos;# rate_hz&apos; line.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sampling rate must be a positive number: &apos;# rate_hz &lt;R&gt;&apos; (e.g. &apos;# rate_hz 100&apos;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a node line must read &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the node id %1 is not a whole number between 0 and 65535.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown segment %1 (known segments: %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>more than %1 nodes; a suit has at most %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>node %1 is declared twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a phase line must read &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; npose&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; walk&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; functional &lt;segment_name&gt;&apos; or &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; hinge_axis &lt;knee_l|knee_r|elbow_l|elbow_r&gt;&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the phase times %1 and %2 must be numbers in seconds; %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in a phase line, %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the phase ends (%1 s) before it starts (%2 s): t1 must be greater than t0.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown segment %1 in a functional phase (known segments: %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown joint %1 in a hinge_axis phase (known: knee_l, knee_r, elbow_l, elbow_r).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown phase %1; %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this is not a RehabMotion raw recording: the first line must be &apos;# rehabmotion-raw 1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the column line has no &apos;%1&apos; column; it must read &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the column &apos;%1&apos; appears twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>more fields than the %1 columns of the column line.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only %1 fields, %2 columns expected (time_s, node, three gyroscope, three accelerometer and three magnetometer values).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>column %1 holds %2, which is not a finite number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown node %1: every node needs a &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos; line in the header.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time %1 s is earlier than the row before it; rows must be in time order.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>node %1 has two samples at time %2 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time %1 s lies more than 24 hours after the first sample; a recording spans at most a day.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This is not a RehabMotion raw recording: the first line must be &apos;# rehabmotion-raw 1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The header has no &apos;# rate_hz &lt;R&gt;&apos; line giving the sampling rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The header declares no node (&apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording has no column line &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Node %1 (%2) is declared in the header but has no samples.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the phase %1-%2 s lies outside the recording, which runs %3-%4 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a hinge_axis phase for the %1, but no node is declared on that segment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a functional phase for the %1, but no node is declared on that segment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the raw recording &apos;%1&apos; for reading.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the file is %2 MiB, larger than the %3 MiB this program reads.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos; for writing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing the raw recording &apos;%1&apos; failed (disk full?).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the file could not be read to its end (after line %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no column line (e.g. &apos;PacketCounter,Acc_X,...&apos;) was found; is this an MT Manager text export?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the file holds no complete sample.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 line %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the column line has no &apos;%1&apos; column; export the calibrated accelerations (Acc_X/Y/Z, m/s^2) and rates of turn (Gyr_X/Y/Z, rad/s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the column line has no &apos;PacketCounter&apos; column; export it, the import takes the samples&apos; times and dropouts from it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the row has %1 fields, the column line %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the PacketCounter &apos;%1&apos; is not a whole number from 0 to 65535.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the %1 field is empty and no earlier row holds a magnetometer reading to keep.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the %1 field &apos;%2&apos; is not a number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PacketCounter %1 repeats the previous row&apos;s; the file has a duplicated packet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos; for reading.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sensor file was given; map at least one file to a segment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The local field magnitude must be a positive number of microtesla.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Two files are mapped to the %1; map one sensor per segment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file of the %1 states no &apos;// Update Rate&apos;; give the rate (--rate HZ).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The files were recorded at different rates (%1 and %2 Hz); export them at one rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The combined recording is not valid: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::reporting</name>
    <message>
        <source>The session has no frames to write.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session has too many frames for a C3D file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No output file was given.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing &apos;%1&apos; failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Writing &apos;%1&apos; failed: %2 (disk full or no permission?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: the summary contains an unknown angle channel.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::reporting::ReportText</name>
    <message>
        <source>%1 min %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before and after comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SIMULATED DATA</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 (%2) compared with session %3 (%4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This report shows SIMULATED data from the built-in sensor simulator, not measurements of the patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient ID</source>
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
        <source>Sex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudonymised report: the name, date of birth, diagnosis and notes are withheld.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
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
        <source>Duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinician</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sampling rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No stored calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not estimated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 m/s² residual, %2 poses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not fitted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 % spread, %2 % coverage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Posture calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assumed aligned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Node</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gyroscope bias</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accelerometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session has no stored sensor setup.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Maximum (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal range, AAOS (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal range reached (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outside normal (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle was measured in this session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion, before and after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before min (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After min (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reached after (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle was measured in these sessions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle moved in these sessions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not moved in either session (range under %1°): %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal range (AAOS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range reached, before and after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range reached against the normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle curves (dotted lines: markers)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trend of the range over the patient&apos;s sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only one session so far: no trend yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Marker</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No markers were set in this session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Withheld in a pseudonymised report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No notes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor setup and calibration, before (session %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor setup and calibration, after (session %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markers, before (session %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markers, after (session %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinician&apos;s notes, before (session %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinician&apos;s notes, after (session %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor setup and calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinician&apos;s notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1 · Printed %2 · RehabMotion %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion comparison, patient %1, sessions %2 and %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion report, patient %1, session %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: it is a folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: the PDF could not be started.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spine flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spine lateral bending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spine axial rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck lateral bending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck axial rotation</source>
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
        <source>Pelvis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thorax</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Head</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left forearm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right forearm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left thigh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right thigh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shank</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shank</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation type="unfinished"></translation>
    </message>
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
        <source>Complete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not stated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Female</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Male</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diverse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both sides</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder plane of elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder horizontal abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left wrist radial deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left knee varus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left knee internal rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left ankle inversion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder plane of elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder horizontal abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right wrist radial deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right knee varus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right knee internal rotation</source>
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
        <source>Imported recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right ankle inversion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left and right (no affected side recorded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected right side, unaffected left side as the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected left side, unaffected right side as the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, session after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle (affected side)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected min – max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left min – max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference min – max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right min – max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Difference (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left − right (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Of the reference (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left of right (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2° → %3° (%4°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: range %2° (%3° to %4°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; normal %1–%2° (AAOS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; unaffected side %1° after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; unaffected side %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; other side %1° after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; other side %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result: largest changes first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result: affected right side, largest changes first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result: affected left side, largest changes first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result: ranges reached against the normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result: affected right side against the normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result: affected left side against the normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle of the affected side moved (%1° or more) in both sessions; the tables below list every angle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle moved (%1° or more) in both sessions; the tables below list every angle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle of the affected side moved (%1° or more); the tables below list every angle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle moved (%1° or more); the tables below list every angle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not performed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle curves by protocol step (time from the step&apos;s start)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle curves, whole sessions (time from each session&apos;s start)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown status</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::session::AppSettings</name>
    <message>
        <source>a settings file in INI format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>degrees or radians</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cm or ft_in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (Hz)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A4 or Letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true or false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sqlite or postgresql</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a port number from 1 to 65535</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an image file that exists and can be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the clinic server&apos;s host name (PostgreSQL)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the clinic server&apos;s database name (PostgreSQL)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The settings file %1 cannot be read; the defaults are used. Fix or delete the file, or save the settings again in File &gt; Settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The setting %1 in %2 is &apos;%3&apos;, but it must be %4. The default is used until you change it in File &gt; Settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write the settings file %1. Check that its folder exists and that you may write to it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language &apos;%1&apos; is not available; choose one of %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the database file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the clinic server&apos;s host name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the name of the database on the clinic server.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The server port must be from 1 to 65535.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sampling rate must be one of %1 Hz, not %2 Hz.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::session::ReportData</name>
    <message>
        <source>A comparison needs two different sessions; both are session %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions %1 and %2 belong to different patients; a comparison needs two sessions of one patient.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionController</name>
    <message numerus="yes">
        <source>The computer could not keep up with the sensors: %n sample(s) were lost before processing. Close other programs; the recording shows the gap.</source>
        <translation>
            <numerusform>The computer could not keep up with the sensors: %n sample was lost before processing. Close other programs; the recording shows the gap.</numerusform>
            <numerusform>The computer could not keep up with the sensors: %n samples were lost before processing. Close other programs; the recording shows the gap.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionExport</name>
    <message>
        <source>Cannot export session %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export session %1: node %2 sits on &apos;%3&apos;, a segment this program does not know.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 holds no raw samples to export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 holds no joint angles to export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot compute the motion of session %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionImport</name>
    <message>
        <source>No patient has the clinic identifier &apos;%1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot import &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported raw recording %1 (SIMULATED data)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported raw recording %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionPlayback</name>
    <message>
        <source>The recording holds no sensor nodes or no samples; there is nothing to play.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording cannot be played for a subject of %1 m at %2 Hz: the height must lie between 0.5 and 2.5 m and the rate must be positive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Playing the recording was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sample of the recording belongs to one of its nodes; there is nothing to play.</source>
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
    <message>
        <source>stored sample %1 of node %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>its time is not after the sample before it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>it lies more than 24 hours after the node&apos;s first sample.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the session&apos;s %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the session has %1 nodes, more than the %2 of a suit.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::session::StoredResult</name>
    <message>
        <source>Session %1 could not be processed again; its raw samples are kept and it has no summary: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The result of session %1 could not be stored; the session keeps the angles computed while recording: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::storage</name>
    <message>
        <source>Could not read %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not a RehabMotion database (it is not an SQLite file). The file was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not create the backup %1 before updating the database: %2. The database was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not restrict the permissions of the backup %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No database file was given.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a folder, not a database file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not create the folder %1 for the database.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not create the database file %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database file %1 is read-only; RehabMotion needs to write to it (check its permissions, or copy it). It was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No PostgreSQL database name was given.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not restrict the permissions of the new database file %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording stopped: %1 What was recorded until then is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording was stopped before it was finished.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This recording writer has already been started.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording writer is not recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database %1 is in use by another program (another RehabMotion window, or rehabmotion-cli). Close that program and try again; nothing was changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database file %1 is damaged. It was not changed. Restore it from your backup, or give it to your IT support; RehabMotion can start with a new database file meanwhile (Settings, Database).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not a database file, or its beginning is damaged. It was not changed. Choose the right file in Settings (Database), or restore it from your backup.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database file %1 cannot be written (it or its folder is read-only). Nothing was changed; make it writable or choose another file in Settings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The disk holding the database %1 is full. What was stored before is kept; free some space and try again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database %1 could not be written to the disk (it may be full, removed or failing). What was stored before is kept; free some space or check the disk, and try again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open %1: the SQLite driver of Qt is not installed (Debian package libqt6sql6-sqlite).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open %1: the PostgreSQL driver of Qt is not installed (Debian package libqt6sql6-psql).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (SQLite: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open the database %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (Could not %2: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not %1 in the database %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not a RehabMotion database (it holds the data of another program). It was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database %1 was written by a newer version of RehabMotion (schema %2); this version understands up to %3. Update RehabMotion to open it. It was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has an invalid schema version (%2); it may be damaged. It was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::AboutDialog</name>
    <message>
        <source>About RehabMotion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint range of motion with wearable inertial sensors, for physiotherapy.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion is not a certified medical device. Do not base a diagnosis or a treatment decision on its figures alone.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Built with Qt %1, running on Qt %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Licences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Qt: GNU Lesser General Public License v3 (LGPL-3.0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Eigen: Mozilla Public License 2.0 (MPL-2.0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tl::expected: CC0 1.0 (public domain)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Noto Sans CJK (Chinese text in reports): SIL Open Font License 1.1 (OFL-1.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>DejaVu Sans (Latin text in reports): Bitstream Vera licence with public-domain changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data and method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orientation accuracy was validated on BROAD (CC BY 4.0): D. Laidig, M. Caruso, A. Cereatti, T. Seel, &quot;BROAD - A Benchmark for Robust Inertial Orientation Estimation&quot;, Data 6(7):72, 2021, doi:10.3390/data6070072.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The method follows P.-z. Chen, J. Li, M. Luo, N.-h. Zhu, &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot;, International Journal of Computer Games Technology, 2015 (CC BY).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data from the built-in simulated sensor suit is always marked as simulated.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::AngleChannelPicker</name>
    <message>
        <source>Tick the joint angles to draw; several at once</source>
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
    <message>
        <source>Left shoulder elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder plane of elevation (forward +)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shoulder horizontal abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left wrist radial deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left knee varus (secondary)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left knee internal rotation (secondary)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left ankle inversion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder elevation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder plane of elevation (forward +)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shoulder horizontal abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right wrist radial deviation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right knee varus (secondary)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right knee internal rotation (secondary)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right ankle inversion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the paper&apos;s Table 1 activity limits (dashed lines)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The activity limits of Table 1 of the paper the system implements: the range its exercises use, not a normal range of motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target range or normal range, AAOS, shaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>patient&apos;s target range shaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>normal range, AAOS, shaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no published normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not measured (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint angles (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table 1 activity limits (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, </source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::BodyFigure</name>
    <message>
        <source>Select a node in the list, then click the body segment it is strapped to.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pelvis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thorax</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neck</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Head</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left forearm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right forearm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left thigh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right thigh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left shank</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right shank</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::CalibrationWizard</name>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeat this step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep the stored magnetometer calibrations.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2: magnetometers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2: neutral pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wave each sensor slowly in figures of eight, turning it to face every direction, away from metal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stand still: arms at the sides, palms to the thighs, looking forward.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tilt the pelvis forward and back twice, keeping the legs still.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bend the trunk forward and back twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nod the head forward and back twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raise the straight arm forward and lower it, twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bend the elbow and straighten it, twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lift the straight leg forward and lower it, twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bend the knee backwards and straighten it, twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pull the toes up and lower them, twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Get ready...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skipped: the stored magnetometer calibrations stay in use.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep turning the sensors...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Node %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The magnetometer calibration of node %1 is in use but could not be stored: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n sensor(s) calibrated.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Calibration applied to %n node(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Runs every step in turn, each after a short countdown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated patient: performs each step when its countdown ends.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refused or skipped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The live view now uses the calibration. What each sensor got:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press Start when the patient is ready: the steps then follow one another.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Get ready... %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Directions covered: %1 % (the least covered sensor; %2 % needed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording: %1 s left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Good: the %1 turned %2 degrees about one axis.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Good: the %1 turned %2 degrees, mostly about one axis (%3 % of the movement).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Good: the patient stood still (the most any sensor turned was %1 degrees a second).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not accepted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The steps have stopped. Repeat this step to go on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>As strapped (no calibration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neutral pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Direction from the body&apos;s heading; %1 degrees from the neutral pose.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neutral pose and movement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neutral pose and walk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walked %1 m, %2 % of it straight ahead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neutral pose and knee axis from walking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The knee bent %1 degrees; the axis fits within %2 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lower</source>
        <comment>How a body segment&apos;s name is written inside a sentence: &apos;lower&apos; (first letter lowercased, as in English) or &apos;keep&apos; (as the body figure writes it)</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also calibrate from a few steps of walking (the pelvis node may be strapped any way; calibrates the knees)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adds a walk after the neutral pose: the patient walks a few steps straight ahead and stops.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Needs a sensor on the pelvis.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2: a few steps of walking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stay standing until Go, then walk about four steps straight ahead at an ordinary pace, stop, and stand still until the time is up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeat the neutral pose and the walk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Good: the patient walked %1 m, %2 % of it straight ahead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skipped: the stored calibrations stay in use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitted to the sensors&apos; turns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Walk (pelvis and knees)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neutral pose (every sensor)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The steps have stopped. Repeat the neutral pose and the walk to go on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeat the neutral pose, then, when told to go, walk four steps or more straight ahead at an easy pace and stand still again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The walk was too short to measure.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient moved only %1 m forward; at least %2 m are needed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The walk was not straight: %1 % of it went straight ahead, at least %2 % are needed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turned %1 degrees about one axis.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turned %1 degrees, mostly about one axis (%2 % of the movement).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::CapturePage</name>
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
        <source>Res&amp;ume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause the recording: nothing is stored until you resume, and the pause is marked in the session (Ctrl+P)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Marker</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mark this moment in the recording, e.g. the start of a repetition (M)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The joint angle whose value is shown large; it is always drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session kind:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint angle:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markers of this recording:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The skeleton could not be sized for a height of %1 m.</source>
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
        <source>The recording could not be started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session could not be saved completely: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session saved (%1 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gyroscope bias of some nodes could not be stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  Recording paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording paused: nothing is stored until you resume.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  Recording resumed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Marker %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 set.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No marker set: no sensor data has arrived yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nodes: %1 from %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nodes: %1 of %2 streaming, %3 lost; worst packet loss %4 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; lowest battery %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Details per node in the Sensors panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create a patient to record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PAUSED %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>● REC %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the next recording is: baseline, before treatment, after treatment or follow-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated patient reaches:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How much of each exercise&apos;s full range the simulated patient moves through (simulated suit only). Record before treatment at a lower value and after it at a higher one to see a gain in the comparison.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target ranges...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set this patient&apos;s own target range of an angle instead of the normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each angle against its normal range, AAOS, both directions (green band; the patient&apos;s target range where one is set); the bar turns orange outside it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The protocol could not be remembered for this patient: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown kind</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::ComparisonPage</name>
    <message>
        <source>%1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session measured before the treatment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session measured after the treatment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latest pre/post pair</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare the latest pre-treatment session with the latest post-treatment session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before: range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before: min to max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After: range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After: min to max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal range, AAOS (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal reached before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal reached after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before / after / normal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal range (AAOS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · %2 · %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (interrupted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both sessions must belong to the same patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This patient has neither a pre-treatment nor a post-treatment session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This patient has no pre-treatment session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This patient has no post-treatment session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record one (choose the session kind before recording) or pick two sessions above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A comparison needs two sessions of this patient; %1 recorded so far.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a session before and a session after.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose two different sessions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sessions could not be compared: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two sessions have no angle in common.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 angles measured in both sessions. Before: %2. After: %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SIMULATED DATA: both sessions come from the simulated sensor suit. These numbers are not measurements of the patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SIMULATED DATA: the session before comes from the simulated sensor suit; its numbers are not measurements of the patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SIMULATED DATA: the session after comes from the simulated sensor suit; its numbers are not measurements of the patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum moved by %1°, maximum by %2°.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal (AAOS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No angle to draw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The curves could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: these sessions stored no curve, only their ranges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The trend could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: range of motion per session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The range before was under %1°: a percentage of it would mostly measure noise. The change in degrees is shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n interrupted or very short session(s) (under %1 s) left out.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Largest changes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side (right), largest changes first:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side (left), largest changes first:</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Show all angles (%n did not move)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>not performed (%1°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This movement was performed in one of the two sessions only: the sessions are not comparable for this angle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left / right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The side the treatment is for; the other side is the patient&apos;s own reference. Chosen here for this comparison only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>As in the patient record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Neither (left and right side by side)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle (affected side)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected before (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unaffected before (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected after (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unaffected after, reference (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected − unaffected after (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected of reference after (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left before (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right before (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left after (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right after (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left − right after (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left of right after (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No affected side set: left and right side by side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: the unaffected right side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference: the unaffected left side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No motion was measured and moved on both sides.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ranges of motion; motions that moved less than %1° on both sides in both sessions are left out.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Compared by protocol step: %n movement(s), each over its own step in each session. Before: %1. After: %2.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>not performed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The other side could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>By protocol step: each side over the step of its movement, or over the other side&apos;s step when the protocol does not ask for it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whole sessions (not both recorded with a protocol).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion per protocol step, each session over its own step (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion per angle, whole sessions (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion of the angles that moved at least %1°, whole sessions (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, whole sessions (time from each session&apos;s start; not both recorded with a protocol)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, its protocol step (time from the step&apos;s start); not performed before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, its protocol step (time from the step&apos;s start); not performed after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, protocol step %2 before and step %3 after (time from the step&apos;s start)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compared over the whole sessions: the session after was recorded without a protocol, so the steps cannot be paired.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compared over the whole sessions: the session before was recorded without a protocol, so the steps cannot be paired.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the curves of %1...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the trend of %1...</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::ExportDialog</name>
    <message>
        <source>Joint angles (CSV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw sensor recording (CSV, re-importable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skeleton motion (BVH, for Blender)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint centres and angles (C3D)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenSense orientations (.sto)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenSim joint angles (.mot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One column per clinical angle, in degrees, as the angles command writes it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every sample of every node, with the calibration phases: import it again or process it elsewhere.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The skeleton scaled to the patient&apos;s height, with the rotation of every joint per frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint centres in millimetres and the clinical angles as angle points (POINT:ANGLES, degrees), for gait analysis software.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One quaternion column per sensor (pelvis_imu, radius_r_imu, ...) for OpenSense&apos;s IMU inverse kinematics.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The clinical angles under OpenSim coordinate names, in degrees.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudonymise (no name, no date of birth in the file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Format:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export session to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the file to write.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The export failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1 (%2 rows).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 exported to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting... (a long session takes a while; the window stays usable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::ImportDialog</name>
    <message>
        <source>Import recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A raw recording CSV (rehabmotion-raw 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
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
        <source>Imported recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kind:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exercise:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a raw recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw recordings (*.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the raw recording to import.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing was stored. %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stored as session %1: %2 samples, %3 angles.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file holds SIMULATED data; the session says so.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording imported as session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Importing... (a long recording takes a while; the window stays usable)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::KeyboardShortcutsDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shortcut</source>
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
        <source>Samples of further unknown nodes are ignored. Assign the suit&apos;s nodes on the Sensors page.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown node %1 ignored. Assign it to a segment on the Sensors page to use it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinician: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Named in the audit log; taken from the environment variable REHAB_CLINICIAN</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Named in the audit log; change it in File &gt; Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Named in the audit log; the login name, as no clinician is set in File &gt; Settings</source>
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
        <source>Database: %1</source>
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
        <source>&amp;Settings...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language, units, database, sampling rate, clinic and report details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close RehabMotion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Version, licences and the method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export session &amp;data...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the selected session as CSV, raw CSV, BVH, C3D or OpenSim files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a session on the Patients page first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import recording...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import a raw recording CSV as a new session of the patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose or create a patient first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;report...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preview and save the PDF report of the selected session, or of the comparison shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Find, create and edit patients and see their sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assign the sensor nodes to body segments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate, watch and record the patient moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play a recorded session back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare two sessions of the patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source: %1 (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where the sensor samples come from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where patients and sessions are stored; change it in File &gt; Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whether a session is being recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings saved. Restart RehabMotion for the new language, database or sampling rate to take effect.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a session, or show a comparison, to report on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: session of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recovered recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s) ended unexpectedly last time. What was stored is kept: the session is marked as interrupted, with its ranges computed from the stored samples.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n interrupted recording(s) recovered.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Recording in progress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A recording is running. Stop it and save the session before closing RehabMotion?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop and save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Messages...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The status bar&apos;s messages of this run, to read again one that was cut or went by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Messages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before: session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>After: session %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::MessageLogDialog</name>
    <message>
        <source>Messages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The status bar&apos;s messages since the program started, newest first (the last %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Message</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forget the messages listed (they are not stored anywhere)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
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
    <message>
        <source>Signal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not assigned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 dBm</source>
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
    <message>
        <source>Clinic ID is required.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name is required.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of birth cannot be in the future.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of birth cannot be before 1900.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height must be between 0.5 and 2.5 m.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight must be between 2 and 400 kg.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sex is not one of the known values.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side is not one of the known values.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The clinic&apos;s own identifier of the patient; must be unique.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Female</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Male</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diverse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave at &quot;not recorded&quot; when the weight is unknown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit patient %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another patient already has the clinic ID %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Please correct the fields marked in red.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient was not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> ft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height must be between 1 ft 8 in and 8 ft 2 in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height is in centimetres and must be between 50 and 250 cm: for %1 m, type %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height must be between 50 and 250 cm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The date of birth %1 is in the future (today is %2).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::PatientsPage</name>
    <message>
        <source>female</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>male</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>diverse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sex not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>affected side: left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>affected side: right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>affected side: both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>affected side not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Complete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2–%3°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create a patient record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the selected patient&apos;s record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Delete...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected patient with all of their sessions and recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions (double-click to replay; select two to compare)</source>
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
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the selected session back on the Replay page</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare the two selected sessions: the older one is &quot;before&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient list could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patient matches &quot;%1&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patients yet: create one with &quot;New...&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient in the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (clinic ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>born %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>date of birth not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weight %1 kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weight not recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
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
        <source>Session %1 (%2). Double-click to replay it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A patient cannot be deleted while recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1 saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the recording before deleting a patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1 (clinic ID %2) permanently?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This deletes %1 sessions with %2 raw samples in %3 recorded chunks, %4 angle chunks and %5 markers. It cannot be undone.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The audit log records the deletion with the time, your name (%1) and the patient&apos;s internal number %2 only, not the clinic ID. Nothing else of the patient is kept: the database file, its log and its backups are wiped of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient was not deleted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Audit entry: %1 by %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient %1 deleted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select one session to replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select two sessions to compare (Ctrl+click).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height %1 ft %2 in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correct session...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correct the selected session&apos;s kind, exercise and notes (the measurement stays)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete session...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected session with its recording (recorded in the audit log)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session was not changed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session corrected (recorded in the audit log).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the recording before deleting a session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the %1 session of %2 permanently?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its recording, markers and ranges go with it; this cannot be undone. The audit log records the deletion with the time and your name (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session was not deleted: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session of %1 deleted (recorded in the audit log).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type any words (clinic ID, name, diagnosis, notes); the list shows the patients matching all of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown status</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::ProtocolPanel</name>
    <message>
        <source>Upper limb, right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper limb, left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower limb, right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower limb, left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raise the straight arm forwards and up as far as you can, then lower it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raise the straight arm sideways and up as far as you can, then lower it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bend and straighten the elbow as far as you can</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>squat down as far as is comfortable and stand up again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>standing, bend the knee to bring the heel towards the buttock, then straighten it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>move the joint through its whole range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No protocol: the recording asks for no particular movement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>All %n step(s) done: Stop saves the session.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Step %1 of %2: %3 — %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preset...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start from a ready-made list of movements, then tick, untick and reorder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The movements the recording asks for, in this order (ticked ones only). Two sessions recorded with the same protocol are compared movement by movement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the selected movement up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the selected movement down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go back and perform the previous movement again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This movement is done: ask for the next one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record will ask for, in this order: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tick, untick and reorder the movements of the protocol</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::RangeBars</name>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no published normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: patient&apos;s target range %2 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: normal range %2 to %3 (AAOS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::ReplayPage</name>
    <message>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the chosen session back through the pipeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sessions of the current patient, newest first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SIMULATED DATA</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session was recorded from the simulated sensor suit, not from a patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angles shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markers (click to jump)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Markers set while recording; click one to go to its time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play or pause the replay (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed relative to the recorded pace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag to move through the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a session of the current patient and press Open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2 s%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing session %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1 could not be replayed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session %1: %2 s, %3 nodes, subject %4 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording resumed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Protocol steps (click to jump)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording protocol&apos;s steps and when each was performed; click one to go to its start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not performed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  %2 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Between protocol steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::ReportDialog</name>
    <message>
        <source>A4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report could not be made: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no report to save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report saved to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save report as PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report: comparison of sessions %1 and %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report: session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pseudonymise (no name, date of birth or notes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P&amp;aper:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save as PDF...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::SensorSetupPage</name>
    <message>
        <source>Full body (15 nodes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left leg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both legs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use preset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assign the nodes to the preset&apos;s segments (then Apply setup).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Identify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the selected node blink so that you can find it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply setup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use this setup for the live view and remember it for the current patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer and posture calibration, step by step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a node in the list, then click the segment it is strapped to. Grey segments have no node.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not assigned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (simulated suit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n node(s) in use%1.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n node(s) assigned, not applied yet: press Apply setup.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Select a node in the list first, then click its segment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor setup cannot change while recording; stop the recording first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The setup is in use but could not be remembered for the patient: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Sensor setup applied: %n node(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>The patient&apos;s sensor setup could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None of the nodes remembered for this patient is here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select the node to identify in the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is blinking for %2 s (simulated).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is blinking for %2 s.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::SessionDetailsDialog</name>
    <message>
        <source>Correct session of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::SettingsDialog</name>
    <message>
        <source>Encryption (sslmode):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default (prefer)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Over a clinic&apos;s network choose verify-full: the connection is encrypted and the server must prove it is the one named above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CA certificate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The certificate of the authority that signed the server&apos;s certificate (empty: ~/.postgresql/root.crt).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>General</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic and reports</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language of the program. It changes when you restart RehabMotion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Angles in:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Degrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radians (research)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Height in:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Centimetres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feet and inches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default &amp;sampling rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How often each sensor node measures. The simulated suit and the Bluetooth nodes use it from the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A database &amp;file on this computer (SQLite)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The clinic&apos;s database &amp;server (PostgreSQL)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Host:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The server&apos;s name or address, or the folder of its Unix socket.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion never stores a password. The server&apos;s password is read from ~/.pgpass (or the file named by PGPASSFILE); ask your administrator to set it up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opens the database once to check that it can be used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic &amp;name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic &amp;logo:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An image file (PNG, JPEG or SVG) printed at the top of reports.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>B&amp;rowse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clinician:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Your name, printed on reports and written in the audit log.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report &amp;paper size:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Letter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pseudonymise exports by default (replace the patient&apos;s name)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language, the database and the sampling rate change when you restart RehabMotion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RehabMotion databases (*.sqlite);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clinic logo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the database file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the server&apos;s host and the name of the database on it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This database cannot be used: %1 Nothing was changed; correct the location or choose another one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database can be used: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The logo %1 is not an image that can be read. Choose a PNG, JPEG or SVG file, or leave the field empty.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The unit of the live angle readout on the Capture page; curves, tables and reports stay in degrees, as Table 1 gives them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How a patient&apos;s height is shown on the Patients page; it is entered in centimetres.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::SkeletonView</name>
    <message>
        <source>Front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View the subject from the front: abduction and lateral bending read true</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View the subject from their right: flexion and extension read true</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>View the subject from above</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3/4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The default view from the front right, slightly above. Drag with the right mouse button to orbit, scroll to zoom.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::TargetRangeDialog</name>
    <message>
        <source>Patient&apos;s target ranges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the normal range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target minimum:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target maximum:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A target replaces the published normal range of this angle for this patient: the curves shade it and the range bars warn outside it. Negative values are the opposite direction (extension, adduction, external rotation, ...).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal range, AAOS: %1° to %2°.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This patient&apos;s target: %1° to %2°.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No target set: the normal range applies.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not set: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target set for %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 uses the normal range again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not changed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rehab::ui::WorkstationContext</name>
    <message>
        <source>Target ranges in the settings file that could not be used (the normal range applies): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient first: a target range belongs to a patient.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
