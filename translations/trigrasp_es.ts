<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es_ES">
<context>
    <name>PipelineSteps</name>
    <message>
        <source>1. Grasp matrix and internal-force basis</source>
        <translation>1. Matriz de agarre y base de fuerzas internas</translation>
    </message>
    <message>
        <source>eqs 1, 2, 5</source>
        <translation>ecs. 1, 2, 5</translation>
    </message>
    <message>
        <source>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</source>
        <translation>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</translation>
    </message>
    <message>
        <source>W N = 0: the three pairs push along the lines joining the contacts</source>
        <translation>W N = 0: los tres pares empujan a lo largo de las rectas que unen los contactos</translation>
    </message>
    <message>
        <source>2. Initial grasping force</source>
        <translation>2. Fuerza de agarre inicial</translation>
    </message>
    <message>
        <source>minimise (|fg1|−|fg2|)² + (|fg1|−|fg3|)² with fg = Nλ in the grasp cones (sf²·μ₀) and λᵀNᵀNλ = 1</source>
        <translation>minimizar (|fg1|−|fg2|)² + (|fg1|−|fg3|)² con fg = Nλ en los conos de agarre (sf²·μ₀) y λᵀNᵀNλ = 1</translation>
    </message>
    <message>
        <source>μ₀ = %1, sf = %2, grasp cone sf²μ₀ = %3</source>
        <translation>μ₀ = %1, sf = %2, cono de agarre sf²μ₀ = %3</translation>
    </message>
    <message>
        <source>λ = %1</source>
        <translation>λ = %1</translation>
    </message>
    <message>
        <source>objective (eq 8) = %1</source>
        <translation>función objetivo (ec. 8) = %1</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1</source>
        <translation>mayor margen mínimo al cono de agarre = %1</translation>
    </message>
    <message>
        <source>3. Manipulation force</source>
        <translation>3. Fuerza de manipulación</translation>
    </message>
    <message>
        <source>eqs 12, 13</source>
        <translation>ecs. 12, 13</translation>
    </message>
    <message>
        <source>Fm = Wᵀ(WWᵀ)⁻¹ Fe, equivalently fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</source>
        <translation>Fm = Wᵀ(WWᵀ)⁻¹ Fe, equivalentemente fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</translation>
    </message>
    <message>
        <source>Fe: F = %1 N</source>
        <translation>Fe: F = %1 N</translation>
    </message>
    <message>
        <source>Fe: M = %1 N·m</source>
        <translation>Fe: M = %1 N·m</translation>
    </message>
    <message>
        <source>4. Object displacement from the fingertips</source>
        <translation>4. Desplazamiento del objeto a partir de las yemas</translation>
    </message>
    <message>
        <source>b = tan(φ/2) s from x2 − x1 = b × (x2 + x1); φ = 2 atan|b|; d = s·(p2−p1); S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</source>
        <translation>b = tan(φ/2) s a partir de x2 − x1 = b × (x2 + x1); φ = 2 atan|b|; d = s·(p2−p1); S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</translation>
    </message>
    <message>
        <source>case: %1</source>
        <translation>caso: %1</translation>
    </message>
    <message>
        <source>φ = %1°</source>
        <translation>φ = %1°</translation>
    </message>
    <message>
        <source>s = %1</source>
        <translation>s = %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>d = %1 mm</source>
        <translation>d = %1 mm</translation>
    </message>
    <message>
        <source>rigidity residual = %1 mm</source>
        <translation>residuo de rigidez = %1 mm</translation>
    </message>
    <message>
        <source>5. Current grasping force and normals</source>
        <translation>5. Fuerza de agarre actual y normales</translation>
    </message>
    <message>
        <source>eqs 36, 38</source>
        <translation>ecs. 36, 38</translation>
    </message>
    <message>
        <source>Fg = N(tips now) λ,  nⱼ = R nⱼ,initial</source>
        <translation>Fg = N(yemas ahora) λ,  nⱼ = R nⱼ,inicial</translation>
    </message>
    <message>
        <source>6. Per-finger bounds on k</source>
        <translation>6. Cotas de k por dedo</translation>
    </message>
    <message>
        <source>m = 1 + μ² = %1 (μ = sf·μ₀ = %2)</source>
        <translation>m = 1 + μ² = %1 (μ = sf·μ₀ = %2)</translation>
    </message>
    <message>
        <source>k = %1 N</source>
        <translation>k = %1 N</translation>
    </message>
    <message>
        <source>critical finger: %1</source>
        <translation>dedo crítico: %1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>ningún dedo es crítico</translation>
    </message>
    <message>
        <source>feasible</source>
        <translation>factible</translation>
    </message>
    <message>
        <source>not feasible</source>
        <translation>no factible</translation>
    </message>
    <message>
        <source>7. Optimal squeeze and final forces</source>
        <translation>7. Apriete óptimo y fuerzas finales</translation>
    </message>
    <message>
        <source>eqs 37, 41</source>
        <translation>ecs. 37, 41</translation>
    </message>
    <message>
        <source>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</source>
        <translation>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</translation>
    </message>
    <message>
        <source>eqs 7–11</source>
        <translation>ecs. 7–11</translation>
    </message>
    <message>
        <source>eqs 25–35</source>
        <translation>ecs. 25–35</translation>
    </message>
    <message>
        <source>eqs 37, 39–41</source>
        <translation>ecs. 37, 39–41</translation>
    </message>
    <message>
        <source>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</source>
        <translation>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</translation>
    </message>
    <message>
        <source>a%1: none</source>
        <translation>a%1: ninguna</translation>
    </message>
    <message>
        <source>no feasible initial grasp: no internal force lies inside all three grasp cones (worst at finger %1)</source>
        <translation>no hay agarre inicial factible: ninguna fuerza interna queda dentro de los tres conos de agarre (el peor, el dedo %1)</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1 (not positive)</source>
        <translation>mayor margen mínimo respecto a los conos de agarre = %1 (no positivo)</translation>
    </message>
    <message>
        <source>finger %1: ff = %2 N, J =
%3</source>
        <extracomment>%1 a finger (1..3); %2 its final force ff (N); %3 its tip centre&apos;s Jacobian</extracomment>
        <translation>dedo %1: ff = %2 N, J =
%3</translation>
    </message>
    <message>
        <source>finger %1 is out of reach (%2 mm short): J is at its nearest reach</source>
        <extracomment>%1 a finger, %2 how far its tip stays from the contact, mm</extracomment>
        <translation>el dedo %1 está fuera de alcance (le faltan %2 mm): J es el de su punto alcanzable más cercano</translation>
    </message>
    <message>
        <source>%1 of %2 %3 (%4 %)</source>
        <translation>%1 de %2 %3 (%4 %)</translation>
    </message>
    <message>
        <source>: over its limit</source>
        <translation>: por encima de su límite</translation>
    </message>
    <message>
        <source>8. Joint torques</source>
        <translation>8. Pares de las articulaciones</translation>
    </message>
    <message>
        <source>virtual work</source>
        <translation>trabajo virtual</translation>
    </message>
    <message>
        <source>τ = Jᵀ ff: τ · dq = ff · (J dq) for every small motion dq of the joints</source>
        <extracomment>tau: the joints&apos; torques, J: a fingertip&apos;s Jacobian, ff: its final force</extracomment>
        <translation>τ = Jᵀ ff: τ · dq = ff · (J dq) para todo movimiento pequeño dq de las articulaciones</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Loading %1…</source>
        <translation>Cargando %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>loading %1 was cancelled</source>
        <translation>se canceló la carga de %1</translation>
    </message>
    <message>
        <source>(%1; %2; %3)</source>
        <extracomment>a 3-vector as shown in the panels; %1, %2, %3 are the x, y, z components</extracomment>
        <translation>(%1; %2; %3)</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>no se puede escribir %1: %2</translation>
    </message>
    <message>
        <source>the image is empty</source>
        <translation>la imagen está vacía</translation>
    </message>
</context>
<context>
    <name>QualityMeasures</name>
    <message>
        <source>ε (L1)</source>
        <comment>Ferrari-Canny epsilon, L1 form</comment>
        <translation>ε (L1)</translation>
    </message>
    <message>
        <source>ε (L∞)</source>
        <comment>Ferrari-Canny epsilon, L-infinity form</comment>
        <translation>ε (L∞)</translation>
    </message>
    <message>
        <source>GWS volume</source>
        <comment>volume of the grasp wrench space</comment>
        <translation>Volumen del GWS</translation>
    </message>
    <message>
        <source>σ min</source>
        <comment>smallest singular value of the grasp matrix</comment>
        <translation>σ mín</translation>
    </message>
    <message>
        <source>Isotropy</source>
        <translation>Isotropía</translation>
    </message>
    <message>
        <source>k* / weight</source>
        <comment>the paper&apos;s squeeze per unit weight</comment>
        <translation>k* / peso</translation>
    </message>
    <message>
        <source>Largest force / weight</source>
        <comment>largest final fingertip force per unit weight</comment>
        <translation>Fuerza máxima / peso</translation>
    </message>
    <message>
        <source>Holding margin</source>
        <comment>factor by which the weight may grow and still be held</comment>
        <translation>Margen de sujeción</translation>
    </message>
    <message>
        <source>Smaller is better.</source>
        <translation>Menor es mejor.</translation>
    </message>
    <message>
        <source>Larger is better.</source>
        <translation>Mayor es mejor.</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Autosave</name>
    <message>
        <source>cannot create the recovery folder %1</source>
        <translation>no se puede crear la carpeta de recuperación %1</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>no se puede leer %1</translation>
    </message>
    <message>
        <source>%1: expected a trigrasp.recovery/1 object with a 16-number pose</source>
        <translation>%1: se esperaba un objeto trigrasp.recovery/1 con una pose de 16 números</translation>
    </message>
    <message>
        <source>another TriGrasp window keeps its recovery in %1</source>
        <translation>otra ventana de TriGrasp guarda su recuperación en %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::EditController</name>
    <message>
        <source>Place contact %1</source>
        <translation>Colocar el contacto %1</translation>
    </message>
    <message>
        <source>Clear contacts</source>
        <translation>Quitar los contactos</translation>
    </message>
    <message>
        <source>Reset object pose</source>
        <translation>Restablecer la pose del objeto</translation>
    </message>
    <message>
        <source>Move object</source>
        <translation>Mover el objeto</translation>
    </message>
    <message>
        <source>Rotate object</source>
        <translation>Girar el objeto</translation>
    </message>
    <message>
        <source>%1 was not applied: %2</source>
        <translation>%1 no se aplicó: %2</translation>
    </message>
    <message>
        <source>Move hand</source>
        <translation>Mover la mano</translation>
    </message>
    <message>
        <source>Turn hand</source>
        <translation>Girar la mano</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::FileController</name>
    <message>
        <source>units: %1, guessed from the size (%2 units across)</source>
        <extracomment>%1 a unit (mm, cm, m), %2 the object&apos;s largest side in the file&apos;s own units</extracomment>
        <translation>unidades: %1, deducidas del tamaño (%2 unidades de ancho)</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Language</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::MainWindow</name>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <extracomment>%1 names the edit to undo (&quot;Move the object&quot;); it may be empty</extracomment>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <extracomment>%1 names the edit to redo; it may be empty</extracomment>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>&amp;Clear Contacts</source>
        <translation>&amp;Quitar contactos</translation>
    </message>
    <message>
        <source>Reset Object &amp;Pose</source>
        <translation>Restablecer &amp;pose del objeto</translation>
    </message>
    <message>
        <source>Auto&amp;save Interval…</source>
        <translation>Intervalo de guardado &amp;automático…</translation>
    </message>
    <message>
        <source>Autosave</source>
        <extracomment>seconds between two autosaves; 0 turns autosave off</extracomment>
        <translation>Guardado automático</translation>
    </message>
    <message>
        <source>Seconds between autosaves (0: off):</source>
        <translation>Segundos entre guardados automáticos (0: desactivado):</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Frame All</source>
        <translation>&amp;Encuadrar todo</translation>
    </message>
    <message>
        <source>F&amp;ull Screen</source>
        <translation>Pantalla &amp;completa</translation>
    </message>
    <message>
        <source>&amp;Projector Mode</source>
        <translation>Modo &amp;proyector</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Archivo</translation>
    </message>
    <message>
        <source>Interaction</source>
        <translation>Interacción</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Cámara</translation>
    </message>
    <message>
        <source>Move Object</source>
        <translation>Mover objeto</translation>
    </message>
    <message>
        <source>Rotate Object</source>
        <translation>Girar objeto</translation>
    </message>
    <message>
        <source>Place Contacts</source>
        <translation>Colocar contactos</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <source>Open a Scene or a Mesh</source>
        <translation>Abrir una escena o una malla</translation>
    </message>
    <message>
        <source>E&amp;xamples</source>
        <translation>E&amp;jemplos</translation>
    </message>
    <message>
        <source>No example scenes found</source>
        <translation>No se encontraron escenas de ejemplo</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportar</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>&amp;Forces as CSV…</source>
        <translation>&amp;Fuerzas como CSV…</translation>
    </message>
    <message>
        <source>Export Forces</source>
        <translation>Exportar fuerzas</translation>
    </message>
    <message>
        <source>&amp;History as CSV…</source>
        <translation>&amp;Historial como CSV…</translation>
    </message>
    <message>
        <source>Export History</source>
        <translation>Exportar historial</translation>
    </message>
    <message>
        <source>&amp;Plots as PNG…</source>
        <translation>&amp;Gráficas como PNG…</translation>
    </message>
    <message>
        <source>Export Plots</source>
        <translation>Exportar gráficas</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Imágenes PNG (*.png)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <source>&amp;Report…</source>
        <translation>&amp;Informe…</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>Exportar informe</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>No se puede guardar</translation>
    </message>
    <message>
        <source>Save Scene</source>
        <translation>Guardar escena</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json)</source>
        <translation>Escenas de TriGrasp (*.trigrasp.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <source>The grasp has unsaved changes. Save them?</source>
        <translation>El agarre tiene cambios sin guardar. ¿Guardarlos?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Recuperar el trabajo sin guardar</translation>
    </message>
    <message>
        <source>TriGrasp did not exit cleanly. Recover the unsaved work%1?</source>
        <translation>TriGrasp no se cerró correctamente. ¿Recuperar el trabajo sin guardar%1?</translation>
    </message>
    <message>
        <source> on %1</source>
        <translation> en %1</translation>
    </message>
    <message>
        <source>Recovery failed</source>
        <translation>La recuperación falló</translation>
    </message>
    <message>
        <source>Comparisons</source>
        <translation>Comparaciones</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parámetros</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Resultados</translation>
    </message>
    <message>
        <source>Matrices</source>
        <translation>Matrices</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Gráficas</translation>
    </message>
    <message>
        <source>Classroom</source>
        <translation>Aula</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>Mano</translation>
    </message>
    <message>
        <source>OpenGL</source>
        <translation>OpenGL</translation>
    </message>
    <message>
        <source>The 3D view cannot start: %1</source>
        <translation>La vista 3D no puede iniciarse: %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <source>%1[*] — TriGrasp</source>
        <translation>%1[*] — TriGrasp</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>No se puede abrir</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>No se pudo abrir %1:
%2</translation>
    </message>
    <message>
        <source>No surface under the cursor</source>
        <translation>No hay ninguna superficie bajo el cursor</translation>
    </message>
    <message>
        <source>k = %1 N, feasible</source>
        <translation>k = %1 N, factible</translation>
    </message>
    <message>
        <source>k = %1 N, not feasible: %2</source>
        <translation>k = %1 N, no factible: %2</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Deshacer %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rehacer %1</translation>
    </message>
    <message>
        <source>Place contacts automatically</source>
        <translation>Colocar los contactos automáticamente</translation>
    </message>
    <message>
        <source>Automatic placement failed: %1</source>
        <translation>Falló la colocación automática: %1</translation>
    </message>
    <message>
        <source>Place Contacts &amp;Automatically</source>
        <translation>&amp;Colocar contactos automáticamente</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Ay&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About TriGrasp</source>
        <translation>&amp;Acerca de TriGrasp</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Acerca de &amp;Qt</translation>
    </message>
    <message>
        <source>About TriGrasp</source>
        <translation>Acerca de TriGrasp</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;Fingertip forces of three-fingered robot grasps: the grasp matrix and its internal forces, the manipulation force, the object&apos;s displacement, and the smallest squeeze that keeps every fingertip force inside its friction cone.&lt;/p&gt;&lt;p&gt;Method: Y. C. Park and G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;Built with Qt %2, Eigen, NLopt, assimp and Bullet.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;Fuerzas en las yemas de agarres robóticos de tres dedos: la matriz de agarre y sus fuerzas internas, la fuerza de manipulación, el desplazamiento del objeto y el menor apriete que mantiene cada fuerza dentro de su cono de fricción.&lt;/p&gt;&lt;p&gt;Método: Y. C. Park y G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;Hecho con Qt %2, Eigen, NLopt, assimp y Bullet.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json);;Meshes (%1);;All files (*)</source>
        <translation>Escenas de TriGrasp (*.trigrasp.json);;Mallas (%1);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Opened %1: %2</source>
        <extracomment>%1 a file name, %2 what was noticed while opening it</extracomment>
        <translation>%1 abierto: %2</translation>
    </message>
    <message>
        <source>Opened with warnings</source>
        <translation>Abierto con advertencias</translation>
    </message>
    <message>
        <source>%1 was opened, with these warnings:</source>
        <translation>%1 se abrió, con estas advertencias:</translation>
    </message>
    <message>
        <source>Undo</source>
        <extracomment>the Undo tool bar button; its tooltip names the edit</extracomment>
        <translation>Deshacer</translation>
    </message>
    <message>
        <source>Redo</source>
        <extracomment>the Redo tool bar button; its tooltip names the edit</extracomment>
        <translation>Rehacer</translation>
    </message>
    <message>
        <source>&amp;Legend Explanations</source>
        <translation>Explicaciones de la &amp;leyenda</translation>
    </message>
    <message>
        <source>Move Hand</source>
        <extracomment>drag the scene&apos;s hand by its base (Shift: turn it)</extracomment>
        <translation>Mover mano</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Articulaciones</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Calidad</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::QualityTools</name>
    <message>
        <source>Quality &amp;Map</source>
        <translation>&amp;Mapa de calidad</translation>
    </message>
    <message>
        <source>Colour the surface by the measure the dragged contact would give there</source>
        <translation>Colorear la superficie según la medida que daría allí el contacto arrastrado</translation>
    </message>
    <message>
        <source>Quality Map Mea&amp;sure</source>
        <translation>Me&amp;dida del mapa de calidad</translation>
    </message>
    <message>
        <source>%1 (slow)</source>
        <translation>%1 (lento)</translation>
    </message>
    <message>
        <source>Apply found grasp</source>
        <translation>Aplicar el agarre encontrado</translation>
    </message>
    <message>
        <source>&amp;Find Grasps…</source>
        <translation>&amp;Buscar agarres…</translation>
    </message>
    <message>
        <source>Search the surface for the best grasps by a quality measure and apply one</source>
        <translation>Buscar en la superficie los mejores agarres según una medida de calidad y aplicar uno</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::RecentFiles</name>
    <message>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <source>No recent files</source>
        <translation>No hay archivos recientes</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>Vaciar la lista</translation>
    </message>
</context>
<context>
    <name>trigrasp::grasp</name>
    <message>
        <source>%1: expected finite numbers, got %2</source>
        <translation>%1: se esperaban números finitos; se recibió %2</translation>
    </message>
    <message>
        <source>%1: expected a non-zero vector, got %2</source>
        <translation>%1: se esperaba un vector no nulo; se recibió %2</translation>
    </message>
    <message>
        <source>%1: expected points whose distances a double can hold, got points too far apart (their squared distances overflow)</source>
        <translation>%1: se esperaban puntos cuyas distancias quepan en un double; se recibieron puntos demasiado alejados (sus distancias al cuadrado desbordan)</translation>
    </message>
    <message>
        <source>%1: expected three non-collinear, distinct points, got collinear or coincident ones (2*area/longest_edge^2 = %2, needs &gt; %3)</source>
        <extracomment>%2 and %3 are numbers; 2*area/longest_edge^2 is a formula, keep it as it is.</extracomment>
        <translation>%1: se esperaban tres puntos distintos y no alineados; se recibieron puntos alineados o coincidentes (2*area/longest_edge^2 = %2, se necesita &gt; %3)</translation>
    </message>
    <message>
        <source>%1: expected points between %2 and %3 m apart, got a longest distance of %4 m</source>
        <translation>%1: se esperaban puntos separados entre %2 y %3 m; se recibió una distancia máxima de %4 m</translation>
    </message>
    <message>
        <source>%1: expected a finite number &gt; 0, got %2</source>
        <translation>%1: se esperaba un número finito &gt; 0; se recibió %2</translation>
    </message>
    <message>
        <source>%1: expected a number in (0, 1), got %2</source>
        <translation>%1: se esperaba un número en (0, 1); se recibió %2</translation>
    </message>
    <message>
        <source>%1: expected a finite force &gt; 0 N, got %2</source>
        <translation>%1: se esperaba una fuerza finita &gt; 0 N; se recibió %2</translation>
    </message>
    <message>
        <source>no internal force lies inside all three grasp cones (sf^2*mu0 = %1)</source>
        <extracomment>The grasp cones are the friction cones narrowed twice by the safety factor sf (sf^2*mu0 is a formula).</extracomment>
        <translation>ninguna fuerza interna queda dentro de los tres conos de agarre (sf^2*mu0 = %1)</translation>
    </message>
    <message>
        <source>%1: expected finite numbers</source>
        <translation>%1: se esperaban números finitos</translation>
    </message>
    <message>
        <source>%1: expected a non-zero internal force, got all zeros</source>
        <translation>%1: se esperaba una fuerza interna no nula; se recibieron solo ceros</translation>
    </message>
    <message>
        <source>%1: expected an internal force (W Fg = 0), got net force %2 N and net moment %3 N m</source>
        <extracomment>W Fg = 0 is a formula (the grasp matrix times the grasping force); N m is newton metres.</extracomment>
        <translation>%1: se esperaba una fuerza interna (W Fg = 0); se recibió una fuerza neta de %2 N y un momento neto de %3 N m</translation>
    </message>
    <message>
        <source>%1: expected a force strictly inside the safety cone (sf*mu0 = %2) of contact %3, got margin %4 N</source>
        <translation>%1: se esperaba una fuerza estrictamente dentro del cono de seguridad (sf*mu0 = %2) del contacto %3; se recibió un margen de %4 N</translation>
    </message>
    <message>
        <source>the fingertips slip: their distances changed by %1 mm</source>
        <extracomment>The fingertips no longer move rigidly with the object; %1 is the largest change of a distance between two of them.</extracomment>
        <translation>las yemas deslizan: sus distancias cambiaron %1 mm</translation>
    </message>
    <message>
        <source>no finite k: the input is not finite</source>
        <translation>ningún k finito: la entrada no es finita</translation>
    </message>
    <message>
        <source>no finite k at finger %1: no squeeze puts its force in the safety cone</source>
        <extracomment>k is the squeeze (the internal force&apos;s scale); the safety cone is the friction cone narrowed by the safety factor.</extracomment>
        <translation>ningún k finito en el dedo %1: ningún apriete lleva su fuerza al cono de seguridad</translation>
    </message>
    <message>
        <source>the fingertips lie on one line (collinear or coincident): no force can hold the object</source>
        <translation>las yemas están alineadas (colineales o coincidentes): ninguna fuerza puede sostener el objeto</translation>
    </message>
    <message>
        <source>the forces or distances are too large or too small to compute with: the squares and products of this step&apos;s forces and lengths leave the double range (forces above about 1e150 N, or lengths outside about 1e-75 to 1e75 m)</source>
        <extracomment>&apos;double range&apos;: the range of the computer&apos;s double-precision numbers.</extracomment>
        <translation>las fuerzas o las distancias son demasiado grandes o demasiado pequeñas para calcular: los cuadrados y productos de las fuerzas y longitudes de este paso salen del rango de double (fuerzas por encima de unos 1e150 N, o longitudes fuera de unos 1e-75 a 1e75 m)</translation>
    </message>
    <message>
        <source>finger %1 needs %2 N, its limit is %3 N</source>
        <translation>el dedo %1 necesita %2 N, su límite es %3 N</translation>
    </message>
    <message>
        <source>%1; finger %2: its cone axis leaves the contact plane by %3 degrees, more than the cone half-angle of %4 degrees, and internal forces lie in that plane</source>
        <translation>%1; dedo %2: el eje de su cono se aparta %3 grados del plano de contacto, más que el semiángulo del cono, de %4 grados, y las fuerzas internas están en ese plano</translation>
    </message>
    <message>
        <source>%1; finger %2 fails worst (best margin %3 per unit normal force): every cone axis is within its half-angle (%4 degrees) of the contact plane (at most %5 degrees out of it), but no squeeze along the lines between the contacts points into all three cones at once</source>
        <translation>%1; el dedo %2 es el que peor falla (mejor margen %3 por unidad de fuerza normal): cada eje de cono está a menos de su semiángulo (%4 grados) del plano de contacto (como máximo %5 grados fuera de él), pero ningún apriete a lo largo de las rectas que unen los contactos apunta a la vez hacia el interior de los tres conos</translation>
    </message>
</context>
<context>
    <name>trigrasp::hand</name>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>un arreglo</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>un objeto</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nada</translation>
    </message>
    <message>
        <source>expected a non-empty string, got %1</source>
        <translation>se esperaba una cadena no vacía, se obtuvo %1</translation>
    </message>
    <message>
        <source>expected a number of at least 0, got %1</source>
        <translation>se esperaba un número de al menos 0, se obtuvo %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>se esperaba un número positivo, se obtuvo %1</translation>
    </message>
    <message>
        <source>expected a whole number from %1 to %2, got %3</source>
        <translation>se esperaba un número entero de %1 a %2, se obtuvo %3</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>se esperaba un objeto, se obtuvo %1</translation>
    </message>
    <message>
        <source>expected 1 or -1, got %1</source>
        <translation>se esperaba 1 o -1, se obtuvo %1</translation>
    </message>
    <message>
        <source>%1: not valid JSON at character %2: %3</source>
        <translation>%1: JSON no válido en el carácter %2: %3</translation>
    </message>
    <message>
        <source>expected &quot;trigrasp.hand/1&quot;, got %1</source>
        <translation>se esperaba &quot;trigrasp.hand/1&quot;, se obtuvo %1</translation>
    </message>
    <message>
        <source>expected an array of 3 fingers, got %1</source>
        <translation>se esperaba un arreglo de 3 dedos, se obtuvo %1</translation>
    </message>
    <message>
        <source>the ID %1 is another joint&apos;s too</source>
        <translation>el ID %1 es también el de otra articulación</translation>
    </message>
    <message>
        <source>%1: servos.%2: not a moving joint of %3</source>
        <translation>%1: servos.%2: no es una articulación móvil de %3</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos; is neither revolute, continuous, prismatic nor fixed (floating and planar joints are not supported)</source>
        <translation>%1: la articulación &apos;%2&apos; no es revolute, continuous, prismatic ni fixed (las articulaciones floating y planar no se admiten)</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its origin is not finite</source>
        <translation>%1: articulación &apos;%2&apos;: su origen no es finito</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected an axis of nonzero length, got %3</source>
        <translation>%1: articulación &apos;%2&apos;: se esperaba un eje de longitud no nula, se obtuvo %3</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected finite limits, got lower %3 and upper %4</source>
        <translation>%1: articulación &apos;%2&apos;: se esperaban límites finitos, se obtuvo inferior %3 y superior %4</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its lower limit %3 is above its upper limit %4</source>
        <translation>%1: articulación &apos;%2&apos;: su límite inferior %3 está por encima de su límite superior %4</translation>
    </message>
    <message>
        <source>%1: torque_limits names &apos;%2&apos;, which is not a moving joint of the URDF</source>
        <translation>%1: torque_limits nombra &apos;%2&apos;, que no es una articulación móvil del URDF</translation>
    </message>
    <message>
        <source>%1: link &apos;%2&apos; names the mesh &apos;%3&apos;, which is not a file (looked for %4)</source>
        <translation>%1: el eslabón &apos;%2&apos; nombra la malla &apos;%3&apos;, que no es un archivo (se buscó %4)</translation>
    </message>
    <message>
        <source>%1: finger %2: expected a radius of at least 0 m, got %3</source>
        <translation>%1: dedo %2: se esperaba un radio de al menos 0 m, se obtuvo %3</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is not a link of the URDF</source>
        <translation>%1: dedo %2: el eslabón de la punta &apos;%3&apos; no es un eslabón del URDF</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is the root link, not below it</source>
        <translation>%1: dedo %2: el eslabón de la punta &apos;%3&apos; es el eslabón raíz, no está por debajo de él</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is finger %4&apos;s too</source>
        <translation>%1: dedo %2: el eslabón de la punta &apos;%3&apos; es también el del dedo %4</translation>
    </message>
    <message>
        <source>%1: finger %2: more than %3 moving joints between the root and &apos;%4&apos;</source>
        <translation>%1: dedo %2: más de %3 articulaciones móviles entre la raíz y &apos;%4&apos;</translation>
    </message>
    <message>
        <source>%1: the URDF does not parse: %2</source>
        <translation>%1: el URDF no se puede analizar: %2</translation>
    </message>
    <message>
        <source>%1: cannot open the file</source>
        <translation>%1: no se puede abrir el archivo</translation>
    </message>
    <message>
        <source>%1: cannot read the file</source>
        <translation>%1: no se puede leer el archivo</translation>
    </message>
    <message>
        <source>%1: %2.model: expected one of %3, got &quot;%4&quot;</source>
        <translation>%1: %2.model: se esperaba uno de %3, se obtuvo &quot;%4&quot;</translation>
    </message>
    <message>
        <source>%1: %2.current_unit_ma: an %3 has no current control, so no current unit</source>
        <translation>%1: %2.current_unit_ma: un %3 no tiene control de corriente, ni por tanto unidad de corriente</translation>
    </message>
    <message>
        <source>%1: servos: the joint %2 of finger %3 has no servo; the DYNAMIXEL backend drives every joint of every finger</source>
        <translation>%1: servos: la articulación %2 del dedo %3 no tiene servo; el backend DYNAMIXEL mueve cada articulación de cada dedo</translation>
    </message>
    <message>
        <source>%1: operating_mode: expected 5 (current-based position) or 3 (position), got %2</source>
        <translation>%1: operating_mode: se esperaba 5 (posición basada en corriente) o 3 (posición), se obtuvo %2</translation>
    </message>
    <message>
        <source>%1: finger %2: the links above the tip link &apos;%3&apos; form a loop</source>
        <translation>%1: dedo %2: los eslabones por encima del eslabón de la punta &apos;%3&apos; forman un bucle</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CommandSource</name>
    <message>
        <source>no feasible force solution</source>
        <translation>no hay solución de fuerzas factible</translation>
    </message>
    <message>
        <source>finger %1 would need %2 N, above its limit of %3 N</source>
        <extracomment>The force (in newtons) a finger would have to apply exceeds the hand&apos;s limit for it.</extracomment>
        <translation>el dedo %1 necesitaría %2 N, por encima de su límite de %3 N</translation>
    </message>
    <message>
        <source>the force solution is not finite</source>
        <translation>la solución de fuerzas no es finita</translation>
    </message>
    <message>
        <source>waiting for the fingertips to settle</source>
        <extracomment>After the approach the fingers get no force until no fingertip moves any more.</extracomment>
        <translation>esperando a que las yemas se detengan</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CsvFile</name>
    <message>
        <source>cannot write the log %1: %2</source>
        <translation>no se puede escribir el registro %1: %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlBackend</name>
    <message>
        <source>%1: servos: missing; the DYNAMIXEL backend needs a servo for every finger joint (docs/dynamixel.md)</source>
        <translation>%1: servos: falta; el backend DYNAMIXEL necesita un servo para cada articulación de dedo (docs/dynamixel.md)</translation>
    </message>
    <message>
        <source>%1: palm down above the contacts, at no height from 1 to 30 cm do the fingers reach all three</source>
        <translation>%1: con la palma hacia abajo sobre los contactos, a ninguna altura de 1 a 30 cm alcanzan los dedos los tres</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlPort</name>
    <message>
        <source>baud rate %1: expected %2 to %3 for a DYNAMIXEL bus</source>
        <translation>velocidad %1 baudios: se esperaba de %2 a %3 para un bus DYNAMIXEL</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>no se puede abrir %1: %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlSession</name>
    <message>
        <source>the port went away: %1</source>
        <translation>el puerto ha desaparecido: %1</translation>
    </message>
    <message>
        <source>an unknown servo</source>
        <translation>un servo desconocido</translation>
    </message>
    <message>
        <source>servo %1 (joint %2)</source>
        <extracomment>A servo on the DYNAMIXEL bus: its ID and the hand file&apos;s joint it drives.</extracomment>
        <translation>servo %1 (articulación %2)</translation>
    </message>
    <message>
        <source>the hand file names %1 servos: expected 1 to %2</source>
        <translation>el archivo de la mano nombra %1 servos: se esperaban de 1 a %2</translation>
    </message>
    <message>
        <source>%1 is an %2, which has no current control: current-based position control (operating mode 5) needs XM430 servos; set operating_mode 3</source>
        <translation>%1 es un %2, sin control de corriente: el control de posición basado en corriente (modo 5) necesita servos XM430; ponga operating_mode 3</translation>
    </message>
    <message>
        <source>%1 does not answer a PING</source>
        <translation>%1 no responde a un PING</translation>
    </message>
    <message>
        <source>%1 answers a PING but not the setup</source>
        <translation>%1 responde a un PING pero no a la configuración</translation>
    </message>
    <message>
        <source>%1 refused a setup step: %2</source>
        <translation>%1 rechazó un paso de configuración: %2</translation>
    </message>
    <message>
        <source>%1 is model %2 (%3), the hand file says %4 (%5)</source>
        <translation>%1 es el modelo %2 (%3), el archivo de la mano dice %4 (%5)</translation>
    </message>
    <message>
        <source>%1 reports a hardware error; power it off and on, or reboot it</source>
        <translation>%1 informa de un error de hardware; apáguelo y enciéndalo, o reinícielo</translation>
    </message>
    <message numerus="yes">
        <source>%n servo(s) ready: torque on, bus watchdog %1 ms</source>
        <translation>
            <numerusform>%n servo listo: par activado, vigilancia del bus %1 ms</numerusform>
            <numerusform>%n servos listos: par activado, vigilancia del bus %1 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>E-stop: goal current 0 and torque off for every servo</source>
        <translation>parada de emergencia: corriente objetivo 0 y par desactivado en cada servo</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>cerrado</translation>
    </message>
    <message>
        <source>connecting to the servos</source>
        <translation>conectando con los servos</translation>
    </message>
    <message>
        <source>approaching</source>
        <translation>aproximación</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>asentándose</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>transmitiendo</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>en espera</translation>
    </message>
    <message>
        <source>reconnecting to the servos</source>
        <translation>reconectando con los servos</translation>
    </message>
    <message>
        <source>stopped (E-stop)</source>
        <translation>detenido (parada de emergencia)</translation>
    </message>
    <message>
        <source>%1 missed %2 frames in a row</source>
        <translation>%1 faltó en %2 ciclos seguidos</translation>
    </message>
    <message>
        <source>no complete frame for %1 ms</source>
        <translation>ningún ciclo completo durante %1 ms</translation>
    </message>
    <message>
        <source>finger %1 cannot reach its target: goals held</source>
        <translation>el dedo %1 no alcanza su objetivo: consignas mantenidas</translation>
    </message>
    <message>
        <source>%1 would need %2 A, above its limit of %3 A: positions only</source>
        <translation>%1 necesitaría %2 A, por encima de su límite de %3 A: solo posiciones</translation>
    </message>
    <message>
        <source>the fingers did not reach the grasp and come to rest within %1 s</source>
        <translation>los dedos no alcanzaron el agarre ni se detuvieron en %1 s</translation>
    </message>
    <message>
        <source>bit %1</source>
        <translation>bit %1</translation>
    </message>
    <message>
        <source>the alert bit, with no Hardware Error Status bit set</source>
        <translation>el bit de alerta, sin ningún bit de Hardware Error Status</translation>
    </message>
    <message>
        <source>%1: hardware error (%2): force commands stopped</source>
        <extracomment>%1 names the servo and its joint; %2 the e-manual&apos;s names of its hardware errors.</extracomment>
        <translation>%1: error de hardware (%2): órdenes de fuerza detenidas</translation>
    </message>
    <message>
        <source>%1: goals stopped, connecting again</source>
        <translation>%1: consignas detenidas, reconectando</translation>
    </message>
    <message>
        <source>holding: the servos are back; press Stream to approach and command forces again</source>
        <translation>en espera: los servos han vuelto; pulse «Transmitir» para aproximarse y volver a enviar fuerzas</translation>
    </message>
    <message>
        <source>holding: press Stream to approach and command forces</source>
        <translation>en espera: pulse «Transmitir» para aproximarse y enviar fuerzas</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::LinkThread</name>
    <message>
        <source>the link runs on its own thread at real-time priority (SCHED_FIFO %1)</source>
        <translation>el enlace se ejecuta en un hilo propio con prioridad de tiempo real (SCHED_FIFO %1)</translation>
    </message>
    <message>
        <source>the link runs on its own thread at nice %1 (no real-time priority: %2)</source>
        <extracomment>nice: the Linux scheduling weight; lower is more CPU time.</extracomment>
        <translation>el enlace se ejecuta en un hilo propio con nice %1 (sin prioridad de tiempo real: %2)</translation>
    </message>
    <message>
        <source>the link runs on its own thread at normal priority: the system allows no higher one (%1)</source>
        <translation>el enlace se ejecuta en un hilo propio con prioridad normal: el sistema no permite una mayor (%1)</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::SerialLink</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>no se puede abrir %1: %2</translation>
    </message>
    <message>
        <source>cannot open %1 (as %2): %3</source>
        <extracomment>%1 the port as given, %2 the path opened for it.</extracomment>
        <translation>no se puede abrir %1 (como %2): %3</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::Session</name>
    <message>
        <source>closed</source>
        <translation>cerrada</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>conectando</translation>
    </message>
    <message>
        <source>approaching</source>
        <extracomment>Fingers moving to the planned grasp before any force is commanded.</extracomment>
        <translation>aproximando</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>transmitiendo</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>en espera</translation>
    </message>
    <message>
        <source>emergency stopped</source>
        <translation>parada de emergencia</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>reconectando</translation>
    </message>
    <message>
        <source>waiting for the port</source>
        <translation>esperando el puerto</translation>
    </message>
    <message>
        <source>rate must be a positive number of commands per second, got %1</source>
        <translation>la frecuencia debe ser un número positivo de órdenes por segundo; se recibió %1</translation>
    </message>
    <message>
        <source>rate lowered from %1 Hz to %2 Hz: at %3 baud one direction carries at most %2 frames of 84 bytes per second (10 bits per byte)</source>
        <extracomment>Frames of the hand link; &quot;baud&quot; is the serial line speed in bits per second.</extracomment>
        <translation>frecuencia reducida de %1 Hz a %2 Hz: a %3 baudios una dirección transporta como máximo %2 tramas de 84 bytes por segundo (10 bits por byte)</translation>
    </message>
    <message>
        <source>emergency stop: the port is not open, no ESTOP could be sent</source>
        <translation>parada de emergencia: el puerto no está abierto, no se pudo enviar ESTOP</translation>
    </message>
    <message>
        <source>emergency stop sent: the hand relaxes and stays relaxed until the next HELLO</source>
        <translation>parada de emergencia enviada: la mano se relaja y sigue relajada hasta el próximo HELLO</translation>
    </message>
    <message>
        <source>lost the port %1 (%2): stopped commanding; reopening it every %3 ms</source>
        <translation>se perdió el puerto %1 (%2): órdenes detenidas; se reabre cada %3 ms</translation>
    </message>
    <message>
        <source>the hand acknowledged the emergency stop</source>
        <translation>la mano confirmó la parada de emergencia</translation>
    </message>
    <message>
        <source>the hand reports error %1: %2</source>
        <translation>la mano informa del error %1: %2</translation>
    </message>
    <message>
        <source>the hand speaks protocol version %1, expected %2</source>
        <translation>la mano usa la versión de protocolo %1; se esperaba %2</translation>
    </message>
    <message>
        <source>the hand reports %1 fingers, expected 3</source>
        <translation>la mano informa de %1 dedos; se esperaban 3</translation>
    </message>
    <message>
        <source>the hand reports max_force %1 N for finger %2, expected a positive number</source>
        <extracomment>max_force is the largest force (newtons) a finger may be commanded to apply.</extracomment>
        <translation>la mano informa max_force %1 N para el dedo %2; se esperaba un número positivo</translation>
    </message>
    <message>
        <source>connected to %1 (max force %2, %3, %4 N); %5</source>
        <extracomment>The fingers first move to the planned grasp with zero force.</extracomment>
        <translation>conectado a %1 (fuerza máxima %2, %3, %4 N); %5</translation>
    </message>
    <message>
        <source>an unnamed hand</source>
        <translation>una mano sin nombre</translation>
    </message>
    <message>
        <source>approaching the grasp at %1 Hz</source>
        <translation>aproximando el agarre a %1 Hz</translation>
    </message>
    <message>
        <source>holding until asked to stream</source>
        <translation>en espera hasta que se pida transmitir</translation>
    </message>
    <message>
        <source>the hand&apos;s watchdog tripped: it got no frame for 100 ms and relaxed</source>
        <translation>saltó el watchdog de la mano: no recibió ninguna trama durante 100 ms y se relajó</translation>
    </message>
    <message>
        <source>the hand refused a command above its force limit</source>
        <translation>la mano rechazó una orden por encima de su límite de fuerza</translation>
    </message>
    <message>
        <source>force solution feasible again: commanding forces</source>
        <translation>la solución de fuerzas vuelve a ser factible: se ordenan fuerzas</translation>
    </message>
    <message>
        <source>not sending forces, staying on HEARTBEAT: %1</source>
        <translation>no se envían fuerzas, se mantiene HEARTBEAT: %1</translation>
    </message>
    <message>
        <source>approach failed: after %1 s finger %2 is still %3 mm from its target (tolerance %4 mm); not commanding forces</source>
        <translation>la aproximación falló: tras %1 s el dedo %2 sigue a %3 mm de su objetivo (tolerancia %4 mm); no se ordenan fuerzas</translation>
    </message>
    <message>
        <source>incompatible hand</source>
        <extracomment>The hand answered but speaks another protocol version, has another finger count or bad force limits.</extracomment>
        <translation>mano incompatible</translation>
    </message>
    <message>
        <source>not streaming: %1</source>
        <translation>sin transmitir: %1</translation>
    </message>
    <message>
        <source>TELEMETRY fingertip positions are finite again</source>
        <translation>las posiciones de las yemas de la TELEMETRY vuelven a ser finitas</translation>
    </message>
    <message>
        <source>TELEMETRY finger %1 %2 is %3: expected finite fingertip positions (m); ignoring such frames and sending no forces until they are finite</source>
        <extracomment>%1 finger number, %2 coordinate (x, y or z), %3 NaN, +inf or -inf.</extracomment>
        <translation>TELEMETRY dedo %1 %2 es %3: se esperaban posiciones de yemas finitas (m); se ignoran esas tramas y no se envían fuerzas hasta que sean finitas</translation>
    </message>
    <message>
        <source>approach done: every fingertip within %1 mm of its target</source>
        <translation>aproximación terminada: cada yema está a menos de %1 mm de su objetivo</translation>
    </message>
    <message>
        <source>no hand answered: %1 HELLO frames %2 ms apart on %3 got no HELLO_ACK</source>
        <translation>ninguna mano respondió: %1 tramas HELLO separadas %2 ms en %3 no recibieron HELLO_ACK</translation>
    </message>
    <message>
        <source>%1; still trying</source>
        <translation>%1; se sigue intentando</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>se ordenan fuerzas</translation>
    </message>
    <message>
        <source>the line drains again: commanding resumes (%1 COMMAND frames skipped so far)</source>
        <translation>la línea vuelve a vaciarse: se reanudan las órdenes (%1 tramas COMMAND omitidas hasta ahora)</translation>
    </message>
    <message>
        <source>the line is not draining: the previous frame has not left the host, so COMMAND frames are skipped rather than sent late</source>
        <translation>la línea no se vacía: la trama anterior no ha salido del host, así que las tramas COMMAND se omiten en lugar de enviarse tarde</translation>
    </message>
    <message>
        <source>settling</source>
        <extracomment>After the approach: the fingers hold the targets with zero force until they stop moving.</extracomment>
        <translation>deteniéndose</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms</source>
        <translation>yemas detenidas tras %1 ms</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms: %2</source>
        <translation>yemas detenidas tras %1 ms: %2</translation>
    </message>
    <message>
        <source>approach failed: after %1 s the fingertips have not settled: finger %2 still moved %3 mm between two TELEMETRY frames (settle tolerance %4 mm); not commanding forces</source>
        <extracomment>Settle tolerance: how far a fingertip may move between two TELEMETRY frames and count as at rest.</extracomment>
        <translation>aproximación fallida: tras %1 s las yemas no se han detenido: el dedo %2 aún se movió %3 mm entre dos tramas TELEMETRY (tolerancia de reposo %4 mm); no se ordenan fuerzas</translation>
    </message>
    <message>
        <source>held after the lost link: heartbeats only, no force until asked to stream again</source>
        <translation>en espera tras el enlace perdido: solo latidos, ninguna fuerza hasta que se pida transmitir de nuevo</translation>
    </message>
    <message>
        <source>the hand relaxed on its own (status 0x%1): re-arming it with HELLO, then holding without forces until asked to stream again</source>
        <translation>la mano se relajó por sí sola (estado 0x%1): se rearma con HELLO y queda en espera sin fuerzas hasta que se pida transmitir de nuevo</translation>
    </message>
    <message>
        <source>the port %1 is back: a HELLO, then holding without forces until asked to stream again</source>
        <extracomment>It may be another hand, or the same one after a power cycle: it gets no force until the user asks.</extracomment>
        <translation>el puerto %1 ha vuelto: un HELLO y luego en espera sin fuerzas hasta que se pida transmitir de nuevo</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding and sent ESTOP; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>sin TELEMETRY durante %1 ms: órdenes detenidas y ESTOP enviado; reconectando con HELLO y luego en espera sin fuerzas hasta que se pida transmitir de nuevo</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>sin TELEMETRY durante %1 ms: órdenes detenidas; reconectando con HELLO y luego en espera sin fuerzas hasta que se pida transmitir de nuevo</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TeleopLoop</name>
    <message>
        <source>grasp taken at the measured fingertips (largest offset from the plan: finger %1, %2 mm)</source>
        <extracomment>The grasp is rebuilt where the fingertips came to rest; the offset is the largest distance from the planned fingertip.</extracomment>
        <translation>agarre tomado en las yemas medidas (mayor desviación del plan: dedo %1, %2 mm)</translation>
    </message>
    <message>
        <source>the initial grasp is not feasible at the measured fingertips: %1</source>
        <extracomment>The grasp rebuilt where the fingertips came to rest is invalid or has no feasible grasping force; %1 says why.</extracomment>
        <translation>el agarre inicial no es factible en las yemas medidas: %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TtyPort</name>
    <message>
        <source>another program has it open (locked)</source>
        <translation>otro programa lo tiene abierto (bloqueado)</translation>
    </message>
    <message>
        <source>not a serial port or terminal</source>
        <translation>no es un puerto serie ni un terminal</translation>
    </message>
    <message>
        <source>the device hung up</source>
        <translation>el dispositivo cortó la conexión</translation>
    </message>
    <message>
        <source>cannot set it to %1 baud, 8N1: %2</source>
        <translation>no se puede configurar a %1 baudios, 8N1: %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::json</name>
    <message>
        <source>expected a finite number, got the literal %1</source>
        <translation>se esperaba un número finito, se recibió el literal %1</translation>
    </message>
    <message>
        <source>expected a JSON number, got %1</source>
        <translation>se esperaba un número JSON, se recibió %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1, beyond the largest double</source>
        <translation>se esperaba un número finito, se recibió %1, más allá del mayor double</translation>
    </message>
    <message>
        <source>expected a number a double can hold, got %1, nearer to zero than the smallest double</source>
        <translation>se esperaba un número que quepa en un double, se recibió %1, más cerca de cero que el menor double</translation>
    </message>
    <message>
        <source>expected each key once in an object, got it twice</source>
        <translation>se esperaba cada clave una vez por objeto, se recibió dos veces</translation>
    </message>
    <message>
        <source>expected valid JSON, got %1 at line %2, column %3</source>
        <translation>se esperaba JSON válido; se encontró %1 en la línea %2, columna %3</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <extracomment>A field of a JSON document (&quot;friction.mu0&quot;), then what is wrong with it.</extracomment>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>1 entry</source>
        <translation>1 entrada</translation>
    </message>
    <message>
        <source>%1 entries</source>
        <translation>%1 entradas</translation>
    </message>
    <message>
        <source>an empty array</source>
        <translation>un array vacío</translation>
    </message>
    <message>
        <source>an array of %1</source>
        <translation>un array de %1</translation>
    </message>
    <message>
        <source>1 number</source>
        <translation>1 número</translation>
    </message>
    <message>
        <source>%1 numbers</source>
        <translation>%1 números</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>un objeto</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nada</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>se esperaba un número; recibido: %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1</source>
        <translation>se esperaba un número finito; se recibió %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>se esperaba un número positivo; se recibió %1</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>se esperaba true o false; recibido: %1</translation>
    </message>
    <message>
        <source>expected an array of 3 numbers, got %1</source>
        <translation>se esperaba un array de 3 números; recibido: %1</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>se esperaba un objeto; recibido: %1</translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation>se esperaba un array; recibido: %1</translation>
    </message>
    <message>
        <source>expected %1 entries, got %2</source>
        <translation>se esperaban %1 entradas; se recibieron %2</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <extracomment>%1 names what the field holds (&quot;an array of 3 contacts&quot;).</extracomment>
        <translation>se esperaba %1; recibido: %2</translation>
    </message>
    <message>
        <source>expected one of the keys %1, got an unknown key</source>
        <extracomment>%1 lists the keys the object may have.</extracomment>
        <translation>se esperaba una de las claves %1, se recibió una clave desconocida</translation>
    </message>
    <message>
        <source>3 fingertip positions [x, y, z]</source>
        <translation>3 posiciones de yemas [x, y, z]</translation>
    </message>
    <message>
        <source>an array of 6 numbers [Fx, Fy, Fz, Mx, My, Mz]</source>
        <translation>un array de 6 números [Fx, Fy, Fz, Mx, My, Mz]</translation>
    </message>
    <message>
        <source>expected a JSON object, got no text</source>
        <translation>se esperaba un objeto JSON, no se recibió texto</translation>
    </message>
    <message>
        <source>expected a JSON object, got %1</source>
        <translation>se esperaba un objeto JSON, se recibió %1</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <extracomment>A syntax error, then the field where it is.</extracomment>
        <translation>%1 (en %2)</translation>
    </message>
    <message>
        <source>expected a JSON object, got an array</source>
        <translation>se esperaba un objeto JSON, se recibió un array</translation>
    </message>
    <message>
        <source>an array of 3 forces in newtons</source>
        <translation>un array de 3 fuerzas en newtons</translation>
    </message>
    <message>
        <source>3 contacts</source>
        <translation>3 contactos</translation>
    </message>
    <message>
        <source>3 forces [fx, fy, fz]</source>
        <translation>3 fuerzas [fx, fy, fz]</translation>
    </message>
</context>
<context>
    <name>trigrasp::quality</name>
    <message>
        <source>edges: expected an integer from %1 to %2, got %3</source>
        <translation>aristas: se esperaba un entero de %1 a %2, se obtuvo %3</translation>
    </message>
    <message>
        <source>robust samples: expected at least 1, got %1</source>
        <translation>muestras robustas: se esperaba al menos 1, se obtuvo %1</translation>
    </message>
    <message>
        <source>dmu: expected a number from 0 up to mu (%1), not included, got %2</source>
        <translation>dmu: se esperaba un número de 0 hasta mu (%1), sin incluirlo, se obtuvo %2</translation>
    </message>
    <message>
        <source>dpos: expected a finite length &gt;= 0, got %1</source>
        <translation>dpos: se esperaba una longitud finita &gt;= 0, se obtuvo %1</translation>
    </message>
    <message>
        <source>surface samples: expected a mesh with a positive finite area and a count &gt;= 0, got area %1 and count %2</source>
        <translation>muestras de superficie: se esperaba una malla de área finita positiva y una cantidad &gt;= 0, se obtuvo área %1 y cantidad %2</translation>
    </message>
    <message>
        <source>synthesis: expected at least one grasp to keep, three samples and a keep fraction in [0, 1], got %1 grasps, %2 samples and %3</source>
        <translation>síntesis: se esperaba al menos un agarre que conservar, tres muestras y una fracción en [0, 1], se obtuvo %1 agarres, %2 muestras y %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite non-zero vector, got %3</source>
        <translation>contacto %1 %2: se esperaba un vector finito no nulo, se obtuvo %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite vector, got %3</source>
        <translation>contacto %1 %2: se esperaba un vector finito, se obtuvo %3</translation>
    </message>
    <message>
        <source>%1: expected a positive finite number, got %2</source>
        <translation>%1: se esperaba un número finito positivo, se obtuvo %2</translation>
    </message>
    <message>
        <source>centre of mass: expected a finite vector, got %1</source>
        <translation>centro de masa: se esperaba un vector finito, se obtuvo %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::scene</name>
    <message>
        <source>the mesh is not closed: volume, centre of mass and inertia are those of the surface closed by its origin cones, not of a solid</source>
        <extracomment>The origin cones: the volume is summed over cones from the origin to each triangle.</extracomment>
        <translation>la malla no está cerrada: el volumen, el centro de masas y la inercia son los de la superficie cerrada por sus conos desde el origen, no los de un sólido</translation>
    </message>
    <message>
        <source>the mesh encloses no volume: no centre of mass or inertia</source>
        <translation>la malla no encierra ningún volumen: no hay centro de masas ni inercia</translation>
    </message>
    <message>
        <source>the mesh encloses a negative volume: it is wound inward</source>
        <translation>la malla encierra un volumen negativo: está orientada hacia dentro</translation>
    </message>
    <message>
        <source>dropped %1 of %2 triangles with a NaN or infinite coordinate</source>
        <translation>se descartaron %1 de %2 triángulos con una coordenada NaN o infinita</translation>
    </message>
    <message>
        <source>dropped %1 of %2 degenerate triangles (zero area)</source>
        <translation>se descartaron %1 de %2 triángulos degenerados (área nula)</translation>
    </message>
    <message>
        <source>the mesh is open (%1 boundary edges): volume, centre of mass and inertia are not those of a solid</source>
        <translation>la malla está abierta (%1 aristas de borde): el volumen, el centro de masas y la inercia no son los de un sólido</translation>
    </message>
    <message>
        <source>%1 non-manifold edges (shared by three or more triangles): mass properties are unreliable</source>
        <translation>%1 aristas no variedad (compartidas por tres o más triángulos): las propiedades de masa no son fiables</translation>
    </message>
    <message>
        <source>the surface has no consistent winding: mass properties are unreliable</source>
        <translation>la superficie no tiene una orientación coherente: las propiedades de masa no son fiables</translation>
    </message>
    <message>
        <source>re-wound %1 triangles to a consistent outward winding</source>
        <translation>se reorientaron %1 triángulos para lograr una orientación coherente hacia fuera</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: no such file</source>
        <translation>no se puede abrir la malla &apos;%1&apos;: el archivo no existe</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: not a regular file</source>
        <translation>no se puede abrir la malla &apos;%1&apos;: no es un archivo normal</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: the file is empty (0 bytes)</source>
        <translation>no se puede leer la malla &apos;%1&apos;: el archivo está vacío (0 bytes)</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a mesh file extension (%2), got %3</source>
        <extracomment>%2 lists file extensions, %3 the file&apos;s own (&apos;.txt&apos;) or &quot;no extension&quot;.</extracomment>
        <translation>no se puede leer la malla &apos;%1&apos;: se esperaba una extensión de archivo de malla (%2); se recibió %3</translation>
    </message>
    <message>
        <source>&apos;no extension&apos;</source>
        <translation>&apos;sin extensión&apos;</translation>
    </message>
    <message>
        <source>%1: expected a finite positive number, got %2</source>
        <translation>%1: se esperaba un número positivo finito; se recibió %2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: %2</source>
        <extracomment>%2 is the importer&apos;s own message.</extracomment>
        <translation>no se puede leer la malla &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a valid .%2 file, assimp says: %3</source>
        <extracomment>%2 is a file extension; %3 the importer&apos;s (assimp&apos;s) own message.</extracomment>
        <translation>no se puede leer la malla &apos;%1&apos;: se esperaba un archivo .%2 válido; assimp dice: %3</translation>
    </message>
    <message>
        <source>expected at least one usable triangle, got none</source>
        <translation>se esperaba al menos un triángulo utilizable; no se recibió ninguno</translation>
    </message>
    <message>
        <source>%1 (all %2 were degenerate or non-finite)</source>
        <translation>%1 (los %2 eran todos degenerados o no finitos)</translation>
    </message>
    <message>
        <source>%1 (%2 points/lines ignored)</source>
        <translation>%1 (%2 puntos/líneas ignorados)</translation>
    </message>
    <message>
        <source>cannot use mesh &apos;%1&apos;: %2</source>
        <translation>no se puede usar la malla &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>dropped %1 triangles whose vertex indices are out of range</source>
        <translation>se descartaron %1 triángulos cuyos índices de vértice están fuera de rango</translation>
    </message>
    <message>
        <source>ignored %1 point and line primitives</source>
        <translation>se ignoraron %1 primitivas de punto y de línea</translation>
    </message>
    <message>
        <source>loading cancelled</source>
        <translation>carga cancelada</translation>
    </message>
    <message>
        <source>automatic contacts: the ray at %1 degrees misses the object</source>
        <translation>contactos automáticos: el rayo a %1 grados no alcanza el objeto</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>expected [x, y, z, angle_rad], got %1</source>
        <translation>se esperaba [x, y, z, angle_rad]; recibido: %1</translation>
    </message>
    <message>
        <source>expected a non-zero axis, got %1</source>
        <translation>se esperaba un eje no nulo; se recibió %1</translation>
    </message>
    <message>
        <source>expected a scene document (a JSON object), got %1</source>
        <translation>se esperaba un documento de escena (un objeto JSON); recibido: %1</translation>
    </message>
    <message>
        <source>an empty file</source>
        <translation>un archivo vacío</translation>
    </message>
    <message>
        <source>only white space</source>
        <translation>solo espacios en blanco</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level, got an array</source>
        <translation>se esperaba un objeto JSON en el nivel superior; se recibió un array</translation>
    </message>
    <message>
        <source>the file is %1, written by a newer TriGrasp; this one reads %2 only</source>
        <translation>el archivo es %1, escrito por un TriGrasp más reciente; esta versión solo lee %2</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <translation>se esperaba %1; recibido: %2</translation>
    </message>
    <message>
        <source>expected a file path, got %1</source>
        <translation>se esperaba una ruta de archivo; recibido: %1</translation>
    </message>
    <message>
        <source>expected a positive scale, got %1</source>
        <translation>se esperaba una escala positiva; se recibió %1</translation>
    </message>
    <message>
        <source>expected a non-zero normal, got %1</source>
        <translation>se esperaba una normal no nula; se recibió %1</translation>
    </message>
    <message>
        <source>expected a number strictly between 0 and 1, got %1</source>
        <translation>se esperaba un número estrictamente entre 0 y 1; se recibió %1</translation>
    </message>
    <message>
        <source>expected at least twice capsule_radius, %1, got %2 (radius %3)</source>
        <extracomment>capsule_radius is a field name of the scene file.</extracomment>
        <translation>se esperaba al menos el doble de capsule_radius, %1; se recibió %2 (radio %3)</translation>
    </message>
    <message>
        <source>expected three positive numbers, got %1</source>
        <translation>se esperaban tres números positivos; se recibió %1</translation>
    </message>
    <message>
        <source>cannot open scene &apos;%1&apos;: %2</source>
        <extracomment>%2 is the system&apos;s reason.</extracomment>
        <translation>no se puede abrir la escena &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>cannot write scene &apos;%1&apos;: %2</source>
        <translation>no se puede escribir la escena &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <source>an array of 3 contacts</source>
        <translation>un array de 3 contactos</translation>
    </message>
    <message>
        <source>the grasp fails at the object&apos;s pose</source>
        <translation>el agarre falla en la pose del objeto</translation>
    </message>
    <message>
        <source>finger %1 (%2.position): expected a point on the surface (within %3 m, %4% of the object&apos;s size), got one %5 m from it</source>
        <translation>dedo %1 (%2.position): se esperaba un punto en la superficie (a menos de %3 m, el %4% del tamaño del objeto); se recibió uno a %5 m de ella</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal pointing into the object, got one pointing out of it (%3 degrees from the surface normal)</source>
        <translation>dedo %1 (%2.normal): se esperaba una normal que apunte hacia el interior del objeto; se recibió una que apunta hacia fuera (a %3 grados de la normal de la superficie)</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal within %3 degrees of the surface normal, got one %4 degrees from it</source>
        <translation>dedo %1 (%2.normal): se esperaba una normal a menos de %3 grados de la normal de la superficie; se recibió una a %4 grados de ella</translation>
    </message>
    <message>
        <source>expected an angle from 0 to 180 degrees, got %1</source>
        <translation>se esperaba un ángulo de 0 a 180 grados; se recibió %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ClassroomPanel</name>
    <message>
        <source>Inputs</source>
        <translation>Entradas</translation>
    </message>
    <message>
        <source>Numbers</source>
        <translation>Valores</translation>
    </message>
    <message>
        <source>◀ Previous</source>
        <translation>◀ Anterior</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>Siguiente ▶</translation>
    </message>
    <message>
        <source>Projector mode</source>
        <translation>Modo proyector</translation>
    </message>
    <message>
        <source>Step through</source>
        <translation>Paso a paso</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ComparisonsView</name>
    <message>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <source>Exact / closed form</source>
        <translation>Exacta / forma cerrada</translation>
    </message>
    <message>
        <source>Paper literal / full optimum</source>
        <translation>Literal del artículo / óptimo completo</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>Diferencia</translation>
    </message>
    <message>
        <source>Stage</source>
        <extracomment>multiplications / additions, as in the paper&apos;s Table 1</extracomment>
        <translation>Etapa</translation>
    </message>
    <message>
        <source>Measured (mul / add)</source>
        <translation>Medido (mult. / sum.)</translation>
    </message>
    <message>
        <source>Paper Table 1 (mul / add)</source>
        <translation>Tabla 1 del artículo (mult. / sum.)</translation>
    </message>
    <message>
        <source>The paper&apos;s literal variants and the full optimum, for the current state</source>
        <translation>Las variantes literales del artículo y el óptimo completo, para el estado actual</translation>
    </message>
    <message>
        <source>Operation counts per frame, measured on a counting scalar</source>
        <translation>Operaciones por fotograma, medidas con un escalar contador</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation>no disponible</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>k (N)</source>
        <translation>k (N)</translation>
    </message>
    <message>
        <source>differ</source>
        <translation>difieren</translation>
    </message>
    <message>
        <source>agree</source>
        <translation>coinciden</translation>
    </message>
    <message>
        <source>squeeze |Nλ| (N), closed form vs full optimum</source>
        <extracomment>squeeze: the magnitude of the internal force |N lambda|, newtons</extracomment>
        <translation>apriete |Nλ| (N), forma cerrada frente a óptimo completo</translation>
    </message>
    <message>
        <source>not converged</source>
        <translation>no convergió</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>|fm%1| (N), eq 13 vs reduced eqs 21–24</source>
        <extracomment>fm: manipulation force; the paper&apos;s reduced scheme is eqs 21-24</extracomment>
        <translation>|fm%1| (N), ec. 13 frente a ecs. reducidas 21–24</translation>
    </message>
    <message>
        <source>bound a%1 (N), eqs 39–41</source>
        <translation>cota a%1 (N), ecs. 39–41</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>time (µs), one full step vs the optimum (mean of %1 and %2 calls)</source>
        <extracomment>mean time of one call in microseconds, measured now; %1 and %2 are how many calls were timed</extracomment>
        <translation>tiempo (µs), un paso completo frente al óptimo (media de %1 y %2 llamadas)</translation>
    </message>
    <message>
        <source>total: the manipulation force, the worst of the paper&apos;s four rotation cases, the grasping force and the internal force, as the paper&apos;s Table 1 adds them. Not in it: rotation_triad (the fallback for tips that are not rigid to round-off, as measured tips are) and diagnostics (screw axis, residual, margins).</source>
        <extracomment>rotation_triad and diagnostics are row names of the table</extracomment>
        <translation>total: la fuerza de manipulación, el peor de los cuatro casos de rotación del artículo, la fuerza de agarre y la fuerza interna, como los suma la tabla 1 del artículo. No incluye: rotation_triad (el recurso para yemas que no son rígidas hasta el redondeo, como las medidas) ni diagnostics (eje helicoidal, residuo, márgenes).</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::FindGraspsDialog</name>
    <message>
        <source>Find Grasps</source>
        <translation>Buscar agarres</translation>
    </message>
    <message>
        <source>Surface samples</source>
        <translation>Muestras de la superficie</translation>
    </message>
    <message>
        <source>Best K</source>
        <translation>Mejores K</translation>
    </message>
    <message>
        <source>Rank by</source>
        <translation>Ordenar por</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semilla</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Buscar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>No hay ningún objeto abierto.</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>Buscando…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>No force-closure grasp among these samples.</source>
        <translation>No hay ningún agarre con cierre de fuerza entre estas muestras.</translation>
    </message>
    <message>
        <source>%1 grasps found; point at one to see it, click to apply it.</source>
        <translation>%1 agarres encontrados; señale uno para verlo y haga clic para aplicarlo.</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::GraspDocument</name>
    <message numerus="yes">
        <source>Place %n more contact(s) on the object</source>
        <translation>
            <numerusform>Coloque %n contacto más en el objeto</numerusform>
            <numerusform>Coloque %n contactos más en el objeto</numerusform>
        </translation>
    </message>
    <message>
        <source>the object</source>
        <translation>el objeto</translation>
    </message>
    <message>
        <source>the table</source>
        <translation>la mesa</translation>
    </message>
    <message>
        <source>box %1</source>
        <translation>caja %1</translation>
    </message>
    <message>
        <source>finger %1</source>
        <translation>dedo %1</translation>
    </message>
    <message>
        <source>%1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 and %2 are bodies such as &quot;finger 3&quot; and &quot;the table&quot;; %3 the penetration depth</extracomment>
        <translation>%1 colisiona con %2 (%3 mm de profundidad)</translation>
    </message>
    <message>
        <source>no contacts were placed automatically (%1): place three with Place Contacts</source>
        <translation>no se colocó ningún contacto automáticamente (%1): coloque tres con «Colocar contactos»</translation>
    </message>
    <message>
        <source>expected a finite unit scale &gt; 0, got %1</source>
        <extracomment>a unit scale is metres per unit of the mesh file; %1 the number given</extracomment>
        <translation>se esperaba un factor de unidad finito &gt; 0; se recibió %1</translation>
    </message>
    <message>
        <source>no object is open</source>
        <translation>no hay ningún objeto abierto</translation>
    </message>
    <message>
        <source>the grasp could not be computed at that size: %1</source>
        <extracomment>%1 why the grasp model refuses the rescaled contacts</extracomment>
        <translation>el agarre no podría calcularse con ese tamaño: %1</translation>
    </message>
    <message>
        <source>in each of the %1 planes tried a ray misses the object</source>
        <extracomment>automatic placement; %1 the number of planes tried</extracomment>
        <translation>en cada uno de los %1 planos probados un rayo no alcanza el objeto</translation>
    </message>
    <message>
        <source>none of the %1 placements tried works: %2 have no feasible grasp, %3 collide (first: %4)</source>
        <extracomment>automatic placement; %1 placements tried, %2 of them infeasible, %3 colliding, %4 the first problem met</extracomment>
        <translation>ninguna de las %1 colocaciones probadas sirve: %2 no tienen un agarre factible, %3 colisionan (la primera: %4)</translation>
    </message>
    <message>
        <source>a link of the hand</source>
        <translation>un eslabón de la mano</translation>
    </message>
    <message>
        <source>the scene&apos;s hand was not loaded: %1</source>
        <extracomment>%1 why the scene&apos;s hand file could not be read</extracomment>
        <translation>no se cargó la mano de la escena: %1</translation>
    </message>
    <message>
        <source>The hand&apos;s link %1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 a link&apos;s name in the hand&apos;s URDF, %2 a body such as &quot;the table&quot;, %3 the depth</extracomment>
        <translation>El eslabón %1 de la mano choca con %2 (%3 mm de profundidad)</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::HandPanel</name>
    <message>
        <source>Serial port of the hand, or a path such as /dev/pts/3</source>
        <translation>Puerto serie de la mano, o una ruta como /dev/pts/3</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Actualizar</translation>
    </message>
    <message>
        <source> Hz</source>
        <extracomment>Hz: commands per second sent to the hand.</extracomment>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Follow hand</source>
        <extracomment>Follow hand: the object&apos;s pose is computed from the hand&apos;s measured fingertips.</extracomment>
        <translation>Seguir la mano</translation>
    </message>
    <message>
        <source>Drive</source>
        <extracomment>Drive: the object dragged in the viewport sets the fingertip targets.</extracomment>
        <translation>Conducir</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>Transmitir</translation>
    </message>
    <message>
        <source>Approach the planned grasp, then stream fingertip forces</source>
        <translation>Aproximar el agarre planificado y luego transmitir las fuerzas en las yemas</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>PARADA DE EMERGENCIA (Esc)</translation>
    </message>
    <message>
        <source>Sends ESTOP: the hand relaxes every finger at once</source>
        <translation>Envía ESTOP: la mano relaja todos los dedos a la vez</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Puerto</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baudios</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Frecuencia</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modo</translation>
    </message>
    <message>
        <source>At %1 baud the line carries at most %2 commands/s (84-byte frames, 10 bits per byte): %3 Hz will be lowered to %2 Hz.</source>
        <translation>A %1 baudios la línea transporta como máximo %2 órdenes/s (tramas de 84 bytes, 10 bits por byte): %3 Hz se reducirán a %2 Hz.</translation>
    </message>
    <message>
        <source>At %1 baud the line carries up to %2 commands/s.</source>
        <translation>A %1 baudios la línea transporta hasta %2 órdenes/s.</translation>
    </message>
    <message>
        <source>emergency stop: not connected, nothing was sent</source>
        <translation>parada de emergencia: sin conexión, no se envió nada</translation>
    </message>
    <message>
        <source>Error: </source>
        <translation>Error: </translation>
    </message>
    <message>
        <source>Warning: </source>
        <translation>Aviso: </translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Sin conexión.</translation>
    </message>
    <message>
        <source>No grasp to teleoperate.</source>
        <translation>No hay agarre que teleoperar.</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>Estado: %1</translation>
    </message>
    <message>
        <source> — forces withheld: %1</source>
        <extracomment>Forces are not sent while the solution is infeasible; only HEARTBEAT frames keep the link alive.</extracomment>
        <translation> — fuerzas retenidas: %1</translation>
    </message>
    <message>
        <source>relaxed</source>
        <translation>relajada</translation>
    </message>
    <message>
        <source>watchdog tripped</source>
        <extracomment>The hand&apos;s own watchdog: it relaxes after 100 ms without a valid frame.</extracomment>
        <translation>watchdog disparado</translation>
    </message>
    <message>
        <source>refused an over-force command</source>
        <translation>rechazó una orden con exceso de fuerza</translation>
    </message>
    <message>
        <source>Hand: %1, max force %2 / %3 / %4 N; status: %5</source>
        <translation>Mano: %1, fuerza máxima %2 / %3 / %4 N; estado: %5</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(ninguna aún)</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>armada</translation>
    </message>
    <message>
        <source>finger %1: no sensor</source>
        <extracomment>Magnitude of the force a finger measures, in newtons; &quot;no sensor&quot; when the hand reports NaN.</extracomment>
        <translation>dedo %1: sin sensor</translation>
    </message>
    <message>
        <source>finger %1: %2 N</source>
        <translation>dedo %1: %2 N</translation>
    </message>
    <message>
        <source>Measured forces: %1</source>
        <translation>Fuerzas medidas: %1</translation>
    </message>
    <message>
        <source>Link at %1 Hz: sent %2 (commands %3, heartbeats %4, withheld %5); received %6 (telemetry %7); lost %8; CRC errors %9; bad frames %10; reconnects %11; telemetry to command %12 µs median, %13 µs max</source>
        <translation>Enlace a %1 Hz: enviadas %2 (órdenes %3, latidos %4, retenidas %5); recibidas %6 (telemetría %7); perdidas %8; errores CRC %9; tramas erróneas %10; reconexiones %11; de telemetría a orden %12 µs mediana, %13 µs máximo</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 — %2 old: no TELEMETRY since</source>
        <extracomment>%1 a hand value, %2 how long ago the TELEMETRY it comes from arrived.</extracomment>
        <translation>%1 — de hace %2: sin TELEMETRY desde entonces</translation>
    </message>
    <message>
        <source>%1 (%2 ago)</source>
        <translation>%1 (hace %2)</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Conectando…</translation>
    </message>
    <message>
        <source> — held after the link was lost: no force until Stream is pressed again</source>
        <extracomment>After the link to the hand was lost, whatever hand answers again gets no force until the user asks.</extracomment>
        <translation> — en espera tras perderse el enlace: ninguna fuerza hasta que se pulse Transmitir de nuevo</translation>
    </message>
    <message>
        <source>Hand: no TELEMETRY yet</source>
        <translation>Mano: aún sin TELEMETRY</translation>
    </message>
    <message>
        <source>Hand link lost: no TELEMETRY for %1; the hand gets no force</source>
        <translation>Enlace con la mano perdido: sin TELEMETRY durante %1; la mano no recibe ninguna fuerza</translation>
    </message>
    <message>
        <source>Hand link lost: the hand gets no force</source>
        <translation>Enlace con la mano perdido: la mano no recibe ninguna fuerza</translation>
    </message>
    <message>
        <source>Hand link was lost: held, no force until Stream is pressed again</source>
        <translation>Se perdió el enlace con la mano: en espera, ninguna fuerza hasta que se pulse Transmitir de nuevo</translation>
    </message>
    <message>
        <source>Hand link: no TELEMETRY for %1</source>
        <translation>Enlace con la mano: sin TELEMETRY durante %1</translation>
    </message>
    <message>
        <source>Backend</source>
        <translation>Backend</translation>
    </message>
    <message>
        <source>TriGrasp protocol</source>
        <extracomment>The hand has its own controller and speaks TriGrasp&apos;s protocol (docs/protocol.md).</extracomment>
        <translation>Protocolo TriGrasp</translation>
    </message>
    <message>
        <source>DYNAMIXEL servo bus</source>
        <extracomment>The hand is a bus of DYNAMIXEL servos driven directly (docs/dynamixel.md).</extracomment>
        <translation>Bus de servos DYNAMIXEL</translation>
    </message>
    <message>
        <source>How the hand is driven: its own controller over the TriGrasp protocol, or the DYNAMIXEL servos of the scene&apos;s hand file, with joint positions and currents from the grasp</source>
        <translation>Cómo se acciona la mano: su propio controlador mediante el protocolo TriGrasp, o los servos DYNAMIXEL del archivo de mano de la escena, con posiciones y corrientes articulares obtenidas del agarre</translation>
    </message>
    <message>
        <source>Each frame: one SYNC READ of every servo&apos;s position and current, and one SYNC WRITE of their goal positions and currents.</source>
        <translation>Cada trama: un SYNC READ de la posición y la corriente de cada servo, y un SYNC WRITE de sus posiciones y corrientes objetivo.</translation>
    </message>
    <message>
        <source>the scene has no hand: the DYNAMIXEL backend drives the servos its hand file names</source>
        <translation>la escena no tiene mano: el backend DYNAMIXEL acciona los servos que nombra su archivo de mano</translation>
    </message>
    <message>
        <source>Servo bus: each joint&apos;s force bounded by its servo&apos;s current limit; status: %1</source>
        <translation>Bus de servos: la fuerza de cada articulación está limitada por el límite de corriente de su servo; estado: %1</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>enviando fuerzas</translation>
    </message>
    <message>
        <source>no forces</source>
        <translation>sin fuerzas</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::JointsPanel</name>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Dedo</translation>
    </message>
    <message>
        <source>Value</source>
        <extracomment>a joint&apos;s angle (or a prismatic joint&apos;s position)</extracomment>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Límites</translation>
    </message>
    <message>
        <source>Torque</source>
        <extracomment>the torque tau = J^T ff the joint&apos;s motor needs</extracomment>
        <translation>Par</translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation>Par máximo</translation>
    </message>
    <message>
        <source>Load</source>
        <extracomment>the torque as a share of its limit</extracomment>
        <translation>Carga</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>no limits</source>
        <extracomment>a continuous joint: it turns without limits</extracomment>
        <translation>sin límites</translation>
    </message>
    <message>
        <source>This scene has no hand. A scene&apos;s &quot;hand&quot; key names one (docs/hand-format.md).</source>
        <translation>Esta escena no tiene mano. La clave «hand» de una escena nombra una (docs/hand-format.md).</translation>
    </message>
    <message>
        <source>%1: %2 joints, torques for the final forces</source>
        <extracomment>%1 the hand&apos;s name (from its URDF), %2 the number of moving joints</extracomment>
        <translation>%1: %2 articulaciones, pares para las fuerzas finales</translation>
    </message>
    <message>
        <source>Finger %1 is out of reach: %2 mm short</source>
        <extracomment>%1 a finger (1..3), %2 how far its tip stays from its contact, in mm</extracomment>
        <translation>El dedo %1 está fuera de alcance: le faltan %2 mm</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::MatricesView</name>
    <message>
        <source>Place three contacts to see the matrices.</source>
        <translation>Coloque tres contactos para ver las matrices.</translation>
    </message>
    <message>
        <source>λ, internal-force coefficients (eq 6, |Nλ| = 1 at the initial grasp):</source>
        <translation>λ, coeficientes de la fuerza interna (ec. 6, |Nλ| = 1 en el agarre inicial):</translation>
    </message>
    <message>
        <source>R, rotation since the initial grasp (Appendix B):</source>
        <translation>R, rotación desde el agarre inicial (apéndice B):</translation>
    </message>
    <message>
        <source>W, grasp matrix (eq 1), 6×9:</source>
        <extracomment>W: the grasp matrix of eq 1, fingertip positions in metres</extracomment>
        <translation>W, matriz de agarre (ec. 1), 6×9:</translation>
    </message>
    <message>
        <source>N = [N1 N2 N3], internal-force basis (eq 5), 9×3 (m):</source>
        <extracomment>N: the internal-force basis of eq 5</extracomment>
        <translation>N = [N1 N2 N3], base de fuerzas internas (ec. 5), 9×3 (m):</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::NumberField</name>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>a number is needed here</source>
        <translation>aquí se necesita un número</translation>
    </message>
    <message>
        <source>expected a number, got “%1”</source>
        <translation>se esperaba un número; se recibió «%1»</translation>
    </message>
    <message>
        <source>must be greater than 0, got %1</source>
        <translation>debe ser mayor que 0; se recibió %1</translation>
    </message>
    <message>
        <source>must lie strictly between %1 and %2, got %3</source>
        <translation>debe estar estrictamente entre %1 y %2; se recibió %3</translation>
    </message>
    <message>
        <source>must be at least %1, got %2</source>
        <translation>debe ser al menos %1; se recibió %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::OverlayText</name>
    <message>
        <source>k = %1 N</source>
        <translation>k = %1 N</translation>
    </message>
    <message>
        <source>critical finger: %1</source>
        <translation>dedo crítico: %1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>ningún dedo es crítico</translation>
    </message>
    <message>
        <source> (k set by the force limit of finger %1)</source>
        <extracomment>k is raised above the cones&apos; bound by this finger&apos;s force limit (possible for mu0 &gt; 1)</extracomment>
        <translation> (k fijado por el límite de fuerza del dedo %1)</translation>
    </message>
    <message>
        <source>blue: manipulation force</source>
        <translation>azul: fuerza de manipulación</translation>
    </message>
    <message>
        <source>orange: internal force k·fg</source>
        <translation>naranja: fuerza interna k·fg</translation>
    </message>
    <message>
        <source>magenta: final force</source>
        <translation>magenta: fuerza final</translation>
    </message>
    <message>
        <source>screw axis: %1°, %2 mm along the axis</source>
        <extracomment>screw displacement of the object: rotation angle and translation along the axis (pitch)</extracomment>
        <translation>eje helicoidal: %1°, %2 mm a lo largo del eje</translation>
    </message>
    <message>
        <source>red tip: finger %1, named below</source>
        <extracomment>the failing finger&apos;s tip is drawn larger and red; the banner below says why</extracomment>
        <translation>punta roja: dedo %1, indicado abajo</translation>
    </message>
    <message>
        <source>arrows end at the contact they push on; 1 N = %1 mm</source>
        <extracomment>force arrows are drawn pointing at the contact they act on; the scale is on-screen length per newton of force</extracomment>
        <translation>las flechas terminan en el contacto sobre el que empujan; 1 N = %1 mm</translation>
    </message>
    <message>
        <source>cones open outward: green room to spare, amber on the safety limit, red outside</source>
        <extracomment>the friction cones open away from the object; their colour is each finger&apos;s margin</extracomment>
        <translation>los conos se abren hacia fuera: verde con holgura, ámbar en el límite de seguridad, rojo fuera</translation>
    </message>
    <message>
        <source>teal triangle: internal-force basis N1, N2, N3, λ = (%1, %2, %3)</source>
        <extracomment>the teal triangle joins the contacts; lambda are the coefficients of the internal force on the basis N1, N2, N3 along its edges (eq 6)</extracomment>
        <translation>triángulo verde azulado: base de fuerzas internas N1, N2, N3, λ = (%1, %2, %3)</translation>
    </message>
    <message>
        <source>finger %1 out of reach: %2 mm short</source>
        <extracomment>a finger of the hand cannot reach its contact; %2 the distance left in mm</extracomment>
        <translation>dedo %1 fuera de alcance: faltan %2 mm</translation>
    </message>
    <message>
        <source>joint %1 over its torque limit: %2 %4 of %3 %4</source>
        <extracomment>%1 a joint&apos;s name in the hand&apos;s URDF; %2 its torque, %3 its limit, %4 the unit</extracomment>
        <translation>articulación %1 por encima de su par máximo: %2 %4 de %3 %4</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ParametersPanel</name>
    <message>
        <source>Change %1</source>
        <translation>Cambiar %1</translation>
    </message>
    <message>
        <source>Friction</source>
        <translation>Fricción</translation>
    </message>
    <message>
        <source>μ₀</source>
        <extracomment>mu0: the assumed friction coefficient of the paper (dimensionless)</extracomment>
        <translation>μ₀</translation>
    </message>
    <message>
        <source>Safety factor sf</source>
        <extracomment>sf: the safety factor, strictly between 0 and 1</extracomment>
        <translation>Factor de seguridad sf</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Objeto</translation>
    </message>
    <message>
        <source>Mass (kg)</source>
        <extracomment>mass of the object in kilograms; empty uses the density</extracomment>
        <translation>Masa (kg)</translation>
    </message>
    <message>
        <source>Density (kg/m³)</source>
        <extracomment>density in kilograms per cubic metre, used when no mass is given</extracomment>
        <translation>Densidad (kg/m³)</translation>
    </message>
    <message>
        <source>Override the centre of mass</source>
        <translation>Fijar el centro de masas</translation>
    </message>
    <message>
        <source>Change the centre of mass</source>
        <translation>Cambiar el centro de masas</translation>
    </message>
    <message>
        <source>Centre of mass %1 (m)</source>
        <extracomment>a coordinate of the centre of mass in the object frame, metres</extracomment>
        <translation>Centro de masas %1 (m)</translation>
    </message>
    <message>
        <source>Fx (N)</source>
        <extracomment>components of the extra force (N) and moment (N·m) in the world frame</extracomment>
        <translation>Fx (N)</translation>
    </message>
    <message>
        <source>Fy (N)</source>
        <translation>Fy (N)</translation>
    </message>
    <message>
        <source>Fz (N)</source>
        <translation>Fz (N)</translation>
    </message>
    <message>
        <source>Mx (N·m)</source>
        <translation>Mx (N·m)</translation>
    </message>
    <message>
        <source>My (N·m)</source>
        <translation>My (N·m)</translation>
    </message>
    <message>
        <source>Mz (N·m)</source>
        <translation>Mz (N·m)</translation>
    </message>
    <message>
        <source>Fingers</source>
        <translation>Dedos</translation>
    </message>
    <message>
        <source>Finger %1 force limit (N)</source>
        <extracomment>largest force the finger can apply, newtons; empty means unlimited</extracomment>
        <translation>Límite de fuerza del dedo %1 (N)</translation>
    </message>
    <message>
        <source>Finger %1 capsule radius (m)</source>
        <translation>Radio de la cápsula del dedo %1 (m)</translation>
    </message>
    <message>
        <source>Finger %1 capsule length (m)</source>
        <translation>Longitud de la cápsula del dedo %1 (m)</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>Visualización</translation>
    </message>
    <message>
        <source>Friction cones</source>
        <translation>Conos de fricción</translation>
    </message>
    <message>
        <source>Manipulation forces</source>
        <translation>Fuerzas de manipulación</translation>
    </message>
    <message>
        <source>Internal forces</source>
        <translation>Fuerzas internas</translation>
    </message>
    <message>
        <source>Final forces</source>
        <translation>Fuerzas finales</translation>
    </message>
    <message>
        <source>Internal-force basis</source>
        <translation>Base de fuerzas internas</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>Eje helicoidal</translation>
    </message>
    <message>
        <source>Ground grid</source>
        <translation>Rejilla del suelo</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Ejes</translation>
    </message>
    <message>
        <source>Finger capsules</source>
        <translation>Cápsulas de los dedos</translation>
    </message>
    <message>
        <source>Rotation gizmo</source>
        <translation>Control de rotación</translation>
    </message>
    <message>
        <source>%1 from the density</source>
        <extracomment>the mass the object gets from its density and volume, in kg</extracomment>
        <translation>%1 según la densidad</translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <extracomment>the density used when neither mass nor density is given, in kg/m³</extracomment>
        <translation>%1 (por defecto)</translation>
    </message>
    <message>
        <source>%1 (computed)</source>
        <extracomment>the centre-of-mass coordinate computed from the mesh, in metres</extracomment>
        <translation>%1 (calculado)</translation>
    </message>
    <message>
        <source>Extra wrench from the fingers</source>
        <extracomment>a wrench the fingers apply to the object besides the force that holds its weight</extracomment>
        <translation>Torsor adicional de los dedos</translation>
    </message>
    <message>
        <source>Applied besides the force that holds the weight, in the world frame.</source>
        <extracomment>below the extra-wrench title: what the wrench is and its frame</extracomment>
        <translation>Se aplica además de la fuerza que sostiene el peso, en el sistema de referencia del mundo.</translation>
    </message>
    <message>
        <source>must be at most half the capsule length (%1 m), got %2</source>
        <translation>debe ser como máximo la mitad de la longitud de la cápsula (%1 m); se recibió %2</translation>
    </message>
    <message>
        <source>must be at least twice the capsule radius (%1 m), got %2</source>
        <translation>debe ser al menos el doble del radio de la cápsula (%1 m); se recibió %2</translation>
    </message>
    <message>
        <source>Unit of the mesh file</source>
        <extracomment>the length unit the mesh file&apos;s coordinates are in; changing it rescales the object</extracomment>
        <translation>Unidad del archivo de malla</translation>
    </message>
    <message>
        <source>Size (m)</source>
        <extracomment>the object&apos;s bounding box, in metres</extracomment>
        <translation>Tamaño (m)</translation>
    </message>
    <message>
        <source>Set the unit to %1</source>
        <extracomment>%1 a unit of length such as &quot;inch (in)&quot;</extracomment>
        <translation>Establecer la unidad en %1</translation>
    </message>
    <message>
        <source>metre (m)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>metro (m)</translation>
    </message>
    <message>
        <source>inch (in)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol (25.4 mm)</extracomment>
        <translation>pulgada (in)</translation>
    </message>
    <message>
        <source>centimetre (cm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>centímetro (cm)</translation>
    </message>
    <message>
        <source>millimetre (mm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>milímetro (mm)</translation>
    </message>
    <message>
        <source>custom: %1 m per unit</source>
        <extracomment>a scene&apos;s unit that is none of the named ones: %1 metres per unit of the mesh file&apos;s coordinates</extracomment>
        <translation>personalizada: %1 m por unidad</translation>
    </message>
    <message>
        <source>%1 × %2 × %3</source>
        <extracomment>the object&apos;s bounding-box sides along x, y and z, in metres</extracomment>
        <translation>%1 × %2 × %3</translation>
    </message>
    <message>
        <source>Legend explanations</source>
        <extracomment>the legend over the 3D view: when off, only its first line (k) is shown</extracomment>
        <translation>Explicaciones de la leyenda</translation>
    </message>
    <message>
        <source>Hand</source>
        <extracomment>the scene&apos;s hand (its links, joint marks and reach lines) in the 3D view</extracomment>
        <translation>Mano</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::PlotsPanel</name>
    <message>
        <source>k</source>
        <translation>k</translation>
    </message>
    <message>
        <source>|ff%1|</source>
        <translation>|ff%1|</translation>
    </message>
    <message>
        <source>finger %1</source>
        <translation>dedo %1</translation>
    </message>
    <message>
        <source>Squeeze and final forces over the drag</source>
        <translation>Apriete y fuerzas finales durante el arrastre</translation>
    </message>
    <message>
        <source>N</source>
        <extracomment>vertical axis of the force plot: newtons</extracomment>
        <translation>N</translation>
    </message>
    <message>
        <source>Cone margins</source>
        <translation>Márgenes al cono</translation>
    </message>
    <message>
        <source>degrees</source>
        <extracomment>vertical axis of the margin plot: degrees to the safety cone&apos;s surface</extracomment>
        <translation>grados</translation>
    </message>
    <message>
        <source>step</source>
        <translation>paso</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityMapBar</name>
    <message>
        <source>%1, finger %2</source>
        <extracomment>the quality map&apos;s title: %1 the measure, %2 the finger (1..3) it is for</extracomment>
        <translation>%1, dedo %2</translation>
    </message>
    <message>
        <source>updating…</source>
        <translation>actualizando…</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityPanel</name>
    <message>
        <source>Force closure</source>
        <translation>Cierre de fuerza</translation>
    </message>
    <message>
        <source>Characteristic length</source>
        <extracomment>the length torques are divided by in the wrench-space measures</extracomment>
        <translation>Longitud característica</translation>
    </message>
    <message>
        <source>Torques are divided by this length: the largest distance from the centre of mass to the mesh&apos;s vertices.</source>
        <translation>Los momentos se dividen por esta longitud: la mayor distancia del centro de masa a los vértices de la malla.</translation>
    </message>
    <message>
        <source>Cone edges</source>
        <translation>Aristas del cono</translation>
    </message>
    <message>
        <source>Robust measures</source>
        <translation>Medidas robustas</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Medida</translation>
    </message>
    <message>
        <source>Samples N</source>
        <translation>Muestras N</translation>
    </message>
    <message>
        <source>Friction ±Δμ</source>
        <extracomment>the friction coefficient is drawn from mu0 - dmu to mu0 + dmu (the robust measures)</extracomment>
        <translation>Fricción ±Δμ</translation>
    </message>
    <message>
        <source>Position ±δ (mm)</source>
        <extracomment>contacts are moved up to delta along the surface, millimetres</extracomment>
        <translation>Posición ±δ (mm)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Semilla</translation>
    </message>
    <message>
        <source>Compute Robust Measures</source>
        <translation>Calcular medidas robustas</translation>
    </message>
    <message>
        <source>P(force closure)</source>
        <translation>P(cierre de fuerza)</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Media</translation>
    </message>
    <message>
        <source>5 % quantile</source>
        <translation>Cuantil del 5 %</translation>
    </message>
    <message>
        <source>Place three contacts to measure the grasp.</source>
        <translation>Coloque tres contactos para medir el agarre.</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>No hay ningún objeto abierto.</translation>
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
        <source>%1 mm</source>
        <extracomment>a length in millimetres</extracomment>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>The paper&apos;s measure: the object cannot be held at rest with these contacts.</source>
        <translation>Medida del artículo: el objeto no puede sostenerse en reposo con estos contactos.</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Calculando…</translation>
    </message>
    <message>
        <source>%1 of %2 samples define the measure.</source>
        <translation>%1 de %2 muestras definen la medida.</translation>
    </message>
    <message>
        <source>Friction μ₀</source>
        <translation>Fricción μ₀</translation>
    </message>
    <message>
        <source>Finger %1, first cone edge</source>
        <extracomment>%1 the finger (1..3): the unit tangent of its friction cone&apos;s first edge</extracomment>
        <translation>Dedo %1, primera arista del cono</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ResultsPanel</name>
    <message>
        <source>Squeeze k (N)</source>
        <extracomment>k: the squeeze, the magnitude of the optimal internal force, newtons</extracomment>
        <translation>Apriete k (N)</translation>
    </message>
    <message>
        <source>Feasible</source>
        <translation>Factible</translation>
    </message>
    <message>
        <source>Displacement case</source>
        <translation>Caso de desplazamiento</translation>
    </message>
    <message>
        <source>Rotation angle (°)</source>
        <translation>Ángulo de rotación (°)</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>Eje helicoidal</translation>
    </message>
    <message>
        <source>Rigidity residual (mm)</source>
        <extracomment>largest change of a fingertip distance since the initial grasp, millimetres</extracomment>
        <translation>Residuo de rigidez (mm)</translation>
    </message>
    <message>
        <source>Finger 1</source>
        <translation>Dedo 1</translation>
    </message>
    <message>
        <source>Finger 2</source>
        <translation>Dedo 2</translation>
    </message>
    <message>
        <source>Finger 3</source>
        <translation>Dedo 3</translation>
    </message>
    <message>
        <source>Manipulation force fm (N)</source>
        <translation>Fuerza de manipulación fm (N)</translation>
    </message>
    <message>
        <source>|fm| (N)</source>
        <translation>|fm| (N)</translation>
    </message>
    <message>
        <source>Final force ff (N)</source>
        <translation>Fuerza final ff (N)</translation>
    </message>
    <message>
        <source>|ff| (N)</source>
        <translation>|ff| (N)</translation>
    </message>
    <message>
        <source>Cone margin (N)</source>
        <extracomment>distance of the final force from the safety cone&apos;s surface</extracomment>
        <translation>Margen al cono (N)</translation>
    </message>
    <message>
        <source>Cone margin (°)</source>
        <translation>Margen al cono (°)</translation>
    </message>
    <message>
        <source>Lower bound aⱼ (N)</source>
        <extracomment>a_j: the smallest k that puts this finger&apos;s force in its safety cone</extracomment>
        <translation>Cota inferior aⱼ (N)</translation>
    </message>
    <message>
        <source>Critical</source>
        <translation>Crítico</translation>
    </message>
    <message>
        <source>translation or none (eq 29)</source>
        <translation>traslación o ninguno (ec. 29)</translation>
    </message>
    <message>
        <source>general (eq 26)</source>
        <translation>general (ec. 26)</translation>
    </message>
    <message>
        <source>orthonormal triads (robust fallback)</source>
        <translation>triedros ortonormales (alternativa robusta)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation>no: %1</translation>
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
        <source>none (stationary)</source>
        <translation>ninguno (en reposo)</translation>
    </message>
    <message>
        <source>Grasping force k·fg (N)</source>
        <extracomment>the internal (grasping) force k·fg at this finger</extracomment>
        <translation>Fuerza de agarre k·fg (N)</translation>
    </message>
    <message>
        <source>|k·fg| (N)</source>
        <translation>|k·fg| (N)</translation>
    </message>
    <message>
        <source>none</source>
        <extracomment>no a_j: this finger&apos;s grasping force is outside its safety cone, no k helps</extracomment>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>Along the axis (mm)</source>
        <extracomment>pitch: translation along the screw axis (eq 28), millimetres the translation along the screw axis (not a pitch per radian)</extracomment>
        <translation>A lo largo del eje (mm)</translation>
    </message>
    <message>
        <source>axis parallel to the contact plane (eqs 30–33)</source>
        <translation>eje paralelo al plano de contacto (ecs. 30–33)</translation>
    </message>
    <message>
        <source>axis parallel to an edge (eqs 34–35)</source>
        <translation>eje paralelo a una arista (ecs. 34–35)</translation>
    </message>
    <message>
        <source>yes, but %1 collides with %2 (%3 mm deep)</source>
        <extracomment>the forces are feasible but two bodies overlap: %1, %2 such as &quot;finger 1&quot;, &quot;the object&quot;; %3 the depth</extracomment>
        <translation>sí, pero %1 colisiona con %2 (%3 mm de profundidad)</translation>
    </message>
</context>
</TS>
