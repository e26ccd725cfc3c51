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
</context>
<context>
    <name>rehab::acquisition::SimulatedSuit</name>
    <message numerus="yes">
        <source>Simulated sensor suit (%n nodes, simulated data)</source>
        <translation>
            <numerusform>Simulierter Sensoranzug (%n Knoten, simulierte Daten)</numerusform><numerusform>Simulierter Sensoranzug (%n Knoten, simulierte Daten)</numerusform></translation>
    </message>
    <message>
        <source>Sim %1 (%2)</source>
        <translation>Sim %1 (%2)</translation>
    </message>
    <message>
        <source>The simulated suit needs at least one node, a positive sampling rate and a positive time scale.</source>
        <translation>Der simulierte Anzug braucht mindestens einen Knoten, eine positive Abtastrate und einen positiven Zeitfaktor.</translation>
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
        <source>The recording could not be saved: no patient is selected.</source>
        <translation>Die Aufnahme konnte nicht gespeichert werden: kein Patient gewählt.</translation>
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
        <source>The session could not be saved: %1</source>
        <translation>Die Sitzung konnte nicht gespeichert werden: %1</translation>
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
        <source>&lt;h3&gt;RehabMotion %1&lt;/h3&gt;&lt;p&gt;Joint range-of-motion measurement with wearable inertial sensors, after Chen et al., "Real-Time Human Motion Capture Driven by a Wireless Sensor Network" (2015).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Eigen. Not a certified medical device.&lt;/p&gt;</source>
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