<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>main</name>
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
        <source>Simulated sensor suit (%n nodes, simulated data)</source>
        <translation>
            <numerusform>Simulierter Sensoranzug (%n Knoten, simulierte Daten)</numerusform>
            <numerusform>Simulierter Sensoranzug (%n Knoten, simulierte Daten)</numerusform>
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
        <translation>Flexion linker Ellenbogen</translation>
    </message>
    <message>
        <source>Right elbow flexion</source>
        <translation>Flexion rechter Ellenbogen</translation>
    </message>
    <message>
        <source>Left wrist flexion</source>
        <translation>Flexion linkes Handgelenk</translation>
    </message>
    <message>
        <source>Right wrist flexion</source>
        <translation>Flexion rechtes Handgelenk</translation>
    </message>
    <message>
        <source>Left knee flexion</source>
        <translation>Flexion linkes Knie</translation>
    </message>
    <message>
        <source>Right knee flexion</source>
        <translation>Flexion rechtes Knie</translation>
    </message>
    <message>
        <source>Left ankle dorsiflexion</source>
        <translation>Dorsalextension linkes Sprunggelenk</translation>
    </message>
    <message>
        <source>Right ankle dorsiflexion</source>
        <translation>Dorsalextension rechtes Sprunggelenk</translation>
    </message>
    <message>
        <source>%1 (Table 1 limits dashed)</source>
        <translation>%1 (Grenzen nach Tabelle 1 gestrichelt)</translation>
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
        <translation>Verlaufskontrolle</translation>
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
        <source>Session kind: </source>
        <translation>Art der Sitzung: </translation>
    </message>
    <message>
        <source>The joint angle drawn in the chart</source>
        <translation>Der im Diagramm gezeigte Gelenkwinkel</translation>
    </message>
    <message>
        <source>Joint angle:</source>
        <translation>Gelenkwinkel:</translation>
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
        <source>Sessions of this patient</source>
        <translation>Sitzungen dieses Patienten</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>Datenbank: %1</translation>
    </message>
    <message>
        <source>The skeleton could not be sized for a height of %1 m.</source>
        <translation>Das Skelett kann nicht auf eine Körpergröße von %1 m skaliert werden.</translation>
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
        <source>Create or choose a patient before recording.</source>
        <translation>Legen Sie vor der Aufnahme einen Patienten an oder wählen Sie einen aus.</translation>
    </message>
    <message>
        <source>No sensor data is arriving; check the sensor source.</source>
        <translation>Es kommen keine Sensordaten an; prüfen Sie die Sensorquelle.</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>Aufnahme läuft...</translation>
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
        <source>Session saved (%1 s).</source>
        <translation>Sitzung gespeichert (%1 s).</translation>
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
        <source>● REC %1:%2</source>
        <translation>● AUFN %1:%2</translation>
    </message>
    <message>
        <source>Create a patient to record</source>
        <translation>Für eine Aufnahme einen Patienten anlegen</translation>
    </message>
    <message>
        <source>About RehabMotion</source>
        <translation>Über RehabMotion</translation>
    </message>
    <message>
        <source>&lt;h3&gt;RehabMotion %1&lt;/h3&gt;&lt;p&gt;Joint range-of-motion measurement with wearable inertial sensors, after Chen et al., &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot; (2015).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Eigen. Not a certified medical device.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;RehabMotion %1&lt;/h3&gt;&lt;p&gt;Messung der Gelenkbeweglichkeit mit tragbaren Inertialsensoren, nach Chen et al., „Real-Time Human Motion Capture Driven by a Wireless Sensor Network“ (2015).&lt;/p&gt;&lt;p&gt;Erstellt mit Qt %2 und Eigen. Kein zertifiziertes Medizinprodukt.&lt;/p&gt;</translation>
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
        <source> (interrupted)</source>
        <translation> (unterbrochen)</translation>
    </message>
    <message>
        <source> (recording)</source>
        <translation> (wird aufgezeichnet)</translation>
    </message>
    <message>
        <source>The recording could not be started: %1</source>
        <translation>Die Aufzeichnung konnte nicht gestartet werden: %1</translation>
    </message>
    <message>
        <source>The session could not be saved completely: %1</source>
        <translation>Die Sitzung konnte nicht vollständig gespeichert werden: %1</translation>
    </message>
    <message>
        <source>The gyroscope bias of some nodes could not be stored: %1</source>
        <translation>Der Gyroskop-Nullpunktfehler einiger Knoten konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Session %1. Replay it with: rehabmotion --replay-session %1</source>
        <translation>Sitzung %1. Wiedergabe mit: rehabmotion --replay-session %1</translation>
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
        <source> m</source>
        <translation> m</translation>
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
</context>
</TS>
