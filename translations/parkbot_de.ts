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
        <source>no heartbeat from robot %1 for 3 s</source>
        <translation>kein Heartbeat von Roboter %1 seit 3 s</translation>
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
        <source>e-stop latched (clear it to continue)</source>
        <translation>Not-Halt gesperrt (zum Fortfahren aufheben)</translation>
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
        <source>The robot cannot run this field: %1</source>
        <translation>Der Roboter kann dieses Feld nicht abfahren: %1</translation>
    </message>
    <message>
        <source>Demo: %1</source>
        <translation>Demo: %1</translation>
    </message>
    <message>
        <source>Demo running at %1x: you are in control (pause, e-stop, manual drive)</source>
        <translation>Demo läuft mit %1x: Sie haben die Kontrolle (Pause, Not-Halt, manuelles Fahren)</translation>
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
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>End the mission; the robot stops and disarms</source>
        <translation>Die Mission beenden; der Roboter hält an und wird entschärft</translation>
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
        <translation>Rechenzyklus (halten)</translation>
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
        <source>The last outcome of this command</source>
        <translation>Das letzte Ergebnis dieses Befehls</translation>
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
</context>
<context>
    <name>parkbot::ui::live::StatusPanel</name>
    <message>
        <source>GNSS fix: the robot drives its mission only with RTK fixed</source>
        <translation>GNSS-Fix: der Roboter fährt seine Mission nur mit RTK Fixed</translation>
    </message>
    <message>
        <source>Mission</source>
        <translation>Mission</translation>
    </message>
    <message>
        <source>The robot&apos;s mission state</source>
        <translation>Der Missionszustand des Roboters</translation>
    </message>
    <message>
        <source>Correction age</source>
        <translation>Korrekturalter</translation>
    </message>
    <message>
        <source>Age of the RTK corrections the robot uses</source>
        <translation>Alter der RTK-Korrekturen, die der Roboter verwendet</translation>
    </message>
    <message>
        <source>Satellites</source>
        <translation>Satelliten</translation>
    </message>
    <message>
        <source>Satellites used in the fix</source>
        <translation>Im Fix verwendete Satelliten</translation>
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
        <source>Fix: %1</source>
        <translation>Fix: %1</translation>
    </message>
    <message>
        <source> (armed)</source>
        <translation> (scharf)</translation>
    </message>
    <message>
        <source>not reported</source>
        <translation>nicht gemeldet</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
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
        <source>in %1 + out %2 = %3 of %4 KB/s</source>
        <translation>ein %1 + aus %2 = %3 von %4 KB/s</translation>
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
        <source>Count every important message as seen</source>
        <translation>Jede wichtige Meldung als gesehen zählen</translation>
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
    <message numerus="yes">
        <source>%n important message(s) not seen yet</source>
        <translation>
            <numerusform>%n wichtige Meldung noch nicht gesehen</numerusform>
            <numerusform>%n wichtige Meldungen noch nicht gesehen</numerusform>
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
        <source>Parameters</source>
        <translation>Parameter</translation>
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
        <source>Plan digest: the same field and parameters give the same digest on station and robot</source>
        <translation>Plan-Prüfsumme: dasselbe Feld und dieselben Parameter ergeben auf Station und Roboter dieselbe Prüfsumme</translation>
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
        <source>%1 m (cell + 2 × clearance)</source>
        <translation>%1 m (Zelle + 2 × Sicherheitsabstand)</translation>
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
</context>
<context>
    <name>parkbot::ui::planning::WarningsLayer</name>
    <message>
        <source>Plan warnings</source>
        <translation>Planwarnungen</translation>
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
