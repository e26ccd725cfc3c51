<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>main</name>
    <message>
        <source>An operation failed and was abandoned (%1). The workstation keeps running; what is stored is kept.</source>
        <translation>Ein Vorgang ist fehlgeschlagen und wurde abgebrochen (%1). Der Arbeitsplatz läuft weiter; Gespeichertes bleibt erhalten.</translation>
    </message>
    <message>
        <source>RehabMotion workstation: joint range of motion with wearable inertial sensors.</source>
        <translation>RehabMotion-Arbeitsplatz: Gelenkbeweglichkeit mit tragbaren Inertialsensoren.</translation>
    </message>
    <message>
        <source>Use this SQLite database file instead of the default.</source>
        <translation>Diese SQLite-Datenbankdatei statt der voreingestellten verwenden.</translation>
    </message>
    <message>
        <source>Save a screenshot of the window to this PNG file and quit.</source>
        <translation>Ein Bildschirmfoto des Fensters in dieser PNG-Datei speichern und beenden.</translation>
    </message>
    <message>
        <source>How long to run before taking the screenshot.</source>
        <translation>Wie lange vor dem Bildschirmfoto gewartet wird.</translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation>RehabMotion</translation>
    </message>
    <message>
        <source>--speed needs a factor above 0 and at most 1000, not &apos;%1&apos;.</source>
        <translation>--speed braucht einen Faktor über 0 und höchstens 1000, nicht „%1“.</translation>
    </message>
    <message>
        <source>Cannot replay %1: %2</source>
        <translation>%1 kann nicht abgespielt werden: %2</translation>
    </message>
    <message>
        <source>Unknown --source &apos;%1&apos;: use sim or ble (or --replay FILE).</source>
        <translation>Unbekannte --source „%1“: sim oder ble verwenden (oder --replay DATEI).</translation>
    </message>
    <message>
        <source>Where the samples come from: sim (the simulated suit, the default) or ble (Bluetooth LE: RehabMotion nodes and WitMotion sensors).</source>
        <translation>Woher die Messwerte kommen: sim (der simulierte Anzug, Standard) oder ble (Bluetooth LE: RehabMotion-Knoten und WitMotion-Sensoren).</translation>
    </message>
    <message>
        <source>Replay this raw recording (docs/formats.md) instead of a live source.</source>
        <translation>Diese Rohaufzeichnung (docs/formats.md) statt einer Live-Quelle abspielen.</translation>
    </message>
    <message>
        <source>Replay speed factor (with --replay); 1 is real time.</source>
        <translation>Abspielgeschwindigkeit (mit --replay); 1 ist Echtzeit.</translation>
    </message>
    <message>
        <source>Replay the stored session with this id (the sessions table&apos;s key) from the database instead of a live source.</source>
        <translation>Die gespeicherte Sitzung mit dieser ID (dem Schlüssel der Tabelle sessions) aus der Datenbank wiedergeben statt einer Live-Quelle.</translation>
    </message>
    <message>
        <source>Read and write the settings in this file instead of the default one.</source>
        <translation>Die Einstellungen in dieser Datei statt der Standarddatei lesen und schreiben.</translation>
    </message>
    <message>
        <source>Show the program in this language (en, zh_CN or de) instead of the one in the settings.</source>
        <translation>Das Programm in dieser Sprache (en, zh_CN oder de) statt der in den Einstellungen anzeigen.</translation>
    </message>
    <message>
        <source>Open the window on this page.</source>
        <translation>Das Fenster auf dieser Seite öffnen.</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::BleSource</name>
    <message numerus="yes">
        <source>Bluetooth LE nodes (%n connected)</source>
        <translation>
            <numerusform>Bluetooth-LE-Knoten (%n verbunden)</numerusform>
            <numerusform>Bluetooth-LE-Knoten (%n verbunden)</numerusform>
        </translation>
    </message>
    <message>
        <source>Bluetooth nodes sample at 50, 100 or 200 Hz, not %1 Hz.</source>
        <translation>Bluetooth-Knoten tasten mit 50, 100 oder 200 Hz ab, nicht mit %1 Hz.</translation>
    </message>
    <message>
        <source>Bluetooth is switched off. Switch it on to use the sensor nodes; the simulated suit and replay work without it.</source>
        <translation>Bluetooth ist ausgeschaltet. Schalten Sie es ein, um die Sensorknoten zu nutzen; der simulierte Anzug und die Wiedergabe funktionieren ohne.</translation>
    </message>
    <message>
        <source>No Bluetooth adapter was found (%1). Plug in or enable a Bluetooth LE adapter to use the sensor nodes; the simulated suit and replay work without one.</source>
        <translation>Es wurde kein Bluetooth-Adapter gefunden (%1). Schließen Sie einen Bluetooth-LE-Adapter an oder aktivieren Sie ihn, um die Sensorknoten zu nutzen; der simulierte Anzug und die Wiedergabe funktionieren ohne.</translation>
    </message>
    <message>
        <source>This program may not use Bluetooth. Allow it in the system&apos;s privacy settings.</source>
        <translation>Dieses Programm darf Bluetooth nicht verwenden. Erlauben Sie es in den Datenschutzeinstellungen des Systems.</translation>
    </message>
    <message>
        <source>The Bluetooth scan failed: %1</source>
        <translation>Die Bluetooth-Suche ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>No sensor nodes were found. Switch the nodes on, keep them within a few metres, and start again.</source>
        <translation>Es wurden keine Sensorknoten gefunden. Schalten Sie die Knoten ein, halten Sie sie in wenigen Metern Entfernung und starten Sie erneut.</translation>
    </message>
    <message>
        <source>%1 sent unusable device information (%2); its samples are ignored.</source>
        <translation>%1 hat unbrauchbare Geräteinformationen gesendet (%2); seine Messwerte werden ignoriert.</translation>
    </message>
    <message>
        <source>A node blinks for 1 to 30 seconds, not %1.</source>
        <translation>Ein Knoten blinkt 1 bis 30 Sekunden, nicht %1.</translation>
    </message>
    <message>
        <source>WitMotion sensors have no light to blink; find node %1 by moving it and watching its row.</source>
        <translation>WitMotion-Sensoren haben kein Licht zum Blinken; finden Sie Knoten %1, indem Sie ihn bewegen und seine Zeile beobachten.</translation>
    </message>
    <message>
        <source>Node %1 is not connected; it can blink once it streams.</source>
        <translation>Knoten %1 ist nicht verbunden; er kann blinken, sobald er Daten sendet.</translation>
    </message>
    <message>
        <source>Node %1 has not been found yet.</source>
        <translation>Knoten %1 wurde noch nicht gefunden.</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::NodeConnection</name>
    <message>
        <source>no data for %1 ms</source>
        <translation>seit %1 ms keine Daten</translation>
    </message>
    <message>
        <source>connecting took longer than %1 s</source>
        <translation>der Verbindungsaufbau dauerte länger als %1 s</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::QtNodeLink</name>
    <message>
        <source>the device disconnected</source>
        <translation>das Gerät hat die Verbindung getrennt</translation>
    </message>
    <message>
        <source>the device does not offer the expected service %1</source>
        <translation>das Gerät bietet den erwarteten Dienst %1 nicht an</translation>
    </message>
    <message>
        <source>the service could not be opened</source>
        <translation>der Dienst konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <source>GATT error %1</source>
        <translation>GATT-Fehler %1</translation>
    </message>
    <message>
        <source>the stream characteristic is missing</source>
        <translation>die Stream-Charakteristik fehlt</translation>
    </message>
    <message>
        <source>the stream characteristic cannot notify</source>
        <translation>die Stream-Charakteristik kann nicht benachrichtigen</translation>
    </message>
    <message>
        <source>the device info characteristic is missing</source>
        <translation>die Geräteinformations-Charakteristik fehlt</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::ReplaySource</name>
    <message>
        <source>Node %1 (%2)</source>
        <translation>Knoten %1 (%2)</translation>
    </message>
    <message numerus="yes">
        <source>Replay of %1 (%n nodes, x%2)</source>
        <translation>
            <numerusform>Wiedergabe von %1 (%n Knoten, x%2)</numerusform>
            <numerusform>Wiedergabe von %1 (%n Knoten, x%2)</numerusform>
        </translation>
    </message>
    <message>
        <source>a recording</source>
        <translation>einer Aufzeichnung</translation>
    </message>
    <message>
        <source>, simulated data</source>
        <translation>, simulierte Daten</translation>
    </message>
    <message>
        <source>The replay speed must be a positive factor (1 = as recorded).</source>
        <translation>Die Wiedergabegeschwindigkeit muss ein positiver Faktor sein (1 = wie aufgezeichnet).</translation>
    </message>
    <message>
        <source>The recording holds no samples to replay.</source>
        <translation>Die Aufzeichnung enthält keine Messwerte zum Abspielen.</translation>
    </message>
    <message>
        <source>Sample %1 belongs to node %2, which the recording does not declare.</source>
        <translation>Messwert %1 gehört zu Knoten %2, den die Aufzeichnung nicht angibt.</translation>
    </message>
    <message>
        <source>Sample %1 (node %2) is out of time order; the recording cannot be replayed.</source>
        <translation>Messwert %1 (Knoten %2) ist zeitlich nicht in Reihenfolge; die Aufzeichnung kann nicht abgespielt werden.</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::SensorSource</name>
    <message>
        <source>discovered</source>
        <translation>gefunden</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbindet</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>überträgt</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>verloren</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>verbindet erneut</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <source>Node %1 (%2)</source>
        <translation>Knoten %1 (%2)</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::SimulatedSuit</name>
    <message numerus="yes">
        <source>Simulated sensor suit (%n nodes)</source>
        <translation>
            <numerusform>Simulierter Sensoranzug (%n Knoten)</numerusform>
            <numerusform>Simulierter Sensoranzug (%n Knoten)</numerusform>
        </translation>
    </message>
    <message>
        <source>Sim %1 (%2)</source>
        <translation>Sim %1 (%2)</translation>
    </message>
    <message>
        <source>The simulated suit needs at least one node, a positive sampling rate and a positive time scale.</source>
        <translation>Der simulierte Anzug braucht mindestens einen Knoten, eine positive Abtastrate und einen positiven Zeitfaktor.</translation>
    </message>
    <message>
        <source>The simulated radio needs a packet loss below 100 % and non-negative latency and jitter.</source>
        <translation>Der simulierte Funk braucht einen Paketverlust unter 100 % und nicht negative Latenz und Jitter.</translation>
    </message>
    <message>
        <source>The simulated suit has no node %1.</source>
        <translation>Der simulierte Anzug hat keinen Knoten %1.</translation>
    </message>
    <message>
        <source>A node blinks for 1 to 30 seconds, not %1.</source>
        <translation>Ein Knoten blinkt 1 bis 30 Sekunden, nicht %1.</translation>
    </message>
</context>
<context>
    <name>rehab::motion</name>
    <message>
        <source>the angular rate gyr_%1 = %2 lies outside the sensor&apos;s full scale (+-2000 deg/s = +-34.9 rad/s).</source>
        <translation>die Drehrate gyr_%1 = %2 liegt außerhalb des Messbereichs des Sensors (+-2000 °/s = +-34,9 rad/s).</translation>
    </message>
    <message>
        <source>the acceleration acc_%1 = %2 lies outside the sensor&apos;s full scale (+-16 g = +-156.9 m/s^2).</source>
        <translation>die Beschleunigung acc_%1 = %2 liegt außerhalb des Messbereichs des Sensors (+-16 g = +-156,9 m/s^2).</translation>
    </message>
    <message>
        <source>the magnetic field mag_%1 = %2 lies outside the sensor&apos;s full scale (+-4912 uT).</source>
        <translation>das Magnetfeld mag_%1 = %2 liegt außerhalb des Messbereichs des Sensors (+-4912 µT).</translation>
    </message>
    <message>
        <source>the sampling rate %1 Hz is outside %2-%3 Hz, the rates an inertial node delivers.</source>
        <translation>die Abtastrate %1 Hz liegt außerhalb von %2-%3 Hz, den Raten, die ein Inertialsensor liefert.</translation>
    </message>
    <message>
        <source>the time %1 s is not a finite session time (at most %2 s from zero).</source>
        <translation>die Zeit %1 s ist keine endliche Sitzungszeit (höchstens %2 s von null entfernt).</translation>
    </message>
    <message>
        <source>Line %1: %2</source>
        <translation>Zeile %1: %2</translation>
    </message>
    <message>
        <source>the line is longer than %1 bytes; a raw recording&apos;s lines are about 100 bytes.</source>
        <translation>die Zeile ist länger als %1 Byte; die Zeilen einer Rohaufnahme sind etwa 100 Byte lang.</translation>
    </message>
    <message>
        <source>the recording is larger than %1 MiB, the largest this program reads.</source>
        <translation>die Aufnahme ist größer als %1 MiB, das Größte, was dieses Programm liest.</translation>
    </message>
    <message>
        <source>The raw recording could not be read to its end (read error after line %1).</source>
        <translation>Die Rohaufnahme konnte nicht bis zum Ende gelesen werden (Lesefehler nach Zeile %1).</translation>
    </message>
    <message>
        <source>this is not a RehabMotion raw recording: it must start with the line &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>dies ist keine RehabMotion-Rohaufnahme: sie muss mit der Zeile &apos;# rehabmotion-raw 1&apos; beginnen.</translation>
    </message>
    <message>
        <source>a second &apos;# rehabmotion-raw&apos; line.</source>
        <translation>eine zweite Zeile &apos;# rehabmotion-raw&apos;.</translation>
    </message>
    <message>
        <source>the version line must read &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>die Versionszeile muss &apos;# rehabmotion-raw 1&apos; lauten.</translation>
    </message>
    <message>
        <source>raw format version %1 is not supported (this program reads version 1).</source>
        <translation>die Rohformat-Version %1 wird nicht unterstützt (dieses Programm liest Version 1).</translation>
    </message>
    <message>
        <source>a second &apos;# rate_hz&apos; line.</source>
        <translation>eine zweite Zeile &apos;# rate_hz&apos;.</translation>
    </message>
    <message>
        <source>the sampling rate must be a positive number: &apos;# rate_hz &lt;R&gt;&apos; (e.g. &apos;# rate_hz 100&apos;).</source>
        <translation>die Abtastrate muss eine positive Zahl sein: &apos;# rate_hz &lt;R&gt;&apos; (z. B. &apos;# rate_hz 100&apos;).</translation>
    </message>
    <message>
        <source>a node line must read &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;.</source>
        <translation>eine Knotenzeile muss &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos; lauten.</translation>
    </message>
    <message>
        <source>the node id %1 is not a whole number between 0 and 65535.</source>
        <translation>die Knoten-ID %1 ist keine ganze Zahl zwischen 0 und 65535.</translation>
    </message>
    <message>
        <source>unknown segment %1 (known segments: %2).</source>
        <translation>unbekanntes Segment %1 (bekannte Segmente: %2).</translation>
    </message>
    <message>
        <source>more than %1 nodes; a suit has at most %1.</source>
        <translation>mehr als %1 Knoten; ein Anzug hat höchstens %1.</translation>
    </message>
    <message>
        <source>node %1 is declared twice.</source>
        <translation>Knoten %1 ist doppelt angegeben.</translation>
    </message>
    <message>
        <source>a phase line must read &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; npose&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; walk&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; functional &lt;segment_name&gt;&apos; or &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; hinge_axis &lt;knee_l|knee_r|elbow_l|elbow_r&gt;&apos;.</source>
        <translation>eine Phasenzeile muss &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; npose&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; walk&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; functional &lt;segment_name&gt;&apos; oder &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; hinge_axis &lt;knee_l|knee_r|elbow_l|elbow_r&gt;&apos; lauten.</translation>
    </message>
    <message>
        <source>the phase times %1 and %2 must be numbers in seconds; %3</source>
        <translation>die Phasenzeiten %1 und %2 müssen Zahlen in Sekunden sein; %3</translation>
    </message>
    <message>
        <source>in a phase line, %1</source>
        <translation>in einer Phasenzeile: %1</translation>
    </message>
    <message>
        <source>the phase ends (%1 s) before it starts (%2 s): t1 must be greater than t0.</source>
        <translation>die Phase endet (%1 s), bevor sie beginnt (%2 s): t1 muss größer als t0 sein.</translation>
    </message>
    <message>
        <source>unknown segment %1 in a functional phase (known segments: %2).</source>
        <translation>unbekanntes Segment %1 in einer Funktionsphase (bekannte Segmente: %2).</translation>
    </message>
    <message>
        <source>unknown joint %1 in a hinge_axis phase (known: knee_l, knee_r, elbow_l, elbow_r).</source>
        <translation>unbekanntes Gelenk %1 in einer hinge_axis-Phase (bekannt: knee_l, knee_r, elbow_l, elbow_r).</translation>
    </message>
    <message>
        <source>unknown phase %1; %2</source>
        <translation>unbekannte Phase %1; %2</translation>
    </message>
    <message>
        <source>this is not a RehabMotion raw recording: the first line must be &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>dies ist keine RehabMotion-Rohaufnahme: die erste Zeile muss &apos;# rehabmotion-raw 1&apos; lauten.</translation>
    </message>
    <message>
        <source>the column line has no &apos;%1&apos; column; it must read &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;.</source>
        <translation>der Spaltenzeile fehlt die Spalte &apos;%1&apos;; sie muss &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos; lauten.</translation>
    </message>
    <message>
        <source>the column &apos;%1&apos; appears twice.</source>
        <translation>die Spalte &apos;%1&apos; kommt zweimal vor.</translation>
    </message>
    <message>
        <source>more fields than the %1 columns of the column line.</source>
        <translation>mehr Felder als die %1 Spalten der Spaltenzeile.</translation>
    </message>
    <message>
        <source>only %1 fields, %2 columns expected (time_s, node, three gyroscope, three accelerometer and three magnetometer values).</source>
        <translation>nur %1 Felder, %2 Spalten erwartet (time_s, node, je drei Gyroskop-, Beschleunigungs- und Magnetometerwerte).</translation>
    </message>
    <message>
        <source>column %1 holds %2, which is not a finite number.</source>
        <translation>Spalte %1 enthält %2, was keine endliche Zahl ist.</translation>
    </message>
    <message>
        <source>unknown node %1: every node needs a &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos; line in the header.</source>
        <translation>unbekannter Knoten %1: jeder Knoten braucht im Kopf eine Zeile &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;.</translation>
    </message>
    <message>
        <source>time %1 s is earlier than the row before it; rows must be in time order.</source>
        <translation>die Zeit %1 s liegt vor der Zeile davor; die Zeilen müssen zeitlich geordnet sein.</translation>
    </message>
    <message>
        <source>node %1 has two samples at time %2 s.</source>
        <translation>Knoten %1 hat zwei Messwerte zur Zeit %2 s.</translation>
    </message>
    <message>
        <source>time %1 s lies more than 24 hours after the first sample; a recording spans at most a day.</source>
        <translation>die Zeit %1 s liegt mehr als 24 Stunden nach dem ersten Messwert; eine Aufnahme umfasst höchstens einen Tag.</translation>
    </message>
    <message>
        <source>This is not a RehabMotion raw recording: the first line must be &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>Dies ist keine RehabMotion-Rohaufnahme: die erste Zeile muss &apos;# rehabmotion-raw 1&apos; lauten.</translation>
    </message>
    <message>
        <source>The header has no &apos;# rate_hz &lt;R&gt;&apos; line giving the sampling rate.</source>
        <translation>Dem Kopf fehlt die Zeile &apos;# rate_hz &lt;R&gt;&apos; mit der Abtastrate.</translation>
    </message>
    <message>
        <source>The header declares no node (&apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;).</source>
        <translation>Der Kopf gibt keinen Knoten an (&apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;).</translation>
    </message>
    <message>
        <source>The recording has no column line &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;.</source>
        <translation>Der Aufnahme fehlt die Spaltenzeile &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;.</translation>
    </message>
    <message>
        <source>Node %1 (%2) is declared in the header but has no samples.</source>
        <translation>Knoten %1 (%2) ist im Kopf angegeben, hat aber keine Messwerte.</translation>
    </message>
    <message>
        <source>the phase %1-%2 s lies outside the recording, which runs %3-%4 s.</source>
        <translation>die Phase %1-%2 s liegt außerhalb der Aufnahme, die von %3 bis %4 s reicht.</translation>
    </message>
    <message>
        <source>a hinge_axis phase for the %1, but no node is declared on that segment.</source>
        <translation>eine hinge_axis-Phase für das Segment %1, aber auf diesem Segment ist kein Knoten angegeben.</translation>
    </message>
    <message>
        <source>a functional phase for the %1, but no node is declared on that segment.</source>
        <translation>eine Funktionsphase für das Segment %1, aber auf diesem Segment ist kein Knoten angegeben.</translation>
    </message>
    <message>
        <source>Cannot open the raw recording &apos;%1&apos; for reading.</source>
        <translation>Die Rohaufnahme &apos;%1&apos; kann nicht zum Lesen geöffnet werden.</translation>
    </message>
    <message>
        <source>%1: the file is %2 MiB, larger than the %3 MiB this program reads.</source>
        <translation>%1: die Datei ist %2 MiB groß, größer als die %3 MiB, die dieses Programm liest.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos; for writing.</source>
        <translation>&apos;%1&apos; kann nicht zum Schreiben geöffnet werden.</translation>
    </message>
    <message>
        <source>Writing the raw recording &apos;%1&apos; failed (disk full?).</source>
        <translation>Das Schreiben der Rohaufnahme &apos;%1&apos; ist fehlgeschlagen (Datenträger voll?).</translation>
    </message>
    <message>
        <source>%1: the file could not be read to its end (after line %2).</source>
        <translation>%1: die Datei konnte nicht bis zum Ende gelesen werden (nach Zeile %2).</translation>
    </message>
    <message>
        <source>%1: no column line (e.g. &apos;PacketCounter,Acc_X,...&apos;) was found; is this an MT Manager text export?</source>
        <translation>%1: keine Spaltenzeile (z. B. &apos;PacketCounter,Acc_X,...&apos;) gefunden; ist das ein Textexport aus MT Manager?</translation>
    </message>
    <message>
        <source>%1: the file holds no complete sample.</source>
        <translation>%1: die Datei enthält keinen vollständigen Messwert.</translation>
    </message>
    <message>
        <source>%1 line %2: %3</source>
        <translation>%1 Zeile %2: %3</translation>
    </message>
    <message>
        <source>the column line has no &apos;%1&apos; column; export the calibrated accelerations (Acc_X/Y/Z, m/s^2) and rates of turn (Gyr_X/Y/Z, rad/s).</source>
        <translation>der Spaltenzeile fehlt die Spalte &apos;%1&apos;; exportieren Sie die kalibrierten Beschleunigungen (Acc_X/Y/Z, m/s^2) und Drehraten (Gyr_X/Y/Z, rad/s).</translation>
    </message>
    <message>
        <source>the column line has no &apos;PacketCounter&apos; column; export it, the import takes the samples&apos; times and dropouts from it.</source>
        <translation>der Spaltenzeile fehlt die Spalte &apos;PacketCounter&apos;; exportieren Sie sie, der Import entnimmt ihr die Zeiten der Messwerte und die Aussetzer.</translation>
    </message>
    <message>
        <source>the row has %1 fields, the column line %2.</source>
        <translation>die Zeile hat %1 Felder, die Spaltenzeile %2.</translation>
    </message>
    <message>
        <source>the PacketCounter &apos;%1&apos; is not a whole number from 0 to 65535.</source>
        <translation>der PacketCounter &apos;%1&apos; ist keine ganze Zahl von 0 bis 65535.</translation>
    </message>
    <message>
        <source>the %1 field is empty and no earlier row holds a magnetometer reading to keep.</source>
        <translation>das Feld %1 ist leer, und keine frühere Zeile enthält einen Magnetometerwert, der beibehalten werden könnte.</translation>
    </message>
    <message>
        <source>the %1 field &apos;%2&apos; is not a number.</source>
        <translation>das Feld %1 &apos;%2&apos; ist keine Zahl.</translation>
    </message>
    <message>
        <source>PacketCounter %1 repeats the previous row&apos;s; the file has a duplicated packet.</source>
        <translation>PacketCounter %1 wiederholt den der vorigen Zeile; die Datei enthält ein doppeltes Paket.</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos; for reading.</source>
        <translation>&apos;%1&apos; kann nicht zum Lesen geöffnet werden.</translation>
    </message>
    <message>
        <source>No sensor file was given; map at least one file to a segment.</source>
        <translation>Es wurde keine Sensordatei angegeben; ordnen Sie mindestens eine Datei einem Segment zu.</translation>
    </message>
    <message>
        <source>The local field magnitude must be a positive number of microtesla.</source>
        <translation>Die Stärke des örtlichen Magnetfelds muss eine positive Zahl in Mikrotesla sein.</translation>
    </message>
    <message>
        <source>Two files are mapped to the %1; map one sensor per segment.</source>
        <translation>Dem Segment %1 sind zwei Dateien zugeordnet; ordnen Sie jedem Segment einen Sensor zu.</translation>
    </message>
    <message>
        <source>The file of the %1 states no &apos;// Update Rate&apos;; give the rate (--rate HZ).</source>
        <translation>Die Datei des Segments %1 nennt keine &apos;// Update Rate&apos;; geben Sie die Rate an (--rate HZ).</translation>
    </message>
    <message>
        <source>The files were recorded at different rates (%1 and %2 Hz); export them at one rate.</source>
        <translation>Die Dateien wurden mit verschiedenen Raten aufgenommen (%1 und %2 Hz); exportieren Sie sie mit einer Rate.</translation>
    </message>
    <message>
        <source>The combined recording is not valid: %1</source>
        <translation>Die zusammengeführte Aufnahme ist ungültig: %1</translation>
    </message>
</context>
<context>
    <name>rehab::reporting</name>
    <message>
        <source>The session has no frames to write.</source>
        <translation>Die Sitzung hat keine Bilder, die geschrieben werden könnten.</translation>
    </message>
    <message>
        <source>The session has too many frames for a C3D file.</source>
        <translation>Die Sitzung hat zu viele Bilder für eine C3D-Datei.</translation>
    </message>
    <message>
        <source>No output file was given.</source>
        <translation>Es wurde keine Ausgabedatei angegeben.</translation>
    </message>
    <message>
        <source>Cannot write &apos;%1&apos;: %2</source>
        <translation>&apos;%1&apos; kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Writing &apos;%1&apos; failed: %2</source>
        <translation>Das Schreiben von &apos;%1&apos; ist fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>Writing &apos;%1&apos; failed: %2 (disk full or no permission?)</source>
        <translation>Das Schreiben von &apos;%1&apos; ist fehlgeschlagen: %2 (Datenträger voll oder keine Berechtigung?)</translation>
    </message>
    <message>
        <source>Could not write %1: the summary contains an unknown angle channel.</source>
        <translation>%1 konnte nicht geschrieben werden: die Zusammenfassung enthält einen unbekannten Winkelkanal.</translation>
    </message>
</context>
<context>
    <name>rehab::reporting::ReportText</name>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>Before and after comparison</source>
        <translation>Vorher-Nachher-Vergleich</translation>
    </message>
    <message>
        <source>Range of motion report</source>
        <translation>Bericht zum Bewegungsumfang</translation>
    </message>
    <message>
        <source>SIMULATED DATA</source>
        <translation>SIMULIERTE DATEN</translation>
    </message>
    <message>
        <source>Session %1 (%2) compared with session %3 (%4)</source>
        <translation>Sitzung %1 (%2) im Vergleich mit Sitzung %3 (%4)</translation>
    </message>
    <message>
        <source>Session %1 of %2</source>
        <translation>Sitzung %1 vom %2</translation>
    </message>
    <message>
        <source>This report shows SIMULATED data from the built-in sensor simulator, not measurements of the patient.</source>
        <translation>Dieser Bericht zeigt SIMULIERTE Daten des eingebauten Sensorsimulators, keine Messungen am Patienten.</translation>
    </message>
    <message>
        <source>Patient ID</source>
        <translation>Patienten-ID</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>Geburtsdatum</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Geschlecht</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Körpergröße</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>Betroffene Seite</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>Diagnose</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Pseudonymised report: the name, date of birth, diagnosis and notes are withheld.</source>
        <translation>Pseudonymisierter Bericht: Name, Geburtsdatum, Diagnose und Notizen sind ausgelassen.</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Clinician</source>
        <translation>Therapeut</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Sensor source</source>
        <translation>Sensorquelle</translation>
    </message>
    <message>
        <source>Sampling rate</source>
        <translation>Abtastrate</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>Vorher</translation>
    </message>
    <message>
        <source>After</source>
        <translation>Nachher</translation>
    </message>
    <message>
        <source>No stored calibration</source>
        <translation>Keine gespeicherte Kalibrierung</translation>
    </message>
    <message>
        <source>%1 °/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>not estimated</source>
        <translation>nicht geschätzt</translation>
    </message>
    <message>
        <source>%1 m/s² residual, %2 poses</source>
        <translation>%1 m/s² Restfehler, %2 Lagen</translation>
    </message>
    <message>
        <source>not fitted</source>
        <translation>nicht angepasst</translation>
    </message>
    <message>
        <source>%1 % spread, %2 % coverage</source>
        <translation>%1 % Streuung, %2 % Abdeckung</translation>
    </message>
    <message>
        <source>Posture calibrated</source>
        <translation>Haltung kalibriert</translation>
    </message>
    <message>
        <source>Assumed aligned</source>
        <translation>Als ausgerichtet angenommen</translation>
    </message>
    <message>
        <source>Node</source>
        <translation>Knoten</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation>Befestigung</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>Kalibriert</translation>
    </message>
    <message>
        <source>Gyroscope bias</source>
        <translation>Gyroskop-Nullpunkt</translation>
    </message>
    <message>
        <source>Accelerometer</source>
        <translation>Beschleunigungssensor</translation>
    </message>
    <message>
        <source>Magnetometer</source>
        <translation>Magnetometer</translation>
    </message>
    <message>
        <source>The session has no stored sensor setup.</source>
        <translation>Für diese Sitzung ist keine Sensoranordnung gespeichert.</translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation>Bewegungsumfang</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>Minimum (°)</source>
        <translation>Minimum (°)</translation>
    </message>
    <message>
        <source>Maximum (°)</source>
        <translation>Maximum (°)</translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation>Umfang (°)</translation>
    </message>
    <message>
        <source>Normal range, AAOS (°)</source>
        <translation>Normbereich, AAOS (°)</translation>
    </message>
    <message>
        <source>Normal range reached (%)</source>
        <translation>Erreichter Normbereich (%)</translation>
    </message>
    <message>
        <source>Outside normal (s)</source>
        <translation>Außerhalb der Norm (s)</translation>
    </message>
    <message>
        <source>No angle was measured in this session.</source>
        <translation>In dieser Sitzung wurde kein Winkel gemessen.</translation>
    </message>
    <message>
        <source>Range of motion, before and after</source>
        <translation>Bewegungsumfang, vorher und nachher</translation>
    </message>
    <message>
        <source>Before min (°)</source>
        <translation>Vorher Min. (°)</translation>
    </message>
    <message>
        <source>Before max (°)</source>
        <translation>Vorher Max. (°)</translation>
    </message>
    <message>
        <source>Before range (°)</source>
        <translation>Vorher Umfang (°)</translation>
    </message>
    <message>
        <source>After min (°)</source>
        <translation>Nachher Min. (°)</translation>
    </message>
    <message>
        <source>After max (°)</source>
        <translation>Nachher Max. (°)</translation>
    </message>
    <message>
        <source>After range (°)</source>
        <translation>Nachher Umfang (°)</translation>
    </message>
    <message>
        <source>Change (°)</source>
        <translation>Änderung (°)</translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation>Änderung (%)</translation>
    </message>
    <message>
        <source>Reached after (%)</source>
        <translation>Nachher erreicht (%)</translation>
    </message>
    <message>
        <source>No angle was measured in these sessions.</source>
        <translation>In diesen Sitzungen wurde kein Winkel gemessen.</translation>
    </message>
    <message>
        <source>No angle moved in these sessions.</source>
        <translation>In diesen Sitzungen hat sich kein Winkel bewegt.</translation>
    </message>
    <message>
        <source>Not moved in either session (range under %1°): %2.</source>
        <translation>In keiner der beiden Sitzungen bewegt (Bewegungsumfang unter %1°): %2.</translation>
    </message>
    <message>
        <source>Normal range (AAOS)</source>
        <translation>Normbereich (AAOS)</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>Erreichter Umfang</translation>
    </message>
    <message>
        <source>Range reached, before and after</source>
        <translation>Erreichter Umfang, vorher und nachher</translation>
    </message>
    <message>
        <source>Range reached against the normal range</source>
        <translation>Erreichter Umfang im Vergleich zum Normbereich</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>Normal limits</source>
        <translation>Normgrenzen</translation>
    </message>
    <message>
        <source>Angle curves (dotted lines: markers)</source>
        <translation>Winkelverläufe (gepunktete Linien: Marker)</translation>
    </message>
    <message>
        <source>Trend of the range over the patient&apos;s sessions</source>
        <translation>Verlauf des Umfangs über die Sitzungen des Patienten</translation>
    </message>
    <message>
        <source>Only one session so far: no trend yet.</source>
        <translation>Bisher nur eine Sitzung: noch kein Verlauf.</translation>
    </message>
    <message>
        <source>Marker</source>
        <translation>Marker</translation>
    </message>
    <message>
        <source>No markers were set in this session.</source>
        <translation>In dieser Sitzung wurden keine Marker gesetzt.</translation>
    </message>
    <message>
        <source>Withheld in a pseudonymised report.</source>
        <translation>In einem pseudonymisierten Bericht ausgelassen.</translation>
    </message>
    <message>
        <source>No notes.</source>
        <translation>Keine Notizen.</translation>
    </message>
    <message>
        <source>Sensor setup and calibration, before (session %1)</source>
        <translation>Sensoranordnung und Kalibrierung, vorher (Sitzung %1)</translation>
    </message>
    <message>
        <source>Sensor setup and calibration, after (session %1)</source>
        <translation>Sensoranordnung und Kalibrierung, nachher (Sitzung %1)</translation>
    </message>
    <message>
        <source>Markers, before (session %1)</source>
        <translation>Marker, vorher (Sitzung %1)</translation>
    </message>
    <message>
        <source>Markers, after (session %1)</source>
        <translation>Marker, nachher (Sitzung %1)</translation>
    </message>
    <message>
        <source>Clinician&apos;s notes, before (session %1)</source>
        <translation>Notizen des Therapeuten, vorher (Sitzung %1)</translation>
    </message>
    <message>
        <source>Clinician&apos;s notes, after (session %1)</source>
        <translation>Notizen des Therapeuten, nachher (Sitzung %1)</translation>
    </message>
    <message>
        <source>Sensor setup and calibration</source>
        <translation>Sensoranordnung und Kalibrierung</translation>
    </message>
    <message>
        <source>Markers</source>
        <translation>Marker</translation>
    </message>
    <message>
        <source>Clinician&apos;s notes</source>
        <translation>Notizen des Therapeuten</translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation>RehabMotion</translation>
    </message>
    <message>
        <source>Patient %1 · Printed %2 · RehabMotion %3</source>
        <translation>Patient %1 · Gedruckt %2 · RehabMotion %3</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>RehabMotion comparison, patient %1, sessions %2 and %3</source>
        <translation>RehabMotion-Vergleich, Patient %1, Sitzungen %2 und %3</translation>
    </message>
    <message>
        <source>RehabMotion report, patient %1, session %2</source>
        <translation>RehabMotion-Bericht, Patient %1, Sitzung %2</translation>
    </message>
    <message>
        <source>Could not write %1: it is a folder.</source>
        <translation>%1 konnte nicht geschrieben werden: Es ist ein Ordner.</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Could not write %1: the PDF could not be started.</source>
        <translation>%1 konnte nicht geschrieben werden: Das PDF konnte nicht begonnen werden.</translation>
    </message>
    <message>
        <source>Spine flexion</source>
        <translation>Wirbelsäule Flexion</translation>
    </message>
    <message>
        <source>Spine lateral bending</source>
        <translation>Wirbelsäule Seitneigung</translation>
    </message>
    <message>
        <source>Spine axial rotation</source>
        <translation>Wirbelsäule Rotation</translation>
    </message>
    <message>
        <source>Neck flexion</source>
        <translation>Hals Flexion</translation>
    </message>
    <message>
        <source>Neck lateral bending</source>
        <translation>Hals Seitneigung</translation>
    </message>
    <message>
        <source>Neck axial rotation</source>
        <translation>Hals Rotation</translation>
    </message>
    <message>
        <source>Left shoulder flexion</source>
        <translation>Linke Schulter Flexion</translation>
    </message>
    <message>
        <source>Left shoulder abduction</source>
        <translation>Linke Schulter Abduktion</translation>
    </message>
    <message>
        <source>Left shoulder internal rotation</source>
        <translation>Linke Schulter Innenrotation</translation>
    </message>
    <message>
        <source>Right shoulder flexion</source>
        <translation>Rechte Schulter Flexion</translation>
    </message>
    <message>
        <source>Right shoulder abduction</source>
        <translation>Rechte Schulter Abduktion</translation>
    </message>
    <message>
        <source>Right shoulder internal rotation</source>
        <translation>Rechte Schulter Innenrotation</translation>
    </message>
    <message>
        <source>Left elbow flexion</source>
        <translation>Linker Ellenbogen Flexion</translation>
    </message>
    <message>
        <source>Right elbow flexion</source>
        <translation>Rechter Ellenbogen Flexion</translation>
    </message>
    <message>
        <source>Left wrist flexion</source>
        <translation>Linkes Handgelenk Flexion</translation>
    </message>
    <message>
        <source>Right wrist flexion</source>
        <translation>Rechtes Handgelenk Flexion</translation>
    </message>
    <message>
        <source>Left hip flexion</source>
        <translation>Linke Hüfte Flexion</translation>
    </message>
    <message>
        <source>Left hip abduction</source>
        <translation>Linke Hüfte Abduktion</translation>
    </message>
    <message>
        <source>Left hip internal rotation</source>
        <translation>Linke Hüfte Innenrotation</translation>
    </message>
    <message>
        <source>Right hip flexion</source>
        <translation>Rechte Hüfte Flexion</translation>
    </message>
    <message>
        <source>Right hip abduction</source>
        <translation>Rechte Hüfte Abduktion</translation>
    </message>
    <message>
        <source>Right hip internal rotation</source>
        <translation>Rechte Hüfte Innenrotation</translation>
    </message>
    <message>
        <source>Left knee flexion</source>
        <translation>Linkes Knie Flexion</translation>
    </message>
    <message>
        <source>Right knee flexion</source>
        <translation>Rechtes Knie Flexion</translation>
    </message>
    <message>
        <source>Left ankle dorsiflexion</source>
        <translation>Linkes Sprunggelenk Dorsalextension</translation>
    </message>
    <message>
        <source>Right ankle dorsiflexion</source>
        <translation>Rechtes Sprunggelenk Dorsalextension</translation>
    </message>
    <message>
        <source>Pelvis</source>
        <translation>Becken</translation>
    </message>
    <message>
        <source>Thorax</source>
        <translation>Thorax</translation>
    </message>
    <message>
        <source>Neck</source>
        <translation>Hals</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>Kopf</translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation>Linker Oberarm</translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation>Rechter Oberarm</translation>
    </message>
    <message>
        <source>Left forearm</source>
        <translation>Linker Unterarm</translation>
    </message>
    <message>
        <source>Right forearm</source>
        <translation>Rechter Unterarm</translation>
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
        <source>Left thigh</source>
        <translation>Linker Oberschenkel</translation>
    </message>
    <message>
        <source>Right thigh</source>
        <translation>Rechter Oberschenkel</translation>
    </message>
    <message>
        <source>Left shank</source>
        <translation>Linker Unterschenkel</translation>
    </message>
    <message>
        <source>Right shank</source>
        <translation>Rechter Unterschenkel</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Linker Fuß</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Rechter Fuß</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>Ausgangsmessung</translation>
    </message>
    <message>
        <source>Pre-treatment</source>
        <translation>Vor der Behandlung</translation>
    </message>
    <message>
        <source>Post-treatment</source>
        <translation>Nach der Behandlung</translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation>Nachkontrolle</translation>
    </message>
    <message>
        <source>Complete</source>
        <translation>Abgeschlossen</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>Unterbrochen</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Aufnahme läuft</translation>
    </message>
    <message>
        <source>Not stated</source>
        <translation>Nicht angegeben</translation>
    </message>
    <message>
        <source>Female</source>
        <translation>Weiblich</translation>
    </message>
    <message>
        <source>Male</source>
        <translation>Männlich</translation>
    </message>
    <message>
        <source>Diverse</source>
        <translation>Divers</translation>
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
        <source>Both sides</source>
        <translation>Beide Seiten</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Keine</translation>
    </message>
    <message>
        <source>Left shoulder elevation</source>
        <translation>Linke Schulter Elevation</translation>
    </message>
    <message>
        <source>Left shoulder plane of elevation</source>
        <translation>Linke Schulter Elevationsebene</translation>
    </message>
    <message>
        <source>Left shoulder horizontal abduction</source>
        <translation>Linke Schulter Horizontalabduktion</translation>
    </message>
    <message>
        <source>Left forearm pronation</source>
        <translation>Linker Unterarm Pronation</translation>
    </message>
    <message>
        <source>Left wrist radial deviation</source>
        <translation>Linkes Handgelenk Radialabduktion</translation>
    </message>
    <message>
        <source>Left knee varus</source>
        <translation>Linkes Knie Varus</translation>
    </message>
    <message>
        <source>Left knee internal rotation</source>
        <translation>Linkes Knie Innenrotation</translation>
    </message>
    <message>
        <source>Left ankle inversion</source>
        <translation>Linkes Sprunggelenk Inversion</translation>
    </message>
    <message>
        <source>Right shoulder elevation</source>
        <translation>Rechte Schulter Elevation</translation>
    </message>
    <message>
        <source>Right shoulder plane of elevation</source>
        <translation>Rechte Schulter Elevationsebene</translation>
    </message>
    <message>
        <source>Right shoulder horizontal abduction</source>
        <translation>Rechte Schulter Horizontalabduktion</translation>
    </message>
    <message>
        <source>Right forearm pronation</source>
        <translation>Rechter Unterarm Pronation</translation>
    </message>
    <message>
        <source>Right wrist radial deviation</source>
        <translation>Rechtes Handgelenk Radialabduktion</translation>
    </message>
    <message>
        <source>Right knee varus</source>
        <translation>Rechtes Knie Varus</translation>
    </message>
    <message>
        <source>Right knee internal rotation</source>
        <translation>Rechtes Knie Innenrotation</translation>
    </message>
    <message>
        <source>Simulated exercise circuit</source>
        <translation>Simulierter Übungszirkel</translation>
    </message>
    <message>
        <source>Free exercise</source>
        <translation>Freie Übung</translation>
    </message>
    <message>
        <source>Imported recording</source>
        <translation>Importierte Aufzeichnung</translation>
    </message>
    <message>
        <source>Right ankle inversion</source>
        <translation>Rechtes Sprunggelenk Inversion</translation>
    </message>
    <message>
        <source>Left and right (no affected side recorded)</source>
        <translation>Links und rechts (keine betroffene Seite erfasst)</translation>
    </message>
    <message>
        <source>Affected right side, unaffected left side as the reference</source>
        <translation>Betroffene rechte Seite, nicht betroffene linke Seite als Referenz</translation>
    </message>
    <message>
        <source>Affected left side, unaffected right side as the reference</source>
        <translation>Betroffene linke Seite, nicht betroffene rechte Seite als Referenz</translation>
    </message>
    <message>
        <source>%1, session after</source>
        <translation>%1, Sitzung danach</translation>
    </message>
    <message>
        <source>Angle (affected side)</source>
        <translation>Winkel (betroffene Seite)</translation>
    </message>
    <message>
        <source>Affected min – max (°)</source>
        <translation>Betroffen Min – Max (°)</translation>
    </message>
    <message>
        <source>Left min – max (°)</source>
        <translation>Links Min – Max (°)</translation>
    </message>
    <message>
        <source>Affected range (°)</source>
        <translation>Betroffen Bereich (°)</translation>
    </message>
    <message>
        <source>Left range (°)</source>
        <translation>Links Bereich (°)</translation>
    </message>
    <message>
        <source>Reference min – max (°)</source>
        <translation>Referenz Min – Max (°)</translation>
    </message>
    <message>
        <source>Right min – max (°)</source>
        <translation>Rechts Min – Max (°)</translation>
    </message>
    <message>
        <source>Reference range (°)</source>
        <translation>Referenz Bereich (°)</translation>
    </message>
    <message>
        <source>Right range (°)</source>
        <translation>Rechts Bereich (°)</translation>
    </message>
    <message>
        <source>Difference (°)</source>
        <translation>Differenz (°)</translation>
    </message>
    <message>
        <source>Left − right (°)</source>
        <translation>Links − rechts (°)</translation>
    </message>
    <message>
        <source>Of the reference (%)</source>
        <translation>Anteil der Referenz (%)</translation>
    </message>
    <message>
        <source>Left of right (%)</source>
        <translation>Links im Verhältnis zu rechts (%)</translation>
    </message>
    <message>
        <source>%1: %2° → %3° (%4°)</source>
        <translation>%1: %2° → %3° (%4°)</translation>
    </message>
    <message>
        <source>%1: range %2° (%3° to %4°)</source>
        <translation>%1: Umfang %2° (%3° bis %4°)</translation>
    </message>
    <message>
        <source>; normal %1–%2° (AAOS)</source>
        <translation>; normal %1–%2° (AAOS)</translation>
    </message>
    <message>
        <source>; unaffected side %1° after</source>
        <translation>; nicht betroffene Seite nachher %1°</translation>
    </message>
    <message>
        <source>; unaffected side %1°</source>
        <translation>; nicht betroffene Seite %1°</translation>
    </message>
    <message>
        <source>; other side %1° after</source>
        <translation>; andere Seite nachher %1°</translation>
    </message>
    <message>
        <source>; other side %1°</source>
        <translation>; andere Seite %1°</translation>
    </message>
    <message>
        <source>Result: largest changes first</source>
        <translation>Ergebnis: größte Änderungen zuerst</translation>
    </message>
    <message>
        <source>Result: affected right side, largest changes first</source>
        <translation>Ergebnis: betroffene rechte Seite, größte Änderungen zuerst</translation>
    </message>
    <message>
        <source>Result: affected left side, largest changes first</source>
        <translation>Ergebnis: betroffene linke Seite, größte Änderungen zuerst</translation>
    </message>
    <message>
        <source>Result: ranges reached against the normal range</source>
        <translation>Ergebnis: erreichter Umfang im Vergleich zum Normbereich</translation>
    </message>
    <message>
        <source>Result: affected right side against the normal range</source>
        <translation>Ergebnis: betroffene rechte Seite im Vergleich zum Normbereich</translation>
    </message>
    <message>
        <source>Result: affected left side against the normal range</source>
        <translation>Ergebnis: betroffene linke Seite im Vergleich zum Normbereich</translation>
    </message>
    <message>
        <source>No angle of the affected side moved (%1° or more) in both sessions; the tables below list every angle.</source>
        <translation>Kein Winkel der betroffenen Seite hat sich in beiden Sitzungen bewegt (%1° oder mehr); die Tabellen unten führen jeden Winkel auf.</translation>
    </message>
    <message>
        <source>No angle moved (%1° or more) in both sessions; the tables below list every angle.</source>
        <translation>Kein Winkel hat sich in beiden Sitzungen bewegt (%1° oder mehr); die Tabellen unten führen jeden Winkel auf.</translation>
    </message>
    <message>
        <source>No angle of the affected side moved (%1° or more); the tables below list every angle.</source>
        <translation>Kein Winkel der betroffenen Seite hat sich bewegt (%1° oder mehr); die Tabellen unten führen jeden Winkel auf.</translation>
    </message>
    <message>
        <source>No angle moved (%1° or more); the tables below list every angle.</source>
        <translation>Kein Winkel hat sich bewegt (%1° oder mehr); die Tabellen unten führen jeden Winkel auf.</translation>
    </message>
    <message>
        <source>not performed</source>
        <translation>nicht ausgeführt</translation>
    </message>
    <message>
        <source>Angle curves by protocol step (time from the step&apos;s start)</source>
        <translation>Winkelverläufe nach Protokollschritt (Zeit ab Beginn des Schritts)</translation>
    </message>
    <message>
        <source>Angle curves, whole sessions (time from each session&apos;s start)</source>
        <translation>Winkelverläufe, ganze Sitzungen (Zeit ab Beginn jeder Sitzung)</translation>
    </message>
    <message>
        <source>Unknown kind</source>
        <translation>Unbekannte Sitzungsart</translation>
    </message>
    <message>
        <source>Unknown status</source>
        <translation>Unbekannter Status</translation>
    </message>
</context>
<context>
    <name>rehab::session::AppSettings</name>
    <message>
        <source>a settings file in INI format</source>
        <translation>eine Einstellungsdatei im INI-Format</translation>
    </message>
    <message>
        <source>degrees or radians</source>
        <translation>degrees oder radians</translation>
    </message>
    <message>
        <source>cm or ft_in</source>
        <translation>cm oder ft_in</translation>
    </message>
    <message>
        <source>%1 (Hz)</source>
        <translation>%1 (Hz)</translation>
    </message>
    <message>
        <source>A4 or Letter</source>
        <translation>A4 oder Letter</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true oder false</translation>
    </message>
    <message>
        <source>sqlite or postgresql</source>
        <translation>sqlite oder postgresql</translation>
    </message>
    <message>
        <source>a port number from 1 to 65535</source>
        <translation>eine Portnummer von 1 bis 65535</translation>
    </message>
    <message>
        <source>an image file that exists and can be read</source>
        <translation>eine vorhandene, lesbare Bilddatei</translation>
    </message>
    <message>
        <source>the clinic server&apos;s host name (PostgreSQL)</source>
        <translation>der Hostname des Praxisservers (PostgreSQL)</translation>
    </message>
    <message>
        <source>the clinic server&apos;s database name (PostgreSQL)</source>
        <translation>der Datenbankname auf dem Praxisserver (PostgreSQL)</translation>
    </message>
    <message>
        <source>The settings file %1 cannot be read; the defaults are used. Fix or delete the file, or save the settings again in File &gt; Settings.</source>
        <translation>Die Einstellungsdatei %1 kann nicht gelesen werden; die Standardwerte werden verwendet. Korrigieren oder löschen Sie die Datei, oder speichern Sie die Einstellungen erneut unter Datei &gt; Einstellungen.</translation>
    </message>
    <message>
        <source>The setting %1 in %2 is &apos;%3&apos;, but it must be %4. The default is used until you change it in File &gt; Settings.</source>
        <translation>Die Einstellung %1 in %2 ist „%3“, muss aber %4 sein. Bis Sie sie unter Datei &gt; Einstellungen ändern, gilt der Standardwert.</translation>
    </message>
    <message>
        <source>Cannot write the settings file %1. Check that its folder exists and that you may write to it.</source>
        <translation>Die Einstellungsdatei %1 kann nicht geschrieben werden. Prüfen Sie, ob ihr Ordner existiert und Sie dort schreiben dürfen.</translation>
    </message>
    <message>
        <source>The language &apos;%1&apos; is not available; choose one of %2.</source>
        <translation>Die Sprache „%1“ ist nicht verfügbar; wählen Sie eine von %2.</translation>
    </message>
    <message>
        <source>Choose the database file.</source>
        <translation>Wählen Sie die Datenbankdatei.</translation>
    </message>
    <message>
        <source>Enter the clinic server&apos;s host name.</source>
        <translation>Geben Sie den Hostnamen des Praxisservers ein.</translation>
    </message>
    <message>
        <source>Enter the name of the database on the clinic server.</source>
        <translation>Geben Sie den Namen der Datenbank auf dem Praxisserver ein.</translation>
    </message>
    <message>
        <source>The server port must be from 1 to 65535.</source>
        <translation>Der Serverport muss zwischen 1 und 65535 liegen.</translation>
    </message>
    <message>
        <source>The sampling rate must be one of %1 Hz, not %2 Hz.</source>
        <translation>Die Abtastrate muss eine von %1 Hz sein, nicht %2 Hz.</translation>
    </message>
</context>
<context>
    <name>rehab::session::ReportData</name>
    <message>
        <source>A comparison needs two different sessions; both are session %1.</source>
        <translation>Ein Vergleich braucht zwei verschiedene Sitzungen; beide sind Sitzung %1.</translation>
    </message>
    <message>
        <source>Sessions %1 and %2 belong to different patients; a comparison needs two sessions of one patient.</source>
        <translation>Die Sitzungen %1 und %2 gehören zu verschiedenen Patienten; ein Vergleich braucht zwei Sitzungen eines Patienten.</translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionController</name>
    <message numerus="yes">
        <source>The computer could not keep up with the sensors: %n sample(s) were lost before processing. Close other programs; the recording shows the gap.</source>
        <translation>
            <numerusform>Der Rechner kam mit den Sensoren nicht mit: %n Messwert ging vor der Verarbeitung verloren. Schließen Sie andere Programme; die Aufzeichnung zeigt die Lücke.</numerusform>
            <numerusform>Der Rechner kam mit den Sensoren nicht mit: %n Messwerte gingen vor der Verarbeitung verloren. Schließen Sie andere Programme; die Aufzeichnung zeigt die Lücke.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionExport</name>
    <message>
        <source>Cannot export session %1: %2</source>
        <translation>Sitzung %1 kann nicht exportiert werden: %2</translation>
    </message>
    <message>
        <source>Cannot export session %1: node %2 sits on &apos;%3&apos;, a segment this program does not know.</source>
        <translation>Sitzung %1 kann nicht exportiert werden: Knoten %2 sitzt auf „%3“, einem Segment, das dieses Programm nicht kennt.</translation>
    </message>
    <message>
        <source>Session %1 holds no raw samples to export.</source>
        <translation>Sitzung %1 enthält keine Rohdaten zum Exportieren.</translation>
    </message>
    <message>
        <source>Session %1 holds no joint angles to export.</source>
        <translation>Sitzung %1 enthält keine Gelenkwinkel zum Exportieren.</translation>
    </message>
    <message>
        <source>Cannot compute the motion of session %1: %2</source>
        <translation>Die Bewegung von Sitzung %1 kann nicht berechnet werden: %2</translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionImport</name>
    <message>
        <source>No patient has the clinic identifier &apos;%1&apos;.</source>
        <translation>Kein Patient hat die Klinik-Kennung „%1“.</translation>
    </message>
    <message>
        <source>Cannot import &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht importiert werden: %2</translation>
    </message>
    <message>
        <source>Imported raw recording %1 (SIMULATED data)</source>
        <translation>Importierte Rohaufzeichnung %1 (SIMULIERTE Daten)</translation>
    </message>
    <message>
        <source>Imported raw recording %1</source>
        <translation>Importierte Rohaufzeichnung %1</translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionPlayback</name>
    <message>
        <source>The recording holds no sensor nodes or no samples; there is nothing to play.</source>
        <translation>Die Aufnahme enthält keine Sensorknoten oder keine Messwerte; es gibt nichts wiederzugeben.</translation>
    </message>
    <message>
        <source>The recording cannot be played for a subject of %1 m at %2 Hz: the height must lie between 0.5 and 2.5 m and the rate must be positive.</source>
        <translation>Die Aufnahme kann für eine Person von %1 m bei %2 Hz nicht wiedergegeben werden: Die Größe muss zwischen 0,5 und 2,5 m liegen und die Rate positiv sein.</translation>
    </message>
    <message>
        <source>Playing the recording was cancelled.</source>
        <translation>Die Wiedergabe der Aufnahme wurde abgebrochen.</translation>
    </message>
    <message>
        <source>No sample of the recording belongs to one of its nodes; there is nothing to play.</source>
        <translation>Kein Messwert der Aufnahme gehört zu einem ihrer Knoten; es gibt nichts wiederzugeben.</translation>
    </message>
</context>
<context>
    <name>rehab::session::StoredReplay</name>
    <message>
        <source>Cannot replay session %1: %2</source>
        <translation>Sitzung %1 kann nicht wiedergegeben werden: %2</translation>
    </message>
    <message>
        <source>session %1 of %2</source>
        <translation>Sitzung %1 vom %2</translation>
    </message>
    <message>
        <source>Cannot replay session %1: node %2 sits on &apos;%3&apos;, a segment this program does not know.</source>
        <translation>Sitzung %1 kann nicht wiedergegeben werden: Knoten %2 sitzt auf „%3“, einem Segment, das dieses Programm nicht kennt.</translation>
    </message>
    <message>
        <source>Session %1 holds no raw samples to replay (it was recorded before recordings kept them, or nothing was committed).</source>
        <translation>Sitzung %1 enthält keine Rohdaten zum Wiedergeben (sie wurde aufgenommen, bevor Aufnahmen sie speicherten, oder es wurde nichts festgeschrieben).</translation>
    </message>
    <message>
        <source>stored sample %1 of node %2: %3</source>
        <translation>gespeicherter Messwert %1 von Knoten %2: %3</translation>
    </message>
    <message>
        <source>its time is not after the sample before it.</source>
        <translation>seine Zeit liegt nicht nach dem Messwert davor.</translation>
    </message>
    <message>
        <source>it lies more than 24 hours after the node&apos;s first sample.</source>
        <translation>er liegt mehr als 24 Stunden nach dem ersten Messwert des Knotens.</translation>
    </message>
    <message>
        <source>the session&apos;s %1</source>
        <translation>in der Sitzung: %1</translation>
    </message>
    <message>
        <source>the session has %1 nodes, more than the %2 of a suit.</source>
        <translation>die Sitzung hat %1 Knoten, mehr als die %2 eines Anzugs.</translation>
    </message>
</context>
<context>
    <name>rehab::session::StoredResult</name>
    <message>
        <source>Session %1 could not be processed again; its raw samples are kept and it has no summary: %2</source>
        <translation>Sitzung %1 konnte nicht erneut verarbeitet werden; ihre Rohdaten bleiben erhalten, sie hat keine Zusammenfassung: %2</translation>
    </message>
    <message>
        <source>The result of session %1 could not be stored; the session keeps the angles computed while recording: %2</source>
        <translation>Das Ergebnis der Sitzung %1 konnte nicht gespeichert werden; die Sitzung behält die während der Aufnahme berechneten Winkel: %2</translation>
    </message>
</context>
<context>
    <name>rehab::storage</name>
    <message>
        <source>Could not read %1: %2</source>
        <translation>%1 konnte nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>%1 is not a RehabMotion database (it is not an SQLite file). The file was not changed.</source>
        <translation>%1 ist keine RehabMotion-Datenbank (es ist keine SQLite-Datei). Die Datei wurde nicht verändert.</translation>
    </message>
    <message>
        <source>Could not create the backup %1 before updating the database: %2. The database was not changed.</source>
        <translation>Die Sicherung %1 konnte vor der Aktualisierung der Datenbank nicht angelegt werden: %2. Die Datenbank wurde nicht verändert.</translation>
    </message>
    <message>
        <source>Could not restrict the permissions of the backup %1.</source>
        <translation>Die Zugriffsrechte der Sicherung %1 konnten nicht eingeschränkt werden.</translation>
    </message>
    <message>
        <source>No database file was given.</source>
        <translation>Es wurde keine Datenbankdatei angegeben.</translation>
    </message>
    <message>
        <source>%1 is a folder, not a database file.</source>
        <translation>%1 ist ein Ordner, keine Datenbankdatei.</translation>
    </message>
    <message>
        <source>Could not create the folder %1 for the database.</source>
        <translation>Der Ordner %1 für die Datenbank konnte nicht angelegt werden.</translation>
    </message>
    <message>
        <source>Could not create the database file %1: %2</source>
        <translation>Die Datenbankdatei %1 konnte nicht angelegt werden: %2</translation>
    </message>
    <message>
        <source>The database file %1 is read-only; RehabMotion needs to write to it (check its permissions, or copy it). It was not changed.</source>
        <translation>Die Datenbankdatei %1 ist schreibgeschützt; RehabMotion muss in sie schreiben (prüfen Sie ihre Zugriffsrechte oder kopieren Sie sie). Sie wurde nicht verändert.</translation>
    </message>
    <message>
        <source>No PostgreSQL database name was given.</source>
        <translation>Es wurde kein PostgreSQL-Datenbankname angegeben.</translation>
    </message>
    <message>
        <source>Could not restrict the permissions of the new database file %1.</source>
        <translation>Die Zugriffsrechte der neuen Datenbankdatei %1 konnten nicht eingeschränkt werden.</translation>
    </message>
    <message>
        <source>Recording stopped: %1 What was recorded until then is kept.</source>
        <translation>Aufnahme angehalten: %1 Was bis dahin aufgenommen wurde, bleibt erhalten.</translation>
    </message>
    <message>
        <source>The recording was stopped before it was finished.</source>
        <translation>Die Aufnahme wurde beendet, bevor sie abgeschlossen war.</translation>
    </message>
    <message>
        <source>This recording writer has already been started.</source>
        <translation>Dieser Aufnahmeschreiber wurde bereits gestartet.</translation>
    </message>
    <message>
        <source>The recording writer is not recording.</source>
        <translation>Der Aufnahmeschreiber nimmt nicht auf.</translation>
    </message>
    <message>
        <source>The database %1 is in use by another program (another RehabMotion window, or rehabmotion-cli). Close that program and try again; nothing was changed.</source>
        <translation>Die Datenbank %1 wird von einem anderen Programm verwendet (einem anderen RehabMotion-Fenster oder rehabmotion-cli). Schließen Sie dieses Programm und versuchen Sie es erneut; nichts wurde verändert.</translation>
    </message>
    <message>
        <source>The database file %1 is damaged. It was not changed. Restore it from your backup, or give it to your IT support; RehabMotion can start with a new database file meanwhile (Settings, Database).</source>
        <translation>Die Datenbankdatei %1 ist beschädigt. Sie wurde nicht verändert. Stellen Sie sie aus Ihrer Sicherung wieder her oder geben Sie sie Ihrem IT-Support; RehabMotion kann so lange mit einer neuen Datenbankdatei starten (Einstellungen, Datenbank).</translation>
    </message>
    <message>
        <source>%1 is not a database file, or its beginning is damaged. It was not changed. Choose the right file in Settings (Database), or restore it from your backup.</source>
        <translation>%1 ist keine Datenbankdatei, oder ihr Anfang ist beschädigt. Sie wurde nicht verändert. Wählen Sie in den Einstellungen (Datenbank) die richtige Datei, oder stellen Sie sie aus Ihrer Sicherung wieder her.</translation>
    </message>
    <message>
        <source>The database file %1 cannot be written (it or its folder is read-only). Nothing was changed; make it writable or choose another file in Settings.</source>
        <translation>Die Datenbankdatei %1 kann nicht beschrieben werden (sie oder ihr Ordner ist schreibgeschützt). Nichts wurde verändert; machen Sie sie beschreibbar oder wählen Sie in den Einstellungen eine andere Datei.</translation>
    </message>
    <message>
        <source>The disk holding the database %1 is full. What was stored before is kept; free some space and try again.</source>
        <translation>Der Datenträger mit der Datenbank %1 ist voll. Was vorher gespeichert wurde, bleibt erhalten; schaffen Sie Platz und versuchen Sie es erneut.</translation>
    </message>
    <message>
        <source>The database %1 could not be written to the disk (it may be full, removed or failing). What was stored before is kept; free some space or check the disk, and try again.</source>
        <translation>Die Datenbank %1 konnte nicht auf den Datenträger geschrieben werden (er ist vielleicht voll, entfernt oder defekt). Was vorher gespeichert wurde, bleibt erhalten; schaffen Sie Platz oder prüfen Sie den Datenträger und versuchen Sie es erneut.</translation>
    </message>
    <message>
        <source>Could not open %1: the SQLite driver of Qt is not installed (Debian package libqt6sql6-sqlite).</source>
        <translation>%1 konnte nicht geöffnet werden: der SQLite-Treiber von Qt ist nicht installiert (Debian-Paket libqt6sql6-sqlite).</translation>
    </message>
    <message>
        <source>Could not open %1: the PostgreSQL driver of Qt is not installed (Debian package libqt6sql6-psql).</source>
        <translation>%1 konnte nicht geöffnet werden: der PostgreSQL-Treiber von Qt ist nicht installiert (Debian-Paket libqt6sql6-psql).</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>%1 konnte nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1 (SQLite: %2)</source>
        <translation>%1 (SQLite: %2)</translation>
    </message>
    <message>
        <source>Could not open the database %1: %2</source>
        <translation>Die Datenbank %1 konnte nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1 (Could not %2: %3)</source>
        <translation>%1 (Fehlgeschlagen: %2: %3)</translation>
    </message>
    <message>
        <source>Could not %1 in the database %2: %3</source>
        <translation>In der Datenbank %2 fehlgeschlagen: %1: %3</translation>
    </message>
    <message>
        <source>%1 is not a RehabMotion database (it holds the data of another program). It was not changed.</source>
        <translation>%1 ist keine RehabMotion-Datenbank (sie enthält die Daten eines anderen Programms). Sie wurde nicht verändert.</translation>
    </message>
    <message>
        <source>The database %1 was written by a newer version of RehabMotion (schema %2); this version understands up to %3. Update RehabMotion to open it. It was not changed.</source>
        <translation>Die Datenbank %1 wurde von einer neueren RehabMotion-Version geschrieben (Schema %2); diese Version versteht bis Schema %3. Aktualisieren Sie RehabMotion, um sie zu öffnen. Sie wurde nicht verändert.</translation>
    </message>
    <message>
        <source>%1 has an invalid schema version (%2); it may be damaged. It was not changed.</source>
        <translation>%1 hat eine ungültige Schemaversion (%2); sie ist vielleicht beschädigt. Sie wurde nicht verändert.</translation>
    </message>
</context>
<context>
    <name>rehab::ui::AboutDialog</name>
    <message>
        <source>About RehabMotion</source>
        <translation>Über RehabMotion</translation>
    </message>
    <message>
        <source>Joint range of motion with wearable inertial sensors, for physiotherapy.</source>
        <translation>Gelenkbeweglichkeit mit tragbaren Inertialsensoren, für die Physiotherapie.</translation>
    </message>
    <message>
        <source>RehabMotion is not a certified medical device. Do not base a diagnosis or a treatment decision on its figures alone.</source>
        <translation>RehabMotion ist kein zertifiziertes Medizinprodukt. Stützen Sie eine Diagnose oder Behandlungsentscheidung nicht allein auf seine Werte.</translation>
    </message>
    <message>
        <source>Built with Qt %1, running on Qt %2.</source>
        <translation>Erstellt mit Qt %1, läuft mit Qt %2.</translation>
    </message>
    <message>
        <source>Licences</source>
        <translation>Lizenzen</translation>
    </message>
    <message>
        <source>Qt: GNU Lesser General Public License v3 (LGPL-3.0)</source>
        <translation>Qt: GNU Lesser General Public License v3 (LGPL-3.0)</translation>
    </message>
    <message>
        <source>Eigen: Mozilla Public License 2.0 (MPL-2.0)</source>
        <translation>Eigen: Mozilla Public License 2.0 (MPL-2.0)</translation>
    </message>
    <message>
        <source>tl::expected: CC0 1.0 (public domain)</source>
        <translation>tl::expected: CC0 1.0 (gemeinfrei)</translation>
    </message>
    <message>
        <source>Noto Sans CJK (Chinese text in reports): SIL Open Font License 1.1 (OFL-1.1)</source>
        <translation>Noto Sans CJK (chinesischer Text in Berichten): SIL Open Font License 1.1 (OFL-1.1)</translation>
    </message>
    <message>
        <source>DejaVu Sans (Latin text in reports): Bitstream Vera licence with public-domain changes</source>
        <translation>DejaVu Sans (lateinischer Text in Berichten): Bitstream-Vera-Lizenz, Änderungen gemeinfrei</translation>
    </message>
    <message>
        <source>Data and method</source>
        <translation>Daten und Methode</translation>
    </message>
    <message>
        <source>Orientation accuracy was validated on BROAD (CC BY 4.0): D. Laidig, M. Caruso, A. Cereatti, T. Seel, &quot;BROAD - A Benchmark for Robust Inertial Orientation Estimation&quot;, Data 6(7):72, 2021, doi:10.3390/data6070072.</source>
        <translation>Die Genauigkeit der Orientierung wurde mit BROAD (CC BY 4.0) geprüft: D. Laidig, M. Caruso, A. Cereatti, T. Seel, &quot;BROAD - A Benchmark for Robust Inertial Orientation Estimation&quot;, Data 6(7):72, 2021, doi:10.3390/data6070072.</translation>
    </message>
    <message>
        <source>The method follows P.-z. Chen, J. Li, M. Luo, N.-h. Zhu, &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot;, International Journal of Computer Games Technology, 2015 (CC BY).</source>
        <translation>Die Methode folgt P.-z. Chen, J. Li, M. Luo, N.-h. Zhu, &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot;, International Journal of Computer Games Technology, 2015 (CC BY).</translation>
    </message>
    <message>
        <source>Data from the built-in simulated sensor suit is always marked as simulated.</source>
        <translation>Daten des eingebauten simulierten Sensoranzugs sind immer als simuliert gekennzeichnet.</translation>
    </message>
</context>
<context>
    <name>rehab::ui::AngleChannelPicker</name>
    <message>
        <source>Tick the joint angles to draw; several at once</source>
        <translation>Die zu zeichnenden Gelenkwinkel ankreuzen, auch mehrere zugleich</translation>
    </message>
</context>
<context>
    <name>rehab::ui::AngleChart</name>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>Left elbow flexion</source>
        <translation>Linker Ellenbogen Flexion</translation>
    </message>
    <message>
        <source>Right elbow flexion</source>
        <translation>Rechter Ellenbogen Flexion</translation>
    </message>
    <message>
        <source>Left wrist flexion</source>
        <translation>Linkes Handgelenk Flexion</translation>
    </message>
    <message>
        <source>Right wrist flexion</source>
        <translation>Rechtes Handgelenk Flexion</translation>
    </message>
    <message>
        <source>Left knee flexion</source>
        <translation>Linkes Knie Flexion</translation>
    </message>
    <message>
        <source>Right knee flexion</source>
        <translation>Rechtes Knie Flexion</translation>
    </message>
    <message>
        <source>Left ankle dorsiflexion</source>
        <translation>Linkes Sprunggelenk Dorsalextension</translation>
    </message>
    <message>
        <source>Right ankle dorsiflexion</source>
        <translation>Rechtes Sprunggelenk Dorsalextension</translation>
    </message>
    <message>
        <source>Spine flexion</source>
        <translation>Wirbelsäule Flexion</translation>
    </message>
    <message>
        <source>Spine lateral bending (right +)</source>
        <translation>Wirbelsäule Lateralflexion (rechts +)</translation>
    </message>
    <message>
        <source>Spine axial rotation (right +)</source>
        <translation>Wirbelsäule Rotation (rechts +)</translation>
    </message>
    <message>
        <source>Neck flexion</source>
        <translation>Hals Flexion</translation>
    </message>
    <message>
        <source>Neck lateral bending (right +)</source>
        <translation>Hals Lateralflexion (rechts +)</translation>
    </message>
    <message>
        <source>Neck axial rotation (right +)</source>
        <translation>Hals Rotation (rechts +)</translation>
    </message>
    <message>
        <source>Left shoulder flexion</source>
        <translation>Linke Schulter Flexion</translation>
    </message>
    <message>
        <source>Left shoulder abduction</source>
        <translation>Linke Schulter Abduktion</translation>
    </message>
    <message>
        <source>Left shoulder internal rotation</source>
        <translation>Linke Schulter Innenrotation</translation>
    </message>
    <message>
        <source>Right shoulder flexion</source>
        <translation>Rechte Schulter Flexion</translation>
    </message>
    <message>
        <source>Right shoulder abduction</source>
        <translation>Rechte Schulter Abduktion</translation>
    </message>
    <message>
        <source>Right shoulder internal rotation</source>
        <translation>Rechte Schulter Innenrotation</translation>
    </message>
    <message>
        <source>Left hip flexion</source>
        <translation>Linke Hüfte Flexion</translation>
    </message>
    <message>
        <source>Left hip abduction</source>
        <translation>Linke Hüfte Abduktion</translation>
    </message>
    <message>
        <source>Left hip internal rotation</source>
        <translation>Linke Hüfte Innenrotation</translation>
    </message>
    <message>
        <source>Right hip flexion</source>
        <translation>Rechte Hüfte Flexion</translation>
    </message>
    <message>
        <source>Right hip abduction</source>
        <translation>Rechte Hüfte Abduktion</translation>
    </message>
    <message>
        <source>Right hip internal rotation</source>
        <translation>Rechte Hüfte Innenrotation</translation>
    </message>
    <message>
        <source>Left shoulder elevation</source>
        <translation>Linke Schulter Elevation</translation>
    </message>
    <message>
        <source>Left shoulder plane of elevation (forward +)</source>
        <translation>Linke Schulter Elevationsebene (vorn +)</translation>
    </message>
    <message>
        <source>Left shoulder horizontal abduction</source>
        <translation>Linke Schulter Horizontalabduktion</translation>
    </message>
    <message>
        <source>Left forearm pronation</source>
        <translation>Linker Unterarm Pronation</translation>
    </message>
    <message>
        <source>Left wrist radial deviation</source>
        <translation>Linkes Handgelenk Radialabduktion</translation>
    </message>
    <message>
        <source>Left knee varus (secondary)</source>
        <translation>Linkes Knie Varus (sekundär)</translation>
    </message>
    <message>
        <source>Left knee internal rotation (secondary)</source>
        <translation>Linkes Knie Innenrotation (sekundär)</translation>
    </message>
    <message>
        <source>Left ankle inversion</source>
        <translation>Linkes Sprunggelenk Inversion</translation>
    </message>
    <message>
        <source>Right shoulder elevation</source>
        <translation>Rechte Schulter Elevation</translation>
    </message>
    <message>
        <source>Right shoulder plane of elevation (forward +)</source>
        <translation>Rechte Schulter Elevationsebene (vorn +)</translation>
    </message>
    <message>
        <source>Right shoulder horizontal abduction</source>
        <translation>Rechte Schulter Horizontalabduktion</translation>
    </message>
    <message>
        <source>Right forearm pronation</source>
        <translation>Rechter Unterarm Pronation</translation>
    </message>
    <message>
        <source>Right wrist radial deviation</source>
        <translation>Rechtes Handgelenk Radialabduktion</translation>
    </message>
    <message>
        <source>Right knee varus (secondary)</source>
        <translation>Rechtes Knie Varus (sekundär)</translation>
    </message>
    <message>
        <source>Right knee internal rotation (secondary)</source>
        <translation>Rechtes Knie Innenrotation (sekundär)</translation>
    </message>
    <message>
        <source>Right ankle inversion</source>
        <translation>Rechtes Sprunggelenk Inversion</translation>
    </message>
    <message>
        <source>Show the paper&apos;s Table 1 activity limits (dashed lines)</source>
        <translation>Aktivitätsgrenzen aus Tabelle 1 der Veröffentlichung zeigen (gestrichelte Linien)</translation>
    </message>
    <message>
        <source>The activity limits of Table 1 of the paper the system implements: the range its exercises use, not a normal range of motion</source>
        <translation>Die Aktivitätsgrenzen aus Tabelle 1 der Veröffentlichung, die das System umsetzt: der Bereich ihrer Übungen, kein normales Bewegungsausmaß</translation>
    </message>
    <message>
        <source>target range or normal range, AAOS, shaded</source>
        <translation>Zielbereich bzw. Normalbereich (AAOS) schattiert</translation>
    </message>
    <message>
        <source>patient&apos;s target range shaded</source>
        <translation>Zielbereich des Patienten schattiert</translation>
    </message>
    <message>
        <source>normal range, AAOS, shaded</source>
        <translation>Normalbereich, AAOS, schattiert</translation>
    </message>
    <message>
        <source>no published normal range</source>
        <translation>kein veröffentlichter Normalbereich</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1: not measured (%2)</source>
        <translation>%1: nicht gemessen (%2)</translation>
    </message>
    <message>
        <source>Joint angles (%1)</source>
        <translation>Gelenkwinkel (%1)</translation>
    </message>
    <message>
        <source>Table 1 activity limits (paper)</source>
        <translation>Aktivitätsgrenzen Tabelle 1 (Veröffentlichung)</translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation>Nicht gemessen: %1</translation>
    </message>
    <message>
        <source>, </source>
        <translation>, </translation>
    </message>
</context>
<context>
    <name>rehab::ui::BodyFigure</name>
    <message>
        <source>Select a node in the list, then click the body segment it is strapped to.</source>
        <translation>Wählen Sie einen Knoten in der Liste und klicken Sie dann auf das Körpersegment, an dem er befestigt ist.</translation>
    </message>
    <message>
        <source>Pelvis</source>
        <translation>Becken</translation>
    </message>
    <message>
        <source>Thorax</source>
        <translation>Thorax</translation>
    </message>
    <message>
        <source>Neck</source>
        <translation>Hals</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>Kopf</translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation>Linker Oberarm</translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation>Rechter Oberarm</translation>
    </message>
    <message>
        <source>Left forearm</source>
        <translation>Linker Unterarm</translation>
    </message>
    <message>
        <source>Right forearm</source>
        <translation>Rechter Unterarm</translation>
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
        <source>Left thigh</source>
        <translation>Linker Oberschenkel</translation>
    </message>
    <message>
        <source>Right thigh</source>
        <translation>Rechter Oberschenkel</translation>
    </message>
    <message>
        <source>Left shank</source>
        <translation>Linker Unterschenkel</translation>
    </message>
    <message>
        <source>Right shank</source>
        <translation>Rechter Unterschenkel</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>Linker Fuß</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>Rechter Fuß</translation>
    </message>
</context>
<context>
    <name>rehab::ui::CalibrationWizard</name>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Repeat this step</source>
        <translation>Diesen Schritt wiederholen</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>Überspringen</translation>
    </message>
    <message>
        <source>Keep the stored magnetometer calibrations.</source>
        <translation>Die gespeicherten Magnetometer-Kalibrierungen behalten.</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Step %1 of %2: magnetometers</source>
        <translation>Schritt %1 von %2: Magnetometer</translation>
    </message>
    <message>
        <source>Step %1 of %2: neutral pose</source>
        <translation>Schritt %1 von %2: Neutralhaltung</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation>Schritt %1 von %2: %3</translation>
    </message>
    <message>
        <source>Wave each sensor slowly in figures of eight, turning it to face every direction, away from metal.</source>
        <translation>Jeden Sensor langsam in Achten schwenken und in alle Richtungen drehen, fern von Metall.</translation>
    </message>
    <message>
        <source>Stand still: arms at the sides, palms to the thighs, looking forward.</source>
        <translation>Stillstehen: Arme seitlich, Handflächen zu den Oberschenkeln, Blick nach vorn.</translation>
    </message>
    <message>
        <source>Tilt the pelvis forward and back twice, keeping the legs still.</source>
        <translation>Becken zweimal nach vorn kippen und zurück, die Beine bleiben still.</translation>
    </message>
    <message>
        <source>Bend the trunk forward and back twice.</source>
        <translation>Rumpf zweimal nach vorn beugen und aufrichten.</translation>
    </message>
    <message>
        <source>Nod the head forward and back twice.</source>
        <translation>Kopf zweimal nach vorn nicken und aufrichten.</translation>
    </message>
    <message>
        <source>Raise the straight arm forward and lower it, twice.</source>
        <translation>Gestreckten Arm nach vorn heben und senken, zweimal.</translation>
    </message>
    <message>
        <source>Bend the elbow and straighten it, twice.</source>
        <translation>Ellbogen beugen und strecken, zweimal.</translation>
    </message>
    <message>
        <source>Lift the straight leg forward and lower it, twice.</source>
        <translation>Gestrecktes Bein nach vorn heben und senken, zweimal.</translation>
    </message>
    <message>
        <source>Bend the knee backwards and straighten it, twice.</source>
        <translation>Knie nach hinten beugen und strecken, zweimal.</translation>
    </message>
    <message>
        <source>Pull the toes up and lower them, twice.</source>
        <translation>Zehen anziehen und senken, zweimal.</translation>
    </message>
    <message>
        <source>Calibration done</source>
        <translation>Kalibrierung abgeschlossen</translation>
    </message>
    <message>
        <source>Get ready...</source>
        <translation>Bereit machen...</translation>
    </message>
    <message>
        <source>Skipped: the stored magnetometer calibrations stay in use.</source>
        <translation>Übersprungen: die gespeicherten Magnetometer-Kalibrierungen bleiben in Gebrauch.</translation>
    </message>
    <message>
        <source>Keep turning the sensors...</source>
        <translation>Sensoren weiter drehen...</translation>
    </message>
    <message>
        <source>Node %1: %2</source>
        <translation>Knoten %1: %2</translation>
    </message>
    <message>
        <source>The magnetometer calibration of node %1 is in use but could not be stored: %2</source>
        <translation>Die Magnetometer-Kalibrierung von Knoten %1 ist in Gebrauch, konnte aber nicht gespeichert werden: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n sensor(s) calibrated.</source>
        <translation>
            <numerusform>%n Sensor(en) kalibriert.</numerusform>
            <numerusform>%n Sensor(en) kalibriert.</numerusform>
        </translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation>Die Kalibrierung ist fehlgeschlagen: %1</translation>
    </message>
    <message numerus="yes">
        <source>Calibration applied to %n node(s).</source>
        <translation>
            <numerusform>Kalibrierung auf %n Knoten angewendet.</numerusform>
            <numerusform>Kalibrierung auf %n Knoten angewendet.</numerusform>
        </translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Runs every step in turn, each after a short countdown.</source>
        <translation>Führt alle Schritte nacheinander aus, jeden nach einem kurzen Countdown.</translation>
    </message>
    <message>
        <source>Simulated patient: performs each step when its countdown ends.</source>
        <translation>Simulierter Patient: führt jeden Schritt aus, wenn sein Countdown endet.</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualität</translation>
    </message>
    <message>
        <source>Refused or skipped</source>
        <translation>Abgelehnt oder übersprungen</translation>
    </message>
    <message>
        <source>The live view now uses the calibration. What each sensor got:</source>
        <translation>Die Live-Ansicht verwendet jetzt die Kalibrierung. Was jeder Sensor erhalten hat:</translation>
    </message>
    <message>
        <source>Press Start when the patient is ready: the steps then follow one another.</source>
        <translation>Drücken Sie Start, wenn der Patient bereit ist: die Schritte folgen dann aufeinander.</translation>
    </message>
    <message>
        <source>Go!</source>
        <translation>Los!</translation>
    </message>
    <message>
        <source>Get ready... %1</source>
        <translation>Bereit machen... %1</translation>
    </message>
    <message>
        <source>Directions covered: %1 % (the least covered sensor; %2 % needed)</source>
        <translation>Abgedeckte Richtungen: %1 % (der am wenigsten abgedeckte Sensor; %2 % nötig)</translation>
    </message>
    <message>
        <source>Recording: %1 s left</source>
        <translation>Aufnahme: noch %1 s</translation>
    </message>
    <message>
        <source>Good: the %1 turned %2 degrees about one axis.</source>
        <translation>Gut: %1 hat sich um %2 Grad um eine Achse gedreht.</translation>
    </message>
    <message>
        <source>Good: the %1 turned %2 degrees, mostly about one axis (%3 % of the movement).</source>
        <translation>Gut: %1 hat sich um %2 Grad gedreht, überwiegend um eine Achse (%3 % der Bewegung).</translation>
    </message>
    <message>
        <source>Good: the patient stood still (the most any sensor turned was %1 degrees a second).</source>
        <translation>Gut: der Patient stand still (kein Sensor drehte sich schneller als %1 Grad pro Sekunde).</translation>
    </message>
    <message>
        <source>Not accepted: %1</source>
        <translation>Nicht angenommen: %1</translation>
    </message>
    <message>
        <source>The steps have stopped. Repeat this step to go on.</source>
        <translation>Die Schritte wurden angehalten. Wiederholen Sie diesen Schritt, um fortzufahren.</translation>
    </message>
    <message>
        <source>As strapped (no calibration)</source>
        <translation>Wie angelegt (keine Kalibrierung)</translation>
    </message>
    <message>
        <source>Neutral pose</source>
        <translation>Neutralhaltung</translation>
    </message>
    <message>
        <source>Direction from the body&apos;s heading; %1 degrees from the neutral pose.</source>
        <translation>Richtung aus der Blickrichtung des Körpers; %1 Grad von der Neutralhaltung entfernt.</translation>
    </message>
    <message>
        <source>Neutral pose and movement</source>
        <translation>Neutralhaltung und Bewegung</translation>
    </message>
    <message>
        <source>Neutral pose and walk</source>
        <translation>Neutralhaltung und Gehen</translation>
    </message>
    <message>
        <source>Walked %1 m, %2 % of it straight ahead.</source>
        <translation>%1 m gegangen, davon %2 % geradeaus.</translation>
    </message>
    <message>
        <source>Neutral pose and knee axis from walking</source>
        <translation>Neutralhaltung und Kniegelenkachse aus dem Gehen</translation>
    </message>
    <message>
        <source>The knee bent %1 degrees; the axis fits within %2 %.</source>
        <translation>Das Knie wurde um %1 Grad gebeugt; die Achse passt auf %2 % genau.</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>lower</source>
        <comment>How a body segment&apos;s name is written inside a sentence: &apos;lower&apos; (first letter lowercased, as in English) or &apos;keep&apos; (as the body figure writes it)</comment>
        <translation>keep</translation>
    </message>
    <message>
        <source>Also calibrate from a few steps of walking (the pelvis node may be strapped any way; calibrates the knees)</source>
        <translation>Zusätzlich aus einigen Schritten Gehen kalibrieren (der Beckensensor darf beliebig angelegt sein; kalibriert die Knie)</translation>
    </message>
    <message>
        <source>Adds a walk after the neutral pose: the patient walks a few steps straight ahead and stops.</source>
        <translation>Fügt nach der Neutralhaltung ein Gehen hinzu: der Patient geht einige Schritte geradeaus und bleibt stehen.</translation>
    </message>
    <message>
        <source>Needs a sensor on the pelvis.</source>
        <translation>Benötigt einen Sensor am Becken.</translation>
    </message>
    <message>
        <source>Step %1 of %2: a few steps of walking</source>
        <translation>Schritt %1 von %2: einige Schritte gehen</translation>
    </message>
    <message>
        <source>Stay standing until Go, then walk about four steps straight ahead at an ordinary pace, stop, and stand still until the time is up.</source>
        <translation>Bis „Los!“ stehen bleiben, dann etwa vier Schritte in normalem Tempo geradeaus gehen, anhalten und still stehen, bis die Zeit um ist.</translation>
    </message>
    <message>
        <source>Repeat the neutral pose and the walk</source>
        <translation>Neutralhaltung und Gehen wiederholen</translation>
    </message>
    <message>
        <source>Good: the patient walked %1 m, %2 % of it straight ahead.</source>
        <translation>Gut: der Patient ist %1 m gegangen, davon %2 % geradeaus.</translation>
    </message>
    <message>
        <source>Magnetometers</source>
        <translation>Magnetometer</translation>
    </message>
    <message>
        <source>Skipped: the stored calibrations stay in use</source>
        <translation>Übersprungen: die gespeicherten Kalibrierungen bleiben in Gebrauch</translation>
    </message>
    <message>
        <source>Fitted to the sensors&apos; turns</source>
        <translation>An die Drehungen der Sensoren angepasst</translation>
    </message>
    <message>
        <source>Walk (pelvis and knees)</source>
        <translation>Gehen (Becken und Knie)</translation>
    </message>
    <message>
        <source>Neutral pose (every sensor)</source>
        <translation>Neutralhaltung (alle Sensoren)</translation>
    </message>
    <message>
        <source>The steps have stopped. Repeat the neutral pose and the walk to go on.</source>
        <translation>Die Schritte wurden angehalten. Wiederholen Sie Neutralhaltung und Gehen, um fortzufahren.</translation>
    </message>
    <message>
        <source>Repeat the neutral pose, then, when told to go, walk four steps or more straight ahead at an easy pace and stand still again.</source>
        <translation>Wiederholen Sie die Neutralhaltung; gehen Sie dann auf das Startzeichen hin in ruhigem Tempo mindestens vier Schritte geradeaus und bleiben Sie wieder still stehen.</translation>
    </message>
    <message>
        <source>The walk was too short to measure.</source>
        <translation>Der Gang war zu kurz, um ihn zu messen.</translation>
    </message>
    <message>
        <source>The patient moved only %1 m forward; at least %2 m are needed.</source>
        <translation>Der Patient hat sich nur %1 m vorwärts bewegt; mindestens %2 m sind nötig.</translation>
    </message>
    <message>
        <source>The walk was not straight: %1 % of it went straight ahead, at least %2 % are needed.</source>
        <translation>Der Gang war nicht gerade: %1 % davon gingen geradeaus, mindestens %2 % sind nötig.</translation>
    </message>
    <message>
        <source>Turned %1 degrees about one axis.</source>
        <translation>Um %1 Grad um eine Achse gedreht.</translation>
    </message>
    <message>
        <source>Turned %1 degrees, mostly about one axis (%2 % of the movement).</source>
        <translation>Um %1 Grad gedreht, überwiegend um eine Achse (%2 % der Bewegung).</translation>
    </message>
</context>
<context>
    <name>rehab::ui::CapturePage</name>
    <message>
        <source>Baseline</source>
        <translation>Ausgangsbefund</translation>
    </message>
    <message>
        <source>Pre-treatment</source>
        <translation>Vor der Behandlung</translation>
    </message>
    <message>
        <source>Post-treatment</source>
        <translation>Nach der Behandlung</translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation>Nachkontrolle</translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation>&amp;Aufnehmen</translation>
    </message>
    <message>
        <source>Start recording a session for the selected patient (Ctrl+R)</source>
        <translation>Eine Sitzung für den gewählten Patienten aufnehmen (Strg+R)</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>&amp;Stopp</translation>
    </message>
    <message>
        <source>Stop recording and save the session (Ctrl+T)</source>
        <translation>Aufnahme beenden und die Sitzung speichern (Strg+T)</translation>
    </message>
    <message>
        <source>Res&amp;ume</source>
        <translation>&amp;Fortsetzen</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>Pause the recording: nothing is stored until you resume, and the pause is marked in the session (Ctrl+P)</source>
        <translation>Aufnahme anhalten: Bis zum Fortsetzen wird nichts gespeichert, und die Pause wird in der Sitzung markiert (Strg+P)</translation>
    </message>
    <message>
        <source>&amp;Marker</source>
        <translation>&amp;Markierung</translation>
    </message>
    <message>
        <source>Mark this moment in the recording, e.g. the start of a repetition (M)</source>
        <translation>Diesen Moment in der Aufnahme markieren, z. B. den Beginn einer Wiederholung (M)</translation>
    </message>
    <message>
        <source>The joint angle whose value is shown large; it is always drawn</source>
        <translation>Der Gelenkwinkel, dessen Wert groß angezeigt wird; er wird immer gezeichnet</translation>
    </message>
    <message>
        <source>Session kind:</source>
        <translation>Art der Sitzung:</translation>
    </message>
    <message>
        <source>Joint angle:</source>
        <translation>Gelenkwinkel:</translation>
    </message>
    <message>
        <source>Markers of this recording:</source>
        <translation>Markierungen dieser Aufnahme:</translation>
    </message>
    <message>
        <source>The skeleton could not be sized for a height of %1 m.</source>
        <translation>Das Skelett kann nicht auf eine Körpergröße von %1 m skaliert werden.</translation>
    </message>
    <message>
        <source>Create or choose a patient before recording.</source>
        <translation>Legen Sie vor der Aufnahme einen Patienten an oder wählen Sie einen aus.</translation>
    </message>
    <message>
        <source>No sensor data is arriving; check the sensor source.</source>
        <translation>Es kommen keine Sensordaten an; prüfen Sie die Sensorquelle.</translation>
    </message>
    <message>
        <source>The recording could not be started: %1</source>
        <translation>Die Aufzeichnung konnte nicht gestartet werden: %1</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>Aufnahme läuft...</translation>
    </message>
    <message>
        <source>The session could not be saved completely: %1</source>
        <translation>Die Sitzung konnte nicht vollständig gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Session saved (%1 s).</source>
        <translation>Sitzung gespeichert (%1 s).</translation>
    </message>
    <message>
        <source>The gyroscope bias of some nodes could not be stored: %1</source>
        <translation>Der Gyroskop-Nullpunktfehler einiger Knoten konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>%1  Recording paused</source>
        <translation>%1  Aufnahme angehalten</translation>
    </message>
    <message>
        <source>Recording paused: nothing is stored until you resume.</source>
        <translation>Aufnahme angehalten: Bis zum Fortsetzen wird nichts gespeichert.</translation>
    </message>
    <message>
        <source>%1  Recording resumed</source>
        <translation>%1  Aufnahme fortgesetzt</translation>
    </message>
    <message>
        <source>Marker %1</source>
        <translation>Markierung %1</translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation>%1  %2</translation>
    </message>
    <message>
        <source>%1 set.</source>
        <translation>%1 gesetzt.</translation>
    </message>
    <message>
        <source>No marker set: no sensor data has arrived yet.</source>
        <translation>Keine Markierung gesetzt: Es sind noch keine Sensordaten angekommen.</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>nicht gemessen</translation>
    </message>
    <message>
        <source>Nodes: %1 from %2</source>
        <translation>Knoten: %1 von %2</translation>
    </message>
    <message>
        <source>Nodes: %1 of %2 streaming, %3 lost; worst packet loss %4 %</source>
        <translation>Knoten: %1 von %2 senden, %3 verloren; höchster Paketverlust %4 %</translation>
    </message>
    <message>
        <source>; lowest battery %1 %</source>
        <translation>; niedrigster Akkustand %1 %</translation>
    </message>
    <message>
        <source>Details per node in the Sensors panel</source>
        <translation>Einzelheiten je Knoten im Bereich „Sensoren“</translation>
    </message>
    <message>
        <source>Create a patient to record</source>
        <translation>Für eine Aufnahme einen Patienten anlegen</translation>
    </message>
    <message>
        <source>PAUSED %1</source>
        <translation>ANGEHALTEN %1</translation>
    </message>
    <message>
        <source>● REC %1</source>
        <translation>● AUFN %1</translation>
    </message>
    <message>
        <source>What the next recording is: baseline, before treatment, after treatment or follow-up</source>
        <translation>Was die nächste Aufnahme ist: Ausgangsbefund, vor der Behandlung, nach der Behandlung oder Verlaufskontrolle</translation>
    </message>
    <message>
        <source>%1 rad</source>
        <translation>%1 rad</translation>
    </message>
    <message>
        <source>Simulated patient reaches:</source>
        <translation>Simulierter Patient erreicht:</translation>
    </message>
    <message>
        <source>How much of each exercise&apos;s full range the simulated patient moves through (simulated suit only). Record before treatment at a lower value and after it at a higher one to see a gain in the comparison.</source>
        <translation>Wie viel vom vollen Bewegungsumfang jeder Übung der simulierte Patient durchläuft (nur simulierter Sensoranzug). Nehmen Sie vor der Behandlung mit einem niedrigeren und danach mit einem höheren Wert auf, um im Vergleich eine Verbesserung zu sehen.</translation>
    </message>
    <message>
        <source>Target ranges...</source>
        <translation>Zielbereiche...</translation>
    </message>
    <message>
        <source>Set this patient&apos;s own target range of an angle instead of the normal range</source>
        <translation>Für diesen Patienten einen eigenen Zielbereich eines Winkels statt des Normalbereichs festlegen</translation>
    </message>
    <message>
        <source>Each angle against its normal range, AAOS, both directions (green band; the patient&apos;s target range where one is set); the bar turns orange outside it</source>
        <translation>Jeder Winkel gegen seinen Normalbereich (AAOS) in beiden Richtungen (grünes Band; der Zielbereich des Patienten, wo einer festgelegt ist); außerhalb wird der Balken orange</translation>
    </message>
    <message>
        <source>The protocol could not be remembered for this patient: %1</source>
        <translation>Das Protokoll konnte für diesen Patienten nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Unknown kind</source>
        <translation>Unbekannte Sitzungsart</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ComparisonPage</name>
    <message>
        <source>%1 to %2</source>
        <translation>%1 bis %2</translation>
    </message>
    <message>
        <source>Before:</source>
        <translation>Vorher:</translation>
    </message>
    <message>
        <source>The session measured before the treatment</source>
        <translation>Die vor der Behandlung gemessene Sitzung</translation>
    </message>
    <message>
        <source>After:</source>
        <translation>Nachher:</translation>
    </message>
    <message>
        <source>The session measured after the treatment</source>
        <translation>Die nach der Behandlung gemessene Sitzung</translation>
    </message>
    <message>
        <source>Latest pre/post pair</source>
        <translation>Letztes Vorher-/Nachher-Paar</translation>
    </message>
    <message>
        <source>Compare the latest pre-treatment session with the latest post-treatment session</source>
        <translation>Die letzte Sitzung vor der Behandlung mit der letzten nach der Behandlung vergleichen</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>Before: range (°)</source>
        <translation>Vorher: Umfang (°)</translation>
    </message>
    <message>
        <source>Before: min to max (°)</source>
        <translation>Vorher: Min. bis Max. (°)</translation>
    </message>
    <message>
        <source>After: range (°)</source>
        <translation>Nachher: Umfang (°)</translation>
    </message>
    <message>
        <source>After: min to max (°)</source>
        <translation>Nachher: Min. bis Max. (°)</translation>
    </message>
    <message>
        <source>Change (°)</source>
        <translation>Änderung (°)</translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation>Änderung (%)</translation>
    </message>
    <message>
        <source>Normal range, AAOS (°)</source>
        <translation>Normalbereich, AAOS (°)</translation>
    </message>
    <message>
        <source>Normal reached before</source>
        <translation>Normalbereich erreicht vorher</translation>
    </message>
    <message>
        <source>Normal reached after</source>
        <translation>Normalbereich erreicht nachher</translation>
    </message>
    <message>
        <source>Before / after / normal</source>
        <translation>Vorher / nachher / normal</translation>
    </message>
    <message>
        <source>Curves</source>
        <translation>Kurven</translation>
    </message>
    <message>
        <source>Trend</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation>Winkel:</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>Vorher</translation>
    </message>
    <message>
        <source>After</source>
        <translation>Nachher</translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation>Bewegungsumfang</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>Normal range (AAOS)</source>
        <translation>Normalbereich (AAOS)</translation>
    </message>
    <message>
        <source>%1 · %2 · %3</source>
        <translation>%1 · %2 · %3</translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation> (simuliert)</translation>
    </message>
    <message>
        <source> (interrupted)</source>
        <translation> (unterbrochen)</translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation>Die Sitzungen konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation>Die Sitzung konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Both sessions must belong to the same patient.</source>
        <translation>Beide Sitzungen müssen zum selben Patienten gehören.</translation>
    </message>
    <message>
        <source>This patient has neither a pre-treatment nor a post-treatment session.</source>
        <translation>Dieser Patient hat weder eine Sitzung vor noch nach der Behandlung.</translation>
    </message>
    <message>
        <source>This patient has no pre-treatment session.</source>
        <translation>Dieser Patient hat keine Sitzung vor der Behandlung.</translation>
    </message>
    <message>
        <source>This patient has no post-treatment session.</source>
        <translation>Dieser Patient hat keine Sitzung nach der Behandlung.</translation>
    </message>
    <message>
        <source>Record one (choose the session kind before recording) or pick two sessions above.</source>
        <translation>Nehmen Sie eine auf (die Art der Sitzung vor der Aufnahme wählen) oder wählen Sie oben zwei Sitzungen.</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page.</source>
        <translation>Wählen Sie einen Patienten auf der Seite „Patienten“.</translation>
    </message>
    <message>
        <source>A comparison needs two sessions of this patient; %1 recorded so far.</source>
        <translation>Ein Vergleich braucht zwei Sitzungen dieses Patienten; bisher aufgenommen: %1.</translation>
    </message>
    <message>
        <source>Choose a session before and a session after.</source>
        <translation>Wählen Sie eine Sitzung vorher und eine nachher.</translation>
    </message>
    <message>
        <source>Choose two different sessions.</source>
        <translation>Wählen Sie zwei verschiedene Sitzungen.</translation>
    </message>
    <message>
        <source>The sessions could not be compared: %1</source>
        <translation>Die Sitzungen konnten nicht verglichen werden: %1</translation>
    </message>
    <message>
        <source>The two sessions have no angle in common.</source>
        <translation>Die beiden Sitzungen haben keinen gemeinsamen Winkel.</translation>
    </message>
    <message>
        <source>%1 angles measured in both sessions. Before: %2. After: %3.</source>
        <translation>%1 Winkel in beiden Sitzungen gemessen. Vorher: %2. Nachher: %3.</translation>
    </message>
    <message>
        <source>SIMULATED DATA: both sessions come from the simulated sensor suit. These numbers are not measurements of the patient.</source>
        <translation>SIMULIERTE DATEN: Beide Sitzungen stammen vom simulierten Sensoranzug. Diese Zahlen sind keine Messungen am Patienten.</translation>
    </message>
    <message>
        <source>SIMULATED DATA: the session before comes from the simulated sensor suit; its numbers are not measurements of the patient.</source>
        <translation>SIMULIERTE DATEN: Die Sitzung vorher stammt vom simulierten Sensoranzug; ihre Zahlen sind keine Messungen am Patienten.</translation>
    </message>
    <message>
        <source>SIMULATED DATA: the session after comes from the simulated sensor suit; its numbers are not measurements of the patient.</source>
        <translation>SIMULIERTE DATEN: Die Sitzung nachher stammt vom simulierten Sensoranzug; ihre Zahlen sind keine Messungen am Patienten.</translation>
    </message>
    <message>
        <source>Minimum moved by %1°, maximum by %2°.</source>
        <translation>Minimum verschoben um %1°, Maximum um %2°.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Normal (AAOS)</source>
        <translation>Normal (AAOS)</translation>
    </message>
    <message>
        <source>No angle to draw</source>
        <translation>Kein Winkel zum Zeichnen</translation>
    </message>
    <message>
        <source>The curves could not be read: %1</source>
        <translation>Die Kurven konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>%1: these sessions stored no curve, only their ranges</source>
        <translation>%1: Diese Sitzungen haben keine Kurve gespeichert, nur ihre Umfänge</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>The trend could not be read: %1</source>
        <translation>Der Verlauf konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>%1: range of motion per session</source>
        <translation>%1: Bewegungsumfang je Sitzung</translation>
    </message>
    <message>
        <source>Session date</source>
        <translation>Datum der Sitzung</translation>
    </message>
    <message>
        <source>The range before was under %1°: a percentage of it would mostly measure noise. The change in degrees is shown.</source>
        <translation>Der Bereich vorher war kleiner als %1°: ein Prozentwert davon würde vor allem Messrauschen messen. Die Änderung in Grad wird angezeigt.</translation>
    </message>
    <message numerus="yes">
        <source>%n interrupted or very short session(s) (under %1 s) left out.</source>
        <translation>
            <numerusform>%n unterbrochene oder sehr kurze Sitzung (unter %1 s) ausgelassen.</numerusform>
            <numerusform>%n unterbrochene oder sehr kurze Sitzungen (unter %1 s) ausgelassen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Largest changes:</source>
        <translation>Größte Änderungen:</translation>
    </message>
    <message>
        <source>Affected side (right), largest changes first:</source>
        <translation>Betroffene Seite (rechts), größte Änderungen zuerst:</translation>
    </message>
    <message>
        <source>Affected side (left), largest changes first:</source>
        <translation>Betroffene Seite (links), größte Änderungen zuerst:</translation>
    </message>
    <message numerus="yes">
        <source>Show all angles (%n did not move)</source>
        <translation>
            <numerusform>Alle Winkel zeigen (%n hat sich nicht bewegt)</numerusform>
            <numerusform>Alle Winkel zeigen (%n haben sich nicht bewegt)</numerusform>
        </translation>
    </message>
    <message>
        <source>not performed (%1°)</source>
        <translation>nicht ausgeführt (%1°)</translation>
    </message>
    <message>
        <source>This movement was performed in one of the two sessions only: the sessions are not comparable for this angle.</source>
        <translation>Diese Bewegung wurde nur in einer der beiden Sitzungen ausgeführt: Für diesen Winkel sind die Sitzungen nicht vergleichbar.</translation>
    </message>
    <message>
        <source>Left / right</source>
        <translation>Links / rechts</translation>
    </message>
    <message>
        <source>Affected side:</source>
        <translation>Betroffene Seite:</translation>
    </message>
    <message>
        <source>The side the treatment is for; the other side is the patient&apos;s own reference. Chosen here for this comparison only.</source>
        <translation>Die Seite, die behandelt wird; die andere Seite ist die eigene Referenz des Patienten. Hier nur für diesen Vergleich gewählt.</translation>
    </message>
    <message>
        <source>As in the patient record</source>
        <translation>Wie in der Patientenakte</translation>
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
        <source>Neither (left and right side by side)</source>
        <translation>Keine (links und rechts nebeneinander)</translation>
    </message>
    <message>
        <source>Angle (affected side)</source>
        <translation>Winkel (betroffene Seite)</translation>
    </message>
    <message>
        <source>Affected before (°)</source>
        <translation>Betroffen vorher (°)</translation>
    </message>
    <message>
        <source>Unaffected before (°)</source>
        <translation>Nicht betroffen vorher (°)</translation>
    </message>
    <message>
        <source>Affected after (°)</source>
        <translation>Betroffen nachher (°)</translation>
    </message>
    <message>
        <source>Unaffected after, reference (°)</source>
        <translation>Nicht betroffen nachher, Referenz (°)</translation>
    </message>
    <message>
        <source>Affected − unaffected after (°)</source>
        <translation>Betroffen − nicht betroffen nachher (°)</translation>
    </message>
    <message>
        <source>Affected of reference after (%)</source>
        <translation>Betroffen im Verhältnis zur Referenz nachher (%)</translation>
    </message>
    <message>
        <source>Left before (°)</source>
        <translation>Links vorher (°)</translation>
    </message>
    <message>
        <source>Right before (°)</source>
        <translation>Rechts vorher (°)</translation>
    </message>
    <message>
        <source>Left after (°)</source>
        <translation>Links nachher (°)</translation>
    </message>
    <message>
        <source>Right after (°)</source>
        <translation>Rechts nachher (°)</translation>
    </message>
    <message>
        <source>Left − right after (°)</source>
        <translation>Links − rechts nachher (°)</translation>
    </message>
    <message>
        <source>Left of right after (%)</source>
        <translation>Links im Verhältnis zu rechts nachher (%)</translation>
    </message>
    <message>
        <source>No affected side set: left and right side by side.</source>
        <translation>Keine betroffene Seite festgelegt: links und rechts nebeneinander.</translation>
    </message>
    <message>
        <source>Reference: the unaffected right side.</source>
        <translation>Referenz: die nicht betroffene rechte Seite.</translation>
    </message>
    <message>
        <source>Reference: the unaffected left side.</source>
        <translation>Referenz: die nicht betroffene linke Seite.</translation>
    </message>
    <message>
        <source>No motion was measured and moved on both sides.</source>
        <translation>Keine auf beiden Seiten gemessene Bewegung wurde ausgeführt.</translation>
    </message>
    <message>
        <source>Ranges of motion; motions that moved less than %1° on both sides in both sessions are left out.</source>
        <translation>Bewegungsausmaße; Bewegungen, die sich in beiden Sitzungen auf beiden Seiten um weniger als %1° bewegten, sind ausgelassen.</translation>
    </message>
    <message numerus="yes">
        <source>Compared by protocol step: %n movement(s), each over its own step in each session. Before: %1. After: %2.</source>
        <translation>
            <numerusform>Nach Protokollschritt verglichen: %n Bewegung, jede über ihren eigenen Schritt in jeder Sitzung. Vorher: %1. Nachher: %2.</numerusform>
            <numerusform>Nach Protokollschritt verglichen: %n Bewegungen, jede über ihren eigenen Schritt in jeder Sitzung. Vorher: %1. Nachher: %2.</numerusform>
        </translation>
    </message>
    <message>
        <source>not performed</source>
        <translation>nicht ausgeführt</translation>
    </message>
    <message>
        <source>The other side could not be read: %1</source>
        <translation>Die andere Seite konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>By protocol step: each side over the step of its movement, or over the other side&apos;s step when the protocol does not ask for it.</source>
        <translation>Nach Protokollschritt: jede Seite über den Schritt ihrer Bewegung oder, wenn das Protokoll sie nicht verlangt, über den Schritt der anderen Seite.</translation>
    </message>
    <message>
        <source>Whole sessions (not both recorded with a protocol).</source>
        <translation>Ganze Sitzungen (nicht beide mit einem Protokoll aufgezeichnet).</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
    <message>
        <source>Range of motion per protocol step, each session over its own step (°)</source>
        <translation>Bewegungsumfang je Protokollschritt, jede Sitzung über ihren eigenen Schritt (°)</translation>
    </message>
    <message>
        <source>Range of motion per angle, whole sessions (°)</source>
        <translation>Bewegungsumfang je Winkel, ganze Sitzungen (°)</translation>
    </message>
    <message>
        <source>Range of motion of the angles that moved at least %1°, whole sessions (°)</source>
        <translation>Bewegungsumfang der Winkel, die sich um mindestens %1° bewegten, ganze Sitzungen (°)</translation>
    </message>
    <message>
        <source>%1, whole sessions (time from each session&apos;s start; not both recorded with a protocol)</source>
        <translation>%1, ganze Sitzungen (Zeit ab Beginn jeder Sitzung; nicht beide mit einem Protokoll aufgezeichnet)</translation>
    </message>
    <message>
        <source>%1, its protocol step (time from the step&apos;s start); not performed before</source>
        <translation>%1, sein Protokollschritt (Zeit ab Beginn des Schritts); vorher nicht ausgeführt</translation>
    </message>
    <message>
        <source>%1, its protocol step (time from the step&apos;s start); not performed after</source>
        <translation>%1, sein Protokollschritt (Zeit ab Beginn des Schritts); nachher nicht ausgeführt</translation>
    </message>
    <message>
        <source>%1, protocol step %2 before and step %3 after (time from the step&apos;s start)</source>
        <translation>%1, Protokollschritt %2 vorher und Schritt %3 nachher (Zeit ab Beginn des Schritts)</translation>
    </message>
    <message>
        <source>Compared over the whole sessions: the session after was recorded without a protocol, so the steps cannot be paired.</source>
        <translation>Über die ganzen Sitzungen verglichen: Die Sitzung nachher wurde ohne Protokoll aufgezeichnet, daher lassen sich die Schritte nicht paaren.</translation>
    </message>
    <message>
        <source>Compared over the whole sessions: the session before was recorded without a protocol, so the steps cannot be paired.</source>
        <translation>Über die ganzen Sitzungen verglichen: Die Sitzung vorher wurde ohne Protokoll aufgezeichnet, daher lassen sich die Schritte nicht paaren.</translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation>Umfang (°)</translation>
    </message>
    <message>
        <source>Reading the curves of %1...</source>
        <translation>Die Kurven von %1 werden gelesen …</translation>
    </message>
    <message>
        <source>Reading the trend of %1...</source>
        <translation>Der Verlauf von %1 wird gelesen …</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ExportDialog</name>
    <message>
        <source>Joint angles (CSV)</source>
        <translation>Gelenkwinkel (CSV)</translation>
    </message>
    <message>
        <source>Raw sensor recording (CSV, re-importable)</source>
        <translation>Rohe Sensoraufzeichnung (CSV, wieder importierbar)</translation>
    </message>
    <message>
        <source>Skeleton motion (BVH, for Blender)</source>
        <translation>Skelettbewegung (BVH, für Blender)</translation>
    </message>
    <message>
        <source>Joint centres and angles (C3D)</source>
        <translation>Gelenkzentren und Winkel (C3D)</translation>
    </message>
    <message>
        <source>OpenSense orientations (.sto)</source>
        <translation>OpenSense-Orientierungen (.sto)</translation>
    </message>
    <message>
        <source>OpenSim joint angles (.mot)</source>
        <translation>OpenSim-Gelenkwinkel (.mot)</translation>
    </message>
    <message>
        <source>One column per clinical angle, in degrees, as the angles command writes it.</source>
        <translation>Eine Spalte je klinischem Winkel, in Grad, wie der Befehl angles sie schreibt.</translation>
    </message>
    <message>
        <source>Every sample of every node, with the calibration phases: import it again or process it elsewhere.</source>
        <translation>Jeder Messwert jedes Knotens, mit den Kalibrierphasen: erneut importieren oder anderswo verarbeiten.</translation>
    </message>
    <message>
        <source>The skeleton scaled to the patient&apos;s height, with the rotation of every joint per frame.</source>
        <translation>Das Skelett auf die Körpergröße des Patienten skaliert, mit der Drehung jedes Gelenks je Bild.</translation>
    </message>
    <message>
        <source>Joint centres in millimetres and the clinical angles as angle points (POINT:ANGLES, degrees), for gait analysis software.</source>
        <translation>Gelenkzentren in Millimetern und die klinischen Winkel als Winkelpunkte (POINT:ANGLES, Grad), für Ganganalyse-Software.</translation>
    </message>
    <message>
        <source>One quaternion column per sensor (pelvis_imu, radius_r_imu, ...) for OpenSense&apos;s IMU inverse kinematics.</source>
        <translation>Eine Quaternionen-Spalte je Sensor (pelvis_imu, radius_r_imu, ...) für die IMU-Inverskinematik von OpenSense.</translation>
    </message>
    <message>
        <source>The clinical angles under OpenSim coordinate names, in degrees.</source>
        <translation>Die klinischen Winkel unter OpenSim-Koordinatennamen, in Grad.</translation>
    </message>
    <message>
        <source>Export session %1</source>
        <translation>Sitzung %1 exportieren</translation>
    </message>
    <message>
        <source>Pseudonymise (no name, no date of birth in the file)</source>
        <translation>Pseudonymisieren (kein Name, kein Geburtsdatum in der Datei)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Export session to</source>
        <translation>Sitzung exportieren nach</translation>
    </message>
    <message>
        <source>Choose the file to write.</source>
        <translation>Wählen Sie die Datei, die geschrieben werden soll.</translation>
    </message>
    <message>
        <source>The export failed: %1</source>
        <translation>Der Export ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Wrote %1 (%2 rows).</source>
        <translation>%1 geschrieben (%2 Zeilen).</translation>
    </message>
    <message>
        <source>Session %1 exported to %2</source>
        <translation>Sitzung %1 nach %2 exportiert</translation>
    </message>
    <message>
        <source>Exporting... (a long session takes a while; the window stays usable)</source>
        <translation>Wird exportiert ... (eine lange Sitzung dauert eine Weile; das Fenster bleibt bedienbar)</translation>
    </message>
    <message>
        <source>Session:</source>
        <translation>Sitzung:</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ImportDialog</name>
    <message>
        <source>Import recording</source>
        <translation>Aufzeichnung importieren</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>A raw recording CSV (rehabmotion-raw 1)</source>
        <translation>Eine Rohaufzeichnung als CSV (rehabmotion-raw 1)</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>Ausgangsbefund</translation>
    </message>
    <message>
        <source>Pre-treatment</source>
        <translation>Vor der Behandlung</translation>
    </message>
    <message>
        <source>Post-treatment</source>
        <translation>Nach der Behandlung</translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation>Nachkontrolle</translation>
    </message>
    <message>
        <source>Imported recording</source>
        <translation>Importierte Aufzeichnung</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
    <message>
        <source>Patient:</source>
        <translation>Patient:</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Kind:</source>
        <translation>Art:</translation>
    </message>
    <message>
        <source>Exercise:</source>
        <translation>Übung:</translation>
    </message>
    <message>
        <source>Import a raw recording</source>
        <translation>Eine Rohaufzeichnung importieren</translation>
    </message>
    <message>
        <source>Raw recordings (*.csv);;All files (*)</source>
        <translation>Rohaufzeichnungen (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Choose the raw recording to import.</source>
        <translation>Wählen Sie die Rohaufzeichnung, die importiert werden soll.</translation>
    </message>
    <message>
        <source>Nothing was stored. %1</source>
        <translation>Es wurde nichts gespeichert. %1</translation>
    </message>
    <message>
        <source>Stored as session %1: %2 samples, %3 angles.</source>
        <translation>Als Sitzung %1 gespeichert: %2 Messwerte, %3 Winkel.</translation>
    </message>
    <message>
        <source>The file holds SIMULATED data; the session says so.</source>
        <translation>Die Datei enthält SIMULIERTE Daten; die Sitzung weist darauf hin.</translation>
    </message>
    <message>
        <source>Recording imported as session %1</source>
        <translation>Aufzeichnung als Sitzung %1 importiert</translation>
    </message>
    <message>
        <source>Importing... (a long recording takes a while; the window stays usable)</source>
        <translation>Wird importiert ... (eine lange Aufnahme dauert eine Weile; das Fenster bleibt bedienbar)</translation>
    </message>
</context>
<context>
    <name>rehab::ui::KeyboardShortcutsDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>Shortcut</source>
        <translation>Tastenkürzel</translation>
    </message>
</context>
<context>
    <name>rehab::ui::MagCalibrationDialog</name>
    <message>
        <source> (simulated node)</source>
        <translation> (simulierter Knoten)</translation>
    </message>
    <message>
        <source>Calibrate magnetometer: %1%2</source>
        <translation>Magnetometer kalibrieren: %1%2</translation>
    </message>
    <message>
        <source>Node: %1%2</source>
        <translation>Knoten: %1%2</translation>
    </message>
    <message>
        <source>Rotate the sensor slowly around all axes, away from metal, until the bar is full; then press Finish.</source>
        <translation>Drehen Sie den Sensor langsam um alle Achsen, fern von Metall, bis der Balken voll ist; drücken Sie dann „Fertig“.</translation>
    </message>
    <message>
        <source>Try again</source>
        <translation>Erneut versuchen</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Directions covered: %1 % (%2 readings)</source>
        <translation>Abgedeckte Richtungen: %1 % (%2 Messwerte)</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>Nicht kalibriert: %1</translation>
    </message>
    <message>
        <source>Calibrated. Hard iron: (%1, %2, %3) µT. Field strength: %4 µT. Spread of the field strength: %5 % raw -&gt; %6 % corrected. Directions covered: %7 %. Condition number: %8.</source>
        <translation>Kalibriert. Hart-Eisen-Versatz: (%1, %2, %3) µT. Feldstärke: %4 µT. Streuung der Feldstärke: %5 % roh -&gt; %6 % korrigiert. Abgedeckte Richtungen: %7 %. Konditionszahl: %8.</translation>
    </message>
    <message>
        <source>Stored and applied to the running session.</source>
        <translation>Gespeichert und auf die laufende Sitzung angewendet.</translation>
    </message>
    <message>
        <source>Applied to the running session, but it could not be stored: %1</source>
        <translation>Auf die laufende Sitzung angewendet, konnte aber nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>rehab::ui::MainWindow</name>
    <message>
        <source>Samples of further unknown nodes are ignored. Assign the suit&apos;s nodes on the Sensors page.</source>
        <translation>Samples weiterer unbekannter Knoten werden ignoriert. Ordnen Sie die Knoten des Anzugs auf der Seite Sensoren zu.</translation>
    </message>
    <message>
        <source>Unknown node %1 ignored. Assign it to a segment on the Sensors page to use it.</source>
        <translation>Unbekannter Knoten %1 ignoriert. Ordnen Sie ihn auf der Seite Sensoren einem Segment zu, um ihn zu verwenden.</translation>
    </message>
    <message>
        <source>Clinician: %1</source>
        <translation>Therapeut: %1</translation>
    </message>
    <message>
        <source>Named in the audit log; taken from the environment variable REHAB_CLINICIAN</source>
        <translation>Wird im Audit-Protokoll genannt; aus der Umgebungsvariablen REHAB_CLINICIAN</translation>
    </message>
    <message>
        <source>Named in the audit log; change it in File &gt; Settings</source>
        <translation>Wird im Audit-Protokoll genannt; änderbar unter Datei &gt; Einstellungen</translation>
    </message>
    <message>
        <source>Named in the audit log; the login name, as no clinician is set in File &gt; Settings</source>
        <translation>Wird im Audit-Protokoll genannt; der Anmeldename, da unter Datei &gt; Einstellungen kein Therapeut eingetragen ist</translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation>RehabMotion</translation>
    </message>
    <message>
        <source>&amp;New patient...</source>
        <translation>&amp;Neuer Patient...</translation>
    </message>
    <message>
        <source>Create a patient record</source>
        <translation>Eine Patientenakte anlegen</translation>
    </message>
    <message>
        <source>&amp;Export session summary (CSV)...</source>
        <translation>Sitzungszusammenfassung &amp;exportieren (CSV)...</translation>
    </message>
    <message>
        <source>Write the ranges of the selected session to a CSV file</source>
        <translation>Die Bewegungsumfänge der gewählten Sitzung in eine CSV-Datei schreiben</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;About RehabMotion</source>
        <translation>Ü&amp;ber RehabMotion</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>&amp;Sitzung</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Patient: </source>
        <translation>Patient: </translation>
    </message>
    <message>
        <source>The patient whose session is recorded</source>
        <translation>Der Patient, dessen Sitzung aufgenommen wird</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>Datenbank: %1</translation>
    </message>
    <message>
        <source>Select a session in the list first.</source>
        <translation>Wählen Sie zuerst eine Sitzung in der Liste aus.</translation>
    </message>
    <message>
        <source>Export session summary</source>
        <translation>Sitzungszusammenfassung exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>Exportiert nach %1</translation>
    </message>
    <message>
        <source>SIMULATED DATA: %1. Nothing shown here is a measurement of a patient.</source>
        <translation>SIMULIERTE DATEN: %1. Nichts hier ist eine Messung an einem Patienten.</translation>
    </message>
    <message>
        <source>Sensor source: %1</source>
        <translation>Sensorquelle: %1</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Sensors</source>
        <translation>&amp;Sensoren</translation>
    </message>
    <message>
        <source>Show or hide the sensor nodes and their calibration</source>
        <translation>Sensorknoten und ihre Kalibrierung ein- oder ausblenden</translation>
    </message>
    <message>
        <source>&amp;Settings...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <source>Language, units, database, sampling rate, clinic and report details</source>
        <translation>Sprache, Einheiten, Datenbank, Abtastrate, Praxis- und Berichtsangaben</translation>
    </message>
    <message>
        <source>Close RehabMotion</source>
        <translation>RehabMotion schließen</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>List the keyboard shortcuts</source>
        <translation>Die Tastenkürzel auflisten</translation>
    </message>
    <message>
        <source>Version, licences and the method</source>
        <translation>Version, Lizenzen und Methode</translation>
    </message>
    <message>
        <source>Export session &amp;data...</source>
        <translation>Sitzungs&amp;daten exportieren...</translation>
    </message>
    <message>
        <source>Write the selected session as CSV, raw CSV, BVH, C3D or OpenSim files</source>
        <translation>Die gewählte Sitzung als CSV-, Roh-CSV-, BVH-, C3D- oder OpenSim-Dateien schreiben</translation>
    </message>
    <message>
        <source>Choose a session on the Patients page first.</source>
        <translation>Wählen Sie zuerst auf der Seite „Patienten“ eine Sitzung.</translation>
    </message>
    <message>
        <source>&amp;Import recording...</source>
        <translation>Aufzeichnung &amp;importieren...</translation>
    </message>
    <message>
        <source>Import a raw recording CSV as a new session of the patient</source>
        <translation>Eine Rohaufzeichnung (CSV) als neue Sitzung des Patienten importieren</translation>
    </message>
    <message>
        <source>Choose or create a patient first.</source>
        <translation>Wählen oder erstellen Sie zuerst einen Patienten.</translation>
    </message>
    <message>
        <source>Export &amp;report...</source>
        <translation>&amp;Bericht exportieren...</translation>
    </message>
    <message>
        <source>Preview and save the PDF report of the selected session, or of the comparison shown</source>
        <translation>PDF-Bericht der gewählten Sitzung oder des gezeigten Vergleichs ansehen und speichern</translation>
    </message>
    <message>
        <source>Find, create and edit patients and see their sessions</source>
        <translation>Patienten suchen, anlegen und bearbeiten und ihre Sitzungen sehen</translation>
    </message>
    <message>
        <source>Assign the sensor nodes to body segments</source>
        <translation>Die Sensorknoten den Körpersegmenten zuordnen</translation>
    </message>
    <message>
        <source>Calibrate, watch and record the patient moving</source>
        <translation>Kalibrieren, die Bewegung des Patienten ansehen und aufzeichnen</translation>
    </message>
    <message>
        <source>Play a recorded session back</source>
        <translation>Eine aufgezeichnete Sitzung abspielen</translation>
    </message>
    <message>
        <source>Compare two sessions of the patient</source>
        <translation>Zwei Sitzungen des Patienten vergleichen</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patienten</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Erfassung</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <source>Source: %1 (simulated)</source>
        <translation>Quelle: %1 (simuliert)</translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation>Quelle: %1</translation>
    </message>
    <message>
        <source>Where the sensor samples come from</source>
        <translation>Woher die Sensordaten kommen</translation>
    </message>
    <message>
        <source>Where patients and sessions are stored; change it in File &gt; Settings</source>
        <translation>Wo Patienten und Sitzungen gespeichert werden; ändern unter Datei &gt; Einstellungen</translation>
    </message>
    <message>
        <source>Whether a session is being recorded</source>
        <translation>Ob gerade eine Sitzung aufgezeichnet wird</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>Keine Aufnahme</translation>
    </message>
    <message>
        <source>Recording paused</source>
        <translation>Aufnahme angehalten</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Wird aufgezeichnet</translation>
    </message>
    <message>
        <source>Settings saved. Restart RehabMotion for the new language, database or sampling rate to take effect.</source>
        <translation>Einstellungen gespeichert. Starten Sie RehabMotion neu, damit die neue Sprache, Datenbank oder Abtastrate gilt.</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>Einstellungen gespeichert.</translation>
    </message>
    <message>
        <source>Select a session, or show a comparison, to report on.</source>
        <translation>Wählen Sie eine Sitzung oder zeigen Sie einen Vergleich, um einen Bericht zu erstellen.</translation>
    </message>
    <message>
        <source>%1: session of %2</source>
        <translation>%1: Sitzung vom %2</translation>
    </message>
    <message>
        <source>Recovered recordings</source>
        <translation>Wiederhergestellte Aufnahmen</translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s) ended unexpectedly last time. What was stored is kept: the session is marked as interrupted, with its ranges computed from the stored samples.</source>
        <translation>
            <numerusform>%n Aufnahme endete beim letzten Mal unerwartet. Das Gespeicherte bleibt erhalten: Die Sitzung ist als unterbrochen markiert, ihre Bewegungsumfänge wurden aus den gespeicherten Messwerten berechnet.</numerusform>
            <numerusform>%n Aufnahmen endeten beim letzten Mal unerwartet. Das Gespeicherte bleibt erhalten: Die Sitzungen sind als unterbrochen markiert, ihre Bewegungsumfänge wurden aus den gespeicherten Messwerten berechnet.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n interrupted recording(s) recovered.</source>
        <translation>
            <numerusform>%n unterbrochene Aufnahme wiederhergestellt.</numerusform>
            <numerusform>%n unterbrochene Aufnahmen wiederhergestellt.</numerusform>
        </translation>
    </message>
    <message>
        <source>Recording in progress</source>
        <translation>Aufnahme läuft</translation>
    </message>
    <message>
        <source>A recording is running. Stop it and save the session before closing RehabMotion?</source>
        <translation>Eine Aufnahme läuft. Aufnahme beenden und die Sitzung speichern, bevor RehabMotion geschlossen wird?</translation>
    </message>
    <message>
        <source>Stop and save</source>
        <translation>Beenden und speichern</translation>
    </message>
    <message>
        <source>Keep recording</source>
        <translation>Weiter aufnehmen</translation>
    </message>
    <message>
        <source>&amp;Messages...</source>
        <translation>&amp;Meldungen...</translation>
    </message>
    <message>
        <source>The status bar&apos;s messages of this run, to read again one that was cut or went by</source>
        <translation>Die Meldungen der Statusleiste seit dem Programmstart, um eine abgeschnittene oder verschwundene noch einmal zu lesen</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Meldungen</translation>
    </message>
    <message>
        <source>Before: session %1</source>
        <translation>Vorher: Sitzung %1</translation>
    </message>
    <message>
        <source>After: session %1</source>
        <translation>Nachher: Sitzung %1</translation>
    </message>
</context>
<context>
    <name>rehab::ui::MessageLogDialog</name>
    <message>
        <source>Messages</source>
        <translation>Meldungen</translation>
    </message>
    <message>
        <source>The status bar&apos;s messages since the program started, newest first (the last %1).</source>
        <translation>Die Meldungen der Statusleiste seit dem Programmstart, die neueste zuerst (die letzten %1).</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <source>Forget the messages listed (they are not stored anywhere)</source>
        <translation>Die aufgeführten Meldungen verwerfen (sie werden nirgends gespeichert)</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>rehab::ui::NodePanel</name>
    <message>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <source>Calibrate magnetometer...</source>
        <translation>Magnetometer kalibrieren...</translation>
    </message>
    <message>
        <source>Collect magnetometer readings while the selected node is turned in all directions, and fit its hard- and soft-iron correction</source>
        <translation>Magnetometer-Messwerte sammeln, während der gewählte Knoten in alle Richtungen gedreht wird, und seine Hart- und Weicheisen-Korrektur anpassen</translation>
    </message>
</context>
<context>
    <name>rehab::ui::NodeStatusModel</name>
    <message>
        <source>Node</source>
        <translation>Knoten</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>Segment</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Packet loss</source>
        <translation>Paketverlust</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Akku</translation>
    </message>
    <message>
        <source>Last calibrated</source>
        <translation>Zuletzt kalibriert</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation>nicht lesbar</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>Signal</source>
        <translation>Signal</translation>
    </message>
    <message>
        <source>not assigned</source>
        <translation>nicht zugeordnet</translation>
    </message>
    <message>
        <source>%1 dBm</source>
        <translation>%1 dBm</translation>
    </message>
</context>
<context>
    <name>rehab::ui::PatientDialog</name>
    <message>
        <source>New patient</source>
        <translation>Neuer Patient</translation>
    </message>
    <message>
        <source>e.g. P-2026-0042</source>
        <translation>z. B. P-2026-0042</translation>
    </message>
    <message>
        <source>Known</source>
        <translation>Bekannt</translation>
    </message>
    <message>
        <source>Body height sets the segment lengths of the skeleton.</source>
        <translation>Die Körpergröße bestimmt die Segmentlängen des Skeletts.</translation>
    </message>
    <message>
        <source>Clinic ID</source>
        <translation>Klinik-ID</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>Geburtsdatum</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Körpergröße</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Clinic ID is required.</source>
        <translation>Die Klinik-ID ist erforderlich.</translation>
    </message>
    <message>
        <source>Name is required.</source>
        <translation>Der Name ist erforderlich.</translation>
    </message>
    <message>
        <source>Date of birth cannot be in the future.</source>
        <translation>Das Geburtsdatum darf nicht in der Zukunft liegen.</translation>
    </message>
    <message>
        <source>Date of birth cannot be before 1900.</source>
        <translation>Das Geburtsdatum darf nicht vor 1900 liegen.</translation>
    </message>
    <message>
        <source>Height must be between 0.5 and 2.5 m.</source>
        <translation>Die Körpergröße muss zwischen 0,5 und 2,5 m liegen.</translation>
    </message>
    <message>
        <source>Weight must be between 2 and 400 kg.</source>
        <translation>Das Gewicht muss zwischen 2 und 400 kg liegen.</translation>
    </message>
    <message>
        <source>Sex is not one of the known values.</source>
        <translation>Das Geschlecht ist keiner der bekannten Werte.</translation>
    </message>
    <message>
        <source>Affected side is not one of the known values.</source>
        <translation>Die betroffene Seite ist keiner der bekannten Werte.</translation>
    </message>
    <message>
        <source>The clinic&apos;s own identifier of the patient; must be unique.</source>
        <translation>Die klinikeigene Kennung des Patienten; muss eindeutig sein.</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <source>Female</source>
        <translation>Weiblich</translation>
    </message>
    <message>
        <source>Male</source>
        <translation>Männlich</translation>
    </message>
    <message>
        <source>Diverse</source>
        <translation>Divers</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>nicht erfasst</translation>
    </message>
    <message>
        <source>Leave at &quot;not recorded&quot; when the weight is unknown.</source>
        <translation>Bei unbekanntem Gewicht auf „nicht erfasst“ lassen.</translation>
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
        <source>Both</source>
        <translation>Beidseitig</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Keine</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Geschlecht</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Gewicht</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>Betroffene Seite</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>Diagnose</translation>
    </message>
    <message>
        <source>Edit patient %1</source>
        <translation>Patient %1 bearbeiten</translation>
    </message>
    <message>
        <source>Another patient already has the clinic ID %1.</source>
        <translation>Ein anderer Patient hat bereits die Klinik-ID %1.</translation>
    </message>
    <message>
        <source>Please correct the fields marked in red.</source>
        <translation>Bitte korrigieren Sie die rot markierten Felder.</translation>
    </message>
    <message>
        <source>The patient was not saved: %1</source>
        <translation>Der Patient wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source> in</source>
        <translation> in</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> cm</translation>
    </message>
    <message>
        <source> ft</source>
        <translation> ft</translation>
    </message>
    <message>
        <source>Height must be between 1 ft 8 in and 8 ft 2 in.</source>
        <translation>Die Körpergröße muss zwischen 1 ft 8 in und 8 ft 2 in liegen.</translation>
    </message>
    <message>
        <source>Height is in centimetres and must be between 50 and 250 cm: for %1 m, type %2.</source>
        <translation>Die Körpergröße wird in Zentimetern angegeben und muss zwischen 50 und 250 cm liegen: für %1 m geben Sie %2 ein.</translation>
    </message>
    <message>
        <source>Height must be between 50 and 250 cm.</source>
        <translation>Die Körpergröße muss zwischen 50 und 250 cm liegen.</translation>
    </message>
    <message>
        <source>The date of birth %1 is in the future (today is %2).</source>
        <translation>Das Geburtsdatum %1 liegt in der Zukunft (heute ist der %2).</translation>
    </message>
</context>
<context>
    <name>rehab::ui::PatientsPage</name>
    <message>
        <source>female</source>
        <translation>weiblich</translation>
    </message>
    <message>
        <source>male</source>
        <translation>männlich</translation>
    </message>
    <message>
        <source>diverse</source>
        <translation>divers</translation>
    </message>
    <message>
        <source>sex not recorded</source>
        <translation>Geschlecht nicht erfasst</translation>
    </message>
    <message>
        <source>affected side: left</source>
        <translation>betroffene Seite: links</translation>
    </message>
    <message>
        <source>affected side: right</source>
        <translation>betroffene Seite: rechts</translation>
    </message>
    <message>
        <source>affected side: both</source>
        <translation>betroffene Seite: beide</translation>
    </message>
    <message>
        <source>no affected side</source>
        <translation>keine betroffene Seite</translation>
    </message>
    <message>
        <source>affected side not recorded</source>
        <translation>betroffene Seite nicht erfasst</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Wird aufgezeichnet</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>Unterbrochen</translation>
    </message>
    <message>
        <source>Complete</source>
        <translation>Vollständig</translation>
    </message>
    <message>
        <source>%1 %2–%3°</source>
        <translation>%1 %2–%3°</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patienten</translation>
    </message>
    <message>
        <source>&amp;New...</source>
        <translation>&amp;Neu...</translation>
    </message>
    <message>
        <source>Create a patient record</source>
        <translation>Eine Patientenakte anlegen</translation>
    </message>
    <message>
        <source>&amp;Edit...</source>
        <translation>&amp;Bearbeiten...</translation>
    </message>
    <message>
        <source>Change the selected patient&apos;s record</source>
        <translation>Die Akte des gewählten Patienten ändern</translation>
    </message>
    <message>
        <source>&amp;Delete...</source>
        <translation>&amp;Löschen...</translation>
    </message>
    <message>
        <source>Delete the selected patient with all of their sessions and recordings</source>
        <translation>Den gewählten Patienten mit allen Sitzungen und Aufzeichnungen löschen</translation>
    </message>
    <message>
        <source>Sessions (double-click to replay; select two to compare)</source>
        <translation>Sitzungen (Doppelklick zur Wiedergabe; zwei auswählen zum Vergleichen)</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <source>Largest ranges</source>
        <translation>Größte Bewegungsumfänge</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>&amp;Replay</source>
        <translation>&amp;Wiedergabe</translation>
    </message>
    <message>
        <source>Play the selected session back on the Replay page</source>
        <translation>Die gewählte Sitzung auf der Seite „Wiedergabe“ abspielen</translation>
    </message>
    <message>
        <source>&amp;Compare</source>
        <translation>&amp;Vergleichen</translation>
    </message>
    <message>
        <source>Compare the two selected sessions: the older one is &quot;before&quot;</source>
        <translation>Die beiden gewählten Sitzungen vergleichen: die ältere ist „vorher“</translation>
    </message>
    <message>
        <source>The patient list could not be read: %1</source>
        <translation>Die Patientenliste konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>No patient matches &quot;%1&quot;.</source>
        <translation>Kein Patient passt zu „%1“.</translation>
    </message>
    <message>
        <source>No patients yet: create one with &quot;New...&quot;.</source>
        <translation>Noch keine Patienten: legen Sie einen mit „Neu...“ an.</translation>
    </message>
    <message>
        <source>Choose a patient in the list.</source>
        <translation>Wählen Sie einen Patienten in der Liste.</translation>
    </message>
    <message>
        <source>%1 (clinic ID %2)</source>
        <translation>%1 (Klinik-ID %2)</translation>
    </message>
    <message>
        <source>born %1</source>
        <translation>geboren %1</translation>
    </message>
    <message>
        <source>date of birth not recorded</source>
        <translation>Geburtsdatum nicht erfasst</translation>
    </message>
    <message>
        <source>weight %1 kg</source>
        <translation>Gewicht %1 kg</translation>
    </message>
    <message>
        <source>weight not recorded</source>
        <translation>Gewicht nicht erfasst</translation>
    </message>
    <message>
        <source>Diagnosis: %1</source>
        <translation>Diagnose: %1</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>Notizen: %1</translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation>Die Sitzungen konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>Simuliert</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <source>Session %1 (%2). Double-click to replay it.</source>
        <translation>Sitzung %1 (%2). Doppelklick zur Wiedergabe.</translation>
    </message>
    <message>
        <source>A patient cannot be deleted while recording.</source>
        <translation>Während einer Aufnahme kann kein Patient gelöscht werden.</translation>
    </message>
    <message>
        <source>Patient %1 saved.</source>
        <translation>Patient %1 gespeichert.</translation>
    </message>
    <message>
        <source>The patient could not be read: %1</source>
        <translation>Der Patient konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Stop the recording before deleting a patient.</source>
        <translation>Beenden Sie die Aufnahme, bevor Sie einen Patienten löschen.</translation>
    </message>
    <message>
        <source>Delete %1 (clinic ID %2) permanently?</source>
        <translation>%1 (Klinik-ID %2) endgültig löschen?</translation>
    </message>
    <message>
        <source>This deletes %1 sessions with %2 raw samples in %3 recorded chunks, %4 angle chunks and %5 markers. It cannot be undone.</source>
        <translation>Dies löscht %1 Sitzungen mit %2 Rohwerten in %3 aufgezeichneten Blöcken, %4 Winkelblöcke und %5 Markierungen. Das kann nicht rückgängig gemacht werden.</translation>
    </message>
    <message>
        <source>The audit log records the deletion with the time, your name (%1) and the patient&apos;s internal number %2 only, not the clinic ID. Nothing else of the patient is kept: the database file, its log and its backups are wiped of them.</source>
        <translation>Das Prüfprotokoll hält die Löschung mit Zeit, Ihrem Namen (%1) und nur der internen Nummer %2 des Patienten fest, nicht der Klinik-ID. Sonst bleibt nichts vom Patienten erhalten: Datenbankdatei, Protokoll und Sicherungen werden davon bereinigt.</translation>
    </message>
    <message>
        <source>Delete patient</source>
        <translation>Patient löschen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>The patient was not deleted: %1</source>
        <translation>Der Patient wurde nicht gelöscht: %1</translation>
    </message>
    <message>
        <source> Audit entry: %1 by %2.</source>
        <translation> Prüfprotokoll-Eintrag: %1 von %2.</translation>
    </message>
    <message>
        <source>Patient %1 deleted.</source>
        <translation>Patient %1 gelöscht.</translation>
    </message>
    <message>
        <source>Select one session to replay.</source>
        <translation>Wählen Sie eine Sitzung zur Wiedergabe.</translation>
    </message>
    <message>
        <source>Select two sessions to compare (Ctrl+click).</source>
        <translation>Wählen Sie zwei Sitzungen zum Vergleichen (Strg+Klick).</translation>
    </message>
    <message>
        <source>height %1 ft %2 in</source>
        <translation>Größe %1 ft %2 in</translation>
    </message>
    <message>
        <source>height %1 cm</source>
        <translation>Größe %1 cm</translation>
    </message>
    <message>
        <source>Correct session...</source>
        <translation>Sitzung korrigieren...</translation>
    </message>
    <message>
        <source>Correct the selected session&apos;s kind, exercise and notes (the measurement stays)</source>
        <translation>Art, Übung und Notizen der gewählten Sitzung korrigieren (die Messung bleibt unverändert)</translation>
    </message>
    <message>
        <source>Delete session...</source>
        <translation>Sitzung löschen...</translation>
    </message>
    <message>
        <source>Delete the selected session with its recording (recorded in the audit log)</source>
        <translation>Die gewählte Sitzung mit ihrer Aufnahme löschen (wird im Prüfprotokoll vermerkt)</translation>
    </message>
    <message>
        <source>The session was not changed: %1</source>
        <translation>Die Sitzung wurde nicht geändert: %1</translation>
    </message>
    <message>
        <source>Session corrected (recorded in the audit log).</source>
        <translation>Sitzung korrigiert (im Prüfprotokoll vermerkt).</translation>
    </message>
    <message>
        <source>Stop the recording before deleting a session.</source>
        <translation>Beenden Sie die Aufnahme, bevor Sie eine Sitzung löschen.</translation>
    </message>
    <message>
        <source>Delete session</source>
        <translation>Sitzung löschen</translation>
    </message>
    <message>
        <source>Delete the %1 session of %2 permanently?</source>
        <translation>Die Sitzung „%1“ vom %2 endgültig löschen?</translation>
    </message>
    <message>
        <source>Its recording, markers and ranges go with it; this cannot be undone. The audit log records the deletion with the time and your name (%1).</source>
        <translation>Aufnahme, Markierungen und Bewegungsumfänge werden mitgelöscht; das kann nicht rückgängig gemacht werden. Das Prüfprotokoll vermerkt die Löschung mit der Uhrzeit und Ihrem Namen (%1).</translation>
    </message>
    <message>
        <source>The session was not deleted: %1</source>
        <translation>Die Sitzung wurde nicht gelöscht: %1</translation>
    </message>
    <message>
        <source>Session of %1 deleted (recorded in the audit log).</source>
        <translation>Sitzung vom %1 gelöscht (im Prüfprotokoll vermerkt).</translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation>Patienten suchen</translation>
    </message>
    <message>
        <source>Type any words (clinic ID, name, diagnosis, notes); the list shows the patients matching all of them.</source>
        <translation>Beliebige Wörter eingeben (Klinik-ID, Name, Diagnose, Notizen); die Liste zeigt die Patienten, auf die alle zutreffen.</translation>
    </message>
    <message>
        <source>Unknown status</source>
        <translation>Unbekannter Status</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ProtocolPanel</name>
    <message>
        <source>Upper limb, right</source>
        <translation>Obere Extremität, rechts</translation>
    </message>
    <message>
        <source>Upper limb, left</source>
        <translation>Obere Extremität, links</translation>
    </message>
    <message>
        <source>Lower limb, right</source>
        <translation>Untere Extremität, rechts</translation>
    </message>
    <message>
        <source>Lower limb, left</source>
        <translation>Untere Extremität, links</translation>
    </message>
    <message>
        <source>raise the straight arm forwards and up as far as you can, then lower it</source>
        <translation>den gestreckten Arm so weit wie möglich nach vorn und oben heben, dann senken</translation>
    </message>
    <message>
        <source>raise the straight arm sideways and up as far as you can, then lower it</source>
        <translation>den gestreckten Arm so weit wie möglich seitlich nach oben heben, dann senken</translation>
    </message>
    <message>
        <source>bend and straighten the elbow as far as you can</source>
        <translation>den Ellenbogen so weit wie möglich beugen und strecken</translation>
    </message>
    <message>
        <source>squat down as far as is comfortable and stand up again</source>
        <translation>so tief in die Hocke gehen, wie es angenehm ist, und wieder aufstehen</translation>
    </message>
    <message>
        <source>standing, bend the knee to bring the heel towards the buttock, then straighten it</source>
        <translation>im Stand das Knie beugen, die Ferse zum Gesäß führen, dann strecken</translation>
    </message>
    <message>
        <source>move the joint through its whole range</source>
        <translation>das Gelenk durch seinen ganzen Bewegungsumfang bewegen</translation>
    </message>
    <message>
        <source>No protocol: the recording asks for no particular movement.</source>
        <translation>Kein Protokoll: Die Aufnahme fragt keine bestimmte Bewegung ab.</translation>
    </message>
    <message numerus="yes">
        <source>All %n step(s) done: Stop saves the session.</source>
        <translation>
            <numerusform>%n Schritt erledigt: Stopp speichert die Sitzung.</numerusform>
            <numerusform>Alle %n Schritte erledigt: Stopp speichert die Sitzung.</numerusform>
        </translation>
    </message>
    <message>
        <source>Step %1 of %2: %3 — %4</source>
        <translation>Schritt %1 von %2: %3 — %4</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protokoll:</translation>
    </message>
    <message>
        <source>Preset...</source>
        <translation>Vorlage...</translation>
    </message>
    <message>
        <source>Start from a ready-made list of movements, then tick, untick and reorder</source>
        <translation>Mit einer fertigen Liste von Bewegungen beginnen, dann an- und abhaken und umordnen</translation>
    </message>
    <message>
        <source>The movements the recording asks for, in this order (ticked ones only). Two sessions recorded with the same protocol are compared movement by movement.</source>
        <translation>Die Bewegungen, die die Aufnahme abfragt, in dieser Reihenfolge (nur die angehakten). Zwei mit demselben Protokoll aufgenommene Sitzungen werden Bewegung für Bewegung verglichen.</translation>
    </message>
    <message>
        <source>Move the selected movement up</source>
        <translation>Ausgewählte Bewegung nach oben verschieben</translation>
    </message>
    <message>
        <source>Move the selected movement down</source>
        <translation>Ausgewählte Bewegung nach unten verschieben</translation>
    </message>
    <message>
        <source>Previous step</source>
        <translation>Vorheriger Schritt</translation>
    </message>
    <message>
        <source>Go back and perform the previous movement again</source>
        <translation>Zurückgehen und die vorherige Bewegung noch einmal ausführen</translation>
    </message>
    <message>
        <source>Next step</source>
        <translation>Nächster Schritt</translation>
    </message>
    <message>
        <source>This movement is done: ask for the next one</source>
        <translation>Diese Bewegung ist erledigt: die nächste abfragen</translation>
    </message>
    <message>
        <source>Record will ask for, in this order: %1.</source>
        <translation>Aufnehmen fragt in dieser Reihenfolge ab: %1.</translation>
    </message>
    <message>
        <source>Edit</source>
        <translation>Bearbeiten</translation>
    </message>
    <message>
        <source>Tick, untick and reorder the movements of the protocol</source>
        <translation>Die Bewegungen des Protokolls an- und abhaken und umordnen</translation>
    </message>
</context>
<context>
    <name>rehab::ui::RangeBars</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1: no published normal range</source>
        <translation>%1: kein veröffentlichter Normalbereich</translation>
    </message>
    <message>
        <source>%1: patient&apos;s target range %2 to %3</source>
        <translation>%1: Zielbereich des Patienten %2 bis %3</translation>
    </message>
    <message>
        <source>%1: normal range %2 to %3 (AAOS)</source>
        <translation>%1: Normalbereich %2 bis %3 (AAOS)</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>nicht gemessen</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ReplayPage</name>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Play the chosen session back through the pipeline</source>
        <translation>Die gewählte Sitzung durch die Verarbeitung wiedergeben</translation>
    </message>
    <message>
        <source>The sessions of the current patient, newest first</source>
        <translation>Die Sitzungen der aktuellen Person, neueste zuerst</translation>
    </message>
    <message>
        <source>SIMULATED DATA</source>
        <translation>SIMULIERTE DATEN</translation>
    </message>
    <message>
        <source>This session was recorded from the simulated sensor suit, not from a patient</source>
        <translation>Diese Sitzung wurde mit dem simulierten Sensoranzug aufgenommen, nicht an einer Person</translation>
    </message>
    <message>
        <source>Angles shown</source>
        <translation>Angezeigte Winkel</translation>
    </message>
    <message>
        <source>Markers (click to jump)</source>
        <translation>Markierungen (zum Springen anklicken)</translation>
    </message>
    <message>
        <source>Markers set while recording; click one to go to its time</source>
        <translation>Während der Aufnahme gesetzte Markierungen; anklicken, um zu ihrer Zeit zu springen</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <source>Play or pause the replay (Space)</source>
        <translation>Wiedergabe abspielen oder anhalten (Leertaste)</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <source>Replay speed relative to the recorded pace</source>
        <translation>Wiedergabetempo im Verhältnis zum aufgenommenen Tempo</translation>
    </message>
    <message>
        <source>%1x</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Drag to move through the session</source>
        <translation>Ziehen, um sich durch die Sitzung zu bewegen</translation>
    </message>
    <message>
        <source>Choose a session of the current patient and press Open.</source>
        <translation>Eine Sitzung der aktuellen Person wählen und „Öffnen“ drücken.</translation>
    </message>
    <message>
        <source>%1, %2 s%3</source>
        <translation>%1, %2 s%3</translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation> (simuliert)</translation>
    </message>
    <message>
        <source>Computing session %1 ...</source>
        <translation>Sitzung %1 wird berechnet ...</translation>
    </message>
    <message>
        <source>Session %1 could not be replayed.</source>
        <translation>Sitzung %1 konnte nicht wiedergegeben werden.</translation>
    </message>
    <message>
        <source>Session %1: %2 s, %3 nodes, subject %4 m</source>
        <translation>Sitzung %1: %2 s, %3 Knoten, Person %4 m</translation>
    </message>
    <message>
        <source>Recording paused</source>
        <translation>Aufnahme angehalten</translation>
    </message>
    <message>
        <source>Recording resumed</source>
        <translation>Aufnahme fortgesetzt</translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation>%1  %2</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Protocol steps (click to jump)</source>
        <translation>Protokollschritte (zum Springen klicken)</translation>
    </message>
    <message>
        <source>The recording protocol&apos;s steps and when each was performed; click one to go to its start</source>
        <translation>Die Schritte des Aufnahmeprotokolls und wann jeder ausgeführt wurde; klicken Sie auf einen, um zu seinem Beginn zu gehen</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>Schritt %1: %2</translation>
    </message>
    <message>
        <source>%1: not performed</source>
        <translation>%1: nicht ausgeführt</translation>
    </message>
    <message>
        <source>%1  %2 to %3</source>
        <translation>%1  %2 bis %3</translation>
    </message>
    <message>
        <source>Between protocol steps</source>
        <translation>Zwischen Protokollschritten</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation>Schritt %1 von %2: %3</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ReportDialog</name>
    <message>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <source>Letter</source>
        <translation>Letter (US)</translation>
    </message>
    <message>
        <source>The report could not be made: %1</source>
        <translation>Der Bericht konnte nicht erstellt werden: %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>There is no report to save.</source>
        <translation>Es gibt keinen Bericht zum Speichern.</translation>
    </message>
    <message>
        <source>Report saved to %1</source>
        <translation>Bericht gespeichert unter %1</translation>
    </message>
    <message>
        <source>Save report as PDF</source>
        <translation>Bericht als PDF speichern</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF-Dokumente (*.pdf)</translation>
    </message>
    <message>
        <source>Report: comparison of sessions %1 and %2</source>
        <translation>Bericht: Vergleich der Sitzungen %1 und %2</translation>
    </message>
    <message>
        <source>Report: session %1</source>
        <translation>Bericht: Sitzung %1</translation>
    </message>
    <message>
        <source>&amp;Pseudonymise (no name, date of birth or notes)</source>
        <translation>&amp;Pseudonymisieren (ohne Name, Geburtsdatum und Notizen)</translation>
    </message>
    <message>
        <source>P&amp;aper:</source>
        <translation>P&amp;apier:</translation>
    </message>
    <message>
        <source>&amp;Save as PDF...</source>
        <translation>Als PDF &amp;speichern...</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Schließen</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SensorSetupPage</name>
    <message>
        <source>Full body (15 nodes)</source>
        <translation>Ganzkörper (15 Knoten)</translation>
    </message>
    <message>
        <source>Right arm</source>
        <translation>Rechter Arm</translation>
    </message>
    <message>
        <source>Left leg</source>
        <translation>Linkes Bein</translation>
    </message>
    <message>
        <source>Both legs</source>
        <translation>Beide Beine</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>Vorlage:</translation>
    </message>
    <message>
        <source>Use preset</source>
        <translation>Vorlage verwenden</translation>
    </message>
    <message>
        <source>Assign the nodes to the preset&apos;s segments (then Apply setup).</source>
        <translation>Die Knoten den Segmenten der Vorlage zuordnen (dann Einrichtung anwenden).</translation>
    </message>
    <message>
        <source>Identify</source>
        <translation>Identifizieren</translation>
    </message>
    <message>
        <source>Make the selected node blink so that you can find it.</source>
        <translation>Den ausgewählten Knoten blinken lassen, damit Sie ihn finden.</translation>
    </message>
    <message>
        <source>Apply setup</source>
        <translation>Einrichtung anwenden</translation>
    </message>
    <message>
        <source>Use this setup for the live view and remember it for the current patient.</source>
        <translation>Diese Einrichtung für die Live-Ansicht verwenden und für den aktuellen Patienten speichern.</translation>
    </message>
    <message>
        <source>Calibrate...</source>
        <translation>Kalibrieren...</translation>
    </message>
    <message>
        <source>Magnetometer and posture calibration, step by step.</source>
        <translation>Magnetometer- und Haltungskalibrierung, Schritt für Schritt.</translation>
    </message>
    <message>
        <source>Select a node in the list, then click the segment it is strapped to. Grey segments have no node.</source>
        <translation>Wählen Sie einen Knoten in der Liste und klicken Sie dann auf das Segment, an dem er befestigt ist. Graue Segmente haben keinen Knoten.</translation>
    </message>
    <message>
        <source>Not assigned</source>
        <translation>Nicht zugeordnet</translation>
    </message>
    <message>
        <source> (simulated suit)</source>
        <translation> (simulierter Anzug)</translation>
    </message>
    <message numerus="yes">
        <source>%n node(s) in use%1.</source>
        <translation>
            <numerusform>%n Knoten in Gebrauch%1.</numerusform>
            <numerusform>%n Knoten in Gebrauch%1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n node(s) assigned, not applied yet: press Apply setup.</source>
        <translation>
            <numerusform>%n Knoten zugeordnet, noch nicht angewendet: drücken Sie „Einrichtung anwenden“.</numerusform>
            <numerusform>%n Knoten zugeordnet, noch nicht angewendet: drücken Sie „Einrichtung anwenden“.</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a node in the list first, then click its segment.</source>
        <translation>Wählen Sie zuerst einen Knoten in der Liste und klicken Sie dann auf sein Segment.</translation>
    </message>
    <message>
        <source>The sensor setup cannot change while recording; stop the recording first.</source>
        <translation>Die Sensoreinrichtung kann während der Aufnahme nicht geändert werden; beenden Sie zuerst die Aufnahme.</translation>
    </message>
    <message>
        <source>The setup is in use but could not be remembered for the patient: %1</source>
        <translation>Die Einrichtung ist in Gebrauch, konnte aber nicht für den Patienten gespeichert werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>Sensor setup applied: %n node(s).</source>
        <translation>
            <numerusform>Sensoreinrichtung angewendet: %n Knoten.</numerusform>
            <numerusform>Sensoreinrichtung angewendet: %n Knoten.</numerusform>
        </translation>
    </message>
    <message>
        <source>The patient&apos;s sensor setup could not be read: %1</source>
        <translation>Die Sensoreinrichtung des Patienten konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>None of the nodes remembered for this patient is here.</source>
        <translation>Keiner der für diesen Patienten gespeicherten Knoten ist vorhanden.</translation>
    </message>
    <message>
        <source>Select the node to identify in the list.</source>
        <translation>Wählen Sie den zu identifizierenden Knoten in der Liste.</translation>
    </message>
    <message>
        <source>%1 is blinking for %2 s (simulated).</source>
        <translation>%1 blinkt %2 s lang (simuliert).</translation>
    </message>
    <message>
        <source>%1 is blinking for %2 s.</source>
        <translation>%1 blinkt %2 s lang.</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SessionDetailsDialog</name>
    <message>
        <source>Correct session of %1</source>
        <translation>Sitzung vom %1 korrigieren</translation>
    </message>
    <message>
        <source>Session kind</source>
        <translation>Sitzungsart</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SettingsDialog</name>
    <message>
        <source>Encryption (sslmode):</source>
        <translation>Verschlüsselung (sslmode):</translation>
    </message>
    <message>
        <source>Default (prefer)</source>
        <translation>Standard (prefer)</translation>
    </message>
    <message>
        <source>Over a clinic&apos;s network choose verify-full: the connection is encrypted and the server must prove it is the one named above.</source>
        <translation>Im Netz einer Klinik verify-full wählen: Die Verbindung wird verschlüsselt, und der Server muss nachweisen, dass er der oben genannte ist.</translation>
    </message>
    <message>
        <source>CA certificate:</source>
        <translation>CA-Zertifikat:</translation>
    </message>
    <message>
        <source>The certificate of the authority that signed the server&apos;s certificate (empty: ~/.postgresql/root.crt).</source>
        <translation>Das Zertifikat der Stelle, die das Zertifikat des Servers signiert hat (leer: ~/.postgresql/root.crt).</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>General</source>
        <translation>Allgemein</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Datenbank</translation>
    </message>
    <message>
        <source>Clinic and reports</source>
        <translation>Praxis und Berichte</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>The language of the program. It changes when you restart RehabMotion.</source>
        <translation>Die Sprache des Programms. Sie ändert sich beim Neustart von RehabMotion.</translation>
    </message>
    <message>
        <source>&amp;Angles in:</source>
        <translation>&amp;Winkel in:</translation>
    </message>
    <message>
        <source>Degrees</source>
        <translation>Grad</translation>
    </message>
    <message>
        <source>Radians (research)</source>
        <translation>Radiant (Forschung)</translation>
    </message>
    <message>
        <source>&amp;Height in:</source>
        <translation>&amp;Größe in:</translation>
    </message>
    <message>
        <source>Centimetres</source>
        <translation>Zentimeter</translation>
    </message>
    <message>
        <source>Feet and inches</source>
        <translation>Fuß und Zoll</translation>
    </message>
    <message>
        <source>Default &amp;sampling rate:</source>
        <translation>Standard-&amp;Abtastrate:</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>How often each sensor node measures. The simulated suit and the Bluetooth nodes use it from the next start.</source>
        <translation>Wie oft jeder Sensorknoten misst. Der simulierte Anzug und die Bluetooth-Knoten verwenden sie ab dem nächsten Start.</translation>
    </message>
    <message>
        <source>A database &amp;file on this computer (SQLite)</source>
        <translation>Eine Datenbank&amp;datei auf diesem Computer (SQLite)</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation>&amp;Durchsuchen...</translation>
    </message>
    <message>
        <source>The clinic&apos;s database &amp;server (PostgreSQL)</source>
        <translation>Der Datenbank&amp;server der Praxis (PostgreSQL)</translation>
    </message>
    <message>
        <source>Host:</source>
        <translation>Host:</translation>
    </message>
    <message>
        <source>The server&apos;s name or address, or the folder of its Unix socket.</source>
        <translation>Name oder Adresse des Servers, oder der Ordner seines Unix-Sockets.</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Port:</translation>
    </message>
    <message>
        <source>Database:</source>
        <translation>Datenbank:</translation>
    </message>
    <message>
        <source>User:</source>
        <translation>Benutzer:</translation>
    </message>
    <message>
        <source>RehabMotion never stores a password. The server&apos;s password is read from ~/.pgpass (or the file named by PGPASSFILE); ask your administrator to set it up.</source>
        <translation>RehabMotion speichert nie ein Passwort. Das Serverpasswort wird aus ~/.pgpass (oder der in PGPASSFILE genannten Datei) gelesen; bitten Sie Ihre Administration, es einzurichten.</translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation>Verbindung &amp;testen</translation>
    </message>
    <message>
        <source>Opens the database once to check that it can be used.</source>
        <translation>Öffnet die Datenbank einmal, um zu prüfen, ob sie verwendet werden kann.</translation>
    </message>
    <message>
        <source>Clinic &amp;name:</source>
        <translation>&amp;Name der Praxis:</translation>
    </message>
    <message>
        <source>Clinic &amp;logo:</source>
        <translation>&amp;Logo der Praxis:</translation>
    </message>
    <message>
        <source>An image file (PNG, JPEG or SVG) printed at the top of reports.</source>
        <translation>Eine Bilddatei (PNG, JPEG oder SVG), die oben auf Berichten gedruckt wird.</translation>
    </message>
    <message>
        <source>B&amp;rowse...</source>
        <translation>Du&amp;rchsuchen...</translation>
    </message>
    <message>
        <source>&amp;Clinician:</source>
        <translation>&amp;Therapeut/in:</translation>
    </message>
    <message>
        <source>Your name, printed on reports and written in the audit log.</source>
        <translation>Ihr Name, auf Berichten gedruckt und im Prüfprotokoll vermerkt.</translation>
    </message>
    <message>
        <source>Report &amp;paper size:</source>
        <translation>&amp;Papierformat der Berichte:</translation>
    </message>
    <message>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <source>Letter</source>
        <translation>Letter (US)</translation>
    </message>
    <message>
        <source>&amp;Pseudonymise exports by default (replace the patient&apos;s name)</source>
        <translation>Exporte standardmäßig &amp;pseudonymisieren (Name des Patienten ersetzen)</translation>
    </message>
    <message>
        <source>The language, the database and the sampling rate change when you restart RehabMotion.</source>
        <translation>Sprache, Datenbank und Abtastrate ändern sich beim Neustart von RehabMotion.</translation>
    </message>
    <message>
        <source>Database file</source>
        <translation>Datenbankdatei</translation>
    </message>
    <message>
        <source>RehabMotion databases (*.sqlite);;All files (*)</source>
        <translation>RehabMotion-Datenbanken (*.sqlite);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Clinic logo</source>
        <translation>Logo der Praxis</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.svg)</source>
        <translation>Bilder (*.png *.jpg *.jpeg *.svg)</translation>
    </message>
    <message>
        <source>Choose the database file.</source>
        <translation>Wählen Sie die Datenbankdatei.</translation>
    </message>
    <message>
        <source>Enter the server&apos;s host and the name of the database on it.</source>
        <translation>Geben Sie den Host des Servers und den Namen der Datenbank darauf ein.</translation>
    </message>
    <message>
        <source>This database cannot be used: %1 Nothing was changed; correct the location or choose another one.</source>
        <translation>Diese Datenbank kann nicht verwendet werden: %1 Es wurde nichts geändert; korrigieren Sie den Ort oder wählen Sie einen anderen.</translation>
    </message>
    <message>
        <source>The database can be used: %1</source>
        <translation>Die Datenbank kann verwendet werden: %1</translation>
    </message>
    <message>
        <source>The logo %1 is not an image that can be read. Choose a PNG, JPEG or SVG file, or leave the field empty.</source>
        <translation>Das Logo %1 ist kein lesbares Bild. Wählen Sie eine PNG-, JPEG- oder SVG-Datei, oder lassen Sie das Feld leer.</translation>
    </message>
    <message>
        <source>The unit of the live angle readout on the Capture page; curves, tables and reports stay in degrees, as Table 1 gives them.</source>
        <translation>Die Einheit der Live-Winkelanzeige auf der Seite „Erfassung“; Kurven, Tabellen und Berichte bleiben in Grad, wie Tabelle 1 sie angibt.</translation>
    </message>
    <message>
        <source>How a patient&apos;s height is shown on the Patients page; it is entered in centimetres.</source>
        <translation>Wie die Körpergröße auf der Seite „Patienten“ angezeigt wird; eingegeben wird sie in Zentimetern.</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SkeletonView</name>
    <message>
        <source>Front</source>
        <translation>Vorne</translation>
    </message>
    <message>
        <source>View the subject from the front: abduction and lateral bending read true</source>
        <translation>Die Person von vorne zeigen: Abduktion und Seitneigung erscheinen unverzerrt</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <source>View the subject from their right: flexion and extension read true</source>
        <translation>Die Person von rechts zeigen: Beugung und Streckung erscheinen unverzerrt</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Oben</translation>
    </message>
    <message>
        <source>View the subject from above</source>
        <translation>Die Person von oben zeigen</translation>
    </message>
    <message>
        <source>3/4</source>
        <translation>3/4</translation>
    </message>
    <message>
        <source>The default view from the front right, slightly above. Drag with the right mouse button to orbit, scroll to zoom.</source>
        <translation>Die Standardansicht von vorne rechts, leicht von oben. Mit gedrückter rechter Maustaste ziehen zum Drehen, mit dem Mausrad zoomen.</translation>
    </message>
</context>
<context>
    <name>rehab::ui::TargetRangeDialog</name>
    <message>
        <source>Patient&apos;s target ranges</source>
        <translation>Zielbereiche des Patienten</translation>
    </message>
    <message>
        <source>Set target</source>
        <translation>Ziel festlegen</translation>
    </message>
    <message>
        <source>Use the normal range</source>
        <translation>Normalbereich verwenden</translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation>Winkel:</translation>
    </message>
    <message>
        <source>Target minimum:</source>
        <translation>Ziel-Minimum:</translation>
    </message>
    <message>
        <source>Target maximum:</source>
        <translation>Ziel-Maximum:</translation>
    </message>
    <message>
        <source>A target replaces the published normal range of this angle for this patient: the curves shade it and the range bars warn outside it. Negative values are the opposite direction (extension, adduction, external rotation, ...).</source>
        <translation>Ein Ziel ersetzt für diesen Patienten den veröffentlichten Normalbereich dieses Winkels: Die Kurven schattieren es, und die Bereichsbalken warnen außerhalb davon. Negative Werte sind die Gegenrichtung (Extension, Adduktion, Außenrotation, ...).</translation>
    </message>
    <message>
        <source>Normal range, AAOS: %1° to %2°.</source>
        <translation>Normalbereich, AAOS: %1° bis %2°.</translation>
    </message>
    <message>
        <source>This patient&apos;s target: %1° to %2°.</source>
        <translation>Ziel dieses Patienten: %1° bis %2°.</translation>
    </message>
    <message>
        <source>No target set: the normal range applies.</source>
        <translation>Kein Ziel festgelegt: Es gilt der Normalbereich.</translation>
    </message>
    <message>
        <source>Not set: %1</source>
        <translation>Nicht festgelegt: %1</translation>
    </message>
    <message>
        <source>Target set for %1.</source>
        <translation>Ziel für %1 festgelegt.</translation>
    </message>
    <message>
        <source>%1 uses the normal range again.</source>
        <translation>%1 verwendet wieder den Normalbereich.</translation>
    </message>
    <message>
        <source>Not changed: %1</source>
        <translation>Nicht geändert: %1</translation>
    </message>
</context>
<context>
    <name>rehab::ui::WorkstationContext</name>
    <message>
        <source>Target ranges in the settings file that could not be used (the normal range applies): %1</source>
        <translation>Zielbereiche in der Einstellungsdatei, die nicht verwendet werden konnten (es gilt der Normalbereich): %1</translation>
    </message>
    <message>
        <source>Choose a patient first: a target range belongs to a patient.</source>
        <translation>Zuerst einen Patienten wählen: Ein Zielbereich gehört zu einem Patienten.</translation>
    </message>
</context>
</TS>
