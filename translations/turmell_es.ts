<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES" sourcelanguage="en">
<context>
    <name>QObject</name>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>No stored result: the session has not been analysed.</source>
        <translation>Sin resultado guardado: la sesión no se ha analizado.</translation>
    </message>
    <message>
        <source>θ1 talocrural (°): plantarflexion − / + dorsiflexion</source>
        <translation>θ1 talocrural (°): flexión plantar − / + flexión dorsal</translation>
    </message>
    <message>
        <source>θ2 subtalar (°): eversion − / + inversion</source>
        <translation>θ2 subastragalino (°): eversión − / + inversión</translation>
    </message>
    <message>
        <source>visited region</source>
        <translation>región recorrida</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>flexión</translation>
    </message>
    <message>
        <source>inversion</source>
        <translation>inversión</translation>
    </message>
    <message>
        <source>stored ROM</source>
        <translation>rango guardado</translation>
    </message>
    <message>
        <source>module</source>
        <translation>módulo</translation>
    </message>
    <message>
        <source>TC axis</source>
        <translation>eje TC</translation>
    </message>
    <message>
        <source>ST axis</source>
        <translation>eje ST</translation>
    </message>
    <message>
        <source>female</source>
        <translation>mujer</translation>
    </message>
    <message>
        <source>male</source>
        <translation>hombre</translation>
    </message>
    <message>
        <source>other</source>
        <translation>otro</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>left ankle</source>
        <translation>tobillo izquierdo</translation>
    </message>
    <message>
        <source>right ankle</source>
        <translation>tobillo derecho</translation>
    </message>
    <message>
        <source>neutral</source>
        <translation>neutra</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>grabando</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>aceptada</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrumpida</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>rechazada</translation>
    </message>
    <message>
        <source>two-axis product-of-exponentials fit of all samples</source>
        <translation>ajuste de producto de exponenciales de dos ejes a todas las muestras</translation>
    </message>
    <message>
        <source>circle fits of the vertex trajectories</source>
        <translation>ajuste de circunferencias a las trayectorias de los vértices</translation>
    </message>
    <message>
        <source>acceptable</source>
        <translation>aceptable</translation>
    </message>
    <message>
        <source>too few samples</source>
        <translation>muy pocas muestras</translation>
    </message>
    <message>
        <source>range too small</source>
        <translation>rango insuficiente</translation>
    </message>
    <message>
        <source>pose residual too large</source>
        <translation>residuo de pose demasiado grande</translation>
    </message>
    <message>
        <source>foot moved during the neutral trial</source>
        <translation>el pie se movió durante la prueba neutra</translation>
    </message>
    <message>
        <source>the other joint moved too much</source>
        <translation>la otra articulación se movió demasiado</translation>
    </message>
    <message>
        <source>not acceptable</source>
        <translation>no aceptable</translation>
    </message>
    <message>
        <source>not assessed</source>
        <translation>no evaluado</translation>
    </message>
    <message>
        <source>identifiable</source>
        <translation>identificable</translation>
    </message>
    <message>
        <source>not identifiable</source>
        <translation>no identificable</translation>
    </message>
    <message>
        <source>Joint axes</source>
        <translation>Ejes articulares</translation>
    </message>
    <message>
        <source>Talocrural axis (TC)</source>
        <translation>Eje talocrural (TC)</translation>
    </message>
    <message>
        <source>Subtalar axis (ST)</source>
        <translation>Eje subastragalino (ST)</translation>
    </message>
    <message>
        <source>Direction ω (x, y, z)</source>
        <translation>Dirección ω (x; y; z)</translation>
    </message>
    <message>
        <source>axis nearly parallel to the sagittal plane</source>
        <translation>eje casi paralelo al plano sagital</translation>
    </message>
    <message>
        <source>Sagittal point, plane y = 0</source>
        <translation>Punto sagital, plano y = 0</translation>
    </message>
    <message>
        <source>Plücker moment m = p × ω</source>
        <translation>Momento de Plücker m = p × ω</translation>
    </message>
    <message>
        <source>95 % confidence, direction</source>
        <translation>Confianza del 95 %, dirección</translation>
    </message>
    <message>
        <source>95 % confidence, sagittal point</source>
        <translation>Confianza del 95 %, punto sagital</translation>
    </message>
    <message>
        <source>Motion about the axis (span)</source>
        <translation>Movimiento alrededor del eje (amplitud)</translation>
    </message>
    <message>
        <source>Identifiability</source>
        <translation>Identificabilidad</translation>
    </message>
    <message>
        <source>Device base frame, millimetres: z up from the base plate, y = 0 the sagittal plane. The Plücker coordinates of each axis are (ω : m). The confidence is the half-angle of the cone around ω and the radius of the disc around the sagittal point holding the true values with 95 % probability.</source>
        <translation>Sistema de la base del dispositivo, en milímetros: z hacia arriba desde la placa base, y = 0 el plano sagital. Las coordenadas de Plücker de cada eje son (ω : m). La confianza es el semiángulo del cono alrededor de ω y el radio del disco alrededor del punto sagital que contienen los valores verdaderos con una probabilidad del 95 %.</translation>
    </message>
    <message>
        <source>Dorsiflexion</source>
        <translation>Dorsiflexión</translation>
    </message>
    <message>
        <source>Plantarflexion</source>
        <translation>Flexión plantar</translation>
    </message>
    <message>
        <source>Inversion</source>
        <translation>Inversión</translation>
    </message>
    <message>
        <source>Eversion</source>
        <translation>Eversión</translation>
    </message>
    <message>
        <source>Dorsiflexion and plantarflexion are the extremes of the rotation θ1 about the TC axis, inversion and eversion those of θ2 about the ST axis, from the neutral pose of the session. ¹ Normal values of the American Academy of Orthopaedic Surgeons (Joint Motion: Method of Measuring and Recording, AAOS, 1965), as given in C. C. Norkin and D. J. White, Measurement of Joint Motion: A Guide to Goniometry (F. A. Davis). The AAOS inversion and eversion values are those of the whole foot (subtalar and midtarsal joints); compare them with the subtalar rotation measured here with care.</source>
        <translation>La flexión dorsal y la plantar son los extremos de la rotación θ1 alrededor del eje TC; la inversión y la eversión, los de θ2 alrededor del eje ST, desde la pose neutra de la sesión. ¹ Valores normales de la American Academy of Orthopaedic Surgeons (Joint Motion: Method of Measuring and Recording, AAOS, 1965), según C. C. Norkin y D. J. White, Measurement of Joint Motion: A Guide to Goniometry (F. A. Davis). Los valores de inversión y eversión de la AAOS son los del pie completo (articulaciones subastragalina y mediotarsiana); compárelos con cautela con la rotación subastragalina medida aquí.</translation>
    </message>
    <message>
        <source>Movement chart and device view</source>
        <translation>Carta del movimiento y vista del dispositivo</translation>
    </message>
    <message>
        <source>Manifold chart (θ1, θ2): the region the analysed samples visited, each trial&apos;s trajectory, and the stored range of motion (dashed).</source>
        <translation>Carta de la variedad (θ1, θ2): la región que recorrieron las muestras analizadas, la trayectoria de cada prueba y el rango de movimiento guardado (discontinuo).</translation>
    </message>
    <message>
        <source>Device and ankle model, orthographic view: wire exits of modules A, B and C, the platform at the neutral pose, the TC and ST axes and the vertex trajectories.</source>
        <translation>Dispositivo y modelo del tobillo, vista ortográfica: salidas de los cables de los módulos A, B y C, la plataforma en la pose neutra, los ejes TC y ST y las trayectorias de los vértices.</translation>
    </message>
    <message>
        <source>Left and right</source>
        <translation>Izquierdo y derecho</translation>
    </message>
    <message>
        <source>session</source>
        <translation>sesión</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>Diferencia</translation>
    </message>
    <message>
        <source>TC direction</source>
        <translation>Dirección TC</translation>
    </message>
    <message>
        <source>ST direction</source>
        <translation>Dirección ST</translation>
    </message>
    <message>
        <source>Trials and their quality</source>
        <translation>Pruebas y su calidad</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Prueba</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Rango</translation>
    </message>
    <message>
        <source>Other joint</source>
        <translation>Otra articulación</translation>
    </message>
    <message>
        <source>Pose residual</source>
        <translation>Residuo de pose</translation>
    </message>
    <message>
        <source>Model residual</source>
        <translation>Residuo del modelo</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Calidad</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>No notes.</source>
        <translation>Sin notas.</translation>
    </message>
    <message>
        <source>Method and software</source>
        <translation>Método y software</translation>
    </message>
    <message>
        <source>Axes and range of motion: %1</source>
        <translation>Ejes y rango de movimiento: %1</translation>
    </message>
    <message>
        <source>%1 neutral, %2 flexion and %3 inversion poses</source>
        <translation>%1 poses neutras, %2 de flexión y %3 de inversión</translation>
    </message>
    <message>
        <source>RMS residual %1 mm</source>
        <translation>residuo cuadrático medio %1 mm</translation>
    </message>
    <message>
        <source>noise σ %1 mm per coordinate</source>
        <translation>ruido σ %1 mm por coordenada</translation>
    </message>
    <message>
        <source>solver converged in %1 iterations</source>
        <translation>el optimizador convergió en %1 iteraciones</translation>
    </message>
    <message>
        <source>solver did not converge (%1 iterations)</source>
        <translation>el optimizador no convergió (%1 iteraciones)</translation>
    </message>
    <message>
        <source>best of %1 deterministic starts</source>
        <translation>el mejor de %1 arranques deterministas</translation>
    </message>
    <message>
        <source>The 95 % confidences follow from the covariance of the fit. An axis is identifiable when the motion about it spans enough range and both confidences are within their limits.</source>
        <translation>Las confianzas del 95 % se obtienen de la covarianza del ajuste. Un eje es identificable cuando el movimiento a su alrededor abarca rango suficiente y ambas confianzas están dentro de sus límites.</translation>
    </message>
    <message>
        <source>Result %1, computed %2 by Turmell %3.</source>
        <translation>Resultado %1, calculado el %2 por Turmell %3.</translation>
    </message>
    <message>
        <source>The numbers are the stored result of the session; &apos;turmell-cli fit&apos; of the session&apos;s exported poses reproduces them.</source>
        <translation>Los valores son el resultado guardado de la sesión; «turmell-cli fit» sobre las poses exportadas de la sesión los reproduce.</translation>
    </message>
    <message>
        <source>Report written %1 by Turmell %2.</source>
        <translation>Informe escrito el %1 por Turmell %2.</translation>
    </message>
    <message>
        <source>Ankle axis report</source>
        <translation>Informe de los ejes del tobillo</translation>
    </message>
    <message>
        <source>Turmell-Meter ankle axis report</source>
        <translation>Informe de ejes del tobillo del Turmell-Meter</translation>
    </message>
    <message>
        <source>Talocrural and subtalar axes measured with the Turmell-Meter</source>
        <translation>Ejes talocrural y subastragalino medidos con el Turmell-Meter</translation>
    </message>
    <message>
        <source>Session date</source>
        <translation>Fecha de la sesión</translation>
    </message>
    <message>
        <source>Patient and session</source>
        <translation>Paciente y sesión</translation>
    </message>
    <message>
        <source>%1 days before the session</source>
        <translation>%1 días antes de la sesión</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Paciente</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sesión</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>N.º de historia</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Lado</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>Fecha de nacimiento</translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation>Examinador</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Sexo</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>Height, weight</source>
        <translation>Talla, peso</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Calibración</translation>
    </message>
    <message>
        <source>page %1 of %2</source>
        <translation>página %1 de %2</translation>
    </message>
    <message>
        <source>SIMULATED DEVICE — not a patient measurement</source>
        <translation>DISPOSITIVO SIMULADO — no es una medición de un paciente</translation>
    </message>
    <message>
        <source>none — captured without a calibration</source>
        <translation>ninguna — capturado sin calibración</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation>excluido</translation>
    </message>
    <message>
        <source>not analysed (excluded)</source>
        <translation>no analizado (excluido)</translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation>no analizado</translation>
    </message>
    <message>
        <source>Excluded by the examiner, with the reason:</source>
        <translation>Excluidos por el examinador, con el motivo:</translation>
    </message>
    <message>
        <source>Samples: stored device samples. Range: the rotation the trial covered along its main direction; other joint: the largest rotation off it (for the neutral trial, any rotation from its mean). Pose residual: RMS wire residual of the platform poses; model residual: RMS distance of the vertices to the two-axis model. Only accepted trials that the examiner did not exclude enter the analysis.</source>
        <translation>Muestras: muestras del dispositivo almacenadas. Rango: la rotación que cubrió el ensayo en su dirección principal; otra articulación: la mayor rotación fuera de ella (en el ensayo neutro, cualquier rotación respecto a su media). Residuo de pose: residuo RMS de los cables en las poses de la plataforma; residuo del modelo: distancia RMS de los vértices al modelo de dos ejes. Solo los ensayos aceptados que el examinador no excluyó entran en el análisis.</translation>
    </message>
    <message>
        <source>malleoli marked %1</source>
        <translation>maléolos marcados %1</translation>
    </message>
    <message>
        <source>none — captured without a registration</source>
        <translation>ninguno — capturado sin registro</translation>
    </message>
    <message>
        <source>Involved side</source>
        <translation>Lado afectado</translation>
    </message>
    <message>
        <source>Registration</source>
        <translation>Registro</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>Diagnóstico</translation>
    </message>
    <message>
        <source>Range of motion (°)</source>
        <translation>Rango articular (°)</translation>
    </message>
    <message>
        <source>Axis angles (°)</source>
        <translation>Ángulos de los ejes (°)</translation>
    </message>
    <message>
        <source>measured, 95 % interval</source>
        <translation>medido, intervalo del 95 %</translation>
    </message>
    <message>
        <source>AAOS normal value</source>
        <translation>valor normal de la AAOS</translation>
    </message>
    <message>
        <source>published mean (no spread published)</source>
        <translation>media publicada (sin dispersión publicada)</translation>
    </message>
    <message>
        <source>No stored results on this side.</source>
        <translation>No hay resultados guardados de este lado.</translation>
    </message>
    <message>
        <source>value at each visit, 95 % interval</source>
        <translation>valor en cada visita, intervalo del 95 %</translation>
    </message>
    <message>
        <source>change since the previous visit beyond measurement error</source>
        <translation>cambio desde la visita anterior más allá del error de medida</translation>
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
        <source>Clinical summary</source>
        <translation>Resumen clínico</translation>
    </message>
    <message>
        <source>Measured ± 95 %</source>
        <translation>Medido ± 95 %</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Referencia</translation>
    </message>
    <message>
        <source>Left − right</source>
        <translation>Izquierdo − derecho</translation>
    </message>
    <message>
        <source>Symmetry index³</source>
        <translation>Índice de simetría³</translation>
    </message>
    <message>
        <source>Range of motion (clinical sense)</source>
        <translation>Rango articular (sentido clínico)</translation>
    </message>
    <message>
        <source>Axis angles (device frame, right-ankle convention: left ankles mirrored)</source>
        <translation>Ángulos de los ejes (sistema del dispositivo; el tobillo izquierdo, reflejado)</translation>
    </message>
    <message>
        <source>(mean)²</source>
        <translation>(media)²</translation>
    </message>
    <message>
        <source>Progress over visits</source>
        <translation>Evolución por visitas</translation>
    </message>
    <message>
        <source>Since %1 (previous visit)</source>
        <translation>Desde el %1 (visita anterior)</translation>
    </message>
    <message>
        <source>Beyond error</source>
        <translation>Más allá del error</translation>
    </message>
    <message>
        <source>Since %1 (first visit)</source>
        <translation>Desde el %1 (primera visita)</translation>
    </message>
    <message>
        <source>Beyond error: the change is beyond measurement error, its 95 % interval excluding zero once a between-visit repeatability σ of %1° is added for each range-of-motion value. This repeatability is borrowed from goniometry (largest standard error of measurement of weight-bearing dorsiflexion in Konor et al. 2012, Int J Sports Phys Ther 7(3):279–287): the Turmell-Meter has no test-retest study of its own yet.</source>
        <translation>Más allá del error: el cambio está más allá del error de medida, pues su intervalo del 95 % excluye el cero una vez añadida una repetibilidad entre visitas σ de %1° para cada valor del rango articular. Esta repetibilidad se toma de la goniometría (el mayor error estándar de medida de la dorsiflexión en carga en Konor et al. 2012, Int J Sports Phys Ther 7(3):279–287): el Turmell-Meter no tiene todavía un estudio test-retest propio.</translation>
    </message>
    <message>
        <source>The axis angles&apos; changes are not flagged (—): no repeatability is known for them.</source>
        <translation>Los cambios de los ángulos de los ejes no se marcan (—): no se conoce su repetibilidad.</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Izquierdo</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Derecho</translation>
    </message>
    <message>
        <source>¹ AAOS normal values (1965), as in Norkin and White, Measurement of Joint Motion (F. A. Davis); the AAOS inversion and eversion are the whole foot&apos;s.</source>
        <translation>¹ Valores normales de la AAOS (1965), según Norkin y White, Measurement of Joint Motion (F. A. Davis); la inversión y la eversión de la AAOS son las de todo el pie.</translation>
    </message>
    <message>
        <source>² Mean of Isman and Inman 1969 (Bull Prosthet Res 11:97–129), as the Turmell-Meter paper uses it; no spread published.</source>
        <translation>² Media de Isman e Inman 1969 (Bull Prosthet Res 11:97–129), como la usa el artículo del Turmell-Meter; sin dispersión publicada.</translation>
    </message>
    <message>
        <source>³ Limb symmetry index, involved / uninvolved × 100 %; 90 % is the return-to-sport threshold after ACL reconstruction for strength and hop tests (Hamrin Senorski et al., Br J Sports Med 2025), not validated for ankle range of motion.</source>
        <translation>³ Índice de simetría, afectado / no afectado × 100 %; el 90 % es el umbral de vuelta al deporte tras la reconstrucción del LCA para pruebas de fuerza y de salto (Hamrin Senorski et al., Br J Sports Med 2025), no validado para el rango articular del tobillo.</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Fecha</translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation>Informe de evolución</translation>
    </message>
    <message>
        <source>Turmell-Meter progress report</source>
        <translation>Informe de evolución del Turmell-Meter</translation>
    </message>
    <message>
        <source>Range of motion and axis angles of one ankle over visits, measured with the Turmell-Meter</source>
        <translation>Rango articular y ángulos de los ejes de un tobillo a lo largo de las visitas, medidos con el Turmell-Meter</translation>
    </message>
    <message>
        <source>Visits</source>
        <translation>Visitas</translation>
    </message>
    <message>
        <source>Range of motion over visits</source>
        <translation>Rango articular por visitas</translation>
    </message>
    <message>
        <source>Axis angles over visits</source>
        <translation>Ángulos de los ejes por visitas</translation>
    </message>
    <message>
        <source>Degrees, each value with its 95 % interval. Range of motion in the clinical sense of the ankle; axis angles in the device frame in the right-ankle convention (left ankles mirrored): TC to shank, the TC axis angle to the shank axis; TC deviation, its transverse-plane deviation; ST inclination, the ST axis inclination above the transverse plane; ST medial deviation.</source>
        <translation>Grados, cada valor con su intervalo del 95 %. Rango articular en el sentido clínico del tobillo; ángulos de los ejes en el sistema del dispositivo con la convención del tobillo derecho (tobillos izquierdos reflejados): TC–pierna, el ángulo del eje TC con el eje de la pierna; desviación TC, su desviación en el plano transversal; inclinación ST, la inclinación del eje ST sobre el plano transversal; desviación medial ST.</translation>
    </message>
    <message>
        <source>Changes between visits</source>
        <translation>Cambios entre visitas</translation>
    </message>
    <message>
        <source>One visit only: no change to show.</source>
        <translation>Una sola visita: no hay cambios que mostrar.</translation>
    </message>
    <message>
        <source>Visit %1, %2 (session %3)</source>
        <translation>Visita %1, %2 (sesión %3)</translation>
    </message>
    <message>
        <source>No day with a result of each ankle.</source>
        <translation>Ningún día con un resultado de cada tobillo.</translation>
    </message>
    <message>
        <source>%1 (sessions %2 left, %3 right)</source>
        <translation>%1 (sesiones %2 izquierda, %3 derecha)</translation>
    </message>
    <message>
        <source>References</source>
        <translation>Referencias</translation>
    </message>
    <message>
        <source>Left and right, stored values</source>
        <translation>Izquierdo y derecho, valores guardados</translation>
    </message>
    <message>
        <source>Both fits&apos; stored numbers, not mirrored: device base frame, the range of motion in the senses of the fitted axes. Page 1 compares the sides in the clinical convention.</source>
        <translation>Los valores guardados de ambos ajustes, sin reflejar: sistema de la base del dispositivo, el rango articular en los sentidos de los ejes ajustados. La página 1 compara los lados en la convención clínica.</translation>
    </message>
    <message>
        <source>Technical details</source>
        <translation>Detalles técnicos</translation>
    </message>
    <message>
        <source>TC axis angle to the shank axis</source>
        <translation>Ángulo del eje TC con el eje de la pierna</translation>
    </message>
    <message>
        <source>TC axis transverse-plane deviation</source>
        <translation>Desviación del eje TC en el plano transversal</translation>
    </message>
    <message>
        <source>ST axis inclination above the transverse plane</source>
        <translation>Inclinación del eje ST sobre el plano transversal</translation>
    </message>
    <message>
        <source>ST axis medial deviation</source>
        <translation>Desviación medial del eje ST</translation>
    </message>
    <message>
        <source>TC to shank</source>
        <translation>TC–pierna</translation>
    </message>
    <message>
        <source>TC deviation</source>
        <translation>Desviación TC</translation>
    </message>
    <message>
        <source>ST inclination</source>
        <translation>Inclinación ST</translation>
    </message>
    <message>
        <source>ST medial deviation</source>
        <translation>Desviación medial ST</translation>
    </message>
    <message>
        <source>slack wire %1</source>
        <translation>cable %1 flojo</translation>
    </message>
    <message>
        <source>snagged wire %1</source>
        <translation>cable %1 enganchado</translation>
    </message>
    <message>
        <source>base slipped on the shank</source>
        <translation>la base se deslizó sobre la pierna</translation>
    </message>
    <message>
        <source>wires and IMUs disagree</source>
        <translation>los cables y las IMU no concuerdan</translation>
    </message>
    <message>
        <source>not checked</source>
        <translation>sin comprobar</translation>
    </message>
    <message>
        <source>clean</source>
        <translation>sin fallos</translation>
    </message>
    <message>
        <source>%1 samples left out</source>
        <translation>%1 muestras descartadas</translation>
    </message>
    <message>
        <source>IMU check: not recorded with this result (computed by a version without it).</source>
        <translation>Comprobación IMU: no consta en este resultado (calculado por una versión sin ella).</translation>
    </message>
    <message>
        <source>trial %1, %2</source>
        <translation>prueba %1, %2</translation>
    </message>
    <message>
        <source>IMU check: no fault found, no sample left out.</source>
        <translation>Comprobación IMU: ningún fallo, ninguna muestra descartada.</translation>
    </message>
    <message>
        <source>Not checked by the IMUs and used whole: trials %1.</source>
        <translation>Sin comprobar por las IMU y usadas enteras: pruebas %1.</translation>
    </message>
    <message>
        <source>IMU check</source>
        <translation>Comprobación IMU</translation>
    </message>
    <message>
        <source>IMU check: the two IMUs against the wires, per trial. A faulty wire&apos;s samples are re-solved from the six other wires, a slipped base&apos;s turned back by the base&apos;s own rotation; what neither mends is left out of the fit. Model residual: of the poses as the fit used them.</source>
        <translation>Comprobación IMU: las dos IMU frente a los cables, por prueba. Las muestras de un cable defectuoso se recalculan con los otros seis cables y las de una base deslizada se devuelven con el propio giro de la base; lo que ninguna de las dos corrige se descarta del ajuste. Residuo del modelo: de las poses tal como las usó el ajuste.</translation>
    </message>
    <message>
        <source>re-solved without wire %1 for %2 samples</source>
        <translation>recalculadas sin el cable %1 en %2 muestras</translation>
    </message>
    <message>
        <source>%1 samples turned back by the base&apos;s %2° (its shift fitted)</source>
        <translation>%1 muestras devueltas por el giro de %2° de la base (su desplazamiento, ajustado)</translation>
    </message>
    <message>
        <source>%1 samples re-solved without the faulty wire</source>
        <translation>%1 muestras recalculadas sin el cable defectuoso</translation>
    </message>
    <message>
        <source>%1 samples turned back into the base&apos;s frame before it slipped (the slip&apos;s shift fitted with the axes)</source>
        <translation>%1 muestras devueltas al sistema de la base anterior al deslizamiento (el desplazamiento, ajustado junto con los ejes)</translation>
    </message>
    <message>
        <source>%1 samples left out of the fit</source>
        <translation>%1 muestras excluidas del ajuste</translation>
    </message>
    <message>
        <source>IMU check: %1; %2.</source>
        <translation>Comprobación de las IMU: %1; %2.</translation>
    </message>
    <message>
        <source>IMU fault (see the IMU check)</source>
        <translation>fallo de las IMU (vea la comprobación de las IMU)</translation>
    </message>
    <message>
        <source>The poses of %1 samples combine the wires with the IMUs&apos; rotation.</source>
        <translation>Las poses de %1 muestras combinan los cables con la rotación de las IMU.</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>The records database could not be opened: %1</source>
        <translation>No se pudo abrir la base de datos de registros: %1</translation>
    </message>
    <message>
        <source>The device profile could not be loaded (%1); using the built-in prototype.</source>
        <translation>No se pudo cargar el perfil del dispositivo (%1); se usa el prototipo integrado.</translation>
    </message>
    <message>
        <source>DEMO — temporary database, deleted on exit</source>
        <translation>DEMO — base de datos temporal, se borra al salir</translation>
    </message>
</context>
<context>
    <name>turmell::app::LinkWorker</name>
    <message>
        <source>The device link was lost; reconnecting automatically…</source>
        <translation>Se perdió la conexión con el dispositivo; reconectando automáticamente…</translation>
    </message>
    <message>
        <source>The device link failed: %1</source>
        <translation>Falló la conexión con el dispositivo: %1</translation>
    </message>
    <message>
        <source>The replay reached its end.</source>
        <translation>La reproducción llegó al final.</translation>
    </message>
    <message>
        <source>No neutral trial yet: the range is measured from the trial&apos;s first pose.</source>
        <translation>Aún no hay ensayo neutro: el rango se mide desde la primera postura del ensayo.</translation>
    </message>
    <message>
        <source>The new calibration is used from the next connection: reconnect the device.</source>
        <translation>La nueva calibración se usa a partir de la próxima conexión: vuelva a conectar el dispositivo.</translation>
    </message>
    <message>
        <source>Cannot open %1; retrying automatically…</source>
        <translation>No se puede abrir %1; reintentando automáticamente…</translation>
    </message>
    <message>
        <source>Cannot open %1 (%2); retrying automatically…</source>
        <translation>No se puede abrir %1 (%2); reintentando automáticamente…</translation>
    </message>
</context>
<context>
    <name>turmell::app::SessionController</name>
    <message>
        <source>The device link is back.</source>
        <translation>La conexión con el dispositivo se ha restablecido.</translation>
    </message>
    <message numerus="yes">
        <source>%n interrupted trial(s) from the last run were kept and marked interrupted.</source>
        <translation>
            <numerusform>Se conservó %n ensayo interrumpido de la última ejecución y se marcó como interrumpido.</numerusform>
            <numerusform>Se conservaron %n ensayos interrumpidos de la última ejecución y se marcaron como interrumpidos.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>The new language is used from the next start.</source>
        <translation>El nuevo idioma se usará a partir del próximo inicio.</translation>
    </message>
    <message>
        <source>Storing the trial failed: %1</source>
        <translation>Falló el almacenamiento del ensayo: %1</translation>
    </message>
    <message>
        <source>No accepted trials in this session yet: capture first.</source>
        <translation>Aún no hay ensayos aceptados en esta sesión: capture primero.</translation>
    </message>
    <message>
        <source>The fit was cancelled.</source>
        <translation>El ajuste se canceló.</translation>
    </message>
    <message>
        <source>The fit failed: %1</source>
        <translation>El ajuste falló: %1</translation>
    </message>
    <message>
        <source>No geodesic found between these points.</source>
        <translation>No se encontró una geodésica entre estos puntos.</translation>
    </message>
    <message>
        <source>Demo Patient</source>
        <translation>Paciente de demostración</translation>
    </message>
    <message>
        <source>Scripted demo session on the simulated device.</source>
        <translation>Sesión de demostración guionizada con el dispositivo simulado.</translation>
    </message>
    <message>
        <source>The stored calibration cannot be used (%1); the device is not calibrated.</source>
        <translation>La calibración guardada no se puede usar (%1); el dispositivo no está calibrado.</translation>
    </message>
    <message>
        <source>The only calibration on record belongs to device %1, not to %2: calibrate this device (Device ▸ Calibrate) before measuring.</source>
        <translation>La única calibración registrada pertenece al dispositivo %1, no a %2: calibre este dispositivo (Dispositivo ▸ Calibrar) antes de medir.</translation>
    </message>
    <message numerus="yes">
        <source>The calibration in use is %n day(s) old, older than the %1-day limit: recalibrate the device (Device ▸ Calibrate).</source>
        <translation>
            <numerusform>La calibración en uso tiene %n día, más que el límite de %1 días: vuelva a calibrar el dispositivo (Dispositivo ▸ Calibrar).</numerusform>
            <numerusform>La calibración en uso tiene %n días, más que el límite de %1 días: vuelva a calibrar el dispositivo (Dispositivo ▸ Calibrar).</numerusform>
        </translation>
    </message>
    <message>
        <source>Device %1 is not calibrated: run Device ▸ Calibrate before measuring.</source>
        <translation>El dispositivo %1 no está calibrado: ejecute Dispositivo ▸ Calibrar antes de medir.</translation>
    </message>
    <message>
        <source>Demo examiner</source>
        <translation>Examinador de demostración</translation>
    </message>
    <message>
        <source>Connect the device (or the simulated device) first: the calibration reads its sensors.</source>
        <translation>Conecte primero el dispositivo (o el dispositivo simulado): la calibración lee sus sensores.</translation>
    </message>
    <message>
        <source>The new calibration is stored and in use.</source>
        <translation>La nueva calibración está guardada y en uso.</translation>
    </message>
    <message>
        <source>Select or create a session first: the registration belongs to the session.</source>
        <translation>Seleccione o cree primero una sesión: el registro pertenece a la sesión.</translation>
    </message>
    <message>
        <source>Connect the device (or the simulated device) first: the registration reads its sensors.</source>
        <translation>Conecte primero el dispositivo (o el dispositivo simulado): el registro lee sus sensores.</translation>
    </message>
    <message>
        <source>The malleoli are registered with this session.</source>
        <translation>Los maléolos quedan registrados con esta sesión.</translation>
    </message>
    <message>
        <source>Export the report as PDF</source>
        <translation>Exportar el informe como PDF</translation>
    </message>
    <message>
        <source>Export the results as CSV</source>
        <translation>Exportar los resultados como CSV</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>Documentos PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Exported %1.</source>
        <translation>Exportado %1.</translation>
    </message>
    <message>
        <source>Session %1 does not exist.</source>
        <translation>La sesión %1 no existe.</translation>
    </message>
    <message>
        <source>no calibration of this device is in use</source>
        <translation>no hay ninguna calibración de este dispositivo en uso</translation>
    </message>
    <message>
        <source>the malleoli of this session are not registered</source>
        <translation>los maléolos de esta sesión no están registrados</translation>
    </message>
    <message>
        <source>Capture without calibration or registration?</source>
        <translation>¿Capturar sin calibración o sin registro?</translation>
    </message>
    <message>
        <source>Capture anyway? %1. The report will say so.</source>
        <translation>¿Capturar de todos modos? %1. El informe lo indicará.</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>grabando</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>completo</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrumpido</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>rechazado</translation>
    </message>
    <message>
        <source>%1, %2, session of %3</source>
        <translation>%1, %2, sesión del %3</translation>
    </message>
    <message>
        <source>left ankle</source>
        <translation>tobillo izquierdo</translation>
    </message>
    <message>
        <source>right ankle</source>
        <translation>tobillo derecho</translation>
    </message>
    <message>
        <source>The record of %1 is saved.</source>
        <translation>La ficha de %1 está guardada.</translation>
    </message>
    <message>
        <source>Archive or delete patient</source>
        <translation>Archivar o eliminar paciente</translation>
    </message>
    <message>
        <source>%1 is archived since %2. Take the patient out of the archive?</source>
        <translation>%1 está archivado desde %2. ¿Sacar al paciente del archivo?</translation>
    </message>
    <message>
        <source>%1 is out of the archive.</source>
        <translation>%1 ya no está archivado.</translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n session(s). A patient with sessions is never deleted: archive the patient? Every record is kept and the archive can be undone.</source>
        <translation>
            <numerusform>%1 tiene %n sesión. Un paciente con sesiones nunca se elimina: ¿archivar al paciente? Se conservan todos los registros y el archivo se puede deshacer.</numerusform>
            <numerusform>%1 tiene %n sesiones. Un paciente con sesiones nunca se elimina: ¿archivar al paciente? Se conservan todos los registros y el archivo se puede deshacer.</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Archive</source>
        <translation>&amp;Archivar</translation>
    </message>
    <message>
        <source>%1 is archived.</source>
        <translation>%1 está archivado.</translation>
    </message>
    <message>
        <source>Delete %1 (%2)? The patient has no session. This cannot be undone; it is recorded in the audit log.</source>
        <translation>¿Eliminar a %1 (%2)? El paciente no tiene sesiones. No se puede deshacer; queda anotado en el registro de auditoría.</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Eliminar</translation>
    </message>
    <message>
        <source>%1 is deleted.</source>
        <translation>%1 está eliminado.</translation>
    </message>
    <message>
        <source>Finish or stop the trial being captured first.</source>
        <translation>Termine o detenga primero el ensayo que se está capturando.</translation>
    </message>
    <message>
        <source>This session has no trials yet.</source>
        <translation>Esta sesión aún no tiene ensayos.</translation>
    </message>
    <message numerus="yes">
        <source>%n trial decision(s) stored; the next analysis uses the included trials only.</source>
        <translation>
            <numerusform>%n decisión sobre ensayos guardada; el próximo análisis usa solo los ensayos incluidos.</numerusform>
            <numerusform>%n decisiones sobre ensayos guardadas; el próximo análisis usa solo los ensayos incluidos.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message numerus="yes">
        <source>The last run stopped during %1 of %2, %3 (%n sample(s) kept, the trial marked interrupted). Resume the session at that step?</source>
        <translation>
            <numerusform>La última ejecución se detuvo durante %1 de %2, %3 (%n muestra conservada, el ensayo marcado como interrumpido). ¿Reanudar la sesión en ese paso?</numerusform>
            <numerusform>La última ejecución se detuvo durante %1 de %2, %3 (%n muestras conservadas, el ensayo marcado como interrumpido). ¿Reanudar la sesión en ese paso?</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Resume %1, %2</source>
        <translation>&amp;Reanudar %1, %2</translation>
    </message>
    <message>
        <source>Resumed: the plan is rebuilt from the stored trials. Review them (Session ▸ Trials of this session) before you analyse.</source>
        <translation>Reanudada: el plan se ha reconstruido a partir de los ensayos guardados. Revíselos (Sesión ▸ Ensayos de esta sesión) antes de analizar.</translation>
    </message>
    <message>
        <source>last fit of this session</source>
        <translation>el último ajuste de esta sesión</translation>
    </message>
    <message>
        <source>Live angles need a session.</source>
        <translation>Los ángulos en vivo necesitan una sesión.</translation>
    </message>
    <message>
        <source>registration&apos;s initial axes (before the first fit)</source>
        <translation>los ejes iniciales del registro (antes del primer ajuste)</translation>
    </message>
    <message>
        <source>Live angles appear once the malleoli are registered (or after a fit).</source>
        <translation>Los ángulos en vivo aparecen cuando los maléolos están registrados (o tras un ajuste).</translation>
    </message>
    <message>
        <source>Live angles appear after the neutral trial.</source>
        <translation>Los ángulos en vivo aparecen después del ensayo neutro.</translation>
    </message>
    <message>
        <source>Back up the records database</source>
        <translation>Copia de seguridad de la base de datos de registros</translation>
    </message>
    <message>
        <source>Turmell databases (*.sqlite)</source>
        <translation>Bases de datos de Turmell (*.sqlite)</translation>
    </message>
    <message>
        <source>Backed up to %1 (checked).</source>
        <translation>Copia de seguridad en %1 (comprobada).</translation>
    </message>
    <message>
        <source>No backup written: %1</source>
        <translation>No se escribió la copia de seguridad: %1</translation>
    </message>
    <message>
        <source>A clinic server database is backed up and restored on the server (pg_dump).</source>
        <translation>La base de datos de un servidor de la clínica se copia y se restaura en el servidor (pg_dump).</translation>
    </message>
    <message>
        <source>Restore the records database from a backup</source>
        <translation>Restaurar la base de datos de registros desde una copia de seguridad</translation>
    </message>
    <message>
        <source>Turmell databases (*.sqlite *.bak);;All files (*)</source>
        <translation>Bases de datos de Turmell (*.sqlite *.bak);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Restore database</source>
        <translation>Restaurar base de datos</translation>
    </message>
    <message>
        <source>Replace every record of %1 with the backup %2? The current file is kept as %1.before-restore.</source>
        <translation>¿Sustituir todos los registros de %1 por la copia %2? El archivo actual se conserva como %1.before-restore.</translation>
    </message>
    <message>
        <source>Nothing restored: %1</source>
        <translation>No se restauró nada: %1</translation>
    </message>
    <message>
        <source>Restored, but the database cannot be opened: %1</source>
        <translation>Restaurada, pero la base de datos no se puede abrir: %1</translation>
    </message>
    <message>
        <source>Restored from %1; the replaced file is kept as .before-restore.</source>
        <translation>Restaurada desde %1; el archivo sustituido se conserva como .before-restore.</translation>
    </message>
    <message>
        <source>Print the report</source>
        <translation>Imprimir el informe</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s)</source>
        <translation>
            <numerusform>%n muestra</numerusform>
            <numerusform>%n muestras</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Measuring a demo patient on the simulated device: %n visit(s), both ankles, the involved one catching up…</source>
        <translation>
            <numerusform>Midiendo un paciente de demostración en el dispositivo simulado: %n visita, ambos tobillos, el afectado recuperándose…</numerusform>
            <numerusform>Midiendo un paciente de demostración en el dispositivo simulado: %n visitas, ambos tobillos, el afectado recuperándose…</numerusform>
        </translation>
    </message>
    <message>
        <source>The demo visits could not be made: %1</source>
        <translation>No se pudieron crear las visitas de demostración: %1</translation>
    </message>
    <message>
        <source>Demo visits: %1 % measured</source>
        <translation>Visitas de demostración: %1 % medido</translation>
    </message>
    <message>
        <source>The session has no stored result: analyse it first.</source>
        <translation>La sesión no tiene ningún resultado guardado: analícela primero.</translation>
    </message>
    <message>
        <source>Export the progress report as PDF</source>
        <translation>Exportar el informe de evolución en PDF</translation>
    </message>
    <message>
        <source>Nothing to export as C3D: session %1 has no accepted trial yet.</source>
        <translation>Nada que exportar como C3D: la sesión %1 aún no tiene ningún ensayo aceptado.</translation>
    </message>
    <message>
        <source>Export the accepted trials as C3D</source>
        <translation>Exportar los ensayos aceptados como C3D</translation>
    </message>
    <message>
        <source>C3D motion files (*.c3d)</source>
        <translation>Archivos de movimiento C3D (*.c3d)</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n frame(s) of the accepted trials to %1.</source>
        <translation>
            <numerusform>Exportado %n fotograma de los ensayos aceptados a %1.</numerusform>
            <numerusform>Exportados %n fotogramas de los ensayos aceptados a %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing to put into an OpenSim model: analyse session %1 first.</source>
        <translation>Nada que llevar a un modelo de OpenSim: analice primero la sesión %1.</translation>
    </message>
    <message>
        <source>The OpenSim model needs the malleoli registered in session %1: register them, then analyse again.</source>
        <translation>El modelo de OpenSim necesita los maléolos registrados en la sesión %1: regístrelos y vuelva a analizar.</translation>
    </message>
    <message>
        <source>Choose the OpenSim model to adapt</source>
        <translation>Elija el modelo de OpenSim que adaptar</translation>
    </message>
    <message>
        <source>OpenSim models (*.osim)</source>
        <translation>Modelos de OpenSim (*.osim)</translation>
    </message>
    <message>
        <source>Save the adapted OpenSim model</source>
        <translation>Guardar el modelo de OpenSim adaptado</translation>
    </message>
    <message>
        <source>Wrote %1: the ankle and subtalar joints of the model turn about the measured axes.</source>
        <translation>Escrito %1: las articulaciones del tobillo y subastragalina del modelo giran sobre los ejes medidos.</translation>
    </message>
    <message>
        <source>Nothing to send to a health record yet: analyse session %1 first.</source>
        <translation>Aún no hay nada que enviar a una historia clínica: analice antes la sesión %1.</translation>
    </message>
    <message>
        <source>Export the pseudonymised HL7 FHIR bundle</source>
        <translation>Exportar el paquete HL7 FHIR seudonimizado</translation>
    </message>
    <message>
        <source>Export the HL7 FHIR bundle for the health record</source>
        <translation>Exportar el paquete HL7 FHIR para la historia clínica</translation>
    </message>
    <message>
        <source>FHIR JSON bundles (*.json)</source>
        <translation>Paquetes FHIR JSON (*.json)</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n observation(s), pseudonymised, to %1.</source>
        <translation>
            <numerusform>Exportada %n observación, seudonimizada, a %1.</numerusform>
            <numerusform>Exportadas %n observaciones, seudonimizadas, a %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exported %n observation(s) as an HL7 FHIR bundle to %1.</source>
        <translation>
            <numerusform>Exportada %n observación como paquete HL7 FHIR a %1.</numerusform>
            <numerusform>Exportadas %n observaciones como paquete HL7 FHIR a %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>The records could not be checked against their audit log: %1</source>
        <translation>No se pudieron comprobar los registros frente a su registro de auditoría: %1</translation>
    </message>
    <message numerus="yes">
        <source>These records were changed outside Turmell: %n row(s) no longer match the audit log (first: %1). Do not rely on them before `turmell-cli db check` has been read.</source>
        <translation>
            <numerusform>Estos registros se modificaron fuera de Turmell: %n fila ya no coincide con el registro de auditoría (%1). No confíe en ellos antes de leer «turmell-cli db check».</numerusform>
            <numerusform>Estos registros se modificaron fuera de Turmell: %n filas ya no coinciden con el registro de auditoría (la primera: %1). No confíe en ellos antes de leer «turmell-cli db check».</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n change(s) to these records were made outside Turmell (direct SQL); `turmell-cli db check` lists them.</source>
        <translation>
            <numerusform>%n cambio en estos registros se hizo fuera de Turmell (SQL directo); «turmell-cli db check» lo enumera.</numerusform>
            <numerusform>%n cambios en estos registros se hicieron fuera de Turmell (SQL directo); «turmell-cli db check» los enumera.</numerusform>
        </translation>
    </message>
    <message>
        <source>The session cannot be read: %1</source>
        <translation>No se puede leer la sesión: %1</translation>
    </message>
    <message>
        <source>Export the accepted trials as a pseudonymised C3D</source>
        <translation>Exportar los ensayos aceptados como C3D seudonimizado</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n frame(s) of the accepted trials, pseudonymised, to %1.</source>
        <translation>
            <numerusform>Exportado %n fotograma de los ensayos aceptados, seudonimizado, a %1.</numerusform>
            <numerusform>Exportados %n fotogramas de los ensayos aceptados, seudonimizados, a %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>administrator</source>
        <translation>administrador</translation>
    </message>
    <message>
        <source>clinician</source>
        <translation>clínico</translation>
    </message>
    <message>
        <source>researcher</source>
        <translation>investigador</translation>
    </message>
    <message>
        <source>Demo database (account %1)</source>
        <translation>Base de datos de demostración (cuenta %1)</translation>
    </message>
    <message>
        <source>Signed in: %1 (%2)</source>
        <translation>Sesión iniciada: %1 (%2)</translation>
    </message>
    <message>
        <source>The account %1 is disabled: ask an administrator.</source>
        <translation>La cuenta %1 está desactivada: consulte a un administrador.</translation>
    </message>
    <message>
        <source>The accounts cannot be read: %1</source>
        <translation>No se pueden leer las cuentas: %1</translation>
    </message>
    <message>
        <source>The account name or the password is wrong.</source>
        <translation>El nombre de la cuenta o la contraseña no son correctos.</translation>
    </message>
    <message>
        <source>A researcher account reads pseudonymised data only, with turmell-cli export --pseudonymise; the application is for clinicians and administrators.</source>
        <translation>Una cuenta de investigador solo lee datos seudonimizados, con turmell-cli export --pseudonymise; la aplicación es para clínicos y administradores.</translation>
    </message>
    <message>
        <source>No accounts</source>
        <translation>Sin cuentas</translation>
    </message>
    <message>
        <source>These records have no accounts: anyone who can open them can read and change every patient.</source>
        <translation>Estos registros no tienen cuentas: cualquiera que pueda abrirlos puede leer y cambiar todos los pacientes.</translation>
    </message>
    <message>
        <source>Create the administrator…</source>
        <translation>Crear el administrador…</translation>
    </message>
    <message>
        <source>The account name may have 1 to 32 lower-case letters, digits, &apos;.&apos;, &apos;_&apos; or &apos;-&apos;, starting with a letter.</source>
        <translation>El nombre de la cuenta puede tener de 1 a 32 letras minúsculas, dígitos, &apos;.&apos;, &apos;_&apos; o &apos;-&apos;, y empieza por una letra.</translation>
    </message>
    <message>
        <source>The password needs at least 10 characters, not all the same.</source>
        <translation>La contraseña necesita al menos 10 caracteres, no todos iguales.</translation>
    </message>
    <message>
        <source>The account could not be created: %1</source>
        <translation>No se pudo crear la cuenta: %1</translation>
    </message>
    <message>
        <source>The administrator %1 was created and is signed in. From now on Turmell asks for an account at start; add the others with turmell-cli account add.</source>
        <translation>Se creó el administrador %1 y tiene la sesión iniciada. A partir de ahora Turmell pide una cuenta al arrancar; añada las demás con turmell-cli account add.</translation>
    </message>
    <message>
        <source>The audit log could not record who opened this patient: %1</source>
        <translation>El registro de auditoría no pudo anotar quién abrió este paciente: %1</translation>
    </message>
    <message>
        <source>Only an administrator may %1; %2 is a clinician&apos;s account.</source>
        <translation>Solo un administrador puede %1; %2 es una cuenta de clínico.</translation>
    </message>
    <message>
        <source>These are the demo&apos;s records, for the simulated device only: measure patients on the device in records with accounts (choose them in File ▸ Settings…, then start Turmell again).</source>
        <translation>Estos son los registros de la demostración, solo para el dispositivo simulado: mida a los pacientes con el dispositivo en registros con cuentas (elíjalos en Archivo ▸ Configuración…, y vuelva a iniciar Turmell).</translation>
    </message>
    <message>
        <source>back up or restore the records</source>
        <translation>hacer o restaurar copias de seguridad de los registros</translation>
    </message>
    <message>
        <source>change the settings</source>
        <translation>cambiar la configuración</translation>
    </message>
    <message>
        <source>The account %1 is locked until %2 after %3 wrong passwords in a row: try again then, or ask an administrator to unlock it.</source>
        <translation>La cuenta %1 está bloqueada hasta el %2 tras %3 contraseñas incorrectas seguidas: vuelva a intentarlo entonces o pida a un administrador que la desbloquee.</translation>
    </message>
</context>
<context>
    <name>turmell::model::PatientListModel</name>
    <message>
        <source>Identifier</source>
        <translation>Identificador</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Birth date</source>
        <translation>Fecha de nacimiento</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>Sexo</translation>
    </message>
    <message>
        <source>Height (mm)</source>
        <translation>Altura (mm)</translation>
    </message>
    <message>
        <source>Weight (kg)</source>
        <translation>Peso (kg)</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a date (YYYY-MM-DD)</source>
        <translation>«%1» no es una fecha (AAAA-MM-DD)</translation>
    </message>
    <message>
        <source>sex must be female, male, other or unknown, not &quot;%1&quot;</source>
        <translation>el sexo debe ser female, male, other o unknown (femenino, masculino, otro, desconocido), no «%1»</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a height in mm</source>
        <translation>«%1» no es una altura en mm</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a weight in kg</source>
        <translation>«%1» no es un peso en kg</translation>
    </message>
    <message>
        <source>%1 (archived)</source>
        <translation>%1 (archivado)</translation>
    </message>
</context>
<context>
    <name>turmell::model::ResultListModel</name>
    <message>
        <source>Method</source>
        <translation>Método</translation>
    </message>
    <message>
        <source>TC axis direction</source>
        <translation>Dirección del eje TC</translation>
    </message>
    <message>
        <source>ST axis direction</source>
        <translation>Dirección del eje ST</translation>
    </message>
    <message>
        <source>Dorsiflexion (°)</source>
        <translation>Dorsiflexión (°)</translation>
    </message>
    <message>
        <source>Plantarflexion (°)</source>
        <translation>Flexión plantar (°)</translation>
    </message>
    <message>
        <source>Inversion (°)</source>
        <translation>Inversión (°)</translation>
    </message>
    <message>
        <source>Eversion (°)</source>
        <translation>Eversión (°)</translation>
    </message>
    <message>
        <source>RMS (mm)</source>
        <translation>RMS (mm)</translation>
    </message>
    <message>
        <source>Computed</source>
        <translation>Calculado</translation>
    </message>
</context>
<context>
    <name>turmell::model::SessionListModel</name>
    <message>
        <source>Side</source>
        <translation>Lado</translation>
    </message>
    <message>
        <source>Examiner</source>
        <translation>Examinador</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Ensayos</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>the side must be left or right, not &quot;%1&quot;</source>
        <translation>el lado debe ser left o right (izquierdo o derecho), no «%1»</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Fecha</translation>
    </message>
</context>
<context>
    <name>turmell::model::TrialListModel</name>
    <message>
        <source>Trial</source>
        <translation>Ensayo</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>a %1 trial cannot become &quot;%2&quot;; only complete and rejected trials swap</source>
        <translation>un ensayo %1 no puede pasar a «%2»; solo se intercambian ensayos completos y rechazados</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>End</source>
        <translation>Fin</translation>
    </message>
</context>
<context>
    <name>turmell::ui::CalibrationWizard</name>
    <message>
        <source>Sensor calibration</source>
        <translation>Calibración de los sensores</translation>
    </message>
    <message>
        <source>About 10 minutes. Each of the seven draw wires is pulled to known lengths; then the IMUs and the rest pose are checked.</source>
        <translation>Unos 10 minutos. Cada uno de los siete cables se extiende a longitudes conocidas; después se comprueban las IMU y la posición de reposo.</translation>
    </message>
    <message>
        <source>&lt;p&gt;You need:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;the calibration gauge with its marked lengths,&lt;/li&gt;&lt;li&gt;the device on a stable table, the platform in its home (portable) position, nobody&apos;s foot in it,&lt;/li&gt;&lt;li&gt;about 10 minutes.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;For each wire the wizard asks you to pull it to a gauge mark and hold it still; when the reading is steady, press &lt;b&gt;Record point&lt;/b&gt;. The wizard fits the wire&apos;s offset and scale (length = d + counts / s) and refuses a fit whose points are too few or do not lie on a line, with the reason.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Necesita:&lt;/p&gt;&lt;ul&gt;&lt;li&gt;el calibre de calibración con sus longitudes marcadas,&lt;/li&gt;&lt;li&gt;el dispositivo sobre una mesa estable, la plataforma en su posición de reposo (portátil), sin ningún pie en ella,&lt;/li&gt;&lt;li&gt;unos 10 minutos.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Para cada cable el asistente le pide que lo extienda hasta una marca del calibre y lo mantenga quieto; cuando la lectura sea estable, pulse &lt;b&gt;Registrar punto&lt;/b&gt;. El asistente ajusta el desplazamiento y la escala del cable (longitud = d + cuentas / s) y rechaza, indicando el motivo, un ajuste con demasiado pocos puntos o cuyos puntos no estén en una recta.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Device: %1 (%2)</source>
        <translation>Dispositivo: %1 (%2)</translation>
    </message>
    <message>
        <source>Simulated device: the wizard moves the simulated gauge jig for you.</source>
        <translation>Dispositivo simulado: el asistente mueve por usted el calibre simulado.</translation>
    </message>
    <message>
        <source>Wire %1 of %2: %3 (module %4)</source>
        <translation>Cable %1 de %2: %3 (módulo %4)</translation>
    </message>
    <message>
        <source>Pull the wire to each gauge length in turn, hold it still and record the point.</source>
        <translation>Extienda el cable a cada longitud del calibre por turno, manténgalo quieto y registre el punto.</translation>
    </message>
    <message>
        <source>The gauge marks to pull the wire to, in mm, separated by commas (at least two).</source>
        <translation>Las marcas del calibre hasta las que extender el cable, en mm, separadas por comas (al menos dos).</translation>
    </message>
    <message>
        <source>&amp;Gauge lengths (mm):</source>
        <translation>&amp;Longitudes del calibre (mm):</translation>
    </message>
    <message>
        <source>&amp;Record point</source>
        <translation>&amp;Registrar punto</translation>
    </message>
    <message>
        <source>Re&amp;do wire</source>
        <translation>Re&amp;hacer cable</translation>
    </message>
    <message>
        <source>Gauge length (mm)</source>
        <translation>Longitud del calibre (mm)</translation>
    </message>
    <message>
        <source>Filtered counts</source>
        <translation>Cuentas filtradas</translation>
    </message>
    <message>
        <source>Residual (mm)</source>
        <translation>Residuo (mm)</translation>
    </message>
    <message>
        <source>The gauge lengths are not valid: give positive lengths in mm within the sensor&apos;s range, separated by commas.</source>
        <translation>Las longitudes del calibre no son válidas: indique longitudes positivas en mm dentro del rango del sensor, separadas por comas.</translation>
    </message>
    <message>
        <source>Point %1 of %2: pull the wire to the &lt;b&gt;%3 mm&lt;/b&gt; mark and hold it still.</source>
        <translation>Punto %1 de %2: extienda el cable hasta la marca de &lt;b&gt;%3 mm&lt;/b&gt; y manténgalo quieto.</translation>
    </message>
    <message>
        <source>Let the wire go back to the platform.</source>
        <translation>Deje que el cable vuelva a la plataforma.</translation>
    </message>
    <message>
        <source>Waiting for readings…</source>
        <translation>Esperando lecturas…</translation>
    </message>
    <message>
        <source>● Steady: %1 counts</source>
        <translation>● Estable: %1 cuentas</translation>
    </message>
    <message>
        <source>○ Not steady yet (±%1 counts): hold still</source>
        <translation>○ Aún no es estable (±%1 cuentas): manténgalo quieto</translation>
    </message>
    <message>
        <source>The reading has not changed since the %1 mm point: pull the wire to the %2 mm mark first.</source>
        <translation>La lectura no ha cambiado desde el punto de %1 mm: extienda primero el cable hasta la marca de %2 mm.</translation>
    </message>
    <message>
        <source>Fitted: offset %1 mm, %2 counts/mm, RMS residual %3 mm.</source>
        <translation>Ajustado: desplazamiento %1 mm, %2 cuentas/mm, residuo RMS %3 mm.</translation>
    </message>
    <message>
        <source>IMUs at rest</source>
        <translation>IMU en reposo</translation>
    </message>
    <message>
        <source>Keep the device completely still on the table: both IMUs must see gravity straight along the base&apos;s vertical and no rotation; their gyroscope biases are recorded.</source>
        <translation>Mantenga el dispositivo completamente quieto sobre la mesa: ambas IMU deben ver la gravedad justo a lo largo de la vertical de la base y ninguna rotación; se registran los sesgos de sus giroscopios.</translation>
    </message>
    <message>
        <source>&amp;Check the IMUs</source>
        <translation>&amp;Comprobar las IMU</translation>
    </message>
    <message>
        <source>IMU</source>
        <translation>IMU</translation>
    </message>
    <message>
        <source>|g| (g)</source>
        <translation>|g| (g)</translation>
    </message>
    <message>
        <source>Tilt (°)</source>
        <translation>Inclinación (°)</translation>
    </message>
    <message>
        <source>Gyro bias (°/s)</source>
        <translation>Sesgo del giroscopio (°/s)</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Comprobación</translation>
    </message>
    <message>
        <source>IMU1 (base)</source>
        <translation>IMU1 (base)</translation>
    </message>
    <message>
        <source>IMU2 (platform)</source>
        <translation>IMU2 (plataforma)</translation>
    </message>
    <message>
        <source>%1: |a| %2 g, gyro %3 °/s</source>
        <translation>%1: |a| %2 g, giroscopio %3 °/s</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>correcta</translation>
    </message>
    <message>
        <source>fail: %1</source>
        <translation>fallo: %1</translation>
    </message>
    <message>
        <source>Both IMUs pass; their gyroscope biases are recorded with the calibration.</source>
        <translation>Ambas IMU son correctas; los sesgos de sus giroscopios se guardan con la calibración.</translation>
    </message>
    <message>
        <source>Refused: %1. Keep the device still and check again.</source>
        <translation>Rechazado: %1. Mantenga el dispositivo quieto y vuelva a comprobar.</translation>
    </message>
    <message>
        <source>Verification at the home pose</source>
        <translation>Verificación en la posición de reposo</translation>
    </message>
    <message>
        <source>All wires on the platform, the platform in its home position: the lengths read with the new calibration are compared with the device&apos;s design (paper Table 3).</source>
        <translation>Todos los cables en la plataforma y la plataforma en su posición de reposo: las longitudes leídas con la nueva calibración se comparan con el diseño del dispositivo (tabla 3 del artículo).</translation>
    </message>
    <message>
        <source>&amp;Verify</source>
        <translation>&amp;Verificar</translation>
    </message>
    <message>
        <source>Wire</source>
        <translation>Cable</translation>
    </message>
    <message>
        <source>Measured (mm)</source>
        <translation>Medida (mm)</translation>
    </message>
    <message>
        <source>Design (mm)</source>
        <translation>Diseño (mm)</translation>
    </message>
    <message>
        <source>Error (mm)</source>
        <translation>Error (mm)</translation>
    </message>
    <message>
        <source>Pass: largest wire error %1 mm (limit %2 mm), largest vertex error %3 mm.</source>
        <translation>Correcta: mayor error de cable %1 mm (límite %2 mm), mayor error de vértice %3 mm.</translation>
    </message>
    <message>
        <source>Fail: %1. Check that the platform is at home and no wire is slack, or go back and redo the wires.</source>
        <translation>Fallo: %1. Compruebe que la plataforma está en reposo y que ningún cable está flojo, o vuelva atrás y rehaga los cables.</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Resumen</translation>
    </message>
    <message>
        <source>Finish stores the calibration; it becomes the one in use for this device.</source>
        <translation>Finalizar guarda la calibración; pasa a ser la que está en uso para este dispositivo.</translation>
    </message>
    <message>
        <source>&amp;Examiner:</source>
        <translation>&amp;Examinador:</translation>
    </message>
    <message>
        <source>Device &amp;serial:</source>
        <translation>&amp;Número de serie del dispositivo:</translation>
    </message>
    <message>
        <source>Date:</source>
        <translation>Fecha:</translation>
    </message>
    <message>
        <source>Offset d (mm)</source>
        <translation>Desplazamiento d (mm)</translation>
    </message>
    <message>
        <source>Scale s (counts/mm)</source>
        <translation>Escala s (cuentas/mm)</translation>
    </message>
    <message>
        <source>RMS (mm)</source>
        <translation>RMS (mm)</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>Puntos</translation>
    </message>
    <message>
        <source>IMU%1 gyro bias %2 °/s</source>
        <translation>IMU%1: sesgo del giroscopio %2 °/s</translation>
    </message>
    <message>
        <source>The calibration could not be stored: %1</source>
        <translation>No se pudo guardar la calibración: %1</translation>
    </message>
    <message>
        <source>Calibrate the device</source>
        <translation>Calibrar el dispositivo</translation>
    </message>
    <message>
        <source>Refused: %1 (%2). Press Redo wire and record it again.</source>
        <translation>Rechazado: %1 (%2). Pulse Rehacer cable y vuelva a registrarlo.</translation>
    </message>
    <message>
        <source>the points do not determine a line: too few distinct lengths or too little span between them</source>
        <translation>los puntos no determinan una recta: hay muy pocas longitudes distintas o están demasiado próximas</translation>
    </message>
    <message>
        <source>the points do not lie on a line: a mark was misread or the wire moved</source>
        <translation>los puntos no están en una recta: se leyó mal una marca o el cable se movió</translation>
    </message>
    <message>
        <source>the counts do not grow with the length</source>
        <translation>las cuentas no crecen con la longitud</translation>
    </message>
    <message>
        <source>a reading is not a valid number</source>
        <translation>una lectura no es un número válido</translation>
    </message>
    <message>
        <source>the scale is far outside what this sensor can have: is the gauge in mm?</source>
        <translation>la escala está muy lejos de la que puede tener este sensor: ¿está el patrón en mm?</translation>
    </message>
    <message>
        <source>a gauge length is outside the wire&apos;s range: is the gauge in mm?</source>
        <translation>una longitud del patrón está fuera del rango del cable: ¿está el patrón en mm?</translation>
    </message>
    <message>
        <source>no points recorded</source>
        <translation>no hay puntos registrados</translation>
    </message>
</context>
<context>
    <name>turmell::ui::CaptureView</name>
    <message>
        <source>&lt;b&gt;Trials&lt;/b&gt;</source>
        <translation>&lt;b&gt;Ensayos&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%v of %m accepted</source>
        <translation>%v de %m aceptados</translation>
    </message>
    <message>
        <source>&amp;Begin capture</source>
        <translation>&amp;Iniciar captura</translation>
    </message>
    <message>
        <source>Start &amp;now</source>
        <translation>Empezar &amp;ahora</translation>
    </message>
    <message>
        <source>Start the trial without waiting for the movement trigger</source>
        <translation>Empezar el ensayo sin esperar al disparador de movimiento</translation>
    </message>
    <message>
        <source>S&amp;top now</source>
        <translation>&amp;Detener ahora</translation>
    </message>
    <message>
        <source>End the trial without waiting for the foot to rest</source>
        <translation>Terminar el ensayo sin esperar a que el pie repose</translation>
    </message>
    <message>
        <source>Trial quality</source>
        <translation>Calidad del ensayo</translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation>Muestras:</translation>
    </message>
    <message>
        <source>Range covered:</source>
        <translation>Rango cubierto:</translation>
    </message>
    <message>
        <source>Pose residual:</source>
        <translation>Residuo de la pose:</translation>
    </message>
    <message>
        <source>Other joint moved:</source>
        <translation>Movimiento de la otra articulación:</translation>
    </message>
    <message>
        <source>&amp;Accept trial</source>
        <translation>&amp;Aceptar ensayo</translation>
    </message>
    <message>
        <source>&amp;Redo trial</source>
        <translation>&amp;Repetir ensayo</translation>
    </message>
    <message>
        <source>Neutral</source>
        <translation>Neutro</translation>
    </message>
    <message>
        <source>Flexion</source>
        <translation>Flexión</translation>
    </message>
    <message>
        <source>Inversion</source>
        <translation>Inversión</translation>
    </message>
    <message>
        <source>Place the foot at rest in the neutral position and keep it still.</source>
        <translation>Coloque el pie en reposo en la posición neutra y manténgalo quieto.</translation>
    </message>
    <message>
        <source>Move the foot slowly up and down (dorsiflexion and plantarflexion) through the whole comfortable range, then let it rest.</source>
        <translation>Mueva el pie lentamente hacia arriba y hacia abajo (dorsiflexión y flexión plantar) en todo el rango cómodo y luego déjelo reposar.</translation>
    </message>
    <message>
        <source>Turn the sole slowly inwards and outwards (inversion and eversion) through the whole comfortable range, then let it rest.</source>
        <translation>Gire la planta lentamente hacia dentro y hacia fuera (inversión y eversión) en todo el rango cómodo y luego déjela reposar.</translation>
    </message>
    <message>
        <source>● Recording… %1 samples, %2 s</source>
        <translation>● Grabando… %1 muestras, %2 s</translation>
    </message>
    <message>
        <source>%1  %2 %3</source>
        <translation>%1  %2 %3</translation>
    </message>
    <message>
        <source>Guided capture</source>
        <translation>Captura guiada</translation>
    </message>
    <message>
        <source>Check the patient, the side and the calibration above, then begin. Each trial starts when the foot moves and ends when it rests.</source>
        <translation>Compruebe arriba el paciente, el lado y la calibración, y después empiece. Cada ensayo comienza cuando el pie se mueve y termina cuando reposa.</translation>
    </message>
    <message>
        <source>Capture complete</source>
        <translation>Captura completa</translation>
    </message>
    <message>
        <source>All trials are stored. Analyse the session to see the axes.</source>
        <translation>Todos los ensayos están guardados. Analice la sesión para ver los ejes.</translation>
    </message>
    <message>
        <source>Waiting for the movement to start…</source>
        <translation>Esperando a que empiece el movimiento…</translation>
    </message>
    <message>
        <source>● Recording…</source>
        <translation>● Grabando…</translation>
    </message>
    <message>
        <source>Trial finished: check its quality, then accept or redo it.</source>
        <translation>Ensayo terminado: revise su calidad y después acéptelo o repítalo.</translation>
    </message>
    <message>
        <source>&amp;Restart from first open trial</source>
        <translation>&amp;Reanudar la captura</translation>
    </message>
    <message>
        <source>%1 (at least %2)</source>
        <translation>%1 (al menos %2)</translation>
    </message>
    <message>
        <source>— (foot at rest)</source>
        <translation>— (pie en reposo)</translation>
    </message>
    <message>
        <source>%1° (at least %2°)</source>
        <translation>%1° (al menos %2°)</translation>
    </message>
    <message>
        <source>%1 mm RMS (at most %2 mm)</source>
        <translation>%1 mm RMS (como máximo %2 mm)</translation>
    </message>
    <message>
        <source>%1° (at most %2°)</source>
        <translation>%1° (como máximo %2°)</translation>
    </message>
    <message>
        <source>%1 samples</source>
        <translation>%1 muestras</translation>
    </message>
    <message>
        <source>%1 samples · %2°</source>
        <translation>%1 muestras · %2°</translation>
    </message>
    <message>
        <source>Step %1 of %2 — %3 %4</source>
        <translation>Paso %1 de %2 — %3 %4</translation>
    </message>
    <message>
        <source>θ1 (dorsi-/plantarflexion) &lt;b&gt;%1&lt;/b&gt; &amp;nbsp; θ2 (inversion/eversion) &lt;b&gt;%2&lt;/b&gt;</source>
        <translation>θ1 (dorsi-/flexión plantar) &lt;b&gt;%1&lt;/b&gt; &amp;nbsp; θ2 (inversión/eversión) &lt;b&gt;%2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Range reached in this trial: %1 to %2 = &lt;b&gt;&lt;span style=&apos;color:%5;&apos;&gt;%3&lt;/span&gt;&lt;/b&gt; (needs %4)</source>
        <translation>Rango alcanzado en este ensayo: de %1 a %2 = &lt;b&gt;&lt;span style=&apos;color:%5;&apos;&gt;%3&lt;/span&gt;&lt;/b&gt; (necesita %4)</translation>
    </message>
    <message>
        <source>Movement in this trial: %1 (the foot stays still in a neutral trial)</source>
        <translation>Movimiento en este ensayo: %1 (el pie permanece quieto en un ensayo neutro)</translation>
    </message>
    <message>
        <source>angles from the %1</source>
        <translation>ángulos según %1</translation>
    </message>
    <message>
        <source>The two IMUs measure the platform&apos;s rotation relative to the base without the wires, and the base IMU sees the base move on the shank: a slack or snagged wire, or a base that slips, shows as a disagreement.</source>
        <translation>Las dos IMU miden la rotación de la plataforma respecto a la base sin los cables, y la IMU de la base ve si la base se mueve sobre la pierna: un cable flojo o enganchado, o una base que se desliza, aparece como un desacuerdo.</translation>
    </message>
    <message>
        <source>IMU check:</source>
        <translation>Comprobación IMU:</translation>
    </message>
    <message>
        <source>checking…</source>
        <translation>comprobando…</translation>
    </message>
    <message>
        <source>wire %1 read short by up to %2 mm (slack), %3–%4 s</source>
        <translation>el cable %1 leyó corto hasta %2 mm (flojo), %3–%4 s</translation>
    </message>
    <message>
        <source>wire %1 read long by up to %2 mm (snagged), %3–%4 s</source>
        <translation>el cable %1 leyó largo hasta %2 mm (enganchado), %3–%4 s</translation>
    </message>
    <message>
        <source>the base moved on the shank by %1°, from %2 s</source>
        <translation>la base se movió sobre la pierna %1°, desde %2 s</translation>
    </message>
    <message>
        <source>the wires and the IMUs disagree, %1–%2 s (no single wire explains it)</source>
        <translation>los cables y las IMU no concuerdan, %1–%2 s (ningún cable por sí solo lo explica)</translation>
    </message>
    <message>
        <source>clean so far</source>
        <translation>sin fallos hasta ahora</translation>
    </message>
    <message>
        <source>The IMUs found a fault in this trial: redo it (check the wire or the base strap first), or accept it and the analysis leaves the flagged samples out.</source>
        <translation>Las IMU encontraron un fallo en este ensayo: repítalo (revise antes el cable o la correa de la base), o acéptelo y el análisis descartará las muestras señaladas.</translation>
    </message>
    <message numerus="yes">
        <source>&amp;Accept without %n flagged sample(s)</source>
        <translation>
            <numerusform>&amp;Aceptar sin %n muestra señalada</numerusform>
            <numerusform>&amp;Aceptar sin las %n muestras señaladas</numerusform>
        </translation>
    </message>
    <message>
        <source>not checked: %1</source>
        <translation>sin comprobar: %1</translation>
    </message>
    <message numerus="yes">
        <source>clean: the wires agree with the IMUs (%n sample(s) checked)</source>
        <translation>
            <numerusform>sin fallos: los cables concuerdan con las IMU (%n muestra comprobada)</numerusform>
            <numerusform>sin fallos: los cables concuerdan con las IMU (%n muestras comprobadas)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s) left out of the analysis</source>
        <translation>
            <numerusform>%n muestra descartada del análisis</numerusform>
            <numerusform>%n muestras descartadas del análisis</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>wire %1 left out of %n sample(s)</source>
        <translation>
            <numerusform>cable %1 descartado en %n muestra</numerusform>
            <numerusform>cable %1 descartado en %n muestras</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s) left out</source>
        <translation>
            <numerusform>%n muestra descartada</numerusform>
            <numerusform>%n muestras descartadas</numerusform>
        </translation>
    </message>
    <message>
        <source>IMU fault: %1</source>
        <translation>Fallo IMU: %1</translation>
    </message>
    <message>
        <source>The IMUs found a fault on wire %1: redo the trial (check the wire first), or accept it and the analysis solves those samples from the six other wires.</source>
        <translation>Las IMU han encontrado un fallo en el cable %1: repita el ensayo (revise antes el cable) o acéptelo y el análisis calculará esas muestras con los otros seis cables.</translation>
    </message>
    <message>
        <source>&amp;Accept, re-solved without wire %1</source>
        <translation>&amp;Aceptar, recalculado sin el cable %1</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s) re-solved without wire %1</source>
        <translation>
            <numerusform>%n muestra recalculada sin el cable %1</numerusform>
            <numerusform>%n muestras recalculadas sin el cable %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s) turned back by the base&apos;s rotation</source>
        <translation>
            <numerusform>%n muestra devuelta con el giro de la base</numerusform>
            <numerusform>%n muestras devueltas con el giro de la base</numerusform>
        </translation>
    </message>
    <message>
        <source>The IMUs found that the base slipped on the shank (%1°): redo the trial (tighten the strap first), or accept it and the analysis turns those samples back by the base&apos;s rotation and fits its shift.</source>
        <translation>Las IMU detectaron que la base se deslizó sobre la pierna (%1°): repita el ensayo (apriete antes la correa) o acéptelo y el análisis devolverá esas muestras con el giro de la base y ajustará su desplazamiento.</translation>
    </message>
    <message>
        <source>&amp;Accept, turned back by the base&apos;s rotation</source>
        <translation>&amp;Aceptar, devuelto con el giro de la base</translation>
    </message>
    <message numerus="yes">
        <source>%n sample(s) turned back by the base&apos;s %1°</source>
        <translation>
            <numerusform>%n muestra devuelta con el giro de %1° de la base</numerusform>
            <numerusform>%n muestras devueltas con el giro de %1° de la base</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>turmell::ui::ConnectionDialog</name>
    <message>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <source>Turmell-Meter on a serial &amp;port</source>
        <translation>Turmell-Meter en un &amp;puerto serie</translation>
    </message>
    <message>
        <source>e.g. /dev/ttyACM0 or COM3</source>
        <translation>p. ej. /dev/ttyACM0 o COM3</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>P&amp;uerto:</translation>
    </message>
    <message>
        <source>&amp;Baud rate:</source>
        <translation>&amp;Velocidad (baudios):</translation>
    </message>
    <message>
        <source>No serial ports detected; type the port name.</source>
        <translation>No se detectaron puertos serie; escriba el nombre del puerto.</translation>
    </message>
    <message>
        <source>&amp;Simulated device (no hardware needed)</source>
        <translation>Dispositivo &amp;simulado (sin hardware)</translation>
    </message>
    <message>
        <source>&amp;Replay a recorded file</source>
        <translation>&amp;Reproducir un archivo grabado</translation>
    </message>
    <message>
        <source>recorded raw stream</source>
        <translation>flujo en bruto grabado</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <source>Replay file</source>
        <translation>Archivo de reproducción</translation>
    </message>
    <message>
        <source>C&amp;onnect</source>
        <translation>C&amp;onectar</translation>
    </message>
</context>
<context>
    <name>turmell::ui::LivePlots</name>
    <message>
        <source>Wire lengths</source>
        <translation>Longitudes de los cables</translation>
    </message>
    <message>
        <source>Trigger: relative IMU acceleration and jerk</source>
        <translation>Disparador: aceleración relativa de las IMU y sobreaceleración</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>tiempo (s)</translation>
    </message>
    <message>
        <source>length (mm)</source>
        <translation>longitud (mm)</translation>
    </message>
    <message>
        <source>g  ·  g/s</source>
        <translation>g  ·  g/s</translation>
    </message>
    <message>
        <source>|IMU2 − IMU1| (g)</source>
        <translation>|IMU2 − IMU1| (g)</translation>
    </message>
    <message>
        <source>jerk (g/s)</source>
        <translation>sobreaceleración (g/s)</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>umbral</translation>
    </message>
    <message>
        <source>wire %1</source>
        <translation>cable %1</translation>
    </message>
</context>
<context>
    <name>turmell::ui::LiveView</name>
    <message>
        <source>View:</source>
        <translation>Vista:</translation>
    </message>
    <message>
        <source>&amp;Lateral</source>
        <translation>&amp;Lateral</translation>
    </message>
    <message>
        <source>&amp;Frontal</source>
        <translation>&amp;Frontal</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>&amp;Superior</translation>
    </message>
    <message>
        <source>drag to orbit · wheel to zoom</source>
        <translation>arrastre para orbitar · rueda para acercar</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#d62728&apos;&gt;●&lt;/span&gt; A &amp;nbsp; &lt;span style=&apos;color:#2ca02c&apos;&gt;●&lt;/span&gt; B &amp;nbsp; &lt;span style=&apos;color:#1f77b4&apos;&gt;●&lt;/span&gt; C &amp;nbsp; ● PM &amp;nbsp;&amp;nbsp; wire: &lt;span style=&apos;color:#555f6b&apos;&gt;■&lt;/span&gt; ok &amp;nbsp; &lt;span style=&apos;color:#f0a202&apos;&gt;■&lt;/span&gt; out of range &amp;nbsp; &lt;span style=&apos;color:#e01b24&apos;&gt;■&lt;/span&gt; high residual &amp;nbsp;&amp;nbsp; &lt;span style=&apos;color:#e6550d&apos;&gt;━&lt;/span&gt; TC &amp;nbsp; &lt;span style=&apos;color:#753fa8&apos;&gt;━&lt;/span&gt; ST</source>
        <translation>&lt;span style=&apos;color:#d62728&apos;&gt;●&lt;/span&gt; A &amp;nbsp; &lt;span style=&apos;color:#2ca02c&apos;&gt;●&lt;/span&gt; B &amp;nbsp; &lt;span style=&apos;color:#1f77b4&apos;&gt;●&lt;/span&gt; C &amp;nbsp; ● PM &amp;nbsp;&amp;nbsp; cable: &lt;span style=&apos;color:#555f6b&apos;&gt;■&lt;/span&gt; bien &amp;nbsp; &lt;span style=&apos;color:#f0a202&apos;&gt;■&lt;/span&gt; fuera de rango &amp;nbsp; &lt;span style=&apos;color:#e01b24&apos;&gt;■&lt;/span&gt; residuo alto &amp;nbsp;&amp;nbsp; &lt;span style=&apos;color:#e6550d&apos;&gt;━&lt;/span&gt; TC &amp;nbsp; &lt;span style=&apos;color:#753fa8&apos;&gt;━&lt;/span&gt; ST</translation>
    </message>
</context>
<context>
    <name>turmell::ui::MainWindow</name>
    <message>
        <source>Turmell %1</source>
        <translation>Turmell %1</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>En vivo</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>Captura</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Resultados</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Informe</translation>
    </message>
    <message>
        <source>Patients and sessions</source>
        <translation>Pacientes y sesiones</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>Listo</translation>
    </message>
    <message>
        <source>New &amp;patient…</source>
        <translation>Nuevo &amp;paciente…</translation>
    </message>
    <message>
        <source>Ctrl+N</source>
        <translation>Ctrl+N</translation>
    </message>
    <message>
        <source>Add a patient</source>
        <translation>Añadir un paciente</translation>
    </message>
    <message>
        <source>New &amp;session…</source>
        <translation>Nueva &amp;sesión…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+N</source>
        <translation>Ctrl+Shift+N</translation>
    </message>
    <message>
        <source>Start a session for the selected patient</source>
        <translation>Empezar una sesión para el paciente seleccionado</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>&amp;Configuración…</translation>
    </message>
    <message>
        <source>Ctrl+,</source>
        <translation>Ctrl+,</translation>
    </message>
    <message>
        <source>Language, thresholds, device profile, database</source>
        <translation>Idioma, umbrales, perfil del dispositivo, base de datos</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Connect…</source>
        <translation>&amp;Conectar…</translation>
    </message>
    <message>
        <source>Ctrl+K</source>
        <translation>Ctrl+K</translation>
    </message>
    <message>
        <source>Connect the device, the simulated device or a replay</source>
        <translation>Conectar el dispositivo, el dispositivo simulado o una reproducción</translation>
    </message>
    <message>
        <source>&amp;Disconnect</source>
        <translation>&amp;Desconectar</translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation>Ctrl+Shift+K</translation>
    </message>
    <message>
        <source>Close the device link</source>
        <translation>Cerrar la conexión con el dispositivo</translation>
    </message>
    <message>
        <source>Ca&amp;librate…</source>
        <translation>Ca&amp;librar…</translation>
    </message>
    <message>
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <source>Calibrate the wire sensors and IMUs</source>
        <translation>Calibrar los sensores de cable y las IMU</translation>
    </message>
    <message>
        <source>&amp;Register malleoli…</source>
        <translation>&amp;Registrar maléolos…</translation>
    </message>
    <message>
        <source>Ctrl+G</source>
        <translation>Ctrl+G</translation>
    </message>
    <message>
        <source>Mark the medial and lateral malleoli</source>
        <translation>Marcar los maléolos medial y lateral</translation>
    </message>
    <message>
        <source>&amp;Capture trials</source>
        <translation>&amp;Capturar ensayos</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>Guided capture of neutral, flexion and inversion trials</source>
        <translation>Captura guiada de ensayos neutro, de flexión y de inversión</translation>
    </message>
    <message>
        <source>&amp;Analyse</source>
        <translation>&amp;Analizar</translation>
    </message>
    <message>
        <source>F5</source>
        <translation>F5</translation>
    </message>
    <message>
        <source>Estimate the TC and ST axes and the range of motion</source>
        <translation>Estimar los ejes TC y ST y el rango de movimiento</translation>
    </message>
    <message>
        <source>Re&amp;port</source>
        <translation>In&amp;forme</translation>
    </message>
    <message>
        <source>Ctrl+P</source>
        <translation>Ctrl+P</translation>
    </message>
    <message>
        <source>Preview and export the session report</source>
        <translation>Previsualizar y exportar el informe de la sesión</translation>
    </message>
    <message>
        <source>&amp;Live</source>
        <translation>&amp;En vivo</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>&amp;Capture</source>
        <translation>&amp;Captura</translation>
    </message>
    <message>
        <source>Ctrl+2</source>
        <translation>Ctrl+2</translation>
    </message>
    <message>
        <source>&amp;Results</source>
        <translation>&amp;Resultados</translation>
    </message>
    <message>
        <source>Ctrl+3</source>
        <translation>Ctrl+3</translation>
    </message>
    <message>
        <source>Ctrl+4</source>
        <translation>Ctrl+4</translation>
    </message>
    <message>
        <source>&amp;About Turmell</source>
        <translation>&amp;Acerca de Turmell</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Device</source>
        <translation>&amp;Dispositivo</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>&amp;Sesión</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>About Turmell</source>
        <translation>Acerca de Turmell</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Turmell %1&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Measures the talocrural and subtalar axes of the ankle and its range of motion with the Turmell-Meter.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Turmell %1&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Mide los ejes talocrural y subastragalino del tobillo y su rango de movimiento con el Turmell-Meter.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>SIMULATED DEVICE</source>
        <translation>DISPOSITIVO SIMULADO</translation>
    </message>
    <message>
        <source>Re-&amp;analyse</source>
        <translation>Volver a &amp;analizar</translation>
    </message>
    <message>
        <source>Analyse the session again and store a new result; the earlier ones stay in the history</source>
        <translation>Analizar de nuevo la sesión y guardar un resultado nuevo; los anteriores quedan en el historial</translation>
    </message>
    <message>
        <source>&amp;Edit patient…</source>
        <translation>&amp;Editar paciente…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Change the selected patient&apos;s record</source>
        <translation>Modificar la ficha del paciente seleccionado</translation>
    </message>
    <message>
        <source>Archive or de&amp;lete patient…</source>
        <translation>Archivar o e&amp;liminar paciente…</translation>
    </message>
    <message>
        <source>Archive the selected patient (their records are kept), or delete a patient without sessions</source>
        <translation>Archivar al paciente seleccionado (se conservan sus registros), o eliminar un paciente sin sesiones</translation>
    </message>
    <message>
        <source>&amp;Back up database…</source>
        <translation>&amp;Copia de seguridad de la base de datos…</translation>
    </message>
    <message>
        <source>Write a checked copy of the records database</source>
        <translation>Escribir una copia comprobada de la base de datos de registros</translation>
    </message>
    <message>
        <source>&amp;Restore database…</source>
        <translation>&amp;Restaurar base de datos…</translation>
    </message>
    <message>
        <source>Replace the records database with a checked backup</source>
        <translation>Sustituir la base de datos de registros por una copia comprobada</translation>
    </message>
    <message>
        <source>&amp;Trials of this session…</source>
        <translation>E&amp;nsayos de esta sesión…</translation>
    </message>
    <message>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <source>Include or exclude trials from the analysis, with the reason</source>
        <translation>Incluir o excluir ensayos del análisis, con el motivo</translation>
    </message>
    <message>
        <source>Pr&amp;int report…</source>
        <translation>&amp;Imprimir informe…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Print the session report, with a preview</source>
        <translation>Imprimir el informe de la sesión, con vista previa</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Evolución</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>E&amp;volución</translation>
    </message>
    <message>
        <source>Ctrl+5</source>
        <translation>Ctrl+5</translation>
    </message>
    <message>
        <source>The patient&apos;s results over visits, both sides</source>
        <translation>Los resultados del paciente a lo largo de las visitas, ambos lados</translation>
    </message>
    <message>
        <source>&amp;C3D trajectories…</source>
        <translation>Trayectorias &amp;C3D…</translation>
    </message>
    <message>
        <source>The accepted trials&apos; platform points and both IMUs as a C3D file, for motion-analysis software</source>
        <translation>Los puntos de la plataforma y las dos IMU de los ensayos aceptados en un archivo C3D, para software de análisis del movimiento</translation>
    </message>
    <message>
        <source>&amp;OpenSim model with the measured axes…</source>
        <translation>Modelo de &amp;OpenSim con los ejes medidos…</translation>
    </message>
    <message>
        <source>A copy of your OpenSim model whose ankle and subtalar joints turn about this session&apos;s measured axes</source>
        <translation>Una copia de su modelo de OpenSim cuyas articulaciones del tobillo y subastragalina giran sobre los ejes medidos en esta sesión</translation>
    </message>
    <message>
        <source>E&amp;xport for other software</source>
        <translation>E&amp;xportar para otro software</translation>
    </message>
    <message>
        <source>HL7 &amp;FHIR observations for the health record…</source>
        <translation>Observaciones HL7 &amp;FHIR para la historia clínica…</translation>
    </message>
    <message>
        <source>The session&apos;s range of motion and axis angles, with their intervals and norms, as an HL7 FHIR R4 bundle for an electronic health record</source>
        <translation>El rango de movimiento y los ángulos de los ejes de la sesión, con sus intervalos y valores normales, como paquete HL7 FHIR R4 para una historia clínica electrónica</translation>
    </message>
    <message>
        <source>HL7 FHIR observations, &amp;pseudonymised…</source>
        <translation>Observaciones HL7 FHIR, &amp;seudonimizadas…</translation>
    </message>
    <message>
        <source>The same bundle without the patient&apos;s name, birth date or record number: a stable pseudonym identifies the patient, for research</source>
        <translation>El mismo paquete sin el nombre, la fecha de nacimiento ni el número de historia del paciente: un seudónimo estable lo identifica, para investigación</translation>
    </message>
    <message>
        <source>C3D trajectories, ps&amp;eudonymised…</source>
        <translation>Trayectorias C3D, s&amp;eudonimizadas…</translation>
    </message>
    <message>
        <source>The same file with a stable pseudonym as the subject instead of the patient&apos;s record number, for research</source>
        <translation>El mismo archivo con un seudónimo estable como sujeto en lugar del número de historia del paciente, para investigación</translation>
    </message>
    <message>
        <source>Turmell is locked. Sign in again to see the records.</source>
        <translation>Turmell está bloqueado. Inicie sesión de nuevo para ver los registros.</translation>
    </message>
    <message>
        <source>&amp;Lock</source>
        <translation>&amp;Bloquear</translation>
    </message>
    <message>
        <source>Ctrl+Shift+L</source>
        <translation>Ctrl+Shift+L</translation>
    </message>
    <message>
        <source>Hide the records until the password is typed again</source>
        <translation>Ocultar los registros hasta que se vuelva a escribir la contraseña</translation>
    </message>
</context>
<context>
    <name>turmell::ui::ManifoldChart</name>
    <message>
        <source>Click two points for the geodesic between them</source>
        <translation>Haga clic en dos puntos para ver la geodésica entre ellos</translation>
    </message>
    <message>
        <source>Manifold chart: click two points for the geodesic</source>
        <translation>Carta de la variedad: dos clics dan la geodésica</translation>
    </message>
    <message>
        <source>θ1, talocrural (°)  — dorsiflexion +</source>
        <translation>θ1, talocrural (°)  — dorsiflexión +</translation>
    </message>
    <message>
        <source>θ2, subtalar (°)  — inversion +</source>
        <translation>θ2, subastragalina (°)  — inversión +</translation>
    </message>
    <message>
        <source>range of motion</source>
        <translation>rango articular</translation>
    </message>
    <message>
        <source>geodesic</source>
        <translation>geodésica</translation>
    </message>
    <message>
        <source>picked</source>
        <translation>seleccionados</translation>
    </message>
    <message>
        <source>Shortest path of the platform centre: %1 mm</source>
        <translation>Recorrido más corto del centro de la plataforma: %1 mm</translation>
    </message>
    <message>
        <source>%1° dorsiflexion</source>
        <translation>%1° de flexión dorsal</translation>
    </message>
    <message>
        <source>%1° plantarflexion</source>
        <translation>%1° de flexión plantar</translation>
    </message>
    <message>
        <source>neutral flexion</source>
        <translation>flexión neutra</translation>
    </message>
    <message>
        <source>%1° inversion</source>
        <translation>%1° de inversión</translation>
    </message>
    <message>
        <source>%1° eversion</source>
        <translation>%1° de eversión</translation>
    </message>
    <message>
        <source>neither inverted nor everted</source>
        <translation>sin inversión ni eversión</translation>
    </message>
    <message>
        <source>Between the two chosen foot positions (%1; and %2) the centre of the foot platform travels %3 mm along the shortest path this ankle&apos;s two axes allow (the red line). It tells how far the foot moves between these positions with this ankle&apos;s own motion: compare it between sessions or with the other ankle at the same positions.</source>
        <translation>Entre las dos posiciones del pie elegidas (%1; y %2), el centro de la plataforma del pie recorre %3 mm por el camino más corto que permiten los dos ejes de este tobillo (la línea roja). Indica cuánto se desplaza el pie entre esas posiciones con el movimiento propio de este tobillo: compárelo entre sesiones o con el otro tobillo en las mismas posiciones.</translation>
    </message>
</context>
<context>
    <name>turmell::ui::ManifoldSurfaceView</name>
    <message>
        <source>3D view of the platform centre manifold</source>
        <translation>Vista 3D de la variedad del centro de la plataforma</translation>
    </message>
    <message>
        <source>Drag or use the arrow keys to turn, the wheel or +/− to zoom, double-click or Home to reset the view.</source>
        <translation>Arrastre o use las flechas para girar, la rueda o +/− para ampliar, doble clic o Inicio para restablecer la vista.</translation>
    </message>
    <message>
        <source>The PM surface appears here once the axes are estimated.</source>
        <translation>La superficie de PM aparece aquí una vez estimados los ejes.</translation>
    </message>
    <message>
        <source>base frame</source>
        <translation>sistema de la base</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
</context>
<context>
    <name>turmell::ui::NewSessionDialog</name>
    <message>
        <source>New session</source>
        <translation>Nueva sesión</translation>
    </message>
    <message>
        <source>Patient: &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>Paciente: &lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&amp;Left ankle</source>
        <translation>Tobillo &amp;izquierdo</translation>
    </message>
    <message>
        <source>&amp;Right ankle</source>
        <translation>Tobillo &amp;derecho</translation>
    </message>
    <message>
        <source>Which ankle is measured?</source>
        <translation>¿Qué tobillo se mide?</translation>
    </message>
    <message>
        <source>&amp;Examiner:</source>
        <translation>&amp;Examinador:</translation>
    </message>
    <message>
        <source>Choose the ankle that is measured.</source>
        <translation>Elija el tobillo que se mide.</translation>
    </message>
    <message>
        <source>Enter the examiner&apos;s name.</source>
        <translation>Escriba el nombre del examinador.</translation>
    </message>
</context>
<context>
    <name>turmell::ui::NoticeBar</name>
    <message>
        <source>Dismiss</source>
        <translation>Descartar</translation>
    </message>
</context>
<context>
    <name>turmell::ui::PatientDialog</name>
    <message>
        <source>Edit patient</source>
        <translation>Editar paciente</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Nuevo paciente</translation>
    </message>
    <message>
        <source>the clinic&apos;s record number</source>
        <translation>el número de historia de la clínica</translation>
    </message>
    <message>
        <source>&amp;Identifier:</source>
        <translation>&amp;Identificador:</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Nombre:</translation>
    </message>
    <message>
        <source>known</source>
        <translation>conocida</translation>
    </message>
    <message>
        <source>&amp;Birth date:</source>
        <translation>Fecha de &amp;nacimiento:</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>no registrado</translation>
    </message>
    <message>
        <source>female</source>
        <translation>mujer</translation>
    </message>
    <message>
        <source>male</source>
        <translation>hombre</translation>
    </message>
    <message>
        <source>other</source>
        <translation>otro</translation>
    </message>
    <message>
        <source>&amp;Sex:</source>
        <translation>&amp;Sexo:</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>&amp;Altura:</translation>
    </message>
    <message>
        <source>&amp;Weight:</source>
        <translation>&amp;Peso:</translation>
    </message>
    <message>
        <source>none / not recorded</source>
        <translation>ninguno / no registrado</translation>
    </message>
    <message>
        <source>left</source>
        <translation>izquierdo</translation>
    </message>
    <message>
        <source>right</source>
        <translation>derecho</translation>
    </message>
    <message>
        <source>The injured or operated ankle: the symmetry index compares it with the other one.</source>
        <translation>El tobillo lesionado u operado: el índice de simetría lo compara con el otro.</translation>
    </message>
    <message>
        <source>In&amp;volved side:</source>
        <translation>Lado a&amp;fectado:</translation>
    </message>
    <message>
        <source>&amp;Diagnosis:</source>
        <translation>&amp;Diagnóstico:</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>N&amp;otas:</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>&amp;Create patient</source>
        <translation>&amp;Crear paciente</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>No guardado: %1</translation>
    </message>
    <message>
        <source>Enter the patient&apos;s identifier (the clinic&apos;s record number).</source>
        <translation>Introduzca el identificador del paciente (el número de historia de la clínica).</translation>
    </message>
    <message>
        <source>Enter the patient&apos;s name.</source>
        <translation>Introduzca el nombre del paciente.</translation>
    </message>
    <message>
        <source>The height is in millimetres: %1 mm is not a height (e.g. 1720 mm).</source>
        <translation>La altura va en milímetros: %1 mm no es una altura (p. ej. 1720 mm).</translation>
    </message>
    <message>
        <source>The weight %1 kg is below 1 kg.</source>
        <translation>El peso de %1 kg es inferior a 1 kg.</translation>
    </message>
</context>
<context>
    <name>turmell::ui::PatientPanel</name>
    <message>
        <source>&lt;b&gt;Patients&lt;/b&gt;</source>
        <translation>&lt;b&gt;Pacientes&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Search name or identifier…</source>
        <translation>Buscar nombre o identificador…</translation>
    </message>
    <message>
        <source>New &amp;patient…</source>
        <translation>Nuevo &amp;paciente…</translation>
    </message>
    <message>
        <source>&lt;b&gt;Sessions&lt;/b&gt;</source>
        <translation>&lt;b&gt;Sesiones&lt;/b&gt;</translation>
    </message>
    <message>
        <source>New &amp;session…</source>
        <translation>Nueva &amp;sesión…</translation>
    </message>
</context>
<context>
    <name>turmell::ui::PlatformView</name>
    <message>
        <source>3D view of the device and platform</source>
        <translation>Vista 3D del dispositivo y la plataforma</translation>
    </message>
</context>
<context>
    <name>turmell::ui::ProgressChart</name>
    <message>
        <source>%1, %2: %3° ± %4°</source>
        <translation>%1, %2: %3° ± %4°</translation>
    </message>
    <message>
        <source>changed beyond measurement error since the previous visit</source>
        <translation>cambio más allá del error de medida desde la visita anterior</translation>
    </message>
</context>
<context>
    <name>turmell::ui::ProgressView</name>
    <message>
        <source>&lt;span style=&quot;color:%1&quot;&gt;●&lt;/span&gt; right ankle &amp;nbsp; &lt;span style=&quot;color:%2&quot;&gt;●&lt;/span&gt; left ankle &amp;nbsp; bars: 95 % interval &amp;nbsp; &lt;span style=&quot;color:%3&quot;&gt;◯&lt;/span&gt; changed beyond measurement error since the previous visit &amp;nbsp; - - - reference value</source>
        <translation>&lt;span style=&quot;color:%1&quot;&gt;●&lt;/span&gt; tobillo derecho &amp;nbsp; &lt;span style=&quot;color:%2&quot;&gt;●&lt;/span&gt; tobillo izquierdo &amp;nbsp; barras: intervalo del 95 % &amp;nbsp; &lt;span style=&quot;color:%3&quot;&gt;◯&lt;/span&gt; cambio más allá del error de medida desde la visita anterior &amp;nbsp; - - - valor de referencia</translation>
    </message>
    <message>
        <source>&lt;b&gt;Changes between visits&lt;/b&gt; of the</source>
        <translation>&lt;b&gt;Cambios entre visitas&lt;/b&gt; del</translation>
    </message>
    <message>
        <source>right ankle</source>
        <translation>tobillo derecho</translation>
    </message>
    <message>
        <source>left ankle</source>
        <translation>tobillo izquierdo</translation>
    </message>
    <message>
        <source>Progress &amp;report of this side…</source>
        <translation>&amp;Informe de evolución de este lado…</translation>
    </message>
    <message>
        <source>A PDF with every visit of the chosen side</source>
        <translation>Un PDF con todas las visitas del lado elegido</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Desde</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Hasta</translation>
    </message>
    <message>
        <source>Change (°)</source>
        <translation>Cambio (°)</translation>
    </message>
    <message>
        <source>± 95 %</source>
        <translation>± 95 %</translation>
    </message>
    <message>
        <source>Beyond measurement error</source>
        <translation>Más allá del error de medida</translation>
    </message>
    <message>
        <source>Day</source>
        <translation>Día</translation>
    </message>
    <message>
        <source>Left (°)</source>
        <translation>Izquierdo (°)</translation>
    </message>
    <message>
        <source>Right (°)</source>
        <translation>Derecho (°)</translation>
    </message>
    <message>
        <source>Left − right (°)</source>
        <translation>Izquierdo − derecho (°)</translation>
    </message>
    <message>
        <source>LSI (%)</source>
        <translation>Índice de simetría (%)</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Evolución</translation>
    </message>
    <message>
        <source>Choose a patient to see their results over visits.</source>
        <translation>Elija un paciente para ver sus resultados a lo largo de las visitas.</translation>
    </message>
    <message>
        <source>Progress — %1</source>
        <translation>Evolución — %1</translation>
    </message>
    <message>
        <source>No analysed session of this patient yet: the progress shows once a session has a stored result.</source>
        <translation>Este paciente aún no tiene ninguna sesión analizada: la evolución aparece cuando una sesión tiene un resultado guardado.</translation>
    </message>
    <message numerus="yes">
        <source>%n analysed visit(s) of the right ankle</source>
        <translation>
            <numerusform>%n visita analizada del tobillo derecho</numerusform>
            <numerusform>%n visitas analizadas del tobillo derecho</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n of the left</source>
        <translation>
            <numerusform>%n del izquierdo</numerusform>
            <numerusform>%n del izquierdo</numerusform>
        </translation>
    </message>
    <message>
        <source>involved side: %1</source>
        <translation>lado afectado: %1</translation>
    </message>
    <message>
        <source>Each session&apos;s newest result counts; left ankles are read in the right-ankle convention, so the two sides compare directly.</source>
        <translation>Cuenta el resultado más reciente de cada sesión; los tobillos izquierdos se leen en la convención del tobillo derecho, así que los dos lados se comparan directamente.</translation>
    </message>
    <message>
        <source>%1 (first)</source>
        <translation>%1 (primera)</translation>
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
        <source>not known (no interval)</source>
        <translation>desconocido (sin intervalo)</translation>
    </message>
    <message>
        <source>not judged (no repeatability known)</source>
        <translation>no valorado (repetibilidad desconocida)</translation>
    </message>
    <message numerus="yes">
        <source>The %1 has %n analysed visit(s): changes show from the second visit on.</source>
        <translation>
            <numerusform>El %1 tiene %n visita analizada: los cambios aparecen a partir de la segunda visita.</numerusform>
            <numerusform>El %1 tiene %n visitas analizadas: los cambios aparecen a partir de la segunda visita.</numerusform>
        </translation>
    </message>
    <message>
        <source>A change is beyond measurement error when its 95 % interval excludes zero with a between-visit repeatability of %1° (σ per visit) added for the ROM values. That figure is borrowed from goniometry (Konor et al. 2012): the Turmell-Meter has no test-retest study of its own yet.</source>
        <translation>Un cambio está más allá del error de medida cuando su intervalo del 95 % excluye el cero tras añadir, para los rangos articulares, una repetibilidad entre visitas de %1° (σ por visita). Esa cifra se toma de la goniometría (Konor et al. 2012): el Turmell-Meter aún no tiene un estudio test-retest propio.</translation>
    </message>
    <message>
        <source>A change is beyond measurement error when its 95 % interval excludes zero; no between-visit repeatability is added.</source>
        <translation>Un cambio está más allá del error de medida cuando su intervalo del 95 % excluye el cero; no se añade repetibilidad entre visitas.</translation>
    </message>
    <message>
        <source>For the axis angles no between-visit repeatability is known: their intervals hold the fits&apos; own uncertainty only, and are not flagged.</source>
        <translation>Para los ángulos de los ejes no se conoce la repetibilidad entre visitas: sus intervalos solo recogen la incertidumbre del propio ajuste, y no se señalan.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Left against right&lt;/b&gt; on each day both ankles were measured. LSI: involved (%1) / uninvolved × 100; below %2 % is shown in red (the usual return-to-sport threshold, set for the knee).</source>
        <translation>&lt;b&gt;Izquierdo frente a derecho&lt;/b&gt; cada día en que se midieron ambos tobillos. Índice de simetría: afectado (%1) / no afectado × 100; por debajo del %2 % se muestra en rojo (el umbral habitual de vuelta al deporte, fijado para la rodilla).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Left against right&lt;/b&gt; on each day both ankles were measured. No LSI: the patient&apos;s record names no involved side.</source>
        <translation>&lt;b&gt;Izquierdo frente a derecho&lt;/b&gt; cada día en que se midieron ambos tobillos. Sin índice de simetría: la ficha del paciente no indica el lado afectado.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Left against right&lt;/b&gt;: no day with both ankles measured yet.</source>
        <translation>&lt;b&gt;Izquierdo frente a derecho&lt;/b&gt;: aún no hay ningún día con ambos tobillos medidos.</translation>
    </message>
</context>
<context>
    <name>turmell::ui::RegistrationWizard</name>
    <message>
        <source>Anatomical registration</source>
        <translation>Registro anatómico</translation>
    </message>
    <message>
        <source>The malleoli give the first estimate of the ankle axes and the sagittal plane.</source>
        <translation>Los maléolos dan la primera estimación de los ejes del tobillo y del plano sagital.</translation>
    </message>
    <message>
        <source>&lt;ol&gt;&lt;li&gt;Fix the shank to the base and the foot to the platform with the straps.&lt;/li&gt;&lt;li&gt;Detach the reference point from module A&apos;s apex: module A&apos;s three wires now end at its tip, whose position the device trilaterates.&lt;/li&gt;&lt;li&gt;You will touch the most medial, then the most lateral malleolus point with the tip and hold it still while it is recorded.&lt;/li&gt;&lt;li&gt;Finally re-attach the reference point to the platform; the wizard checks that all seven wires fit the platform again.&lt;/li&gt;&lt;/ol&gt;</source>
        <translation>&lt;ol&gt;&lt;li&gt;Fije la pierna a la base y el pie a la plataforma con las correas.&lt;/li&gt;&lt;li&gt;Separe el punto de referencia del vértice del módulo A: los tres cables del módulo A terminan ahora en su punta, cuya posición el dispositivo obtiene por trilateración.&lt;/li&gt;&lt;li&gt;Tocará con la punta el punto más medial y después el más lateral de los maléolos y la mantendrá quieta mientras se registra.&lt;/li&gt;&lt;li&gt;Por último vuelva a unir el punto de referencia a la plataforma; el asistente comprueba que los siete cables vuelven a ajustarse a la plataforma.&lt;/li&gt;&lt;/ol&gt;</translation>
    </message>
    <message>
        <source>Simulated device: the wizard places the simulated reference tip for you.</source>
        <translation>Dispositivo simulado: el asistente coloca por usted la punta de referencia simulada.</translation>
    </message>
    <message>
        <source>Most medial malleolus point (MMP)</source>
        <translation>Punto más medial del maléolo (MMP)</translation>
    </message>
    <message>
        <source>Most lateral malleolus point (MLP)</source>
        <translation>Punto más lateral del maléolo (MLP)</translation>
    </message>
    <message>
        <source>Place the reference tip on the most medial point of the medial malleolus and hold it still.</source>
        <translation>Coloque la punta de referencia en el punto más medial del maléolo medial y manténgala quieta.</translation>
    </message>
    <message>
        <source>Place the reference tip on the most lateral point of the lateral malleolus and hold it still.</source>
        <translation>Coloque la punta de referencia en el punto más lateral del maléolo lateral y manténgala quieta.</translation>
    </message>
    <message>
        <source>&amp;Record MMP</source>
        <translation>&amp;Registrar MMP</translation>
    </message>
    <message>
        <source>&amp;Record MLP</source>
        <translation>&amp;Registrar MLP</translation>
    </message>
    <message>
        <source>Re&amp;do</source>
        <translation>Re&amp;hacer</translation>
    </message>
    <message>
        <source>Waiting for readings…</source>
        <translation>Esperando lecturas…</translation>
    </message>
    <message>
        <source>● Module A&apos;s wires steady</source>
        <translation>● Cables del módulo A estables</translation>
    </message>
    <message>
        <source>○ Not steady yet: hold the tip still</source>
        <translation>○ Aún no es estable: mantenga la punta quieta</translation>
    </message>
    <message>
        <source>MMP</source>
        <translation>MMP</translation>
    </message>
    <message>
        <source>MLP</source>
        <translation>MLP</translation>
    </message>
    <message>
        <source>%1: not recorded yet</source>
        <translation>%1: aún no registrado</translation>
    </message>
    <message>
        <source>%1: no point</source>
        <translation>%1: sin punto</translation>
    </message>
    <message>
        <source>%1 = %2 mm (base frame)</source>
        <translation>%1 = %2 mm (sistema de la base)</translation>
    </message>
    <message>
        <source>Recorded.</source>
        <translation>Registrado.</translation>
    </message>
    <message>
        <source>Refused: %1. Check both points (go Back for the MMP) and record again.</source>
        <translation>Rechazado: %1. Compruebe ambos puntos (vuelva Atrás para el MMP) y registre de nuevo.</translation>
    </message>
    <message>
        <source>Recorded. Malleoli %1 mm apart.</source>
        <translation>Registrado. Maléolos separados %1 mm.</translation>
    </message>
    <message>
        <source>Platform attachment</source>
        <translation>Unión a la plataforma</translation>
    </message>
    <message>
        <source>Re-attach module A&apos;s reference point (its apex) to the platform; the pose of all seven wires is checked.</source>
        <translation>Vuelva a unir el punto de referencia del módulo A (su vértice) a la plataforma; se comprueba la pose con los siete cables.</translation>
    </message>
    <message>
        <source>&amp;Check attachment</source>
        <translation>&amp;Comprobar la unión</translation>
    </message>
    <message>
        <source>Wire</source>
        <translation>Cable</translation>
    </message>
    <message>
        <source>Pose residual (mm)</source>
        <translation>Residuo de la pose (mm)</translation>
    </message>
    <message>
        <source>Attached: RMS residual %1 mm, largest %2 mm (limit %3 mm).</source>
        <translation>Unida: residuo RMS %1 mm, máximo %2 mm (límite %3 mm).</translation>
    </message>
    <message>
        <source>Refused: %1. Seat the reference point firmly on the platform and check again.</source>
        <translation>Rechazado: %1. Asiente firmemente el punto de referencia en la plataforma y vuelva a comprobar.</translation>
    </message>
    <message>
        <source>Initial axes</source>
        <translation>Ejes iniciales</translation>
    </message>
    <message>
        <source>The registration could not be stored: %1</source>
        <translation>No se pudo guardar el registro: %1</translation>
    </message>
    <message>
        <source>Register the malleoli</source>
        <translation>Registrar los maléolos</translation>
    </message>
    <message>
        <source>the three wire spheres do not meet</source>
        <translation>las tres esferas de los cables no se cortan</translation>
    </message>
    <message>
        <source>a wire length is not a number</source>
        <translation>la longitud de un cable no es un número</translation>
    </message>
    <message>
        <source>module A&apos;s wires cannot locate a tip</source>
        <translation>los cables del módulo A no pueden situar una punta</translation>
    </message>
    <message>
        <source>the tip would lie above the base</source>
        <translation>la punta quedaría por encima de la base</translation>
    </message>
    <message>
        <source>Refused: %1 (%2). Check that module A&apos;s three wires run freely to the tip, then press Redo.</source>
        <translation>Rechazado: %1 (%2). Compruebe que los tres cables del módulo A llegan libres hasta la punta y pulse Rehacer.</translation>
    </message>
    <message>
        <source>Where to place the reference tip</source>
        <translation>Dónde colocar la punta de referencia</translation>
    </message>
    <message>
        <source>Tip on the most medial point: the most prominent point of the inner ankle bone (medial malleolus).</source>
        <translation>Punta sobre el punto más medial: el punto más prominente del hueso interno del tobillo (maléolo medial).</translation>
    </message>
    <message>
        <source>Tip on the most lateral point: the most prominent point of the outer ankle bone (lateral malleolus), lower and further back than the medial one.</source>
        <translation>Punta sobre el punto más lateral: el punto más prominente del hueso externo del tobillo (maléolo lateral), más bajo y más posterior que el medial.</translation>
    </message>
    <message>
        <source>The two points the tip touches: the most prominent point of each ankle bone, inner (MMP) and outer (MLP).</source>
        <translation>Los dos puntos que toca la punta: el punto más prominente de cada maléolo, interno (MMP) y externo (MLP).</translation>
    </message>
    <message>
        <source>medial (inner)</source>
        <translation>medial (interno)</translation>
    </message>
    <message>
        <source>lateral (outer)</source>
        <translation>lateral (externo)</translation>
    </message>
    <message>
        <source>right ankle, front view</source>
        <translation>tobillo derecho, vista frontal</translation>
    </message>
    <message>
        <source>A first estimate of the talocrural (TC) and subtalar (ST) axes from the malleoli and average anatomy; the fit of the captured trials refines them.</source>
        <translation>Una primera estimación de los ejes talocrural (TC) y subastragalino (ST) a partir de los maléolos y de una anatomía media; el ajuste de los ensayos capturados los refina.</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=3&gt;&lt;tr&gt;&lt;td&gt;MMP&lt;/td&gt;&lt;td&gt;%1 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;MLP&lt;/td&gt;&lt;td&gt;%2 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;TC&lt;/b&gt; point from the MLP (M1)&lt;/td&gt;&lt;td&gt;%3 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;TC&lt;/b&gt; point from the MMP (M2)&lt;/td&gt;&lt;td&gt;%4 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;TC&lt;/b&gt; point on the sagittal plane (r1)&lt;/td&gt;&lt;td&gt;%5 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;TC&lt;/b&gt; direction ω1&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;ST&lt;/b&gt; point (r2, average anatomy)&lt;/td&gt;&lt;td&gt;%7 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;ST&lt;/b&gt; direction (model)&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Sagittal plane&lt;/td&gt;&lt;td&gt;through %9 mm, normal %10&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Malleoli apart&lt;/td&gt;&lt;td&gt;%11 mm&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;table cellpadding=3&gt;&lt;tr&gt;&lt;td&gt;MMP&lt;/td&gt;&lt;td&gt;%1 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;MLP&lt;/td&gt;&lt;td&gt;%2 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Punto de &lt;b&gt;TC&lt;/b&gt; a partir del MLP (M1)&lt;/td&gt;&lt;td&gt;%3 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Punto de &lt;b&gt;TC&lt;/b&gt; a partir del MMP (M2)&lt;/td&gt;&lt;td&gt;%4 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Punto de &lt;b&gt;TC&lt;/b&gt; en el plano sagital (r1)&lt;/td&gt;&lt;td&gt;%5 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Dirección ω1 de &lt;b&gt;TC&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Punto de &lt;b&gt;ST&lt;/b&gt; (r2, anatomía media)&lt;/td&gt;&lt;td&gt;%7 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Dirección de &lt;b&gt;ST&lt;/b&gt; (modelo)&lt;/td&gt;&lt;td&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Plano sagital&lt;/td&gt;&lt;td&gt;por %9 mm, normal %10&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Separación de los maléolos&lt;/td&gt;&lt;td&gt;%11 mm&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
</context>
<context>
    <name>turmell::ui::ReportView</name>
    <message>
        <source>Re&amp;fresh preview</source>
        <translation>&amp;Actualizar vista previa</translation>
    </message>
    <message>
        <source>Report &amp;language:</source>
        <translation>&amp;Idioma del informe:</translation>
    </message>
    <message>
        <source>Export &amp;PDF…</source>
        <translation>Exportar &amp;PDF…</translation>
    </message>
    <message>
        <source>Export &amp;CSV…</source>
        <translation>Exportar &amp;CSV…</translation>
    </message>
    <message>
        <source>&lt;p&gt;No report yet: analyse the session first.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Aún no hay informe: analice primero la sesión.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>This session</source>
        <translation>Esta sesión</translation>
    </message>
    <message>
        <source>Progress: every visit of this side</source>
        <translation>Evolución: todas las visitas de este lado</translation>
    </message>
    <message>
        <source>The session&apos;s report, or the progress report of every analysed visit of this session&apos;s ankle</source>
        <translation>El informe de la sesión, o el informe de evolución de todas las visitas analizadas del tobillo de esta sesión</translation>
    </message>
    <message>
        <source>Re&amp;port of:</source>
        <translation>In&amp;forme de:</translation>
    </message>
    <message>
        <source>&lt;p&gt;No progress report yet: this side has no analysed visit.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Aún no hay informe de evolución: este lado no tiene ninguna visita analizada.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>turmell::ui::ResultsView</name>
    <message>
        <source>circle method</source>
        <translation>método de circunferencias</translation>
    </message>
    <message>
        <source>two-axis PoE fit</source>
        <translation>ajuste PoE de dos ejes</translation>
    </message>
    <message>
        <source>Compare with the &amp;circle method</source>
        <translation>Comparar con el método de &amp;circunferencias</translation>
    </message>
    <message>
        <source>Fitting… %p%</source>
        <translation>Ajustando… %p%</translation>
    </message>
    <message>
        <source>Cancel fit</source>
        <translation>Cancelar ajuste</translation>
    </message>
    <message>
        <source>&lt;b&gt;Axes&lt;/b&gt; (base frame, mm; sagittal point on y = 0)</source>
        <translation>&lt;b&gt;Ejes&lt;/b&gt; (sistema de la base, mm; punto sagital en y = 0)</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>Dirección</translation>
    </message>
    <message>
        <source>Sagittal point (mm)</source>
        <translation>Punto sagital (mm)</translation>
    </message>
    <message>
        <source>± direction (95 %)</source>
        <translation>± dirección (95 %)</translation>
    </message>
    <message>
        <source>± point (95 %)</source>
        <translation>± punto (95 %)</translation>
    </message>
    <message>
        <source>Identifiable</source>
        <translation>Identificable</translation>
    </message>
    <message>
        <source>Movement</source>
        <translation>Movimiento</translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation>Rango (°)</translation>
    </message>
    <message>
        <source>± 95 %</source>
        <translation>± 95 %</translation>
    </message>
    <message>
        <source>&lt;b&gt;Left / right&lt;/b&gt;</source>
        <translation>&lt;b&gt;Izquierdo / derecho&lt;/b&gt;</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Izquierdo</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Derecho</translation>
    </message>
    <message>
        <source>Right − left</source>
        <translation>Derecho − izquierdo</translation>
    </message>
    <message>
        <source>No results yet: capture the trials, then analyse the session (F5).</source>
        <translation>Aún no hay resultados: capture los ensayos y después analice la sesión (F5).</translation>
    </message>
    <message>
        <source>Method: %1 · RMS residual %2 mm</source>
        <translation>Método: %1 · residuo RMS %2 mm</translation>
    </message>
    <message>
        <source>An axis is not identifiable from these trials: its numbers are not reliable. Capture trials with a larger range.</source>
        <translation>Un eje no es identificable con estos ensayos: sus valores no son fiables. Capture ensayos con un rango mayor.</translation>
    </message>
    <message>
        <source>Compare with the &amp;PoE fit</source>
        <translation>Comparar con el ajuste &amp;PoE</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message>
        <source>NO — not reliable</source>
        <translation>NO — no fiable</translation>
    </message>
    <message>
        <source>TC</source>
        <translation>TC</translation>
    </message>
    <message>
        <source>ST</source>
        <translation>ST</translation>
    </message>
    <message>
        <source>Dorsiflexion</source>
        <translation>Dorsiflexión</translation>
    </message>
    <message>
        <source>Plantarflexion</source>
        <translation>Flexión plantar</translation>
    </message>
    <message>
        <source>Inversion</source>
        <translation>Inversión</translation>
    </message>
    <message>
        <source>Eversion</source>
        <translation>Eversión</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Dorsiflexion (°)</source>
        <translation>Dorsiflexión (°)</translation>
    </message>
    <message>
        <source>Plantarflexion (°)</source>
        <translation>Flexión plantar (°)</translation>
    </message>
    <message>
        <source>Inversion (°)</source>
        <translation>Inversión (°)</translation>
    </message>
    <message>
        <source>Eversion (°)</source>
        <translation>Eversión (°)</translation>
    </message>
    <message>
        <source>TC direction z</source>
        <translation>Dirección TC z</translation>
    </message>
    <message>
        <source>ST direction z</source>
        <translation>Dirección ST z</translation>
    </message>
    <message>
        <source>&lt;b&gt;PM surface (3D)&lt;/b&gt; with the trials on it</source>
        <translation>&lt;b&gt;Superficie PM (3D)&lt;/b&gt; con los ensayos sobre ella</translation>
    </message>
    <message>
        <source>Plücker moment (mm)</source>
        <translation>Momento de Plücker (mm)</translation>
    </message>
    <message>
        <source>m = p × ω: with the direction ω, the axis&apos;s Plücker coordinates (ω : m)</source>
        <translation>m = p × ω: con la dirección ω, las coordenadas de Plücker del eje (ω : m)</translation>
    </message>
    <message>
        <source>Every stored result of this session; choose one to show it</source>
        <translation>Todos los resultados guardados de esta sesión; elija uno para mostrarlo</translation>
    </message>
    <message>
        <source>&amp;History:</source>
        <translation>&amp;Historial:</translation>
    </message>
    <message>
        <source>an unknown date</source>
        <translation>una fecha desconocida</translation>
    </message>
    <message>
        <source>computed %1 by %2</source>
        <translation>calculado el %1 por %2</translation>
    </message>
    <message>
        <source>an unknown version</source>
        <translation>una versión desconocida</translation>
    </message>
    <message>
        <source>%1 against the %2</source>
        <translation>%1 frente al %2</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>Diferencia</translation>
    </message>
    <message>
        <source>Directions: the angle between the two axes. Sagittal points: the distance between them. Otherwise %1 minus %2.</source>
        <translation>Direcciones: el ángulo entre los dos ejes. Puntos sagitales: la distancia entre ellos. En lo demás, %1 menos %2.</translation>
    </message>
    <message>
        <source>%1 direction</source>
        <translation>Dirección de %1</translation>
    </message>
    <message>
        <source>%1 identifiable</source>
        <translation>%1 identificable</translation>
    </message>
    <message>
        <source>RMS residual (mm)</source>
        <translation>Residuo RMS (mm)</translation>
    </message>
    <message>
        <source>%1 point (mm)</source>
        <translation>Punto de %1 (mm)</translation>
    </message>
    <message>
        <source>TC axis to the shank axis</source>
        <translation>Eje TC respecto al eje de la pierna</translation>
    </message>
    <message>
        <source>TC deviation in the transverse plane</source>
        <translation>Desviación del TC en el plano transversal</translation>
    </message>
    <message>
        <source>ST inclination above the transverse plane</source>
        <translation>Inclinación del ST sobre el plano transversal</translation>
    </message>
    <message>
        <source>ST medial deviation</source>
        <translation>Desviación medial del ST</translation>
    </message>
    <message>
        <source>Value (°)</source>
        <translation>Valor (°)</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Referencia</translation>
    </message>
    <message>
        <source>Technical details: axes in the device&apos;s base frame</source>
        <translation>Detalles técnicos: ejes en el sistema de la base del dispositivo</translation>
    </message>
    <message>
        <source>left ankle</source>
        <translation>tobillo izquierdo</translation>
    </message>
    <message>
        <source>right ankle</source>
        <translation>tobillo derecho</translation>
    </message>
    <message>
        <source>&lt;b&gt;Clinical summary&lt;/b&gt; — %1; axis angles in the right-ankle convention%2, device frame</source>
        <translation>&lt;b&gt;Resumen clínico&lt;/b&gt; — %1; ángulos de los ejes en la convención del tobillo derecho%2, sistema del dispositivo</translation>
    </message>
    <message>
        <source> (this left ankle mirrored)</source>
        <translation> (este tobillo izquierdo reflejado)</translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation>Rango articular</translation>
    </message>
    <message>
        <source>Axis angles</source>
        <translation>Ángulos de los ejes</translation>
    </message>
    <message>
        <source>&lt;b&gt;Limb symmetry index&lt;/b&gt; (involved %1 / uninvolved × 100; %2 % is the usual return-to-sport threshold, set for the knee): %3</source>
        <translation>&lt;b&gt;Índice de simetría&lt;/b&gt; (%1 afectado / no afectado × 100; %2 % es el umbral habitual de vuelta al deporte, fijado para la rodilla): %3</translation>
    </message>
    <message>
        <source>left</source>
        <translation>izquierdo</translation>
    </message>
    <message>
        <source>right</source>
        <translation>derecho</translation>
    </message>
    <message>
        <source>&lt;b&gt;Range of motion as fitted&lt;/b&gt; (in the senses of the fitted axes)</source>
        <translation>&lt;b&gt;Rango articular del ajuste&lt;/b&gt; (en los sentidos de los ejes ajustados)</translation>
    </message>
    <message>
        <source>References:</source>
        <translation>Referencias:</translation>
    </message>
    <message>
        <source>ROM: AAOS 1965 normal values</source>
        <translation>rango: valores normales de la AAOS (1965)</translation>
    </message>
    <message>
        <source>axis angles: %1</source>
        <translation>ángulos de los ejes: %1</translation>
    </message>
    <message>
        <source>axis angles: Isman &amp; Inman 1969, means only (no spread published)</source>
        <translation>ángulos de los ejes: Isman e Inman 1969, solo medias (no se publicó la dispersión)</translation>
    </message>
    <message>
        <source>Against the reference</source>
        <translation>Frente a la referencia</translation>
    </message>
    <message>
        <source>ROM: bar with its 95 % interval, green line at the normal value. Axis angles: point with its 95 % interval, green line at the published mean (means only: no normal band is published).</source>
        <translation>Rango articular: barra con su intervalo del 95 %, línea verde en el valor normal. Ángulos de los ejes: punto con su intervalo del 95 %, línea verde en la media publicada (solo medias: no se ha publicado una banda normal).</translation>
    </message>
</context>
<context>
    <name>turmell::ui::Scene3DWidget</name>
    <message>
        <source>3D view unavailable: no OpenGL on this display.</source>
        <translation>Vista 3D no disponible: esta pantalla no tiene OpenGL.</translation>
    </message>
</context>
<context>
    <name>turmell::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>Configuración</translation>
    </message>
    <message>
        <source>&amp;Language (after restart):</source>
        <translation>&amp;Idioma (tras reiniciar):</translation>
    </message>
    <message>
        <source> g/s</source>
        <translation> g/s</translation>
    </message>
    <message>
        <source>&amp;Jerk threshold:</source>
        <translation>Umbral de &amp;sobreaceleración:</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Trial ends after &amp;quiet for:</source>
        <translation>El ensayo termina tras &amp;reposo durante:</translation>
    </message>
    <message>
        <source>&amp;Neutral trials:</source>
        <translation>Ensayos &amp;neutros:</translation>
    </message>
    <message>
        <source>&amp;Flexion and inversion trials each:</source>
        <translation>Ensayos de &amp;flexión y de inversión (cada uno):</translation>
    </message>
    <message>
        <source> days</source>
        <translation> días</translation>
    </message>
    <message>
        <source>Warn when the calibration is older than:</source>
        <translation>Avisar si la calibración tiene más de:</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Live plot &amp;window:</source>
        <translation>&amp;Ventana de las gráficas en vivo:</translation>
    </message>
    <message>
        <source>built-in prototype</source>
        <translation>prototipo integrado</translation>
    </message>
    <message>
        <source>Device &amp;profile:</source>
        <translation>&amp;Perfil del dispositivo:</translation>
    </message>
    <message>
        <source>Device profile</source>
        <translation>Perfil del dispositivo</translation>
    </message>
    <message>
        <source>default location</source>
        <translation>ubicación predeterminada</translation>
    </message>
    <message>
        <source>&amp;Database:</source>
        <translation>&amp;Base de datos:</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>Base de datos</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>σ per visit added to a ROM change before it is called beyond measurement error (0: none). The default 2.8° is borrowed from goniometry (Konor et al. 2012) until the Turmell-Meter has a test-retest study of its own.</source>
        <translation>σ por visita que se añade a un cambio del rango articular antes de considerarlo más allá del error de medida (0: ninguna). El valor por defecto de 2,8° se toma de la goniometría (Konor et al. 2012) hasta que el Turmell-Meter tenga un estudio test-retest propio.</translation>
    </message>
    <message>
        <source>Between-visit &amp;repeatability of ROM:</source>
        <translation>&amp;Repetibilidad entre visitas del rango articular:</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nunca</translation>
    </message>
    <message>
        <source>On records with accounts, Turmell hides them after this long without use until the password is typed again.</source>
        <translation>En registros con cuentas, Turmell los oculta tras este tiempo sin uso hasta que se vuelva a escribir la contraseña.</translation>
    </message>
    <message>
        <source>&amp;Lock when unused for:</source>
        <translation>&amp;Bloquear tras un tiempo sin uso de:</translation>
    </message>
</context>
<context>
    <name>turmell::ui::SignInDialog</name>
    <message>
        <source>Turmell is locked</source>
        <translation>Turmell está bloqueado</translation>
    </message>
    <message>
        <source>Create the administrator</source>
        <translation>Crear el administrador</translation>
    </message>
    <message>
        <source>Sign in to Turmell</source>
        <translation>Iniciar sesión en Turmell</translation>
    </message>
    <message>
        <source>These records are protected: sign in with your account.</source>
        <translation>Estos registros están protegidos: inicie sesión con su cuenta.</translation>
    </message>
    <message>
        <source>Turmell was locked because nobody used it for a while. The work goes on behind the lock (a capture keeps recording); enter your password to see it again.</source>
        <translation>Turmell se bloqueó porque nadie lo usó durante un rato. El trabajo sigue tras el bloqueo (una captura sigue grabando); escriba su contraseña para verlo de nuevo.</translation>
    </message>
    <message>
        <source>These records have no accounts yet: anyone who can open them can read and change every patient. Create the administrator, who then adds an account for each clinician and researcher (turmell-cli account add).</source>
        <translation>Estos registros aún no tienen cuentas: cualquiera que pueda abrirlos puede leer y cambiar todos los pacientes. Cree el administrador, que después añade una cuenta para cada clínico e investigador (turmell-cli account add).</translation>
    </message>
    <message>
        <source>Records: %1</source>
        <translation>Registros: %1</translation>
    </message>
    <message>
        <source>e.g. m.garcia</source>
        <translation>p. ej. m.garcia</translation>
    </message>
    <message>
        <source>&amp;Account:</source>
        <translation>&amp;Cuenta:</translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation>&amp;Nombre completo:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>Con&amp;traseña:</translation>
    </message>
    <message>
        <source>&amp;Repeat it:</source>
        <translation>&amp;Repítala:</translation>
    </message>
    <message>
        <source>at least 10 characters</source>
        <translation>al menos 10 caracteres</translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation>&amp;Desbloquear</translation>
    </message>
    <message>
        <source>&amp;Create</source>
        <translation>C&amp;rear</translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation>&amp;Iniciar sesión</translation>
    </message>
    <message>
        <source>&amp;Quit Turmell</source>
        <translation>&amp;Salir de Turmell</translation>
    </message>
    <message>
        <source>&amp;Not now</source>
        <translation>A&amp;hora no</translation>
    </message>
    <message>
        <source>Enter the account&apos;s name.</source>
        <translation>Escriba el nombre de la cuenta.</translation>
    </message>
    <message>
        <source>Enter the password.</source>
        <translation>Escriba la contraseña.</translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>Las dos contraseñas no coinciden.</translation>
    </message>
</context>
<context>
    <name>turmell::ui::StatusBanner</name>
    <message>
        <source>LEFT ankle</source>
        <translation>Tobillo IZQUIERDO</translation>
    </message>
    <message>
        <source>RIGHT ankle</source>
        <translation>Tobillo DERECHO</translation>
    </message>
    <message>
        <source>Side not set</source>
        <translation>Lado sin definir</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <source>Simulated device</source>
        <translation>Dispositivo simulado</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>Reproducción</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Desconectado</translation>
    </message>
    <message>
        <source>No patient selected</source>
        <translation>Ningún paciente seleccionado</translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation>Paciente: %1</translation>
    </message>
    <message>
        <source>Patient: %1 (%2)</source>
        <translation>Paciente: %1 (%2)</translation>
    </message>
    <message>
        <source>Link lost, reconnecting…</source>
        <translation>Conexión perdida, reconectando…</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message numerus="yes">
        <source>%n dropped</source>
        <translation>
            <numerusform>%n perdida</numerusform>
            <numerusform>%n perdidas</numerusform>
        </translation>
    </message>
    <message>
        <source>No calibration</source>
        <translation>Sin calibración</translation>
    </message>
    <message>
        <source>Calibrated today</source>
        <translation>Calibrado hoy</translation>
    </message>
    <message numerus="yes">
        <source>Calibrated %n day(s) ago</source>
        <translation>
            <numerusform>Calibrado hace %n día</numerusform>
            <numerusform>Calibrado hace %n días</numerusform>
        </translation>
    </message>
    <message>
        <source>other device!</source>
        <translation>¡otro dispositivo!</translation>
    </message>
    <message>
        <source>recalibrate</source>
        <translation>recalibrar</translation>
    </message>
    <message>
        <source>Calibration of %1, %2</source>
        <translation>Calibración de %1, %2</translation>
    </message>
    <message>
        <source>Link lost, reconnecting to %1…</source>
        <translation>Enlace perdido, reconectando a %1…</translation>
    </message>
    <message>
        <source>SIMULATED</source>
        <translation>SIMULADO</translation>
    </message>
    <message>
        <source>Data from the simulated device, not from a patient</source>
        <translation>Datos del dispositivo simulado, no de un paciente</translation>
    </message>
</context>
<context>
    <name>turmell::ui::SteadyReadingPage</name>
    <message>
        <source>● All wires steady</source>
        <translation>● Todos los cables estables</translation>
    </message>
    <message>
        <source>○ Waiting for all wires to be steady…</source>
        <translation>○ Esperando a que todos los cables estén estables…</translation>
    </message>
</context>
<context>
    <name>turmell::ui::TrialReviewDialog</name>
    <message>
        <source>Trials of this session</source>
        <translation>Ensayos de esta sesión</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Only the ticked complete trials enter the analysis. Untick a trial to exclude it and give the reason; the report lists it. Interrupted trials are kept but never analysed.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;Solo los ensayos completos marcados entran en el análisis. Desmarque un ensayo para excluirlo e indique el motivo; el informe lo recoge. Los ensayos interrumpidos se conservan pero nunca se analizan.</translation>
    </message>
    <message>
        <source>#</source>
        <translation>n.º</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Ensayo</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Muestras</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Inicio</translation>
    </message>
    <message>
        <source>Included</source>
        <translation>Incluido</translation>
    </message>
    <message>
        <source>Reason for excluding</source>
        <translation>Motivo de la exclusión</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>never analysed</source>
        <translation>nunca se analiza</translation>
    </message>
    <message>
        <source>Give the reason for excluding trial %1.</source>
        <translation>Indique el motivo para excluir el ensayo %1.</translation>
    </message>
    <message>
        <source>No %1 trial is included: the analysis needs at least one of each kind.</source>
        <translation>No hay ningún ensayo de %1 incluido: el análisis necesita al menos uno de cada tipo.</translation>
    </message>
    <message>
        <source>Included: %1 neutral, %2 flexion, %3 inversion.</source>
        <translation>Incluidos: %1 neutro, %2 de flexión, %3 de inversión.</translation>
    </message>
</context>
</TS>
