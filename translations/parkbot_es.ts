<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>DetectionOutcome</name>
    <message>
        <source>pending</source>
        <translation>pendiente</translation>
    </message>
    <message>
        <source>picked</source>
        <translation>recogido</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>fallado</translation>
    </message>
    <message>
        <source>false</source>
        <translation>falso</translation>
    </message>
</context>
<context>
    <name>FieldFiles</name>
    <message>
        <source>Field files (*.geojson *.json *.kml *.gml *.xml);;GeoJSON (*.geojson *.json);;KML (*.kml);;GML (*.gml *.xml);;OpenMower map (*.json);;All files (*)</source>
        <translation>Archivos de campo (*.geojson *.json *.kml *.gml *.xml);;GeoJSON (*.geojson *.json);;KML (*.kml);;GML (*.gml *.xml);;Mapa de OpenMower (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson);;KML (*.kml);;OpenMower map (*.json)</source>
        <translation>GeoJSON (*.geojson);;KML (*.kml);;Mapa de OpenMower (*.json)</translation>
    </message>
    <message>
        <source>Only field files can be dropped here.</source>
        <translation>Aquí solo se pueden soltar archivos de campo.</translation>
    </message>
    <message numerus="yes">
        <source>Drop one field file at a time (%n files dropped).</source>
        <translation>
            <numerusform>Suelte un solo archivo de campo cada vez (%n archivo soltado).</numerusform>
            <numerusform>Suelte un solo archivo de campo cada vez (%n archivos soltados).</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 is not a local file.</source>
        <translation>%1 no es un archivo local.</translation>
    </message>
    <message>
        <source>%1 is not a field file (GeoJSON, KML, GML or OpenMower map.json).</source>
        <translation>%1 no es un archivo de campo (GeoJSON, KML, GML o map.json de OpenMower).</translation>
    </message>
    <message>
        <source>%1: cannot open the file (%2).</source>
        <translation>%1: no se puede abrir el archivo (%2).</translation>
    </message>
    <message>
        <source>%1: the file is empty.</source>
        <translation>%1: el archivo está vacío.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The file gives local metres without an origin: placed around the map&apos;s origin (%1, %2).</source>
        <translation>El archivo da metros locales sin origen: se coloca alrededor del origen del mapa (%1, %2).</translation>
    </message>
    <message>
        <source>The coordinates are too large for degrees: read as local metres around the map&apos;s origin (%1, %2).</source>
        <translation>Las coordenadas son demasiado grandes para ser grados: se leen como metros locales alrededor del origen del mapa (%1, %2).</translation>
    </message>
    <message>
        <source>The file holds %1 fields; the first, &apos;%2&apos;, is opened.</source>
        <translation>El archivo contiene %1 campos; se abre el primero, &apos;%2&apos;.</translation>
    </message>
    <message>
        <source>The field has errors; it is opened as the file gives it so they can be fixed.</source>
        <translation>El campo tiene errores; se abre tal como lo da el archivo para poder corregirlos.</translation>
    </message>
    <message>
        <source>The file holds %1 boundaries; the first is opened.</source>
        <translation>El archivo contiene %1 límites; se abre el primero.</translation>
    </message>
    <message>
        <source>%1: GML is read only here; save as GeoJSON, KML or OpenMower map.json.</source>
        <translation>%1: GML aquí solo se lee; guárdelo como GeoJSON, KML o map.json de OpenMower.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>A: the trial being replayed. B: select another trial in the table, then compare.</source>
        <translation>A: el ensayo que se reproduce. B: seleccione otro ensayo en la tabla y luego compare.</translation>
    </message>
    <message>
        <source>Compare with the &amp;selected trial</source>
        <translation>Comparar con el ensayo &amp;seleccionado</translation>
    </message>
    <message>
        <source>Show the replayed trial (A) beside the trial selected in the table (B)</source>
        <translation>Mostrar el ensayo reproducido (A) junto al ensayo seleccionado en la tabla (B)</translation>
    </message>
    <message>
        <source>Open a trial first (double-click it in the table): it becomes A.</source>
        <translation>Abra primero un ensayo (haga doble clic en él en la tabla): pasa a ser A.</translation>
    </message>
    <message>
        <source>Select a different trial in the table: it becomes B.</source>
        <translation>Seleccione otro ensayo en la tabla: pasa a ser B.</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Gráficos</translation>
    </message>
    <message>
        <source>Detections</source>
        <translation>Detecciones</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>Cifras</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Comparar</translation>
    </message>
    <message>
        <source>free space unknown</source>
        <translation>espacio libre desconocido</translation>
    </message>
    <message>
        <source>%1 GB free</source>
        <translation>%1 GB libres</translation>
    </message>
    <message>
        <source>%1 MB free</source>
        <translation>%1 MB libres</translation>
    </message>
</context>
<context>
    <name>TimelineEvents</name>
    <message>
        <source>command</source>
        <translation>orden</translation>
    </message>
    <message>
        <source>state change</source>
        <translation>cambio de estado</translation>
    </message>
    <message>
        <source>detection</source>
        <translation>detección</translation>
    </message>
    <message>
        <source>pickup</source>
        <translation>recogida</translation>
    </message>
    <message>
        <source>link drop</source>
        <translation>caída del enlace</translation>
    </message>
    <message>
        <source>geofence hold</source>
        <translation>espera por geovalla</translation>
    </message>
    <message>
        <source>message</source>
        <translation>mensaje</translation>
    </message>
    <message>
        <source>Command %1 (%2)</source>
        <translation>Orden %1 (%2)</translation>
    </message>
    <message>
        <source>: acknowledged, result %1, %2 s</source>
        <translation>: confirmada, resultado %1, %2 s</translation>
    </message>
    <message numerus="yes">
        <source>: no acknowledgement after %n resends</source>
        <translation>
            <numerusform>: sin confirmación tras %n reenvío</numerusform>
            <numerusform>: sin confirmación tras %n reenvíos</numerusform>
        </translation>
    </message>
    <message>
        <source>Detection %1, p(trash) %2</source>
        <translation>Detección %1, p(basura) %2</translation>
    </message>
    <message>
        <source>Pickup of detection %1: %2</source>
        <translation>Recogida de la detección %1: %2</translation>
    </message>
    <message>
        <source>No telemetry for %1 s</source>
        <translation>Sin telemetría durante %1 s</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station</name>
    <message>
        <source>Not connected</source>
        <translation>No conectado</translation>
    </message>
    <message>
        <source>Not ready</source>
        <translation>No preparado</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Preparado</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>En marcha</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>En pausa</translation>
    </message>
    <message>
        <source>Link lost</source>
        <translation>Enlace perdido</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Terminado</translation>
    </message>
    <message>
        <source>no link open</source>
        <translation>ningún enlace abierto</translation>
    </message>
    <message>
        <source>waiting for a robot&apos;s heartbeat</source>
        <translation>esperando el latido (heartbeat) de un robot</translation>
    </message>
    <message>
        <source>picking up</source>
        <translation>recogiendo</translation>
    </message>
    <message>
        <source>holding: a failsafe stopped the robot (see messages)</source>
        <translation>en espera: una protección (failsafe) detuvo el robot (véanse los mensajes)</translation>
    </message>
    <message>
        <source>no RTK fix (RTK float)</source>
        <translation>sin fix RTK (RTK float)</translation>
    </message>
    <message>
        <source>no RTK fix (DGPS)</source>
        <translation>sin fix RTK (DGPS)</translation>
    </message>
    <message>
        <source>no RTK fix (no GNSS report yet)</source>
        <translation>sin fix RTK (aún sin informe GNSS)</translation>
    </message>
    <message>
        <source>no RTK fix</source>
        <translation>sin fix RTK</translation>
    </message>
    <message>
        <source>no field</source>
        <translation>sin campo</translation>
    </message>
    <message>
        <source>field not uploaded</source>
        <translation>campo no subido</translation>
    </message>
    <message>
        <source>plan digests differ</source>
        <translation>los resúmenes (digest) del plan difieren</translation>
    </message>
    <message>
        <source>battery low (%1 %)</source>
        <translation>batería baja (%1 %)</translation>
    </message>
    <message>
        <source>holding: %1</source>
        <translation>en espera: %1</translation>
    </message>
    <message>
        <source>E-stop latched</source>
        <translation>Parada de emergencia activa</translation>
    </message>
    <message>
        <source>hold Clear e-stop to continue</source>
        <translation>mantenga «Desactivar parada de emergencia» para continuar</translation>
    </message>
    <message>
        <source>E-stop not delivered</source>
        <translation>Parada de emergencia no entregada</translation>
    </message>
    <message>
        <source>sent again until the robot answers</source>
        <translation>se reenvía hasta que el robot responda</translation>
    </message>
    <message>
        <source>no heartbeat from robot %1 for %2 s</source>
        <translation>sin heartbeat del robot %1 desde hace %2 s</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::BoundaryRecorder</name>
    <message>
        <source>nothing is being recorded: press Start first</source>
        <translation>no se está grabando nada: pulse Iniciar primero</translation>
    </message>
    <message>
        <source>a ring needs at least 3 points, %1 recorded</source>
        <translation>un anillo necesita al menos 3 puntos, %1 grabados</translation>
    </message>
    <message>
        <source>the %1 points lie on a line and enclose no area: drive around the area</source>
        <translation>los %1 puntos están en una línea y no encierran ninguna área: rodee el área conduciendo</translation>
    </message>
    <message>
        <source>%1 points, %2 m</source>
        <translation>%1 puntos, %2 m</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>Sin grabar</translation>
    </message>
    <message>
        <source>Paused by the operator: %1</source>
        <translation>En pausa por el operador: %1</translation>
    </message>
    <message>
        <source>Ring closed: %1</source>
        <translation>Anillo cerrado: %1</translation>
    </message>
    <message>
        <source>Paused: the fix is %1, recording needs %2: %3</source>
        <translation>En pausa: el fix es %1, la grabación necesita %2: %3</translation>
    </message>
    <message>
        <source>Recording (a point every %1 m): %2</source>
        <translation>Grabando (un punto cada %1 m): %2</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::CaptureController</name>
    <message>
        <source>the robot changed before it answered</source>
        <translation>el robot cambió antes de responder</translation>
    </message>
    <message>
        <source>no robot to capture with</source>
        <translation>no hay robot con el que capturar</translation>
    </message>
    <message>
        <source>capture label: %1</source>
        <translation>etiqueta de captura: %1</translation>
    </message>
    <message>
        <source>capture: 1 in %1 frames</source>
        <translation>captura: 1 de cada %1 fotogramas</translation>
    </message>
    <message>
        <source>capture is not enabled on this robot (start parkbot-onboard with --capture-dir DIR)</source>
        <translation>la captura no está activada en este robot (inicie parkbot-onboard con --capture-dir DIR)</translation>
    </message>
    <message>
        <source>capture standing still: 1 frame in %1 s</source>
        <translation>captura parado: 1 fotograma cada %1 s</translation>
    </message>
    <message>
        <source>capture standing still: every frame</source>
        <translation>captura parado: todos los fotogramas</translation>
    </message>
    <message>
        <source>the robot did not report CAP_STILL_S (%1)</source>
        <translation>el robot no informó CAP_STILL_S (%1)</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::ConnectionManager</name>
    <message>
        <source>Cannot connect to %1: %2</source>
        <translation>No se puede conectar a %1: %2</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::DemoController</name>
    <message>
        <source>no field</source>
        <translation>sin campo</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>cannot plan %1: %2</source>
        <translation>no se puede planificar %1: %2</translation>
    </message>
    <message>
        <source>cannot listen on loopback port %1</source>
        <translation>no se puede escuchar en el puerto local (loopback) %1</translation>
    </message>
    <message>
        <source>robot %1 found, uploading the field</source>
        <translation>robot %1 encontrado, subiendo el campo</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 falló: %2</translation>
    </message>
    <message>
        <source>demo running at %1x: the operator is in control</source>
        <translation>demo en marcha a %1x: el operador tiene el control</translation>
    </message>
    <message>
        <source>started %1</source>
        <translation>iniciado %1</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::OnboardProcess</name>
    <message>
        <source>cannot start %1: %2</source>
        <translation>no se puede iniciar %1: %2</translation>
    </message>
    <message>
        <source>parkbot-onboard crashed (%1)</source>
        <translation>parkbot-onboard se bloqueó (%1)</translation>
    </message>
    <message>
        <source>parkbot-onboard exited with code %1</source>
        <translation>parkbot-onboard terminó con el código %1</translation>
    </message>
</context>
<context>
    <name>parkbot::comms::station::RunController</name>
    <message>
        <source>sent</source>
        <translation>enviado</translation>
    </message>
    <message>
        <source>no answer yet, resent</source>
        <translation>aún sin respuesta, reenviado</translation>
    </message>
    <message>
        <source>Cannot plan %1: %2</source>
        <translation>No se puede planificar %1: %2</translation>
    </message>
    <message>
        <source>no robot connected</source>
        <translation>ningún robot conectado</translation>
    </message>
    <message>
        <source>no field loaded</source>
        <translation>ningún campo cargado</translation>
    </message>
    <message>
        <source>plan digests agree: %1</source>
        <translation>los resúmenes (digest) del plan coinciden: %1</translation>
    </message>
    <message>
        <source>Upload failed: %1</source>
        <translation>Fallo al subir: %1</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>aceptado</translation>
    </message>
    <message>
        <source>The trial could not be recorded: %1</source>
        <translation>No se pudo registrar el ensayo: %1</translation>
    </message>
    <message>
        <source>refused by the robot (%1)</source>
        <translation>rechazado por el robot (%1)</translation>
    </message>
    <message>
        <source>no answer after %1 attempts</source>
        <translation>sin respuesta tras %1 intentos</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>The end of trial %1 could not be recorded: %2</source>
        <translation>No se pudo registrar el final del ensayo %1: %2</translation>
    </message>
    <message>
        <source>in progress, %1 %</source>
        <translation>en curso, %1 %</translation>
    </message>
    <message>
        <source>not started: replaced by a new upload</source>
        <translation>no iniciada: sustituida por una nueva subida</translation>
    </message>
    <message>
        <source>upload failed: %1</source>
        <translation>fallo al subir: %1</translation>
    </message>
    <message>
        <source>cycle done, an item in the bin</source>
        <translation>ciclo terminado, un objeto en el contenedor</translation>
    </message>
    <message>
        <source>cycle done, nothing picked</source>
        <translation>ciclo terminado, nada recogido</translation>
    </message>
    <message>
        <source>brush on</source>
        <translation>cepillo encendido</translation>
    </message>
    <message>
        <source>brush off</source>
        <translation>cepillo apagado</translation>
    </message>
    <message>
        <source>NOT DELIVERED (%1): sent again as soon as the robot is heard</source>
        <translation>NO ENTREGADA (%1): se reenvía en cuanto se oiga al robot</translation>
    </message>
    <message>
        <source>E-stop NOT delivered: %1. The station sends it again as soon as the robot is heard.</source>
        <translation>Parada de emergencia NO entregada: %1. La estación la reenvía en cuanto se oiga al robot.</translation>
    </message>
    <message>
        <source>refused by the robot: %1</source>
        <translation>rechazado por el robot: %1</translation>
    </message>
    <message>
        <source>the robot now reports plan %1, not the uploaded %2 (it restarted, or another station uploaded): upload the field again</source>
        <translation>el robot informa ahora del plan %1, no del %2 subido (se reinició u otra estación subió uno): suba el campo de nuevo</translation>
    </message>
    <message>
        <source>Plan no longer on the robot: %1</source>
        <translation>El plan ya no está en el robot: %1</translation>
    </message>
    <message>
        <source>the field cannot be planned: %1</source>
        <translation>el campo no se puede planificar: %1</translation>
    </message>
    <message>
        <source>planning the field first</source>
        <translation>planificando primero el campo</translation>
    </message>
    <message>
        <source>the robot changed before the field was planned</source>
        <translation>el robot cambió antes de planificarse el campo</translation>
    </message>
    <message>
        <source>the field to upload was replaced before it was planned</source>
        <translation>el campo a subir se sustituyó antes de planificarse</translation>
    </message>
    <message>
        <source>the field changed during the upload: upload it again</source>
        <translation>el campo cambió durante la subida: súbalo de nuevo</translation>
    </message>
    <message>
        <source>not started: the field changed during the upload</source>
        <translation>no iniciada: el campo cambió durante la subida</translation>
    </message>
</context>
<context>
    <name>parkbot::station::Station</name>
    <message>
        <source>Field check</source>
        <translation>Comprobación del campo</translation>
    </message>
    <message>
        <source>Planning</source>
        <translation>Planificación</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Mensajes</translation>
    </message>
    <message numerus="yes">
        <source>Messages (%n unseen)</source>
        <translation>
            <numerusform>Mensajes (%n sin ver)</numerusform>
            <numerusform>Mensajes (%n sin ver)</numerusform>
        </translation>
    </message>
    <message>
        <source>Area %1, perimeter %2</source>
        <translation>Área %1, perímetro %2</translation>
    </message>
    <message>
        <source>Planning failed: %1</source>
        <translation>Fallo de planificación: %1</translation>
    </message>
    <message>
        <source>&amp;Save field as...</source>
        <translation>&amp;Guardar campo como...</translation>
    </message>
    <message>
        <source>Write the field as GeoJSON, KML or OpenMower map.json</source>
        <translation>Escribir el campo como GeoJSON, KML o map.json de OpenMower</translation>
    </message>
    <message>
        <source>Field &amp;library...</source>
        <translation>&amp;Biblioteca de campos...</translation>
    </message>
    <message>
        <source>Fields saved in the station&apos;s records, with every version</source>
        <translation>Campos guardados en los registros de la estación, con todas sus versiones</translation>
    </message>
    <message>
        <source>Export plan as &amp;GeoJSON...</source>
        <translation>Exportar plan como G&amp;eoJSON...</translation>
    </message>
    <message>
        <source>Export plan as &amp;QGroundControl mission...</source>
        <translation>Exportar plan como misión de &amp;QGroundControl...</translation>
    </message>
    <message>
        <source>A .plan waypoint mission with the field as geofence, for generic MAVLink rovers</source>
        <translation>Una misión de puntos de ruta .plan con el campo como geovalla, para rovers MAVLink genéricos</translation>
    </message>
    <message>
        <source>Fie&amp;ld</source>
        <translation>&amp;Campo</translation>
    </message>
    <message>
        <source>&amp;Fit to field</source>
        <translation>&amp;Ajustar al campo</translation>
    </message>
    <message>
        <source>No field: open one or draw its boundary.</source>
        <translation>Sin campo: abra uno o dibuje su límite.</translation>
    </message>
    <message>
        <source>The field has problems: %1</source>
        <translation>El campo tiene problemas: %1</translation>
    </message>
    <message>
        <source>The field is not complete yet.</source>
        <translation>El campo aún no está completo.</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Abierto %1</translation>
    </message>
    <message>
        <source>Map background not changed: %1</source>
        <translation>Fondo del mapa sin cambiar: %1</translation>
    </message>
    <message>
        <source>Map background: %1</source>
        <translation>Fondo del mapa: %1</translation>
    </message>
    <message>
        <source>Records database unavailable, trials will not be recorded: %1</source>
        <translation>Base de datos de registros no disponible, los ensayos no se registrarán: %1</translation>
    </message>
    <message>
        <source>The field library needs the records database, which could not be opened.</source>
        <translation>La biblioteca de campos necesita la base de datos de registros, que no se pudo abrir.</translation>
    </message>
    <message>
        <source>Field saved in the library as version %1</source>
        <translation>Campo guardado en la biblioteca como versión %1</translation>
    </message>
    <message>
        <source>Only a field without errors can be saved: see the field check.</source>
        <translation>Solo se puede guardar un campo sin errores: véase la comprobación del campo.</translation>
    </message>
    <message>
        <source>Save field</source>
        <translation>Guardar campo</translation>
    </message>
    <message>
        <source>%1: choose a .geojson, .kml or .json (OpenMower) file name</source>
        <translation>%1: elija un nombre de archivo .geojson, .kml o .json (OpenMower)</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <source>There is no plan to export yet: plan the field first.</source>
        <translation>Aún no hay ningún plan que exportar: planifique el campo primero.</translation>
    </message>
    <message>
        <source>Export QGroundControl mission</source>
        <translation>Exportar misión de QGroundControl</translation>
    </message>
    <message>
        <source>Export plan</source>
        <translation>Exportar plan</translation>
    </message>
    <message>
        <source>QGroundControl plan (*.plan)</source>
        <translation>Plan de QGroundControl (*.plan)</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson)</source>
        <translation>GeoJSON (*.geojson)</translation>
    </message>
    <message>
        <source>Plan exported to %1</source>
        <translation>Plan exportado a %1</translation>
    </message>
    <message>
        <source>Plan not exported: %1</source>
        <translation>Plan no exportado: %1</translation>
    </message>
    <message>
        <source>Recorded boundary</source>
        <translation>Límite grabado</translation>
    </message>
    <message>
        <source>a boundary recorded by driving</source>
        <translation>un límite grabado conduciendo</translation>
    </message>
    <message numerus="yes">
        <source>The recorded boundary (%n points) is open in the field editor: check it and save it</source>
        <translation>
            <numerusform>El límite grabado (%n punto) está abierto en el editor de campos: revíselo y guárdelo</numerusform>
            <numerusform>El límite grabado (%n puntos) está abierto en el editor de campos: revíselo y guárdelo</numerusform>
        </translation>
    </message>
    <message>
        <source>Could not open the field %1</source>
        <translation>No se pudo abrir el campo %1</translation>
    </message>
    <message>
        <source>Could not open the link %1</source>
        <translation>No se pudo abrir el enlace %1</translation>
    </message>
    <message>
        <source>Opened %1: it has problems (Field check lists them); it cannot be planned</source>
        <translation>Abierto %1: tiene problemas (la comprobación del campo los lista); no se puede planificar</translation>
    </message>
    <message>
        <source>&amp;Reset panel layout</source>
        <translation>&amp;Restablecer paneles</translation>
    </message>
    <message>
        <source>Every panel back, docked where it was at the first start</source>
        <translation>Todos los paneles de vuelta, acoplados como en el primer inicio</translation>
    </message>
    <message>
        <source>A run is under way. Closing the station tells the robot to abort it and ends the trial. Close anyway?</source>
        <translation>Hay una ejecución en curso. Cerrar la estación ordena al robot abortarla y termina el ensayo. ¿Cerrar de todos modos?</translation>
    </message>
    <message>
        <source>Run under way</source>
        <translation>Ejecución en curso</translation>
    </message>
    <message>
        <source>Quit and throw away the unsaved changes of the field?</source>
        <translation>¿Salir y descartar los cambios no guardados del campo?</translation>
    </message>
    <message>
        <source>%1 exists. Replace it?</source>
        <translation>%1 ya existe. ¿Reemplazarlo?</translation>
    </message>
    <message>
        <source>Area undefined (a ring crosses itself), perimeter %1</source>
        <translation>Área indefinida (un anillo se cruza a sí mismo), perímetro %1</translation>
    </message>
    <message>
        <source>Could not open the field %1: %2</source>
        <translation>No se pudo abrir el campo %1: %2</translation>
    </message>
</context>
<context>
    <name>parkbot::station::StationLive</name>
    <message>
        <source>Link open: %1</source>
        <translation>Enlace abierto: %1</translation>
    </message>
    <message>
        <source>Robot %1 is the active robot</source>
        <translation>El robot %1 es el robot activo</translation>
    </message>
    <message>
        <source>Recording stopped (supervision goes on): %1</source>
        <translation>Grabación detenida (la supervisión continúa): %1</translation>
    </message>
    <message>
        <source>Readiness and e-stop</source>
        <translation>Preparación y parada de emergencia</translation>
    </message>
    <message>
        <source>E-STOP  (F1)</source>
        <translation>E-STOP  (F1)</translation>
    </message>
    <message>
        <source>Stops the robot at once, without asking; latched until cleared in Commands</source>
        <translation>Detiene el robot de inmediato, sin preguntar; enclavada hasta desactivarla en Órdenes</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Conexión</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Commands</source>
        <translation>Órdenes</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>RTK corrections</source>
        <translation>Correcciones RTK</translation>
    </message>
    <message>
        <source>Record boundary</source>
        <translation>Grabar límite</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>&amp;Manual drive (arrow keys)</source>
        <translation>Conducción &amp;manual (teclas de flecha)</translation>
    </message>
    <message>
        <source>Arrow keys drive the armed or paused robot; it stops when a key is released or the window loses focus</source>
        <translation>Las teclas de flecha conducen el robot armado o en pausa; se detiene al soltar una tecla o cuando la ventana pierde el foco</translation>
    </message>
    <message>
        <source>&amp;Centre on robot</source>
        <translation>&amp;Centrar en el robot</translation>
    </message>
    <message>
        <source>&amp;E-stop (F1)</source>
        <translation>Parada de &amp;emergencia (F1)</translation>
    </message>
    <message>
        <source>Link &amp;signing key...</source>
        <translation>C&amp;lave de firma del enlace...</translation>
    </message>
    <message>
        <source>the signing setting</source>
        <translation>la configuración de firma</translation>
    </message>
    <message>
        <source>The link is not signed</source>
        <translation>El enlace no está firmado</translation>
    </message>
    <message>
        <source>The link is signed with the chosen key</source>
        <translation>El enlace está firmado con la clave elegida</translation>
    </message>
    <message>
        <source>Trial %1 had ended abruptly: it is listed as interrupted</source>
        <translation>El ensayo %1 terminó de forma abrupta: figura como interrumpido</translation>
    </message>
    <message>
        <source>Link lost: no frame from the robot for %1 s</source>
        <translation>Enlace perdido: ninguna trama del robot durante %1 s</translation>
    </message>
    <message>
        <source>Link regained</source>
        <translation>Enlace recuperado</translation>
    </message>
    <message>
        <source>Detection %1: p(trash) %2</source>
        <translation>Detección %1: p(basura) %2</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>en espera</translation>
    </message>
    <message>
        <source>Demo: %1</source>
        <translation>Demo: %1</translation>
    </message>
    <message>
        <source>Demo running at %1x: you are in control (pause, e-stop, manual drive)</source>
        <translation>Demo en marcha a %1x: usted tiene el control (pausa, parada de emergencia, conducción manual)</translation>
    </message>
    <message>
        <source>station closed</source>
        <translation>estación cerrada</translation>
    </message>
    <message>
        <source>Dataset capture</source>
        <translation>Captura de datos</translation>
    </message>
    <message>
        <source>Capture: %1</source>
        <translation>Captura: %1</translation>
    </message>
    <message>
        <source>The robot&apos;s rule &quot;%1&quot; cannot be shown: %2</source>
        <translation>La regla del robot «%1» no se puede mostrar: %2</translation>
    </message>
    <message>
        <source>The simulated robot has stopped: %1. Start the demo again to get a robot.</source>
        <translation>El robot simulado se ha detenido: %1. Inicie la demo de nuevo para tener un robot.</translation>
    </message>
    <message>
        <source>Operator: %1 sent</source>
        <translation>Operador: %1 enviado</translation>
    </message>
    <message>
        <source>RTK corrections: %1</source>
        <translation>Correcciones RTK: %1</translation>
    </message>
    <message>
        <source>The planner&apos;s parameters changed after the upload: upload the field again.</source>
        <translation>Los parámetros del planificador cambiaron tras la carga: vuelva a cargar el campo.</translation>
    </message>
    <message>
        <source>The field changed after the upload: upload it again.</source>
        <translation>El campo cambió tras la carga: vuelva a cargarlo.</translation>
    </message>
    <message>
        <source>The robot cannot plan this field with these parameters: %1</source>
        <translation>El robot no puede planificar este campo con estos parámetros: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::station::StationReview</name>
    <message>
        <source>&amp;Review trials...</source>
        <translation>&amp;Revisar ensayos...</translation>
    </message>
    <message>
        <source>Replay, compare, annotate and export the trials recorded in the station&apos;s database</source>
        <translation>Reproducir, comparar, anotar y exportar los ensayos registrados en la base de datos de la estación</translation>
    </message>
    <message>
        <source>Review trials</source>
        <translation>Revisar ensayos</translation>
    </message>
    <message>
        <source>The records database %1 could not be opened for review: %2</source>
        <translation>No se pudo abrir la base de datos de registros %1 para la revisión: %2</translation>
    </message>
    <message>
        <source>The trials could not be listed: %1</source>
        <translation>No se pudieron listar los ensayos: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::AboutDialog</name>
    <message>
        <source>About Parkbot</source>
        <translation>Acerca de Parkbot</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Parkbot Station %1&lt;/h3&gt;&lt;p&gt;Ground station for an autonomous litter-picking robot for park lawns.&lt;/p&gt;&lt;p&gt;Autonomy core %2, Qt %3.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Estación Parkbot %1&lt;/h3&gt;&lt;p&gt;Estación de tierra para un robot autónomo que recoge basura del césped de los parques.&lt;/p&gt;&lt;p&gt;Núcleo de autonomía %2, Qt %3.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::MainWindow</name>
    <message>
        <source>Parkbot Station</source>
        <translation>Estación Parkbot</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About Parkbot</source>
        <translation>&amp;Acerca de Parkbot</translation>
    </message>
    <message>
        <source>No robot connected</source>
        <translation>Ningún robot conectado</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>Capas</translation>
    </message>
    <message>
        <source>Scale %1 px/m</source>
        <translation>Escala %1 px/m</translation>
    </message>
    <message>
        <source>&amp;Open field...</source>
        <translation>&amp;Abrir campo...</translation>
    </message>
    <message>
        <source>Open field</source>
        <translation>Abrir campo</translation>
    </message>
    <message>
        <source>Open or import a field file (GeoJSON, KML, GML, OpenMower map.json)</source>
        <translation>Abrir o importar un archivo de campo (GeoJSON, KML, GML, map.json de OpenMower)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <source>Map &amp;background...</source>
        <translation>&amp;Fondo del mapa...</translation>
    </message>
    <message>
        <source>An MBTiles file, a georeferenced image with its world file, or an XYZ tile URL</source>
        <translation>Un archivo MBTiles, una imagen georreferenciada con su archivo de georreferencia (world file) o una URL de teselas XYZ</translation>
    </message>
    <message>
        <source>&amp;Units</source>
        <translation>&amp;Unidades</translation>
    </message>
    <message>
        <source>Decimal degrees</source>
        <translation>Grados decimales</translation>
    </message>
    <message>
        <source>Degrees, minutes, seconds</source>
        <translation>Grados, minutos, segundos</translation>
    </message>
    <message>
        <source>Metric (m, ha)</source>
        <translation>Métrico (m, ha)</translation>
    </message>
    <message>
        <source>Imperial (ft, acres)</source>
        <translation>Imperial (ft, acres)</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>Map background</source>
        <translation>Fondo del mapa</translation>
    </message>
    <message>
        <source>An MBTiles file, a georeferenced image (PNG/JPEG/TIFF with its world file beside it)
or an XYZ tile URL such as https://tile.example.org/{z}/{x}/{y}.png.
Empty: the plain grid.</source>
        <translation>Un archivo MBTiles, una imagen georreferenciada (PNG/JPEG/TIFF con su world file al lado)
o una URL de teselas XYZ como https://tile.example.org/{z}/{x}/{y}.png.
Vacío: la cuadrícula simple.</translation>
    </message>
    <message>
        <source>%1   E %2  N %3</source>
        <translation>%1   E %2  N %3</translation>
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
        <translation>E</translation>
    </message>
    <message>
        <source>W</source>
        <translation>O</translation>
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
        <translation>Apagado</translation>
    </message>
    <message>
        <source>Trash</source>
        <translation>Basura</translation>
    </message>
    <message>
        <source>No trash</source>
        <translation>Sin basura</translation>
    </message>
    <message>
        <source>Stop saving frames</source>
        <translation>Dejar de guardar fotogramas</translation>
    </message>
    <message>
        <source>Save the camera&apos;s frames as trash: drive over litter laid out on the lawn</source>
        <translation>Guardar los fotogramas de la cámara como basura: pasar sobre basura colocada en el césped</translation>
    </message>
    <message>
        <source>Save the camera&apos;s frames as no-trash: drive over clean lawn, shade included</source>
        <translation>Guardar los fotogramas de la cámara como sin basura: pasar sobre césped limpio, sombra incluida</translation>
    </message>
    <message>
        <source>Save 1 frame in</source>
        <translation>Guardar 1 fotograma de cada</translation>
    </message>
    <message>
        <source> camera frames</source>
        <translation> fotogramas de cámara</translation>
    </message>
    <message>
        <source>Consecutive frames are nearly the same picture: saving every 4th at 20 frames/s keeps 5 a second</source>
        <translation>Los fotogramas consecutivos son casi la misma imagen: guardar uno de cada 4 a 20 fotogramas/s deja 5 por segundo</translation>
    </message>
    <message>
        <source>Robot: %1</source>
        <translation>Robot: %1</translation>
    </message>
    <message>
        <source>CAPTURING as %1</source>
        <translation>CAPTURANDO como %1</translation>
    </message>
    <message>
        <source>TRASH</source>
        <translation>BASURA</translation>
    </message>
    <message>
        <source>NO TRASH</source>
        <translation>SIN BASURA</translation>
    </message>
    <message>
        <source>Ready: not capturing</source>
        <translation>Preparado: sin capturar</translation>
    </message>
    <message>
        <source>STOPPED by an error</source>
        <translation>DETENIDO por un error</translation>
    </message>
    <message>
        <source>Not enabled on this robot</source>
        <translation>No activado en este robot</translation>
    </message>
    <message>
        <source>No capture status from a robot</source>
        <translation>Ningún estado de captura de un robot</translation>
    </message>
    <message>
        <source>Start parkbot-onboard with --capture-dir DIR to capture</source>
        <translation>Inicie parkbot-onboard con --capture-dir DIR para capturar</translation>
    </message>
    <message>
        <source>Trash: %1 frames · No trash: %2 frames
Dropped: %3 · %4</source>
        <translation>Basura: %1 fotogramas · Sin basura: %2 fotogramas
Descartados: %3 · %4</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation>Falló: %1</translation>
    </message>
    <message>
        <source>STATUS UNKNOWN (robot not heard): last seen CAPTURING as %1; it may still be capturing</source>
        <translation>ESTADO DESCONOCIDO (no se oye al robot): visto por última vez CAPTURANDO como %1; puede que siga capturando</translation>
    </message>
    <message>
        <source>Last known: Trash %1 frames · No trash %2 frames</source>
        <translation>Último conocido: Basura %1 imágenes · Sin basura %2 imágenes</translation>
    </message>
    <message>
        <source>Standing still</source>
        <translation>Parado</translation>
    </message>
    <message>
        <source>1 frame in </source>
        <translation>1 fotograma cada </translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>every frame</source>
        <translation>todos los fotogramas</translation>
    </message>
    <message>
        <source>While the robot stands still its frames are copies of one picture: keep one in this many seconds until it moves 5 cm or turns 5° (lowest: every frame)</source>
        <translation>Con el robot parado sus fotogramas son copias de una sola imagen: guardar uno cada tantos segundos hasta que avance 5 cm o gire 5° (mínimo: todos los fotogramas)</translation>
    </message>
    <message>
        <source>Standing still: %1; older robot software has none and saves every frame it is set to</source>
        <translation>Parado: %1; el software antiguo del robot no lo tiene y guarda cada fotograma que se le indica</translation>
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
        <translation>Parada de emergencia: el robot se detiene de inmediato y permanece detenido hasta que se desactive la parada de emergencia. F1 funciona desde cualquier panel.</translation>
    </message>
    <message>
        <source>⚠ E-STOP LATCHED — hold “Clear e-stop” to release</source>
        <translation>⚠ E-STOP ENCLAVADO — mantenga pulsado «Desactivar parada de emergencia» para liberarlo</translation>
    </message>
    <message>
        <source>Upload field</source>
        <translation>Subir campo</translation>
    </message>
    <message>
        <source>Send the planner parameters and the field, and check the robot&apos;s plan digest</source>
        <translation>Enviar los parámetros del planificador y el campo, y comprobar el resumen (digest) del plan del robot</translation>
    </message>
    <message>
        <source>Arm (hold)</source>
        <translation>Armar (mantener)</translation>
    </message>
    <message>
        <source>Arm the robot: press and hold 1 s</source>
        <translation>Armar el robot: mantenga pulsado 1 s</translation>
    </message>
    <message>
        <source>Start (hold)</source>
        <translation>Iniciar (mantener)</translation>
    </message>
    <message>
        <source>Start the mission: press and hold 1 s</source>
        <translation>Iniciar la misión: mantenga pulsado 1 s</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <source>Stop where it is; resume later</source>
        <translation>Detenerse donde está; reanudar más tarde</translation>
    </message>
    <message>
        <source>Resume (hold)</source>
        <translation>Reanudar (mantener)</translation>
    </message>
    <message>
        <source>Continue the mission: press and hold 1 s</source>
        <translation>Continuar la misión: mantenga pulsado 1 s</translation>
    </message>
    <message>
        <source>Clear e-stop (hold)</source>
        <translation>Liberar parada (mantener)</translation>
    </message>
    <message>
        <source>Release a latched e-stop (the robot goes to idle): press and hold 1 s</source>
        <translation>Liberar una parada de emergencia enclavada (el robot pasa a reposo): mantenga pulsado 1 s</translation>
    </message>
    <message>
        <source>Rake cycle (hold)</source>
        <translation>Rastrillar (mantener)</translation>
    </message>
    <message>
        <source>Run one pickup cycle: press and hold 1 s</source>
        <translation>Ejecutar un ciclo de recogida: mantenga pulsado 1 s</translation>
    </message>
    <message>
        <source>Brush on/off (hold)</source>
        <translation>Cepillo on/off (mantener)</translation>
    </message>
    <message>
        <source>Switch the brush: press and hold 1 s</source>
        <translation>Conmutar el cepillo: mantenga pulsado 1 s</translation>
    </message>
    <message>
        <source>… pending, attempt %1: %2</source>
        <translation>… pendiente, intento %1: %2</translation>
    </message>
    <message>
        <source>… pending: %1</source>
        <translation>… pendiente: %1</translation>
    </message>
    <message>
        <source>✔ acknowledged in %1 ms%2: %3</source>
        <translation>✔ confirmado en %1 ms%2: %3</translation>
    </message>
    <message>
        <source> after %1 attempts</source>
        <translation> tras %1 intentos</translation>
    </message>
    <message>
        <source>✖ failed: %1</source>
        <translation>✖ falló: %1</translation>
    </message>
    <message>
        <source>Abort (hold)</source>
        <translation>Abortar (mantener)</translation>
    </message>
    <message>
        <source>End the mission; the robot stops and disarms: press and hold 1 s</source>
        <translation>Terminar la misión; el robot se detiene y se desarma: mantenga pulsado 1 s</translation>
    </message>
    <message>
        <source>E-stop</source>
        <translation>Parada de emergencia</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Armar</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Iniciar</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abortar</translation>
    </message>
    <message>
        <source>Clear e-stop</source>
        <translation>Liberar parada</translation>
    </message>
    <message>
        <source>Rake cycle</source>
        <translation>Ciclo de rastrillo</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Cepillo</translation>
    </message>
    <message>
        <source>No command sent yet.</source>
        <translation>Aún no se ha enviado ninguna orden.</translation>
    </message>
    <message>
        <source>The answers to the last two commands, newest first; each button&apos;s tooltip has its own</source>
        <translation>Las respuestas a las dos últimas órdenes, la más reciente primero; cada botón tiene la suya en su descripción emergente</translation>
    </message>
    <message>
        <source>Last: %1</source>
        <translation>Último: %1</translation>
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
        <translation>Conectar</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>No conectado</translation>
    </message>
    <message>
        <source>Link URL forms:
udp://:14550  listen on UDP port 14550
udp://HOST:PORT  send to a robot
tcp://HOST:PORT  TCP client;  tcp://:PORT  TCP server
serial:///dev/ttyUSB0?baud=57600  telemetry radio</source>
        <translation>Formas de URL del enlace:
udp://:14550  escuchar en el puerto UDP 14550
udp://HOST:PUERTO  enviar a un robot
tcp://HOST:PUERTO  cliente TCP;  tcp://:PUERTO  servidor TCP
serial:///dev/ttyUSB0?baud=57600  radio de telemetría</translation>
    </message>
    <message>
        <source>Open or close the link</source>
        <translation>Abrir o cerrar el enlace</translation>
    </message>
    <message>
        <source>Robots heard on this link by system id; commands go to the selected one</source>
        <translation>Robots oídos en este enlace por id de sistema; las órdenes van al seleccionado</translation>
    </message>
    <message>
        <source>&amp;Link:</source>
        <translation>&amp;Enlace:</translation>
    </message>
    <message>
        <source>&amp;Robots:</source>
        <translation>&amp;Robots:</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>Listening on %1: waiting for a robot&apos;s heartbeat</source>
        <translation>Escuchando en %1: esperando el latido (heartbeat) de un robot</translation>
    </message>
    <message>
        <source>Connected to robot %1 on %2</source>
        <translation>Conectado al robot %1 en %2</translation>
    </message>
    <message>
        <source>▶ Robot %1 (active)</source>
        <translation>▶ Robot %1 (activo)</translation>
    </message>
    <message>
        <source>Robot %1</source>
        <translation>Robot %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::HoldButton</name>
    <message>
        <source>Press and hold for %1 s to confirm</source>
        <translation>Mantenga pulsado %1 s para confirmar</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::ReadinessBar</name>
    <message>
        <source>Whether the robot may be started, and what stops it</source>
        <translation>Si el robot puede iniciarse y qué lo impide</translation>
    </message>
    <message>
        <source>no link open</source>
        <translation>ningún enlace abierto</translation>
    </message>
    <message>
        <source>MANUAL DRIVE: the arrow keys drive the robot</source>
        <translation>CONDUCCIÓN MANUAL: las flechas mueven el robot</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::live::StatusPanel</name>
    <message>
        <source>Mission</source>
        <translation>Misión</translation>
    </message>
    <message>
        <source>The robot&apos;s mission state</source>
        <translation>El estado de la misión del robot</translation>
    </message>
    <message>
        <source>Accuracy</source>
        <translation>Precisión</translation>
    </message>
    <message>
        <source>Horizontal accuracy the receiver reports (1 sigma)</source>
        <translation>Precisión horizontal que informa el receptor (1 sigma)</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batería</translation>
    </message>
    <message>
        <source>Battery charge and voltage</source>
        <translation>Carga y tensión de la batería</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>Ground speed</source>
        <translation>Velocidad sobre el suelo</translation>
    </message>
    <message>
        <source>Cross-track</source>
        <translation>Desvío lateral</translation>
    </message>
    <message>
        <source>Distance from the planned path</source>
        <translation>Distancia a la trayectoria planificada</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Progreso</translation>
    </message>
    <message>
        <source>Path legs done of all legs</source>
        <translation>Tramos de la trayectoria hechos del total</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Enlace</translation>
    </message>
    <message>
        <source>Frame loss, radio signal (RADIO_STATUS) and command round trip</source>
        <translation>Pérdida de tramas, señal de radio (RADIO_STATUS) y tiempo de ida y vuelta de las órdenes</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>The robot&apos;s plan digest against the station&apos;s</source>
        <translation>El resumen (digest) del plan del robot frente al de la estación</translation>
    </message>
    <message>
        <source>Bandwidth</source>
        <translation>Ancho de banda</translation>
    </message>
    <message>
        <source>Bytes per second in and out against the 5 KB/s radio budget</source>
        <translation>Bytes por segundo de entrada y salida frente al presupuesto de radio de 5 KB/s</translation>
    </message>
    <message>
        <source>%p % of the radio budget</source>
        <translation>%p % del presupuesto de radio</translation>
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
        <translation>GPS 3D (sin correcciones)</translation>
    </message>
    <message>
        <source>GPS 2D</source>
        <translation>GPS 2D</translation>
    </message>
    <message>
        <source>NO GNSS REPORT</source>
        <translation>SIN INFORME GNSS</translation>
    </message>
    <message>
        <source>NO FIX</source>
        <translation>SIN FIX</translation>
    </message>
    <message>
        <source> (armed)</source>
        <translation> (armado)</translation>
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
        <translation>%1 % (tramo %2 de %3)</translation>
    </message>
    <message>
        <source>%1 lost · RSSI %2 · RTT %3</source>
        <translation>%1 perdidas · RSSI %2 · RTT %3</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>n/d</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>robot: not reported</source>
        <translation>robot: no informado</translation>
    </message>
    <message>
        <source>robot %1 (no station plan)</source>
        <translation>robot %1 (sin plan de la estación)</translation>
    </message>
    <message>
        <source>✔ digests agree (%1)</source>
        <translation>✔ los resúmenes coinciden (%1)</translation>
    </message>
    <message>
        <source>✖ digests differ: robot %1, station %2</source>
        <translation>✖ los resúmenes difieren: robot %1, estación %2</translation>
    </message>
    <message>
        <source>GNSS fix: the robot drives its mission only with RTK fixed. Satellites used in the fix; age of the RTK corrections the receiver has</source>
        <translation>Fix GNSS: el robot solo ejecuta su misión con RTK fixed. Satélites usados en el fix; antigüedad de las correcciones RTK que tiene el receptor</translation>
    </message>
    <message>
        <source>sats n/a</source>
        <translation>sat. n/d</translation>
    </message>
    <message numerus="yes">
        <source>%n sats</source>
        <translation>
            <numerusform>%n sat.</numerusform>
            <numerusform>%n sat.</numerusform>
        </translation>
    </message>
    <message>
        <source>corr n/a</source>
        <translation>corr. n/d</translation>
    </message>
    <message>
        <source>corr %1 s</source>
        <translation>corr. %1 s</translation>
    </message>
    <message>
        <source>%1
%2 · %3</source>
        <translation>%1
%2 · %3</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>inactivo</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>armado</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en marcha</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>en pausa</translation>
    </message>
    <message>
        <source>picking</source>
        <translation>recogiendo</translation>
    </message>
    <message>
        <source>done</source>
        <translation>terminado</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>en espera</translation>
    </message>
    <message>
        <source>e-stopped</source>
        <translation>detenido por emergencia</translation>
    </message>
    <message>
        <source>state %1</source>
        <translation>estado %1</translation>
    </message>
    <message>
        <source>⚠ OVER the radio budget: %1 % (lower the stream rates)</source>
        <translation>⚠ POR ENCIMA del presupuesto de radio: %1 % (baje las tasas de envío)</translation>
    </message>
    <message>
        <source>%1 (%2 s old)</source>
        <translation>%1 (hace %2 s)</translation>
    </message>
    <message>
        <source>100 % (all %1 legs)</source>
        <translation>100 % (los %1 tramos)</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>hace %1 s</translation>
    </message>
    <message>
        <source>%1 (last known, %2)</source>
        <translation>%1 (último conocido, %2)</translation>
    </message>
    <message>
        <source>NOTHING HEARD for %1 s</source>
        <translation>NADA RECIBIDO desde hace %1 s</translation>
    </message>
    <message>
        <source>LAST KNOWN (%1):
%2
%3 · %4</source>
        <translation>ÚLTIMO CONOCIDO (%1):
%2
%3 · %4</translation>
    </message>
    <message>
        <source>%1 of %2 KB/s (in %3, out %4)</source>
        <translation>%1 de %2 KB/s (entrada %3, salida %4)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::CameraPanel</name>
    <message>
        <source>No camera image yet</source>
        <translation>Aún no hay imagen de la cámara</translation>
    </message>
    <message>
        <source>The camera&apos;s latest image of the patch ahead of the robot</source>
        <translation>La última imagen de la cámara de la zona delante del robot</translation>
    </message>
    <message>
        <source>p(trash) per frame</source>
        <translation>p(basura) por fotograma</translation>
    </message>
    <message>
        <source>pickup trigger</source>
        <translation>disparo de recogida</translation>
    </message>
    <message>
        <source>robot time (s)</source>
        <translation>tiempo del robot (s)</translation>
    </message>
    <message>
        <source>p(trash)</source>
        <translation>p(basura)</translation>
    </message>
    <message>
        <source>Each frame&apos;s p(trash), the moving average of the decision window, the paper&apos;s thresholds and the pickup triggers</source>
        <translation>La p(basura) de cada fotograma, la media móvil de la ventana de decisión, los umbrales del artículo y los disparos de recogida</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Tiempo (s)</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Detections; click one (or press Enter) to centre the map on it</source>
        <translation>Detecciones; haga clic en una (o pulse Intro) para centrar el mapa en ella</translation>
    </message>
    <message>
        <source>moving average of %1</source>
        <translation>media móvil de %1</translation>
    </message>
    <message>
        <source>p(trash) per frame (thin)</source>
        <translation>p(basura) por fotograma (fina)</translation>
    </message>
    <message>
        <source>moving average of %1 (thick)</source>
        <translation>media móvil de %1 (gruesa)</translation>
    </message>
    <message>
        <source>%1 frame is trash</source>
        <translation>%1 el fotograma es basura</translation>
    </message>
    <message>
        <source>%1 pickup starts</source>
        <translation>%1 empieza la recogida</translation>
    </message>
    <message>
        <source>No frames yet</source>
        <translation>Aún no hay fotogramas</translation>
    </message>
    <message numerus="yes">
        <source>Moving average of %1: %2 (pickup above %3) – %n trigger(s)</source>
        <translation>
            <numerusform>Media móvil de %1: %2 (recogida por encima de %3) – %n disparo</numerusform>
            <numerusform>Media móvil de %1: %2 (recogida por encima de %3) – %n disparos</numerusform>
        </translation>
    </message>
    <message>
        <source>Waiting for the camera</source>
        <translation>Esperando a la cámara</translation>
    </message>
    <message>
        <source>Frame at t = %1 s: p(trash) %2</source>
        <translation>Fotograma en t = %1 s: p(basura) %2</translation>
    </message>
    <message>
        <source>Image at t = %1 s: p(trash) not received</source>
        <translation>Imagen en t = %1 s: p(basura) no recibida</translation>
    </message>
    <message>
        <source>Image at t = %1 s: p(trash) %2, %3</source>
        <translation>Imagen en t = %1 s: p(basura) %2, %3</translation>
    </message>
    <message>
        <source>TRASH</source>
        <translation>BASURA</translation>
    </message>
    <message>
        <source>no trash</source>
        <translation>sin basura</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>Detection %1; click to centre the map on it</source>
        <translation>Detección %1; haga clic para centrar el mapa en ella</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::CoverageLayer</name>
    <message>
        <source>ETA unknown</source>
        <translation>ETA desconocida</translation>
    </message>
    <message>
        <source>ETA %1 h %2 min</source>
        <translation>ETA %1 h %2 min</translation>
    </message>
    <message>
        <source>ETA %1 min %2 s</source>
        <translation>ETA %1 min %2 s</translation>
    </message>
    <message>
        <source>ETA %1 s</source>
        <translation>ETA %1 s</translation>
    </message>
    <message>
        <source>Covered %1 % – %2 m² left – %3</source>
        <translation>Cubierto %1 % – quedan %2 m² – %3</translation>
    </message>
    <message>
        <source>Covered cells</source>
        <translation>Celdas cubiertas</translation>
    </message>
    <message>
        <source>mission done</source>
        <translation>misión terminada</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::DetectionLayer</name>
    <message>
        <source>Detections and pickups</source>
        <translation>Detecciones y recogidas</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>Detection %1: %2</source>
        <translation>Detección %1: %2</translation>
    </message>
    <message>
        <source>p(trash) %1</source>
        <translation>p(basura) %1</translation>
    </message>
    <message>
        <source>at t = %1 s</source>
        <translation>en t = %1 s</translation>
    </message>
    <message>
        <source>Pickup: picked at t = %1 s</source>
        <translation>Recogida: recogido en t = %1 s</translation>
    </message>
    <message>
        <source>Pickup: missed at t = %1 s</source>
        <translation>Recogida: fallada en t = %1 s</translation>
    </message>
    <message>
        <source>no thumbnail received</source>
        <translation>no se recibió miniatura</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::MessageLogModel</name>
    <message>
        <source>EMERGENCY</source>
        <translation>EMERGENCIA</translation>
    </message>
    <message>
        <source>ALERT</source>
        <translation>ALERTA</translation>
    </message>
    <message>
        <source>CRITICAL</source>
        <translation>CRÍTICO</translation>
    </message>
    <message>
        <source>ERROR</source>
        <translation>ERROR</translation>
    </message>
    <message>
        <source>WARNING</source>
        <translation>AVISO</translation>
    </message>
    <message>
        <source>NOTICE</source>
        <translation>NOTA</translation>
    </message>
    <message>
        <source>INFO</source>
        <translation>INFO</translation>
    </message>
    <message>
        <source>DEBUG</source>
        <translation>DEPURACIÓN</translation>
    </message>
    <message>
        <source>UNKNOWN</source>
        <translation>DESCONOCIDO</translation>
    </message>
    <message>
        <source>[severity %1 is not a MAVLink severity] %2</source>
        <translation>[la gravedad %1 no es una gravedad MAVLink] %2</translation>
    </message>
    <message>
        <source>robot</source>
        <translation>robot</translation>
    </message>
    <message>
        <source>station</source>
        <translation>estación</translation>
    </message>
    <message>
        <source>%1 %2 from the %3: %4</source>
        <translation>%1 %2 (origen: %3): %4</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Hora</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Gravedad</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Origen</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Mensaje</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::MessagesPanel</name>
    <message>
        <source>Show messages of this severity and more severe ones</source>
        <translation>Mostrar los mensajes de esta gravedad y de las más graves</translation>
    </message>
    <message>
        <source>All</source>
        <translation>Todos</translation>
    </message>
    <message>
        <source>%1 and worse</source>
        <translation>%1 y peores</translation>
    </message>
    <message>
        <source>Filter text</source>
        <translation>Filtrar texto</translation>
    </message>
    <message>
        <source>Show only messages containing this text</source>
        <translation>Mostrar solo los mensajes que contienen este texto</translation>
    </message>
    <message>
        <source>Mark all seen</source>
        <translation>Marcar todo como visto</translation>
    </message>
    <message>
        <source>No messages</source>
        <translation>Sin mensajes</translation>
    </message>
    <message>
        <source>%1 %2 (%3): %4</source>
        <translation>%1 %2 (%3): %4</translation>
    </message>
    <message>
        <source>robot</source>
        <translation>robot</translation>
    </message>
    <message>
        <source>station</source>
        <translation>estación</translation>
    </message>
    <message>
        <source>Messages came while you read back: scroll to the newest and follow new ones again</source>
        <translation>Llegaron mensajes mientras leía hacia atrás: ir al más reciente y seguir los nuevos</translation>
    </message>
    <message>
        <source>Important messages (warnings and worse) count as not seen until their row has been on screen for a second: this counts them all as seen</source>
        <translation>Los mensajes importantes (avisos y peores) cuentan como no vistos hasta que su fila ha estado en pantalla un segundo: esto los marca todos como vistos</translation>
    </message>
    <message numerus="yes">
        <source>%n new below</source>
        <translation>
            <numerusform>%n nuevo abajo</numerusform>
            <numerusform>%n nuevos abajo</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>⚠ Mark %n seen</source>
        <translation>
            <numerusform>⚠ Marcar %n visto</numerusform>
            <numerusform>⚠ Marcar %n vistos</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::RobotLayer</name>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Horizontal accuracy of the robot&apos;s position fix</source>
        <translation>Precisión horizontal del fix de posición del robot</translation>
    </message>
    <message>
        <source>Robot (arrow points along its heading)</source>
        <translation>Robot (la flecha apunta según su rumbo)</translation>
    </message>
    <message>
        <source>Camera detection patch (0.3 m x 0.3 m)</source>
        <translation>Zona de detección de la cámara (0,3 m x 0,3 m)</translation>
    </message>
    <message>
        <source>HOLD</source>
        <translation>ESPERA</translation>
    </message>
    <message>
        <source>HOLD: %1</source>
        <translation>ESPERA: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::livemap::TrailLayer</name>
    <message>
        <source>Trail</source>
        <translation>Rastro</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::Background</name>
    <message>
        <source>Offline tiles</source>
        <translation>Teselas sin conexión</translation>
    </message>
    <message>
        <source>Offline tiles: %1</source>
        <translation>Teselas sin conexión: %1</translation>
    </message>
    <message>
        <source>Map tiles</source>
        <translation>Teselas de mapa</translation>
    </message>
    <message>
        <source>Image: %1</source>
        <translation>Imagen: %1</translation>
    </message>
    <message>
        <source>Grid (no imagery)</source>
        <translation>Cuadrícula (sin imágenes)</translation>
    </message>
    <message>
        <source>Tile server: %1</source>
        <translation>Servidor de teselas: %1</translation>
    </message>
    <message>
        <source>Map backgrounds (*.mbtiles *.png *.jpg *.jpeg *.tif *.tiff);;Offline tiles (*.mbtiles);;Georeferenced images (*.png *.jpg *.jpeg *.tif *.tiff)</source>
        <translation>Fondos de mapa (*.mbtiles *.png *.jpg *.jpeg *.tif *.tiff);;Teselas sin conexión (*.mbtiles);;Imágenes georreferenciadas (*.png *.jpg *.jpeg *.tif *.tiff)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::GeoImageLayer</name>
    <message>
        <source>Background image</source>
        <translation>Imagen de fondo</translation>
    </message>
    <message>
        <source>Image %1: no such file</source>
        <translation>Imagen %1: no existe el archivo</translation>
    </message>
    <message>
        <source>Image %1 has no world file beside it (%2.pgw, .jgw, .tfw or .wld)</source>
        <translation>La imagen %1 no tiene world file al lado (%2.pgw, .jgw, .tfw o .wld)</translation>
    </message>
    <message>
        <source>World file %1 is in metres: say which UTM zone (e.g. EPSG:32632 or UTM 32N)</source>
        <translation>El world file %1 está en metros: indique la zona UTM (p. ej. EPSG:32632 o UTM 32N)</translation>
    </message>
    <message>
        <source>Image %1: %2</source>
        <translation>Imagen %1: %2</translation>
    </message>
    <message>
        <source>Image %1 is %2 x %3 pixels; at most %4 million pixels are shown: use a tile set (MBTiles)</source>
        <translation>La imagen %1 tiene %2 x %3 píxeles; se muestran como máximo %4 millones de píxeles: use un conjunto de teselas (MBTiles)</translation>
    </message>
    <message>
        <source>Image %1: cannot read it (%2)</source>
        <translation>Imagen %1: no se puede leer (%2)</translation>
    </message>
    <message>
        <source>Image %1: its world file %2 puts it off the globe (as %3)</source>
        <translation>Imagen %1: su world file %2 la sitúa fuera del globo (como %3)</translation>
    </message>
    <message>
        <source>Image %1: its world file %2 does not fit %3 (%4)</source>
        <translation>Imagen %1: su world file %2 no encaja con %3 (%4)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::GridBackgroundLayer</name>
    <message>
        <source>Grid</source>
        <translation>Cuadrícula</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::ImageOffsetWidget</name>
    <message>
        <source>Moves the background image east (negative: west) to line it up with RTK positions</source>
        <translation>Mueve la imagen de fondo hacia el este (negativo: oeste) para alinearla con las posiciones RTK</translation>
    </message>
    <message>
        <source>Moves the background image north (negative: south) to line it up with RTK positions</source>
        <translation>Mueve la imagen de fondo hacia el norte (negativo: sur) para alinearla con las posiciones RTK</translation>
    </message>
    <message>
        <source>&amp;Reset offset</source>
        <translation>&amp;Restablecer desplazamiento</translation>
    </message>
    <message>
        <source>Puts the image back where its world file places it</source>
        <translation>Devuelve la imagen a donde la sitúa su world file</translation>
    </message>
    <message>
        <source>&amp;East offset:</source>
        <translation>Desplazamiento &amp;este:</translation>
    </message>
    <message>
        <source>&amp;North offset:</source>
        <translation>Desplazamiento &amp;norte:</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::LayerListWidget</name>
    <message>
        <source>Show or hide the layer &quot;%1&quot;</source>
        <translation>Mostrar u ocultar la capa &quot;%1&quot;</translation>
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
        <translation>%1 no tiene la tesela %2/%3/%4</translation>
    </message>
    <message>
        <source>%1: tile %2/%3/%4 is not a readable image</source>
        <translation>%1: la tesela %2/%3/%4 no es una imagen legible</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::TileLayer</name>
    <message>
        <source>Background tiles</source>
        <translation>Teselas de fondo</translation>
    </message>
    <message>
        <source>tile %1/%2/%3 is not a readable image</source>
        <translation>la tesela %1/%2/%3 no es una imagen legible</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::map::XyzTileSource</name>
    <message>
        <source>tile %1/%2/%3 from %4 is not a readable image</source>
        <translation>la tesela %1/%2/%3 de %4 no es una imagen legible</translation>
    </message>
    <message>
        <source>© OpenStreetMap contributors</source>
        <translation>© colaboradores de OpenStreetMap</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::models::FieldDraft</name>
    <message>
        <source>Boundary</source>
        <translation>Límite</translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation>Obstáculo %1</translation>
    </message>
    <message>
        <source>Obstacle %1 &apos;%2&apos;</source>
        <translation>Obstáculo %1 &apos;%2&apos;</translation>
    </message>
    <message>
        <source>No boundary yet: draw the outline of the field.</source>
        <translation>Aún no hay límite: dibuje el contorno del campo.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::models::ProblemListModel</name>
    <message>
        <source>Error</source>
        <translation>Error</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Advertencia</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <source>, edge %1-%2 crosses edge %3-%4</source>
        <translation>, la arista %1-%2 cruza la arista %3-%4</translation>
    </message>
    <message>
        <source>, vertex %1</source>
        <translation>, vértice %1</translation>
    </message>
    <message>
        <source>Click to show it on the map.</source>
        <translation>Haga clic para mostrarlo en el mapa.</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Gravedad</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>Dónde</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Problema</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::ClearanceLayer</name>
    <message>
        <source>Clearance band</source>
        <translation>Banda de holgura</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::PickStartTool</name>
    <message>
        <source>Click the robot&apos;s start position on the map (Esc cancels)</source>
        <translation>Haga clic en la posición de inicio del robot en el mapa (Esc cancela)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::PlanPathLayer</name>
    <message>
        <source>Planned path</source>
        <translation>Trayectoria planificada</translation>
    </message>
    <message>
        <source>S</source>
        <comment>start marker</comment>
        <translation>S</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::PlannerParamsForm</name>
    <message>
        <source>Parameters</source>
        <translation>Parámetros</translation>
    </message>
    <message>
        <source>Upload sends these values to the robot, which plans with them (not with the start point: the robot starts at the default start).</source>
        <translation>Cargar envía estos valores al robot, que planifica con ellos (no el punto de inicio: el robot empieza en el inicio predeterminado).</translation>
    </message>
    <message>
        <source>R&amp;obot&apos;s values</source>
        <translation>Valores del r&amp;obot</translation>
    </message>
    <message>
        <source>Put back the mission&apos;s values: the lanes, clearance and speed the robot is made for</source>
        <translation>Restaurar los valores de la misión: las pasadas, la holgura y la velocidad para las que está hecho el robot</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Cell size = side of the camera&apos;s detection zone, metres (0.06 to 5)</source>
        <translation>Tamaño de celda = lado de la zona de detección de la cámara, metros (0,06 a 5)</translation>
    </message>
    <message>
        <source>&amp;Cell size:</source>
        <translation>&amp;Tamaño de celda:</translation>
    </message>
    <message>
        <source>Scan (straight lanes)</source>
        <translation>Barrido (carriles rectos)</translation>
    </message>
    <message>
        <source>Spiral</source>
        <translation>Espiral</translation>
    </message>
    <message>
        <source>Scan: lanes along the lane direction, few turns. Spiral: Spiral-STC.</source>
        <translation>Barrido: carriles a lo largo de la dirección de carril, pocos giros. Espiral: Spiral-STC.</translation>
    </message>
    <message>
        <source>&amp;Pattern:</source>
        <translation>&amp;Patrón:</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Lane direction, degrees counter-clockwise from east (-180 to 180)</source>
        <translation>Dirección de carril, grados en sentido antihorario desde el este (-180 a 180)</translation>
    </message>
    <message>
        <source>&amp;Auto</source>
        <translation>&amp;Auto</translation>
    </message>
    <message>
        <source>Try the boundary&apos;s edge directions and a sweep; keep the grid with most cells and fewest runs</source>
        <translation>Probar las direcciones de las aristas del límite y un barrido angular; quedarse con la cuadrícula con más celdas y menos pasadas</translation>
    </message>
    <message>
        <source>Lane an&amp;gle:</source>
        <translation>Án&amp;gulo de carril:</translation>
    </message>
    <message>
        <source>Extra distance kept from boundary and obstacles: half the robot&apos;s width minus half the detection zone, metres (0 to 2)</source>
        <translation>Distancia extra respecto al límite y los obstáculos: la mitad del ancho del robot menos la mitad de la zona de detección, metros (0 a 2)</translation>
    </message>
    <message>
        <source>C&amp;learance:</source>
        <translation>&amp;Holgura:</translation>
    </message>
    <message>
        <source>Robot width:</source>
        <translation>Ancho del robot:</translation>
    </message>
    <message>
        <source>Pick on &amp;map</source>
        <translation>Elegir en el &amp;mapa</translation>
    </message>
    <message>
        <source>Click the robot&apos;s position on the map; the tour starts and ends at the free cell nearest to it</source>
        <translation>Haga clic en la posición del robot en el mapa; el recorrido empieza y termina en la celda libre más cercana</translation>
    </message>
    <message>
        <source>&amp;Default</source>
        <translation>&amp;Predeterminado</translation>
    </message>
    <message>
        <source>Start at the free cell nearest the first boundary vertex (largest connected part)</source>
        <translation>Empezar en la celda libre más cercana al primer vértice del límite (mayor parte conexa)</translation>
    </message>
    <message>
        <source>Start:</source>
        <translation>Inicio:</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source>Driving speed for the time estimate, m/s (0.05 to 5)</source>
        <translation>Velocidad de conducción para la estimación de tiempo, m/s (0,05 a 5)</translation>
    </message>
    <message>
        <source>&amp;Speed:</source>
        <translation>&amp;Velocidad:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Time per turn for the time estimate, seconds (0 to 60)</source>
        <translation>Tiempo por giro para la estimación de tiempo, segundos (0 a 60)</translation>
    </message>
    <message>
        <source>&amp;Turn time:</source>
        <translation>Tiempo de &amp;giro:</translation>
    </message>
    <message>
        <source>%1 m (cell + 2 × clearance)</source>
        <translation>%1 m (celda + 2 × holgura)</translation>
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
        <translation>Celdas de la cuadrícula</translation>
    </message>
    <message>
        <source>Unreachable cells</source>
        <translation>Celdas inalcanzables</translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation>&amp;Planificar</translation>
    </message>
    <message>
        <source>Plan the coverage path of the field (runs in the background)</source>
        <translation>Planificar la trayectoria de cobertura del campo (se ejecuta en segundo plano)</translation>
    </message>
    <message>
        <source>Ca&amp;ncel</source>
        <translation>Ca&amp;ncelar</translation>
    </message>
    <message>
        <source>Stop the planning that is running</source>
        <translation>Detener la planificación en curso</translation>
    </message>
    <message>
        <source>%p %</source>
        <translation>%p %</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Coverage:</source>
        <translation>Cobertura:</translation>
    </message>
    <message>
        <source>Area coverage:</source>
        <translation>Cobertura de área:</translation>
    </message>
    <message>
        <source>Length:</source>
        <translation>Longitud:</translation>
    </message>
    <message>
        <source>Lower bound:</source>
        <translation>Cota inferior:</translation>
    </message>
    <message>
        <source>Turns:</source>
        <translation>Giros:</translation>
    </message>
    <message>
        <source>Estimated time:</source>
        <translation>Tiempo estimado:</translation>
    </message>
    <message>
        <source>Digest:</source>
        <translation>Resumen (digest):</translation>
    </message>
    <message>
        <source>Plan time:</source>
        <translation>Tiempo de planificación:</translation>
    </message>
    <message>
        <source>Warnings (click to show on the map)</source>
        <translation>Advertencias (haga clic para mostrarlas en el mapa)</translation>
    </message>
    <message>
        <source>Click or press Enter on a warning to show it on the map</source>
        <translation>Haga clic o pulse Intro sobre una advertencia para mostrarla en el mapa</translation>
    </message>
    <message>
        <source>Export &amp;GeoJSON…</source>
        <translation>Exportar &amp;GeoJSON…</translation>
    </message>
    <message>
        <source>Save the path and its start as GeoJSON (as parkbot plan --out)</source>
        <translation>Guardar la trayectoria y su inicio como GeoJSON (como parkbot plan --out)</translation>
    </message>
    <message>
        <source>Export &amp;QGC mission…</source>
        <translation>Exportar misión &amp;QGC…</translation>
    </message>
    <message>
        <source>Save the path as a QGroundControl .plan waypoint mission, the field as its geofence</source>
        <translation>Guardar la trayectoria como misión de puntos de ruta .plan de QGroundControl, con el campo como geovalla</translation>
    </message>
    <message>
        <source>No field: open or draw a field to plan it.</source>
        <translation>Sin campo: abra o dibuje un campo para planificarlo.</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planificando…</translation>
    </message>
    <message>
        <source>A %1 m grid over this field would have about %2 million cells, more than the limit of %3 million: choose a larger cell.</source>
        <translation>Una cuadrícula de %1 m sobre este campo tendría unos %2 millones de celdas, más que el límite de %3 millones: elija una celda mayor.</translation>
    </message>
    <message>
        <source>%1, %2 (picked on the map)</source>
        <translation>%1, %2 (elegido en el mapa)</translation>
    </message>
    <message>
        <source>Default (nearest the first boundary vertex)</source>
        <translation>Predeterminado (el más cercano al primer vértice del límite)</translation>
    </message>
    <message>
        <source>Cannot plan: %1</source>
        <translation>No se puede planificar: %1</translation>
    </message>
    <message>
        <source>Stale: the field or a parameter changed since this plan. Press Plan to plan again.</source>
        <translation>Obsoleto: el campo o un parámetro cambió desde este plan. Pulse Planificar para planificar de nuevo.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Cancelando…</translation>
    </message>
    <message>
        <source>Planning cancelled.</source>
        <translation>Planificación cancelada.</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Error: %1</translation>
    </message>
    <message>
        <source>Planned: %1 waypoints.</source>
        <translation>Planificado: %1 puntos de ruta.</translation>
    </message>
    <message numerus="yes">
        <source>Unreachable: %n cell(s), %1 m² the tour cannot reach</source>
        <translation>
            <numerusform>Inalcanzable: %n celda, %1 m² que el recorrido no puede alcanzar</numerusform>
            <numerusform>Inalcanzable: %n celdas, %1 m² que el recorrido no puede alcanzar</numerusform>
        </translation>
    </message>
    <message>
        <source>Neck narrower than the robot (%1 m): %2 m² the robot cannot pass</source>
        <translation>Estrechamiento más estrecho que el robot (%1 m): %2 m² por los que el robot no puede pasar</translation>
    </message>
    <message>
        <source>Narrower than the robot (%1 m): %2 m² it cannot enter</source>
        <translation>Más estrecho que el robot (%1 m): %2 m² en los que no puede entrar</translation>
    </message>
    <message>
        <source>Edge band the camera cannot inspect: %1 m², %2 m wide along every edge and obstacle (hatched)</source>
        <translation>Banda de borde que la cámara no puede inspeccionar: %1 m², %2 m de ancho a lo largo de cada borde y obstáculo (rayado)</translation>
    </message>
    <message numerus="yes">
        <source>%n segment(s) leave free space (independent check)</source>
        <translation>
            <numerusform>%n segmento sale del espacio libre (comprobación independiente)</numerusform>
            <numerusform>%n segmentos salen del espacio libre (comprobación independiente)</numerusform>
        </translation>
    </message>
    <message>
        <source>⚠ %1</source>
        <translation>⚠ %1</translation>
    </message>
    <message numerus="yes">
        <source>… and %n smaller unreachable group(s)</source>
        <translation>
            <numerusform>… y %n grupo inalcanzable más pequeño</numerusform>
            <numerusform>… y %n grupos inalcanzables más pequeños</numerusform>
        </translation>
    </message>
    <message>
        <source>No warnings.</source>
        <translation>Sin advertencias.</translation>
    </message>
    <message>
        <source>%1 % of free cells (%2 of %3)</source>
        <translation>%1 % de las celdas libres (%2 de %3)</translation>
    </message>
    <message>
        <source>%1 % of the field&apos;s area</source>
        <translation>%1 % del área del campo</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>%1 m (length / bound %2)</source>
        <translation>%1 m (longitud / cota %2)</translation>
    </message>
    <message>
        <source>%1 at %2 m/s, %3 s per turn</source>
        <translation>%1 a %2 m/s, %3 s por giro</translation>
    </message>
    <message>
        <source>%1 ms planning, %2 ms in all (check and map)</source>
        <translation>%1 ms de planificación, %2 ms en total (comprobación y mapa)</translation>
    </message>
    <message>
        <source>Problem: the start you picked is outside the field or inside an obstacle.</source>
        <translation>Problema: el inicio elegido está fuera del campo o dentro de un obstáculo.</translation>
    </message>
    <message>
        <source>no plan to export: press Plan first</source>
        <translation>no hay plan que exportar: pulse Planificar primero</translation>
    </message>
    <message>
        <source>Saved the plan as GeoJSON: %1</source>
        <translation>Plan guardado como GeoJSON: %1</translation>
    </message>
    <message>
        <source>Error: cannot export: %1</source>
        <translation>Error: no se puede exportar: %1</translation>
    </message>
    <message>
        <source>Saved the plan as a QGroundControl mission: %1</source>
        <translation>Plan guardado como misión de QGroundControl: %1</translation>
    </message>
    <message>
        <source>Export QGroundControl mission</source>
        <translation>Exportar misión de QGroundControl</translation>
    </message>
    <message>
        <source>QGroundControl plan (*.plan)</source>
        <translation>Plan de QGroundControl (*.plan)</translation>
    </message>
    <message>
        <source>Export plan as GeoJSON</source>
        <translation>Exportar plan como GeoJSON</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson *.json)</source>
        <translation>GeoJSON (*.geojson *.json)</translation>
    </message>
    <message>
        <source>Planning cancelled. The plan shown is the previous one and stale: press Plan to plan again.</source>
        <translation>Planificación cancelada. El plan mostrado es el anterior y está obsoleto: pulse Planificar para volver a planificar.</translation>
    </message>
    <message>
        <source>Plan digest: `parkbot plan` on the same field with the same parameters gives the same digest</source>
        <translation>Resumen del plan: `parkbot plan` sobre el mismo campo con los mismos parámetros da el mismo resumen</translation>
    </message>
    <message>
        <source>The plan the robot makes of the field and parameters Upload sends it (not the start point); Upload checks that the robot&apos;s digest is this one</source>
        <translation>El plan que el robot hace del campo y los parámetros que Cargar le envía (sin el punto de inicio); Cargar comprueba que su resumen es este</translation>
    </message>
    <message>
        <source>Robot&apos;s plan:</source>
        <translation>Plan del robot:</translation>
    </message>
    <message>
        <source>This plan: Upload asks the robot to agree to its digest</source>
        <translation>Este plan: Cargar pide al robot el mismo resumen</translation>
    </message>
    <message>
        <source>The robot is not sent the start point picked here.</source>
        <translation>El punto de inicio elegido aquí no se envía al robot.</translation>
    </message>
    <message>
        <source>The same cells and turns as this plan, another tour (%1).</source>
        <translation>Las mismas celdas y giros que este plan, otro recorrido (%1).</translation>
    </message>
    <message>
        <source>DIFFERS from this plan: %1.</source>
        <translation>DIFIERE de este plan: %1.</translation>
    </message>
    <message>
        <source>⚠ Longer than %1 hours of driving: split the field into parts the robot can cover in a day.</source>
        <translation>⚠ Más de %1 horas de marcha: divida el campo en partes que el robot cubra en un día.</translation>
    </message>
    <message>
        <source>free cells %1, turns %2, %3 m, digest %4</source>
        <translation>celdas libres %1, giros %2, %3 m, resumen %4</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::planning::WarningsLayer</name>
    <message>
        <source>Plan warnings</source>
        <translation>Advertencias del plan</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review</name>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>single</source>
        <translation>simple</translation>
    </message>
    <message>
        <source>DGPS</source>
        <translation>DGPS</translation>
    </message>
    <message>
        <source>RTK float</source>
        <translation>RTK float</translation>
    </message>
    <message>
        <source>RTK fixed</source>
        <translation>RTK fixed</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::CompareTrialsWidget</name>
    <message>
        <source>same</source>
        <translation>igual</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Qué</translation>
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
        <translation>Datos y cifras de la Tabla IV de ambos ensayos; la última columna es B menos A</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Ensayo</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>Inicio (UTC)</translation>
    </message>
    <message>
        <source>Duration (robot time)</source>
        <translation>Duración (tiempo del robot)</translation>
    </message>
    <message>
        <source>Recorded span</source>
        <translation>Intervalo registrado</translation>
    </message>
    <message>
        <source>Items placed</source>
        <translation>Objetos colocados</translation>
    </message>
    <message>
        <source>Navigation (driven over / items)</source>
        <translation>Navegación (pasados por encima / objetos)</translation>
    </message>
    <message>
        <source>Detection (detected / driven over)</source>
        <translation>Detección (detectados / pasados por encima)</translation>
    </message>
    <message>
        <source>Pickup (picked / detected)</source>
        <translation>Recogida (recogidos / detectados)</translation>
    </message>
    <message>
        <source>Total (picked / items)</source>
        <translation>Total (recogidos / objetos)</translation>
    </message>
    <message>
        <source>Removed outside the chain</source>
        <translation>Retirados fuera de la cadena</translation>
    </message>
    <message>
        <source>False detections</source>
        <translation>Detecciones falsas</translation>
    </message>
    <message>
        <source>Distractors picked</source>
        <translation>Distractores recogidos</translation>
    </message>
    <message>
        <source>Detections recorded</source>
        <translation>Detecciones registradas</translation>
    </message>
    <message>
        <source>Poses recorded</source>
        <translation>Poses registradas</translation>
    </message>
    <message>
        <source>Track length</source>
        <translation>Longitud del recorrido</translation>
    </message>
    <message>
        <source>Both tracks; click near track A to move the replay there</source>
        <translation>Ambos recorridos; haga clic cerca del recorrido A para llevar la reproducción allí</translation>
    </message>
    <message>
        <source>Track of trial A</source>
        <translation>Recorrido del ensayo A</translation>
    </message>
    <message>
        <source>Track of trial B</source>
        <translation>Recorrido del ensayo B</translation>
    </message>
    <message>
        <source>Choose two trials to compare</source>
        <translation>Elija dos ensayos para comparar</translation>
    </message>
    <message>
        <source>Cannot compare trials %1 and %2: %3</source>
        <translation>No se pueden comparar los ensayos %1 y %2: %3</translation>
    </message>
    <message>
        <source>none chosen</source>
        <translation>ninguno elegido</translation>
    </message>
    <message>
        <source>trial %1, %2, %3</source>
        <translation>ensayo %1, %2, %3</translation>
    </message>
    <message>
        <source>A: %1 &#x2003; B: %2</source>
        <translation>A: %1 &#x2003; B: %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;A&lt;/b&gt; &lt;span style=&apos;color:#1565c0&apos;&gt;━━&lt;/span&gt; thick blue line with a white edge, marker ● A: %1 (%2 points)&lt;br&gt;&lt;b&gt;B&lt;/b&gt; &lt;span style=&apos;color:#e67e00&apos;&gt;─▶─&lt;/span&gt; thin orange line with arrows, marker ■ B: %3 (%4 points)</source>
        <translation>&lt;b&gt;A&lt;/b&gt; &lt;span style=&apos;color:#1565c0&apos;&gt;━━&lt;/span&gt; línea azul gruesa con borde blanco, marcador ● A: %1 (%2 puntos)&lt;br&gt;&lt;b&gt;B&lt;/b&gt; &lt;span style=&apos;color:#e67e00&apos;&gt;─▶─&lt;/span&gt; línea naranja fina con flechas, marcador ■ B: %3 (%4 puntos)</translation>
    </message>
    <message>
        <source>differs</source>
        <translation>difiere</translation>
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
        <translation>sin verdad de terreno</translation>
    </message>
    <message>
        <source> points</source>
        <translation> puntos</translation>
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
        <translation>Velocidad media (longitud de la traza / tiempo del robot)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::DetectionsReviewList</name>
    <message>
        <source>no pickup reported</source>
        <translation>sin informe de recogida</translation>
    </message>
    <message>
        <source>picked</source>
        <translation>recogido</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>fallado</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abortado</translation>
    </message>
    <message>
        <source>too large</source>
        <translation>demasiado grande</translation>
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
        <translation>E</translation>
    </message>
    <message>
        <source>W</source>
        <translation>O</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Imagen</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Tiempo (s)</translation>
    </message>
    <message>
        <source>p(trash)</source>
        <translation>p(basura)</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Posición</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Detections with the camera&apos;s image; click one (or press Enter) to go to its time</source>
        <translation>Detecciones con la imagen de la cámara; haga clic en una (o pulse Intro) para ir a su momento</translation>
    </message>
    <message>
        <source>No trial open</source>
        <translation>Ningún ensayo abierto</translation>
    </message>
    <message>
        <source>Cannot show the detections of trial %1: %2</source>
        <translation>No se pueden mostrar las detecciones del ensayo %1: %2</translation>
    </message>
    <message>
        <source>Camera image %1 × %2 px</source>
        <translation>Imagen de la cámara %1 × %2 px</translation>
    </message>
    <message>
        <source>no image</source>
        <translation>sin imagen</translation>
    </message>
    <message>
        <source>image unreadable</source>
        <translation>imagen ilegible</translation>
    </message>
    <message>
        <source>No thumbnail arrived for this detection</source>
        <translation>No llegó ninguna miniatura para esta detección</translation>
    </message>
    <message>
        <source>The thumbnail&apos;s %1 bytes are not an image Qt can read</source>
        <translation>Los %1 bytes de la miniatura no son una imagen que Qt pueda leer</translation>
    </message>
    <message>
        <source>Pickup reported at %1 s</source>
        <translation>Recogida informada a los %1 s</translation>
    </message>
    <message numerus="yes">
        <source>%n detection(s)</source>
        <translation>
            <numerusform>%n detección</numerusform>
            <numerusform>%n detecciones</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 picked, %2 not picked, %3 without a pickup report</source>
        <translation>%1 recogidas, %2 no recogidas, %3 sin informe de recogida</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReplayController</name>
    <message>
        <source>Trial %1 is not in the records database (deleted?)</source>
        <translation>El ensayo %1 no está en la base de datos de registros (¿eliminado?)</translation>
    </message>
    <message>
        <source>Trial %1 has no recorded rows to replay</source>
        <translation>El ensayo %1 no tiene filas registradas que reproducir</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>en espera</translation>
    </message>
    <message>
        <source>the field of trial %1</source>
        <translation>el campo del ensayo %1</translation>
    </message>
    <message>
        <source>No field was recorded with this trial.</source>
        <translation>No se registró ningún campo con este ensayo.</translation>
    </message>
    <message>
        <source>Could not open trial %1 for replay: %2</source>
        <translation>No se pudo abrir el ensayo %1 para reproducirlo: %2</translation>
    </message>
    <message>
        <source>Replay of trial %1 could not read the pose at this time: %2</source>
        <translation>La reproducción del ensayo %1 no pudo leer la pose en este momento: %2</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewCompareMarkers</name>
    <message>
        <source>Compared trials at the replay&apos;s time</source>
        <translation>Ensayos comparados en el momento de la reproducción</translation>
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
        <translation>Objetos colocados</translation>
    </message>
    <message>
        <source>Items collected</source>
        <translation>Objetos retirados</translation>
    </message>
    <message>
        <source>Driven over</source>
        <translation>Pasados por encima</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>Detectados</translation>
    </message>
    <message>
        <source>Picked of detected</source>
        <translation>Recogidos de los detectados</translation>
    </message>
    <message>
        <source>False detections</source>
        <translation>Detecciones falsas</translation>
    </message>
    <message>
        <source>Distractors picked</source>
        <translation>Distractores recogidos</translation>
    </message>
    <message>
        <source>%1 cannot be negative (%2).</source>
        <translation>%1 no puede ser negativo (%2).</translation>
    </message>
    <message>
        <source>Enter how many items were placed on the field (at least 1).</source>
        <translation>Introduzca cuántos objetos se colocaron en el campo (al menos 1).</translation>
    </message>
    <message>
        <source>Driven over (%1) cannot exceed the items placed (%2).</source>
        <translation>Los objetos pasados por encima (%1) no pueden superar los colocados (%2).</translation>
    </message>
    <message>
        <source>Detected (%1) cannot exceed driven over (%2): an item is detected only when the robot drove over it.</source>
        <translation>Los detectados (%1) no pueden superar los pasados por encima (%2): un objeto solo se detecta si el robot pasó por encima de él.</translation>
    </message>
    <message>
        <source>Picked of detected (%1) cannot exceed detected (%2).</source>
        <translation>Los recogidos de los detectados (%1) no pueden superar los detectados (%2).</translation>
    </message>
    <message>
        <source>Items collected (%1) cannot exceed the items placed (%2).</source>
        <translation>Los objetos retirados (%1) no pueden superar los objetos colocados (%2).</translation>
    </message>
    <message>
        <source>Picked of detected (%1) cannot exceed the items collected (%2).</source>
        <translation>Los recogidos de los detectados (%1) no pueden superar los objetos retirados (%2).</translation>
    </message>
    <message>
        <source>Item %1: enter what it is (bottle, can, ...).</source>
        <translation>Objeto %1: indique qué es (botella, lata, ...).</translation>
    </message>
    <message>
        <source>Item %1: give both latitude and longitude, or neither.</source>
        <translation>Objeto %1: indique la latitud y la longitud, o ninguna de las dos.</translation>
    </message>
    <message>
        <source>Item %1: latitude %2 is outside -90..90 degrees.</source>
        <translation>Objeto %1: la latitud %2 está fuera de -90..90 grados.</translation>
    </message>
    <message>
        <source>Item %1: longitude %2 is outside -180..180 degrees.</source>
        <translation>Objeto %1: la longitud %2 está fuera de -180..180 grados.</translation>
    </message>
    <message>
        <source>The item list has %1 items but %2 were placed.</source>
        <translation>La lista de objetos tiene %1 objetos, pero se colocaron %2.</translation>
    </message>
    <message>
        <source>The item list marks %1 collected but the count says %2.</source>
        <translation>La lista de objetos marca %1 retirados, pero el recuento dice %2.</translation>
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
        <translation>Sin verdad de terreno: introduzca abajo el recuento del operador.</translation>
    </message>
    <message>
        <source>Figures recorded at the end of the trial (the simulation&apos;s truth or the trial&apos;s summary).</source>
        <translation>Cifras registradas al final del ensayo (la verdad de la simulación o el resumen del ensayo).</translation>
    </message>
    <message>
        <source>Figures from the operator&apos;s count entered after the trial.</source>
        <translation>Cifras del recuento del operador introducido tras el ensayo.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewPlotsPanel</name>
    <message>
        <source>No trial open</source>
        <translation>Ningún ensayo abierto</translation>
    </message>
    <message>
        <source>Whole trial</source>
        <translation>Ensayo completo</translation>
    </message>
    <message>
        <source>Show the whole trial again (the mouse wheel over a chart zooms all charts)</source>
        <translation>Mostrar de nuevo el ensayo completo (la rueda del ratón sobre un gráfico amplía todos los gráficos)</translation>
    </message>
    <message>
        <source>The values at the replay&apos;s time (the black line on every chart)</source>
        <translation>Los valores en el momento de la reproducción (la línea negra de cada gráfico)</translation>
    </message>
    <message>
        <source>%.0f s</source>
        <comment>time axis labels: seconds since the start</comment>
        <translation>%.0f s</translation>
    </message>
    <message>
        <source>The robot&apos;s speed over ground; click to go to that time</source>
        <translation>La velocidad sobre el suelo del robot; haga clic para ir a ese momento</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>━ speed over ground (m/s)</source>
        <translation>━ velocidad sobre el suelo (m/s)</translation>
    </message>
    <message>
        <source>GNSS fix type and horizontal accuracy; click to go to that time</source>
        <translation>Tipo de fix GNSS y precisión horizontal; haga clic para ir a ese momento</translation>
    </message>
    <message>
        <source>accuracy (m)</source>
        <translation>precisión (m)</translation>
    </message>
    <message>
        <source>GNSS fix</source>
        <translation>Fix GNSS</translation>
    </message>
    <message>
        <source>Distance from the planned lane; click to go to that time</source>
        <translation>Distancia al carril planificado; haga clic para ir a ese momento</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>Cross-track error</source>
        <translation>Desvío lateral</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1565c0&apos;&gt;━&lt;/span&gt; distance from the planned lane (m, + right of it)</source>
        <translation>&lt;span style=&apos;color:#1565c0&apos;&gt;━&lt;/span&gt; distancia al carril planificado (m, + a su derecha)</translation>
    </message>
    <message>
        <source>Each frame&apos;s p(trash), the moving average, the thresholds and the pickup triggers; click to go to that time</source>
        <translation>La p(basura) de cada fotograma, la media móvil, los umbrales y los disparos de recogida; haga clic para ir a ese momento</translation>
    </message>
    <message>
        <source>p(trash)</source>
        <translation>p(basura)</translation>
    </message>
    <message>
        <source>Link loss and command round-trip times; click to go to that time</source>
        <translation>Pérdida del enlace y tiempos de ida y vuelta de las órdenes; haga clic para ir a ese momento</translation>
    </message>
    <message>
        <source>loss (%)</source>
        <translation>pérdida (%)</translation>
    </message>
    <message>
        <source>round trip (ms)</source>
        <translation>ida y vuelta (ms)</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Enlace</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;━&lt;/span&gt; frames lost (%, left) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;●&lt;/span&gt; command round trip: sent to acknowledged (ms, right)</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;━&lt;/span&gt; tramas perdidas (%, izquierda) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;●&lt;/span&gt; ida y vuelta de las órdenes: de enviada a confirmada (ms, derecha)</translation>
    </message>
    <message>
        <source>Cannot show the plots of trial %1: %2</source>
        <translation>No se pueden mostrar los gráficos del ensayo %1: %2</translation>
    </message>
    <message>
        <source>Trial %1 – %2, %3 since the first record</source>
        <translation>Ensayo %1 – %2, %3 desde el primer registro</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1565c0&apos;&gt;─&lt;/span&gt; per frame (thin) &amp;nbsp; ━ moving average of %1 (thick) &amp;nbsp; &lt;span style=&apos;color:#b33c00&apos;&gt;╌&lt;/span&gt; %2 frame is trash (dashed) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;‒·&lt;/span&gt; %3 pickup starts (dash-dot) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;▲&lt;/span&gt; pickup trigger (detection)%4</source>
        <translation>&lt;span style=&apos;color:#1565c0&apos;&gt;─&lt;/span&gt; por fotograma (fina) &amp;nbsp; ━ media móvil de %1 (gruesa) &amp;nbsp; &lt;span style=&apos;color:#b33c00&apos;&gt;╌&lt;/span&gt; %2 el fotograma es basura (discontinua) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;‒·&lt;/span&gt; %3 empieza la recogida (punto y raya) &amp;nbsp; &lt;span style=&apos;color:#c62828&apos;&gt;▲&lt;/span&gt; disparo de recogida (detección)%4</translation>
    </message>
    <message>
        <source> – thresholds not recorded: the paper&apos;s shown</source>
        <translation> – umbrales no registrados: se muestran los del artículo</translation>
    </message>
    <message>
        <source>%1 frame is trash</source>
        <translation>%1 el fotograma es basura</translation>
    </message>
    <message>
        <source>%1 pickup starts</source>
        <translation>%1 empieza la recogida</translation>
    </message>
    <message>
        <source>No positions recorded</source>
        <translation>No hay posiciones registradas</translation>
    </message>
    <message>
        <source>No fix type recorded (no GPS_RAW_INT)</source>
        <translation>No hay tipo de fix registrado (sin GPS_RAW_INT)</translation>
    </message>
    <message>
        <source>No cross-track error recorded (no NAV_CONTROLLER_OUTPUT)</source>
        <translation>No hay desvío lateral registrado (sin NAV_CONTROLLER_OUTPUT)</translation>
    </message>
    <message>
        <source>No camera frames classified</source>
        <translation>No hay fotogramas de cámara clasificados</translation>
    </message>
    <message>
        <source>No link statistics recorded</source>
        <translation>No hay estadísticas del enlace registradas</translation>
    </message>
    <message>
        <source>Showing %1–%2 s</source>
        <translation>Mostrando %1–%2 s</translation>
    </message>
    <message>
        <source>Open a trial to see its plots.</source>
        <translation>Abra un ensayo para ver sus gráficos.</translation>
    </message>
    <message>
        <source>At %1 s</source>
        <translation>A los %1 s</translation>
    </message>
    <message>
        <source>speed %1 m/s</source>
        <translation>velocidad %1 m/s</translation>
    </message>
    <message>
        <source>fix %1, accuracy %2 m</source>
        <translation>fix %1, precisión %2 m</translation>
    </message>
    <message>
        <source>cross-track %1 m</source>
        <translation>desvío lateral %1 m</translation>
    </message>
    <message>
        <source>p(trash) %1, average %2</source>
        <translation>p(basura) %1, media %2</translation>
    </message>
    <message>
        <source>loss %1 %</source>
        <translation>pérdida %1 %</translation>
    </message>
    <message>
        <source>fixed</source>
        <comment>RTK fixed, on the fix chart&apos;s axis</comment>
        <translation>fixed</translation>
    </message>
    <message>
        <source>float</source>
        <comment>RTK float, on the fix chart&apos;s axis</comment>
        <translation>float</translation>
    </message>
    <message>
        <source>━ fix type (thick step, left; fixed and float: RTK) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;╍╍&lt;/span&gt; horizontal accuracy (dashed, right, metres, logarithmic)</source>
        <translation>━ tipo de fix (escalón grueso, izquierda; fixed y float: RTK) &amp;nbsp; &lt;span style=&apos;color:#1565c0&apos;&gt;╍╍&lt;/span&gt; precisión horizontal (discontinua, derecha, metros, logarítmica)</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewTruthEditor</name>
    <message>
        <source>Ground truth (the operator&apos;s count after the trial)</source>
        <translation>Verdad de terreno (el recuento del operador tras el ensayo)</translation>
    </message>
    <message>
        <source>Litter items placed on (or found in) the field before the trial</source>
        <translation>Objetos de basura colocados en el campo (o encontrados en él) antes del ensayo</translation>
    </message>
    <message>
        <source>Items the robot&apos;s camera patch passed over (any part of them)</source>
        <translation>Objetos sobre los que pasó la zona de detección de la cámara del robot (cualquier parte de ellos)</translation>
    </message>
    <message>
        <source>Of those driven over, items the robot detected</source>
        <translation>De los pasados por encima, objetos que el robot detectó</translation>
    </message>
    <message>
        <source>Of those detected, items the rake picked up</source>
        <translation>De los detectados, objetos que el rastrillo recogió</translation>
    </message>
    <message>
        <source>Items gone from the field after the trial, however they were removed</source>
        <translation>Objetos que ya no estaban en el campo tras el ensayo, sin importar cómo se retiraron</translation>
    </message>
    <message>
        <source>Detections where there was no litter</source>
        <translation>Detecciones donde no había basura</translation>
    </message>
    <message>
        <source>Things that are not litter (leaves, stones) the rake picked up</source>
        <translation>Cosas que no son basura (hojas, piedras) que el rastrillo recogió</translation>
    </message>
    <message>
        <source>Items placed:</source>
        <translation>Objetos colocados:</translation>
    </message>
    <message>
        <source>Driven over:</source>
        <translation>Pasados por encima:</translation>
    </message>
    <message>
        <source>Detected (of driven over):</source>
        <translation>Detectados (de los pasados por encima):</translation>
    </message>
    <message>
        <source>Picked (of detected):</source>
        <translation>Recogidos (de los detectados):</translation>
    </message>
    <message>
        <source>Items collected in all:</source>
        <translation>Objetos retirados en total:</translation>
    </message>
    <message>
        <source>False detections:</source>
        <translation>Detecciones falsas:</translation>
    </message>
    <message>
        <source>Distractors picked:</source>
        <translation>Distractores recogidos:</translation>
    </message>
    <message>
        <source>Items one by one (optional; position in decimal degrees):</source>
        <translation>Objetos uno a uno (opcional; posición en grados decimales):</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>Latitud</translation>
    </message>
    <message>
        <source>Longitude</source>
        <translation>Longitud</translation>
    </message>
    <message>
        <source>Collected</source>
        <translation>Retirado</translation>
    </message>
    <message>
        <source>One row per item: what it is, where it lay (optional) and whether it was collected</source>
        <translation>Una fila por objeto: qué es, dónde estaba (opcional) y si se retiró</translation>
    </message>
    <message>
        <source>&amp;Add item</source>
        <translation>&amp;Añadir objeto</translation>
    </message>
    <message>
        <source>Add a row for one more item</source>
        <translation>Añadir una fila para un objeto más</translation>
    </message>
    <message>
        <source>&amp;Remove item</source>
        <translation>&amp;Quitar objeto</translation>
    </message>
    <message>
        <source>Remove the selected item&apos;s row</source>
        <translation>Quitar la fila del objeto seleccionado</translation>
    </message>
    <message>
        <source>&amp;Save ground truth</source>
        <translation>&amp;Guardar verdad de terreno</translation>
    </message>
    <message>
        <source>Write this count to the trial (it replaces an earlier count by the operator)</source>
        <translation>Escribir este recuento en el ensayo (sustituye un recuento anterior del operador)</translation>
    </message>
    <message>
        <source>Item %1: %2 “%3” is not a number.</source>
        <translation>Objeto %1: %2 «%3» no es un número.</translation>
    </message>
    <message>
        <source>latitude</source>
        <translation>latitud</translation>
    </message>
    <message>
        <source>longitude</source>
        <translation>longitud</translation>
    </message>
    <message>
        <source>Cannot save yet:</source>
        <translation>Aún no se puede guardar:</translation>
    </message>
    <message>
        <source>bottle</source>
        <translation>botella</translation>
    </message>
    <message>
        <source>collected</source>
        <translation>retirado</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::ReviewWindow</name>
    <message>
        <source>Parkbot — review trials</source>
        <translation>Parkbot — revisar ensayos</translation>
    </message>
    <message>
        <source>Double-click a trial or press Enter to replay it</source>
        <translation>Haga doble clic en un ensayo o pulse Intro para reproducirlo</translation>
    </message>
    <message>
        <source>No trial open: pick one in the table and press Enter</source>
        <translation>Ningún ensayo abierto: elija uno en la tabla y pulse Intro</translation>
    </message>
    <message>
        <source>Play or pause the replay (Space)</source>
        <translation>Reproducir o pausar la reproducción (Espacio)</translation>
    </message>
    <message>
        <source>❚❚ Pause</source>
        <translation>❚❚ Pausa</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>Replay speed: 0.1x to 50x real time</source>
        <translation>Velocidad de reproducción: de 0,1x a 50x el tiempo real</translation>
    </message>
    <message>
        <source>%1x</source>
        <translation>%1x</translation>
    </message>
    <message>
        <source>Replay time since the trial&apos;s start / the trial&apos;s length</source>
        <translation>Tiempo de reproducción desde el inicio del ensayo / duración del ensayo</translation>
    </message>
    <message>
        <source>The local time of day at the replay time</source>
        <translation>La hora local del día en el momento de la reproducción</translation>
    </message>
    <message>
        <source>at %1</source>
        <translation>a las %1</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Ir a</translation>
    </message>
    <message>
        <source>h:mm:ss</source>
        <translation>h:mm:ss</translation>
    </message>
    <message>
        <source>Time since the trial&apos;s start (h:mm:ss, m:ss or seconds); Enter jumps there</source>
        <translation>Tiempo desde el inicio del ensayo (h:mm:ss, m:ss o segundos); Intro salta allí</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Revisión</translation>
    </message>
    <message>
        <source>&amp;Trial</source>
        <translation>&amp;Ensayo</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>&amp;Abrir</translation>
    </message>
    <message>
        <source>Replay the trial selected in the table (Enter)</source>
        <translation>Reproducir el ensayo seleccionado en la tabla (Intro)</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>Ac&amp;tualizar</translation>
    </message>
    <message>
        <source>Read the list of trials again (F5)</source>
        <translation>Volver a leer la lista de ensayos (F5)</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportar</translation>
    </message>
    <message>
        <source>MAVLink telemetry log (QGroundControl, Mission Planner): every frame both ways</source>
        <translation>Registro de telemetría MAVLink (QGroundControl, Mission Planner): todas las tramas en ambos sentidos</translation>
    </message>
    <message>
        <source>A folder of CSV files, one per table, time first (PlotJuggler)</source>
        <translation>Una carpeta de archivos CSV, uno por tabla, con el tiempo primero (PlotJuggler)</translation>
    </message>
    <message>
        <source>The track, detections and pickups as GeoJSON (QGIS, geojson.io)</source>
        <translation>El recorrido, las detecciones y las recogidas como GeoJSON (QGIS, geojson.io)</translation>
    </message>
    <message>
        <source>An MCAP file with pose, classification, detection and event channels (Foxglove, Lichtblick)</source>
        <translation>Un archivo MCAP con canales de pose, clasificación, detección y eventos (Foxglove, Lichtblick)</translation>
    </message>
    <message>
        <source>Export as &amp;tlog...</source>
        <translation>Exportar como &amp;tlog...</translation>
    </message>
    <message>
        <source>Export as &amp;CSV...</source>
        <translation>Exportar como &amp;CSV...</translation>
    </message>
    <message>
        <source>Export as &amp;GeoJSON...</source>
        <translation>Exportar como &amp;GeoJSON...</translation>
    </message>
    <message>
        <source>Export as &amp;MCAP...</source>
        <translation>Exportar como &amp;MCAP...</translation>
    </message>
    <message>
        <source>&amp;Delete...</source>
        <translation>E&amp;liminar...</translation>
    </message>
    <message>
        <source>Delete the trial and everything recorded with it, after a confirmation</source>
        <translation>Eliminar el ensayo y todo lo registrado con él, tras una confirmación</translation>
    </message>
    <message>
        <source>&amp;Save notes</source>
        <translation>&amp;Guardar notas</translation>
    </message>
    <message>
        <source>Save the notes in the records database (Ctrl+S)</source>
        <translation>Guardar las notas en la base de datos de registros (Ctrl+S)</translation>
    </message>
    <message>
        <source>&amp;Notes</source>
        <translation>&amp;Notas</translation>
    </message>
    <message>
        <source>Show and edit the trial&apos;s notes</source>
        <translation>Mostrar y editar las notas del ensayo</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <source>Export the opened trial as tlog, CSV, GeoJSON or MCAP</source>
        <translation>Exportar el ensayo abierto como tlog, CSV, GeoJSON o MCAP</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Cerrar</translation>
    </message>
    <message>
        <source>Close the review window</source>
        <translation>Cerrar la ventana de revisión</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>Notes on this trial: weather, lawn, what went wrong...</source>
        <translation>Notas sobre este ensayo: tiempo, césped, qué salió mal...</translation>
    </message>
    <message>
        <source>The opened trial&apos;s notes, saved in the records database (Ctrl+S)</source>
        <translation>Las notas del ensayo abierto, guardadas en la base de datos de registros (Ctrl+S)</translation>
    </message>
    <message>
        <source>Save notes</source>
        <translation>Guardar notas</translation>
    </message>
    <message>
        <source>Could not read the list of trials: %1</source>
        <translation>No se pudo leer la lista de ensayos: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n trials</source>
        <translation>
            <numerusform>%n ensayo</numerusform>
            <numerusform>%n ensayos</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a trial in the table first</source>
        <translation>Seleccione primero un ensayo en la tabla</translation>
    </message>
    <message>
        <source>No trial open</source>
        <translation>Ningún ensayo abierto</translation>
    </message>
    <message>
        <source>Trial %1 · %2 · %3 · %4 · started %5</source>
        <translation>Ensayo %1 · %2 · %3 · %4 · iniciado %5</translation>
    </message>
    <message>
        <source>(no field)</source>
        <translation>(sin campo)</translation>
    </message>
    <message>
        <source>(unknown robot)</source>
        <translation>(robot desconocido)</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>▶ Play</source>
        <translation>▶ Reproducir</translation>
    </message>
    <message>
        <source>Review trials</source>
        <translation>Revisar ensayos</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a time: type h:mm:ss, m:ss or seconds since the start</source>
        <translation>&apos;%1&apos; no es una hora: escriba h:mm:ss, m:ss o segundos desde el inicio</translation>
    </message>
    <message>
        <source>Folder for the CSV files of trial %1</source>
        <translation>Carpeta para los archivos CSV del ensayo %1</translation>
    </message>
    <message>
        <source>Export trial %1 as tlog</source>
        <translation>Exportar el ensayo %1 como tlog</translation>
    </message>
    <message>
        <source>Telemetry logs (*.tlog)</source>
        <translation>Registros de telemetría (*.tlog)</translation>
    </message>
    <message>
        <source>Export trial %1 as GeoJSON</source>
        <translation>Exportar el ensayo %1 como GeoJSON</translation>
    </message>
    <message>
        <source>GeoJSON (*.geojson *.json)</source>
        <translation>GeoJSON (*.geojson *.json)</translation>
    </message>
    <message>
        <source>Export trial %1 as MCAP</source>
        <translation>Exportar el ensayo %1 como MCAP</translation>
    </message>
    <message>
        <source>MCAP (*.mcap)</source>
        <translation>MCAP (*.mcap)</translation>
    </message>
    <message>
        <source>Open a trial before exporting it</source>
        <translation>Abra un ensayo antes de exportarlo</translation>
    </message>
    <message numerus="yes">
        <source>Trial %1 exported as %2 to %3 (%n rows)</source>
        <translation>
            <numerusform>Ensayo %1 exportado como %2 a %3 (%n fila)</numerusform>
            <numerusform>Ensayo %1 exportado como %2 a %3 (%n filas)</numerusform>
        </translation>
    </message>
    <message>
        <source>Export of trial %1 failed: %2</source>
        <translation>Falló la exportación del ensayo %1: %2</translation>
    </message>
    <message>
        <source>Could not read trial %1: %2</source>
        <translation>No se pudo leer el ensayo %1: %2</translation>
    </message>
    <message>
        <source>Trial %1 is still being recorded; it can be deleted once it has ended.</source>
        <translation>El ensayo %1 aún se está registrando; se podrá eliminar cuando haya terminado.</translation>
    </message>
    <message>
        <source>Delete trial %1?</source>
        <translation>¿Eliminar el ensayo %1?</translation>
    </message>
    <message>
        <source>Delete trial %1 (%2, %3, started %4 UTC) and everything recorded with it?

This cannot be undone; export it first to keep a copy.</source>
        <translation>¿Eliminar el ensayo %1 (%2, %3, iniciado %4 UTC) y todo lo registrado con él?

Esto no se puede deshacer; expórtelo antes para conservar una copia.</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Could not delete trial %1: %2</source>
        <translation>No se pudo eliminar el ensayo %1: %2</translation>
    </message>
    <message>
        <source>Trial %1 deleted</source>
        <translation>Ensayo %1 eliminado</translation>
    </message>
    <message>
        <source>Could not save the notes of trial %1: %2</source>
        <translation>No se pudieron guardar las notas del ensayo %1: %2</translation>
    </message>
    <message>
        <source>Notes of trial %1 saved</source>
        <translation>Notas del ensayo %1 guardadas</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TimelineWidget</name>
    <message>
        <source>Replay timeline</source>
        <translation>Línea de tiempo de la reproducción</translation>
    </message>
    <message>
        <source>Click or drag to seek; click an event marker to jump to it.
Space: play or pause · Left/Right: 1 s · Shift+Left/Right: 10 s · Home/End</source>
        <translation>Haga clic o arrastre para desplazarse; haga clic en un marcador de evento para saltar a él.
Espacio: reproducir o pausar · Izquierda/Derecha: 1 s · Mayús+Izquierda/Derecha: 10 s · Inicio/Fin</translation>
    </message>
    <message>
        <source>No trial open</source>
        <translation>Ningún ensayo abierto</translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation>%1  %2</translation>
    </message>
    <message numerus="yes">
        <source>... and %n more</source>
        <translation>
            <numerusform>... y %n más</numerusform>
            <numerusform>... y %n más</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 — click to go there</source>
        <translation>%1 — haga clic para ir allí</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TrialFiguresWidget</name>
    <message>
        <source>Table IV figures</source>
        <translation>Cifras de la Tabla IV</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Etapa</translation>
    </message>
    <message>
        <source>Counted</source>
        <translation>Contados</translation>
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
        <translation>Las cifras del artículo; están anidadas: pasados por encima ⊇ detectados ⊇ recogidos</translation>
    </message>
    <message>
        <source>Navigation</source>
        <translation>Navegación</translation>
    </message>
    <message>
        <source>Detection</source>
        <translation>Detección</translation>
    </message>
    <message>
        <source>Pickup</source>
        <translation>Recogida</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Total</translation>
    </message>
    <message>
        <source>driven over / items</source>
        <translation>pasados por encima / objetos</translation>
    </message>
    <message>
        <source>detected / driven over</source>
        <translation>detectados / pasados por encima</translation>
    </message>
    <message>
        <source>picked / detected</source>
        <translation>recogidos / detectados</translation>
    </message>
    <message>
        <source>picked / items</source>
        <translation>recogidos / objetos</translation>
    </message>
    <message>
        <source>Also:</source>
        <translation>Además:</translation>
    </message>
    <message>
        <source>Truth:</source>
        <translation>Verdad de terreno:</translation>
    </message>
    <message>
        <source>So far:</source>
        <translation>Hasta ahora:</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Ensayo</translation>
    </message>
    <message>
        <source>Outcome:</source>
        <translation>Resultado:</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>Duración:</translation>
    </message>
    <message>
        <source>Field:</source>
        <translation>Campo:</translation>
    </message>
    <message>
        <source>Robot:</source>
        <translation>Robot:</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>Operador:</translation>
    </message>
    <message>
        <source>Started (UTC):</source>
        <translation>Inicio (UTC):</translation>
    </message>
    <message>
        <source>Ended (UTC):</source>
        <translation>Fin (UTC):</translation>
    </message>
    <message>
        <source>Software:</source>
        <translation>Software:</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Modelo:</translation>
    </message>
    <message>
        <source>Thresholds:</source>
        <translation>Umbrales:</translation>
    </message>
    <message>
        <source>Go to the start</source>
        <translation>Ir al inicio</translation>
    </message>
    <message>
        <source>Move the replay to the trial&apos;s first record</source>
        <translation>Llevar la reproducción al primer registro del ensayo</translation>
    </message>
    <message>
        <source>Go to the end</source>
        <translation>Ir al final</translation>
    </message>
    <message>
        <source>Move the replay to the trial&apos;s last record</source>
        <translation>Llevar la reproducción al último registro del ensayo</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>The operator&apos;s notes on this trial (weather, grass, what went wrong)</source>
        <translation>Las notas del operador sobre este ensayo (tiempo, césped, qué salió mal)</translation>
    </message>
    <message>
        <source>Save &amp;notes</source>
        <translation>Guardar &amp;notas</translation>
    </message>
    <message>
        <source>Write the notes to the trial</source>
        <translation>Escribir las notas en el ensayo</translation>
    </message>
    <message>
        <source>Open a trial to edit its ground truth and notes.</source>
        <translation>Abra un ensayo para editar su verdad de terreno y sus notas.</translation>
    </message>
    <message>
        <source>The records database is open read-only here: ground truth and notes cannot be saved.</source>
        <translation>La base de datos de registros está abierta aquí en solo lectura: no se pueden guardar la verdad de terreno ni las notas.</translation>
    </message>
    <message>
        <source>Cannot show trial %1: %2</source>
        <translation>No se puede mostrar el ensayo %1: %2</translation>
    </message>
    <message>
        <source>%1 robot time (armed to end); %2 recorded</source>
        <translation>%1 de tiempo del robot (del armado al final); %2 registrados</translation>
    </message>
    <message>
        <source>%1 (version id %2)</source>
        <translation>%1 (id de versión %2)</translation>
    </message>
    <message>
        <source>still recording</source>
        <translation>aún registrándose</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>%1 removed outside the chain (not in total) · %2 false detections · %3 distractors picked</source>
        <translation>%1 retirados fuera de la cadena (no en el total) · %2 detecciones falsas · %3 distractores recogidos</translation>
    </message>
    <message>
        <source>at %1 s: %2 of %3 detections, %4 of %5 pickups</source>
        <translation>a los %1 s: %2 de %3 detecciones, %4 de %5 recogidas</translation>
    </message>
    <message>
        <source>The notes were not saved: %1</source>
        <translation>Las notas no se guardaron: %1</translation>
    </message>
    <message>
        <source>✔ Notes saved at %1</source>
        <translation>✔ Notas guardadas a las %1</translation>
    </message>
    <message>
        <source>The ground truth was not saved: %1</source>
        <translation>La verdad de terreno no se guardó: %1</translation>
    </message>
    <message>
        <source>Ground truth saved at %1; the figures above use it.</source>
        <translation>Verdad de terreno guardada a las %1; las cifras de arriba la usan.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TrialsFilterBar</name>
    <message>
        <source>Show only the trials on this field</source>
        <translation>Mostrar solo los ensayos en este campo</translation>
    </message>
    <message>
        <source>Show only the trials of this robot</source>
        <translation>Mostrar solo los ensayos de este robot</translation>
    </message>
    <message>
        <source>Show only the trials that ended this way</source>
        <translation>Mostrar solo los ensayos que terminaron así</translation>
    </message>
    <message>
        <source>Any outcome</source>
        <translation>Cualquier resultado</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Desde</translation>
    </message>
    <message>
        <source>Only trials started on or after this day (local time)</source>
        <translation>Solo los ensayos iniciados este día o después (hora local)</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Hasta</translation>
    </message>
    <message>
        <source>Only trials started on or before this day (local time)</source>
        <translation>Solo los ensayos iniciados este día o antes (hora local)</translation>
    </message>
    <message>
        <source>Clear filters</source>
        <translation>Borrar filtros</translation>
    </message>
    <message>
        <source>Show every trial again</source>
        <translation>Mostrar de nuevo todos los ensayos</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Any field</source>
        <translation>Cualquier campo</translation>
    </message>
    <message>
        <source>Any robot</source>
        <translation>Cualquier robot</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::review::TrialsTableModel</name>
    <message>
        <source>recording</source>
        <translation>registrando</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>completado</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abortado</translation>
    </message>
    <message>
        <source>e-stopped</source>
        <translation>detenido por emergencia</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fallido</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrumpido</translation>
    </message>
    <message>
        <source>(no field)</source>
        <translation>(sin campo)</translation>
    </message>
    <message>
        <source>(unknown)</source>
        <translation>(desconocido)</translation>
    </message>
    <message>
        <source>%1 of %2 items driven over</source>
        <translation>Se pasó por encima de %1 de %2 objetos</translation>
    </message>
    <message>
        <source>%1 of %2 items driven over were detected</source>
        <translation>Se detectaron %1 de los %2 objetos pasados por encima</translation>
    </message>
    <message>
        <source>%1 of %2 detected items were picked</source>
        <translation>Se recogieron %1 de los %2 objetos detectados</translation>
    </message>
    <message>
        <source>%1 of %2 items picked; %3 removed outside the chain</source>
        <translation>Se recogieron %1 de %2 objetos; %3 retirados fuera de la cadena</translation>
    </message>
    <message>
        <source>Started %1 UTC</source>
        <translation>Iniciado %1 UTC</translation>
    </message>
    <message>
        <source>No ground truth recorded for this trial</source>
        <translation>No hay verdad de terreno registrada para este ensayo</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Duración</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Resultado</translation>
    </message>
    <message>
        <source>Nav.</source>
        <translation>Nav.</translation>
    </message>
    <message>
        <source>Det.</source>
        <translation>Det.</translation>
    </message>
    <message>
        <source>Pick</source>
        <translation>Recog.</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Total</translation>
    </message>
    <message>
        <source>Local time the trial started</source>
        <translation>Hora local de inicio del ensayo</translation>
    </message>
    <message>
        <source>Robot time from arming to the end (h:mm:ss)</source>
        <translation>Tiempo del robot desde el armado hasta el final (h:mm:ss)</translation>
    </message>
    <message>
        <source>Table IV navigation: items driven over of items placed</source>
        <translation>Navegación de la Tabla IV: objetos pasados por encima de los objetos colocados</translation>
    </message>
    <message>
        <source>Table IV detection: items detected of items driven over</source>
        <translation>Detección de la Tabla IV: objetos detectados de los pasados por encima</translation>
    </message>
    <message>
        <source>Table IV pickup: items picked of items detected</source>
        <translation>Recogida de la Tabla IV: objetos recogidos de los detectados</translation>
    </message>
    <message>
        <source>Table IV: items picked of items placed</source>
        <translation>Tabla IV: objetos recogidos de los objetos colocados</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::rtk::BoundaryRecorderWidget</name>
    <message>
        <source>&amp;Start recording</source>
        <translation>&amp;Iniciar grabación</translation>
    </message>
    <message>
        <source>Start a new boundary: then drive the robot by hand along the edge</source>
        <translation>Iniciar un límite nuevo: después conduzca el robot a mano a lo largo del borde</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <source>Stop taking points (e.g. to drive around a tree); press again to resume</source>
        <translation>Dejar de tomar puntos (p. ej. para rodear un árbol); pulse de nuevo para reanudar</translation>
    </message>
    <message>
        <source>&amp;Undo %1 m</source>
        <translation>&amp;Deshacer %1 m</translation>
    </message>
    <message numerus="yes">
        <source>Remove the last %n point(s)</source>
        <translation>
            <numerusform>Quitar el último punto (%n)</numerusform>
            <numerusform>Quitar los últimos %n puntos</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Close ring</source>
        <translation>&amp;Cerrar anillo</translation>
    </message>
    <message>
        <source>Join the last point to the first and open the ring in the field editor</source>
        <translation>Unir el último punto con el primero y abrir el anillo en el editor de campos</translation>
    </message>
    <message>
        <source>Cannot close the ring: %1</source>
        <translation>No se puede cerrar el anillo: %1</translation>
    </message>
    <message>
        <source>&amp;Restart</source>
        <translation>&amp;Reiniciar</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>Re&amp;anudar</translation>
    </message>
    <message>
        <source>Points: %1   Length: %2 m</source>
        <translation>Puntos: %1   Longitud: %2 m</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::rtk::RtcmMessageTableModel</name>
    <message>
        <source>GPS L1 observations</source>
        <translation>Observaciones GPS L1</translation>
    </message>
    <message>
        <source>GPS L1/L2 observations</source>
        <translation>Observaciones GPS L1/L2</translation>
    </message>
    <message>
        <source>Station position</source>
        <translation>Posición de la estación</translation>
    </message>
    <message>
        <source>Station position + height</source>
        <translation>Posición de la estación + altura</translation>
    </message>
    <message>
        <source>Antenna description</source>
        <translation>Descripción de la antena</translation>
    </message>
    <message>
        <source>GLONASS L1 observations</source>
        <translation>Observaciones GLONASS L1</translation>
    </message>
    <message>
        <source>GLONASS L1/L2 observations</source>
        <translation>Observaciones GLONASS L1/L2</translation>
    </message>
    <message>
        <source>System parameters</source>
        <translation>Parámetros del sistema</translation>
    </message>
    <message>
        <source>GPS ephemeris</source>
        <translation>Efemérides GPS</translation>
    </message>
    <message>
        <source>GLONASS ephemeris</source>
        <translation>Efemérides GLONASS</translation>
    </message>
    <message>
        <source>Receiver and antenna</source>
        <translation>Receptor y antena</translation>
    </message>
    <message>
        <source>BeiDou ephemeris</source>
        <translation>Efemérides BeiDou</translation>
    </message>
    <message>
        <source>QZSS ephemeris</source>
        <translation>Efemérides QZSS</translation>
    </message>
    <message>
        <source>Galileo ephemeris</source>
        <translation>Efemérides Galileo</translation>
    </message>
    <message>
        <source>GLONASS code-phase biases</source>
        <translation>Sesgos de código-fase GLONASS</translation>
    </message>
    <message>
        <source>%1 MSM%2</source>
        <translation>%1 MSM%2</translation>
    </message>
    <message>
        <source>Proprietary</source>
        <translation>Propietario</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>Otro</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nunca</translation>
    </message>
    <message>
        <source>RTCM %1 (%2): %3 received, %4 with a bad CRC</source>
        <translation>RTCM %1 (%2): %3 recibidos, %4 con CRC erróneo</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Mensaje</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>Cantidad</translation>
    </message>
    <message>
        <source>Rate (Hz)</source>
        <translation>Frecuencia (Hz)</translation>
    </message>
    <message>
        <source>Last (s ago)</source>
        <translation>Último (hace s)</translation>
    </message>
    <message>
        <source>CRC errors</source>
        <translation>Errores de CRC</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::rtk::RtkPanel</name>
    <message>
        <source>caster host, e.g. rtk2go.com</source>
        <translation>host del caster, p. ej. rtk2go.com</translation>
    </message>
    <message>
        <source>The NTRIP caster&apos;s host name or address</source>
        <translation>El nombre de host o la dirección del caster NTRIP</translation>
    </message>
    <message>
        <source>The caster&apos;s TCP port (2101 by convention)</source>
        <translation>El puerto TCP del caster (2101 por convención)</translation>
    </message>
    <message>
        <source>User name for the caster (Basic authentication)</source>
        <translation>Nombre de usuario para el caster (autenticación básica)</translation>
    </message>
    <message>
        <source>Password for the caster</source>
        <translation>Contraseña para el caster</translation>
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
        <translation>Versión del protocolo; los casters antiguos (y str2str de RTKLIB) hablan NTRIP 1</translation>
    </message>
    <message>
        <source>&amp;List mountpoints</source>
        <translation>&amp;Listar puntos de montaje</translation>
    </message>
    <message>
        <source>Ask the caster for its source table</source>
        <translation>Pedir al caster su tabla de fuentes</translation>
    </message>
    <message>
        <source>Mountpoint</source>
        <translation>Punto de montaje</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>Formato</translation>
    </message>
    <message>
        <source>Systems</source>
        <translation>Sistemas</translation>
    </message>
    <message>
        <source>Country</source>
        <translation>País</translation>
    </message>
    <message>
        <source>Needs GGA</source>
        <translation>Necesita GGA</translation>
    </message>
    <message>
        <source>The caster&apos;s streams; pick one to connect to</source>
        <translation>Los flujos del caster; elija uno para conectarse</translation>
    </message>
    <message>
        <source>The stream to receive; chosen from the list or typed</source>
        <translation>El flujo que recibir; elegido de la lista o escrito</translation>
    </message>
    <message>
        <source>Send the robot&apos;s position (&amp;GGA)</source>
        <translation>Enviar la posición del robot (&amp;GGA)</translation>
    </message>
    <message>
        <source>Network casters need the rover&apos;s position to compute corrections for it</source>
        <translation>Los casters de red necesitan la posición del rover para calcular sus correcciones</translation>
    </message>
    <message>
        <source>Robot position: unknown (no GGA until the robot reports a fix)</source>
        <translation>Posición del robot: desconocida (sin GGA hasta que el robot informe de un fix)</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Conectar</translation>
    </message>
    <message>
        <source>Receive the chosen stream and relay it to the robot</source>
        <translation>Recibir el flujo elegido y retransmitirlo al robot</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <source>Stop receiving corrections</source>
        <translation>Dejar de recibir correcciones</translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation>No conectado</translation>
    </message>
    <message>
        <source>Relayed to the robot: 0 B/s</source>
        <translation>Retransmitido al robot: 0 B/s</translation>
    </message>
    <message>
        <source>Each RTCM message type in the stream: how many, how often, how long since the last one</source>
        <translation>Cada tipo de mensaje RTCM del flujo: cuántos, con qué frecuencia, cuánto desde el último</translation>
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
        <translation>&amp;Puerto:</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;Usuario:</translation>
    </message>
    <message>
        <source>Pass&amp;word:</source>
        <translation>Contra&amp;seña:</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protocolo:</translation>
    </message>
    <message>
        <source>&amp;Mountpoint:</source>
        <translation>Punto de &amp;montaje:</translation>
    </message>
    <message>
        <source>Could not list the mountpoints: %1</source>
        <translation>No se pudieron listar los puntos de montaje: %1</translation>
    </message>
    <message>
        <source>Asking %1:%2 for its mountpoints...</source>
        <translation>Pidiendo a %1:%2 sus puntos de montaje...</translation>
    </message>
    <message>
        <source>Robot position: %1, %2 (%3)</source>
        <translation>Posición del robot: %1, %2 (%3)</translation>
    </message>
    <message>
        <source>sent as GGA</source>
        <translation>enviada como GGA</translation>
    </message>
    <message>
        <source>not sent</source>
        <translation>no enviada</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <source>The caster lists no mountpoints</source>
        <translation>El caster no lista ningún punto de montaje</translation>
    </message>
    <message>
        <source>Mountpoints listed: %1. Pick one and Connect.</source>
        <translation>Puntos de montaje listados: %1. Elija uno y pulse Conectar.</translation>
    </message>
    <message>
        <source>Relayed to the robot: %1 B/s (%2 messages, %3 kB); last %4; CRC errors %5</source>
        <translation>Retransmitido al robot: %1 B/s (%2 mensajes, %3 kB); último %4; errores de CRC %5</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>hace %1 s</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>ninguno aún</translation>
    </message>
    <message>
        <source>⚠ CORRECTIONS STOPPED, now resuming: %1 s of steady data (clears after %2 s)</source>
        <translation>⚠ CORRECCIONES DETENIDAS, reanudándose: %1 s de datos estables (se borra tras %2 s)</translation>
    </message>
    <message>
        <source>⚠ CORRECTIONS STOPPED: none for %1 s. The robot loses RTK fixed soon.</source>
        <translation>⚠ CORRECCIONES DETENIDAS: ninguna durante %1 s. El robot perderá pronto el RTK fixed.</translation>
    </message>
    <message>
        <source>⚠ CORRECTIONS STOPPED: %1</source>
        <translation>⚠ CORRECCIONES DETENIDAS: %1</translation>
    </message>
    <message>
        <source>⚠ NO CORRECTIONS from the caster for %1 s: check host, port and mountpoint.</source>
        <translation>⚠ SIN CORRECCIONES del caster desde hace %1 s: compruebe host, puerto y punto de montaje.</translation>
    </message>
    <message>
        <source>⚠ NO CORRECTIONS from the caster yet: %1</source>
        <translation>⚠ TODAVÍA SIN CORRECCIONES del caster: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::security::SigningDialog</name>
    <message>
        <source>Link security: MAVLink signing</source>
        <translation>Seguridad del enlace: firma MAVLink</translation>
    </message>
    <message>
        <source>With a signing key every frame on the link is signed, and the robot refuses commands that are not signed with the same key. Put the key on the robot as a key file, or type the passphrase into the other tool. On the robot:
    parkbot-onboard --signing-key FILE</source>
        <translation>Con una clave de firma, cada trama del enlace se firma y el robot rechaza las órdenes que no estén firmadas con la misma clave. Ponga la clave en el robot como archivo de clave, o escriba la frase de paso en la otra herramienta. En el robot:
    parkbot-onboard --signing-key ARCHIVO</translation>
    </message>
    <message>
        <source>type a passphrase, or press Generate</source>
        <translation>escriba una frase de paso, o pulse Generar</translation>
    </message>
    <message>
        <source>The key is the SHA-256 of this ASCII passphrase, as MAVProxy and Mission Planner derive it</source>
        <translation>La clave es el SHA-256 de esta frase de paso ASCII, tal como la derivan MAVProxy y Mission Planner</translation>
    </message>
    <message>
        <source>&amp;Generate passphrase</source>
        <translation>&amp;Generar frase de paso</translation>
    </message>
    <message>
        <source>A random passphrase of 30 letters and digits (about 149 bits)</source>
        <translation>Una frase de paso aleatoria de 30 letras y dígitos (unos 149 bits)</translation>
    </message>
    <message>
        <source>New &amp;random key</source>
        <translation>Nueva clave &amp;aleatoria</translation>
    </message>
    <message>
        <source>32 random bytes from the operating system (no passphrase form)</source>
        <translation>32 bytes aleatorios del sistema operativo (sin forma de frase de paso)</translation>
    </message>
    <message>
        <source>64 hex digits</source>
        <translation>64 dígitos hexadecimales</translation>
    </message>
    <message>
        <source>The 32-byte key in hex, as the key file holds it; paste a key here to use it</source>
        <translation>La clave de 32 bytes en hexadecimal, como la guarda el archivo de clave; pegue aquí una clave para usarla</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>Compare with the fingerprint the robot&apos;s key gives: the same key gives the same one</source>
        <translation>Compárela con la huella que da la clave del robot: la misma clave da la misma huella</translation>
    </message>
    <message>
        <source>Refuse &amp;unsigned frames (recommended)</source>
        <translation>Rechazar tramas sin &amp;firmar (recomendado)</translation>
    </message>
    <message>
        <source>Off: frames without a signature are still accepted (like --signing-allow-unsigned)</source>
        <translation>Desactivado: las tramas sin firma se siguen aceptando (como --signing-allow-unsigned)</translation>
    </message>
    <message>
        <source>&amp;Save key file...</source>
        <translation>&amp;Guardar archivo de clave...</translation>
    </message>
    <message>
        <source>Writes the key file (64 hex digits, readable only by you) to copy onto the robot</source>
        <translation>Escribe el archivo de clave (64 dígitos hexadecimales, legible solo por usted) para copiarlo al robot</translation>
    </message>
    <message>
        <source>&amp;Load key file...</source>
        <translation>&amp;Cargar archivo de clave...</translation>
    </message>
    <message>
        <source>Reads a key file made here or by parkbot</source>
        <translation>Lee un archivo de clave creado aquí o por parkbot</translation>
    </message>
    <message>
        <source>&amp;No signing</source>
        <translation>Si&amp;n firma</translation>
    </message>
    <message>
        <source>Remove the key from this connection (anyone on the link may command the robot)</source>
        <translation>Quitar la clave de esta conexión (cualquiera en el enlace podrá dar órdenes al robot)</translation>
    </message>
    <message>
        <source>&amp;Attach to connection</source>
        <translation>Asociar a la &amp;conexión</translation>
    </message>
    <message>
        <source>Use this key on the connection and remember it with the connection</source>
        <translation>Usar esta clave en la conexión y recordarla con la conexión</translation>
    </message>
    <message>
        <source>Passphrase:</source>
        <translation>Frase de paso:</translation>
    </message>
    <message>
        <source>Key (hex):</source>
        <translation>Clave (hex):</translation>
    </message>
    <message>
        <source>Fingerprint:</source>
        <translation>Huella:</translation>
    </message>
    <message>
        <source>Save signing key file</source>
        <translation>Guardar archivo de clave de firma</translation>
    </message>
    <message>
        <source>Key files (*.key);;All files (*)</source>
        <translation>Archivos de clave (*.key);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Load signing key file</source>
        <translation>Cargar archivo de clave de firma</translation>
    </message>
    <message>
        <source>the connection&apos;s signing setting</source>
        <translation>la configuración de firma de la conexión</translation>
    </message>
    <message>
        <source>the connection&apos;s key</source>
        <translation>la clave de la conexión</translation>
    </message>
    <message>
        <source>a new random key (no passphrase form: copy the key file)</source>
        <translation>una clave aleatoria nueva (sin forma de frase de paso: copie el archivo de clave)</translation>
    </message>
    <message>
        <source>the passphrase</source>
        <translation>la frase de paso</translation>
    </message>
    <message>
        <source>the key</source>
        <translation>la clave</translation>
    </message>
    <message>
        <source>the key typed in</source>
        <translation>la clave escrita</translation>
    </message>
    <message>
        <source>There is no key to save: generate a passphrase or a random key first.</source>
        <translation>No hay ninguna clave que guardar: genere primero una frase de paso o una clave aleatoria.</translation>
    </message>
    <message>
        <source>Saved %1 (readable only by you). On the robot: parkbot-onboard --signing-key %1</source>
        <translation>Guardado %1 (legible solo por usted). En el robot: parkbot-onboard --signing-key %1</translation>
    </message>
    <message>
        <source>the file %1</source>
        <translation>el archivo %1</translation>
    </message>
    <message>
        <source>none (signing off)</source>
        <translation>ninguna (firma desactivada)</translation>
    </message>
    <message>
        <source>Key from %1.</source>
        <translation>Clave de %1.</translation>
    </message>
    <message>
        <source>No key: the link is not signed and anyone on it may command the robot.</source>
        <translation>Sin clave: el enlace no está firmado y cualquiera en él puede dar órdenes al robot.</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Error: %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::security::SigningStatusIndicator</name>
    <message>
        <source>Link NOT signed</source>
        <translation>Enlace NO firmado</translation>
    </message>
    <message>
        <source>Link signed</source>
        <translation>Enlace firmado</translation>
    </message>
    <message>
        <source>Link signed (unsigned accepted)</source>
        <translation>Enlace firmado (se aceptan sin firmar)</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>rechazadas: %1</translation>
    </message>
    <message>
        <source>MAVLink 2 signing. %1
Rejected frames: %2 unsigned, %3 bad signature (another key), %4 replayed or too old.
Signed frames received: %5.</source>
        <translation>Firma MAVLink 2. %1
Tramas rechazadas: %2 sin firmar, %3 con firma errónea (otra clave), %4 repetidas o demasiado antiguas.
Tramas firmadas recibidas: %5.</translation>
    </message>
    <message>
        <source>Frames are signed; unsigned ones are refused.</source>
        <translation>Las tramas se firman; las no firmadas se rechazan.</translation>
    </message>
    <message>
        <source>Frames are signed; unsigned ones are still accepted.</source>
        <translation>Las tramas se firman; las no firmadas aún se aceptan.</translation>
    </message>
    <message>
        <source>No key: anyone on the link may command the robot.</source>
        <translation>Sin clave: cualquiera en el enlace puede dar órdenes al robot.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::DrawRingTool</name>
    <message>
        <source>boundary</source>
        <translation>límite</translation>
    </message>
    <message>
        <source>obstacle</source>
        <translation>obstáculo</translation>
    </message>
    <message>
        <source>Drawing the %1: click to place vertex %2 (at least 3); Backspace removes the last, Esc cancels.</source>
        <translation>Dibujando %1: haga clic para colocar el vértice %2 (al menos 3); Retroceso quita el último, Esc cancela.</translation>
    </message>
    <message>
        <source>Drawing the %1: %2 vertices. Click for more; double-click or Enter closes it; Backspace removes the last, Esc cancels.</source>
        <translation>Dibujando %1: %2 vértices. Haga clic para más; doble clic o Intro lo cierra; Retroceso quita el último, Esc cancela.</translation>
    </message>
    <message>
        <source>A ring needs at least 3 vertices (%1 placed).</source>
        <translation>Un anillo necesita al menos 3 vértices (%1 colocados).</translation>
    </message>
    <message>
        <source>Obstacle %1</source>
        <translation>Obstáculo %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::EditTool</name>
    <message>
        <source>vertex %1 of %2</source>
        <translation>vértice %1 de %2</translation>
    </message>
    <message>
        <source>Vertex %1 of %2 selected: drag to move, Delete removes it, Enter types its coordinates.</source>
        <translation>Vértice %1 de %2 seleccionado: arrastre para moverlo, Supr lo elimina, Intro permite escribir sus coordenadas.</translation>
    </message>
    <message>
        <source>Drag a square to move a vertex, a &quot;+&quot; to add one, the centre handle to move a ring; right-click a vertex for more.</source>
        <translation>Arrastre un cuadrado para mover un vértice, un &quot;+&quot; para añadir uno, el asa central para mover un anillo; clic derecho en un vértice para más.</translation>
    </message>
    <message>
        <source>%1 keeps its last 3 vertices: a ring cannot have fewer.</source>
        <translation>%1 conserva sus 3 últimos vértices: un anillo no puede tener menos.</translation>
    </message>
    <message>
        <source>&amp;Delete vertex</source>
        <translation>&amp;Eliminar vértice</translation>
    </message>
    <message>
        <source>A ring keeps at least 3 vertices</source>
        <translation>Un anillo conserva al menos 3 vértices</translation>
    </message>
    <message>
        <source>&amp;Type coordinates…</source>
        <translation>Escribir &amp;coordenadas…</translation>
    </message>
    <message>
        <source>Delete &amp;obstacle</source>
        <translation>Eliminar &amp;obstáculo</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::FieldCommands</name>
    <message>
        <source>Draw obstacle</source>
        <translation>Dibujar obstáculo</translation>
    </message>
    <message>
        <source>Delete obstacle</source>
        <translation>Eliminar obstáculo</translation>
    </message>
    <message>
        <source>Rename field</source>
        <translation>Renombrar campo</translation>
    </message>
    <message>
        <source>Move vertex</source>
        <translation>Mover vértice</translation>
    </message>
    <message>
        <source>Insert vertex</source>
        <translation>Insertar vértice</translation>
    </message>
    <message>
        <source>Delete vertex</source>
        <translation>Eliminar vértice</translation>
    </message>
    <message>
        <source>Move boundary</source>
        <translation>Mover límite</translation>
    </message>
    <message>
        <source>Move obstacle</source>
        <translation>Mover obstáculo</translation>
    </message>
    <message>
        <source>Draw boundary</source>
        <translation>Dibujar límite</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::FieldEditorController</name>
    <message>
        <source>&amp;New Field</source>
        <translation>&amp;Nuevo campo</translation>
    </message>
    <message>
        <source>Start a new field and draw its boundary on the map</source>
        <translation>Empezar un campo nuevo y dibujar su límite en el mapa</translation>
    </message>
    <message>
        <source>&amp;Edit Field</source>
        <translation>&amp;Editar campo</translation>
    </message>
    <message>
        <source>Enter edit mode: only then can the map change the field</source>
        <translation>Entrar en modo de edición: solo entonces el mapa puede cambiar el campo</translation>
    </message>
    <message>
        <source>&amp;Save Edits</source>
        <translation>&amp;Guardar cambios</translation>
    </message>
    <message>
        <source>Keep the changes and leave edit mode</source>
        <translation>Conservar los cambios y salir del modo de edición</translation>
    </message>
    <message>
        <source>&amp;Cancel Edits</source>
        <translation>&amp;Cancelar cambios</translation>
    </message>
    <message>
        <source>Throw the changes away and leave edit mode</source>
        <translation>Descartar los cambios y salir del modo de edición</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>Undo the last change of the field</source>
        <translation>Deshacer el último cambio del campo</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>Redo the change undone last</source>
        <translation>Rehacer el último cambio deshecho</translation>
    </message>
    <message>
        <source>Draw &amp;Boundary</source>
        <translation>Dibujar &amp;límite</translation>
    </message>
    <message>
        <source>Click the field&apos;s corners; double-click or Enter closes it</source>
        <translation>Haga clic en las esquinas del campo; doble clic o Intro lo cierra</translation>
    </message>
    <message>
        <source>Draw &amp;Obstacle</source>
        <translation>Dibujar &amp;obstáculo</translation>
    </message>
    <message>
        <source>Click an obstacle&apos;s corners; double-click or Enter closes it</source>
        <translation>Haga clic en las esquinas de un obstáculo; doble clic o Intro lo cierra</translation>
    </message>
    <message>
        <source>Edit &amp;Vertices</source>
        <translation>Editar &amp;vértices</translation>
    </message>
    <message>
        <source>Drag vertices, &quot;+&quot; handles and centre handles</source>
        <translation>Arrastrar vértices, asas &quot;+&quot; y asas centrales</translation>
    </message>
    <message>
        <source>&amp;Type Coordinates…</source>
        <translation>Escri&amp;bir coordenadas…</translation>
    </message>
    <message>
        <source>Type the position of the selected vertex</source>
        <translation>Escribir la posición del vértice seleccionado</translation>
    </message>
    <message>
        <source>&amp;Delete Vertex</source>
        <translation>Eliminar vér&amp;tice</translation>
    </message>
    <message>
        <source>Remove the selected vertex (a ring keeps at least 3)</source>
        <translation>Quitar el vértice seleccionado (un anillo conserva al menos 3)</translation>
    </message>
    <message numerus="yes">
        <source>Drawing: %n vertices, area %1 m², perimeter %2 m</source>
        <translation>
            <numerusform>Dibujando: %n vértice, área %1 m², perímetro %2 m</numerusform>
            <numerusform>Dibujando: %n vértices, área %1 m², perímetro %2 m</numerusform>
        </translation>
    </message>
    <message>
        <source>No boundary yet</source>
        <translation>Aún no hay límite</translation>
    </message>
    <message>
        <source>Area undefined (a ring crosses itself), perimeter %1 m</source>
        <translation>Área indefinida (un anillo se cruza a sí mismo), perímetro %1 m</translation>
    </message>
    <message>
        <source>Area %1 m², perimeter %2 m</source>
        <translation>Área %1 m², perímetro %2 m</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message numerus="yes">
        <source>Edits kept. The field still has %n error(s): it cannot be planned until they are fixed.</source>
        <translation>
            <numerusform>Cambios conservados. El campo aún tiene %n error: no se puede planificar hasta corregirlo.</numerusform>
            <numerusform>Cambios conservados. El campo aún tiene %n errores: no se puede planificar hasta corregirlos.</numerusform>
        </translation>
    </message>
    <message>
        <source>Edits kept.</source>
        <translation>Cambios conservados.</translation>
    </message>
    <message>
        <source>Throw away the changes made to the field since editing began?</source>
        <translation>¿Descartar los cambios hechos en el campo desde que empezó la edición?</translation>
    </message>
    <message>
        <source>Edits cancelled.</source>
        <translation>Cambios cancelados.</translation>
    </message>
    <message>
        <source>Throw away the unsaved changes of the current field?</source>
        <translation>¿Descartar los cambios sin guardar del campo actual?</translation>
    </message>
    <message>
        <source>New field</source>
        <translation>Campo nuevo</translation>
    </message>
    <message numerus="yes">
        <source>The field has %n error(s) and cannot be saved to a file until they are fixed.</source>
        <translation>
            <numerusform>El campo tiene %n error y no se puede guardar en un archivo hasta corregirlo.</numerusform>
            <numerusform>El campo tiene %n errores y no se puede guardar en un archivo hasta corregirlos.</numerusform>
        </translation>
    </message>
    <message>
        <source>Field saved to %1.</source>
        <translation>Campo guardado en %1.</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation>Abierto %1.</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Deshacer %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rehacer %1</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::FieldLayer</name>
    <message>
        <source>Field and obstacles</source>
        <translation>Campo y obstáculos</translation>
    </message>
    <message>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
    <message>
        <source>area undefined</source>
        <translation>área indefinida</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Campo</translation>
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
        <translation>Biblioteca de campos</translation>
    </message>
    <message>
        <source>&amp;Fields (latest version):</source>
        <translation>&amp;Campos (última versión):</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Versión</translation>
    </message>
    <message>
        <source>Saved (UTC)</source>
        <translation>Guardado (UTC)</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Área</translation>
    </message>
    <message>
        <source>Fields stored in the station&apos;s records</source>
        <translation>Campos almacenados en los registros de la estación</translation>
    </message>
    <message>
        <source>&amp;Versions of the selected field:</source>
        <translation>&amp;Versiones del campo seleccionado:</translation>
    </message>
    <message>
        <source>Every saved version is kept; trials refer to the version they ran on</source>
        <translation>Se conservan todas las versiones guardadas; los ensayos remiten a la versión con la que se ejecutaron</translation>
    </message>
    <message>
        <source>Name to save the current field under; an existing name gets a new version</source>
        <translation>Nombre con el que guardar el campo actual; un nombre existente recibe una versión nueva</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <source>&amp;Save Current as New Version</source>
        <translation>&amp;Guardar el actual como versión nueva</translation>
    </message>
    <message>
        <source>Store the field being edited as the next version under this name</source>
        <translation>Almacenar el campo en edición como la siguiente versión con este nombre</translation>
    </message>
    <message>
        <source>&amp;Open Version</source>
        <translation>&amp;Abrir versión</translation>
    </message>
    <message>
        <source>Open the selected version in the editor</source>
        <translation>Abrir la versión seleccionada en el editor</translation>
    </message>
    <message>
        <source>Error: %1</source>
        <translation>Error: %1</translation>
    </message>
    <message>
        <source>Type a name for the field.</source>
        <translation>Escriba un nombre para el campo.</translation>
    </message>
    <message numerus="yes">
        <source>The field has %n error(s); fix them before saving it to the library.</source>
        <translation>
            <numerusform>El campo tiene %n error; corríjalo antes de guardarlo en la biblioteca.</numerusform>
            <numerusform>El campo tiene %n errores; corríjalos antes de guardarlo en la biblioteca.</numerusform>
        </translation>
    </message>
    <message>
        <source>Saved &apos;%1&apos; version %2.</source>
        <translation>Guardado &apos;%1&apos; versión %2.</translation>
    </message>
    <message>
        <source>Select a version to open.</source>
        <translation>Seleccione una versión para abrir.</translation>
    </message>
    <message>
        <source>field library &apos;%1&apos; version %2</source>
        <translation>biblioteca de campos &apos;%1&apos; versión %2</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation>Abierto %1.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::ProblemsPanel</name>
    <message>
        <source>Problems of the field, checked on every change. Click one to show it on the map.</source>
        <translation>Problemas del campo, comprobados en cada cambio. Haga clic en uno para mostrarlo en el mapa.</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s): the field cannot be planned yet.</source>
        <translation>
            <numerusform>%n error: el campo aún no se puede planificar.</numerusform>
            <numerusform>%n errores: el campo aún no se puede planificar.</numerusform>
        </translation>
    </message>
    <message>
        <source>Valid: ready to plan.</source>
        <translation>Válido: listo para planificar.</translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s) or note(s).</source>
        <translation>
            <numerusform>%n advertencia o nota.</numerusform>
            <numerusform>%n advertencias o notas.</numerusform>
        </translation>
    </message>
    <message>
        <source>No problems: every check passes. Each edit is checked again; a problem would be listed here and marked on the map.</source>
        <translation>Sin problemas: todas las comprobaciones pasan. Cada edición se vuelve a comprobar; un problema aparecería aquí y marcado en el mapa.</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::tools::VertexCoordinateDialog</name>
    <message>
        <source>Vertex coordinates</source>
        <translation>Coordenadas del vértice</translation>
    </message>
    <message>
        <source>Position of %1:</source>
        <translation>Posición de %1:</translation>
    </message>
    <message>
        <source>Latitude / longitude (WGS84 degrees)</source>
        <translation>Latitud / longitud (grados WGS84)</translation>
    </message>
    <message>
        <source>East / north (metres from the field origin)</source>
        <translation>Este / norte (metros desde el origen del campo)</translation>
    </message>
    <message>
        <source>How the position is typed</source>
        <translation>Cómo se escribe la posición</translation>
    </message>
    <message>
        <source>&amp;Coordinates:</source>
        <translation>&amp;Coordenadas:</translation>
    </message>
    <message>
        <source>&amp;Latitude (°):</source>
        <translation>&amp;Latitud (°):</translation>
    </message>
    <message>
        <source>L&amp;ongitude (°):</source>
        <translation>L&amp;ongitud (°):</translation>
    </message>
    <message>
        <source>Latitude in degrees, north positive</source>
        <translation>Latitud en grados, norte positivo</translation>
    </message>
    <message>
        <source>Longitude in degrees, east positive</source>
        <translation>Longitud en grados, este positivo</translation>
    </message>
    <message>
        <source>&amp;East (m):</source>
        <translation>&amp;Este (m):</translation>
    </message>
    <message>
        <source>&amp;North (m):</source>
        <translation>&amp;Norte (m):</translation>
    </message>
    <message>
        <source>Metres east of the field&apos;s origin</source>
        <translation>Metros al este del origen del campo</translation>
    </message>
    <message>
        <source>Metres north of the field&apos;s origin</source>
        <translation>Metros al norte del origen del campo</translation>
    </message>
</context>
</TS>
