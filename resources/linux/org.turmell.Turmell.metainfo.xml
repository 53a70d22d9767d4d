<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.turmell.Turmell</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Turmell</name>
  <summary>Measure the two axes of the ankle in vivo</summary>
  <summary xml:lang="es">Mida in vivo los dos ejes del tobillo</summary>
  <description>
    <p>
      Turmell is the desktop software for the Turmell-Meter, a portable device that measures a
      patient's talocrural and subtalar ankle axes on a bed, on the floor or in a remote clinic,
      where cameras and motion-capture laboratories cannot go.
    </p>
    <p xml:lang="es">
      Turmell es el programa de escritorio del Turmell-Meter, un dispositivo portátil que mide
      los ejes talocrural y subastragalino del tobillo de un paciente en una cama, en el suelo o
      en una clínica remota, donde no llegan las cámaras ni los laboratorios de captura de
      movimiento.
    </p>
    <p>It offers:</p>
    <ul>
      <li>calibration and registration wizards for the device's seven draw wires and two IMUs</li>
      <li>a live 3D view of the foot platform and IMU-triggered capture of each trial</li>
      <li>the two ankle axes with their 95 % confidence and the range of motion as a manifold chart</li>
      <li>patient records in SQLite or on a PostgreSQL clinic server, PDF and CSV reports</li>
      <li>a built-in simulated device for training and demonstrations</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.turmell.Turmell.desktop</launchable>
  <provides>
    <binary>turmell</binary>
    <binary>turmell-cli</binary>
  </provides>
  <developer_name>The Turmell developers</developer_name>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <keywords>
    <keyword>ankle</keyword>
    <keyword>talocrural</keyword>
    <keyword>subtalar</keyword>
    <keyword>physiotherapy</keyword>
    <keyword>biomechanics</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-17">
      <description>
        <p>First packaged release for Debian 12.</p>
      </description>
    </release>
  </releases>
</component>
