<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>PipelineSteps</name>
    <message>
        <source>1. Grasp matrix and internal-force basis</source>
        <translation>1. Greifmatrix und Basis der inneren Kräfte</translation>
    </message>
    <message>
        <source>eqs 1, 2, 5</source>
        <translation>Gl. 1, 2, 5</translation>
    </message>
    <message>
        <source>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</source>
        <translation>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</translation>
    </message>
    <message>
        <source>W N = 0: the three pairs push along the lines joining the contacts</source>
        <translation>W N = 0: die drei Paare drücken entlang der Verbindungslinien der Kontakte</translation>
    </message>
    <message>
        <source>2. Initial grasping force</source>
        <translation>2. Anfängliche Greifkraft</translation>
    </message>
    <message>
        <source>minimise (|fg1|−|fg2|)² + (|fg1|−|fg3|)² with fg = Nλ in the grasp cones (sf²·μ₀) and λᵀNᵀNλ = 1</source>
        <translation>minimiere (|fg1|−|fg2|)² + (|fg1|−|fg3|)² mit fg = Nλ in den Greifkegeln (sf²·μ₀) und λᵀNᵀNλ = 1</translation>
    </message>
    <message>
        <source>μ₀ = %1, sf = %2, grasp cone sf²μ₀ = %3</source>
        <translation>μ₀ = %1, sf = %2, Greifkegel sf²μ₀ = %3</translation>
    </message>
    <message>
        <source>λ = %1</source>
        <translation>λ = %1</translation>
    </message>
    <message>
        <source>objective (eq 8) = %1</source>
        <translation>Zielfunktion (Gl. 8) = %1</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1</source>
        <translation>größter kleinster Greifkegel-Abstand = %1</translation>
    </message>
    <message>
        <source>3. Manipulation force</source>
        <translation>3. Manipulationskraft</translation>
    </message>
    <message>
        <source>eqs 12, 13</source>
        <translation>Gl. 12, 13</translation>
    </message>
    <message>
        <source>Fm = Wᵀ(WWᵀ)⁻¹ Fe, equivalently fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</source>
        <translation>Fm = Wᵀ(WWᵀ)⁻¹ Fe, gleichwertig fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</translation>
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
        <translation>4. Objektverschiebung aus den Fingerspitzen</translation>
    </message>
    <message>
        <source>b = tan(φ/2) s from x2 − x1 = b × (x2 + x1); φ = 2 atan|b|; d = s·(p2−p1); S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</source>
        <translation>b = tan(φ/2) s aus x2 − x1 = b × (x2 + x1); φ = 2 atan|b|; d = s·(p2−p1); S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</translation>
    </message>
    <message>
        <source>case: %1</source>
        <translation>Fall: %1</translation>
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
        <translation>keine</translation>
    </message>
    <message>
        <source>d = %1 mm</source>
        <translation>d = %1 mm</translation>
    </message>
    <message>
        <source>rigidity residual = %1 mm</source>
        <translation>Starrheitsresiduum = %1 mm</translation>
    </message>
    <message>
        <source>5. Current grasping force and normals</source>
        <translation>5. Aktuelle Greifkraft und Normalen</translation>
    </message>
    <message>
        <source>eqs 36, 38</source>
        <translation>Gl. 36, 38</translation>
    </message>
    <message>
        <source>Fg = N(tips now) λ,  nⱼ = R nⱼ,initial</source>
        <translation>Fg = N(Spitzen jetzt) λ,  nⱼ = R nⱼ,anfänglich</translation>
    </message>
    <message>
        <source>6. Per-finger bounds on k</source>
        <translation>6. Schranken für k je Finger</translation>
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
        <translation>kritischer Finger: %1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>kein Finger ist kritisch</translation>
    </message>
    <message>
        <source>feasible</source>
        <translation>zulässig</translation>
    </message>
    <message>
        <source>not feasible</source>
        <translation>nicht zulässig</translation>
    </message>
    <message>
        <source>7. Optimal squeeze and final forces</source>
        <translation>7. Optimale Klemmkraft und Endkräfte</translation>
    </message>
    <message>
        <source>eqs 37, 41</source>
        <translation>Gl. 37, 41</translation>
    </message>
    <message>
        <source>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</source>
        <translation>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</translation>
    </message>
    <message>
        <source>eqs 7–11</source>
        <translation>Gl. 7–11</translation>
    </message>
    <message>
        <source>eqs 25–35</source>
        <translation>Gl. 25–35</translation>
    </message>
    <message>
        <source>eqs 37, 39–41</source>
        <translation>Gl. 37, 39–41</translation>
    </message>
    <message>
        <source>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</source>
        <translation>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</translation>
    </message>
    <message>
        <source>a%1: none</source>
        <translation>a%1: keine</translation>
    </message>
    <message>
        <source>no feasible initial grasp: no internal force lies inside all three grasp cones (worst at finger %1)</source>
        <translation>kein zulässiger Anfangsgriff: keine innere Kraft liegt in allen drei Greifkegeln (am schlechtesten bei Finger %1)</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1 (not positive)</source>
        <translation>größter kleinster Greifkegel-Abstand = %1 (nicht positiv)</translation>
    </message>
    <message>
        <source>finger %1: ff = %2 N, J =
%3</source>
        <extracomment>%1 a finger (1..3); %2 its final force ff (N); %3 its tip centre&apos;s Jacobian</extracomment>
        <translation>Finger %1: ff = %2 N, J =
%3</translation>
    </message>
    <message>
        <source>finger %1 is out of reach (%2 mm short): J is at its nearest reach</source>
        <extracomment>%1 a finger, %2 how far its tip stays from the contact, mm</extracomment>
        <translation>Finger %1 ist außer Reichweite (%2 mm zu kurz): J gilt an seiner nächsten erreichbaren Stelle</translation>
    </message>
    <message>
        <source>%1 of %2 %3 (%4 %)</source>
        <translation>%1 von %2 %3 (%4 %)</translation>
    </message>
    <message>
        <source>: over its limit</source>
        <translation>: über seiner Grenze</translation>
    </message>
    <message>
        <source>8. Joint torques</source>
        <translation>8. Gelenkmomente</translation>
    </message>
    <message>
        <source>virtual work</source>
        <translation>virtuelle Arbeit</translation>
    </message>
    <message>
        <source>τ = Jᵀ ff: τ · dq = ff · (J dq) for every small motion dq of the joints</source>
        <extracomment>tau: the joints&apos; torques, J: a fingertip&apos;s Jacobian, ff: its final force</extracomment>
        <translation>τ = Jᵀ ff: τ · dq = ff · (J dq) für jede kleine Bewegung dq der Gelenke</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Loading %1…</source>
        <translation>Lade %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>loading %1 was cancelled</source>
        <translation>das Laden von %1 wurde abgebrochen</translation>
    </message>
    <message>
        <source>(%1; %2; %3)</source>
        <extracomment>a 3-vector as shown in the panels; %1, %2, %3 are the x, y, z components</extracomment>
        <translation>(%1; %2; %3)</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>kann %1 nicht schreiben: %2</translation>
    </message>
    <message>
        <source>the image is empty</source>
        <translation>das Bild ist leer</translation>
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
        <translation>GWS-Volumen</translation>
    </message>
    <message>
        <source>σ min</source>
        <comment>smallest singular value of the grasp matrix</comment>
        <translation>σ min</translation>
    </message>
    <message>
        <source>Isotropy</source>
        <translation>Isotropie</translation>
    </message>
    <message>
        <source>k* / weight</source>
        <comment>the paper&apos;s squeeze per unit weight</comment>
        <translation>k* / Gewicht</translation>
    </message>
    <message>
        <source>Largest force / weight</source>
        <comment>largest final fingertip force per unit weight</comment>
        <translation>Größte Kraft / Gewicht</translation>
    </message>
    <message>
        <source>Holding margin</source>
        <comment>factor by which the weight may grow and still be held</comment>
        <translation>Haltereserve</translation>
    </message>
    <message>
        <source>Smaller is better.</source>
        <translation>Kleiner ist besser.</translation>
    </message>
    <message>
        <source>Larger is better.</source>
        <translation>Größer ist besser.</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Autosave</name>
    <message>
        <source>cannot create the recovery folder %1</source>
        <translation>kann den Wiederherstellungsordner %1 nicht anlegen</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>kann %1 nicht lesen</translation>
    </message>
    <message>
        <source>%1: expected a trigrasp.recovery/1 object with a 16-number pose</source>
        <translation>%1: erwartet wurde ein trigrasp.recovery/1-Objekt mit einer Pose aus 16 Zahlen</translation>
    </message>
    <message>
        <source>another TriGrasp window keeps its recovery in %1</source>
        <translation>ein anderes TriGrasp-Fenster führt seine Wiederherstellung in %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::EditController</name>
    <message>
        <source>Place contact %1</source>
        <translation>Kontakt %1 setzen</translation>
    </message>
    <message>
        <source>Clear contacts</source>
        <translation>Kontakte entfernen</translation>
    </message>
    <message>
        <source>Reset object pose</source>
        <translation>Objektpose zurücksetzen</translation>
    </message>
    <message>
        <source>Move object</source>
        <translation>Objekt verschieben</translation>
    </message>
    <message>
        <source>Rotate object</source>
        <translation>Objekt drehen</translation>
    </message>
    <message>
        <source>%1 was not applied: %2</source>
        <translation>%1 wurde nicht übernommen: %2</translation>
    </message>
    <message>
        <source>Move hand</source>
        <translation>Hand verschieben</translation>
    </message>
    <message>
        <source>Turn hand</source>
        <translation>Hand drehen</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::FileController</name>
    <message>
        <source>units: %1, guessed from the size (%2 units across)</source>
        <extracomment>%1 a unit (mm, cm, m), %2 the object&apos;s largest side in the file&apos;s own units</extracomment>
        <translation>Einheit: %1, aus der Größe geschätzt (%2 Einheiten breit)</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Language</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::MainWindow</name>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <extracomment>%1 names the edit to undo (&quot;Move the object&quot;); it may be empty</extracomment>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <extracomment>%1 names the edit to redo; it may be empty</extracomment>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Clear Contacts</source>
        <translation>Kontakte &amp;entfernen</translation>
    </message>
    <message>
        <source>Reset Object &amp;Pose</source>
        <translation>Objektpose &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Auto&amp;save Interval…</source>
        <translation>&amp;Intervall der automatischen Sicherung…</translation>
    </message>
    <message>
        <source>Autosave</source>
        <extracomment>seconds between two autosaves; 0 turns autosave off</extracomment>
        <translation>Automatische Sicherung</translation>
    </message>
    <message>
        <source>Seconds between autosaves (0: off):</source>
        <translation>Sekunden zwischen automatischen Sicherungen (0: aus):</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Frame All</source>
        <translation>&amp;Alles einpassen</translation>
    </message>
    <message>
        <source>F&amp;ull Screen</source>
        <translation>&amp;Vollbild</translation>
    </message>
    <message>
        <source>&amp;Projector Mode</source>
        <translation>&amp;Projektormodus</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Interaction</source>
        <translation>Interaktion</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Move Object</source>
        <translation>Objekt verschieben</translation>
    </message>
    <message>
        <source>Rotate Object</source>
        <translation>Objekt drehen</translation>
    </message>
    <message>
        <source>Place Contacts</source>
        <translation>Kontakte setzen</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open a Scene or a Mesh</source>
        <translation>Szene oder Netz öffnen</translation>
    </message>
    <message>
        <source>E&amp;xamples</source>
        <translation>Beis&amp;piele</translation>
    </message>
    <message>
        <source>No example scenes found</source>
        <translation>Keine Beispielszenen gefunden</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>&amp;Forces as CSV…</source>
        <translation>&amp;Kräfte als CSV…</translation>
    </message>
    <message>
        <source>Export Forces</source>
        <translation>Kräfte exportieren</translation>
    </message>
    <message>
        <source>&amp;History as CSV…</source>
        <translation>&amp;Verlauf als CSV…</translation>
    </message>
    <message>
        <source>Export History</source>
        <translation>Verlauf exportieren</translation>
    </message>
    <message>
        <source>&amp;Plots as PNG…</source>
        <translation>&amp;Diagramme als PNG…</translation>
    </message>
    <message>
        <source>Export Plots</source>
        <translation>Diagramme exportieren</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>&amp;Report…</source>
        <translation>&amp;Bericht…</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Speichern nicht möglich</translation>
    </message>
    <message>
        <source>Save Scene</source>
        <translation>Szene speichern</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json)</source>
        <translation>TriGrasp-Szenen (*.trigrasp.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The grasp has unsaved changes. Save them?</source>
        <translation>Der Griff hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>TriGrasp did not exit cleanly. Recover the unsaved work%1?</source>
        <translation>TriGrasp wurde nicht ordnungsgemäß beendet. Die ungespeicherte Arbeit%1 wiederherstellen?</translation>
    </message>
    <message>
        <source> on %1</source>
        <translation> an %1</translation>
    </message>
    <message>
        <source>Recovery failed</source>
        <translation>Wiederherstellung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Comparisons</source>
        <translation>Vergleiche</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>Matrices</source>
        <translation>Matrizen</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Classroom</source>
        <translation>Unterricht</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>Hand</translation>
    </message>
    <message>
        <source>OpenGL</source>
        <translation>OpenGL</translation>
    </message>
    <message>
        <source>The 3D view cannot start: %1</source>
        <translation>Die 3D-Ansicht kann nicht starten: %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>%1[*] — TriGrasp</source>
        <translation>%1[*] — TriGrasp</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Öffnen nicht möglich</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>%1 konnte nicht geöffnet werden:
%2</translation>
    </message>
    <message>
        <source>No surface under the cursor</source>
        <translation>Keine Oberfläche unter dem Mauszeiger</translation>
    </message>
    <message>
        <source>k = %1 N, feasible</source>
        <translation>k = %1 N, zulässig</translation>
    </message>
    <message>
        <source>k = %1 N, not feasible: %2</source>
        <translation>k = %1 N, nicht zulässig: %2</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <source>Place contacts automatically</source>
        <translation>Kontakte automatisch platzieren</translation>
    </message>
    <message>
        <source>Automatic placement failed: %1</source>
        <translation>Automatische Platzierung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Place Contacts &amp;Automatically</source>
        <translation>Kontakte &amp;automatisch platzieren</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About TriGrasp</source>
        <translation>&amp;Über TriGrasp</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>About TriGrasp</source>
        <translation>Über TriGrasp</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;Fingertip forces of three-fingered robot grasps: the grasp matrix and its internal forces, the manipulation force, the object&apos;s displacement, and the smallest squeeze that keeps every fingertip force inside its friction cone.&lt;/p&gt;&lt;p&gt;Method: Y. C. Park and G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;Built with Qt %2, Eigen, NLopt, assimp and Bullet.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;Fingerspitzenkräfte dreifingriger Robotergriffe: die Griffmatrix und ihre inneren Kräfte, die Manipulationskraft, die Verschiebung des Objekts und die kleinste Klemmkraft, die jede Fingerspitzenkraft in ihrem Reibkegel hält.&lt;/p&gt;&lt;p&gt;Verfahren: Y. C. Park und G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;Erstellt mit Qt %2, Eigen, NLopt, assimp und Bullet.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json);;Meshes (%1);;All files (*)</source>
        <translation>TriGrasp-Szenen (*.trigrasp.json);;Netze (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Opened %1: %2</source>
        <extracomment>%1 a file name, %2 what was noticed while opening it</extracomment>
        <translation>%1 geöffnet: %2</translation>
    </message>
    <message>
        <source>Opened with warnings</source>
        <translation>Mit Warnungen geöffnet</translation>
    </message>
    <message>
        <source>%1 was opened, with these warnings:</source>
        <translation>%1 wurde geöffnet, mit diesen Warnungen:</translation>
    </message>
    <message>
        <source>Undo</source>
        <extracomment>the Undo tool bar button; its tooltip names the edit</extracomment>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <extracomment>the Redo tool bar button; its tooltip names the edit</extracomment>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Legend Explanations</source>
        <translation>&amp;Legendenerklärungen</translation>
    </message>
    <message>
        <source>Move Hand</source>
        <extracomment>drag the scene&apos;s hand by its base (Shift: turn it)</extracomment>
        <translation>Hand verschieben</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Gelenke</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualität</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::QualityTools</name>
    <message>
        <source>Quality &amp;Map</source>
        <translation>Qualitäts&amp;karte</translation>
    </message>
    <message>
        <source>Colour the surface by the measure the dragged contact would give there</source>
        <translation>Die Oberfläche nach dem Maß färben, das der gezogene Kontakt dort ergäbe</translation>
    </message>
    <message>
        <source>Quality Map Mea&amp;sure</source>
        <translation>&amp;Maß der Qualitätskarte</translation>
    </message>
    <message>
        <source>%1 (slow)</source>
        <translation>%1 (langsam)</translation>
    </message>
    <message>
        <source>Apply found grasp</source>
        <translation>Gefundenen Griff anwenden</translation>
    </message>
    <message>
        <source>&amp;Find Grasps…</source>
        <translation>Griffe &amp;suchen…</translation>
    </message>
    <message>
        <source>Search the surface for the best grasps by a quality measure and apply one</source>
        <translation>Die Oberfläche nach den besten Griffen gemäß einem Qualitätsmaß durchsuchen und einen anwenden</translation>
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
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>Liste leeren</translation>
    </message>
</context>
<context>
    <name>trigrasp::grasp</name>
    <message>
        <source>%1: expected finite numbers, got %2</source>
        <translation>%1: endliche Zahlen erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>%1: expected a non-zero vector, got %2</source>
        <translation>%1: Vektor ungleich null erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>%1: expected points whose distances a double can hold, got points too far apart (their squared distances overflow)</source>
        <translation>%1: Punkte erwartet, deren Abstände ein double darstellen kann, erhalten: Punkte, die zu weit auseinanderliegen (ihre quadrierten Abstände laufen über)</translation>
    </message>
    <message>
        <source>%1: expected three non-collinear, distinct points, got collinear or coincident ones (2*area/longest_edge^2 = %2, needs &gt; %3)</source>
        <extracomment>%2 and %3 are numbers; 2*area/longest_edge^2 is a formula, keep it as it is.</extracomment>
        <translation>%1: drei verschiedene Punkte erwartet, die nicht auf einer Geraden liegen, erhalten: Punkte auf einer Geraden oder zusammenfallende Punkte (2*area/longest_edge^2 = %2, benötigt &gt; %3)</translation>
    </message>
    <message>
        <source>%1: expected points between %2 and %3 m apart, got a longest distance of %4 m</source>
        <translation>%1: Punkte mit Abständen zwischen %2 und %3 m erwartet, erhalten: größter Abstand %4 m</translation>
    </message>
    <message>
        <source>%1: expected a finite number &gt; 0, got %2</source>
        <translation>%1: endliche Zahl &gt; 0 erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>%1: expected a number in (0, 1), got %2</source>
        <translation>%1: Zahl in (0, 1) erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>%1: expected a finite force &gt; 0 N, got %2</source>
        <translation>%1: endliche Kraft &gt; 0 N erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>no internal force lies inside all three grasp cones (sf^2*mu0 = %1)</source>
        <extracomment>The grasp cones are the friction cones narrowed twice by the safety factor sf (sf^2*mu0 is a formula).</extracomment>
        <translation>keine innere Kraft liegt in allen drei Greifkegeln (sf^2*mu0 = %1)</translation>
    </message>
    <message>
        <source>%1: expected finite numbers</source>
        <translation>%1: endliche Zahlen erwartet</translation>
    </message>
    <message>
        <source>%1: expected a non-zero internal force, got all zeros</source>
        <translation>%1: innere Kraft ungleich null erwartet, erhalten: lauter Nullen</translation>
    </message>
    <message>
        <source>%1: expected an internal force (W Fg = 0), got net force %2 N and net moment %3 N m</source>
        <extracomment>W Fg = 0 is a formula (the grasp matrix times the grasping force); N m is newton metres.</extracomment>
        <translation>%1: innere Kraft (W Fg = 0) erwartet, erhalten: resultierende Kraft %2 N und resultierendes Moment %3 N m</translation>
    </message>
    <message>
        <source>%1: expected a force strictly inside the safety cone (sf*mu0 = %2) of contact %3, got margin %4 N</source>
        <translation>%1: Kraft echt innerhalb des Sicherheitskegels (sf*mu0 = %2) von Kontakt %3 erwartet, erhalten: Abstand %4 N</translation>
    </message>
    <message>
        <source>the fingertips slip: their distances changed by %1 mm</source>
        <extracomment>The fingertips no longer move rigidly with the object; %1 is the largest change of a distance between two of them.</extracomment>
        <translation>die Fingerspitzen rutschen: ihre Abstände änderten sich um %1 mm</translation>
    </message>
    <message>
        <source>no finite k: the input is not finite</source>
        <translation>kein endliches k: die Eingabe ist nicht endlich</translation>
    </message>
    <message>
        <source>no finite k at finger %1: no squeeze puts its force in the safety cone</source>
        <extracomment>k is the squeeze (the internal force&apos;s scale); the safety cone is the friction cone narrowed by the safety factor.</extracomment>
        <translation>kein endliches k an Finger %1: keine Klemmkraft bringt seine Kraft in den Sicherheitskegel</translation>
    </message>
    <message>
        <source>the fingertips lie on one line (collinear or coincident): no force can hold the object</source>
        <translation>die Fingerspitzen liegen auf einer Geraden (kollinear oder zusammenfallend): keine Kraft kann das Objekt halten</translation>
    </message>
    <message>
        <source>the forces or distances are too large or too small to compute with: the squares and products of this step&apos;s forces and lengths leave the double range (forces above about 1e150 N, or lengths outside about 1e-75 to 1e75 m)</source>
        <extracomment>&apos;double range&apos;: the range of the computer&apos;s double-precision numbers.</extracomment>
        <translation>die Kräfte oder Abstände sind zu groß oder zu klein, um damit zu rechnen: die Quadrate und Produkte der Kräfte und Längen dieses Schritts verlassen den Double-Bereich (Kräfte über etwa 1e150 N oder Längen außerhalb von etwa 1e-75 bis 1e75 m)</translation>
    </message>
    <message>
        <source>finger %1 needs %2 N, its limit is %3 N</source>
        <translation>Finger %1 braucht %2 N, seine Grenze ist %3 N</translation>
    </message>
    <message>
        <source>%1; finger %2: its cone axis leaves the contact plane by %3 degrees, more than the cone half-angle of %4 degrees, and internal forces lie in that plane</source>
        <translation>%1; Finger %2: seine Kegelachse weicht um %3 Grad von der Kontaktebene ab, mehr als der halbe Öffnungswinkel des Kegels von %4 Grad, und innere Kräfte liegen in dieser Ebene</translation>
    </message>
    <message>
        <source>%1; finger %2 fails worst (best margin %3 per unit normal force): every cone axis is within its half-angle (%4 degrees) of the contact plane (at most %5 degrees out of it), but no squeeze along the lines between the contacts points into all three cones at once</source>
        <translation>%1; Finger %2 schneidet am schlechtesten ab (bester Abstand %3 je Einheit Normalkraft): jede Kegelachse liegt innerhalb ihres halben Öffnungswinkels (%4 Grad) zur Kontaktebene (höchstens %5 Grad außerhalb), aber keine Klemmkraft entlang der Verbindungslinien der Kontakte zeigt gleichzeitig in alle drei Kegel</translation>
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
        <translation>ein Array</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>expected a non-empty string, got %1</source>
        <translation>nicht leere Zeichenkette erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a number of at least 0, got %1</source>
        <translation>Zahl von mindestens 0 erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>positive Zahl erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a whole number from %1 to %2, got %3</source>
        <translation>ganze Zahl von %1 bis %2 erwartet, erhalten: %3</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>Objekt erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected 1 or -1, got %1</source>
        <translation>1 oder -1 erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>%1: not valid JSON at character %2: %3</source>
        <translation>%1: kein gültiges JSON bei Zeichen %2: %3</translation>
    </message>
    <message>
        <source>expected &quot;trigrasp.hand/1&quot;, got %1</source>
        <translation>„trigrasp.hand/1“ erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected an array of 3 fingers, got %1</source>
        <translation>Array mit 3 Fingern erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>the ID %1 is another joint&apos;s too</source>
        <translation>die ID %1 gehört auch einem anderen Gelenk</translation>
    </message>
    <message>
        <source>%1: servos.%2: not a moving joint of %3</source>
        <translation>%1: servos.%2: kein bewegliches Gelenk von %3</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos; is neither revolute, continuous, prismatic nor fixed (floating and planar joints are not supported)</source>
        <translation>%1: Gelenk „%2“ ist weder revolute, continuous, prismatic noch fixed (floating- und planar-Gelenke werden nicht unterstützt)</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its origin is not finite</source>
        <translation>%1: Gelenk „%2“: sein Ursprung ist nicht endlich</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected an axis of nonzero length, got %3</source>
        <translation>%1: Gelenk „%2“: Achse mit Länge ungleich null erwartet, erhalten: %3</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected finite limits, got lower %3 and upper %4</source>
        <translation>%1: Gelenk „%2“: endliche Grenzen erwartet, erhalten: untere %3 und obere %4</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its lower limit %3 is above its upper limit %4</source>
        <translation>%1: Gelenk „%2“: die untere Grenze %3 liegt über der oberen Grenze %4</translation>
    </message>
    <message>
        <source>%1: torque_limits names &apos;%2&apos;, which is not a moving joint of the URDF</source>
        <translation>%1: torque_limits nennt „%2“, das kein bewegliches Gelenk der URDF ist</translation>
    </message>
    <message>
        <source>%1: link &apos;%2&apos; names the mesh &apos;%3&apos;, which is not a file (looked for %4)</source>
        <translation>%1: Glied „%2“ nennt das Netz „%3“, das keine Datei ist (gesucht: %4)</translation>
    </message>
    <message>
        <source>%1: finger %2: expected a radius of at least 0 m, got %3</source>
        <translation>%1: Finger %2: Radius von mindestens 0 m erwartet, erhalten: %3</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is not a link of the URDF</source>
        <translation>%1: Finger %2: das Spitzenglied „%3“ ist kein Glied der URDF</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is the root link, not below it</source>
        <translation>%1: Finger %2: das Spitzenglied „%3“ ist das Wurzelglied, nicht darunter</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is finger %4&apos;s too</source>
        <translation>%1: Finger %2: das Spitzenglied „%3“ ist auch das von Finger %4</translation>
    </message>
    <message>
        <source>%1: finger %2: more than %3 moving joints between the root and &apos;%4&apos;</source>
        <translation>%1: Finger %2: mehr als %3 bewegliche Gelenke zwischen der Wurzel und „%4“</translation>
    </message>
    <message>
        <source>%1: the URDF does not parse: %2</source>
        <translation>%1: die URDF lässt sich nicht lesen: %2</translation>
    </message>
    <message>
        <source>%1: cannot open the file</source>
        <translation>%1: die Datei lässt sich nicht öffnen</translation>
    </message>
    <message>
        <source>%1: cannot read the file</source>
        <translation>%1: die Datei lässt sich nicht lesen</translation>
    </message>
    <message>
        <source>%1: %2.model: expected one of %3, got &quot;%4&quot;</source>
        <translation>%1: %2.model: erwartet eines von %3, erhalten &quot;%4&quot;</translation>
    </message>
    <message>
        <source>%1: %2.current_unit_ma: an %3 has no current control, so no current unit</source>
        <translation>%1: %2.current_unit_ma: ein %3 hat keine Stromregelung und damit keine Stromeinheit</translation>
    </message>
    <message>
        <source>%1: servos: the joint %2 of finger %3 has no servo; the DYNAMIXEL backend drives every joint of every finger</source>
        <translation>%1: servos: das Gelenk %2 von Finger %3 hat keinen Servo; das DYNAMIXEL-Backend treibt jedes Gelenk jedes Fingers an</translation>
    </message>
    <message>
        <source>%1: operating_mode: expected 5 (current-based position) or 3 (position), got %2</source>
        <translation>%1: operating_mode: erwartet 5 (stromgestützte Position) oder 3 (Position), erhalten %2</translation>
    </message>
    <message>
        <source>%1: finger %2: the links above the tip link &apos;%3&apos; form a loop</source>
        <translation>%1: Finger %2: die Glieder über dem Spitzenglied „%3“ bilden eine Schleife</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CommandSource</name>
    <message>
        <source>no feasible force solution</source>
        <translation>keine zulässige Kraftlösung</translation>
    </message>
    <message>
        <source>finger %1 would need %2 N, above its limit of %3 N</source>
        <extracomment>The force (in newtons) a finger would have to apply exceeds the hand&apos;s limit for it.</extracomment>
        <translation>Finger %1 bräuchte %2 N, mehr als seine Grenze von %3 N</translation>
    </message>
    <message>
        <source>the force solution is not finite</source>
        <translation>die Kraftlösung ist nicht endlich</translation>
    </message>
    <message>
        <source>waiting for the fingertips to settle</source>
        <extracomment>After the approach the fingers get no force until no fingertip moves any more.</extracomment>
        <translation>warte, bis die Fingerspitzen zur Ruhe kommen</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CsvFile</name>
    <message>
        <source>cannot write the log %1: %2</source>
        <translation>kann das Protokoll %1 nicht schreiben: %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlBackend</name>
    <message>
        <source>%1: servos: missing; the DYNAMIXEL backend needs a servo for every finger joint (docs/dynamixel.md)</source>
        <translation>%1: servos: fehlt; das DYNAMIXEL-Backend braucht für jedes Fingergelenk einen Servo (docs/dynamixel.md)</translation>
    </message>
    <message>
        <source>%1: palm down above the contacts, at no height from 1 to 30 cm do the fingers reach all three</source>
        <translation>%1: mit der Handfläche nach unten über den Kontakten erreichen die Finger in keiner Höhe von 1 bis 30 cm alle drei</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlPort</name>
    <message>
        <source>baud rate %1: expected %2 to %3 for a DYNAMIXEL bus</source>
        <translation>Baudrate %1: für einen DYNAMIXEL-Bus erwartet %2 bis %3</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlSession</name>
    <message>
        <source>the port went away: %1</source>
        <translation>der Anschluss ist verschwunden: %1</translation>
    </message>
    <message>
        <source>an unknown servo</source>
        <translation>ein unbekannter Servo</translation>
    </message>
    <message>
        <source>servo %1 (joint %2)</source>
        <extracomment>A servo on the DYNAMIXEL bus: its ID and the hand file&apos;s joint it drives.</extracomment>
        <translation>Servo %1 (Gelenk %2)</translation>
    </message>
    <message>
        <source>the hand file names %1 servos: expected 1 to %2</source>
        <translation>die Handdatei nennt %1 Servos: erwartet 1 bis %2</translation>
    </message>
    <message>
        <source>%1 is an %2, which has no current control: current-based position control (operating mode 5) needs XM430 servos; set operating_mode 3</source>
        <translation>%1 ist ein %2 ohne Stromregelung: stromgestützte Positionsregelung (Betriebsart 5) braucht XM430-Servos; setzen Sie operating_mode 3</translation>
    </message>
    <message>
        <source>%1 does not answer a PING</source>
        <translation>%1 antwortet nicht auf PING</translation>
    </message>
    <message>
        <source>%1 answers a PING but not the setup</source>
        <translation>%1 antwortet auf PING, aber nicht bei der Einrichtung</translation>
    </message>
    <message>
        <source>%1 refused a setup step: %2</source>
        <translation>%1 hat einen Einrichtungsschritt abgelehnt: %2</translation>
    </message>
    <message>
        <source>%1 is model %2 (%3), the hand file says %4 (%5)</source>
        <translation>%1 ist Modell %2 (%3), die Handdatei sagt %4 (%5)</translation>
    </message>
    <message>
        <source>%1 reports a hardware error; power it off and on, or reboot it</source>
        <translation>%1 meldet einen Hardwarefehler; schalten Sie ihn aus und wieder ein oder starten Sie ihn neu</translation>
    </message>
    <message numerus="yes">
        <source>%n servo(s) ready: torque on, bus watchdog %1 ms</source>
        <translation>
            <numerusform>%n Servo bereit: Drehmoment an, Bus-Watchdog %1 ms</numerusform>
            <numerusform>%n Servos bereit: Drehmoment an, Bus-Watchdog %1 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>E-stop: goal current 0 and torque off for every servo</source>
        <translation>Not-Aus: Sollstrom 0 und Drehmoment aus für jeden Servo</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <source>connecting to the servos</source>
        <translation>Verbindung zu den Servos</translation>
    </message>
    <message>
        <source>approaching</source>
        <translation>Annäherung</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>Beruhigung</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>Übertragung</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>Halten</translation>
    </message>
    <message>
        <source>reconnecting to the servos</source>
        <translation>erneute Verbindung zu den Servos</translation>
    </message>
    <message>
        <source>stopped (E-stop)</source>
        <translation>angehalten (Not-Aus)</translation>
    </message>
    <message>
        <source>%1 missed %2 frames in a row</source>
        <translation>%1 hat %2 Takte in Folge ausgelassen</translation>
    </message>
    <message>
        <source>no complete frame for %1 ms</source>
        <translation>seit %1 ms kein vollständiger Takt</translation>
    </message>
    <message>
        <source>finger %1 cannot reach its target: goals held</source>
        <translation>Finger %1 erreicht sein Ziel nicht: Sollwerte gehalten</translation>
    </message>
    <message>
        <source>%1 would need %2 A, above its limit of %3 A: positions only</source>
        <translation>%1 bräuchte %2 A, über seiner Grenze von %3 A: nur Positionen</translation>
    </message>
    <message>
        <source>the fingers did not reach the grasp and come to rest within %1 s</source>
        <translation>die Finger haben den Griff nicht innerhalb von %1 s erreicht und sind nicht zur Ruhe gekommen</translation>
    </message>
    <message>
        <source>bit %1</source>
        <translation>Bit %1</translation>
    </message>
    <message>
        <source>the alert bit, with no Hardware Error Status bit set</source>
        <translation>das Alarmbit, ohne gesetztes Bit in Hardware Error Status</translation>
    </message>
    <message>
        <source>%1: hardware error (%2): force commands stopped</source>
        <extracomment>%1 names the servo and its joint; %2 the e-manual&apos;s names of its hardware errors.</extracomment>
        <translation>%1: Hardwarefehler (%2): Kraftbefehle gestoppt</translation>
    </message>
    <message>
        <source>%1: goals stopped, connecting again</source>
        <translation>%1: Sollwerte gestoppt, neue Verbindung</translation>
    </message>
    <message>
        <source>holding: the servos are back; press Stream to approach and command forces again</source>
        <translation>halten: die Servos sind zurück; „Senden“ drücken, um wieder anzufahren und Kräfte zu senden</translation>
    </message>
    <message>
        <source>holding: press Stream to approach and command forces</source>
        <translation>halten: „Senden“ drücken, um anzufahren und Kräfte zu senden</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::LinkThread</name>
    <message>
        <source>the link runs on its own thread at real-time priority (SCHED_FIFO %1)</source>
        <translation>die Verbindung läuft in einem eigenen Thread mit Echtzeitpriorität (SCHED_FIFO %1)</translation>
    </message>
    <message>
        <source>the link runs on its own thread at nice %1 (no real-time priority: %2)</source>
        <extracomment>nice: the Linux scheduling weight; lower is more CPU time.</extracomment>
        <translation>die Verbindung läuft in einem eigenen Thread mit nice %1 (keine Echtzeitpriorität: %2)</translation>
    </message>
    <message>
        <source>the link runs on its own thread at normal priority: the system allows no higher one (%1)</source>
        <translation>die Verbindung läuft in einem eigenen Thread mit normaler Priorität: das System erlaubt keine höhere (%1)</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::SerialLink</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>kann %1 nicht öffnen: %2</translation>
    </message>
    <message>
        <source>cannot open %1 (as %2): %3</source>
        <extracomment>%1 the port as given, %2 the path opened for it.</extracomment>
        <translation>%1 kann nicht geöffnet werden (als %2): %3</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::Session</name>
    <message>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbinde</translation>
    </message>
    <message>
        <source>approaching</source>
        <extracomment>Fingers moving to the planned grasp before any force is commanded.</extracomment>
        <translation>Annäherung</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>sendet</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>hält</translation>
    </message>
    <message>
        <source>emergency stopped</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>verbinde erneut</translation>
    </message>
    <message>
        <source>waiting for the port</source>
        <translation>warte auf den Port</translation>
    </message>
    <message>
        <source>rate must be a positive number of commands per second, got %1</source>
        <translation>die Rate muss eine positive Zahl von Befehlen pro Sekunde sein, erhalten: %1</translation>
    </message>
    <message>
        <source>rate lowered from %1 Hz to %2 Hz: at %3 baud one direction carries at most %2 frames of 84 bytes per second (10 bits per byte)</source>
        <extracomment>Frames of the hand link; &quot;baud&quot; is the serial line speed in bits per second.</extracomment>
        <translation>Rate von %1 Hz auf %2 Hz gesenkt: bei %3 Baud trägt eine Richtung höchstens %2 Rahmen zu 84 Byte pro Sekunde (10 Bit pro Byte)</translation>
    </message>
    <message>
        <source>emergency stop: the port is not open, no ESTOP could be sent</source>
        <translation>Not-Halt: der Port ist nicht offen, es konnte kein ESTOP gesendet werden</translation>
    </message>
    <message>
        <source>emergency stop sent: the hand relaxes and stays relaxed until the next HELLO</source>
        <translation>Not-Halt gesendet: die Hand entspannt sich und bleibt bis zum nächsten HELLO entspannt</translation>
    </message>
    <message>
        <source>lost the port %1 (%2): stopped commanding; reopening it every %3 ms</source>
        <translation>Port %1 verloren (%2): keine Befehle mehr; er wird alle %3 ms neu geöffnet</translation>
    </message>
    <message>
        <source>the hand acknowledged the emergency stop</source>
        <translation>die Hand hat den Not-Halt bestätigt</translation>
    </message>
    <message>
        <source>the hand reports error %1: %2</source>
        <translation>die Hand meldet Fehler %1: %2</translation>
    </message>
    <message>
        <source>the hand speaks protocol version %1, expected %2</source>
        <translation>die Hand spricht Protokollversion %1, erwartet %2</translation>
    </message>
    <message>
        <source>the hand reports %1 fingers, expected 3</source>
        <translation>die Hand meldet %1 Finger, erwartet 3</translation>
    </message>
    <message>
        <source>the hand reports max_force %1 N for finger %2, expected a positive number</source>
        <extracomment>max_force is the largest force (newtons) a finger may be commanded to apply.</extracomment>
        <translation>die Hand meldet max_force %1 N für Finger %2, erwartet eine positive Zahl</translation>
    </message>
    <message>
        <source>connected to %1 (max force %2, %3, %4 N); %5</source>
        <extracomment>The fingers first move to the planned grasp with zero force.</extracomment>
        <translation>verbunden mit %1 (Maximalkraft %2, %3, %4 N); %5</translation>
    </message>
    <message>
        <source>an unnamed hand</source>
        <translation>eine unbenannte Hand</translation>
    </message>
    <message>
        <source>approaching the grasp at %1 Hz</source>
        <translation>Annäherung an den Griff mit %1 Hz</translation>
    </message>
    <message>
        <source>holding until asked to stream</source>
        <translation>hält, bis Senden angefordert wird</translation>
    </message>
    <message>
        <source>the hand&apos;s watchdog tripped: it got no frame for 100 ms and relaxed</source>
        <translation>der Watchdog der Hand hat ausgelöst: 100 ms lang kam kein Rahmen, sie hat sich entspannt</translation>
    </message>
    <message>
        <source>the hand refused a command above its force limit</source>
        <translation>die Hand hat einen Befehl über ihrer Kraftgrenze abgelehnt</translation>
    </message>
    <message>
        <source>force solution feasible again: commanding forces</source>
        <translation>Kraftlösung wieder zulässig: Kräfte werden befohlen</translation>
    </message>
    <message>
        <source>not sending forces, staying on HEARTBEAT: %1</source>
        <translation>keine Kräfte gesendet, bleibe bei HEARTBEAT: %1</translation>
    </message>
    <message>
        <source>approach failed: after %1 s finger %2 is still %3 mm from its target (tolerance %4 mm); not commanding forces</source>
        <translation>Annäherung fehlgeschlagen: nach %1 s ist Finger %2 noch %3 mm von seinem Ziel entfernt (Toleranz %4 mm); keine Kräfte befohlen</translation>
    </message>
    <message>
        <source>incompatible hand</source>
        <extracomment>The hand answered but speaks another protocol version, has another finger count or bad force limits.</extracomment>
        <translation>inkompatible Hand</translation>
    </message>
    <message>
        <source>not streaming: %1</source>
        <translation>keine Übertragung: %1</translation>
    </message>
    <message>
        <source>TELEMETRY fingertip positions are finite again</source>
        <translation>die Fingerspitzenpositionen der TELEMETRY sind wieder endlich</translation>
    </message>
    <message>
        <source>TELEMETRY finger %1 %2 is %3: expected finite fingertip positions (m); ignoring such frames and sending no forces until they are finite</source>
        <extracomment>%1 finger number, %2 coordinate (x, y or z), %3 NaN, +inf or -inf.</extracomment>
        <translation>TELEMETRY Finger %1 %2 ist %3: endliche Fingerspitzenpositionen (m) erwartet; solche Rahmen werden ignoriert und keine Kräfte gesendet, bis sie endlich sind</translation>
    </message>
    <message>
        <source>approach done: every fingertip within %1 mm of its target</source>
        <translation>Annäherung abgeschlossen: jede Fingerspitze liegt innerhalb %1 mm ihres Ziels</translation>
    </message>
    <message>
        <source>no hand answered: %1 HELLO frames %2 ms apart on %3 got no HELLO_ACK</source>
        <translation>keine Hand antwortet: %1 HELLO-Rahmen im Abstand von %2 ms auf %3 erhielten kein HELLO_ACK</translation>
    </message>
    <message>
        <source>%1; still trying</source>
        <translation>%1; weiterer Versuch</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>Kräfte werden befohlen</translation>
    </message>
    <message>
        <source>the line drains again: commanding resumes (%1 COMMAND frames skipped so far)</source>
        <translation>die Leitung leert sich wieder: Befehle werden fortgesetzt (bisher %1 COMMAND-Rahmen übersprungen)</translation>
    </message>
    <message>
        <source>the line is not draining: the previous frame has not left the host, so COMMAND frames are skipped rather than sent late</source>
        <translation>die Leitung leert sich nicht: der vorige Rahmen hat den Host noch nicht verlassen, daher werden COMMAND-Rahmen übersprungen statt verspätet gesendet</translation>
    </message>
    <message>
        <source>settling</source>
        <extracomment>After the approach: the fingers hold the targets with zero force until they stop moving.</extracomment>
        <translation>kommt zur Ruhe</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms</source>
        <translation>Fingerspitzen nach %1 ms zur Ruhe gekommen</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms: %2</source>
        <translation>Fingerspitzen nach %1 ms zur Ruhe gekommen: %2</translation>
    </message>
    <message>
        <source>approach failed: after %1 s the fingertips have not settled: finger %2 still moved %3 mm between two TELEMETRY frames (settle tolerance %4 mm); not commanding forces</source>
        <extracomment>Settle tolerance: how far a fingertip may move between two TELEMETRY frames and count as at rest.</extracomment>
        <translation>Annäherung fehlgeschlagen: nach %1 s sind die Fingerspitzen nicht zur Ruhe gekommen: Finger %2 bewegte sich zwischen zwei TELEMETRY-Frames noch um %3 mm (Ruhetoleranz %4 mm); es werden keine Kräfte befohlen</translation>
    </message>
    <message>
        <source>held after the lost link: heartbeats only, no force until asked to stream again</source>
        <translation>gehalten nach der verlorenen Verbindung: nur Heartbeats, keine Kraft, bis erneut Senden angefordert wird</translation>
    </message>
    <message>
        <source>the hand relaxed on its own (status 0x%1): re-arming it with HELLO, then holding without forces until asked to stream again</source>
        <translation>die Hand hat sich von selbst entspannt (Status 0x%1): erneutes Scharfschalten mit HELLO, dann Halten ohne Kräfte, bis erneut Senden angefordert wird</translation>
    </message>
    <message>
        <source>the port %1 is back: a HELLO, then holding without forces until asked to stream again</source>
        <extracomment>It may be another hand, or the same one after a power cycle: it gets no force until the user asks.</extracomment>
        <translation>der Port %1 ist wieder da: ein HELLO, dann Halten ohne Kräfte, bis erneut Senden angefordert wird</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding and sent ESTOP; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>seit %1 ms keine TELEMETRY: keine Befehle mehr, ESTOP gesendet; neue Verbindung mit HELLO, dann Halten ohne Kräfte, bis erneut Senden angefordert wird</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>seit %1 ms keine TELEMETRY: keine Befehle mehr; neue Verbindung mit HELLO, dann Halten ohne Kräfte, bis erneut Senden angefordert wird</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TeleopLoop</name>
    <message>
        <source>grasp taken at the measured fingertips (largest offset from the plan: finger %1, %2 mm)</source>
        <extracomment>The grasp is rebuilt where the fingertips came to rest; the offset is the largest distance from the planned fingertip.</extracomment>
        <translation>Griff an den gemessenen Fingerspitzen übernommen (größte Abweichung vom Plan: Finger %1, %2 mm)</translation>
    </message>
    <message>
        <source>the initial grasp is not feasible at the measured fingertips: %1</source>
        <extracomment>The grasp rebuilt where the fingertips came to rest is invalid or has no feasible grasping force; %1 says why.</extracomment>
        <translation>der Anfangsgriff ist an den gemessenen Fingerspitzen nicht zulässig: %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TtyPort</name>
    <message>
        <source>another program has it open (locked)</source>
        <translation>ein anderes Programm hat es geöffnet (gesperrt)</translation>
    </message>
    <message>
        <source>not a serial port or terminal</source>
        <translation>keine serielle Schnittstelle und kein Terminal</translation>
    </message>
    <message>
        <source>the device hung up</source>
        <translation>das Gerät hat die Verbindung getrennt</translation>
    </message>
    <message>
        <source>cannot set it to %1 baud, 8N1: %2</source>
        <translation>kann nicht auf %1 Baud, 8N1 eingestellt werden: %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::json</name>
    <message>
        <source>expected a finite number, got the literal %1</source>
        <translation>endliche Zahl erwartet, erhalten: das Literal %1</translation>
    </message>
    <message>
        <source>expected a JSON number, got %1</source>
        <translation>JSON-Zahl erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1, beyond the largest double</source>
        <translation>endliche Zahl erwartet, erhalten: %1, jenseits des größten Double-Werts</translation>
    </message>
    <message>
        <source>expected a number a double can hold, got %1, nearer to zero than the smallest double</source>
        <translation>Zahl erwartet, die ein Double fassen kann, erhalten: %1, näher an null als der kleinste Double-Wert</translation>
    </message>
    <message>
        <source>expected each key once in an object, got it twice</source>
        <translation>jeden Schlüssel einmal pro Objekt erwartet, erhalten: zweimal</translation>
    </message>
    <message>
        <source>expected valid JSON, got %1 at line %2, column %3</source>
        <translation>gültiges JSON erwartet, erhalten: %1 in Zeile %2, Spalte %3</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <extracomment>A field of a JSON document (&quot;friction.mu0&quot;), then what is wrong with it.</extracomment>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>1 entry</source>
        <translation>1 Eintrag</translation>
    </message>
    <message>
        <source>%1 entries</source>
        <translation>%1 Einträge</translation>
    </message>
    <message>
        <source>an empty array</source>
        <translation>ein leeres Array</translation>
    </message>
    <message>
        <source>an array of %1</source>
        <translation>ein Array (%1)</translation>
    </message>
    <message>
        <source>1 number</source>
        <translation>1 Zahl</translation>
    </message>
    <message>
        <source>%1 numbers</source>
        <translation>%1 Zahlen</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>Zahl erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1</source>
        <translation>endliche Zahl erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>positive Zahl erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>true oder false erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected an array of 3 numbers, got %1</source>
        <translation>Array aus 3 Zahlen erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>Objekt erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation>Array erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected %1 entries, got %2</source>
        <translation>%1 Einträge erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <extracomment>%1 names what the field holds (&quot;an array of 3 contacts&quot;).</extracomment>
        <translation>%1 erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>expected one of the keys %1, got an unknown key</source>
        <extracomment>%1 lists the keys the object may have.</extracomment>
        <translation>einer der Schlüssel %1 erwartet, erhalten: ein unbekannter Schlüssel</translation>
    </message>
    <message>
        <source>3 fingertip positions [x, y, z]</source>
        <translation>3 Fingerspitzenpositionen [x, y, z]</translation>
    </message>
    <message>
        <source>an array of 6 numbers [Fx, Fy, Fz, Mx, My, Mz]</source>
        <translation>ein Array aus 6 Zahlen [Fx, Fy, Fz, Mx, My, Mz]</translation>
    </message>
    <message>
        <source>expected a JSON object, got no text</source>
        <translation>JSON-Objekt erwartet, erhalten: kein Text</translation>
    </message>
    <message>
        <source>expected a JSON object, got %1</source>
        <translation>JSON-Objekt erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <extracomment>A syntax error, then the field where it is.</extracomment>
        <translation>%1 (in %2)</translation>
    </message>
    <message>
        <source>expected a JSON object, got an array</source>
        <translation>JSON-Objekt erwartet, erhalten: ein Array</translation>
    </message>
    <message>
        <source>an array of 3 forces in newtons</source>
        <translation>ein Array aus 3 Kräften in Newton</translation>
    </message>
    <message>
        <source>3 contacts</source>
        <translation>3 Kontakte</translation>
    </message>
    <message>
        <source>3 forces [fx, fy, fz]</source>
        <translation>3 Kräfte [fx, fy, fz]</translation>
    </message>
</context>
<context>
    <name>trigrasp::quality</name>
    <message>
        <source>edges: expected an integer from %1 to %2, got %3</source>
        <translation>Kanten: erwartet eine ganze Zahl von %1 bis %2, erhalten %3</translation>
    </message>
    <message>
        <source>robust samples: expected at least 1, got %1</source>
        <translation>robuste Stichproben: erwartet mindestens 1, erhalten %1</translation>
    </message>
    <message>
        <source>dmu: expected a number from 0 up to mu (%1), not included, got %2</source>
        <translation>dmu: erwartet eine Zahl von 0 bis unter mu (%1), erhalten %2</translation>
    </message>
    <message>
        <source>dpos: expected a finite length &gt;= 0, got %1</source>
        <translation>dpos: erwartet eine endliche Länge &gt;= 0, erhalten %1</translation>
    </message>
    <message>
        <source>surface samples: expected a mesh with a positive finite area and a count &gt;= 0, got area %1 and count %2</source>
        <translation>Oberflächenpunkte: erwartet ein Netz mit positiver endlicher Fläche und eine Anzahl &gt;= 0, erhalten Fläche %1 und Anzahl %2</translation>
    </message>
    <message>
        <source>synthesis: expected at least one grasp to keep, three samples and a keep fraction in [0, 1], got %1 grasps, %2 samples and %3</source>
        <translation>Synthese: erwartet mindestens einen zu behaltenden Griff, drei Stichproben und einen Anteil in [0, 1], erhalten %1 Griffe, %2 Stichproben und %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite non-zero vector, got %3</source>
        <translation>Kontakt %1 %2: erwartet ein endlicher Vektor ungleich null, erhalten %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite vector, got %3</source>
        <translation>Kontakt %1 %2: erwartet ein endlicher Vektor, erhalten %3</translation>
    </message>
    <message>
        <source>%1: expected a positive finite number, got %2</source>
        <translation>%1: erwartet eine positive endliche Zahl, erhalten %2</translation>
    </message>
    <message>
        <source>centre of mass: expected a finite vector, got %1</source>
        <translation>Schwerpunkt: erwartet ein endlicher Vektor, erhalten %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::scene</name>
    <message>
        <source>the mesh is not closed: volume, centre of mass and inertia are those of the surface closed by its origin cones, not of a solid</source>
        <extracomment>The origin cones: the volume is summed over cones from the origin to each triangle.</extracomment>
        <translation>das Netz ist nicht geschlossen: Volumen, Schwerpunkt und Trägheit sind die der durch seine Kegel zum Ursprung geschlossenen Oberfläche, nicht die eines Festkörpers</translation>
    </message>
    <message>
        <source>the mesh encloses no volume: no centre of mass or inertia</source>
        <translation>das Netz umschließt kein Volumen: kein Schwerpunkt und keine Trägheit</translation>
    </message>
    <message>
        <source>the mesh encloses a negative volume: it is wound inward</source>
        <translation>das Netz umschließt ein negatives Volumen: es ist nach innen orientiert</translation>
    </message>
    <message>
        <source>dropped %1 of %2 triangles with a NaN or infinite coordinate</source>
        <translation>%1 von %2 Dreiecken mit einer NaN- oder unendlichen Koordinate verworfen</translation>
    </message>
    <message>
        <source>dropped %1 of %2 degenerate triangles (zero area)</source>
        <translation>%1 von %2 Dreiecken als entartet verworfen (Fläche null)</translation>
    </message>
    <message>
        <source>the mesh is open (%1 boundary edges): volume, centre of mass and inertia are not those of a solid</source>
        <translation>das Netz ist offen (%1 Randkanten): Volumen, Schwerpunkt und Trägheit sind nicht die eines Festkörpers</translation>
    </message>
    <message>
        <source>%1 non-manifold edges (shared by three or more triangles): mass properties are unreliable</source>
        <translation>%1 nicht-mannigfaltige Kanten (von drei oder mehr Dreiecken geteilt): die Masseneigenschaften sind unzuverlässig</translation>
    </message>
    <message>
        <source>the surface has no consistent winding: mass properties are unreliable</source>
        <translation>die Oberfläche hat keine einheitliche Orientierung: die Masseneigenschaften sind unzuverlässig</translation>
    </message>
    <message>
        <source>re-wound %1 triangles to a consistent outward winding</source>
        <translation>%1 Dreiecke auf eine einheitliche, nach außen zeigende Orientierung umorientiert</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: no such file</source>
        <translation>kann Netz &apos;%1&apos; nicht öffnen: Datei nicht vorhanden</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: not a regular file</source>
        <translation>kann Netz &apos;%1&apos; nicht öffnen: keine reguläre Datei</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: the file is empty (0 bytes)</source>
        <translation>kann Netz &apos;%1&apos; nicht lesen: die Datei ist leer (0 Byte)</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a mesh file extension (%2), got %3</source>
        <extracomment>%2 lists file extensions, %3 the file&apos;s own (&apos;.txt&apos;) or &quot;no extension&quot;.</extracomment>
        <translation>kann Netz &apos;%1&apos; nicht lesen: Endung einer Netzdatei erwartet (%2), erhalten: %3</translation>
    </message>
    <message>
        <source>&apos;no extension&apos;</source>
        <translation>&apos;keine Endung&apos;</translation>
    </message>
    <message>
        <source>%1: expected a finite positive number, got %2</source>
        <translation>%1: endliche positive Zahl erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: %2</source>
        <extracomment>%2 is the importer&apos;s own message.</extracomment>
        <translation>kann Netz &apos;%1&apos; nicht lesen: %2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a valid .%2 file, assimp says: %3</source>
        <extracomment>%2 is a file extension; %3 the importer&apos;s (assimp&apos;s) own message.</extracomment>
        <translation>kann Netz &apos;%1&apos; nicht lesen: gültige .%2-Datei erwartet, assimp meldet: %3</translation>
    </message>
    <message>
        <source>expected at least one usable triangle, got none</source>
        <translation>mindestens ein brauchbares Dreieck erwartet, erhalten: keines</translation>
    </message>
    <message>
        <source>%1 (all %2 were degenerate or non-finite)</source>
        <translation>%1 (alle %2 waren entartet oder nicht endlich)</translation>
    </message>
    <message>
        <source>%1 (%2 points/lines ignored)</source>
        <translation>%1 (%2 Punkte/Linien ignoriert)</translation>
    </message>
    <message>
        <source>cannot use mesh &apos;%1&apos;: %2</source>
        <translation>kann Netz &apos;%1&apos; nicht verwenden: %2</translation>
    </message>
    <message>
        <source>dropped %1 triangles whose vertex indices are out of range</source>
        <translation>%1 Dreiecke mit Eckpunktindizes außerhalb des gültigen Bereichs verworfen</translation>
    </message>
    <message>
        <source>ignored %1 point and line primitives</source>
        <translation>%1 Punkt- und Linienprimitive ignoriert</translation>
    </message>
    <message>
        <source>loading cancelled</source>
        <translation>Laden abgebrochen</translation>
    </message>
    <message>
        <source>automatic contacts: the ray at %1 degrees misses the object</source>
        <translation>automatische Kontakte: der Strahl bei %1 Grad verfehlt das Objekt</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>expected [x, y, z, angle_rad], got %1</source>
        <translation>[x, y, z, angle_rad] erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a non-zero axis, got %1</source>
        <translation>Achse ungleich null erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a scene document (a JSON object), got %1</source>
        <translation>Szenendokument (ein JSON-Objekt) erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>an empty file</source>
        <translation>eine leere Datei</translation>
    </message>
    <message>
        <source>only white space</source>
        <translation>nur Leerraum</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level, got an array</source>
        <translation>JSON-Objekt auf oberster Ebene erwartet, erhalten: ein Array</translation>
    </message>
    <message>
        <source>the file is %1, written by a newer TriGrasp; this one reads %2 only</source>
        <translation>die Datei ist %1, von einem neueren TriGrasp geschrieben; diese Version liest nur %2</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <translation>%1 erwartet, erhalten: %2</translation>
    </message>
    <message>
        <source>expected a file path, got %1</source>
        <translation>Dateipfad erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a positive scale, got %1</source>
        <translation>positiver Maßstab erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a non-zero normal, got %1</source>
        <translation>Normale ungleich null erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected a number strictly between 0 and 1, got %1</source>
        <translation>Zahl echt zwischen 0 und 1 erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>expected at least twice capsule_radius, %1, got %2 (radius %3)</source>
        <extracomment>capsule_radius is a field name of the scene file.</extracomment>
        <translation>mindestens das Doppelte von capsule_radius, also %1, erwartet, erhalten: %2 (Radius %3)</translation>
    </message>
    <message>
        <source>expected three positive numbers, got %1</source>
        <translation>drei positive Zahlen erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>cannot open scene &apos;%1&apos;: %2</source>
        <extracomment>%2 is the system&apos;s reason.</extracomment>
        <translation>kann Szene &apos;%1&apos; nicht öffnen: %2</translation>
    </message>
    <message>
        <source>cannot write scene &apos;%1&apos;: %2</source>
        <translation>kann Szene &apos;%1&apos; nicht schreiben: %2</translation>
    </message>
    <message>
        <source>an array of 3 contacts</source>
        <translation>ein Array aus 3 Kontakten</translation>
    </message>
    <message>
        <source>the grasp fails at the object&apos;s pose</source>
        <translation>der Griff versagt in der Lage des Objekts</translation>
    </message>
    <message>
        <source>finger %1 (%2.position): expected a point on the surface (within %3 m, %4% of the object&apos;s size), got one %5 m from it</source>
        <translation>Finger %1 (%2.position): Punkt auf der Oberfläche erwartet (innerhalb von %3 m, %4% der Objektgröße), erhalten: ein Punkt %5 m davon entfernt</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal pointing into the object, got one pointing out of it (%3 degrees from the surface normal)</source>
        <translation>Finger %1 (%2.normal): ins Objekt zeigende Normale erwartet, erhalten: eine herauszeigende (%3 Grad von der Flächennormalen)</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal within %3 degrees of the surface normal, got one %4 degrees from it</source>
        <translation>Finger %1 (%2.normal): Normale mit höchstens %3 Grad Abweichung von der Flächennormalen erwartet, erhalten: eine mit %4 Grad Abweichung</translation>
    </message>
    <message>
        <source>expected an angle from 0 to 180 degrees, got %1</source>
        <translation>Winkel von 0 bis 180 Grad erwartet, erhalten: %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ClassroomPanel</name>
    <message>
        <source>Inputs</source>
        <translation>Eingaben</translation>
    </message>
    <message>
        <source>Numbers</source>
        <translation>Zahlen</translation>
    </message>
    <message>
        <source>◀ Previous</source>
        <translation>◀ Zurück</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>Weiter ▶</translation>
    </message>
    <message>
        <source>Projector mode</source>
        <translation>Projektormodus</translation>
    </message>
    <message>
        <source>Step through</source>
        <translation>Schrittweise</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ComparisonsView</name>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Exact / closed form</source>
        <translation>Exakt / geschlossene Form</translation>
    </message>
    <message>
        <source>Paper literal / full optimum</source>
        <translation>Wörtlich nach dem Artikel / volles Optimum</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>Unterschied</translation>
    </message>
    <message>
        <source>Stage</source>
        <extracomment>multiplications / additions, as in the paper&apos;s Table 1</extracomment>
        <translation>Stufe</translation>
    </message>
    <message>
        <source>Measured (mul / add)</source>
        <translation>Gemessen (Mul. / Add.)</translation>
    </message>
    <message>
        <source>Paper Table 1 (mul / add)</source>
        <translation>Artikel, Tabelle 1 (Mul. / Add.)</translation>
    </message>
    <message>
        <source>The paper&apos;s literal variants and the full optimum, for the current state</source>
        <translation>Die wörtlichen Varianten des Artikels und das volle Optimum, für den aktuellen Zustand</translation>
    </message>
    <message>
        <source>Operation counts per frame, measured on a counting scalar</source>
        <translation>Operationen pro Bild, gemessen mit einem zählenden Skalar</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation>nicht verfügbar</translation>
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
        <translation>verschieden</translation>
    </message>
    <message>
        <source>agree</source>
        <translation>gleich</translation>
    </message>
    <message>
        <source>squeeze |Nλ| (N), closed form vs full optimum</source>
        <extracomment>squeeze: the magnitude of the internal force |N lambda|, newtons</extracomment>
        <translation>Klemmkraft |Nλ| (N), geschlossene Form gegen volles Optimum</translation>
    </message>
    <message>
        <source>not converged</source>
        <translation>nicht konvergiert</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>|fm%1| (N), eq 13 vs reduced eqs 21–24</source>
        <extracomment>fm: manipulation force; the paper&apos;s reduced scheme is eqs 21-24</extracomment>
        <translation>|fm%1| (N), Gl. 13 gegen reduzierte Gl. 21–24</translation>
    </message>
    <message>
        <source>bound a%1 (N), eqs 39–41</source>
        <translation>Schranke a%1 (N), Gl. 39–41</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>time (µs), one full step vs the optimum (mean of %1 and %2 calls)</source>
        <extracomment>mean time of one call in microseconds, measured now; %1 and %2 are how many calls were timed</extracomment>
        <translation>Zeit (µs), ein ganzer Schritt gegen das Optimum (Mittel aus %1 und %2 Aufrufen)</translation>
    </message>
    <message>
        <source>total: the manipulation force, the worst of the paper&apos;s four rotation cases, the grasping force and the internal force, as the paper&apos;s Table 1 adds them. Not in it: rotation_triad (the fallback for tips that are not rigid to round-off, as measured tips are) and diagnostics (screw axis, residual, margins).</source>
        <extracomment>rotation_triad and diagnostics are row names of the table</extracomment>
        <translation>total: die Manipulationskraft, der ungünstigste der vier Rotationsfälle des Artikels, die Greifkraft und die innere Kraft, so wie Tabelle 1 des Artikels sie addiert. Nicht enthalten: rotation_triad (der Ausweg für Fingerspitzen, die nicht bis auf Rundungsfehler starr sind, wie gemessene) und diagnostics (Schraubenachse, Residuum, Abstände).</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::FindGraspsDialog</name>
    <message>
        <source>Find Grasps</source>
        <translation>Griffe suchen</translation>
    </message>
    <message>
        <source>Surface samples</source>
        <translation>Oberflächenpunkte</translation>
    </message>
    <message>
        <source>Best K</source>
        <translation>Beste K</translation>
    </message>
    <message>
        <source>Rank by</source>
        <translation>Sortieren nach</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>Kein Objekt ist geöffnet.</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>Suche läuft…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>No force-closure grasp among these samples.</source>
        <translation>Unter diesen Punkten gibt es keinen kraftschlüssigen Griff.</translation>
    </message>
    <message>
        <source>%1 grasps found; point at one to see it, click to apply it.</source>
        <translation>%1 Griffe gefunden; zeigen Sie auf einen, um ihn zu sehen, und klicken Sie, um ihn anzuwenden.</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::GraspDocument</name>
    <message numerus="yes">
        <source>Place %n more contact(s) on the object</source>
        <translation>
            <numerusform>Setzen Sie noch %n Kontakt auf das Objekt</numerusform>
            <numerusform>Setzen Sie noch %n Kontakte auf das Objekt</numerusform>
        </translation>
    </message>
    <message>
        <source>the object</source>
        <translation>das Objekt</translation>
    </message>
    <message>
        <source>the table</source>
        <translation>der Tisch</translation>
    </message>
    <message>
        <source>box %1</source>
        <translation>Quader %1</translation>
    </message>
    <message>
        <source>finger %1</source>
        <translation>Finger %1</translation>
    </message>
    <message>
        <source>%1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 and %2 are bodies such as &quot;finger 3&quot; and &quot;the table&quot;; %3 the penetration depth</extracomment>
        <translation>%1 kollidiert mit %2 (%3 mm tief)</translation>
    </message>
    <message>
        <source>no contacts were placed automatically (%1): place three with Place Contacts</source>
        <translation>es wurden keine Kontakte automatisch gesetzt (%1): drei mit „Kontakte setzen“ platzieren</translation>
    </message>
    <message>
        <source>expected a finite unit scale &gt; 0, got %1</source>
        <extracomment>a unit scale is metres per unit of the mesh file; %1 the number given</extracomment>
        <translation>endlicher Einheitenfaktor &gt; 0 erwartet, erhalten: %1</translation>
    </message>
    <message>
        <source>no object is open</source>
        <translation>kein Objekt geöffnet</translation>
    </message>
    <message>
        <source>the grasp could not be computed at that size: %1</source>
        <extracomment>%1 why the grasp model refuses the rescaled contacts</extracomment>
        <translation>bei dieser Größe kann der Griff nicht berechnet werden: %1</translation>
    </message>
    <message>
        <source>in each of the %1 planes tried a ray misses the object</source>
        <extracomment>automatic placement; %1 the number of planes tried</extracomment>
        <translation>in jeder der %1 versuchten Ebenen verfehlt ein Strahl das Objekt</translation>
    </message>
    <message>
        <source>none of the %1 placements tried works: %2 have no feasible grasp, %3 collide (first: %4)</source>
        <extracomment>automatic placement; %1 placements tried, %2 of them infeasible, %3 colliding, %4 the first problem met</extracomment>
        <translation>keine der %1 versuchten Platzierungen geht: %2 haben keinen zulässigen Griff, %3 kollidieren (zuerst: %4)</translation>
    </message>
    <message>
        <source>a link of the hand</source>
        <translation>ein Glied der Hand</translation>
    </message>
    <message>
        <source>the scene&apos;s hand was not loaded: %1</source>
        <extracomment>%1 why the scene&apos;s hand file could not be read</extracomment>
        <translation>die Hand der Szene wurde nicht geladen: %1</translation>
    </message>
    <message>
        <source>The hand&apos;s link %1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 a link&apos;s name in the hand&apos;s URDF, %2 a body such as &quot;the table&quot;, %3 the depth</extracomment>
        <translation>Das Glied %1 der Hand kollidiert mit %2 (%3 mm tief)</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::HandPanel</name>
    <message>
        <source>Serial port of the hand, or a path such as /dev/pts/3</source>
        <translation>Serieller Port der Hand oder ein Pfad wie /dev/pts/3</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source> Hz</source>
        <extracomment>Hz: commands per second sent to the hand.</extracomment>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Follow hand</source>
        <extracomment>Follow hand: the object&apos;s pose is computed from the hand&apos;s measured fingertips.</extracomment>
        <translation>Hand folgen</translation>
    </message>
    <message>
        <source>Drive</source>
        <extracomment>Drive: the object dragged in the viewport sets the fingertip targets.</extracomment>
        <translation>Steuern</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>Senden</translation>
    </message>
    <message>
        <source>Approach the planned grasp, then stream fingertip forces</source>
        <translation>Den geplanten Griff anfahren, dann Fingerspitzenkräfte senden</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>NOT-HALT (Esc)</translation>
    </message>
    <message>
        <source>Sends ESTOP: the hand relaxes every finger at once</source>
        <translation>Sendet ESTOP: die Hand entspannt sofort alle Finger</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Rate</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>At %1 baud the line carries at most %2 commands/s (84-byte frames, 10 bits per byte): %3 Hz will be lowered to %2 Hz.</source>
        <translation>Bei %1 Baud trägt die Leitung höchstens %2 Befehle/s (84-Byte-Rahmen, 10 Bit pro Byte): %3 Hz werden auf %2 Hz gesenkt.</translation>
    </message>
    <message>
        <source>At %1 baud the line carries up to %2 commands/s.</source>
        <translation>Bei %1 Baud trägt die Leitung bis zu %2 Befehle/s.</translation>
    </message>
    <message>
        <source>emergency stop: not connected, nothing was sent</source>
        <translation>Not-Halt: nicht verbunden, nichts gesendet</translation>
    </message>
    <message>
        <source>Error: </source>
        <translation>Fehler: </translation>
    </message>
    <message>
        <source>Warning: </source>
        <translation>Warnung: </translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Nicht verbunden.</translation>
    </message>
    <message>
        <source>No grasp to teleoperate.</source>
        <translation>Kein Griff zum Fernsteuern.</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>Zustand: %1</translation>
    </message>
    <message>
        <source> — forces withheld: %1</source>
        <extracomment>Forces are not sent while the solution is infeasible; only HEARTBEAT frames keep the link alive.</extracomment>
        <translation> — Kräfte zurückgehalten: %1</translation>
    </message>
    <message>
        <source>relaxed</source>
        <translation>entspannt</translation>
    </message>
    <message>
        <source>watchdog tripped</source>
        <extracomment>The hand&apos;s own watchdog: it relaxes after 100 ms without a valid frame.</extracomment>
        <translation>Watchdog ausgelöst</translation>
    </message>
    <message>
        <source>refused an over-force command</source>
        <translation>Befehl über der Kraftgrenze abgelehnt</translation>
    </message>
    <message>
        <source>Hand: %1, max force %2 / %3 / %4 N; status: %5</source>
        <translation>Hand: %1, Maximalkraft %2 / %3 / %4 N; Status: %5</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(noch keine)</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>scharf</translation>
    </message>
    <message>
        <source>finger %1: no sensor</source>
        <extracomment>Magnitude of the force a finger measures, in newtons; &quot;no sensor&quot; when the hand reports NaN.</extracomment>
        <translation>Finger %1: kein Sensor</translation>
    </message>
    <message>
        <source>finger %1: %2 N</source>
        <translation>Finger %1: %2 N</translation>
    </message>
    <message>
        <source>Measured forces: %1</source>
        <translation>Gemessene Kräfte: %1</translation>
    </message>
    <message>
        <source>Link at %1 Hz: sent %2 (commands %3, heartbeats %4, withheld %5); received %6 (telemetry %7); lost %8; CRC errors %9; bad frames %10; reconnects %11; telemetry to command %12 µs median, %13 µs max</source>
        <translation>Verbindung mit %1 Hz: gesendet %2 (Befehle %3, Heartbeats %4, zurückgehalten %5); empfangen %6 (Telemetrie %7); verloren %8; CRC-Fehler %9; fehlerhafte Rahmen %10; Neuverbindungen %11; Telemetrie bis Befehl %12 µs Median, %13 µs maximal</translation>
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
        <translation>%1 — %2 alt: seitdem keine TELEMETRY</translation>
    </message>
    <message>
        <source>%1 (%2 ago)</source>
        <translation>%1 (vor %2)</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Verbinde …</translation>
    </message>
    <message>
        <source> — held after the link was lost: no force until Stream is pressed again</source>
        <extracomment>After the link to the hand was lost, whatever hand answers again gets no force until the user asks.</extracomment>
        <translation> — gehalten nach Verlust der Verbindung: keine Kraft, bis erneut Senden gedrückt wird</translation>
    </message>
    <message>
        <source>Hand: no TELEMETRY yet</source>
        <translation>Hand: noch keine TELEMETRY</translation>
    </message>
    <message>
        <source>Hand link lost: no TELEMETRY for %1; the hand gets no force</source>
        <translation>Verbindung zur Hand verloren: seit %1 keine TELEMETRY; die Hand erhält keine Kraft</translation>
    </message>
    <message>
        <source>Hand link lost: the hand gets no force</source>
        <translation>Verbindung zur Hand verloren: die Hand erhält keine Kraft</translation>
    </message>
    <message>
        <source>Hand link was lost: held, no force until Stream is pressed again</source>
        <translation>Verbindung zur Hand war verloren: gehalten, keine Kraft, bis erneut Senden gedrückt wird</translation>
    </message>
    <message>
        <source>Hand link: no TELEMETRY for %1</source>
        <translation>Verbindung zur Hand: seit %1 keine TELEMETRY</translation>
    </message>
    <message>
        <source>Backend</source>
        <translation>Backend</translation>
    </message>
    <message>
        <source>TriGrasp protocol</source>
        <extracomment>The hand has its own controller and speaks TriGrasp&apos;s protocol (docs/protocol.md).</extracomment>
        <translation>TriGrasp-Protokoll</translation>
    </message>
    <message>
        <source>DYNAMIXEL servo bus</source>
        <extracomment>The hand is a bus of DYNAMIXEL servos driven directly (docs/dynamixel.md).</extracomment>
        <translation>DYNAMIXEL-Servobus</translation>
    </message>
    <message>
        <source>How the hand is driven: its own controller over the TriGrasp protocol, or the DYNAMIXEL servos of the scene&apos;s hand file, with joint positions and currents from the grasp</source>
        <translation>Wie die Hand angesteuert wird: ihr eigener Regler über das TriGrasp-Protokoll oder die DYNAMIXEL-Servos aus der Handdatei der Szene, mit Gelenkpositionen und -strömen aus dem Griff</translation>
    </message>
    <message>
        <source>Each frame: one SYNC READ of every servo&apos;s position and current, and one SYNC WRITE of their goal positions and currents.</source>
        <translation>Jeder Frame: ein SYNC READ von Position und Strom aller Servos und ein SYNC WRITE ihrer Zielpositionen und -ströme.</translation>
    </message>
    <message>
        <source>the scene has no hand: the DYNAMIXEL backend drives the servos its hand file names</source>
        <translation>die Szene hat keine Hand: das DYNAMIXEL-Backend steuert die Servos, die ihre Handdatei nennt</translation>
    </message>
    <message>
        <source>Servo bus: each joint&apos;s force bounded by its servo&apos;s current limit; status: %1</source>
        <translation>Servobus: die Kraft jedes Gelenks ist durch die Stromgrenze seines Servos begrenzt; Status: %1</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>Kräfte werden gesendet</translation>
    </message>
    <message>
        <source>no forces</source>
        <translation>keine Kräfte</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::JointsPanel</name>
    <message>
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Finger</translation>
    </message>
    <message>
        <source>Value</source>
        <extracomment>a joint&apos;s angle (or a prismatic joint&apos;s position)</extracomment>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Grenzen</translation>
    </message>
    <message>
        <source>Torque</source>
        <extracomment>the torque tau = J^T ff the joint&apos;s motor needs</extracomment>
        <translation>Moment</translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation>Momentgrenze</translation>
    </message>
    <message>
        <source>Load</source>
        <extracomment>the torque as a share of its limit</extracomment>
        <translation>Last</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>no limits</source>
        <extracomment>a continuous joint: it turns without limits</extracomment>
        <translation>ohne Grenzen</translation>
    </message>
    <message>
        <source>This scene has no hand. A scene&apos;s &quot;hand&quot; key names one (docs/hand-format.md).</source>
        <translation>Diese Szene hat keine Hand. Der Schlüssel „hand“ einer Szene nennt eine (docs/hand-format.md).</translation>
    </message>
    <message>
        <source>%1: %2 joints, torques for the final forces</source>
        <extracomment>%1 the hand&apos;s name (from its URDF), %2 the number of moving joints</extracomment>
        <translation>%1: %2 Gelenke, Momente für die Endkräfte</translation>
    </message>
    <message>
        <source>Finger %1 is out of reach: %2 mm short</source>
        <extracomment>%1 a finger (1..3), %2 how far its tip stays from its contact, in mm</extracomment>
        <translation>Finger %1 ist außer Reichweite: %2 mm zu kurz</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::MatricesView</name>
    <message>
        <source>Place three contacts to see the matrices.</source>
        <translation>Setzen Sie drei Kontakte, um die Matrizen zu sehen.</translation>
    </message>
    <message>
        <source>λ, internal-force coefficients (eq 6, |Nλ| = 1 at the initial grasp):</source>
        <translation>λ, Koeffizienten der inneren Kraft (Gl. 6, |Nλ| = 1 beim Anfangsgriff):</translation>
    </message>
    <message>
        <source>R, rotation since the initial grasp (Appendix B):</source>
        <translation>R, Drehung seit dem Anfangsgriff (Anhang B):</translation>
    </message>
    <message>
        <source>W, grasp matrix (eq 1), 6×9:</source>
        <extracomment>W: the grasp matrix of eq 1, fingertip positions in metres</extracomment>
        <translation>W, Greifmatrix (Gl. 1), 6×9:</translation>
    </message>
    <message>
        <source>N = [N1 N2 N3], internal-force basis (eq 5), 9×3 (m):</source>
        <extracomment>N: the internal-force basis of eq 5</extracomment>
        <translation>N = [N1 N2 N3], Basis der inneren Kräfte (Gl. 5), 9×3 (m):</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::NumberField</name>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>a number is needed here</source>
        <translation>hier wird eine Zahl benötigt</translation>
    </message>
    <message>
        <source>expected a number, got “%1”</source>
        <translation>Zahl erwartet, erhalten: „%1“</translation>
    </message>
    <message>
        <source>must be greater than 0, got %1</source>
        <translation>muss größer als 0 sein, erhalten: %1</translation>
    </message>
    <message>
        <source>must lie strictly between %1 and %2, got %3</source>
        <translation>muss echt zwischen %1 und %2 liegen, erhalten: %3</translation>
    </message>
    <message>
        <source>must be at least %1, got %2</source>
        <translation>muss mindestens %1 sein, erhalten: %2</translation>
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
        <translation>kritischer Finger: %1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>kein Finger ist kritisch</translation>
    </message>
    <message>
        <source> (k set by the force limit of finger %1)</source>
        <extracomment>k is raised above the cones&apos; bound by this finger&apos;s force limit (possible for mu0 &gt; 1)</extracomment>
        <translation> (k durch die Kraftgrenze von Finger %1 bestimmt)</translation>
    </message>
    <message>
        <source>blue: manipulation force</source>
        <translation>blau: Manipulationskraft</translation>
    </message>
    <message>
        <source>orange: internal force k·fg</source>
        <translation>orange: innere Kraft k·fg</translation>
    </message>
    <message>
        <source>magenta: final force</source>
        <translation>magenta: Endkraft</translation>
    </message>
    <message>
        <source>screw axis: %1°, %2 mm along the axis</source>
        <extracomment>screw displacement of the object: rotation angle and translation along the axis (pitch)</extracomment>
        <translation>Schraubenachse: %1°, %2 mm entlang der Achse</translation>
    </message>
    <message>
        <source>red tip: finger %1, named below</source>
        <extracomment>the failing finger&apos;s tip is drawn larger and red; the banner below says why</extracomment>
        <translation>rote Spitze: Finger %1, unten genannt</translation>
    </message>
    <message>
        <source>arrows end at the contact they push on; 1 N = %1 mm</source>
        <extracomment>force arrows are drawn pointing at the contact they act on; the scale is on-screen length per newton of force</extracomment>
        <translation>Pfeile enden am Kontakt, auf den sie drücken; 1 N = %1 mm</translation>
    </message>
    <message>
        <source>cones open outward: green room to spare, amber on the safety limit, red outside</source>
        <extracomment>the friction cones open away from the object; their colour is each finger&apos;s margin</extracomment>
        <translation>Kegel öffnen sich nach außen: grün mit Reserve, bernsteinfarben an der Sicherheitsgrenze, rot außerhalb</translation>
    </message>
    <message>
        <source>teal triangle: internal-force basis N1, N2, N3, λ = (%1, %2, %3)</source>
        <extracomment>the teal triangle joins the contacts; lambda are the coefficients of the internal force on the basis N1, N2, N3 along its edges (eq 6)</extracomment>
        <translation>blaugrünes Dreieck: Basis der inneren Kräfte N1, N2, N3, λ = (%1, %2, %3)</translation>
    </message>
    <message>
        <source>finger %1 out of reach: %2 mm short</source>
        <extracomment>a finger of the hand cannot reach its contact; %2 the distance left in mm</extracomment>
        <translation>Finger %1 außer Reichweite: %2 mm zu kurz</translation>
    </message>
    <message>
        <source>joint %1 over its torque limit: %2 %4 of %3 %4</source>
        <extracomment>%1 a joint&apos;s name in the hand&apos;s URDF; %2 its torque, %3 its limit, %4 the unit</extracomment>
        <translation>Gelenk %1 über seiner Momentgrenze: %2 %4 von %3 %4</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ParametersPanel</name>
    <message>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <source>Friction</source>
        <translation>Reibung</translation>
    </message>
    <message>
        <source>μ₀</source>
        <extracomment>mu0: the assumed friction coefficient of the paper (dimensionless)</extracomment>
        <translation>μ₀</translation>
    </message>
    <message>
        <source>Safety factor sf</source>
        <extracomment>sf: the safety factor, strictly between 0 and 1</extracomment>
        <translation>Sicherheitsfaktor sf</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Objekt</translation>
    </message>
    <message>
        <source>Mass (kg)</source>
        <extracomment>mass of the object in kilograms; empty uses the density</extracomment>
        <translation>Masse (kg)</translation>
    </message>
    <message>
        <source>Density (kg/m³)</source>
        <extracomment>density in kilograms per cubic metre, used when no mass is given</extracomment>
        <translation>Dichte (kg/m³)</translation>
    </message>
    <message>
        <source>Override the centre of mass</source>
        <translation>Schwerpunkt vorgeben</translation>
    </message>
    <message>
        <source>Change the centre of mass</source>
        <translation>Schwerpunkt ändern</translation>
    </message>
    <message>
        <source>Centre of mass %1 (m)</source>
        <extracomment>a coordinate of the centre of mass in the object frame, metres</extracomment>
        <translation>Schwerpunkt %1 (m)</translation>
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
        <translation>Finger</translation>
    </message>
    <message>
        <source>Finger %1 force limit (N)</source>
        <extracomment>largest force the finger can apply, newtons; empty means unlimited</extracomment>
        <translation>Kraftgrenze Finger %1 (N)</translation>
    </message>
    <message>
        <source>Finger %1 capsule radius (m)</source>
        <translation>Kapselradius Finger %1 (m)</translation>
    </message>
    <message>
        <source>Finger %1 capsule length (m)</source>
        <translation>Kapsellänge Finger %1 (m)</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>Anzeige</translation>
    </message>
    <message>
        <source>Friction cones</source>
        <translation>Reibkegel</translation>
    </message>
    <message>
        <source>Manipulation forces</source>
        <translation>Manipulationskräfte</translation>
    </message>
    <message>
        <source>Internal forces</source>
        <translation>Innere Kräfte</translation>
    </message>
    <message>
        <source>Final forces</source>
        <translation>Endkräfte</translation>
    </message>
    <message>
        <source>Internal-force basis</source>
        <translation>Basis der inneren Kräfte</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>Schraubenachse</translation>
    </message>
    <message>
        <source>Ground grid</source>
        <translation>Bodenraster</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Achsen</translation>
    </message>
    <message>
        <source>Finger capsules</source>
        <translation>Fingerkapseln</translation>
    </message>
    <message>
        <source>Rotation gizmo</source>
        <translation>Drehgriff</translation>
    </message>
    <message>
        <source>%1 from the density</source>
        <extracomment>the mass the object gets from its density and volume, in kg</extracomment>
        <translation>%1 aus der Dichte</translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <extracomment>the density used when neither mass nor density is given, in kg/m³</extracomment>
        <translation>%1 (Vorgabe)</translation>
    </message>
    <message>
        <source>%1 (computed)</source>
        <extracomment>the centre-of-mass coordinate computed from the mesh, in metres</extracomment>
        <translation>%1 (berechnet)</translation>
    </message>
    <message>
        <source>Extra wrench from the fingers</source>
        <extracomment>a wrench the fingers apply to the object besides the force that holds its weight</extracomment>
        <translation>Zusätzliche Dyname der Finger</translation>
    </message>
    <message>
        <source>Applied besides the force that holds the weight, in the world frame.</source>
        <extracomment>below the extra-wrench title: what the wrench is and its frame</extracomment>
        <translation>Wirkt zusätzlich zur Kraft, die das Gewicht hält, im Weltkoordinatensystem.</translation>
    </message>
    <message>
        <source>must be at most half the capsule length (%1 m), got %2</source>
        <translation>darf höchstens die halbe Kapsellänge (%1 m) betragen, erhalten: %2</translation>
    </message>
    <message>
        <source>must be at least twice the capsule radius (%1 m), got %2</source>
        <translation>muss mindestens der doppelte Kapselradius (%1 m) sein, erhalten: %2</translation>
    </message>
    <message>
        <source>Unit of the mesh file</source>
        <extracomment>the length unit the mesh file&apos;s coordinates are in; changing it rescales the object</extracomment>
        <translation>Einheit der Netzdatei</translation>
    </message>
    <message>
        <source>Size (m)</source>
        <extracomment>the object&apos;s bounding box, in metres</extracomment>
        <translation>Größe (m)</translation>
    </message>
    <message>
        <source>Set the unit to %1</source>
        <extracomment>%1 a unit of length such as &quot;inch (in)&quot;</extracomment>
        <translation>Einheit auf %1 setzen</translation>
    </message>
    <message>
        <source>metre (m)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>Meter (m)</translation>
    </message>
    <message>
        <source>inch (in)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol (25.4 mm)</extracomment>
        <translation>Zoll (in)</translation>
    </message>
    <message>
        <source>centimetre (cm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>Zentimeter (cm)</translation>
    </message>
    <message>
        <source>millimetre (mm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>Millimeter (mm)</translation>
    </message>
    <message>
        <source>custom: %1 m per unit</source>
        <extracomment>a scene&apos;s unit that is none of the named ones: %1 metres per unit of the mesh file&apos;s coordinates</extracomment>
        <translation>eigene: %1 m pro Einheit</translation>
    </message>
    <message>
        <source>%1 × %2 × %3</source>
        <extracomment>the object&apos;s bounding-box sides along x, y and z, in metres</extracomment>
        <translation>%1 × %2 × %3</translation>
    </message>
    <message>
        <source>Legend explanations</source>
        <extracomment>the legend over the 3D view: when off, only its first line (k) is shown</extracomment>
        <translation>Erklärungen in der Legende</translation>
    </message>
    <message>
        <source>Hand</source>
        <extracomment>the scene&apos;s hand (its links, joint marks and reach lines) in the 3D view</extracomment>
        <translation>Hand</translation>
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
        <translation>Finger %1</translation>
    </message>
    <message>
        <source>Squeeze and final forces over the drag</source>
        <translation>Klemmkraft und Endkräfte während des Ziehens</translation>
    </message>
    <message>
        <source>N</source>
        <extracomment>vertical axis of the force plot: newtons</extracomment>
        <translation>N</translation>
    </message>
    <message>
        <source>Cone margins</source>
        <translation>Kegelabstände</translation>
    </message>
    <message>
        <source>degrees</source>
        <extracomment>vertical axis of the margin plot: degrees to the safety cone&apos;s surface</extracomment>
        <translation>Grad</translation>
    </message>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityMapBar</name>
    <message>
        <source>%1, finger %2</source>
        <extracomment>the quality map&apos;s title: %1 the measure, %2 the finger (1..3) it is for</extracomment>
        <translation>%1, Finger %2</translation>
    </message>
    <message>
        <source>updating…</source>
        <translation>wird aktualisiert…</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityPanel</name>
    <message>
        <source>Force closure</source>
        <translation>Kraftschluss</translation>
    </message>
    <message>
        <source>Characteristic length</source>
        <extracomment>the length torques are divided by in the wrench-space measures</extracomment>
        <translation>Charakteristische Länge</translation>
    </message>
    <message>
        <source>Torques are divided by this length: the largest distance from the centre of mass to the mesh&apos;s vertices.</source>
        <translation>Die Momente werden durch diese Länge geteilt: der größte Abstand vom Schwerpunkt zu den Eckpunkten des Netzes.</translation>
    </message>
    <message>
        <source>Cone edges</source>
        <translation>Kegelkanten</translation>
    </message>
    <message>
        <source>Robust measures</source>
        <translation>Robuste Maße</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Maß</translation>
    </message>
    <message>
        <source>Samples N</source>
        <translation>Stichproben N</translation>
    </message>
    <message>
        <source>Friction ±Δμ</source>
        <extracomment>the friction coefficient is drawn from mu0 - dmu to mu0 + dmu (the robust measures)</extracomment>
        <translation>Reibung ±Δμ</translation>
    </message>
    <message>
        <source>Position ±δ (mm)</source>
        <extracomment>contacts are moved up to delta along the surface, millimetres</extracomment>
        <translation>Position ±δ (mm)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Compute Robust Measures</source>
        <translation>Robuste Maße berechnen</translation>
    </message>
    <message>
        <source>P(force closure)</source>
        <translation>P(Kraftschluss)</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>5 % quantile</source>
        <translation>5-%-Quantil</translation>
    </message>
    <message>
        <source>Place three contacts to measure the grasp.</source>
        <translation>Setzen Sie drei Kontakte, um den Griff zu bewerten.</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>Kein Objekt ist geöffnet.</translation>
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
        <source>%1 mm</source>
        <extracomment>a length in millimetres</extracomment>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>The paper&apos;s measure: the object cannot be held at rest with these contacts.</source>
        <translation>Maß des Artikels: Mit diesen Kontakten kann das Objekt nicht in Ruhe gehalten werden.</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>%1 of %2 samples define the measure.</source>
        <translation>%1 von %2 Stichproben definieren das Maß.</translation>
    </message>
    <message>
        <source>Friction μ₀</source>
        <translation>Reibung μ₀</translation>
    </message>
    <message>
        <source>Finger %1, first cone edge</source>
        <extracomment>%1 the finger (1..3): the unit tangent of its friction cone&apos;s first edge</extracomment>
        <translation>Finger %1, erste Kegelkante</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ResultsPanel</name>
    <message>
        <source>Squeeze k (N)</source>
        <extracomment>k: the squeeze, the magnitude of the optimal internal force, newtons</extracomment>
        <translation>Klemmkraft k (N)</translation>
    </message>
    <message>
        <source>Feasible</source>
        <translation>Zulässig</translation>
    </message>
    <message>
        <source>Displacement case</source>
        <translation>Verschiebungsfall</translation>
    </message>
    <message>
        <source>Rotation angle (°)</source>
        <translation>Drehwinkel (°)</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>Schraubenachse</translation>
    </message>
    <message>
        <source>Rigidity residual (mm)</source>
        <extracomment>largest change of a fingertip distance since the initial grasp, millimetres</extracomment>
        <translation>Starrheitsresiduum (mm)</translation>
    </message>
    <message>
        <source>Finger 1</source>
        <translation>Finger 1</translation>
    </message>
    <message>
        <source>Finger 2</source>
        <translation>Finger 2</translation>
    </message>
    <message>
        <source>Finger 3</source>
        <translation>Finger 3</translation>
    </message>
    <message>
        <source>Manipulation force fm (N)</source>
        <translation>Manipulationskraft fm (N)</translation>
    </message>
    <message>
        <source>|fm| (N)</source>
        <translation>|fm| (N)</translation>
    </message>
    <message>
        <source>Final force ff (N)</source>
        <translation>Endkraft ff (N)</translation>
    </message>
    <message>
        <source>|ff| (N)</source>
        <translation>|ff| (N)</translation>
    </message>
    <message>
        <source>Cone margin (N)</source>
        <extracomment>distance of the final force from the safety cone&apos;s surface</extracomment>
        <translation>Kegelabstand (N)</translation>
    </message>
    <message>
        <source>Cone margin (°)</source>
        <translation>Kegelabstand (°)</translation>
    </message>
    <message>
        <source>Lower bound aⱼ (N)</source>
        <extracomment>a_j: the smallest k that puts this finger&apos;s force in its safety cone</extracomment>
        <translation>Untere Schranke aⱼ (N)</translation>
    </message>
    <message>
        <source>Critical</source>
        <translation>Kritisch</translation>
    </message>
    <message>
        <source>translation or none (eq 29)</source>
        <translation>Translation oder keine (Gl. 29)</translation>
    </message>
    <message>
        <source>general (eq 26)</source>
        <translation>allgemein (Gl. 26)</translation>
    </message>
    <message>
        <source>orthonormal triads (robust fallback)</source>
        <translation>Orthonormale Dreibeine (robuster Ersatz)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation>nein: %1</translation>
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
        <source>none (stationary)</source>
        <translation>keine (ruhend)</translation>
    </message>
    <message>
        <source>Grasping force k·fg (N)</source>
        <extracomment>the internal (grasping) force k·fg at this finger</extracomment>
        <translation>Greifkraft k·fg (N)</translation>
    </message>
    <message>
        <source>|k·fg| (N)</source>
        <translation>|k·fg| (N)</translation>
    </message>
    <message>
        <source>none</source>
        <extracomment>no a_j: this finger&apos;s grasping force is outside its safety cone, no k helps</extracomment>
        <translation>keine</translation>
    </message>
    <message>
        <source>Along the axis (mm)</source>
        <extracomment>pitch: translation along the screw axis (eq 28), millimetres the translation along the screw axis (not a pitch per radian)</extracomment>
        <translation>Entlang der Achse (mm)</translation>
    </message>
    <message>
        <source>axis parallel to the contact plane (eqs 30–33)</source>
        <translation>Achse parallel zur Kontaktebene (Gl. 30–33)</translation>
    </message>
    <message>
        <source>axis parallel to an edge (eqs 34–35)</source>
        <translation>Achse parallel zu einer Kante (Gl. 34–35)</translation>
    </message>
    <message>
        <source>yes, but %1 collides with %2 (%3 mm deep)</source>
        <extracomment>the forces are feasible but two bodies overlap: %1, %2 such as &quot;finger 1&quot;, &quot;the object&quot;; %3 the depth</extracomment>
        <translation>ja, aber %1 kollidiert mit %2 (%3 mm tief)</translation>
    </message>
</context>
</TS>
