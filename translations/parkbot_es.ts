<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>parkbot::ui::AboutDialog</name>
    <message>
        <location filename="../ui/about_dialog.cpp" line="14"/>
        <source>About Parkbot</source>
        <translation>Acerca de Parkbot</translation>
    </message>
    <message>
        <location filename="../ui/about_dialog.cpp" line="20"/>
        <source>&lt;h3&gt;Parkbot Station %1&lt;/h3&gt;&lt;p&gt;Ground station for an autonomous litter-picking robot for park lawns.&lt;/p&gt;&lt;p&gt;Autonomy core %2, Qt %3.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Estación Parkbot %1&lt;/h3&gt;&lt;p&gt;Estación de tierra para un robot autónomo que recoge basura del césped de los parques.&lt;/p&gt;&lt;p&gt;Núcleo de autonomía %2, Qt %3.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="15"/>
        <source>Parkbot Station</source>
        <translation>Estación Parkbot</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="19"/>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="20"/>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="23"/>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="24"/>
        <source>&amp;About Parkbot</source>
        <translation>&amp;Acerca de Parkbot</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="27"/>
        <source>No field loaded. Field planning and live supervision are not built yet.</source>
        <translation>Ningún campo cargado. La planificación de campos y la supervisión en vivo aún no están construidas.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="30"/>
        <source>No robot connected</source>
        <translation>Ningún robot conectado</translation>
    </message>
</context>
</TS>
