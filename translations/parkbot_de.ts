<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>DetectionOutcome</name>
    <message>
        <source>pending</source>
        <translation>ausstehend</translation>
    </message>
    <message>
        <source>picked</source>
        <translation>aufgesammelt</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>verfehlt</translation>
    </message>
    <message>
        <source>false</source>
        <translation>falsch</translation>
    </message>
</context>
<context>
    <name>FieldFiles</name>
    <message>
        <source>Field files (*.geojson *.json *.kml *.gml *.xml);;GeoJSON (*.geojson *.json);;KML (*.kml);;GML (*.gml *.xml);;OpenMower map (*.json);;All files (*)</source>
        <translation>Felddateien (*.geojson *.json *.kml *.gml *.xml);;GeoJSON (*.geojson *.json);;KML (*.kml);;GML (*.gml *.xml);;OpenMower-Karte (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson);;KML (*.kml);;OpenMower map (*.json)</source>
        <translation>GeoJSON (*.geojson);;KML (*.kml);;OpenMower-Karte (*.json)</translation>
    </message>
    <message>
        <source>Only field files can be dropped here.</source>
        <translation>Hier können nur Felddateien abgelegt werden.</translation>
    </message>
    <message numerus="yes">
        <source>Drop one field file at a time (%n files dropped).</source>
        <translation>
            <numerusform>Bitte nur eine Felddatei auf einmal ablegen (%n Datei abgelegt).</numerusform>
            <numerusform>Bitte nur eine Felddatei auf einmal ablegen (%n Dateien abgelegt).</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 is not a local file.</source>
        <translation>%1 ist keine lokale Datei.</translation>
    </message>
    <message>
        <source>%1 is not a field file (GeoJSON, KML, GML or OpenMower map.json).</source>
        <translation>%1 ist keine Felddatei (GeoJSON, KML, GML oder OpenMower map.json).</translation>
    </message>
    <message>
        <source>%1: cannot open the file (%2).</source>
        <translation>%1: Die Datei kann nicht geöffnet werden (%2).</translation>
    </message>
    <message>
        <source>%1: the file is empty.</source>
        <translation>%1: Die Datei ist leer.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The file gives local metres without an origin: placed around the map&apos;s origin (%1, %2).</source>
        <translation>Die Datei enthält lokale Meter ohne Ursprung: um den Kartenursprung (%1, %2) platziert.</translation>
    </message>
    <message>
        <source>The coordinates are too large for degrees: read as local metres around the map&apos;s origin (%1, %2).</source>
        <translation>Die Koordinaten sind zu groß für Grad: als lokale Meter um den Kartenursprung (%1, %2) gelesen.</translation>
    </message>
    <message>
        <source>The file holds %1 fields; the first, &apos;%2&apos;, is opened.</source>
        <translation>Die Datei enthält %1 Felder; das erste, &apos;%2&apos;, wird geöffnet.</translation>
    </message>
    <message>
        <source>The field has errors; it is opened as the file gives it so they can be fixed.</source>
        <translation>Das Feld hat Fehler; es wird so geöffnet, wie die Datei es angibt, damit sie behoben werden können.</translation>
    </message>
    <message>
        <source>The file holds %1 boundaries; the first is opened.</source>
        <translation>Die Datei enthält %1 Grenzen; die erste wird geöffnet.</translation>
    </message>
    <message>
        <source>%1: GML is read only here; save as GeoJSON, KML or OpenMower map.json.</source>
        <translation>%1: GML wird hier nur gelesen; als GeoJSON, KML oder OpenMower map.json speichern.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>A: the trial being replayed. B: select another trial in the table, then compare.</source>
        <translation>A: der wiedergegebene Versuch. B: einen anderen Versuch in der Tabelle auswählen, dann vergleichen.</translation>
    </message>
    <message>
        <source>Compare with the &amp;selected trial</source>
        <translation>Mit dem &amp;ausgewählten Versuch vergleichen</translation>
    </message>
    <message>
        <source>Show the replayed trial (A) beside the trial selected in the table (B)</source>
        <translation>Den wiedergegebenen Versuch (A) neben dem in der Tabelle ausgewählten Versuch (B) anzeigen</translation>
    </message>
    <message>
        <source>Open a trial first (double-click it in the table): it becomes A.</source>
        <translation>Zuerst einen Versuch öffnen (in der Tabelle doppelklicken): er wird zu A.</translation>
    </message>
    <message>
        <source>Select a different trial in the table: it becomes B.</source>
        <translation>Einen anderen Versuch in der Tabelle auswählen: er wird zu B.</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Detections</source>
        <translation>Erkennungen</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Kennzahlen</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <source>free space unknown</source>
        <translation>freier Speicher unbekannt</translation>
    </message>
    <message>
        <source>%1 GB free</source>
        <translation>%1 GB frei</translation>
    </message>
    <message>
        <source>%1 MB free</source>
        <translation>%1 MB frei</translation>
    </message>
</context>
<context>
    <name>TimelineEvents</name>
    <message>
        <source>command</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <source>state change</source>
        <translation>Zustandswechsel</translation>
    </message>
    <message>
        <source>detection</source>
        <translation>Erkennung</translation>
    </message>
    <message>
        <source>pickup</source>
        <translation>Aufsammeln</translation>
    </message>
    <message>
        <source>link drop</source>
        <translation>Verbindungsabbruch</translation>
    </message>
    <message>
        <source>geofence hold</source>
        <translation>Geofence-Halt</translation>
    </message>
    <message>
        <source>message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <source>Command %1 (%2)</source>
        <translation>Befehl %1 (%2)</translation>
    </message>
    <message>
        <source>: acknowledged, result %1, %2 s</source>
        <translation>: bestätigt, Ergebnis %1, %2 s</translation>
    </message>
    <message numerus="yes">
        <source>: no acknowledgement after %n resends</source>
        <translation>
            <numerusform>: keine Bestätigung nach %n Wiederholung</numerusform>
            <numerusform>: keine Bestätigung nach %n Wiederholungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Detection %1, p(trash) %2</source>
        <translation>Erkennung %1, p(Müll) %2</translation>
    </message>
    <message>
        <source>Pickup of detection %1: %2</source>
        <translation>Aufsammeln von Erkennung %1: %2</translation>
    </message>
    <message>
        <source>No telemetry for %1 s</source>
        <translation>Keine Telemetrie für %1 s</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station</name>
    <message>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <source>Not ready</source>
        <translation>Nicht bereit</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <source>Link lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>no link open</source>
        <translation>keine Verbindung offen</translation>
    </message>
    <message>
        <source>waiting for a robot&apos;s heartbeat</source>
        <translation>warte auf den Heartbeat eines Roboters</translation>
    </message>
    <message>
        <source>picking up</source>
        <translation>sammelt auf</translation>
    </message>
    <message>
        <source>holding: a failsafe stopped the robot (see messages)</source>
        <translation>hält: eine Ausfallsicherung hat den Roboter gestoppt (siehe Meldungen)</translation>
    </message>
    <message>
        <source>no RTK fix (RTK float)</source>
        <translation>kein RTK-Fix (RTK Float)</translation>
    </message>
    <message>
        <source>no RTK fix (DGPS)</source>
        <translation>kein RTK-Fix (DGPS)</translation>
    </message>
    <message>
        <source>no RTK fix (no GNSS report yet)</source>
        <translation>kein RTK-Fix (noch kein GNSS-Bericht)</translation>
    </message>
    <message>
        <source>no RTK fix</source>
        <translation>kein RTK-Fix</translation>
    </message>
    <message>
        <source>no field</source>
        <translation>kein Feld</translation>
    </message>
    <message>
        <source>field not uploaded</source>
        <translation>Feld nicht hochgeladen</translation>
    </message>
    <message>
        <source>plan digests differ</source>
        <translation>Plan-Prüfsummen weichen ab</translation>
    </message>
    <message>
        <source>battery low (%1 %)</source>
        <translation>Akku schwach (%1 %)</translation>
    </message>
    <message>
        <source>holding: %1</source>
        <translation>hält: %1</translation>
    </message>
    <message>
        <source>E-stop latched</source>
        <translation>Not-Halt gesperrt</translation>
    </message>
    <message>
        <source>hold Clear e-stop to continue</source>
        <translation>zum Fortfahren „Not-Halt aufheben“ gedrückt halten</translation>
    </message>
    <message>
        <source>E-stop not delivered</source>
        <translation>Not-Halt nicht zugestellt</translation>
    </message>
    <message>
        <source>sent again until the robot answers</source>
        <translation>wird erneut gesendet, bis der Roboter antwortet</translation>
    </message>
    <message>
        <source>no heartbeat from robot %1 for %2 s</source>
        <translation>kein Heartbeat von Roboter %1 seit %2 s</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::BoundaryRecorder</name>
    <message>
        <source>nothing is being recorded: press Start first</source>
        <translation>es wird nichts aufgezeichnet: zuerst Start drücken</translation>
    </message>
    <message>
        <source>a ring needs at least 3 points, %1 recorded</source>
        <translation>ein Ring braucht mindestens 3 Punkte, %1 aufgezeichnet</translation>
    </message>
    <message>
        <source>the %1 points lie on a line and enclose no area: drive around the area</source>
        <translation>die %1 Punkte liegen auf einer Linie und umschließen keine Fläche: um die Fläche herumfahren</translation>
    </message>
    <message>
        <source>%1 points, %2 m</source>
        <translation>%1 Punkte, %2 m</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>Keine Aufzeichnung</translation>
    </message>
    <message>
        <source>Paused by the operator: %1</source>
        <translation>Vom Bediener pausiert: %1</translation>
    </message>
    <message>
        <source>Ring closed: %1</source>
        <translation>Ring geschlossen: %1</translation>
    </message>
    <message>
        <source>Paused: the fix is %1, recording needs %2: %3</source>
        <translation>Pausiert: der Fix ist %1, die Aufzeichnung braucht %2: %3</translation>
    </message>
    <message>
        <source>Recording (a point every %1 m): %2</source>
        <translation>Aufzeichnung (ein Punkt alle %1 m): %2</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::CaptureController</name>
    <message>
        <source>the robot changed before it answered</source>
        <translation>der Roboter wurde gewechselt, bevor er antwortete</translation>
    </message>
    <message>
        <source>no robot to capture with</source>
        <translation>kein Roboter zum Aufnehmen</translation>
    </message>
    <message>
        <source>capture label: %1</source>
        <translation>Aufnahme-Label: %1</translation>
    </message>
    <message>
        <source>capture: 1 in %1 frames</source>
        <translation>Aufnahme: 1 von %1 Frames</translation>
    </message>
    <message>
        <source>capture is not enabled on this robot (start parkbot-onboard with --capture-dir DIR)</source>
        <translation>Aufnahme ist auf diesem Roboter nicht aktiviert (parkbot-onboard mit --capture-dir DIR starten)</translation>
    </message>
    <message>
        <source>capture standing still: 1 frame in %1 s</source>
        <translation>Aufnahme im Stillstand: 1 Frame in %1 s</translation>
    </message>
    <message>
        <source>capture standing still: every frame</source>
        <translation>Aufnahme im Stillstand: jedes Frame</translation>
    </message>
    <message>
        <source>the robot did not report CAP_STILL_S (%1)</source>
        <translation>der Roboter hat CAP_STILL_S nicht gemeldet (%1)</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::ConnectionManager</name>
    <message>
        <source>Cannot connect to %1: %2</source>
        <translation>Verbindung zu %1 nicht möglich: %2</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::DemoController</name>
    <message>
        <source>no field</source>
        <translation>kein Feld</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>cannot plan %1: %2</source>
        <translation>%1 kann nicht geplant werden: %2</translation>
    </message>
    <message>
        <source>cannot listen on loopback port %1</source>
        <translation>kann nicht auf Loopback-Port %1 lauschen</translation>
    </message>
    <message>
        <source>robot %1 found, uploading the field</source>
        <translation>Roboter %1 gefunden, Feld wird hochgeladen</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>demo running at %1x: the operator is in control</source>
        <translation>Demo läuft mit %1x: der Bediener hat die Kontrolle</translation>
    </message>
    <message>
        <source>started %1</source>
        <translation>%1 gestartet</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::OnboardProcess</name>
    <message>
        <source>cannot start %1: %2</source>
        <translation>%1 kann nicht gestartet werden: %2</translation>
    </message>
    <message>
        <source>parkbot-onboard crashed (%1)</source>
        <translation>parkbot-onboard ist abgestürzt (%1)</translation>
    </message>
    <message>
        <source>parkbot-onboard exited with code %1</source>
        <translation>parkbot-onboard wurde mit Code %1 beendet</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::RunController</name>
    <message>
        <source>sent</source>
        <translation>gesendet</translation>
    </message>
    <message>
        <source>no answer yet, resent</source>
        <translation>noch keine Antwort, erneut gesendet</translation>
    </message>
    <message>
        <source>Cannot plan %1: %2</source>
        <translation>%1 kann nicht geplant werden: %2</translation>
    </message>
    <message>
        <source>no robot connected</source>
        <translation>kein Roboter verbunden</translation>
    </message>
    <message>
        <source>no field loaded</source>
        <translation>kein Feld geladen</translation>
    </message>
    <message>
        <source>plan digests agree: %1</source>
        <translation>Plan-Prüfsummen stimmen überein: %1</translation>
    </message>
    <message>
        <source>Upload failed: %1</source>
        <translation>Hochladen fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>angenommen</translation>
    </message>
    <message>
        <source>The trial could not be recorded: %1</source>
        <translation>Der Versuch konnte nicht aufgezeichnet werden: %1</translation>
    </message>
    <message>
        <source>refused by the robot (%1)</source>
        <translation>vom Roboter abgelehnt (%1)</translation>
    </message>
    <message>
        <source>no answer after %1 attempts</source>
        <translation>keine Antwort nach %1 Versuchen</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The end of trial %1 could not be recorded: %2</source>
        <translation>Das Ende von Versuch %1 konnte nicht aufgezeichnet werden: %2</translation>
    </message>
    <message>
        <source>in progress, %1 %</source>
        <translation>läuft, %1 %</translation>
    </message>
    <message>
        <source>not started: replaced by a new upload</source>
        <translation>nicht gestartet: durch ein neues Hochladen ersetzt</translation>
    </message>
    <message>
        <source>upload failed: %1</source>
        <translation>Hochladen fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>cycle done, an item in the bin</source>
        <translation>Zyklus fertig, ein Objekt im Behälter</translation>
    </message>
    <message>
        <source>cycle done, nothing picked</source>
        <translation>Zyklus fertig, nichts aufgesammelt</translation>
    </message>
    <message>
        <source>brush on</source>
        <translation>Bürste an</translation>
    </message>
    <message>
        <source>brush off</source>
        <translation>Bürste aus</translation>
    </message>
    <message>
        <source>NOT DELIVERED (%1): sent again as soon as the robot is heard</source>
        <translation>NICHT ZUGESTELLT (%1): wird erneut gesendet, sobald der Roboter zu hören ist</translation>
    </message>
    <message>
        <source>E-stop NOT delivered: %1. The station sends it again as soon as the robot is heard.</source>
        <translation>Not-Halt NICHT zugestellt: %1. Die Station sendet ihn erneut, sobald der Roboter zu hören ist.</translation>
    </message>
    <message>
        <source>refused by the robot: %1</source>
        <translation>vom Roboter abgelehnt: %1</translation>
    </message>
    <message>
        <source>the robot now reports plan %1, not the uploaded %2 (it restarted, or another station uploaded): upload the field again</source>
        <translation>der Roboter meldet jetzt Plan %1, nicht den hochgeladenen %2 (er wurde neu gestartet, oder eine andere Station hat hochgeladen): das Feld erneut hochladen</translation>
    </message>
    <message>
        <source>Plan no longer on the robot: %1</source>
        <translation>Plan nicht mehr auf dem Roboter: %1</translation>
    </message>
    <message>
        <source>the field cannot be planned: %1</source>
        <translation>das Feld lässt sich nicht planen: %1</translation>
    </message>
    <message>
        <source>planning the field first</source>
        <translation>das Feld wird zuerst geplant</translation>
    </message>
    <message>
        <source>the robot changed before the field was planned</source>
        <translation>der Roboter wechselte, bevor das Feld geplant war</translation>
    </message>
    <message>
        <source>the field to upload was replaced before it was planned</source>
        <translation>das hochzuladende Feld wurde ersetzt, bevor es geplant war</translation>
    </message>
    <message>
        <source>the field changed during the upload: upload it again</source>
        <translation>das Feld änderte sich während des Hochladens: erneut hochladen</translation>
    </message>
    <message>
        <source>not started: the field changed during the upload</source>
        <translation>nicht gestartet: das Feld änderte sich während des Hochladens</translation>
    </message>
</context>
<context>
    <name>parkbot::station::Station</name>
    <message>
        <source>Field check</source>
        <translation>Feldprüfung</translation>
    </message>
    <message>
        <source>Planning</source>
        <translation>Planung</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Meldungen</translation>
    </message>
    <message numerus="yes">
        <source>Messages (%n unseen)</source>
        <translation>
            <numerusform>Meldungen (%n ungesehen)</numerusform>
            <numerusform>Meldungen (%n ungesehen)</numerusform>
        </translation>
    </message>
    <message>
        <source>Area %1, perimeter %2</source>
        <translation>Fläche %1, Umfang %2</translation>
    </message>
    <message>
        <source>Planning failed: %1</source>
        <translation>Planung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>&amp;Save field as...</source>
        <translation>Feld &amp;speichern unter...</translation>
    </message>
    <message>
        <source>Write the field as GeoJSON, KML or OpenMower map.json</source>
        <translation>Das Feld als GeoJSON, KML oder OpenMower map.json schreiben</translation>
    </message>
    <message>
        <source>Field &amp;library...</source>
        <translation>Feld&amp;bibliothek...</translation>
    </message>
    <message>
        <source>Fields saved in the station&apos;s records, with every version</source>
        <translation>In den Aufzeichnungen der Station gespeicherte Felder, mit jeder Version</translation>
    </message>
    <message>
        <source>Export plan as &amp;GeoJSON...</source>
        <translation>Plan als &amp;GeoJSON exportieren...</translation>
    </message>
    <message>
        <source>Export plan as &amp;QGroundControl mission...</source>
        <translation>Plan als &amp;QGroundControl-Mission exportieren...</translation>
    </message>
    <message>
        <source>A .plan waypoint mission with the field as geofence, for generic MAVLink rovers</source>
        <translation>Eine .plan-Wegpunktmission mit dem Feld als Geofence, für generische MAVLink-Rover</translation>
    </message>
    <message>
        <source>Fie&amp;ld</source>
        <translation>&amp;Feld</translation>
    </message>
    <message>
        <source>&amp;Fit to field</source>
        <translation>&amp;An Feld anpassen</translation>
    </message>
    <message>
        <source>No field: open one or draw its boundary.</source>
        <translation>Kein Feld: eines öffnen oder seine Grenze zeichnen.</translation>
    </message>
    <message>
        <source>The field has problems: %1</source>
        <translation>Das Feld hat Probleme: %1</translation>
    </message>
    <message>
        <source>The field is not complete yet.</source>
        <translation>Das Feld ist noch nicht vollständig.</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Map background not changed: %1</source>
        <translation>Kartenhintergrund nicht geändert: %1</translation>
    </message>
    <message>
        <source>Map background: %1</source>
        <translation>Kartenhintergrund: %1</translation>
    </message>
    <message>
        <source>Records database unavailable, trials will not be recorded: %1</source>
        <translation>Aufzeichnungsdatenbank nicht verfügbar, Versuche werden nicht aufgezeichnet: %1</translation>
    </message>
    <message>
        <source>The field library needs the records database, which could not be opened.</source>
        <translation>Die Feldbibliothek braucht die Aufzeichnungsdatenbank, die nicht geöffnet werden konnte.</translation>
    </message>
    <message>
        <source>Field saved in the library as version %1</source>
        <translation>Feld in der Bibliothek als Version %1 gespeichert</translation>
    </message>
    <message>
        <source>Only a field without errors can be saved: see the field check.</source>
        <translation>Nur ein Feld ohne Fehler kann gespeichert werden: siehe Feldprüfung.</translation>
    </message>
    <message>
        <source>Save field</source>
        <translation>Feld speichern</translation>
    </message>
    <message>
        <source>%1: choose a .geojson, .kml or .json (OpenMower) file name</source>
        <translation>%1: einen .geojson-, .kml- oder .json-Dateinamen (OpenMower) wählen</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>There is no plan to export yet: plan the field first.</source>
        <translation>Es gibt noch keinen Plan zum Exportieren: zuerst das Feld planen.</translation>
    </message>
    <message>
        <source>Export QGroundControl mission</source>
        <translation>QGroundControl-Mission exportieren</translation>
    </message>
    <message>
        <source>Export plan</source>
        <translation>Plan exportieren</translation>
    </message>
    <message>
        <source>QGroundControl plan (*.plan)</source>
        <translation>QGroundControl-Plan (*.plan)</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson)</source>
        <translation>GeoJSON (*.geojson)</translation>
    </message>
    <message>
        <source>Plan exported to %1</source>
        <translation>Plan nach %1 exportiert</translation>
    </message>
    <message>
        <source>Plan not exported: %1</source>
        <translation>Plan nicht exportiert: %1</translation>
    </message>
    <message>
        <source>Recorded boundary</source>
        <translation>Aufgezeichnete Grenze</translation>
    </message>
    <message>
        <source>a boundary recorded by driving</source>
        <translation>eine durch Abfahren aufgezeichnete Grenze</translation>
    </message>
    <message numerus="yes">
        <source>The recorded boundary (%n points) is open in the field editor: check it and save it</source>
        <translation>
            <numerusform>Die aufgezeichnete Grenze (%n Punkt) ist im Feldeditor geöffnet: prüfen und speichern</numerusform>
            <numerusform>Die aufgezeichnete Grenze (%n Punkte) ist im Feldeditor geöffnet: prüfen und speichern</numerusform>
        </translation>
    </message>
    <message>
        <source>Could not open the field %1</source>
        <translation>Das Feld %1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Could not open the link %1</source>
        <translation>Die Verbindung %1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Opened %1: it has problems (Field check lists them); it cannot be planned</source>
        <translation>%1 geöffnet: es hat Probleme (die Feldprüfung listet sie); es kann nicht geplant werden</translation>
    </message>
    <message>
        <source>&amp;Reset panel layout</source>
        <translation>Bereiche &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Every panel back, docked where it was at the first start</source>
        <translation>Alle Bereiche wieder da, angedockt wie beim ersten Start</translation>
    </message>
    <message>
        <source>A run is under way. Closing the station tells the robot to abort it and ends the trial. Close anyway?</source>
        <translation>Ein Lauf ist im Gange. Das Schließen der Station lässt den Roboter ihn abbrechen und beendet den Versuch. Trotzdem schließen?</translation>
    </message>
    <message>
        <source>Run under way</source>
        <translation>Lauf im Gange</translation>
    </message>
    <message>
        <source>Quit and throw away the unsaved changes of the field?</source>
        <translation>Beenden und die ungespeicherten Änderungen des Feldes verwerfen?</translation>
    </message>
    <message>
        <source>%1 exists. Replace it?</source>
        <translation>%1 existiert. Ersetzen?</translation>
    </message>
    <message>
        <source>Area undefined (a ring crosses itself), perimeter %1</source>
        <translation>Fläche undefiniert (ein Ring kreuzt sich selbst), Umfang %1</translation>
    </message>
    <message>
        <source>Could not open the field %1: %2</source>
        <translation>Das Feld %1 konnte nicht geöffnet werden: %2</translation>
    </message>
</context>
<context>
    <name>parkbot::station::StationLive</name>
    <message>
        <source>Link open: %1</source>
        <translation>Verbindung offen: %1</translation>
    </message>
    <message>
        <source>Robot %1 is the active robot</source>
        <translation>Roboter %1 ist der aktive Roboter</translation>
    </message>
    <message>
        <source>Recording stopped (supervision goes on): %1</source>
        <translation>Aufzeichnung gestoppt (Überwachung läuft weiter): %1</translation>
    </message>
    <message>
        <source>Readiness and e-stop</source>
        <translation>Bereitschaft und Not-Halt</translation>
    </message>
    <message>
        <source>E-STOP  (F1)</source>
        <translation>E-STOP  (F1)</translation>
    </message>
    <message>
        <source>Stops the robot at once, without asking; latched until cleared in Commands</source>
        <translation>Stoppt den Roboter sofort, ohne Rückfrage; gesperrt, bis in Befehle aufgehoben</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Commands</source>
        <translation>Befehle</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>RTK corrections</source>
        <translation>RTK-Korrekturen</translation>
    </message>
    <message>
        <source>Record boundary</source>
        <translation>Grenze aufzeichnen</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Roboter</translation>
    </message>
    <message>
        <source>&amp;Manual drive (arrow keys)</source>
        <translation>&amp;Manuelles Fahren (Pfeiltasten)</translation>
    </message>
    <message>
        <source>Arrow keys drive the armed or paused robot; it stops when a key is released or the window loses focus</source>
        <translation>Pfeiltasten fahren den scharfgeschalteten oder pausierten Roboter; er hält, wenn eine Taste losgelassen wird oder das Fenster den Fokus verliert</translation>
    </message>
    <message>
        <source>&amp;Centre on robot</source>
        <translation>Auf Roboter &amp;zentrieren</translation>
    </message>
    <message>
        <source>&amp;E-stop (F1)</source>
        <translation>&amp;Not-Halt (F1)</translation>
    </message>
    <message>
        <source>Link &amp;signing key...</source>
        <translation>&amp;Signaturschlüssel der Verbindung...</translation>
    </message>
    <message>
        <source>the signing setting</source>
        <translation>die Signatureinstellung</translation>
    </message>
    <message>
        <source>The link is not signed</source>
        <translation>Die Verbindung ist nicht signiert</translation>
    </message>
    <message>
        <source>The link is signed with the chosen key</source>
        <translation>Die Verbindung ist mit dem gewählten Schlüssel signiert</translation>
    </message>
    <message>
        <source>Trial %1 had ended abruptly: it is listed as interrupted</source>
        <translation>Versuch %1 wurde abrupt beendet: er wird als unterbrochen geführt</translation>
    </message>
    <message>
        <source>Link lost: no frame from the robot for %1 s</source>
        <translation>Verbindung verloren: seit %1 s kein Frame vom Roboter</translation>
    </message>
    <message>
        <source>Link regained</source>
        <translation>Verbindung wiederhergestellt</translation>
    </message>
    <message>
        <source>Detection %1: p(trash) %2</source>
        <translation>Erkennung %1: p(Müll) %2</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>hält</translation>
    </message>
    <message>
        <source>Demo: %1</source>
        <translation>Demo: %1</translation>
    </message>
    <message>
        <source>Demo running at %1x: you are in control (pause, e-stop, manual drive)</source>
        <translation>Demo läuft mit %1x: Sie haben die Kontrolle (Pause, Not-Halt, manuelles Fahren)</translation>
    </message>
    <message>
        <source>station closed</source>
        <translation>Station geschlossen</translation>
    </message>
    <message>
        <source>Dataset capture</source>
        <translation>Datensatz-Aufnahme</translation>
    </message>
    <message>
        <source>Capture: %1</source>
        <translation>Aufnahme: %1</translation>
    </message>
    <message>
        <source>The robot&apos;s rule &quot;%1&quot; cannot be shown: %2</source>
        <translation>Die Regel des Roboters „%1“ kann nicht angezeigt werden: %2</translation>
    </message>
    <message>
        <source>The simulated robot has stopped: %1. Start the demo again to get a robot.</source>
        <translation>Der simulierte Roboter ist gestoppt: %1. Die Demo erneut starten, um einen Roboter zu bekommen.</translation>
    </message>
    <message>
        <source>Operator: %1 sent</source>
        <translation>Bediener: %1 gesendet</translation>
    </message>
    <message>
        <source>RTK corrections: %1</source>
        <translation>RTK-Korrekturen: %1</translation>
    </message>
    <message>
        <source>The planner&apos;s parameters changed after the upload: upload the field again.</source>
        <translation>Die Parameter des Planers haben sich nach dem Hochladen geändert: Feld erneut hochladen.</translation>
    </message>
    <message>
        <source>The field changed after the upload: upload it again.</source>
        <translation>Das Feld hat sich nach dem Hochladen geändert: erneut hochladen.</translation>
    </message>
    <message>
        <source>The robot cannot plan this field with these parameters: %1</source>
        <translation>Der Roboter kann dieses Feld mit diesen Parametern nicht planen: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::station::StationReview</name>
    <message>
        <source>&amp;Review trials...</source>
        <translation>Versuche &amp;auswerten...</translation>
    </message>
    <message>
        <source>Replay, compare, annotate and export the trials recorded in the station&apos;s database</source>
        <translation>Die in der Datenbank der Station aufgezeichneten Versuche wiedergeben, vergleichen, kommentieren und exportieren</translation>
    </message>
    <message>
        <source>Review trials</source>
        <translation>Versuche auswerten</translation>
    </message>
    <message>
        <source>The records database %1 could not be opened for review: %2</source>
        <translation>Die Aufzeichnungsdatenbank %1 konnte nicht zur Auswertung geöffnet werden: %2</translation>
    </message>
    <message>
        <source>The trials could not be listed: %1</source>
        <translation>Die Versuche konnten nicht aufgelistet werden: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::AboutDialog</name>
    <message>
        <source>About Parkbot</source>
        <translation>Über Parkbot</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Parkbot Station %1&lt;/h3&gt;&lt;p&gt;Ground station for an autonomous litter-picking robot for park lawns.&lt;/p&gt;&lt;p&gt;Autonomy core %2, Qt %3.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Parkbot-Station %1&lt;/h3&gt;&lt;p&gt;Bodenstation für einen autonomen Roboter, der Müll von Parkrasen aufsammelt.&lt;/p&gt;&lt;p&gt;Autonomiekern %2, Qt %3.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::MainWindow</name>
    <message>
        <source>Parkbot Station</source>
        <translation>Parkbot-Station</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Parkbot</source>
        <translation>&amp;Über Parkbot</translation>
    </message>
    <message>
        <source>No robot connected</source>
        <translation>Kein Roboter verbunden</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Ebenen</translation>
    </message>
    <message>
        <source>Scale %1 px/m</source>
        <translation>Maßstab %1 px/m</translation>
    </message>
    <message>
        <source>&amp;Open field...</source>
        <translation>Feld ö&amp;ffnen...</translation>
    </message>
    <message>
        <source>Open field</source>
        <translation>Feld öffnen</translation>
    </message>
    <message>
        <source>Open or import a field file (GeoJSON, KML, GML, OpenMower map.json)</source>
        <translation>Eine Felddatei öffnen oder importieren (GeoJSON, KML, GML, OpenMower map.json)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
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
        <source>Map &amp;background...</source>
        <translation>Karten&amp;hintergrund...</translation>
    </message>
    <message>
        <source>An MBTiles file, a georeferenced image with its world file, or an XYZ tile URL</source>
        <translation>Eine MBTiles-Datei, ein georeferenziertes Bild mit seinem World-File oder eine XYZ-Kachel-URL</translation>
    </message>
    <message>
        <source>&amp;Units</source>
        <translation>&amp;Einheiten</translation>
    </message>
    <message>
        <source>Decimal degrees</source>
        <translation>Dezimalgrad</translation>
    </message>
    <message>
        <source>Degrees, minutes, seconds</source>
        <translation>Grad, Minuten, Sekunden</translation>
    </message>
    <message>
        <source>Metric (m, ha)</source>
        <translation>Metrisch (m, ha)</translation>
    </message>
    <message>
        <source>Imperial (ft, acres)</source>
        <translation>Imperial (ft, acres)</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Bedienfelder</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <source>Map background</source>
        <translation>Kartenhintergrund</translation>
    </message>
    <message>
        <source>An MBTiles file, a georeferenced image (PNG/JPEG/TIFF with its world file beside it)
or an XYZ tile URL such as https://tile.example.org/{z}/{x}/{y}.png.
Empty: the plain grid.</source>
        <translation>Eine MBTiles-Datei, ein georeferenziertes Bild (PNG/JPEG/TIFF mit World-File daneben)
oder eine XYZ-Kachel-URL wie https://tile.example.org/{z}/{x}/{y}.png.
Leer: das einfache Gitter.</translation>
    </message>
    <message>
        <source>%1   E %2  N %3</source>
        <translation>%1   O %2  N %3</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::Units</name>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>E</source>
        <translation>O</translation>
    </message>
    <message>
        <source>W</source>
        <translation>W</translation>
    </message>
    <message>
        <source>%1 mi</source>
        <translation>%1 mi</translation>
    </message>
    <message>
        <source>%1 ft</source>
        <translation>%1 ft</translation>
    </message>
    <message>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 acres</source>
        <translation>%1 acres</translation>
    </message>
    <message>
        <source>%1 ft²</source>
        <translation>%1 ft²</translation>
    </message>
    <message>
        <source>%1 ha</source>
        <translation>%1 ha</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::CapturePanel</name>
    <message>
        <source>Off</source>
        <translation>Aus</translation>
    </message>
    <message>
        <source>Trash</source>
        <translation>Müll</translation>
    </message>
    <message>
        <source>No trash</source>
        <translation>Kein Müll</translation>
    </message>
    <message>
        <source>Stop saving frames</source>
        <translation>Speichern der Frames beenden</translation>
    </message>
    <message>
        <source>Save the camera&apos;s frames as trash: drive over litter laid out on the lawn</source>
        <translation>Kamera-Frames als Müll speichern: über auf dem Rasen ausgelegten Müll fahren</translation>
    </message>
    <message>
        <source>Save the camera&apos;s frames as no-trash: drive over clean lawn, shade included</source>
        <translation>Kamera-Frames als kein Müll speichern: über sauberen Rasen fahren, Schatten eingeschlossen</translation>
    </message>
    <message>
        <source>Save 1 frame in</source>
        <translation>1 Frame speichern von</translation>
    </message>
    <message>
        <source> camera frames</source>
        <translation> Kamera-Frames</translation>
    </message>
    <message>
        <source>Consecutive frames are nearly the same picture: saving every 4th at 20 frames/s keeps 5 a second</source>
        <translation>Aufeinanderfolgende Frames sind fast dasselbe Bild: jedes 4. bei 20 Frames/s ergibt 5 pro Sekunde</translation>
    </message>
    <message>
        <source>Robot: %1</source>
        <translation>Roboter: %1</translation>
    </message>
    <message>
        <source>CAPTURING as %1</source>
        <translation>NIMMT AUF als %1</translation>
    </message>
    <message>
        <source>TRASH</source>
        <translation>MÜLL</translation>
    </message>
    <message>
        <source>NO TRASH</source>
        <translation>KEIN MÜLL</translation>
    </message>
    <message>
        <source>Ready: not capturing</source>
        <translation>Bereit: keine Aufnahme</translation>
    </message>
    <message>
        <source>STOPPED by an error</source>
        <translation>durch einen Fehler GESTOPPT</translation>
    </message>
    <message>
        <source>Not enabled on this robot</source>
        <translation>Auf diesem Roboter nicht aktiviert</translation>
    </message>
    <message>
        <source>No capture status from a robot</source>
        <translation>Kein Aufnahmestatus von einem Roboter</translation>
    </message>
    <message>
        <source>Start parkbot-onboard with --capture-dir DIR to capture</source>
        <translation>parkbot-onboard mit --capture-dir DIR starten, um aufzunehmen</translation>
    </message>
    <message>
        <source>Trash: %1 frames · No trash: %2 frames
Dropped: %3 · %4</source>
        <translation>Müll: %1 Frames · Kein Müll: %2 Frames
Verworfen: %3 · %4</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>STATUS UNKNOWN (robot not heard): last seen CAPTURING as %1; it may still be capturing</source>
        <translation>STATUS UNBEKANNT (Roboter nicht zu hören): zuletzt AUFNAHME als %1; er nimmt vielleicht noch auf</translation>
    </message>
    <message>
        <source>Last known: Trash %1 frames · No trash %2 frames</source>
        <translation>Zuletzt bekannt: Müll %1 Frames · Kein Müll %2 Frames</translation>
    </message>
    <message>
        <source>Standing still</source>
        <translation>Im Stillstand</translation>
    </message>
    <message>
        <source>1 frame in </source>
        <translation>1 Frame in </translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>every frame</source>
        <translation>jedes Frame</translation>
    </message>
    <message>
        <source>While the robot stands still its frames are copies of one picture: keep one in this many seconds until it moves 5 cm or turns 5° (lowest: every frame)</source>
        <translation>Steht der Roboter still, sind seine Frames Kopien eines Bildes: eines in so vielen Sekunden behalten, bis er 5 cm fährt oder sich um 5° dreht (kleinster Wert: jedes Frame)</translation>
    </message>
    <message>
        <source>Standing still: %1; older robot software has none and saves every frame it is set to</source>
        <translation>Im Stillstand: %1; ältere Robotersoftware hat ihn nicht und speichert jedes eingestellte Frame</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::CommandPanel</name>
    <message>
        <source>E-STOP  (F1)</source>
        <translation>E-STOP  (F1)</translation>
    </message>
    <message>
        <source>Emergency stop: the robot stops at once and stays stopped until the e-stop is cleared. F1 works from any panel.</source>
        <translation>Not-Halt: der Roboter hält sofort an und bleibt stehen, bis der Not-Halt aufgehoben wird. F1 funktioniert in jedem Bedienfeld.</translation>
    </message>
    <message>
        <source>⚠ E-STOP LATCHED — hold “Clear e-stop” to release</source>
        <translation>⚠ E-STOP GESPERRT — „Not-Halt aufheben“ gedrückt halten zum Lösen</translation>
    </message>
    <message>
        <source>Upload field</source>
        <translation>Feld hochladen</translation>
    </message>
    <message>
        <source>Send the planner parameters and the field, and check the robot&apos;s plan digest</source>
        <translation>Planerparameter und Feld senden und die Plan-Prüfsumme des Roboters prüfen</translation>
    </message>
    <message>
        <source>Arm (hold)</source>
        <translation>Scharfschalten (halten)</translation>
    </message>
    <message>
        <source>Arm the robot: press and hold 1 s</source>
        <translation>Den Roboter scharfschalten: 1 s gedrückt halten</translation>
    </message>
    <message>
        <source>Start (hold)</source>
        <translation>Start (halten)</translation>
    </message>
    <message>
        <source>Start the mission: press and hold 1 s</source>
        <translation>Die Mission starten: 1 s gedrückt halten</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Stop where it is; resume later</source>
        <translation>An Ort und Stelle anhalten; später fortsetzen</translation>
    </message>
    <message>
        <source>Resume (hold)</source>
        <translation>Fortsetzen (halten)</translation>
    </message>
    <message>
        <source>Continue the mission: press and hold 1 s</source>
        <translation>Die Mission fortsetzen: 1 s gedrückt halten</translation>
    </message>
    <message>
        <source>Clear e-stop (hold)</source>
        <translation>Not-Halt aufheben (halten)</translation>
    </message>
    <message>
        <source>Release a latched e-stop (the robot goes to idle): press and hold 1 s</source>
        <translation>Einen gesperrten Not-Halt lösen (der Roboter geht in den Leerlauf): 1 s gedrückt halten</translation>
    </message>
    <message>
        <source>Rake cycle (hold)</source>
        <translation>Harkenzyklus (halten)</translation>
    </message>
    <message>
        <source>Run one pickup cycle: press and hold 1 s</source>
        <translation>Einen Aufsammelzyklus ausführen: 1 s gedrückt halten</translation>
    </message>
    <message>
        <source>Brush on/off (hold)</source>
        <translation>Bürste an/aus (halten)</translation>
    </message>
    <message>
        <source>Switch the brush: press and hold 1 s</source>
        <translation>Die Bürste schalten: 1 s gedrückt halten</translation>
    </message>
    <message>
        <source>… pending, attempt %1: %2</source>
        <translation>… ausstehend, Versuch %1: %2</translation>
    </message>
    <message>
        <source>… pending: %1</source>
        <translation>… ausstehend: %1</translation>
    </message>
    <message>
        <source>✔ acknowledged in %1 ms%2: %3</source>
        <translation>✔ bestätigt in %1 ms%2: %3</translation>
    </message>
    <message>
        <source> after %1 attempts</source>
        <translation> nach %1 Versuchen</translation>
    </message>
    <message>
        <source>✖ failed: %1</source>
        <translation>✖ fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Abort (hold)</source>
        <translation>Abbrechen (halten)</translation>
    </message>
    <message>
        <source>End the mission; the robot stops and disarms: press and hold 1 s</source>
        <translation>Die Mission beenden; der Roboter hält an und wird entschärft: 1 s gedrückt halten</translation>
    </message>
    <message>
        <source>E-stop</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Scharfschalten</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Clear e-stop</source>
        <translation>Not-Halt aufheben</translation>
    </message>
    <message>
        <source>Rake cycle</source>
        <translation>Harkenzyklus</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Bürste</translation>
    </message>
    <message>
        <source>No command sent yet.</source>
        <translation>Noch kein Befehl gesendet.</translation>
    </message>
    <message>
        <source>The answers to the last two commands, newest first; each button&apos;s tooltip has its own</source>
        <translation>Die Antworten auf die letzten zwei Befehle, die neueste zuerst; jeder Knopf hat seine im Tooltip</translation>
    </message>
    <message>
        <source>Last: %1</source>
        <translation>Zuletzt: %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::ConnectionWidget</name>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <source>Link URL forms:
udp://:14550  listen on UDP port 14550
udp://HOST:PORT  send to a robot
tcp://HOST:PORT  TCP client;  tcp://:PORT  TCP server
serial:///dev/ttyUSB0?baud=57600  telemetry radio</source>
        <translation>Formen der Verbindungs-URL:
udp://:14550  auf UDP-Port 14550 lauschen
udp://HOST:PORT  an einen Roboter senden
tcp://HOST:PORT  TCP-Client;  tcp://:PORT  TCP-Server
serial:///dev/ttyUSB0?baud=57600  Telemetriefunk</translation>
    </message>
    <message>
        <source>Open or close the link</source>
        <translation>Die Verbindung öffnen oder schließen</translation>
    </message>
    <message>
        <source>Robots heard on this link by system id; commands go to the selected one</source>
        <translation>Auf dieser Verbindung gehörte Roboter nach System-ID; Befehle gehen an den ausgewählten</translation>
    </message>
    <message>
        <source>&amp;Link:</source>
        <translation>&amp;Verbindung:</translation>
    </message>
    <message>
        <source>&amp;Robots:</source>
        <translation>&amp;Roboter:</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Listening on %1: waiting for a robot&apos;s heartbeat</source>
        <translation>Lausche auf %1: warte auf den Heartbeat eines Roboters</translation>
    </message>
    <message>
        <source>Connected to robot %1 on %2</source>
        <translation>Verbunden mit Roboter %1 über %2</translation>
    </message>
    <message>
        <source>▶ Robot %1 (active)</source>
        <translation>▶ Roboter %1 (aktiv)</translation>
    </message>
    <message>
        <source>Robot %1</source>
        <translation>Roboter %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::HoldButton</name>
    <message>
        <source>Press and hold for %1 s to confirm</source>
        <translation>Zum Bestätigen %1 s gedrückt halten</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::ReadinessBar</name>
    <message>
        <source>Whether the robot may be started, and what stops it</source>
        <translation>Ob der Roboter gestartet werden darf und was ihn daran hindert</translation>
    </message>
    <message>
        <source>no link open</source>
        <translation>keine Verbindung offen</translation>
    </message>
    <message>
        <source>MANUAL DRIVE: the arrow keys drive the robot</source>
        <translation>MANUELLES FAHREN: die Pfeiltasten fahren den Roboter</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::StatusPanel</name>
    <message>
        <source>Mission</source>
        <translation>Mission</translation>
    </message>
    <message>
        <source>The robot&apos;s mission state</source>
        <translation>Der Missionszustand des Roboters</translation>
    </message>
    <message>
        <source>Accuracy</source>
        <translation>Genauigkeit</translation>
    </message>
    <message>
        <source>Horizontal accuracy the receiver reports (1 sigma)</source>
        <translation>Vom Empfänger gemeldete horizontale Genauigkeit (1 Sigma)</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Akku</translation>
    </message>
    <message>
        <source>Battery charge and voltage</source>
        <translation>Akkuladung und Spannung</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Ground speed</source>
        <translation>Geschwindigkeit über Grund</translation>
    </message>
    <message>
        <source>Cross-track</source>
        <translation>Querabweichung</translation>
    </message>
    <message>
        <source>Distance from the planned path</source>
        <translation>Abstand vom geplanten Pfad</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Fortschritt</translation>
    </message>
    <message>
        <source>Path legs done of all legs</source>
        <translation>Erledigte Pfadabschnitte von allen Abschnitten</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Frame loss, radio signal (RADIO_STATUS) and command round trip</source>
        <translation>Frameverlust, Funksignal (RADIO_STATUS) und Befehlsumlaufzeit</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>The robot&apos;s plan digest against the station&apos;s</source>
        <translation>Die Plan-Prüfsumme des Roboters im Vergleich zu der der Station</translation>
    </message>
    <message>
        <source>Bandwidth</source>
        <translation>Bandbreite</translation>
    </message>
    <message>
        <source>Bytes per second in and out against the 5 KB/s radio budget</source>
        <translation>Bytes pro Sekunde ein und aus im Vergleich zum Funkbudget von 5 KB/s</translation>
    </message>
    <message>
        <source>%p % of the radio budget</source>
        <translation>%p % des Funkbudgets</translation>
    </message>
    <message>
        <source>RTK FIXED</source>
        <translation>RTK FIXED</translation>
    </message>
    <message>
        <source>RTK FLOAT</source>
        <translation>RTK FLOAT</translation>
    </message>
    <message>
        <source>DGPS</source>
        <translation>DGPS</translation>
    </message>
    <message>
        <source>GPS 3D (no corrections)</source>
        <translation>GPS 3D (ohne Korrekturen)</translation>
    </message>
    <message>
        <source>GPS 2D</source>
        <translation>GPS 2D</translation>
    </message>
    <message>
        <source>NO GNSS REPORT</source>
        <translation>KEIN GNSS-BERICHT</translation>
    </message>
    <message>
        <source>NO FIX</source>
        <translation>KEIN FIX</translation>
    </message>
    <message>
        <source> (armed)</source>
        <translation> (scharf)</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 % (%2 V)</source>
        <translation>%1 % (%2 V)</translation>
    </message>
    <message>
        <source>%1 m/s</source>
        <translation>%1 m/s</translation>
    </message>
    <message>
        <source>%1 % (leg %2 of %3)</source>
        <translation>%1 % (Abschnitt %2 von %3)</translation>
    </message>
    <message>
        <source>%1 lost · RSSI %2 · RTT %3</source>
        <translation>%1 verloren · RSSI %2 · RTT %3</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>k. A.</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>robot: not reported</source>
        <translation>Roboter: nicht gemeldet</translation>
    </message>
    <message>
        <source>robot %1 (no station plan)</source>
        <translation>Roboter %1 (kein Stationsplan)</translation>
    </message>
    <message>
        <source>✔ digests agree (%1)</source>
        <translation>✔ Prüfsummen stimmen überein (%1)</translation>
    </message>
    <message>
        <source>✖ digests differ: robot %1, station %2</source>
        <translation>✖ Prüfsummen weichen ab: Roboter %1, Station %2</translation>
    </message>
    <message>
        <source>GNSS fix: the robot drives its mission only with RTK fixed. Satellites used in the fix; age of the RTK corrections the receiver has</source>
        <translation>GNSS-Fix: der Roboter fährt seine Mission nur mit RTK Fixed. Im Fix verwendete Satelliten; Alter der RTK-Korrekturen, die der Empfänger hat</translation>
    </message>
    <message>
        <source>sats n/a</source>
        <translation>Sat. k. A.</translation>
    </message>
    <message numerus="yes">
        <source>%n sats</source>
        <translation>
            <numerusform>%n Sat.</numerusform>
            <numerusform>%n Sat.</numerusform>
        </translation>
    </message>
    <message>
        <source>corr n/a</source>
        <translation>Korr. k. A.</translation>
    </message>
    <message>
        <source>corr %1 s</source>
        <translation>Korr. %1 s</translation>
    </message>
    <message>
        <source>%1
%2 · %3</source>
        <translation>%1
%2 · %3</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>untätig</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>scharf</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>pausiert</translation>
    </message>
    <message>
        <source>picking</source>
        <translation>sammelt auf</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>hält</translation>
    </message>
    <message>
        <source>e-stopped</source>
        <translation>per Not-Halt gestoppt</translation>
    </message>
    <message>
        <source>state %1</source>
        <translation>Zustand %1</translation>
    </message>
    <message>
        <source>⚠ OVER the radio budget: %1 % (lower the stream rates)</source>
        <translation>⚠ ÜBER dem Funkbudget: %1 % (Datenraten senken)</translation>
    </message>
    <message>
        <source>%1 (%2 s old)</source>
        <translation>%1 (vor %2 s)</translation>
    </message>
    <message>
        <source>100 % (all %1 legs)</source>
        <translation>100 % (alle %1 Abschnitte)</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>vor %1 s</translation>
    </message>
    <message>
        <source>%1 (last known, %2)</source>
        <translation>%1 (zuletzt bekannt, %2)</translation>
    </message>
    <message>
        <source>NOTHING HEARD for %1 s</source>
        <translation>NICHTS EMPFANGEN seit %1 s</translation>
    </message>
    <message>
        <source>LAST KNOWN (%1):
%2
%3 · %4</source>
        <translation>ZULETZT BEKANNT (%1):
%2
%3 · %4</translation>
    </message>
    <message>
        <source>%1 of %2 KB/s (in %3, out %4)</source>
        <translation>%1 von %2 KB/s (ein %3, aus %4)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::CameraPanel</name>
    <message>
        <source>No camera image yet</source>
        <translation>Noch kein Kamerabild</translation>
    </message>
    <message>
        <source>The camera&apos;s latest image of the patch ahead of the robot</source>
        <translation>Das neueste Kamerabild der Fläche vor dem Roboter</translation>
    </message>
    <message>
        <source>p(trash) per frame</source>
        <translation>p(Müll) pro Frame</translation>
    </message>
    <message>
        <source>pickup trigger</source>
        <translation>Aufsammel-Auslöser</translation>
    </message>
    <message>
        <source>robot time (s)</source>
        <translation>Roboterzeit (s)</translation>
    </message>
    <message>
        <source>p(trash)</source>
        <translation>p(Müll)</translation>
    </message>
    <message>
        <source>Each frame&apos;s p(trash), the moving average of the decision window, the paper&apos;s thresholds and the pickup triggers</source>
        <translation>p(Müll) jedes Frames, der gleitende Mittelwert des Entscheidungsfensters, die Schwellen aus dem Paper und die Aufsammel-Auslöser</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Detections; click one (or press Enter) to centre the map on it</source>
        <translation>Erkennungen; eine anklicken (oder Enter drücken), um die Karte darauf zu zentrieren</translation>
    </message>
    <message>
        <source>moving average of %1</source>
        <translation>gleitender Mittelwert über %1</translation>
    </message>
    <message>
        <source>p(trash) per frame (thin)</source>
        <translation>p(Müll) pro Frame (dünn)</translation>
    </message>
    <message>
        <source>moving average of %1 (thick)</source>
        <translation>gleitender Mittelwert über %1 (dick)</translation>
    </message>
    <message>
        <source>%1 frame is trash</source>
        <translation>%1 Frame ist Müll</translation>
    </message>
    <message>
        <source>%1 pickup starts</source>
        <translation>%1 Aufsammeln beginnt</translation>
    </message>
    <message>
        <source>No frames yet</source>
        <translation>Noch keine Frames</translation>
    </message>
    <message numerus="yes">
        <source>Moving average of %1: %2 (pickup above %3) – %n trigger(s)</source>
        <translation>
            <numerusform>Gleitender Mittelwert über %1: %2 (Aufsammeln über %3) – %n Auslösung</numerusform>
            <numerusform>Gleitender Mittelwert über %1: %2 (Aufsammeln über %3) – %n Auslösungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Waiting for the camera</source>
        <translation>Warte auf die Kamera</translation>
    </message>
    <message>
        <source>Frame at t = %1 s: p(trash) %2</source>
        <translation>Frame bei t = %1 s: p(Müll) %2</translation>
    </message>
    <message>
        <source>Image at t = %1 s: p(trash) not received</source>
        <translation>Bild bei t = %1 s: p(Müll) nicht empfangen</translation>
    </message>
    <message>
        <source>Image at t = %1 s: p(trash) %2, %3</source>
        <translation>Bild bei t = %1 s: p(Müll) %2, %3</translation>
    </message>
    <message>
        <source>TRASH</source>
        <translation>MÜLL</translation>
    </message>
    <message>
        <source>no trash</source>
        <translation>kein Müll</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>Detection %1; click to centre the map on it</source>
        <translation>Erkennung %1; anklicken, um die Karte darauf zu zentrieren</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::CoverageLayer</name>
    <message>
        <source>ETA unknown</source>
        <translation>Restzeit unbekannt</translation>
    </message>
    <message>
        <source>ETA %1 h %2 min</source>
        <translation>Restzeit %1 h %2 min</translation>
    </message>
    <message>
        <source>ETA %1 min %2 s</source>
        <translation>Restzeit %1 min %2 s</translation>
    </message>
    <message>
        <source>ETA %1 s</source>
        <translation>Restzeit %1 s</translation>
    </message>
    <message>
        <source>Covered %1 % – %2 m² left – %3</source>
        <translation>Abgedeckt %1 % – %2 m² übrig – %3</translation>
    </message>
    <message>
        <source>Covered cells</source>
        <translation>Abgedeckte Zellen</translation>
    </message>
    <message>
        <source>mission done</source>
        <translation>Mission fertig</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::DetectionLayer</name>
    <message>
        <source>Detections and pickups</source>
        <translation>Erkennungen und Aufsammelvorgänge</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>Detection %1: %2</source>
        <translation>Erkennung %1: %2</translation>
    </message>
    <message>
        <source>p(trash) %1</source>
        <translation>p(Müll) %1</translation>
    </message>
    <message>
        <source>at t = %1 s</source>
        <translation>bei t = %1 s</translation>
    </message>
    <message>
        <source>Pickup: picked at t = %1 s</source>
        <translation>Aufsammeln: aufgesammelt bei t = %1 s</translation>
    </message>
    <message>
        <source>Pickup: missed at t = %1 s</source>
        <translation>Aufsammeln: verfehlt bei t = %1 s</translation>
    </message>
    <message>
        <source>no thumbnail received</source>
        <translation>kein Vorschaubild empfangen</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::MessageLogModel</name>
    <message>
        <source>EMERGENCY</source>
        <translation>NOTFALL</translation>
    </message>
    <message>
        <source>ALERT</source>
        <translation>ALARM</translation>
    </message>
    <message>
        <source>CRITICAL</source>
        <translation>KRITISCH</translation>
    </message>
    <message>
        <source>ERROR</source>
        <translation>FEHLER</translation>
    </message>
    <message>
        <source>WARNING</source>
        <translation>WARNUNG</translation>
    </message>
    <message>
        <source>NOTICE</source>
        <translation>HINWEIS</translation>
    </message>
    <message>
        <source>INFO</source>
        <translation>INFO</translation>
    </message>
    <message>
        <source>DEBUG</source>
        <translation>DEBUG</translation>
    </message>
    <message>
        <source>UNKNOWN</source>
        <translation>UNBEKANNT</translation>
    </message>
    <message>
        <source>[severity %1 is not a MAVLink severity] %2</source>
        <translation>[Schweregrad %1 ist kein MAVLink-Schweregrad] %2</translation>
    </message>
    <message>
        <source>robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>%1 %2 from the %3: %4</source>
        <translation>%1 %2 von %3: %4</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Schweregrad</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::MessagesPanel</name>
    <message>
        <source>Show messages of this severity and more severe ones</source>
        <translation>Meldungen dieses Schweregrads und schwerwiegendere anzeigen</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Alle</translation>
    </message>
    <message>
        <source>%1 and worse</source>
        <translation>%1 und schlimmer</translation>
    </message>
    <message>
        <source>Filter text</source>
        <translation>Text filtern</translation>
    </message>
    <message>
        <source>Show only messages containing this text</source>
        <translation>Nur Meldungen anzeigen, die diesen Text enthalten</translation>
    </message>
    <message>
        <source>Mark all seen</source>
        <translation>Alle als gesehen markieren</translation>
    </message>
    <message>
        <source>No messages</source>
        <translation>Keine Meldungen</translation>
    </message>
    <message>
        <source>%1 %2 (%3): %4</source>
        <translation>%1 %2 (%3): %4</translation>
    </message>
    <message>
        <source>robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>Messages came while you read back: scroll to the newest and follow new ones again</source>
        <translation>Während Sie zurücklasen, kamen Meldungen: zur neuesten scrollen und neuen wieder folgen</translation>
    </message>
    <message>
        <source>Important messages (warnings and worse) count as not seen until their row has been on screen for a second: this counts them all as seen</source>
        <translation>Wichtige Meldungen (Warnungen und Schlimmeres) gelten als ungesehen, bis ihre Zeile eine Sekunde lang sichtbar war: dies zählt sie alle als gesehen</translation>
    </message>
    <message numerus="yes">
        <source>%n new below</source>
        <translation>
            <numerusform>%n neue unten</numerusform>
            <numerusform>%n neue unten</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>⚠ Mark %n seen</source>
        <translation>
            <numerusform>⚠ %n quittieren</numerusform>
            <numerusform>⚠ %n quittieren</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::RobotLayer</name>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Horizontal accuracy of the robot&apos;s position fix</source>
        <translation>Horizontale Genauigkeit des Positions-Fix des Roboters</translation>
    </message>
    <message>
        <source>Robot (arrow points along its heading)</source>
        <translation>Roboter (Pfeil zeigt in Fahrtrichtung)</translation>
    </message>
    <message>
        <source>Camera detection patch (0.3 m x 0.3 m)</source>
        <translation>Erkennungsfläche der Kamera (0,3 m x 0,3 m)</translation>
    </message>
    <message>
        <source>HOLD</source>
        <translation>HALT</translation>
    </message>
    <message>
        <source>HOLD: %1</source>
        <translation>HALT: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::TrailLayer</name>
    <message>
        <source>Trail</source>
        <translation>Spur</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::Background</name>
    <message>
        <source>Offline tiles</source>
        <translation>Offline-Kacheln</translation>
    </message>
    <message>
        <source>Offline tiles: %1</source>
        <translation>Offline-Kacheln: %1</translation>
    </message>
    <message>
        <source>Map tiles</source>
        <translation>Kartenkacheln</translation>
    </message>
    <message>
        <source>Image: %1</source>
        <translation>Bild: %1</translation>
    </message>
    <message>
        <source>Grid (no imagery)</source>
        <translation>Raster (keine Luftbilder)</translation>
    </message>
    <message>
        <source>Tile server: %1</source>
        <translation>Kachelserver: %1</translation>
    </message>
    <message>
        <source>Map backgrounds (*.mbtiles *.png *.jpg *.jpeg *.tif *.tiff);;Offline tiles (*.mbtiles);;Georeferenced images (*.png *.jpg *.jpeg *.tif *.tiff)</source>
        <translation>Kartenhintergründe (*.mbtiles *.png *.jpg *.jpeg *.tif *.tiff);;Offline-Kacheln (*.mbtiles);;Georeferenzierte Bilder (*.png *.jpg *.jpeg *.tif *.tiff)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::GeoImageLayer</name>
    <message>
        <source>Background image</source>
        <translation>Hintergrundbild</translation>
    </message>
    <message>
        <source>Image %1: no such file</source>
        <translation>Bild %1: Datei nicht vorhanden</translation>
    </message>
    <message>
        <source>Image %1 has no world file beside it (%2.pgw, .jgw, .tfw or .wld)</source>
        <translation>Bild %1 hat kein World-File daneben (%2.pgw, .jgw, .tfw oder .wld)</translation>
    </message>
    <message>
        <source>World file %1 is in metres: say which UTM zone (e.g. EPSG:32632 or UTM 32N)</source>
        <translation>World-File %1 ist in Metern: bitte die UTM-Zone angeben (z. B. EPSG:32632 oder UTM 32N)</translation>
    </message>
    <message>
        <source>Image %1: %2</source>
        <translation>Bild %1: %2</translation>
    </message>
    <message>
        <source>Image %1 is %2 x %3 pixels; at most %4 million pixels are shown: use a tile set (MBTiles)</source>
        <translation>Bild %1 hat %2 x %3 Pixel; höchstens %4 Millionen Pixel werden angezeigt: einen Kachelsatz (MBTiles) verwenden</translation>
    </message>
    <message>
        <source>Image %1: cannot read it (%2)</source>
        <translation>Bild %1: kann nicht gelesen werden (%2)</translation>
    </message>
    <message>
        <source>Image %1: its world file %2 puts it off the globe (as %3)</source>
        <translation>Bild %1: sein World-File %2 legt es außerhalb des Globus (als %3)</translation>
    </message>
    <message>
        <source>Image %1: its world file %2 does not fit %3 (%4)</source>
        <translation>Bild %1: sein World-File %2 passt nicht zu %3 (%4)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::GridBackgroundLayer</name>
    <message>
        <source>Grid</source>
        <translation>Gitter</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::ImageOffsetWidget</name>
    <message>
        <source>Moves the background image east (negative: west) to line it up with RTK positions</source>
        <translation>Verschiebt das Hintergrundbild nach Osten (negativ: Westen), um es mit RTK-Positionen abzugleichen</translation>
    </message>
    <message>
        <source>Moves the background image north (negative: south) to line it up with RTK positions</source>
        <translation>Verschiebt das Hintergrundbild nach Norden (negativ: Süden), um es mit RTK-Positionen abzugleichen</translation>
    </message>
    <message>
        <source>&amp;Reset offset</source>
        <translation>Versatz &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Puts the image back where its world file places it</source>
        <translation>Setzt das Bild dorthin zurück, wo sein World-File es platziert</translation>
    </message>
    <message>
        <source>&amp;East offset:</source>
        <translation>&amp;Ost-Versatz:</translation>
    </message>
    <message>
        <source>&amp;North offset:</source>
        <translation>&amp;Nord-Versatz:</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::LayerListWidget</name>
    <message>
        <source>Show or hide the layer &quot;%1&quot;</source>
        <translation>Die Ebene &quot;%1&quot; ein- oder ausblenden</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::MapView</name>
    <message>
        <source>%1 km</source>
        <translation>%1 km</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::MbtilesWorker</name>
    <message>
        <source>%1 has no tile %2/%3/%4</source>
        <translation>%1 hat keine Kachel %2/%3/%4</translation>
    </message>
    <message>
        <source>%1: tile %2/%3/%4 is not a readable image</source>
        <translation>%1: Kachel %2/%3/%4 ist kein lesbares Bild</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::TileLayer</name>
    <message>
        <source>Background tiles</source>
        <translation>Hintergrundkacheln</translation>
    </message>
    <message>
        <source>tile %1/%2/%3 is not a readable image</source>
        <translation>Kachel %1/%2/%3 ist kein lesbares Bild</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::XyzTileSource</name>
    <message>
        <source>tile %1/%2/%3 from %4 is not a readable image</source>
        <translation>Kachel %1/%2/%3 von %4 ist kein lesbares Bild</translation>
    </message>
    <message>
        <source>© OpenStreetMap contributors</source>
        <translation>© OpenStreetMap-Mitwirkende</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::models::FieldDraft</name>
    <message>
        <source>Boundary</source>
        <translation>Grenze</translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation>Hindernis %1</translation>
    </message>
    <message>
        <source>Obstacle %1 &apos;%2&apos;</source>
        <translation>Hindernis %1 &apos;%2&apos;</translation>
    </message>
    <message>
        <source>No boundary yet: draw the outline of the field.</source>
        <translation>Noch keine Grenze: den Umriss des Feldes zeichnen.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::models::ProblemListModel</name>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <source>, edge %1-%2 crosses edge %3-%4</source>
        <translation>, Kante %1-%2 kreuzt Kante %3-%4</translation>
    </message>
    <message>
        <source>, vertex %1</source>
        <translation>, Eckpunkt %1</translation>
    </message>
    <message>
        <source>Click to show it on the map.</source>
        <translation>Klicken, um es auf der Karte anzuzeigen.</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Schweregrad</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>Ort</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::ClearanceLayer</name>
    <message>
        <source>Clearance band</source>
        <translation>Sicherheitsabstandsband</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::PickStartTool</name>
    <message>
        <source>Click the robot&apos;s start position on the map (Esc cancels)</source>
        <translation>Die Startposition des Roboters auf der Karte anklicken (Esc bricht ab)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::PlanPathLayer</name>
    <message>
        <source>Planned path</source>
        <translation>Geplanter Pfad</translation>
    </message>
    <message>
        <source>S</source>
        <comment>start marker</comment>
        <translation>S</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::PlannerParamsForm</name>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Upload sends these values to the robot, which plans with them (not with the start point: the robot starts at the default start).</source>
        <translation>Hochladen sendet diese Werte an den Roboter, der mit ihnen plant (nicht den Startpunkt: der Roboter beginnt am Standardstart).</translation>
    </message>
    <message>
        <source>R&amp;obot&apos;s values</source>
        <translation>R&amp;oboterwerte</translation>
    </message>
    <message>
        <source>Put back the mission&apos;s values: the lanes, clearance and speed the robot is made for</source>
        <translation>Die Werte der Mission wiederherstellen: Bahnen, Abstand und Geschwindigkeit, für die der Roboter gebaut ist</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Cell size = side of the camera&apos;s detection zone, metres (0.06 to 5)</source>
        <translation>Zellgröße = Seitenlänge der Erkennungszone der Kamera, Meter (0,06 bis 5)</translation>
    </message>
    <message>
        <source>&amp;Cell size:</source>
        <translation>&amp;Zellgröße:</translation>
    </message>
    <message>
        <source>Scan (straight lanes)</source>
        <translation>Scan (gerade Bahnen)</translation>
    </message>
    <message>
        <source>Spiral</source>
        <translation>Spirale</translation>
    </message>
    <message>
        <source>Scan: lanes along the lane direction, few turns. Spiral: Spiral-STC.</source>
        <translation>Scan: Bahnen entlang der Bahnrichtung, wenige Wenden. Spirale: Spiral-STC.</translation>
    </message>
    <message>
        <source>&amp;Pattern:</source>
        <translation>&amp;Muster:</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Lane direction, degrees counter-clockwise from east (-180 to 180)</source>
        <translation>Bahnrichtung, Grad gegen den Uhrzeigersinn ab Osten (-180 bis 180)</translation>
    </message>
    <message>
        <source>&amp;Auto</source>
        <translation>&amp;Auto</translation>
    </message>
    <message>
        <source>Try the boundary&apos;s edge directions and a sweep; keep the grid with most cells and fewest runs</source>
        <translation>Die Kantenrichtungen der Grenze und einen Durchlauf probieren; das Gitter mit den meisten Zellen und den wenigsten Bahnen behalten</translation>
    </message>
    <message>
        <source>Lane an&amp;gle:</source>
        <translation>Bahn&amp;winkel:</translation>
    </message>
    <message>
        <source>Extra distance kept from boundary and obstacles: half the robot&apos;s width minus half the detection zone, metres (0 to 2)</source>
        <translation>Zusätzlicher Abstand zu Grenze und Hindernissen: halbe Roboterbreite minus halbe Erkennungszone, Meter (0 bis 2)</translation>
    </message>
    <message>
        <source>C&amp;learance:</source>
        <translation>Sicherheits&amp;abstand:</translation>
    </message>
    <message>
        <source>Robot width:</source>
        <translation>Roboterbreite:</translation>
    </message>
    <message>
        <source>Pick on &amp;map</source>
        <translation>Auf &amp;Karte wählen</translation>
    </message>
    <message>
        <source>Click the robot&apos;s position on the map; the tour starts and ends at the free cell nearest to it</source>
        <translation>Die Position des Roboters auf der Karte anklicken; die Tour beginnt und endet an der nächstgelegenen freien Zelle</translation>
    </message>
    <message>
        <source>&amp;Default</source>
        <translation>&amp;Standard</translation>
    </message>
    <message>
        <source>Start at the free cell nearest the first boundary vertex (largest connected part)</source>
        <translation>An der freien Zelle starten, die dem ersten Grenzeckpunkt am nächsten liegt (größter zusammenhängender Teil)</translation>
    </message>
    <message>
        <source>Start:</source>
        <translation>Start:</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Driving speed for the time estimate, m/s (0.05 to 5)</source>
        <translation>Fahrgeschwindigkeit für die Zeitschätzung, m/s (0,05 bis 5)</translation>
    </message>
    <message>
        <source>&amp;Speed:</source>
        <translation>&amp;Geschwindigkeit:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Time per turn for the time estimate, seconds (0 to 60)</source>
        <translation>Zeit pro Wende für die Zeitschätzung, Sekunden (0 bis 60)</translation>
    </message>
    <message>
        <source>&amp;Turn time:</source>
        <translation>&amp;Wendezeit:</translation>
    </message>
    <message>
        <source>%1 m (cell + 2 × clearance)</source>
        <translation>%1 m (Zelle + 2 × Sicherheitsabstand)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::PlanningPanel</name>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>Grid cells</source>
        <translation>Gitterzellen</translation>
    </message>
    <message>
        <source>Unreachable cells</source>
        <translation>Unerreichbare Zellen</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Planen</translation>
    </message>
    <message>
        <source>Plan the coverage path of the field (runs in the background)</source>
        <translation>Den Abdeckungspfad des Feldes planen (läuft im Hintergrund)</translation>
    </message>
    <message>
        <source>Ca&amp;ncel</source>
        <translation>Abbre&amp;chen</translation>
    </message>
    <message>
        <source>Stop the planning that is running</source>
        <translation>Die laufende Planung stoppen</translation>
    </message>
    <message>
        <source>%p %</source>
        <translation>%p %</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Coverage:</source>
        <translation>Abdeckung:</translation>
    </message>
    <message>
        <source>Area coverage:</source>
        <translation>Flächenabdeckung:</translation>
    </message>
    <message>
        <source>Length:</source>
        <translation>Länge:</translation>
    </message>
    <message>
        <source>Lower bound:</source>
        <translation>Untergrenze:</translation>
    </message>
    <message>
        <source>Turns:</source>
        <translation>Wenden:</translation>
    </message>
    <message>
        <source>Estimated time:</source>
        <translation>Geschätzte Zeit:</translation>
    </message>
    <message>
        <source>Digest:</source>
        <translation>Prüfsumme:</translation>
    </message>
    <message>
        <source>Plan time:</source>
        <translation>Planungszeit:</translation>
    </message>
    <message>
        <source>Warnings (click to show on the map)</source>
        <translation>Warnungen (anklicken, um sie auf der Karte anzuzeigen)</translation>
    </message>
    <message>
        <source>Click or press Enter on a warning to show it on the map</source>
        <translation>Auf eine Warnung klicken oder Enter drücken, um sie auf der Karte anzuzeigen</translation>
    </message>
    <message>
        <source>Export &amp;GeoJSON…</source>
        <translation>&amp;GeoJSON exportieren…</translation>
    </message>
    <message>
        <source>Save the path and its start as GeoJSON (as parkbot plan --out)</source>
        <translation>Den Pfad und seinen Start als GeoJSON speichern (wie parkbot plan --out)</translation>
    </message>
    <message>
        <source>Export &amp;QGC mission…</source>
        <translation>&amp;QGC-Mission exportieren…</translation>
    </message>
    <message>
        <source>Save the path as a QGroundControl .plan waypoint mission, the field as its geofence</source>
        <translation>Den Pfad als QGroundControl-.plan-Wegpunktmission speichern, das Feld als deren Geofence</translation>
    </message>
    <message>
        <source>No field: open or draw a field to plan it.</source>
        <translation>Kein Feld: ein Feld öffnen oder zeichnen, um es zu planen.</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planung…</translation>
    </message>
    <message>
        <source>A %1 m grid over this field would have about %2 million cells, more than the limit of %3 million: choose a larger cell.</source>
        <translation>Ein %1-m-Gitter über diesem Feld hätte etwa %2 Millionen Zellen, mehr als die Grenze von %3 Millionen: eine größere Zelle wählen.</translation>
    </message>
    <message>
        <source>%1, %2 (picked on the map)</source>
        <translation>%1, %2 (auf der Karte gewählt)</translation>
    </message>
    <message>
        <source>Default (nearest the first boundary vertex)</source>
        <translation>Standard (nächstgelegen zum ersten Grenzeckpunkt)</translation>
    </message>
    <message>
        <source>Cannot plan: %1</source>
        <translation>Planen nicht möglich: %1</translation>
    </message>
    <message>
        <source>Stale: the field or a parameter changed since this plan. Press Plan to plan again.</source>
        <translation>Veraltet: das Feld oder ein Parameter hat sich seit diesem Plan geändert. Planen drücken, um neu zu planen.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Abbrechen…</translation>
    </message>
    <message>
        <source>Planning cancelled.</source>
        <translation>Planung abgebrochen.</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message>
        <source>Planned: %1 waypoints.</source>
        <translation>Geplant: %1 Wegpunkte.</translation>
    </message>
    <message numerus="yes">
        <source>Unreachable: %n cell(s), %1 m² the tour cannot reach</source>
        <translation>
            <numerusform>Unerreichbar: %n Zelle, %1 m², die die Tour nicht erreichen kann</numerusform>
            <numerusform>Unerreichbar: %n Zellen, %1 m², die die Tour nicht erreichen kann</numerusform>
        </translation>
    </message>
    <message>
        <source>Neck narrower than the robot (%1 m): %2 m² the robot cannot pass</source>
        <translation>Engstelle schmaler als der Roboter (%1 m): %2 m², die der Roboter nicht passieren kann</translation>
    </message>
    <message>
        <source>Narrower than the robot (%1 m): %2 m² it cannot enter</source>
        <translation>Schmaler als der Roboter (%1 m): %2 m², die er nicht befahren kann</translation>
    </message>
    <message>
        <source>Edge band the camera cannot inspect: %1 m², %2 m wide along every edge and obstacle (hatched)</source>
        <translation>Randstreifen, den die Kamera nicht prüfen kann: %1 m², %2 m breit entlang jeder Kante und jedes Hindernisses (schraffiert)</translation>
    </message>
    <message numerus="yes">
        <source>%n segment(s) leave free space (independent check)</source>
        <translation>
            <numerusform>%n Segment verlässt den freien Raum (unabhängige Prüfung)</numerusform>
            <numerusform>%n Segmente verlassen den freien Raum (unabhängige Prüfung)</numerusform>
        </translation>
    </message>
    <message>
        <source>⚠ %1</source>
        <translation>⚠ %1</translation>
    </message>
    <message numerus="yes">
        <source>… and %n smaller unreachable group(s)</source>
        <translation>
            <numerusform>… und %n kleinere unerreichbare Gruppe</numerusform>
            <numerusform>… und %n kleinere unerreichbare Gruppen</numerusform>
        </translation>
    </message>
    <message>
        <source>No warnings.</source>
        <translation>Keine Warnungen.</translation>
    </message>
    <message>
        <source>%1 % of free cells (%2 of %3)</source>
        <translation>%1 % der freien Zellen (%2 von %3)</translation>
    </message>
    <message>
        <source>%1 % of the field&apos;s area</source>
        <translation>%1 % der Feldfläche</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 m (length / bound %2)</source>
        <translation>%1 m (Länge / Schranke %2)</translation>
    </message>
    <message>
        <source>%1 at %2 m/s, %3 s per turn</source>
        <translation>%1 bei %2 m/s, %3 s pro Wende</translation>
    </message>
    <message>
        <source>%1 ms planning, %2 ms in all (check and map)</source>
        <translation>%1 ms Planung, %2 ms insgesamt (Prüfung und Karte)</translation>
    </message>
    <message>
        <source>Problem: the start you picked is outside the field or inside an obstacle.</source>
        <translation>Problem: der gewählte Start liegt außerhalb des Feldes oder in einem Hindernis.</translation>
    </message>
    <message>
        <source>no plan to export: press Plan first</source>
        <translation>kein Plan zum Exportieren: zuerst Planen drücken</translation>
    </message>
    <message>
        <source>Saved the plan as GeoJSON: %1</source>
        <translation>Plan als GeoJSON gespeichert: %1</translation>
    </message>
    <message>
        <source>Error: cannot export: %1</source>
        <translation>Fehler: Export nicht möglich: %1</translation>
    </message>
    <message>
        <source>Saved the plan as a QGroundControl mission: %1</source>
        <translation>Plan als QGroundControl-Mission gespeichert: %1</translation>
    </message>
    <message>
        <source>Export QGroundControl mission</source>
        <translation>QGroundControl-Mission exportieren</translation>
    </message>
    <message>
        <source>QGroundControl plan (*.plan)</source>
        <translation>QGroundControl-Plan (*.plan)</translation>
    </message>
    <message>
        <source>Export plan as GeoJSON</source>
        <translation>Plan als GeoJSON exportieren</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson *.json)</source>
        <translation>GeoJSON (*.geojson *.json)</translation>
    </message>
    <message>
        <source>Planning cancelled. The plan shown is the previous one and stale: press Plan to plan again.</source>
        <translation>Planung abgebrochen. Der gezeigte Plan ist der vorige und veraltet: Planen drücken, um neu zu planen.</translation>
    </message>
    <message>
        <source>Plan digest: `parkbot plan` on the same field with the same parameters gives the same digest</source>
        <translation>Plan-Prüfsumme: `parkbot plan` ergibt für dasselbe Feld mit denselben Parametern dieselbe Prüfsumme</translation>
    </message>
    <message>
        <source>The plan the robot makes of the field and parameters Upload sends it (not the start point); Upload checks that the robot&apos;s digest is this one</source>
        <translation>Der Plan, den der Roboter aus dem hochgeladenen Feld und den Parametern erstellt (ohne Startpunkt); Hochladen prüft, dass seine Prüfsumme diese ist</translation>
    </message>
    <message>
        <source>Robot&apos;s plan:</source>
        <translation>Plan des Roboters:</translation>
    </message>
    <message>
        <source>This plan: Upload asks the robot to agree to its digest</source>
        <translation>Dieser Plan: Hochladen verlangt vom Roboter dieselbe Prüfsumme</translation>
    </message>
    <message>
        <source>The robot is not sent the start point picked here.</source>
        <translation>Der hier gewählte Startpunkt wird dem Roboter nicht gesendet.</translation>
    </message>
    <message>
        <source>The same cells and turns as this plan, another tour (%1).</source>
        <translation>Dieselben Zellen und Wenden wie dieser Plan, eine andere Tour (%1).</translation>
    </message>
    <message>
        <source>DIFFERS from this plan: %1.</source>
        <translation>WEICHT von diesem Plan AB: %1.</translation>
    </message>
    <message>
        <source>⚠ Longer than %1 hours of driving: split the field into parts the robot can cover in a day.</source>
        <translation>⚠ Länger als %1 Stunden Fahrt: das Feld in Teile aufteilen, die der Roboter an einem Tag abdeckt.</translation>
    </message>
    <message>
        <source>free cells %1, turns %2, %3 m, digest %4</source>
        <translation>freie Zellen %1, Wenden %2, %3 m, Prüfsumme %4</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::WarningsLayer</name>
    <message>
        <source>Plan warnings</source>
        <translation>Planwarnungen</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review</name>
    <message>
        <source>none</source>
        <translation>kein Fix</translation>
    </message>
    <message>
        <source>single</source>
        <translation>Einzelpunkt</translation>
    </message>
    <message>
        <source>DGPS</source>
        <translation>DGPS</translation>
    </message>
    <message>
        <source>RTK float</source>
        <translation>RTK Float</translation>
    </message>
    <message>
        <source>RTK fixed</source>
        <translation>RTK Fixed</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::CompareTrialsWidget</name>
    <message>
        <source>same</source>
        <translation>gleich</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Was</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>B</source>
        <translation>B</translation>
    </message>
    <message>
        <source>B − A</source>
        <translation>B − A</translation>
    </message>
    <message>
        <source>Both trials&apos; facts and Table IV figures; the last column is B minus A</source>
        <translation>Fakten beider Versuche und Zahlen aus Tabelle IV; die letzte Spalte ist B minus A</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Versuch</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>Gestartet (UTC)</translation>
    </message>
    <message>
        <source>Duration (robot time)</source>
        <translation>Dauer (Roboterzeit)</translation>
    </message>
    <message>
        <source>Recorded span</source>
        <translation>Aufgezeichnete Zeitspanne</translation>
    </message>
    <message>
        <source>Items placed</source>
        <translation>Ausgelegte Objekte</translation>
    </message>
    <message>
        <source>Navigation (driven over / items)</source>
        <translation>Navigation (überfahren / Objekte)</translation>
    </message>
    <message>
        <source>Detection (detected / driven over)</source>
        <translation>Erkennung (erkannt / überfahren)</translation>
    </message>
    <message>
        <source>Pickup (picked / detected)</source>
        <translation>Aufsammeln (aufgesammelt / erkannt)</translation>
    </message>
    <message>
        <source>Total (picked / items)</source>
        <translation>Gesamt (aufgesammelt / Objekte)</translation>
    </message>
    <message>
        <source>Removed outside the chain</source>
        <translation>Außerhalb der Kette entfernt</translation>
    </message>
    <message>
        <source>False detections</source>
        <translation>Fehlerkennungen</translation>
    </message>
    <message>
        <source>Distractors picked</source>
        <translation>Aufgesammelte Störobjekte</translation>
    </message>
    <message>
        <source>Detections recorded</source>
        <translation>Aufgezeichnete Erkennungen</translation>
    </message>
    <message>
        <source>Poses recorded</source>
        <translation>Aufgezeichnete Posen</translation>
    </message>
    <message>
        <source>Track length</source>
        <translation>Spurlänge</translation>
    </message>
    <message>
        <source>Both tracks; click near track A to move the replay there</source>
        <translation>Beide Spuren; nahe Spur A klicken, um die Wiedergabe dorthin zu setzen</translation>
    </message>
    <message>
        <source>Track of trial A</source>
        <translation>Spur von Versuch A</translation>
    </message>
    <message>
        <source>Track of trial B</source>
        <translation>Spur von Versuch B</translation>
    </message>
    <message>
        <source>Choose two trials to compare</source>
        <translation>Zwei Versuche zum Vergleichen wählen</translation>
    </message>
    <message>
        <source>Cannot compare trials %1 and %2: %3</source>
        <translation>Versuche %1 und %2 können nicht verglichen werden: %3</translation>
    </message>
    <message>
        <source>none chosen</source>
        <translation>keiner gewählt</translation>
    </message>
    <message>
        <source>trial %1, %2, %3</source>
        <translation>Versuch %1, %2, %3</translation>
    </message>
    <message>
        <source>A: %1 &#x2003; B: %2</source>
        <translation>A: %1 &#x2003; B: %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;A&lt;/b&gt; &lt;span style=&apos;color:#1565c0&apos;&gt;━━&lt;/span&gt; thick blue line with a white edge, marker ● A: %1 (%2 points)&lt;br&gt;&lt;b&gt;B&lt;/b&gt; &lt;span style=&apos;color:#e67e00&apos;&gt;─▶─&lt;/span&gt; thin orange line with arrows, marker ■ B: %3 (%4 points)</source>
        <translation>&lt;b&gt;A&lt;/b&gt; &lt;span style=&apos;color:#1565c0&apos;&gt;━━&lt;/span&gt; dicke blaue Linie mit weißem Rand, Markierung ● A: %1 (%2 Punkte)&lt;br&gt;&lt;b&gt;B&lt;/b&gt; &lt;span style=&apos;color:#e67e00&apos;&gt;─▶─&lt;/span&gt; dünne orange Linie mit Pfeilen, Markierung ■ B: %3 (%4 Punkte)</translation>
    </message>
    <message>
        <source>differs</source>
        <translation>weicht ab</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>no truth</source>
        <translation>keine Ground Truth</translation>
    </message>
    <message>
        <source> points</source>
        <translation> Punkte</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Mean speed (track length / robot time)</source>
        <translation>Mittlere Geschwindigkeit (Spurlänge / Roboterzeit)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::DetectionsReviewList</name>
    <message>
        <source>no pickup reported</source>
        <translation>kein Aufsammeln gemeldet</translation>
    </message>
    <message>
        <source>picked</source>
        <translation>aufgesammelt</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>verfehlt</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>too large</source>
        <translation>zu groß</translation>
    </message>
    <message>
        <source>%1° %2, %3° %4</source>
        <translation>%1° %2, %3° %4</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>E</source>
        <translation>O</translation>
    </message>
    <message>
        <source>W</source>
        <translation>W</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>p(trash)</source>
        <translation>p(Müll)</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Detections with the camera&apos;s image; click one (or press Enter) to go to its time</source>
        <translation>Erkennungen mit dem Kamerabild; eine anklicken (oder Enter drücken), um zu ihrem Zeitpunkt zu gehen</translation>
    </message>
    <message>
        <source>No trial open</source>
        <translation>Kein Versuch geöffnet</translation>
    </message>
    <message>
        <source>Cannot show the detections of trial %1: %2</source>
        <translation>Die Erkennungen von Versuch %1 können nicht angezeigt werden: %2</translation>
    </message>
    <message>
        <source>Camera image %1 × %2 px</source>
        <translation>Kamerabild %1 × %2 px</translation>
    </message>
    <message>
        <source>no image</source>
        <translation>kein Bild</translation>
    </message>
    <message>
        <source>image unreadable</source>
        <translation>Bild unlesbar</translation>
    </message>
    <message>
        <source>No thumbnail arrived for this detection</source>
        <translation>Für diese Erkennung ist kein Vorschaubild angekommen</translation>
    </message>
    <message>
        <source>The thumbnail&apos;s %1 bytes are not an image Qt can read</source>
        <translation>Die %1 Bytes des Vorschaubilds sind kein Bild, das Qt lesen kann</translation>
    </message>
    <message>
        <source>Pickup reported at %1 s</source>
        <translation>Aufsammeln gemeldet bei %1 s</translation>
    </message>
    <message numerus="yes">
        <source>%n detection(s)</source>
        <translation>
            <numerusform>%n Erkennung</numerusform>
            <numerusform>%n Erkennungen</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 picked, %2 not picked, %3 without a pickup report</source>
        <translation>%1 aufgesammelt, %2 nicht aufgesammelt, %3 ohne Aufsammelmeldung</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReplayController</name>
    <message>
        <source>Trial %1 is not in the records database (deleted?)</source>
        <translation>Versuch %1 ist nicht in der Aufzeichnungsdatenbank (gelöscht?)</translation>
    </message>
    <message>
        <source>Trial %1 has no recorded rows to replay</source>
        <translation>Versuch %1 hat keine aufgezeichneten Zeilen zum Wiedergeben</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>hält</translation>
    </message>
    <message>
        <source>the field of trial %1</source>
        <translation>das Feld von Versuch %1</translation>
    </message>
    <message>
        <source>No field was recorded with this trial.</source>
        <translation>Mit diesem Versuch wurde kein Feld aufgezeichnet.</translation>
    </message>
    <message>
        <source>Could not open trial %1 for replay: %2</source>
        <translation>Versuch %1 konnte nicht zur Wiedergabe geöffnet werden: %2</translation>
    </message>
    <message>
        <source>Replay of trial %1 could not read the pose at this time: %2</source>
        <translation>Die Wiedergabe von Versuch %1 konnte die Pose zu diesem Zeitpunkt nicht lesen: %2</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewCompareMarkers</name>
    <message>
        <source>Compared trials at the replay&apos;s time</source>
        <translation>Verglichene Versuche zum Zeitpunkt der Wiedergabe</translation>
    </message>
    <message>
        <source>A</source>
        <comment>trial A on the comparison map</comment>
        <translation>A</translation>
    </message>
    <message>
        <source>B</source>
        <comment>trial B on the comparison map</comment>
        <translation>B</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewFiguresText</name>
    <message>
        <source>Items placed</source>
        <translation>Ausgelegte Objekte</translation>
    </message>
    <message>
        <source>Items collected</source>
        <translation>Eingesammelte Objekte</translation>
    </message>
    <message>
        <source>Driven over</source>
        <translation>Überfahren</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>Erkannt</translation>
    </message>
    <message>
        <source>Picked of detected</source>
        <translation>Aufgesammelt von erkannten</translation>
    </message>
    <message>
        <source>False detections</source>
        <translation>Fehlerkennungen</translation>
    </message>
    <message>
        <source>Distractors picked</source>
        <translation>Aufgesammelte Störobjekte</translation>
    </message>
    <message>
        <source>%1 cannot be negative (%2).</source>
        <translation>%1 darf nicht negativ sein (%2).</translation>
    </message>
    <message>
        <source>Enter how many items were placed on the field (at least 1).</source>
        <translation>Eingeben, wie viele Objekte auf dem Feld ausgelegt wurden (mindestens 1).</translation>
    </message>
    <message>
        <source>Driven over (%1) cannot exceed the items placed (%2).</source>
        <translation>Überfahren (%1) darf die ausgelegten Objekte (%2) nicht übersteigen.</translation>
    </message>
    <message>
        <source>Detected (%1) cannot exceed driven over (%2): an item is detected only when the robot drove over it.</source>
        <translation>Erkannt (%1) darf Überfahren (%2) nicht übersteigen: ein Objekt wird nur erkannt, wenn der Roboter darüber gefahren ist.</translation>
    </message>
    <message>
        <source>Picked of detected (%1) cannot exceed detected (%2).</source>
        <translation>Aufgesammelt von erkannten (%1) darf Erkannt (%2) nicht übersteigen.</translation>
    </message>
    <message>
        <source>Items collected (%1) cannot exceed the items placed (%2).</source>
        <translation>Eingesammelte Objekte (%1) dürfen die ausgelegten Objekte (%2) nicht übersteigen.</translation>
    </message>
    <message>
        <source>Picked of detected (%1) cannot exceed the items collected (%2).</source>
        <translation>Aufgesammelt von erkannten (%1) darf die eingesammelten Objekte (%2) nicht übersteigen.</translation>
    </message>
    <message>
        <source>Item %1: enter what it is (bottle, can, ...).</source>
        <translation>Objekt %1: eingeben, was es ist (Flasche, Dose, ...).</translation>
    </message>
    <message>
        <source>Item %1: give both latitude and longitude, or neither.</source>
        <translation>Objekt %1: entweder Breite und Länge angeben oder keines von beiden.</translation>
    </message>
    <message>
        <source>Item %1: latitude %2 is outside -90..90 degrees.</source>
        <translation>Objekt %1: Breite %2 liegt außerhalb von -90..90 Grad.</translation>
    </message>
    <message>
        <source>Item %1: longitude %2 is outside -180..180 degrees.</source>
        <translation>Objekt %1: Länge %2 liegt außerhalb von -180..180 Grad.</translation>
    </message>
    <message>
        <source>The item list has %1 items but %2 were placed.</source>
        <translation>Die Objektliste enthält %1 Objekte, aber %2 wurden ausgelegt.</translation>
    </message>
    <message>
        <source>The item list marks %1 collected but the count says %2.</source>
        <translation>Die Objektliste markiert %1 als eingesammelt, aber die Zählung sagt %2.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>%1 h %2 min %3 s</source>
        <translation>%1 h %2 min %3 s</translation>
    </message>
    <message>
        <source>No ground truth: enter the operator&apos;s count below.</source>
        <translation>Keine Ground Truth: unten die Zählung des Bedieners eingeben.</translation>
    </message>
    <message>
        <source>Figures recorded at the end of the trial (the simulation&apos;s truth or the trial&apos;s summary).</source>
        <translation>Zahlen, die am Ende des Versuchs aufgezeichnet wurden (die Ground Truth der Simulation oder die Zusammenfassung des Versuchs).</translation>
    </message>
    <message>
        <source>Figures from the operator&apos;s count entered after the trial.</source>
        <translation>Zahlen aus der nach dem Versuch eingegebenen Zählung des Bedieners.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewPlotsPanel</name>
    <message>
        <source>No trial open</source>
        <translation>Kein Versuch geöffnet</translation>
    </message>
    <message>
        <source>Whole trial</source>
        <translation>Ganzer Versuch</translation>
    </message>
    <message>
        <source>Show the whole trial again (the mouse wheel over a chart zooms all charts)</source>
        <translation>Den ganzen Versuch wieder anzeigen (das Mausrad über einem Diagramm zoomt alle Diagramme)</translation>
    </message>
    <message>
        <source>The values at the replay&apos;s time (the black line on every chart)</source>
        <translation>Die Werte zum Zeitpunkt der Wiedergabe (die schwarze Linie in jedem Diagramm)</translation>
    </message>
    <message>
        <source>%.0f s</source>
        <comment>time axis labels: seconds since the start</comment>
        <translation>%.0f s</translation>
    </message>
    <message>
        <source>The robot&apos;s speed over ground; click to go to that time</source>
        <translation>Die Geschwindigkeit des Roboters über Grund; klicken, um zu diesem Zeitpunkt zu gehen</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>━ speed over ground (m/s)</source>
        <translation>━ Geschwindigkeit über Grund (m/s)</translation>
    </message>
    <message>
        <source>GNSS fix type and horizontal accuracy; click to go to that time</source>
        <translation>GNSS-Fix-Typ und horizontale Genauigkeit; klicken, um zu diesem Zeitpunkt zu gehen</translation>
    </message>
    <message>
        <source>accuracy (m)</source>
        <translation>Genauigkeit (m)</translation>
    </message>
    <message>
        <source>GNSS fix</source>
        <translation>GNSS-Fix</translation>
    </message>
    <message>
        <source>Distance from the planned lane; click to go to that time</source>
        <translation>Abstand von der geplanten Bahn; klicken, um zu diesem Zeitpunkt zu gehen</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>Cross-track error</source>
        <translation>Querabweichung</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1565c0&apos;&gt;━&lt;/span&gt; distance from the planned lane (m, + right of it)</source>
        <translation>&lt;span style=&apos;color:#1565c0&apos;&gt;━&lt;/span&gt; Abstand von der geplanten Bahn (m, + rechts davon)</translation>
    </message>
    <message>
        <source>Each frame&apos;s p(trash), the moving average, the thresholds and the pickup triggers; click to go to that time</source>
        <translation>p(Müll) jedes Frames, der gleitende Mittelwert, die Schwellen und die Aufsammel-Auslöser; klicken, um zu diesem Zeitpunkt zu gehen</translation>
    </message>
    <message>
        <source>p(trash)</source>
        <translation>p(Müll)</translation>
    </message>
    <message>
        <source>Link loss and command round-trip times; click to go to that time</source>
        <translation>Verbindungsverlust und Befehlsumlaufzeiten; klicken, um zu diesem Zeitpunkt zu gehen</translation>
    </message>
    <message>
        <source>loss (%)</source>
        <translation>Verlust (%)</translation>
    </message>
    <message>
        <source>round trip (ms)</source>
        <translation>Umlaufzeit (ms)</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;━&lt;/span&gt; frames lost (%, left) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;●&lt;/span&gt; command round trip: sent to acknowledged (ms, right)</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;━&lt;/span&gt; verlorene Frames (%, links) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;●&lt;/span&gt; Befehlsumlaufzeit: gesendet bis bestätigt (ms, rechts)</translation>
    </message>
    <message>
        <source>Cannot show the plots of trial %1: %2</source>
        <translation>Die Diagramme von Versuch %1 können nicht angezeigt werden: %2</translation>
    </message>
    <message>
        <source>Trial %1 – %2, %3 since the first record</source>
        <translation>Versuch %1 – %2, %3 seit dem ersten Datensatz</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1565c0&apos;&gt;─&lt;/span&gt; per frame (thin) &amp;nbsp; ━ moving average of %1 (thick) &amp;nbsp; &lt;span style=&apos;color:#b33c00&apos;&gt;╌&lt;/span&gt; %2 frame is trash (dashed) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;‒·&lt;/span&gt; %3 pickup starts (dash-dot) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;▲&lt;/span&gt; pickup trigger (detection)%4</source>
        <translation>&lt;span style=&apos;color:#1565c0&apos;&gt;─&lt;/span&gt; pro Frame (dünn) &amp;nbsp; ━ gleitender Mittelwert über %1 (dick) &amp;nbsp; &lt;span style=&apos;color:#b33c00&apos;&gt;╌&lt;/span&gt; %2 Frame ist Müll (gestrichelt) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;‒·&lt;/span&gt; %3 Aufsammeln beginnt (Strich-Punkt) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;▲&lt;/span&gt; Aufsammel-Auslöser (Erkennung)%4</translation>
    </message>
    <message>
        <source> – thresholds not recorded: the paper&apos;s shown</source>
        <translation> – Schwellen nicht aufgezeichnet: die aus dem Paper werden gezeigt</translation>
    </message>
    <message>
        <source>%1 frame is trash</source>
        <translation>%1 Frame ist Müll</translation>
    </message>
    <message>
        <source>%1 pickup starts</source>
        <translation>%1 Aufsammeln beginnt</translation>
    </message>
    <message>
        <source>No positions recorded</source>
        <translation>Keine Positionen aufgezeichnet</translation>
    </message>
    <message>
        <source>No fix type recorded (no GPS_RAW_INT)</source>
        <translation>Kein Fix-Typ aufgezeichnet (kein GPS_RAW_INT)</translation>
    </message>
    <message>
        <source>No cross-track error recorded (no NAV_CONTROLLER_OUTPUT)</source>
        <translation>Keine Querabweichung aufgezeichnet (kein NAV_CONTROLLER_OUTPUT)</translation>
    </message>
    <message>
        <source>No camera frames classified</source>
        <translation>Keine Kamera-Frames klassifiziert</translation>
    </message>
    <message>
        <source>No link statistics recorded</source>
        <translation>Keine Verbindungsstatistik aufgezeichnet</translation>
    </message>
    <message>
        <source>Showing %1–%2 s</source>
        <translation>Anzeige %1–%2 s</translation>
    </message>
    <message>
        <source>Open a trial to see its plots.</source>
        <translation>Einen Versuch öffnen, um seine Diagramme zu sehen.</translation>
    </message>
    <message>
        <source>At %1 s</source>
        <translation>Bei %1 s</translation>
    </message>
    <message>
        <source>speed %1 m/s</source>
        <translation>Geschwindigkeit %1 m/s</translation>
    </message>
    <message>
        <source>fix %1, accuracy %2 m</source>
        <translation>Fix %1, Genauigkeit %2 m</translation>
    </message>
    <message>
        <source>cross-track %1 m</source>
        <translation>Querabweichung %1 m</translation>
    </message>
    <message>
        <source>p(trash) %1, average %2</source>
        <translation>p(Müll) %1, Mittelwert %2</translation>
    </message>
    <message>
        <source>loss %1 %</source>
        <translation>Verlust %1 %</translation>
    </message>
    <message>
        <source>fixed</source>
        <comment>RTK fixed, on the fix chart&apos;s axis</comment>
        <translation>Fixed</translation>
    </message>
    <message>
        <source>float</source>
        <comment>RTK float, on the fix chart&apos;s axis</comment>
        <translation>Float</translation>
    </message>
    <message>
        <source>━ fix type (thick step, left; fixed and float: RTK) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;╍╍&lt;/span&gt; horizontal accuracy (dashed, right, metres, logarithmic)</source>
        <translation>━ Fix-Typ (dicke Stufe, links; Fixed und Float: RTK) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;╍╍&lt;/span&gt; horizontale Genauigkeit (gestrichelt, rechts, Meter, logarithmisch)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewTruthEditor</name>
    <message>
        <source>Ground truth (the operator&apos;s count after the trial)</source>
        <translation>Ground Truth (die Zählung des Bedieners nach dem Versuch)</translation>
    </message>
    <message>
        <source>Litter items placed on (or found in) the field before the trial</source>
        <translation>Müllobjekte, die vor dem Versuch auf dem Feld ausgelegt (oder dort gefunden) wurden</translation>
    </message>
    <message>
        <source>Items the robot&apos;s camera patch passed over (any part of them)</source>
        <translation>Objekte, über die die Kamerafläche des Roboters gefahren ist (mit irgendeinem Teil)</translation>
    </message>
    <message>
        <source>Of those driven over, items the robot detected</source>
        <translation>Von den überfahrenen die Objekte, die der Roboter erkannt hat</translation>
    </message>
    <message>
        <source>Of those detected, items the rake picked up</source>
        <translation>Von den erkannten die Objekte, die der Rechen aufgesammelt hat</translation>
    </message>
    <message>
        <source>Items gone from the field after the trial, however they were removed</source>
        <translation>Objekte, die nach dem Versuch vom Feld verschwunden sind, egal wie sie entfernt wurden</translation>
    </message>
    <message>
        <source>Detections where there was no litter</source>
        <translation>Erkennungen, wo kein Müll war</translation>
    </message>
    <message>
        <source>Things that are not litter (leaves, stones) the rake picked up</source>
        <translation>Dinge, die kein Müll sind (Blätter, Steine), die der Rechen aufgesammelt hat</translation>
    </message>
    <message>
        <source>Items placed:</source>
        <translation>Ausgelegte Objekte:</translation>
    </message>
    <message>
        <source>Driven over:</source>
        <translation>Überfahren:</translation>
    </message>
    <message>
        <source>Detected (of driven over):</source>
        <translation>Erkannt (von überfahrenen):</translation>
    </message>
    <message>
        <source>Picked (of detected):</source>
        <translation>Aufgesammelt (von erkannten):</translation>
    </message>
    <message>
        <source>Items collected in all:</source>
        <translation>Insgesamt eingesammelte Objekte:</translation>
    </message>
    <message>
        <source>False detections:</source>
        <translation>Fehlerkennungen:</translation>
    </message>
    <message>
        <source>Distractors picked:</source>
        <translation>Aufgesammelte Störobjekte:</translation>
    </message>
    <message>
        <source>Items one by one (optional; position in decimal degrees):</source>
        <translation>Objekte einzeln (optional; Position in Dezimalgrad):</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>Länge</translation>
    </message>
    <message>
        <source>Collected</source>
        <translation>Eingesammelt</translation>
    </message>
    <message>
        <source>One row per item: what it is, where it lay (optional) and whether it was collected</source>
        <translation>Eine Zeile pro Objekt: was es ist, wo es lag (optional) und ob es eingesammelt wurde</translation>
    </message>
    <message>
        <source>&amp;Add item</source>
        <translation>Objekt &amp;hinzufügen</translation>
    </message>
    <message>
        <source>Add a row for one more item</source>
        <translation>Eine Zeile für ein weiteres Objekt hinzufügen</translation>
    </message>
    <message>
        <source>&amp;Remove item</source>
        <translation>Objekt &amp;entfernen</translation>
    </message>
    <message>
        <source>Remove the selected item&apos;s row</source>
        <translation>Die Zeile des ausgewählten Objekts entfernen</translation>
    </message>
    <message>
        <source>&amp;Save ground truth</source>
        <translation>Ground Truth &amp;speichern</translation>
    </message>
    <message>
        <source>Write this count to the trial (it replaces an earlier count by the operator)</source>
        <translation>Diese Zählung in den Versuch schreiben (sie ersetzt eine frühere Zählung des Bedieners)</translation>
    </message>
    <message>
        <source>Item %1: %2 “%3” is not a number.</source>
        <translation>Objekt %1: %2 „%3“ ist keine Zahl.</translation>
    </message>
    <message>
        <source>latitude</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>longitude</source>
        <translation>Länge</translation>
    </message>
    <message>
        <source>Cannot save yet:</source>
        <translation>Noch nicht speicherbar:</translation>
    </message>
    <message>
        <source>bottle</source>
        <translation>Flasche</translation>
    </message>
    <message>
        <source>collected</source>
        <translation>eingesammelt</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewWindow</name>
    <message>
        <source>Parkbot — review trials</source>
        <translation>Parkbot — Versuche auswerten</translation>
    </message>
    <message>
        <source>Double-click a trial or press Enter to replay it</source>
        <translation>Einen Versuch doppelklicken oder Enter drücken, um ihn wiederzugeben</translation>
    </message>
    <message>
        <source>No trial open: pick one in the table and press Enter</source>
        <translation>Kein Versuch geöffnet: einen in der Tabelle auswählen und Enter drücken</translation>
    </message>
    <message>
        <source>Play or pause the replay (Space)</source>
        <translation>Wiedergabe abspielen oder pausieren (Leertaste)</translation>
    </message>
    <message>
        <source>❚❚ Pause</source>
        <translation>❚❚ Pause</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Replay speed: 0.1x to 50x real time</source>
        <translation>Wiedergabegeschwindigkeit: 0,1x bis 50x Echtzeit</translation>
    </message>
    <message>
        <source>%1x</source>
        <translation>%1x</translation>
    </message>
    <message>
        <source>Replay time since the trial&apos;s start / the trial&apos;s length</source>
        <translation>Wiedergabezeit seit dem Start des Versuchs / Länge des Versuchs</translation>
    </message>
    <message>
        <source>The local time of day at the replay time</source>
        <translation>Die lokale Uhrzeit zum Zeitpunkt der Wiedergabe</translation>
    </message>
    <message>
        <source>at %1</source>
        <translation>um %1</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Gehe zu</translation>
    </message>
    <message>
        <source>h:mm:ss</source>
        <translation>h:mm:ss</translation>
    </message>
    <message>
        <source>Time since the trial&apos;s start (h:mm:ss, m:ss or seconds); Enter jumps there</source>
        <translation>Zeit seit dem Start des Versuchs (h:mm:ss, m:ss oder Sekunden); Enter springt dorthin</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Auswertung</translation>
    </message>
    <message>
        <source>&amp;Trial</source>
        <translation>&amp;Versuch</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>Ö&amp;ffnen</translation>
    </message>
    <message>
        <source>Replay the trial selected in the table (Enter)</source>
        <translation>Den in der Tabelle ausgewählten Versuch wiedergeben (Enter)</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>&amp;Aktualisieren</translation>
    </message>
    <message>
        <source>Read the list of trials again (F5)</source>
        <translation>Die Liste der Versuche neu lesen (F5)</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>MAVLink telemetry log (QGroundControl, Mission Planner): every frame both ways</source>
        <translation>MAVLink-Telemetrielog (QGroundControl, Mission Planner): jeder Frame in beide Richtungen</translation>
    </message>
    <message>
        <source>A folder of CSV files, one per table, time first (PlotJuggler)</source>
        <translation>Ein Ordner mit CSV-Dateien, eine pro Tabelle, Zeit zuerst (PlotJuggler)</translation>
    </message>
    <message>
        <source>The track, detections and pickups as GeoJSON (QGIS, geojson.io)</source>
        <translation>Die Spur, Erkennungen und Aufsammelvorgänge als GeoJSON (QGIS, geojson.io)</translation>
    </message>
    <message>
        <source>An MCAP file with pose, classification, detection and event channels (Foxglove, Lichtblick)</source>
        <translation>Eine MCAP-Datei mit Kanälen für Pose, Klassifikation, Erkennung und Ereignisse (Foxglove, Lichtblick)</translation>
    </message>
    <message>
        <source>Export as &amp;tlog...</source>
        <translation>Als &amp;tlog exportieren...</translation>
    </message>
    <message>
        <source>Export as &amp;CSV...</source>
        <translation>Als &amp;CSV exportieren...</translation>
    </message>
    <message>
        <source>Export as &amp;GeoJSON...</source>
        <translation>Als &amp;GeoJSON exportieren...</translation>
    </message>
    <message>
        <source>Export as &amp;MCAP...</source>
        <translation>Als &amp;MCAP exportieren...</translation>
    </message>
    <message>
        <source>&amp;Delete...</source>
        <translation>&amp;Löschen...</translation>
    </message>
    <message>
        <source>Delete the trial and everything recorded with it, after a confirmation</source>
        <translation>Den Versuch und alles, was mit ihm aufgezeichnet wurde, nach einer Bestätigung löschen</translation>
    </message>
    <message>
        <source>&amp;Save notes</source>
        <translation>Notizen s&amp;peichern</translation>
    </message>
    <message>
        <source>Save the notes in the records database (Ctrl+S)</source>
        <translation>Die Notizen in der Aufzeichnungsdatenbank speichern (Strg+S)</translation>
    </message>
    <message>
        <source>&amp;Notes</source>
        <translation>&amp;Notizen</translation>
    </message>
    <message>
        <source>Show and edit the trial&apos;s notes</source>
        <translation>Die Notizen des Versuchs anzeigen und bearbeiten</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Export the opened trial as tlog, CSV, GeoJSON or MCAP</source>
        <translation>Den geöffneten Versuch als tlog, CSV, GeoJSON oder MCAP exportieren</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>Close the review window</source>
        <translation>Das Auswertungsfenster schließen</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Bedienfelder</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Notes on this trial: weather, lawn, what went wrong...</source>
        <translation>Notizen zu diesem Versuch: Wetter, Rasen, was schiefging...</translation>
    </message>
    <message>
        <source>The opened trial&apos;s notes, saved in the records database (Ctrl+S)</source>
        <translation>Die Notizen des geöffneten Versuchs, gespeichert in der Aufzeichnungsdatenbank (Strg+S)</translation>
    </message>
    <message>
        <source>Save notes</source>
        <translation>Notizen speichern</translation>
    </message>
    <message>
        <source>Could not read the list of trials: %1</source>
        <translation>Die Liste der Versuche konnte nicht gelesen werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n trials</source>
        <translation>
            <numerusform>%n Versuch</numerusform>
            <numerusform>%n Versuche</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a trial in the table first</source>
        <translation>Zuerst einen Versuch in der Tabelle auswählen</translation>
    </message>
    <message>
        <source>No trial open</source>
        <translation>Kein Versuch geöffnet</translation>
    </message>
    <message>
        <source>Trial %1 · %2 · %3 · %4 · started %5</source>
        <translation>Versuch %1 · %2 · %3 · %4 · gestartet %5</translation>
    </message>
    <message>
        <source>(no field)</source>
        <translation>(kein Feld)</translation>
    </message>
    <message>
        <source>(unknown robot)</source>
        <translation>(unbekannter Roboter)</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>▶ Play</source>
        <translation>▶ Abspielen</translation>
    </message>
    <message>
        <source>Review trials</source>
        <translation>Versuche auswerten</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a time: type h:mm:ss, m:ss or seconds since the start</source>
        <translation>&apos;%1&apos; ist keine Zeit: h:mm:ss, m:ss oder Sekunden seit dem Start eingeben</translation>
    </message>
    <message>
        <source>Folder for the CSV files of trial %1</source>
        <translation>Ordner für die CSV-Dateien von Versuch %1</translation>
    </message>
    <message>
        <source>Export trial %1 as tlog</source>
        <translation>Versuch %1 als tlog exportieren</translation>
    </message>
    <message>
        <source>Telemetry logs (*.tlog)</source>
        <translation>Telemetrielogs (*.tlog)</translation>
    </message>
    <message>
        <source>Export trial %1 as GeoJSON</source>
        <translation>Versuch %1 als GeoJSON exportieren</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson *.json)</source>
        <translation>GeoJSON (*.geojson *.json)</translation>
    </message>
    <message>
        <source>Export trial %1 as MCAP</source>
        <translation>Versuch %1 als MCAP exportieren</translation>
    </message>
    <message>
        <source>MCAP (*.mcap)</source>
        <translation>MCAP (*.mcap)</translation>
    </message>
    <message>
        <source>Open a trial before exporting it</source>
        <translation>Einen Versuch vor dem Exportieren öffnen</translation>
    </message>
    <message numerus="yes">
        <source>Trial %1 exported as %2 to %3 (%n rows)</source>
        <translation>
            <numerusform>Versuch %1 als %2 nach %3 exportiert (%n Zeile)</numerusform>
            <numerusform>Versuch %1 als %2 nach %3 exportiert (%n Zeilen)</numerusform>
        </translation>
    </message>
    <message>
        <source>Export of trial %1 failed: %2</source>
        <translation>Export von Versuch %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>Could not read trial %1: %2</source>
        <translation>Versuch %1 konnte nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>Trial %1 is still being recorded; it can be deleted once it has ended.</source>
        <translation>Versuch %1 wird noch aufgezeichnet; er kann gelöscht werden, sobald er beendet ist.</translation>
    </message>
    <message>
        <source>Delete trial %1?</source>
        <translation>Versuch %1 löschen?</translation>
    </message>
    <message>
        <source>Delete trial %1 (%2, %3, started %4 UTC) and everything recorded with it?

This cannot be undone; export it first to keep a copy.</source>
        <translation>Versuch %1 (%2, %3, gestartet %4 UTC) und alles, was mit ihm aufgezeichnet wurde, löschen?

Dies kann nicht rückgängig gemacht werden; zuerst exportieren, um eine Kopie zu behalten.</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Could not delete trial %1: %2</source>
        <translation>Versuch %1 konnte nicht gelöscht werden: %2</translation>
    </message>
    <message>
        <source>Trial %1 deleted</source>
        <translation>Versuch %1 gelöscht</translation>
    </message>
    <message>
        <source>Could not save the notes of trial %1: %2</source>
        <translation>Die Notizen von Versuch %1 konnten nicht gespeichert werden: %2</translation>
    </message>
    <message>
        <source>Notes of trial %1 saved</source>
        <translation>Notizen von Versuch %1 gespeichert</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TimelineWidget</name>
    <message>
        <source>Replay timeline</source>
        <translation>Wiedergabe-Zeitleiste</translation>
    </message>
    <message>
        <source>Click or drag to seek; click an event marker to jump to it.
Space: play or pause · Left/Right: 1 s · Shift+Left/Right: 10 s · Home/End</source>
        <translation>Klicken oder ziehen zum Springen; eine Ereignismarke anklicken, um zu ihr zu springen.
Leertaste: abspielen oder pausieren · Links/Rechts: 1 s · Umschalt+Links/Rechts: 10 s · Pos1/Ende</translation>
    </message>
    <message>
        <source>No trial open</source>
        <translation>Kein Versuch geöffnet</translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation>%1  %2</translation>
    </message>
    <message numerus="yes">
        <source>... and %n more</source>
        <translation>
            <numerusform>... und %n weiteres</numerusform>
            <numerusform>... und %n weitere</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 — click to go there</source>
        <translation>%1 — klicken, um dorthin zu gehen</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TrialFiguresWidget</name>
    <message>
        <source>Table IV figures</source>
        <translation>Zahlen aus Tabelle IV</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Counted</source>
        <translation>Gezählt</translation>
    </message>
    <message>
        <source>n/N</source>
        <translation>n/N</translation>
    </message>
    <message>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <source>The paper&apos;s figures; they nest: driven over ⊇ detected ⊇ picked</source>
        <translation>Die Zahlen aus dem Paper; sie sind verschachtelt: überfahren ⊇ erkannt ⊇ aufgesammelt</translation>
    </message>
    <message>
        <source>Navigation</source>
        <translation>Navigation</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Erkennung</translation>
    </message>
    <message>
        <source>Pickup</source>
        <translation>Aufsammeln</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Gesamt</translation>
    </message>
    <message>
        <source>driven over / items</source>
        <translation>überfahren / Objekte</translation>
    </message>
    <message>
        <source>detected / driven over</source>
        <translation>erkannt / überfahren</translation>
    </message>
    <message>
        <source>picked / detected</source>
        <translation>aufgesammelt / erkannt</translation>
    </message>
    <message>
        <source>picked / items</source>
        <translation>aufgesammelt / Objekte</translation>
    </message>
    <message>
        <source>Also:</source>
        <translation>Außerdem:</translation>
    </message>
    <message>
        <source>Truth:</source>
        <translation>Ground Truth:</translation>
    </message>
    <message>
        <source>So far:</source>
        <translation>Bisher:</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Versuch</translation>
    </message>
    <message>
        <source>Outcome:</source>
        <translation>Ergebnis:</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>Dauer:</translation>
    </message>
    <message>
        <source>Field:</source>
        <translation>Feld:</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Roboter:</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>Bediener:</translation>
    </message>
    <message>
        <source>Started (UTC):</source>
        <translation>Gestartet (UTC):</translation>
    </message>
    <message>
        <source>Ended (UTC):</source>
        <translation>Beendet (UTC):</translation>
    </message>
    <message>
        <source>Software:</source>
        <translation>Software:</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Modell:</translation>
    </message>
    <message>
        <source>Thresholds:</source>
        <translation>Schwellen:</translation>
    </message>
    <message>
        <source>Go to the start</source>
        <translation>Zum Anfang</translation>
    </message>
    <message>
        <source>Move the replay to the trial&apos;s first record</source>
        <translation>Die Wiedergabe auf den ersten Datensatz des Versuchs setzen</translation>
    </message>
    <message>
        <source>Go to the end</source>
        <translation>Zum Ende</translation>
    </message>
    <message>
        <source>Move the replay to the trial&apos;s last record</source>
        <translation>Die Wiedergabe auf den letzten Datensatz des Versuchs setzen</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>The operator&apos;s notes on this trial (weather, grass, what went wrong)</source>
        <translation>Die Notizen des Bedieners zu diesem Versuch (Wetter, Gras, was schiefging)</translation>
    </message>
    <message>
        <source>Save &amp;notes</source>
        <translation>&amp;Notizen speichern</translation>
    </message>
    <message>
        <source>Write the notes to the trial</source>
        <translation>Die Notizen in den Versuch schreiben</translation>
    </message>
    <message>
        <source>Open a trial to edit its ground truth and notes.</source>
        <translation>Einen Versuch öffnen, um seine Ground Truth und Notizen zu bearbeiten.</translation>
    </message>
    <message>
        <source>The records database is open read-only here: ground truth and notes cannot be saved.</source>
        <translation>Die Aufzeichnungsdatenbank ist hier nur lesbar geöffnet: Ground Truth und Notizen können nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>Cannot show trial %1: %2</source>
        <translation>Versuch %1 kann nicht angezeigt werden: %2</translation>
    </message>
    <message>
        <source>%1 robot time (armed to end); %2 recorded</source>
        <translation>%1 Roboterzeit (scharfgeschaltet bis Ende); %2 aufgezeichnet</translation>
    </message>
    <message>
        <source>%1 (version id %2)</source>
        <translation>%1 (Versions-ID %2)</translation>
    </message>
    <message>
        <source>still recording</source>
        <translation>wird noch aufgezeichnet</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>nicht aufgezeichnet</translation>
    </message>
    <message>
        <source>%1 removed outside the chain (not in total) · %2 false detections · %3 distractors picked</source>
        <translation>%1 außerhalb der Kette entfernt (nicht in Gesamt) · %2 Fehlerkennungen · %3 aufgesammelte Störobjekte</translation>
    </message>
    <message>
        <source>at %1 s: %2 of %3 detections, %4 of %5 pickups</source>
        <translation>bei %1 s: %2 von %3 Erkennungen, %4 von %5 Aufsammelvorgängen</translation>
    </message>
    <message>
        <source>The notes were not saved: %1</source>
        <translation>Die Notizen wurden nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>✔ Notes saved at %1</source>
        <translation>✔ Notizen gespeichert um %1</translation>
    </message>
    <message>
        <source>The ground truth was not saved: %1</source>
        <translation>Die Ground Truth wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Ground truth saved at %1; the figures above use it.</source>
        <translation>Ground Truth gespeichert um %1; die Zahlen oben verwenden sie.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TrialsFilterBar</name>
    <message>
        <source>Show only the trials on this field</source>
        <translation>Nur die Versuche auf diesem Feld anzeigen</translation>
    </message>
    <message>
        <source>Show only the trials of this robot</source>
        <translation>Nur die Versuche dieses Roboters anzeigen</translation>
    </message>
    <message>
        <source>Show only the trials that ended this way</source>
        <translation>Nur die Versuche anzeigen, die so geendet haben</translation>
    </message>
    <message>
        <source>Any outcome</source>
        <translation>Jedes Ergebnis</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>Only trials started on or after this day (local time)</source>
        <translation>Nur Versuche, die an oder nach diesem Tag gestartet wurden (Ortszeit)</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Bis</translation>
    </message>
    <message>
        <source>Only trials started on or before this day (local time)</source>
        <translation>Nur Versuche, die an oder vor diesem Tag gestartet wurden (Ortszeit)</translation>
    </message>
    <message>
        <source>Clear filters</source>
        <translation>Filter zurücksetzen</translation>
    </message>
    <message>
        <source>Show every trial again</source>
        <translation>Wieder alle Versuche anzeigen</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Any field</source>
        <translation>Jedes Feld</translation>
    </message>
    <message>
        <source>Any robot</source>
        <translation>Jeder Roboter</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TrialsTableModel</name>
    <message>
        <source>recording</source>
        <translation>wird aufgezeichnet</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>e-stopped</source>
        <translation>per Not-Halt gestoppt</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>(no field)</source>
        <translation>(kein Feld)</translation>
    </message>
    <message>
        <source>(unknown)</source>
        <translation>(unbekannt)</translation>
    </message>
    <message>
        <source>%1 of %2 items driven over</source>
        <translation>%1 von %2 Objekten überfahren</translation>
    </message>
    <message>
        <source>%1 of %2 items driven over were detected</source>
        <translation>%1 von %2 überfahrenen Objekten wurden erkannt</translation>
    </message>
    <message>
        <source>%1 of %2 detected items were picked</source>
        <translation>%1 von %2 erkannten Objekten wurden aufgesammelt</translation>
    </message>
    <message>
        <source>%1 of %2 items picked; %3 removed outside the chain</source>
        <translation>%1 von %2 Objekten aufgesammelt; %3 außerhalb der Kette entfernt</translation>
    </message>
    <message>
        <source>Started %1 UTC</source>
        <translation>Gestartet %1 UTC</translation>
    </message>
    <message>
        <source>No ground truth recorded for this trial</source>
        <translation>Für diesen Versuch ist keine Ground Truth aufgezeichnet</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Gestartet</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Nav.</source>
        <translation>Nav.</translation>
    </message>
    <message>
        <source>Det.</source>
        <translation>Erk.</translation>
    </message>
    <message>
        <source>Pick</source>
        <translation>Aufs.</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Gesamt</translation>
    </message>
    <message>
        <source>Local time the trial started</source>
        <translation>Ortszeit, zu der der Versuch gestartet wurde</translation>
    </message>
    <message>
        <source>Robot time from arming to the end (h:mm:ss)</source>
        <translation>Roboterzeit vom Scharfschalten bis zum Ende (h:mm:ss)</translation>
    </message>
    <message>
        <source>Table IV navigation: items driven over of items placed</source>
        <translation>Tabelle IV Navigation: überfahrene Objekte von ausgelegten Objekten</translation>
    </message>
    <message>
        <source>Table IV detection: items detected of items driven over</source>
        <translation>Tabelle IV Erkennung: erkannte Objekte von überfahrenen Objekten</translation>
    </message>
    <message>
        <source>Table IV pickup: items picked of items detected</source>
        <translation>Tabelle IV Aufsammeln: aufgesammelte Objekte von erkannten Objekten</translation>
    </message>
    <message>
        <source>Table IV: items picked of items placed</source>
        <translation>Tabelle IV: aufgesammelte Objekte von ausgelegten Objekten</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::rtk::BoundaryRecorderWidget</name>
    <message>
        <source>&amp;Start recording</source>
        <translation>Aufzeichnung &amp;starten</translation>
    </message>
    <message>
        <source>Start a new boundary: then drive the robot by hand along the edge</source>
        <translation>Eine neue Grenze beginnen: dann den Roboter von Hand an der Kante entlangfahren</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>Stop taking points (e.g. to drive around a tree); press again to resume</source>
        <translation>Keine Punkte mehr aufnehmen (z. B. um einen Baum herumfahren); erneut drücken zum Fortsetzen</translation>
    </message>
    <message>
        <source>&amp;Undo %1 m</source>
        <translation>%1 m &amp;rückgängig</translation>
    </message>
    <message numerus="yes">
        <source>Remove the last %n point(s)</source>
        <translation>
            <numerusform>Den letzten %n Punkt entfernen</numerusform>
            <numerusform>Die letzten %n Punkte entfernen</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Close ring</source>
        <translation>Ring &amp;schließen</translation>
    </message>
    <message>
        <source>Join the last point to the first and open the ring in the field editor</source>
        <translation>Den letzten Punkt mit dem ersten verbinden und den Ring im Feldeditor öffnen</translation>
    </message>
    <message>
        <source>Cannot close the ring: %1</source>
        <translation>Ring kann nicht geschlossen werden: %1</translation>
    </message>
    <message>
        <source>&amp;Restart</source>
        <translation>&amp;Neu starten</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Fortsetzen</translation>
    </message>
    <message>
        <source>Points: %1   Length: %2 m</source>
        <translation>Punkte: %1   Länge: %2 m</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::rtk::RtcmMessageTableModel</name>
    <message>
        <source>GPS L1 observations</source>
        <translation>GPS-L1-Beobachtungen</translation>
    </message>
    <message>
        <source>GPS L1/L2 observations</source>
        <translation>GPS-L1/L2-Beobachtungen</translation>
    </message>
    <message>
        <source>Station position</source>
        <translation>Stationsposition</translation>
    </message>
    <message>
        <source>Station position + height</source>
        <translation>Stationsposition + Höhe</translation>
    </message>
    <message>
        <source>Antenna description</source>
        <translation>Antennenbeschreibung</translation>
    </message>
    <message>
        <source>GLONASS L1 observations</source>
        <translation>GLONASS-L1-Beobachtungen</translation>
    </message>
    <message>
        <source>GLONASS L1/L2 observations</source>
        <translation>GLONASS-L1/L2-Beobachtungen</translation>
    </message>
    <message>
        <source>System parameters</source>
        <translation>Systemparameter</translation>
    </message>
    <message>
        <source>GPS ephemeris</source>
        <translation>GPS-Ephemeriden</translation>
    </message>
    <message>
        <source>GLONASS ephemeris</source>
        <translation>GLONASS-Ephemeriden</translation>
    </message>
    <message>
        <source>Receiver and antenna</source>
        <translation>Empfänger und Antenne</translation>
    </message>
    <message>
        <source>BeiDou ephemeris</source>
        <translation>BeiDou-Ephemeriden</translation>
    </message>
    <message>
        <source>QZSS ephemeris</source>
        <translation>QZSS-Ephemeriden</translation>
    </message>
    <message>
        <source>Galileo ephemeris</source>
        <translation>Galileo-Ephemeriden</translation>
    </message>
    <message>
        <source>GLONASS code-phase biases</source>
        <translation>GLONASS-Code-Phasen-Biases</translation>
    </message>
    <message>
        <source>%1 MSM%2</source>
        <translation>%1 MSM%2</translation>
    </message>
    <message>
        <source>Proprietary</source>
        <translation>Proprietär</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Sonstige</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>RTCM %1 (%2): %3 received, %4 with a bad CRC</source>
        <translation>RTCM %1 (%2): %3 empfangen, %4 mit fehlerhafter CRC</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>Anzahl</translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation>Rate (Hz)</translation>
    </message>
    <message>
        <source>Last (s ago)</source>
        <translation>Zuletzt (vor s)</translation>
    </message>
    <message>
        <source>CRC errors</source>
        <translation>CRC-Fehler</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::rtk::RtkPanel</name>
    <message>
        <source>caster host, e.g. rtk2go.com</source>
        <translation>Caster-Host, z. B. rtk2go.com</translation>
    </message>
    <message>
        <source>The NTRIP caster&apos;s host name or address</source>
        <translation>Hostname oder Adresse des NTRIP-Casters</translation>
    </message>
    <message>
        <source>The caster&apos;s TCP port (2101 by convention)</source>
        <translation>Der TCP-Port des Casters (üblicherweise 2101)</translation>
    </message>
    <message>
        <source>User name for the caster (Basic authentication)</source>
        <translation>Benutzername für den Caster (Basic-Authentifizierung)</translation>
    </message>
    <message>
        <source>Password for the caster</source>
        <translation>Passwort für den Caster</translation>
    </message>
    <message>
        <source>NTRIP 2</source>
        <translation>NTRIP 2</translation>
    </message>
    <message>
        <source>NTRIP 1</source>
        <translation>NTRIP 1</translation>
    </message>
    <message>
        <source>Protocol version; older casters (and RTKLIB str2str) speak NTRIP 1</source>
        <translation>Protokollversion; ältere Caster (und RTKLIB str2str) sprechen NTRIP 1</translation>
    </message>
    <message>
        <source>&amp;List mountpoints</source>
        <translation>Mountpoints &amp;auflisten</translation>
    </message>
    <message>
        <source>Ask the caster for its source table</source>
        <translation>Den Caster nach seiner Quelltabelle fragen</translation>
    </message>
    <message>
        <source>Mountpoint</source>
        <translation>Mountpoint</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <source>Systems</source>
        <translation>Systeme</translation>
    </message>
    <message>
        <source>Country</source>
        <translation>Land</translation>
    </message>
    <message>
        <source>Needs GGA</source>
        <translation>Braucht GGA</translation>
    </message>
    <message>
        <source>The caster&apos;s streams; pick one to connect to</source>
        <translation>Die Streams des Casters; einen zum Verbinden auswählen</translation>
    </message>
    <message>
        <source>The stream to receive; chosen from the list or typed</source>
        <translation>Der zu empfangende Stream; aus der Liste gewählt oder eingetippt</translation>
    </message>
    <message>
        <source>Send the robot&apos;s position (&amp;GGA)</source>
        <translation>Position des Roboters senden (&amp;GGA)</translation>
    </message>
    <message>
        <source>Network casters need the rover&apos;s position to compute corrections for it</source>
        <translation>Netzwerk-Caster brauchen die Position des Rovers, um Korrekturen für ihn zu berechnen</translation>
    </message>
    <message>
        <source>Robot position: unknown (no GGA until the robot reports a fix)</source>
        <translation>Roboterposition: unbekannt (kein GGA, bis der Roboter einen Fix meldet)</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Verbinden</translation>
    </message>
    <message>
        <source>Receive the chosen stream and relay it to the robot</source>
        <translation>Den gewählten Stream empfangen und an den Roboter weiterleiten</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Trennen</translation>
    </message>
    <message>
        <source>Stop receiving corrections</source>
        <translation>Keine Korrekturen mehr empfangen</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>Nicht verbunden</translation>
    </message>
    <message>
        <source>Relayed to the robot: 0 B/s</source>
        <translation>An den Roboter weitergeleitet: 0 B/s</translation>
    </message>
    <message>
        <source>Each RTCM message type in the stream: how many, how often, how long since the last one</source>
        <translation>Jeder RTCM-Meldungstyp im Stream: wie viele, wie oft, wie lange seit der letzten</translation>
    </message>
    <message>
        <source>Caster</source>
        <translation>Caster</translation>
    </message>
    <message>
        <source>&amp;Host:</source>
        <translation>&amp;Host:</translation>
    </message>
    <message>
        <source>&amp;Port:</source>
        <translation>&amp;Port:</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Benutzer:</translation>
    </message>
    <message>
        <source>Pass&amp;word:</source>
        <translation>Pass&amp;wort:</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protokoll:</translation>
    </message>
    <message>
        <source>&amp;Mountpoint:</source>
        <translation>&amp;Mountpoint:</translation>
    </message>
    <message>
        <source>Could not list the mountpoints: %1</source>
        <translation>Die Mountpoints konnten nicht aufgelistet werden: %1</translation>
    </message>
    <message>
        <source>Asking %1:%2 for its mountpoints...</source>
        <translation>Frage %1:%2 nach seinen Mountpoints...</translation>
    </message>
    <message>
        <source>Robot position: %1, %2 (%3)</source>
        <translation>Roboterposition: %1, %2 (%3)</translation>
    </message>
    <message>
        <source>sent as GGA</source>
        <translation>als GGA gesendet</translation>
    </message>
    <message>
        <source>not sent</source>
        <translation>nicht gesendet</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>The caster lists no mountpoints</source>
        <translation>Der Caster listet keine Mountpoints</translation>
    </message>
    <message>
        <source>Mountpoints listed: %1. Pick one and Connect.</source>
        <translation>Aufgelistete Mountpoints: %1. Einen auswählen und Verbinden.</translation>
    </message>
    <message>
        <source>Relayed to the robot: %1 B/s (%2 messages, %3 kB); last %4; CRC errors %5</source>
        <translation>An den Roboter weitergeleitet: %1 B/s (%2 Meldungen, %3 kB); zuletzt %4; CRC-Fehler %5</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>vor %1 s</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>noch keine</translation>
    </message>
    <message>
        <source>⚠ CORRECTIONS STOPPED, now resuming: %1 s of steady data (clears after %2 s)</source>
        <translation>⚠ KORREKTUREN GESTOPPT, jetzt wieder aufgenommen: %1 s stetige Daten (erlischt nach %2 s)</translation>
    </message>
    <message>
        <source>⚠ CORRECTIONS STOPPED: none for %1 s. The robot loses RTK fixed soon.</source>
        <translation>⚠ KORREKTUREN GESTOPPT: seit %1 s keine. Der Roboter verliert bald RTK Fixed.</translation>
    </message>
    <message>
        <source>⚠ CORRECTIONS STOPPED: %1</source>
        <translation>⚠ KORREKTUREN GESTOPPT: %1</translation>
    </message>
    <message>
        <source>⚠ NO CORRECTIONS from the caster for %1 s: check host, port and mountpoint.</source>
        <translation>⚠ KEINE KORREKTUREN vom Caster seit %1 s: Host, Port und Mountpoint prüfen.</translation>
    </message>
    <message>
        <source>⚠ NO CORRECTIONS from the caster yet: %1</source>
        <translation>⚠ NOCH KEINE KORREKTUREN vom Caster: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::security::SigningDialog</name>
    <message>
        <source>Link security: MAVLink signing</source>
        <translation>Verbindungssicherheit: MAVLink-Signierung</translation>
    </message>
    <message>
        <source>With a signing key every frame on the link is signed, and the robot refuses commands that are not signed with the same key. Put the key on the robot as a key file, or type the passphrase into the other tool. On the robot:
    parkbot-onboard --signing-key FILE</source>
        <translation>Mit einem Signaturschlüssel wird jeder Frame auf der Verbindung signiert, und der Roboter verweigert Befehle, die nicht mit demselben Schlüssel signiert sind. Den Schlüssel als Schlüsseldatei auf den Roboter bringen oder die Passphrase in das andere Werkzeug eintippen. Auf dem Roboter:
    parkbot-onboard --signing-key FILE</translation>
    </message>
    <message>
        <source>type a passphrase, or press Generate</source>
        <translation>eine Passphrase eingeben oder Erzeugen drücken</translation>
    </message>
    <message>
        <source>The key is the SHA-256 of this ASCII passphrase, as MAVProxy and Mission Planner derive it</source>
        <translation>Der Schlüssel ist der SHA-256 dieser ASCII-Passphrase, so wie MAVProxy und Mission Planner ihn ableiten</translation>
    </message>
    <message>
        <source>&amp;Generate passphrase</source>
        <translation>Passphrase &amp;erzeugen</translation>
    </message>
    <message>
        <source>A random passphrase of 30 letters and digits (about 149 bits)</source>
        <translation>Eine zufällige Passphrase aus 30 Buchstaben und Ziffern (etwa 149 Bit)</translation>
    </message>
    <message>
        <source>New &amp;random key</source>
        <translation>Neuer &amp;Zufallsschlüssel</translation>
    </message>
    <message>
        <source>32 random bytes from the operating system (no passphrase form)</source>
        <translation>32 Zufallsbytes vom Betriebssystem (ohne Passphrase-Form)</translation>
    </message>
    <message>
        <source>64 hex digits</source>
        <translation>64 Hex-Ziffern</translation>
    </message>
    <message>
        <source>The 32-byte key in hex, as the key file holds it; paste a key here to use it</source>
        <translation>Der 32-Byte-Schlüssel in Hex, wie ihn die Schlüsseldatei enthält; einen Schlüssel hier einfügen, um ihn zu verwenden</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keiner</translation>
    </message>
    <message>
        <source>Compare with the fingerprint the robot&apos;s key gives: the same key gives the same one</source>
        <translation>Mit dem Fingerabdruck vergleichen, den der Schlüssel des Roboters ergibt: derselbe Schlüssel ergibt denselben</translation>
    </message>
    <message>
        <source>Refuse &amp;unsigned frames (recommended)</source>
        <translation>&amp;Unsignierte Frames ablehnen (empfohlen)</translation>
    </message>
    <message>
        <source>Off: frames without a signature are still accepted (like --signing-allow-unsigned)</source>
        <translation>Aus: Frames ohne Signatur werden weiterhin angenommen (wie --signing-allow-unsigned)</translation>
    </message>
    <message>
        <source>&amp;Save key file...</source>
        <translation>Schlüsseldatei &amp;speichern...</translation>
    </message>
    <message>
        <source>Writes the key file (64 hex digits, readable only by you) to copy onto the robot</source>
        <translation>Schreibt die Schlüsseldatei (64 Hex-Ziffern, nur für Sie lesbar), um sie auf den Roboter zu kopieren</translation>
    </message>
    <message>
        <source>&amp;Load key file...</source>
        <translation>Schlüsseldatei &amp;laden...</translation>
    </message>
    <message>
        <source>Reads a key file made here or by parkbot</source>
        <translation>Liest eine hier oder von parkbot erstellte Schlüsseldatei</translation>
    </message>
    <message>
        <source>&amp;No signing</source>
        <translation>&amp;Keine Signierung</translation>
    </message>
    <message>
        <source>Remove the key from this connection (anyone on the link may command the robot)</source>
        <translation>Den Schlüssel von dieser Verbindung entfernen (jeder auf der Verbindung kann den Roboter steuern)</translation>
    </message>
    <message>
        <source>&amp;Attach to connection</source>
        <translation>An Verbindung &amp;anhängen</translation>
    </message>
    <message>
        <source>Use this key on the connection and remember it with the connection</source>
        <translation>Diesen Schlüssel für die Verbindung verwenden und mit der Verbindung speichern</translation>
    </message>
    <message>
        <source>Passphrase:</source>
        <translation>Passphrase:</translation>
    </message>
    <message>
        <source>Key (hex):</source>
        <translation>Schlüssel (Hex):</translation>
    </message>
    <message>
        <source>Fingerprint:</source>
        <translation>Fingerabdruck:</translation>
    </message>
    <message>
        <source>Save signing key file</source>
        <translation>Signaturschlüsseldatei speichern</translation>
    </message>
    <message>
        <source>Key files (*.key);;All files (*)</source>
        <translation>Schlüsseldateien (*.key);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Load signing key file</source>
        <translation>Signaturschlüsseldatei laden</translation>
    </message>
    <message>
        <source>the connection&apos;s signing setting</source>
        <translation>die Signatureinstellung der Verbindung</translation>
    </message>
    <message>
        <source>the connection&apos;s key</source>
        <translation>der Schlüssel der Verbindung</translation>
    </message>
    <message>
        <source>a new random key (no passphrase form: copy the key file)</source>
        <translation>ein neuer Zufallsschlüssel (ohne Passphrase-Form: die Schlüsseldatei kopieren)</translation>
    </message>
    <message>
        <source>the passphrase</source>
        <translation>die Passphrase</translation>
    </message>
    <message>
        <source>the key</source>
        <translation>der Schlüssel</translation>
    </message>
    <message>
        <source>the key typed in</source>
        <translation>der eingetippte Schlüssel</translation>
    </message>
    <message>
        <source>There is no key to save: generate a passphrase or a random key first.</source>
        <translation>Es gibt keinen Schlüssel zum Speichern: zuerst eine Passphrase oder einen Zufallsschlüssel erzeugen.</translation>
    </message>
    <message>
        <source>Saved %1 (readable only by you). On the robot: parkbot-onboard --signing-key %1</source>
        <translation>%1 gespeichert (nur für Sie lesbar). Auf dem Roboter: parkbot-onboard --signing-key %1</translation>
    </message>
    <message>
        <source>the file %1</source>
        <translation>die Datei %1</translation>
    </message>
    <message>
        <source>none (signing off)</source>
        <translation>keiner (Signierung aus)</translation>
    </message>
    <message>
        <source>Key from %1.</source>
        <translation>Schlüssel aus %1.</translation>
    </message>
    <message>
        <source>No key: the link is not signed and anyone on it may command the robot.</source>
        <translation>Kein Schlüssel: die Verbindung ist nicht signiert, und jeder auf ihr kann den Roboter steuern.</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::security::SigningStatusIndicator</name>
    <message>
        <source>Link NOT signed</source>
        <translation>Verbindung NICHT signiert</translation>
    </message>
    <message>
        <source>Link signed</source>
        <translation>Verbindung signiert</translation>
    </message>
    <message>
        <source>Link signed (unsigned accepted)</source>
        <translation>Verbindung signiert (unsignierte angenommen)</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>abgelehnt: %1</translation>
    </message>
    <message>
        <source>MAVLink 2 signing. %1
Rejected frames: %2 unsigned, %3 bad signature (another key), %4 replayed or too old.
Signed frames received: %5.</source>
        <translation>MAVLink-2-Signierung. %1
Abgelehnte Frames: %2 unsigniert, %3 ungültige Signatur (anderer Schlüssel), %4 wiederholt oder zu alt.
Empfangene signierte Frames: %5.</translation>
    </message>
    <message>
        <source>Frames are signed; unsigned ones are refused.</source>
        <translation>Frames werden signiert; unsignierte werden abgelehnt.</translation>
    </message>
    <message>
        <source>Frames are signed; unsigned ones are still accepted.</source>
        <translation>Frames werden signiert; unsignierte werden weiterhin angenommen.</translation>
    </message>
    <message>
        <source>No key: anyone on the link may command the robot.</source>
        <translation>Kein Schlüssel: jeder auf der Verbindung kann den Roboter steuern.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::DrawRingTool</name>
    <message>
        <source>boundary</source>
        <translation>Grenze</translation>
    </message>
    <message>
        <source>obstacle</source>
        <translation>Hindernis</translation>
    </message>
    <message>
        <source>Drawing the %1: click to place vertex %2 (at least 3); Backspace removes the last, Esc cancels.</source>
        <translation>Zeichnen (%1): klicken, um Eckpunkt %2 zu setzen (mindestens 3); Rücktaste entfernt den letzten, Esc bricht ab.</translation>
    </message>
    <message>
        <source>Drawing the %1: %2 vertices. Click for more; double-click or Enter closes it; Backspace removes the last, Esc cancels.</source>
        <translation>Zeichnen (%1): %2 Eckpunkte. Für weitere klicken; Doppelklick oder Enter schließt; Rücktaste entfernt den letzten, Esc bricht ab.</translation>
    </message>
    <message>
        <source>A ring needs at least 3 vertices (%1 placed).</source>
        <translation>Ein Ring braucht mindestens 3 Eckpunkte (%1 gesetzt).</translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation>Hindernis %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::EditTool</name>
    <message>
        <source>vertex %1 of %2</source>
        <translation>Eckpunkt %1 von %2</translation>
    </message>
    <message>
        <source>Vertex %1 of %2 selected: drag to move, Delete removes it, Enter types its coordinates.</source>
        <translation>Eckpunkt %1 von %2 ausgewählt: ziehen zum Verschieben, Entf entfernt ihn, Enter zum Eingeben seiner Koordinaten.</translation>
    </message>
    <message>
        <source>Drag a square to move a vertex, a &quot;+&quot; to add one, the centre handle to move a ring; right-click a vertex for more.</source>
        <translation>Ein Quadrat ziehen, um einen Eckpunkt zu verschieben, ein &quot;+&quot;, um einen hinzuzufügen, den Mittelgriff, um einen Ring zu verschieben; Rechtsklick auf einen Eckpunkt für mehr.</translation>
    </message>
    <message>
        <source>%1 keeps its last 3 vertices: a ring cannot have fewer.</source>
        <translation>%1 behält seine letzten 3 Eckpunkte: ein Ring kann nicht weniger haben.</translation>
    </message>
    <message>
        <source>&amp;Delete vertex</source>
        <translation>Eckpunkt &amp;löschen</translation>
    </message>
    <message>
        <source>A ring keeps at least 3 vertices</source>
        <translation>Ein Ring behält mindestens 3 Eckpunkte</translation>
    </message>
    <message>
        <source>&amp;Type coordinates…</source>
        <translation>Koordinaten &amp;eingeben…</translation>
    </message>
    <message>
        <source>Delete &amp;obstacle</source>
        <translation>&amp;Hindernis löschen</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::FieldCommands</name>
    <message>
        <source>Draw obstacle</source>
        <translation>Hindernis zeichnen</translation>
    </message>
    <message>
        <source>Delete obstacle</source>
        <translation>Hindernis löschen</translation>
    </message>
    <message>
        <source>Rename field</source>
        <translation>Feld umbenennen</translation>
    </message>
    <message>
        <source>Move vertex</source>
        <translation>Eckpunkt verschieben</translation>
    </message>
    <message>
        <source>Insert vertex</source>
        <translation>Eckpunkt einfügen</translation>
    </message>
    <message>
        <source>Delete vertex</source>
        <translation>Eckpunkt löschen</translation>
    </message>
    <message>
        <source>Move boundary</source>
        <translation>Grenze verschieben</translation>
    </message>
    <message>
        <source>Move obstacle</source>
        <translation>Hindernis verschieben</translation>
    </message>
    <message>
        <source>Draw boundary</source>
        <translation>Grenze zeichnen</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::FieldEditorController</name>
    <message>
        <source>&amp;New Field</source>
        <translation>&amp;Neues Feld</translation>
    </message>
    <message>
        <source>Start a new field and draw its boundary on the map</source>
        <translation>Ein neues Feld beginnen und seine Grenze auf der Karte zeichnen</translation>
    </message>
    <message>
        <source>&amp;Edit Field</source>
        <translation>Feld &amp;bearbeiten</translation>
    </message>
    <message>
        <source>Enter edit mode: only then can the map change the field</source>
        <translation>In den Bearbeitungsmodus wechseln: nur dann kann die Karte das Feld ändern</translation>
    </message>
    <message>
        <source>&amp;Save Edits</source>
        <translation>Änderungen &amp;speichern</translation>
    </message>
    <message>
        <source>Keep the changes and leave edit mode</source>
        <translation>Die Änderungen behalten und den Bearbeitungsmodus verlassen</translation>
    </message>
    <message>
        <source>&amp;Cancel Edits</source>
        <translation>Änderungen &amp;verwerfen</translation>
    </message>
    <message>
        <source>Throw the changes away and leave edit mode</source>
        <translation>Die Änderungen verwerfen und den Bearbeitungsmodus verlassen</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>Undo the last change of the field</source>
        <translation>Die letzte Änderung des Feldes rückgängig machen</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>Redo the change undone last</source>
        <translation>Die zuletzt rückgängig gemachte Änderung wiederholen</translation>
    </message>
    <message>
        <source>Draw &amp;Boundary</source>
        <translation>&amp;Grenze zeichnen</translation>
    </message>
    <message>
        <source>Click the field&apos;s corners; double-click or Enter closes it</source>
        <translation>Die Ecken des Feldes anklicken; Doppelklick oder Enter schließt es</translation>
    </message>
    <message>
        <source>Draw &amp;Obstacle</source>
        <translation>&amp;Hindernis zeichnen</translation>
    </message>
    <message>
        <source>Click an obstacle&apos;s corners; double-click or Enter closes it</source>
        <translation>Die Ecken eines Hindernisses anklicken; Doppelklick oder Enter schließt es</translation>
    </message>
    <message>
        <source>Edit &amp;Vertices</source>
        <translation>&amp;Eckpunkte bearbeiten</translation>
    </message>
    <message>
        <source>Drag vertices, &quot;+&quot; handles and centre handles</source>
        <translation>Eckpunkte, &quot;+&quot;-Griffe und Mittelgriffe ziehen</translation>
    </message>
    <message>
        <source>&amp;Type Coordinates…</source>
        <translation>&amp;Koordinaten eingeben…</translation>
    </message>
    <message>
        <source>Type the position of the selected vertex</source>
        <translation>Die Position des ausgewählten Eckpunkts eingeben</translation>
    </message>
    <message>
        <source>&amp;Delete Vertex</source>
        <translation>Eckpunkt &amp;löschen</translation>
    </message>
    <message>
        <source>Remove the selected vertex (a ring keeps at least 3)</source>
        <translation>Den ausgewählten Eckpunkt entfernen (ein Ring behält mindestens 3)</translation>
    </message>
    <message numerus="yes">
        <source>Drawing: %n vertices, area %1 m², perimeter %2 m</source>
        <translation>
            <numerusform>Zeichnen: %n Eckpunkt, Fläche %1 m², Umfang %2 m</numerusform>
            <numerusform>Zeichnen: %n Eckpunkte, Fläche %1 m², Umfang %2 m</numerusform>
        </translation>
    </message>
    <message>
        <source>No boundary yet</source>
        <translation>Noch keine Grenze</translation>
    </message>
    <message>
        <source>Area undefined (a ring crosses itself), perimeter %1 m</source>
        <translation>Fläche undefiniert (ein Ring kreuzt sich selbst), Umfang %1 m</translation>
    </message>
    <message>
        <source>Area %1 m², perimeter %2 m</source>
        <translation>Fläche %1 m², Umfang %2 m</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message numerus="yes">
        <source>Edits kept. The field still has %n error(s): it cannot be planned until they are fixed.</source>
        <translation>
            <numerusform>Änderungen behalten. Das Feld hat noch %n Fehler: es kann erst geplant werden, wenn er behoben ist.</numerusform>
            <numerusform>Änderungen behalten. Das Feld hat noch %n Fehler: es kann erst geplant werden, wenn sie behoben sind.</numerusform>
        </translation>
    </message>
    <message>
        <source>Edits kept.</source>
        <translation>Änderungen behalten.</translation>
    </message>
    <message>
        <source>Throw away the changes made to the field since editing began?</source>
        <translation>Die seit Beginn der Bearbeitung am Feld vorgenommenen Änderungen verwerfen?</translation>
    </message>
    <message>
        <source>Edits cancelled.</source>
        <translation>Änderungen verworfen.</translation>
    </message>
    <message>
        <source>Throw away the unsaved changes of the current field?</source>
        <translation>Die ungespeicherten Änderungen des aktuellen Feldes verwerfen?</translation>
    </message>
    <message>
        <source>New field</source>
        <translation>Neues Feld</translation>
    </message>
    <message numerus="yes">
        <source>The field has %n error(s) and cannot be saved to a file until they are fixed.</source>
        <translation>
            <numerusform>Das Feld hat %n Fehler und kann erst in eine Datei gespeichert werden, wenn er behoben ist.</numerusform>
            <numerusform>Das Feld hat %n Fehler und kann erst in eine Datei gespeichert werden, wenn sie behoben sind.</numerusform>
        </translation>
    </message>
    <message>
        <source>Field saved to %1.</source>
        <translation>Feld in %1 gespeichert.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation>%1 geöffnet.</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>%1 &amp;rückgängig machen</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>%1 &amp;wiederholen</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::FieldLayer</name>
    <message>
        <source>Field and obstacles</source>
        <translation>Feld und Hindernisse</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
    <message>
        <source>area undefined</source>
        <translation>Fläche undefiniert</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::FieldLibraryDialog</name>
    <message>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
    <message>
        <source>Field Library</source>
        <translation>Feldbibliothek</translation>
    </message>
    <message>
        <source>&amp;Fields (latest version):</source>
        <translation>&amp;Felder (neueste Version):</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>Saved (UTC)</source>
        <translation>Gespeichert (UTC)</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>Fields stored in the station&apos;s records</source>
        <translation>In den Aufzeichnungen der Station gespeicherte Felder</translation>
    </message>
    <message>
        <source>&amp;Versions of the selected field:</source>
        <translation>&amp;Versionen des ausgewählten Feldes:</translation>
    </message>
    <message>
        <source>Every saved version is kept; trials refer to the version they ran on</source>
        <translation>Jede gespeicherte Version wird behalten; Versuche verweisen auf die Version, auf der sie liefen</translation>
    </message>
    <message>
        <source>Name to save the current field under; an existing name gets a new version</source>
        <translation>Name, unter dem das aktuelle Feld gespeichert wird; ein vorhandener Name erhält eine neue Version</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>&amp;Save Current as New Version</source>
        <translation>Aktuelles als neue Version &amp;speichern</translation>
    </message>
    <message>
        <source>Store the field being edited as the next version under this name</source>
        <translation>Das bearbeitete Feld als nächste Version unter diesem Namen speichern</translation>
    </message>
    <message>
        <source>&amp;Open Version</source>
        <translation>Version ö&amp;ffnen</translation>
    </message>
    <message>
        <source>Open the selected version in the editor</source>
        <translation>Die ausgewählte Version im Editor öffnen</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message>
        <source>Type a name for the field.</source>
        <translation>Einen Namen für das Feld eingeben.</translation>
    </message>
    <message numerus="yes">
        <source>The field has %n error(s); fix them before saving it to the library.</source>
        <translation>
            <numerusform>Das Feld hat %n Fehler; ihn vor dem Speichern in der Bibliothek beheben.</numerusform>
            <numerusform>Das Feld hat %n Fehler; sie vor dem Speichern in der Bibliothek beheben.</numerusform>
        </translation>
    </message>
    <message>
        <source>Saved &apos;%1&apos; version %2.</source>
        <translation>&apos;%1&apos; Version %2 gespeichert.</translation>
    </message>
    <message>
        <source>Select a version to open.</source>
        <translation>Eine Version zum Öffnen auswählen.</translation>
    </message>
    <message>
        <source>field library &apos;%1&apos; version %2</source>
        <translation>Feldbibliothek &apos;%1&apos; Version %2</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation>%1 geöffnet.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::ProblemsPanel</name>
    <message>
        <source>Problems of the field, checked on every change. Click one to show it on the map.</source>
        <translation>Probleme des Feldes, bei jeder Änderung geprüft. Eines anklicken, um es auf der Karte anzuzeigen.</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s): the field cannot be planned yet.</source>
        <translation>
            <numerusform>%n Fehler: das Feld kann noch nicht geplant werden.</numerusform>
            <numerusform>%n Fehler: das Feld kann noch nicht geplant werden.</numerusform>
        </translation>
    </message>
    <message>
        <source>Valid: ready to plan.</source>
        <translation>Gültig: bereit zur Planung.</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s) or note(s).</source>
        <translation>
            <numerusform>%n Warnung oder Hinweis.</numerusform>
            <numerusform>%n Warnungen oder Hinweise.</numerusform>
        </translation>
    </message>
    <message>
        <source>No problems: every check passes. Each edit is checked again; a problem would be listed here and marked on the map.</source>
        <translation>Keine Probleme: alle Prüfungen bestanden. Jede Änderung wird erneut geprüft; ein Problem würde hier aufgeführt und auf der Karte markiert.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::VertexCoordinateDialog</name>
    <message>
        <source>Vertex coordinates</source>
        <translation>Eckpunktkoordinaten</translation>
    </message>
    <message>
        <source>Position of %1:</source>
        <translation>Position von %1:</translation>
    </message>
    <message>
        <source>Latitude / longitude (WGS84 degrees)</source>
        <translation>Breite / Länge (WGS84-Grad)</translation>
    </message>
    <message>
        <source>East / north (metres from the field origin)</source>
        <translation>Ost / Nord (Meter vom Feldursprung)</translation>
    </message>
    <message>
        <source>How the position is typed</source>
        <translation>Wie die Position eingegeben wird</translation>
    </message>
    <message>
        <source>&amp;Coordinates:</source>
        <translation>&amp;Koordinaten:</translation>
    </message>
    <message>
        <source>&amp;Latitude (°):</source>
        <translation>&amp;Breite (°):</translation>
    </message>
    <message>
        <source>L&amp;ongitude (°):</source>
        <translation>L&amp;änge (°):</translation>
    </message>
    <message>
        <source>Latitude in degrees, north positive</source>
        <translation>Breite in Grad, Norden positiv</translation>
    </message>
    <message>
        <source>Longitude in degrees, east positive</source>
        <translation>Länge in Grad, Osten positiv</translation>
    </message>
    <message>
        <source>&amp;East (m):</source>
        <translation>&amp;Ost (m):</translation>
    </message>
    <message>
        <source>&amp;North (m):</source>
        <translation>&amp;Nord (m):</translation>
    </message>
    <message>
        <source>Metres east of the field&apos;s origin</source>
        <translation>Meter östlich des Feldursprungs</translation>
    </message>
    <message>
        <source>Metres north of the field&apos;s origin</source>
        <translation>Meter nördlich des Feldursprungs</translation>
    </message>
</context>
</TS>
