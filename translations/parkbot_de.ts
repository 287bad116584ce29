<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>parkbot::ui::AboutDialog</name>
    <message>
        <location filename="../ui/about_dialog.cpp" line="14"/>
        <source>About Parkbot</source>
        <translation>Über Parkbot</translation>
    </message>
    <message>
        <location filename="../ui/about_dialog.cpp" line="20"/>
        <source>&lt;h3&gt;Parkbot Station %1&lt;/h3&gt;&lt;p&gt;Ground station for an autonomous litter-picking robot for park lawns.&lt;/p&gt;&lt;p&gt;Autonomy core %2, Qt %3.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Parkbot-Station %1&lt;/h3&gt;&lt;p&gt;Bodenstation für einen autonomen Roboter, der Müll von Parkrasen aufsammelt.&lt;/p&gt;&lt;p&gt;Autonomiekern %2, Qt %3.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>parkbot::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="15"/>
        <source>Parkbot Station</source>
        <translation>Parkbot-Station</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="19"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="20"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="23"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="24"/>
        <source>&amp;About Parkbot</source>
        <translation>&amp;Über Parkbot</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="27"/>
        <source>No field loaded. Field planning and live supervision are not built yet.</source>
        <translation>Kein Feld geladen. Feldplanung und Live-Überwachung sind noch nicht gebaut.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="30"/>
        <source>No robot connected</source>
        <translation>Kein Roboter verbunden</translation>
    </message>
</context>
</TS>
