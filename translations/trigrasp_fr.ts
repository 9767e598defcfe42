<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>PipelineSteps</name>
    <message>
        <source>1. Grasp matrix and internal-force basis</source>
        <translation>1. Matrice de préhension et base des forces internes</translation>
    </message>
    <message>
        <source>eqs 1, 2, 5</source>
        <translation>éq. 1, 2, 5</translation>
    </message>
    <message>
        <source>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</source>
        <translation>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</translation>
    </message>
    <message>
        <source>W N = 0: the three pairs push along the lines joining the contacts</source>
        <translation>W N = 0 : les trois paires poussent le long des droites joignant les contacts</translation>
    </message>
    <message>
        <source>2. Initial grasping force</source>
        <translation>2. Force de serrage initiale</translation>
    </message>
    <message>
        <source>minimise (|fg1|−|fg2|)² + (|fg1|−|fg3|)² with fg = Nλ in the grasp cones (sf²·μ₀) and λᵀNᵀNλ = 1</source>
        <translation>minimiser (|fg1|−|fg2|)² + (|fg1|−|fg3|)² avec fg = Nλ dans les cônes de préhension (sf²·μ₀) et λᵀNᵀNλ = 1</translation>
    </message>
    <message>
        <source>μ₀ = %1, sf = %2, grasp cone sf²μ₀ = %3</source>
        <translation>μ₀ = %1, sf = %2, cône de préhension sf²μ₀ = %3</translation>
    </message>
    <message>
        <source>λ = %1</source>
        <translation>λ = %1</translation>
    </message>
    <message>
        <source>objective (eq 8) = %1</source>
        <translation>objectif (éq. 8) = %1</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1</source>
        <translation>plus grande marge minimale au cône de préhension = %1</translation>
    </message>
    <message>
        <source>3. Manipulation force</source>
        <translation>3. Force de manipulation</translation>
    </message>
    <message>
        <source>eqs 12, 13</source>
        <translation>éq. 12, 13</translation>
    </message>
    <message>
        <source>Fm = Wᵀ(WWᵀ)⁻¹ Fe, equivalently fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</source>
        <translation>Fm = Wᵀ(WWᵀ)⁻¹ Fe, autrement dit fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</translation>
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
        <translation>4. Déplacement de l’objet d’après les bouts des doigts</translation>
    </message>
    <message>
        <source>b = tan(φ/2) s from x2 − x1 = b × (x2 + x1); φ = 2 atan|b|; d = s·(p2−p1); S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</source>
        <translation>b = tan(φ/2) s d’après x2 − x1 = b × (x2 + x1) ; φ = 2 atan|b| ; d = s·(p2−p1) ; S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</translation>
    </message>
    <message>
        <source>case: %1</source>
        <translation>cas : %1</translation>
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
        <translation>aucun</translation>
    </message>
    <message>
        <source>d = %1 mm</source>
        <translation>d = %1 mm</translation>
    </message>
    <message>
        <source>rigidity residual = %1 mm</source>
        <translation>résidu de rigidité = %1 mm</translation>
    </message>
    <message>
        <source>5. Current grasping force and normals</source>
        <translation>5. Force de serrage actuelle et normales</translation>
    </message>
    <message>
        <source>eqs 36, 38</source>
        <translation>éq. 36, 38</translation>
    </message>
    <message>
        <source>Fg = N(tips now) λ,  nⱼ = R nⱼ,initial</source>
        <translation>Fg = N(bouts actuels) λ,  nⱼ = R nⱼ,initial</translation>
    </message>
    <message>
        <source>6. Per-finger bounds on k</source>
        <translation>6. Bornes de k par doigt</translation>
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
        <translation>doigt critique : %1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>aucun doigt n’est critique</translation>
    </message>
    <message>
        <source>feasible</source>
        <translation>réalisable</translation>
    </message>
    <message>
        <source>not feasible</source>
        <translation>non réalisable</translation>
    </message>
    <message>
        <source>7. Optimal squeeze and final forces</source>
        <translation>7. Serrage optimal et forces finales</translation>
    </message>
    <message>
        <source>eqs 37, 41</source>
        <translation>éq. 37, 41</translation>
    </message>
    <message>
        <source>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</source>
        <translation>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</translation>
    </message>
    <message>
        <source>eqs 7–11</source>
        <translation>éq. 7–11</translation>
    </message>
    <message>
        <source>eqs 25–35</source>
        <translation>éq. 25–35</translation>
    </message>
    <message>
        <source>eqs 37, 39–41</source>
        <translation>éq. 37, 39–41</translation>
    </message>
    <message>
        <source>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</source>
        <translation>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</translation>
    </message>
    <message>
        <source>a%1: none</source>
        <translation>a%1 : aucune</translation>
    </message>
    <message>
        <source>no feasible initial grasp: no internal force lies inside all three grasp cones (worst at finger %1)</source>
        <translation>aucune prise initiale réalisable : aucune force interne n’est dans les trois cônes de préhension (le pire : doigt %1)</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1 (not positive)</source>
        <translation>plus grande marge minimale aux cônes de préhension = %1 (non positive)</translation>
    </message>
    <message>
        <source>finger %1: ff = %2 N, J =
%3</source>
        <extracomment>%1 a finger (1..3); %2 its final force ff (N); %3 its tip centre&apos;s Jacobian</extracomment>
        <translation>doigt %1 : ff = %2 N, J =
%3</translation>
    </message>
    <message>
        <source>finger %1 is out of reach (%2 mm short): J is at its nearest reach</source>
        <extracomment>%1 a finger, %2 how far its tip stays from the contact, mm</extracomment>
        <translation>le doigt %1 est hors d&apos;atteinte (il manque %2 mm) : J est celui de son point atteignable le plus proche</translation>
    </message>
    <message>
        <source>%1 of %2 %3 (%4 %)</source>
        <translation>%1 sur %2 %3 (%4 %)</translation>
    </message>
    <message>
        <source>: over its limit</source>
        <translation> : au-delà de sa limite</translation>
    </message>
    <message>
        <source>8. Joint torques</source>
        <translation>8. Couples articulaires</translation>
    </message>
    <message>
        <source>virtual work</source>
        <translation>travail virtuel</translation>
    </message>
    <message>
        <source>τ = Jᵀ ff: τ · dq = ff · (J dq) for every small motion dq of the joints</source>
        <extracomment>tau: the joints&apos; torques, J: a fingertip&apos;s Jacobian, ff: its final force</extracomment>
        <translation>τ = Jᵀ ff : τ · dq = ff · (J dq) pour tout petit mouvement dq des articulations</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Loading %1…</source>
        <translation>Chargement de %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>loading %1 was cancelled</source>
        <translation>le chargement de %1 a été annulé</translation>
    </message>
    <message>
        <source>(%1; %2; %3)</source>
        <extracomment>a 3-vector as shown in the panels; %1, %2, %3 are the x, y, z components</extracomment>
        <translation>(%1; %2; %3)</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>impossible d’écrire %1 : %2</translation>
    </message>
    <message>
        <source>the image is empty</source>
        <translation>l&apos;image est vide</translation>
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
        <translation>Volume du GWS</translation>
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
        <translation>k* / poids</translation>
    </message>
    <message>
        <source>Largest force / weight</source>
        <comment>largest final fingertip force per unit weight</comment>
        <translation>Force maximale / poids</translation>
    </message>
    <message>
        <source>Holding margin</source>
        <comment>factor by which the weight may grow and still be held</comment>
        <translation>Marge de maintien</translation>
    </message>
    <message>
        <source>Smaller is better.</source>
        <translation>Plus petit est meilleur.</translation>
    </message>
    <message>
        <source>Larger is better.</source>
        <translation>Plus grand est meilleur.</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Autosave</name>
    <message>
        <source>cannot create the recovery folder %1</source>
        <translation>impossible de créer le dossier de récupération %1</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>impossible de lire %1</translation>
    </message>
    <message>
        <source>%1: expected a trigrasp.recovery/1 object with a 16-number pose</source>
        <translation>%1 : objet trigrasp.recovery/1 attendu, avec une pose de 16 nombres</translation>
    </message>
    <message>
        <source>another TriGrasp window keeps its recovery in %1</source>
        <translation>une autre fenêtre TriGrasp garde sa récupération dans %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::EditController</name>
    <message>
        <source>Place contact %1</source>
        <translation>Placer le contact %1</translation>
    </message>
    <message>
        <source>Clear contacts</source>
        <translation>Effacer les contacts</translation>
    </message>
    <message>
        <source>Reset object pose</source>
        <translation>Réinitialiser la pose de l’objet</translation>
    </message>
    <message>
        <source>Move object</source>
        <translation>Déplacer l’objet</translation>
    </message>
    <message>
        <source>Rotate object</source>
        <translation>Tourner l’objet</translation>
    </message>
    <message>
        <source>%1 was not applied: %2</source>
        <translation>%1 n’a pas été appliqué : %2</translation>
    </message>
    <message>
        <source>Move hand</source>
        <translation>Déplacer la main</translation>
    </message>
    <message>
        <source>Turn hand</source>
        <translation>Tourner la main</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::FileController</name>
    <message>
        <source>units: %1, guessed from the size (%2 units across)</source>
        <extracomment>%1 a unit (mm, cm, m), %2 the object&apos;s largest side in the file&apos;s own units</extracomment>
        <translation>unité : %1, déduite de la taille (%2 unités de large)</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Language</name>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::MainWindow</name>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <extracomment>%1 names the edit to undo (&quot;Move the object&quot;); it may be empty</extracomment>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <extracomment>%1 names the edit to redo; it may be empty</extracomment>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>&amp;Clear Contacts</source>
        <translation>&amp;Effacer les contacts</translation>
    </message>
    <message>
        <source>Reset Object &amp;Pose</source>
        <translation>Réinitialiser la pose de l’&amp;objet</translation>
    </message>
    <message>
        <source>Auto&amp;save Interval…</source>
        <translation>Intervalle de &amp;sauvegarde automatique…</translation>
    </message>
    <message>
        <source>Autosave</source>
        <extracomment>seconds between two autosaves; 0 turns autosave off</extracomment>
        <translation>Sauvegarde automatique</translation>
    </message>
    <message>
        <source>Seconds between autosaves (0: off):</source>
        <translation>Secondes entre deux sauvegardes automatiques (0 : désactivé) :</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Frame All</source>
        <translation>&amp;Tout cadrer</translation>
    </message>
    <message>
        <source>F&amp;ull Screen</source>
        <translation>Plein é&amp;cran</translation>
    </message>
    <message>
        <source>&amp;Projector Mode</source>
        <translation>Mode &amp;projecteur</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Fichier</translation>
    </message>
    <message>
        <source>Interaction</source>
        <translation>Interaction</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>Move Object</source>
        <translation>Déplacer l’objet</translation>
    </message>
    <message>
        <source>Rotate Object</source>
        <translation>Tourner l’objet</translation>
    </message>
    <message>
        <source>Place Contacts</source>
        <translation>Placer les contacts</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>Open a Scene or a Mesh</source>
        <translation>Ouvrir une scène ou un maillage</translation>
    </message>
    <message>
        <source>E&amp;xamples</source>
        <translation>Exe&amp;mples</translation>
    </message>
    <message>
        <source>No example scenes found</source>
        <translation>Aucune scène d’exemple trouvée</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Ouvrir un fichier &amp;récent</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Enregistrer &amp;sous…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>E&amp;xporter</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Fichiers CSV (*.csv)</translation>
    </message>
    <message>
        <source>&amp;Forces as CSV…</source>
        <translation>&amp;Forces en CSV…</translation>
    </message>
    <message>
        <source>Export Forces</source>
        <translation>Exporter les forces</translation>
    </message>
    <message>
        <source>&amp;History as CSV…</source>
        <translation>&amp;Historique en CSV…</translation>
    </message>
    <message>
        <source>Export History</source>
        <translation>Exporter l’historique</translation>
    </message>
    <message>
        <source>&amp;Plots as PNG…</source>
        <translation>&amp;Graphiques en PNG…</translation>
    </message>
    <message>
        <source>Export Plots</source>
        <translation>Exporter les graphiques</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Images PNG (*.png)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exporter</translation>
    </message>
    <message>
        <source>&amp;Report…</source>
        <translation>&amp;Rapport…</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>Exporter le rapport</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Enregistrement impossible</translation>
    </message>
    <message>
        <source>Save Scene</source>
        <translation>Enregistrer la scène</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json)</source>
        <translation>Scènes TriGrasp (*.trigrasp.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <source>The grasp has unsaved changes. Save them?</source>
        <translation>La prise comporte des modifications non enregistrées. Les enregistrer ?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Récupérer le travail non enregistré</translation>
    </message>
    <message>
        <source>TriGrasp did not exit cleanly. Recover the unsaved work%1?</source>
        <translation>TriGrasp ne s’est pas fermé correctement. Récupérer le travail non enregistré%1 ?</translation>
    </message>
    <message>
        <source> on %1</source>
        <translation> sur %1</translation>
    </message>
    <message>
        <source>Recovery failed</source>
        <translation>Échec de la récupération</translation>
    </message>
    <message>
        <source>Comparisons</source>
        <translation>Comparaisons</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Paramètres</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Résultats</translation>
    </message>
    <message>
        <source>Matrices</source>
        <translation>Matrices</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Graphiques</translation>
    </message>
    <message>
        <source>Classroom</source>
        <translation>Salle de classe</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>Main</translation>
    </message>
    <message>
        <source>OpenGL</source>
        <translation>OpenGL</translation>
    </message>
    <message>
        <source>The 3D view cannot start: %1</source>
        <translation>La vue 3D ne peut pas démarrer : %1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sans titre</translation>
    </message>
    <message>
        <source>%1[*] — TriGrasp</source>
        <translation>%1[*] — TriGrasp</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>Ouverture impossible</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>Impossible d’ouvrir %1 :
%2</translation>
    </message>
    <message>
        <source>No surface under the cursor</source>
        <translation>Aucune surface sous le curseur</translation>
    </message>
    <message>
        <source>k = %1 N, feasible</source>
        <translation>k = %1 N, réalisable</translation>
    </message>
    <message>
        <source>k = %1 N, not feasible: %2</source>
        <translation>k = %1 N, non réalisable : %2</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>&amp;Annuler %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>&amp;Rétablir %1</translation>
    </message>
    <message>
        <source>Place contacts automatically</source>
        <translation>Placer les contacts automatiquement</translation>
    </message>
    <message>
        <source>Automatic placement failed: %1</source>
        <translation>Échec du placement automatique : %1</translation>
    </message>
    <message>
        <source>Place Contacts &amp;Automatically</source>
        <translation>&amp;Placer les contacts automatiquement</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aid&amp;e</translation>
    </message>
    <message>
        <source>&amp;About TriGrasp</source>
        <translation>À &amp;propos de TriGrasp</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>À propos de &amp;Qt</translation>
    </message>
    <message>
        <source>About TriGrasp</source>
        <translation>À propos de TriGrasp</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;Fingertip forces of three-fingered robot grasps: the grasp matrix and its internal forces, the manipulation force, the object&apos;s displacement, and the smallest squeeze that keeps every fingertip force inside its friction cone.&lt;/p&gt;&lt;p&gt;Method: Y. C. Park and G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;Built with Qt %2, Eigen, NLopt, assimp and Bullet.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;Forces aux bouts des doigts des prises robotiques à trois doigts : la matrice de prise et ses forces internes, la force de manipulation, le déplacement de l’objet et le plus petit serrage qui garde chaque force dans son cône de frottement.&lt;/p&gt;&lt;p&gt;Méthode : Y. C. Park et G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;Construit avec Qt %2, Eigen, NLopt, assimp et Bullet.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json);;Meshes (%1);;All files (*)</source>
        <translation>Scènes TriGrasp (*.trigrasp.json);;Maillages (%1);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Opened %1: %2</source>
        <extracomment>%1 a file name, %2 what was noticed while opening it</extracomment>
        <translation>%1 ouvert : %2</translation>
    </message>
    <message>
        <source>Opened with warnings</source>
        <translation>Ouvert avec des avertissements</translation>
    </message>
    <message>
        <source>%1 was opened, with these warnings:</source>
        <translation>%1 a été ouvert, avec ces avertissements :</translation>
    </message>
    <message>
        <source>Undo</source>
        <extracomment>the Undo tool bar button; its tooltip names the edit</extracomment>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Redo</source>
        <extracomment>the Redo tool bar button; its tooltip names the edit</extracomment>
        <translation>Rétablir</translation>
    </message>
    <message>
        <source>&amp;Legend Explanations</source>
        <translation>Explications de la &amp;légende</translation>
    </message>
    <message>
        <source>Move Hand</source>
        <extracomment>drag the scene&apos;s hand by its base (Shift: turn it)</extracomment>
        <translation>Déplacer la main</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Articulations</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>Qualité</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::QualityTools</name>
    <message>
        <source>Quality &amp;Map</source>
        <translation>Carte de &amp;qualité</translation>
    </message>
    <message>
        <source>Colour the surface by the measure the dragged contact would give there</source>
        <translation>Colorer la surface selon la mesure que le contact déplacé y donnerait</translation>
    </message>
    <message>
        <source>Quality Map Mea&amp;sure</source>
        <translation>Me&amp;sure de la carte de qualité</translation>
    </message>
    <message>
        <source>%1 (slow)</source>
        <translation>%1 (lent)</translation>
    </message>
    <message>
        <source>Apply found grasp</source>
        <translation>Appliquer la prise trouvée</translation>
    </message>
    <message>
        <source>&amp;Find Grasps…</source>
        <translation>&amp;Trouver des prises…</translation>
    </message>
    <message>
        <source>Search the surface for the best grasps by a quality measure and apply one</source>
        <translation>Chercher sur la surface les meilleures prises selon une mesure de qualité et en appliquer une</translation>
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
        <translation>Aucun fichier récent</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>Vider la liste</translation>
    </message>
</context>
<context>
    <name>trigrasp::grasp</name>
    <message>
        <source>%1: expected finite numbers, got %2</source>
        <translation>%1 : nombres finis attendus, reçu %2</translation>
    </message>
    <message>
        <source>%1: expected a non-zero vector, got %2</source>
        <translation>%1 : vecteur non nul attendu, reçu %2</translation>
    </message>
    <message>
        <source>%1: expected points whose distances a double can hold, got points too far apart (their squared distances overflow)</source>
        <translation>%1 : points attendus à des distances représentables par un double, reçu des points trop éloignés les uns des autres (le carré de leurs distances déborde)</translation>
    </message>
    <message>
        <source>%1: expected three non-collinear, distinct points, got collinear or coincident ones (2*area/longest_edge^2 = %2, needs &gt; %3)</source>
        <extracomment>%2 and %3 are numbers; 2*area/longest_edge^2 is a formula, keep it as it is.</extracomment>
        <translation>%1 : trois points distincts et non alignés attendus, reçu des points alignés ou confondus (2*area/longest_edge^2 = %2, il faut &gt; %3)</translation>
    </message>
    <message>
        <source>%1: expected points between %2 and %3 m apart, got a longest distance of %4 m</source>
        <translation>%1 : points distants de %2 à %3 m attendus, reçu une plus grande distance de %4 m</translation>
    </message>
    <message>
        <source>%1: expected a finite number &gt; 0, got %2</source>
        <translation>%1 : nombre fini &gt; 0 attendu, reçu %2</translation>
    </message>
    <message>
        <source>%1: expected a number in (0, 1), got %2</source>
        <translation>%1 : nombre dans (0, 1) attendu, reçu %2</translation>
    </message>
    <message>
        <source>%1: expected a finite force &gt; 0 N, got %2</source>
        <translation>%1 : force finie &gt; 0 N attendue, reçu %2</translation>
    </message>
    <message>
        <source>no internal force lies inside all three grasp cones (sf^2*mu0 = %1)</source>
        <extracomment>The grasp cones are the friction cones narrowed twice by the safety factor sf (sf^2*mu0 is a formula).</extracomment>
        <translation>aucune force interne ne se trouve dans les trois cônes de préhension (sf^2*mu0 = %1)</translation>
    </message>
    <message>
        <source>%1: expected finite numbers</source>
        <translation>%1 : nombres finis attendus</translation>
    </message>
    <message>
        <source>%1: expected a non-zero internal force, got all zeros</source>
        <translation>%1 : force interne non nulle attendue, reçu uniquement des zéros</translation>
    </message>
    <message>
        <source>%1: expected an internal force (W Fg = 0), got net force %2 N and net moment %3 N m</source>
        <extracomment>W Fg = 0 is a formula (the grasp matrix times the grasping force); N m is newton metres.</extracomment>
        <translation>%1 : force interne (W Fg = 0) attendue, reçu une force résultante de %2 N et un moment résultant de %3 N m</translation>
    </message>
    <message>
        <source>%1: expected a force strictly inside the safety cone (sf*mu0 = %2) of contact %3, got margin %4 N</source>
        <translation>%1 : force strictement à l’intérieur du cône de sécurité (sf*mu0 = %2) du contact %3 attendue, reçu une marge de %4 N</translation>
    </message>
    <message>
        <source>the fingertips slip: their distances changed by %1 mm</source>
        <extracomment>The fingertips no longer move rigidly with the object; %1 is the largest change of a distance between two of them.</extracomment>
        <translation>les bouts des doigts glissent : leurs distances ont changé de %1 mm</translation>
    </message>
    <message>
        <source>no finite k: the input is not finite</source>
        <translation>aucun k fini : l’entrée n’est pas finie</translation>
    </message>
    <message>
        <source>no finite k at finger %1: no squeeze puts its force in the safety cone</source>
        <extracomment>k is the squeeze (the internal force&apos;s scale); the safety cone is the friction cone narrowed by the safety factor.</extracomment>
        <translation>aucun k fini au doigt %1 : aucun serrage ne place sa force dans le cône de sécurité</translation>
    </message>
    <message>
        <source>the fingertips lie on one line (collinear or coincident): no force can hold the object</source>
        <translation>les bouts des doigts sont alignés (colinéaires ou confondus) : aucune force ne peut tenir l’objet</translation>
    </message>
    <message>
        <source>the forces or distances are too large or too small to compute with: the squares and products of this step&apos;s forces and lengths leave the double range (forces above about 1e150 N, or lengths outside about 1e-75 to 1e75 m)</source>
        <extracomment>&apos;double range&apos;: the range of the computer&apos;s double-precision numbers.</extracomment>
        <translation>les forces ou les distances sont trop grandes ou trop petites pour le calcul : les carrés et produits des forces et longueurs de ce pas sortent de la plage des double (forces au-delà d’environ 1e150 N, ou longueurs hors d’environ 1e-75 à 1e75 m)</translation>
    </message>
    <message>
        <source>finger %1 needs %2 N, its limit is %3 N</source>
        <translation>le doigt %1 a besoin de %2 N, sa limite est %3 N</translation>
    </message>
    <message>
        <source>%1; finger %2: its cone axis leaves the contact plane by %3 degrees, more than the cone half-angle of %4 degrees, and internal forces lie in that plane</source>
        <translation>%1 ; doigt %2 : l’axe de son cône s’écarte de %3 degrés du plan des contacts, plus que le demi-angle du cône, de %4 degrés, et les forces internes sont dans ce plan</translation>
    </message>
    <message>
        <source>%1; finger %2 fails worst (best margin %3 per unit normal force): every cone axis is within its half-angle (%4 degrees) of the contact plane (at most %5 degrees out of it), but no squeeze along the lines between the contacts points into all three cones at once</source>
        <translation>%1 ; le doigt %2 échoue le plus nettement (meilleure marge %3 par unité de force normale) : chaque axe de cône est à moins de son demi-angle (%4 degrés) du plan des contacts (au plus %5 degrés en dehors), mais aucun serrage le long des droites joignant les contacts ne pointe à la fois dans les trois cônes</translation>
    </message>
</context>
<context>
    <name>trigrasp::hand</name>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1 : %2 : %3</translation>
    </message>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>un tableau</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>un objet</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>rien</translation>
    </message>
    <message>
        <source>expected a non-empty string, got %1</source>
        <translation>chaîne non vide attendue, reçu %1</translation>
    </message>
    <message>
        <source>expected a number of at least 0, got %1</source>
        <translation>nombre d’au moins 0 attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>nombre positif attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected a whole number from %1 to %2, got %3</source>
        <translation>nombre entier de %1 à %2 attendu, reçu %3</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>objet attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected 1 or -1, got %1</source>
        <translation>1 ou -1 attendu, reçu %1</translation>
    </message>
    <message>
        <source>%1: not valid JSON at character %2: %3</source>
        <translation>%1 : JSON invalide au caractère %2 : %3</translation>
    </message>
    <message>
        <source>expected &quot;trigrasp.hand/1&quot;, got %1</source>
        <translation>« trigrasp.hand/1 » attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected an array of 3 fingers, got %1</source>
        <translation>tableau de 3 doigts attendu, reçu %1</translation>
    </message>
    <message>
        <source>the ID %1 is another joint&apos;s too</source>
        <translation>l’ID %1 est aussi celui d’une autre articulation</translation>
    </message>
    <message>
        <source>%1: servos.%2: not a moving joint of %3</source>
        <translation>%1 : servos.%2 : pas une articulation mobile de %3</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos; is neither revolute, continuous, prismatic nor fixed (floating and planar joints are not supported)</source>
        <translation>%1 : l’articulation « %2 » n’est ni revolute, ni continuous, ni prismatic, ni fixed (les articulations floating et planar ne sont pas prises en charge)</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its origin is not finite</source>
        <translation>%1 : articulation « %2 » : son origine n’est pas finie</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected an axis of nonzero length, got %3</source>
        <translation>%1 : articulation « %2 » : axe de longueur non nulle attendu, reçu %3</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected finite limits, got lower %3 and upper %4</source>
        <translation>%1 : articulation « %2 » : limites finies attendues, reçu inférieure %3 et supérieure %4</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its lower limit %3 is above its upper limit %4</source>
        <translation>%1 : articulation « %2 » : sa limite inférieure %3 dépasse sa limite supérieure %4</translation>
    </message>
    <message>
        <source>%1: torque_limits names &apos;%2&apos;, which is not a moving joint of the URDF</source>
        <translation>%1 : torque_limits nomme « %2 », qui n’est pas une articulation mobile de l’URDF</translation>
    </message>
    <message>
        <source>%1: link &apos;%2&apos; names the mesh &apos;%3&apos;, which is not a file (looked for %4)</source>
        <translation>%1 : le segment « %2 » nomme le maillage « %3 », qui n’est pas un fichier (cherché : %4)</translation>
    </message>
    <message>
        <source>%1: finger %2: expected a radius of at least 0 m, got %3</source>
        <translation>%1 : doigt %2 : rayon d’au moins 0 m attendu, reçu %3</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is not a link of the URDF</source>
        <translation>%1 : doigt %2 : le segment d’extrémité « %3 » n’est pas un segment de l’URDF</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is the root link, not below it</source>
        <translation>%1 : doigt %2 : le segment d’extrémité « %3 » est le segment racine, pas en dessous</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is finger %4&apos;s too</source>
        <translation>%1 : doigt %2 : le segment d’extrémité « %3 » est aussi celui du doigt %4</translation>
    </message>
    <message>
        <source>%1: finger %2: more than %3 moving joints between the root and &apos;%4&apos;</source>
        <translation>%1 : doigt %2 : plus de %3 articulations mobiles entre la racine et « %4 »</translation>
    </message>
    <message>
        <source>%1: the URDF does not parse: %2</source>
        <translation>%1 : l’URDF ne peut pas être lu : %2</translation>
    </message>
    <message>
        <source>%1: cannot open the file</source>
        <translation>%1 : impossible d’ouvrir le fichier</translation>
    </message>
    <message>
        <source>%1: cannot read the file</source>
        <translation>%1 : impossible de lire le fichier</translation>
    </message>
    <message>
        <source>%1: %2.model: expected one of %3, got &quot;%4&quot;</source>
        <translation>%1 : %2.model : attendu l’un de %3, reçu « %4 »</translation>
    </message>
    <message>
        <source>%1: %2.current_unit_ma: an %3 has no current control, so no current unit</source>
        <translation>%1 : %2.current_unit_ma : un %3 n’a pas de contrôle du courant, donc pas d’unité de courant</translation>
    </message>
    <message>
        <source>%1: servos: the joint %2 of finger %3 has no servo; the DYNAMIXEL backend drives every joint of every finger</source>
        <translation>%1 : servos : l’articulation %2 du doigt %3 n’a pas de servo ; le backend DYNAMIXEL entraîne chaque articulation de chaque doigt</translation>
    </message>
    <message>
        <source>%1: operating_mode: expected 5 (current-based position) or 3 (position), got %2</source>
        <translation>%1 : operating_mode : attendu 5 (position par le courant) ou 3 (position), reçu %2</translation>
    </message>
    <message>
        <source>%1: finger %2: the links above the tip link &apos;%3&apos; form a loop</source>
        <translation>%1 : doigt %2 : les segments au-dessus du segment d’extrémité « %3 » forment une boucle</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CommandSource</name>
    <message>
        <source>no feasible force solution</source>
        <translation>aucune solution de forces réalisable</translation>
    </message>
    <message>
        <source>finger %1 would need %2 N, above its limit of %3 N</source>
        <extracomment>The force (in newtons) a finger would have to apply exceeds the hand&apos;s limit for it.</extracomment>
        <translation>le doigt %1 aurait besoin de %2 N, au-delà de sa limite de %3 N</translation>
    </message>
    <message>
        <source>the force solution is not finite</source>
        <translation>la solution de forces n’est pas finie</translation>
    </message>
    <message>
        <source>waiting for the fingertips to settle</source>
        <extracomment>After the approach the fingers get no force until no fingertip moves any more.</extracomment>
        <translation>attente de l’immobilisation des bouts des doigts</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CsvFile</name>
    <message>
        <source>cannot write the log %1: %2</source>
        <translation>impossible d’écrire le journal %1 : %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlBackend</name>
    <message>
        <source>%1: servos: missing; the DYNAMIXEL backend needs a servo for every finger joint (docs/dynamixel.md)</source>
        <translation>%1 : servos : absent ; le backend DYNAMIXEL a besoin d’un servo pour chaque articulation de doigt (docs/dynamixel.md)</translation>
    </message>
    <message>
        <source>%1: palm down above the contacts, at no height from 1 to 30 cm do the fingers reach all three</source>
        <translation>%1 : paume vers le bas au-dessus des contacts, les doigts n’atteignent les trois à aucune hauteur de 1 à 30 cm</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlPort</name>
    <message>
        <source>baud rate %1: expected %2 to %3 for a DYNAMIXEL bus</source>
        <translation>débit %1 bauds : attendu de %2 à %3 pour un bus DYNAMIXEL</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>impossible d’ouvrir %1 : %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlSession</name>
    <message>
        <source>the port went away: %1</source>
        <translation>le port a disparu : %1</translation>
    </message>
    <message>
        <source>an unknown servo</source>
        <translation>un servo inconnu</translation>
    </message>
    <message>
        <source>servo %1 (joint %2)</source>
        <extracomment>A servo on the DYNAMIXEL bus: its ID and the hand file&apos;s joint it drives.</extracomment>
        <translation>servo %1 (articulation %2)</translation>
    </message>
    <message>
        <source>the hand file names %1 servos: expected 1 to %2</source>
        <translation>le fichier de la main nomme %1 servos : attendu de 1 à %2</translation>
    </message>
    <message>
        <source>%1 is an %2, which has no current control: current-based position control (operating mode 5) needs XM430 servos; set operating_mode 3</source>
        <translation>%1 est un %2, sans contrôle du courant : le contrôle de position par le courant (mode 5) demande des servos XM430 ; mettez operating_mode 3</translation>
    </message>
    <message>
        <source>%1 does not answer a PING</source>
        <translation>%1 ne répond pas à un PING</translation>
    </message>
    <message>
        <source>%1 answers a PING but not the setup</source>
        <translation>%1 répond à un PING mais pas à la configuration</translation>
    </message>
    <message>
        <source>%1 refused a setup step: %2</source>
        <translation>%1 a refusé une étape de configuration : %2</translation>
    </message>
    <message>
        <source>%1 is model %2 (%3), the hand file says %4 (%5)</source>
        <translation>%1 est le modèle %2 (%3), le fichier de la main dit %4 (%5)</translation>
    </message>
    <message>
        <source>%1 reports a hardware error; power it off and on, or reboot it</source>
        <translation>%1 signale une erreur matérielle ; éteignez-le et rallumez-le, ou redémarrez-le</translation>
    </message>
    <message numerus="yes">
        <source>%n servo(s) ready: torque on, bus watchdog %1 ms</source>
        <translation>
            <numerusform>%n servo prêt : couple activé, chien de garde du bus %1 ms</numerusform>
            <numerusform>%n servos prêts : couple activé, chien de garde du bus %1 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>E-stop: goal current 0 and torque off for every servo</source>
        <translation>arrêt d’urgence : courant de consigne 0 et couple coupé pour chaque servo</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>fermé</translation>
    </message>
    <message>
        <source>connecting to the servos</source>
        <translation>connexion aux servos</translation>
    </message>
    <message>
        <source>approaching</source>
        <translation>approche</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>stabilisation</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>transmission</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>maintien</translation>
    </message>
    <message>
        <source>reconnecting to the servos</source>
        <translation>reconnexion aux servos</translation>
    </message>
    <message>
        <source>stopped (E-stop)</source>
        <translation>arrêté (arrêt d’urgence)</translation>
    </message>
    <message>
        <source>%1 missed %2 frames in a row</source>
        <translation>%1 a manqué %2 trames de suite</translation>
    </message>
    <message>
        <source>no complete frame for %1 ms</source>
        <translation>aucune trame complète depuis %1 ms</translation>
    </message>
    <message>
        <source>finger %1 cannot reach its target: goals held</source>
        <translation>le doigt %1 ne peut atteindre sa cible : consignes maintenues</translation>
    </message>
    <message>
        <source>%1 would need %2 A, above its limit of %3 A: positions only</source>
        <translation>%1 demanderait %2 A, au-dessus de sa limite de %3 A : positions seules</translation>
    </message>
    <message>
        <source>the fingers did not reach the grasp and come to rest within %1 s</source>
        <translation>les doigts n’ont pas atteint la prise ni ne se sont immobilisés en %1 s</translation>
    </message>
    <message>
        <source>bit %1</source>
        <translation>bit %1</translation>
    </message>
    <message>
        <source>the alert bit, with no Hardware Error Status bit set</source>
        <translation>le bit d’alerte, sans bit de Hardware Error Status</translation>
    </message>
    <message>
        <source>%1: hardware error (%2): force commands stopped</source>
        <extracomment>%1 names the servo and its joint; %2 the e-manual&apos;s names of its hardware errors.</extracomment>
        <translation>%1 : erreur matérielle (%2) : commandes d’effort arrêtées</translation>
    </message>
    <message>
        <source>%1: goals stopped, connecting again</source>
        <translation>%1 : consignes arrêtées, nouvelle connexion</translation>
    </message>
    <message>
        <source>holding: the servos are back; press Stream to approach and command forces again</source>
        <translation>maintien : les servos sont revenus ; appuyez sur « Diffuser » pour approcher et commander à nouveau des forces</translation>
    </message>
    <message>
        <source>holding: press Stream to approach and command forces</source>
        <translation>maintien : appuyez sur « Diffuser » pour approcher et commander des forces</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::LinkThread</name>
    <message>
        <source>the link runs on its own thread at real-time priority (SCHED_FIFO %1)</source>
        <translation>la liaison tourne dans son propre thread en priorité temps réel (SCHED_FIFO %1)</translation>
    </message>
    <message>
        <source>the link runs on its own thread at nice %1 (no real-time priority: %2)</source>
        <extracomment>nice: the Linux scheduling weight; lower is more CPU time.</extracomment>
        <translation>la liaison tourne dans son propre thread avec nice %1 (pas de priorité temps réel : %2)</translation>
    </message>
    <message>
        <source>the link runs on its own thread at normal priority: the system allows no higher one (%1)</source>
        <translation>la liaison tourne dans son propre thread en priorité normale : le système n’en permet pas de plus haute (%1)</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::SerialLink</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>impossible d’ouvrir %1 : %2</translation>
    </message>
    <message>
        <source>cannot open %1 (as %2): %3</source>
        <extracomment>%1 the port as given, %2 the path opened for it.</extracomment>
        <translation>impossible d’ouvrir %1 (en tant que %2) : %3</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::Session</name>
    <message>
        <source>closed</source>
        <translation>fermée</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>connexion</translation>
    </message>
    <message>
        <source>approaching</source>
        <extracomment>Fingers moving to the planned grasp before any force is commanded.</extracomment>
        <translation>approche</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>diffusion</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>maintien</translation>
    </message>
    <message>
        <source>emergency stopped</source>
        <translation>arrêt d’urgence</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>reconnexion</translation>
    </message>
    <message>
        <source>waiting for the port</source>
        <translation>attente du port</translation>
    </message>
    <message>
        <source>rate must be a positive number of commands per second, got %1</source>
        <translation>la fréquence doit être un nombre positif de commandes par seconde, reçu %1</translation>
    </message>
    <message>
        <source>rate lowered from %1 Hz to %2 Hz: at %3 baud one direction carries at most %2 frames of 84 bytes per second (10 bits per byte)</source>
        <extracomment>Frames of the hand link; &quot;baud&quot; is the serial line speed in bits per second.</extracomment>
        <translation>fréquence abaissée de %1 Hz à %2 Hz : à %3 bauds, un sens transporte au plus %2 trames de 84 octets par seconde (10 bits par octet)</translation>
    </message>
    <message>
        <source>emergency stop: the port is not open, no ESTOP could be sent</source>
        <translation>arrêt d’urgence : le port n’est pas ouvert, aucun ESTOP n’a pu être envoyé</translation>
    </message>
    <message>
        <source>emergency stop sent: the hand relaxes and stays relaxed until the next HELLO</source>
        <translation>arrêt d’urgence envoyé : la main se relâche et reste relâchée jusqu’au prochain HELLO</translation>
    </message>
    <message>
        <source>lost the port %1 (%2): stopped commanding; reopening it every %3 ms</source>
        <translation>port %1 perdu (%2) : commandes arrêtées ; réouverture toutes les %3 ms</translation>
    </message>
    <message>
        <source>the hand acknowledged the emergency stop</source>
        <translation>la main a confirmé l’arrêt d’urgence</translation>
    </message>
    <message>
        <source>the hand reports error %1: %2</source>
        <translation>la main signale l’erreur %1 : %2</translation>
    </message>
    <message>
        <source>the hand speaks protocol version %1, expected %2</source>
        <translation>la main parle la version de protocole %1, %2 attendue</translation>
    </message>
    <message>
        <source>the hand reports %1 fingers, expected 3</source>
        <translation>la main signale %1 doigts, 3 attendus</translation>
    </message>
    <message>
        <source>the hand reports max_force %1 N for finger %2, expected a positive number</source>
        <extracomment>max_force is the largest force (newtons) a finger may be commanded to apply.</extracomment>
        <translation>la main signale max_force %1 N pour le doigt %2, nombre positif attendu</translation>
    </message>
    <message>
        <source>connected to %1 (max force %2, %3, %4 N); %5</source>
        <extracomment>The fingers first move to the planned grasp with zero force.</extracomment>
        <translation>connecté à %1 (force max. %2, %3, %4 N) ; %5</translation>
    </message>
    <message>
        <source>an unnamed hand</source>
        <translation>une main sans nom</translation>
    </message>
    <message>
        <source>approaching the grasp at %1 Hz</source>
        <translation>approche de la prise à %1 Hz</translation>
    </message>
    <message>
        <source>holding until asked to stream</source>
        <translation>maintien jusqu’à la demande de diffusion</translation>
    </message>
    <message>
        <source>the hand&apos;s watchdog tripped: it got no frame for 100 ms and relaxed</source>
        <translation>le chien de garde de la main s’est déclenché : aucune trame pendant 100 ms, elle s’est relâchée</translation>
    </message>
    <message>
        <source>the hand refused a command above its force limit</source>
        <translation>la main a refusé une commande au-delà de sa limite de force</translation>
    </message>
    <message>
        <source>force solution feasible again: commanding forces</source>
        <translation>solution de forces à nouveau réalisable : envoi des forces</translation>
    </message>
    <message>
        <source>not sending forces, staying on HEARTBEAT: %1</source>
        <translation>aucune force envoyée, maintien de HEARTBEAT : %1</translation>
    </message>
    <message>
        <source>approach failed: after %1 s finger %2 is still %3 mm from its target (tolerance %4 mm); not commanding forces</source>
        <translation>échec de l’approche : après %1 s, le doigt %2 est encore à %3 mm de sa cible (tolérance %4 mm) ; aucune force envoyée</translation>
    </message>
    <message>
        <source>incompatible hand</source>
        <extracomment>The hand answered but speaks another protocol version, has another finger count or bad force limits.</extracomment>
        <translation>main incompatible</translation>
    </message>
    <message>
        <source>not streaming: %1</source>
        <translation>pas de diffusion : %1</translation>
    </message>
    <message>
        <source>TELEMETRY fingertip positions are finite again</source>
        <translation>les positions des bouts de doigts de la TELEMETRY sont de nouveau finies</translation>
    </message>
    <message>
        <source>TELEMETRY finger %1 %2 is %3: expected finite fingertip positions (m); ignoring such frames and sending no forces until they are finite</source>
        <extracomment>%1 finger number, %2 coordinate (x, y or z), %3 NaN, +inf or -inf.</extracomment>
        <translation>TELEMETRY doigt %1 %2 vaut %3 : positions de bouts de doigts finies attendues (m) ; ces trames sont ignorées et aucune force n’est envoyée tant qu’elles ne sont pas finies</translation>
    </message>
    <message>
        <source>approach done: every fingertip within %1 mm of its target</source>
        <translation>approche terminée : chaque bout de doigt est à moins de %1 mm de sa cible</translation>
    </message>
    <message>
        <source>no hand answered: %1 HELLO frames %2 ms apart on %3 got no HELLO_ACK</source>
        <translation>aucune main n’a répondu : %1 trames HELLO espacées de %2 ms sur %3 sans HELLO_ACK</translation>
    </message>
    <message>
        <source>%1; still trying</source>
        <translation>%1 ; nouvel essai</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>envoi des forces</translation>
    </message>
    <message>
        <source>the line drains again: commanding resumes (%1 COMMAND frames skipped so far)</source>
        <translation>la ligne se vide de nouveau : les commandes reprennent (%1 trames COMMAND sautées jusqu’ici)</translation>
    </message>
    <message>
        <source>the line is not draining: the previous frame has not left the host, so COMMAND frames are skipped rather than sent late</source>
        <translation>la ligne ne se vide pas : la trame précédente n’a pas quitté l’hôte, les trames COMMAND sont donc sautées plutôt qu’envoyées en retard</translation>
    </message>
    <message>
        <source>settling</source>
        <extracomment>After the approach: the fingers hold the targets with zero force until they stop moving.</extracomment>
        <translation>immobilisation</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms</source>
        <translation>bouts des doigts immobiles après %1 ms</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms: %2</source>
        <translation>bouts des doigts immobiles après %1 ms : %2</translation>
    </message>
    <message>
        <source>approach failed: after %1 s the fingertips have not settled: finger %2 still moved %3 mm between two TELEMETRY frames (settle tolerance %4 mm); not commanding forces</source>
        <extracomment>Settle tolerance: how far a fingertip may move between two TELEMETRY frames and count as at rest.</extracomment>
        <translation>échec de l’approche : après %1 s les bouts des doigts ne sont pas immobiles : le doigt %2 a encore bougé de %3 mm entre deux trames TELEMETRY (tolérance d’immobilité %4 mm) ; aucune force n’est commandée</translation>
    </message>
    <message>
        <source>held after the lost link: heartbeats only, no force until asked to stream again</source>
        <translation>maintien après la liaison perdue : battements seulement, aucune force jusqu’à une nouvelle demande de diffusion</translation>
    </message>
    <message>
        <source>the hand relaxed on its own (status 0x%1): re-arming it with HELLO, then holding without forces until asked to stream again</source>
        <translation>la main s’est relâchée d’elle-même (état 0x%1) : réarmement avec HELLO, puis maintien sans forces jusqu’à une nouvelle demande de diffusion</translation>
    </message>
    <message>
        <source>the port %1 is back: a HELLO, then holding without forces until asked to stream again</source>
        <extracomment>It may be another hand, or the same one after a power cycle: it gets no force until the user asks.</extracomment>
        <translation>le port %1 est revenu : un HELLO, puis maintien sans forces jusqu’à une nouvelle demande de diffusion</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding and sent ESTOP; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>aucune TELEMETRY depuis %1 ms : commandes arrêtées et ESTOP envoyé ; reconnexion avec HELLO, puis maintien sans forces jusqu’à une nouvelle demande de diffusion</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>aucune TELEMETRY depuis %1 ms : commandes arrêtées ; reconnexion avec HELLO, puis maintien sans forces jusqu’à une nouvelle demande de diffusion</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TeleopLoop</name>
    <message>
        <source>grasp taken at the measured fingertips (largest offset from the plan: finger %1, %2 mm)</source>
        <extracomment>The grasp is rebuilt where the fingertips came to rest; the offset is the largest distance from the planned fingertip.</extracomment>
        <translation>prise adoptée aux bouts des doigts mesurés (plus grand écart au plan : doigt %1, %2 mm)</translation>
    </message>
    <message>
        <source>the initial grasp is not feasible at the measured fingertips: %1</source>
        <extracomment>The grasp rebuilt where the fingertips came to rest is invalid or has no feasible grasping force; %1 says why.</extracomment>
        <translation>la prise initiale n’est pas réalisable aux bouts des doigts mesurés : %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TtyPort</name>
    <message>
        <source>another program has it open (locked)</source>
        <translation>un autre programme l’a ouvert (verrouillé)</translation>
    </message>
    <message>
        <source>not a serial port or terminal</source>
        <translation>ni un port série ni un terminal</translation>
    </message>
    <message>
        <source>the device hung up</source>
        <translation>le périphérique a coupé la connexion</translation>
    </message>
    <message>
        <source>cannot set it to %1 baud, 8N1: %2</source>
        <translation>impossible de le régler à %1 bauds, 8N1 : %2</translation>
    </message>
</context>
<context>
    <name>trigrasp::json</name>
    <message>
        <source>expected a finite number, got the literal %1</source>
        <translation>nombre fini attendu, reçu le littéral %1</translation>
    </message>
    <message>
        <source>expected a JSON number, got %1</source>
        <translation>nombre JSON attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1, beyond the largest double</source>
        <translation>nombre fini attendu, reçu %1, au-delà du plus grand double</translation>
    </message>
    <message>
        <source>expected a number a double can hold, got %1, nearer to zero than the smallest double</source>
        <translation>nombre représentable en double attendu, reçu %1, plus proche de zéro que le plus petit double</translation>
    </message>
    <message>
        <source>expected each key once in an object, got it twice</source>
        <translation>chaque clé une seule fois par objet attendue, reçue deux fois</translation>
    </message>
    <message>
        <source>expected valid JSON, got %1 at line %2, column %3</source>
        <translation>JSON valide attendu, reçu %1 à la ligne %2, colonne %3</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <extracomment>A field of a JSON document (&quot;friction.mu0&quot;), then what is wrong with it.</extracomment>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>1 entry</source>
        <translation>1 entrée</translation>
    </message>
    <message>
        <source>%1 entries</source>
        <translation>%1 entrées</translation>
    </message>
    <message>
        <source>an empty array</source>
        <translation>un tableau vide</translation>
    </message>
    <message>
        <source>an array of %1</source>
        <translation>un tableau de %1</translation>
    </message>
    <message>
        <source>1 number</source>
        <translation>1 nombre</translation>
    </message>
    <message>
        <source>%1 numbers</source>
        <translation>%1 nombres</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>un objet</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>rien</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>nombre attendu, reçu : %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1</source>
        <translation>nombre fini attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>nombre positif attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>true ou false attendu, reçu : %1</translation>
    </message>
    <message>
        <source>expected an array of 3 numbers, got %1</source>
        <translation>tableau de 3 nombres attendu, reçu : %1</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>objet attendu, reçu : %1</translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation>tableau attendu, reçu : %1</translation>
    </message>
    <message>
        <source>expected %1 entries, got %2</source>
        <translation>%1 entrées attendues, %2 reçues</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <extracomment>%1 names what the field holds (&quot;an array of 3 contacts&quot;).</extracomment>
        <translation>%1 attendu, reçu : %2</translation>
    </message>
    <message>
        <source>expected one of the keys %1, got an unknown key</source>
        <extracomment>%1 lists the keys the object may have.</extracomment>
        <translation>une des clés %1 attendue, reçu une clé inconnue</translation>
    </message>
    <message>
        <source>3 fingertip positions [x, y, z]</source>
        <translation>3 positions de bouts des doigts [x, y, z]</translation>
    </message>
    <message>
        <source>an array of 6 numbers [Fx, Fy, Fz, Mx, My, Mz]</source>
        <translation>un tableau de 6 nombres [Fx, Fy, Fz, Mx, My, Mz]</translation>
    </message>
    <message>
        <source>expected a JSON object, got no text</source>
        <translation>objet JSON attendu, reçu aucun texte</translation>
    </message>
    <message>
        <source>expected a JSON object, got %1</source>
        <translation>objet JSON attendu, reçu %1</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <extracomment>A syntax error, then the field where it is.</extracomment>
        <translation>%1 (dans %2)</translation>
    </message>
    <message>
        <source>expected a JSON object, got an array</source>
        <translation>objet JSON attendu, reçu un tableau</translation>
    </message>
    <message>
        <source>an array of 3 forces in newtons</source>
        <translation>un tableau de 3 forces en newtons</translation>
    </message>
    <message>
        <source>3 contacts</source>
        <translation>3 contacts</translation>
    </message>
    <message>
        <source>3 forces [fx, fy, fz]</source>
        <translation>3 forces [fx, fy, fz]</translation>
    </message>
</context>
<context>
    <name>trigrasp::quality</name>
    <message>
        <source>edges: expected an integer from %1 to %2, got %3</source>
        <translation>arêtes : entier de %1 à %2 attendu, reçu %3</translation>
    </message>
    <message>
        <source>robust samples: expected at least 1, got %1</source>
        <translation>échantillons robustes : au moins 1 attendu, reçu %1</translation>
    </message>
    <message>
        <source>dmu: expected a number from 0 up to mu (%1), not included, got %2</source>
        <translation>dmu : nombre de 0 jusqu&apos;à mu (%1) exclu attendu, reçu %2</translation>
    </message>
    <message>
        <source>dpos: expected a finite length &gt;= 0, got %1</source>
        <translation>dpos : longueur finie &gt;= 0 attendue, reçu %1</translation>
    </message>
    <message>
        <source>surface samples: expected a mesh with a positive finite area and a count &gt;= 0, got area %1 and count %2</source>
        <translation>échantillons de surface : maillage d&apos;aire finie positive et nombre &gt;= 0 attendus, reçu aire %1 et nombre %2</translation>
    </message>
    <message>
        <source>synthesis: expected at least one grasp to keep, three samples and a keep fraction in [0, 1], got %1 grasps, %2 samples and %3</source>
        <translation>synthèse : au moins une prise à garder, trois échantillons et une fraction dans [0, 1] attendus, reçu %1 prises, %2 échantillons et %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite non-zero vector, got %3</source>
        <translation>contact %1 %2 : vecteur fini non nul attendu, reçu %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite vector, got %3</source>
        <translation>contact %1 %2 : vecteur fini attendu, reçu %3</translation>
    </message>
    <message>
        <source>%1: expected a positive finite number, got %2</source>
        <translation>%1 : nombre fini positif attendu, reçu %2</translation>
    </message>
    <message>
        <source>centre of mass: expected a finite vector, got %1</source>
        <translation>centre de masse : vecteur fini attendu, reçu %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::scene</name>
    <message>
        <source>the mesh is not closed: volume, centre of mass and inertia are those of the surface closed by its origin cones, not of a solid</source>
        <extracomment>The origin cones: the volume is summed over cones from the origin to each triangle.</extracomment>
        <translation>le maillage n’est pas fermé : le volume, le centre de masse et l’inertie sont ceux de la surface fermée par ses cônes issus de l’origine, non ceux d’un solide</translation>
    </message>
    <message>
        <source>the mesh encloses no volume: no centre of mass or inertia</source>
        <translation>le maillage n’enferme aucun volume : ni centre de masse ni inertie</translation>
    </message>
    <message>
        <source>the mesh encloses a negative volume: it is wound inward</source>
        <translation>le maillage enferme un volume négatif : il est orienté vers l’intérieur</translation>
    </message>
    <message>
        <source>dropped %1 of %2 triangles with a NaN or infinite coordinate</source>
        <translation>%1 triangles sur %2 écartés pour une coordonnée NaN ou infinie</translation>
    </message>
    <message>
        <source>dropped %1 of %2 degenerate triangles (zero area)</source>
        <translation>%1 triangles dégénérés (aire nulle) sur %2 écartés</translation>
    </message>
    <message>
        <source>the mesh is open (%1 boundary edges): volume, centre of mass and inertia are not those of a solid</source>
        <translation>le maillage est ouvert (%1 arêtes de bord) : le volume, le centre de masse et l’inertie ne sont pas ceux d’un solide</translation>
    </message>
    <message>
        <source>%1 non-manifold edges (shared by three or more triangles): mass properties are unreliable</source>
        <translation>%1 arêtes non manifold (partagées par trois triangles ou plus) : les propriétés de masse ne sont pas fiables</translation>
    </message>
    <message>
        <source>the surface has no consistent winding: mass properties are unreliable</source>
        <translation>la surface n’a pas d’orientation cohérente : les propriétés de masse ne sont pas fiables</translation>
    </message>
    <message>
        <source>re-wound %1 triangles to a consistent outward winding</source>
        <translation>%1 triangles réorientés pour une orientation cohérente vers l’extérieur</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: no such file</source>
        <translation>impossible d’ouvrir le maillage &apos;%1&apos; : fichier inexistant</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: not a regular file</source>
        <translation>impossible d’ouvrir le maillage &apos;%1&apos; : ce n’est pas un fichier ordinaire</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: the file is empty (0 bytes)</source>
        <translation>impossible de lire le maillage &apos;%1&apos; : le fichier est vide (0 octet)</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a mesh file extension (%2), got %3</source>
        <extracomment>%2 lists file extensions, %3 the file&apos;s own (&apos;.txt&apos;) or &quot;no extension&quot;.</extracomment>
        <translation>impossible de lire le maillage &apos;%1&apos; : extension de fichier de maillage attendue (%2), reçu %3</translation>
    </message>
    <message>
        <source>&apos;no extension&apos;</source>
        <translation>&apos;sans extension&apos;</translation>
    </message>
    <message>
        <source>%1: expected a finite positive number, got %2</source>
        <translation>%1 : nombre positif fini attendu, reçu %2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: %2</source>
        <extracomment>%2 is the importer&apos;s own message.</extracomment>
        <translation>impossible de lire le maillage &apos;%1&apos; : %2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a valid .%2 file, assimp says: %3</source>
        <extracomment>%2 is a file extension; %3 the importer&apos;s (assimp&apos;s) own message.</extracomment>
        <translation>impossible de lire le maillage &apos;%1&apos; : fichier .%2 valide attendu, assimp indique : %3</translation>
    </message>
    <message>
        <source>expected at least one usable triangle, got none</source>
        <translation>au moins un triangle utilisable attendu, aucun reçu</translation>
    </message>
    <message>
        <source>%1 (all %2 were degenerate or non-finite)</source>
        <translation>%1 (les %2 étaient tous dégénérés ou non finis)</translation>
    </message>
    <message>
        <source>%1 (%2 points/lines ignored)</source>
        <translation>%1 (%2 points/lignes ignorés)</translation>
    </message>
    <message>
        <source>cannot use mesh &apos;%1&apos;: %2</source>
        <translation>impossible d’utiliser le maillage &apos;%1&apos; : %2</translation>
    </message>
    <message>
        <source>dropped %1 triangles whose vertex indices are out of range</source>
        <translation>%1 triangles écartés car leurs indices de sommets sont hors limites</translation>
    </message>
    <message>
        <source>ignored %1 point and line primitives</source>
        <translation>%1 primitives de points et de lignes ignorées</translation>
    </message>
    <message>
        <source>loading cancelled</source>
        <translation>chargement annulé</translation>
    </message>
    <message>
        <source>automatic contacts: the ray at %1 degrees misses the object</source>
        <translation>contacts automatiques : le rayon à %1 degrés manque l’objet</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>expected [x, y, z, angle_rad], got %1</source>
        <translation>[x, y, z, angle_rad] attendu, reçu : %1</translation>
    </message>
    <message>
        <source>expected a non-zero axis, got %1</source>
        <translation>axe non nul attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected a scene document (a JSON object), got %1</source>
        <translation>document de scène (un objet JSON) attendu, reçu : %1</translation>
    </message>
    <message>
        <source>an empty file</source>
        <translation>un fichier vide</translation>
    </message>
    <message>
        <source>only white space</source>
        <translation>uniquement des espaces</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level, got an array</source>
        <translation>objet JSON attendu au niveau supérieur, reçu un tableau</translation>
    </message>
    <message>
        <source>the file is %1, written by a newer TriGrasp; this one reads %2 only</source>
        <translation>le fichier est au format %1, écrit par un TriGrasp plus récent ; cette version ne lit que %2</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <translation>%1 attendu, reçu : %2</translation>
    </message>
    <message>
        <source>expected a file path, got %1</source>
        <translation>chemin de fichier attendu, reçu : %1</translation>
    </message>
    <message>
        <source>expected a positive scale, got %1</source>
        <translation>échelle positive attendue, reçu %1</translation>
    </message>
    <message>
        <source>expected a non-zero normal, got %1</source>
        <translation>normale non nulle attendue, reçu %1</translation>
    </message>
    <message>
        <source>expected a number strictly between 0 and 1, got %1</source>
        <translation>nombre strictement compris entre 0 et 1 attendu, reçu %1</translation>
    </message>
    <message>
        <source>expected at least twice capsule_radius, %1, got %2 (radius %3)</source>
        <extracomment>capsule_radius is a field name of the scene file.</extracomment>
        <translation>au moins deux fois capsule_radius attendu, soit %1, reçu %2 (rayon %3)</translation>
    </message>
    <message>
        <source>expected three positive numbers, got %1</source>
        <translation>trois nombres positifs attendus, reçu %1</translation>
    </message>
    <message>
        <source>cannot open scene &apos;%1&apos;: %2</source>
        <extracomment>%2 is the system&apos;s reason.</extracomment>
        <translation>impossible d’ouvrir la scène &apos;%1&apos; : %2</translation>
    </message>
    <message>
        <source>cannot write scene &apos;%1&apos;: %2</source>
        <translation>impossible d’écrire la scène &apos;%1&apos; : %2</translation>
    </message>
    <message>
        <source>an array of 3 contacts</source>
        <translation>un tableau de 3 contacts</translation>
    </message>
    <message>
        <source>the grasp fails at the object&apos;s pose</source>
        <translation>la prise échoue dans la pose de l’objet</translation>
    </message>
    <message>
        <source>finger %1 (%2.position): expected a point on the surface (within %3 m, %4% of the object&apos;s size), got one %5 m from it</source>
        <translation>doigt %1 (%2.position) : point sur la surface attendu (à moins de %3 m, soit %4% de la taille de l’objet), reçu un point à %5 m de celle-ci</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal pointing into the object, got one pointing out of it (%3 degrees from the surface normal)</source>
        <translation>doigt %1 (%2.normal) : normale pointant vers l’intérieur de l’objet attendue, reçu une normale pointant vers l’extérieur (à %3 degrés de la normale à la surface)</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal within %3 degrees of the surface normal, got one %4 degrees from it</source>
        <translation>doigt %1 (%2.normal) : normale à moins de %3 degrés de la normale à la surface attendue, reçu une normale à %4 degrés de celle-ci</translation>
    </message>
    <message>
        <source>expected an angle from 0 to 180 degrees, got %1</source>
        <translation>angle de 0 à 180 degrés attendu, reçu %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ClassroomPanel</name>
    <message>
        <source>Inputs</source>
        <translation>Entrées</translation>
    </message>
    <message>
        <source>Numbers</source>
        <translation>Valeurs</translation>
    </message>
    <message>
        <source>◀ Previous</source>
        <translation>◀ Précédent</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>Suivant ▶</translation>
    </message>
    <message>
        <source>Projector mode</source>
        <translation>Mode projecteur</translation>
    </message>
    <message>
        <source>Step through</source>
        <translation>Pas à pas</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ComparisonsView</name>
    <message>
        <source>Quantity</source>
        <translation>Grandeur</translation>
    </message>
    <message>
        <source>Exact / closed form</source>
        <translation>Exacte / forme close</translation>
    </message>
    <message>
        <source>Paper literal / full optimum</source>
        <translation>Littéral de l’article / optimum complet</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>Différence</translation>
    </message>
    <message>
        <source>Stage</source>
        <extracomment>multiplications / additions, as in the paper&apos;s Table 1</extracomment>
        <translation>Étape</translation>
    </message>
    <message>
        <source>Measured (mul / add)</source>
        <translation>Mesuré (mult. / add.)</translation>
    </message>
    <message>
        <source>Paper Table 1 (mul / add)</source>
        <translation>Tableau 1 de l’article (mult. / add.)</translation>
    </message>
    <message>
        <source>The paper&apos;s literal variants and the full optimum, for the current state</source>
        <translation>Les variantes littérales de l’article et l’optimum complet, pour l’état actuel</translation>
    </message>
    <message>
        <source>Operation counts per frame, measured on a counting scalar</source>
        <translation>Nombre d’opérations par image, mesuré avec un scalaire compteur</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation>indisponible</translation>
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
        <translation>diffèrent</translation>
    </message>
    <message>
        <source>agree</source>
        <translation>concordent</translation>
    </message>
    <message>
        <source>squeeze |Nλ| (N), closed form vs full optimum</source>
        <extracomment>squeeze: the magnitude of the internal force |N lambda|, newtons</extracomment>
        <translation>serrage |Nλ| (N), forme close contre optimum complet</translation>
    </message>
    <message>
        <source>not converged</source>
        <translation>non convergé</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>|fm%1| (N), eq 13 vs reduced eqs 21–24</source>
        <extracomment>fm: manipulation force; the paper&apos;s reduced scheme is eqs 21-24</extracomment>
        <translation>|fm%1| (N), éq. 13 contre éq. réduites 21–24</translation>
    </message>
    <message>
        <source>bound a%1 (N), eqs 39–41</source>
        <translation>borne a%1 (N), éq. 39–41</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <source>time (µs), one full step vs the optimum (mean of %1 and %2 calls)</source>
        <extracomment>mean time of one call in microseconds, measured now; %1 and %2 are how many calls were timed</extracomment>
        <translation>temps (µs), une étape complète contre l’optimum (moyenne de %1 et %2 appels)</translation>
    </message>
    <message>
        <source>total: the manipulation force, the worst of the paper&apos;s four rotation cases, the grasping force and the internal force, as the paper&apos;s Table 1 adds them. Not in it: rotation_triad (the fallback for tips that are not rigid to round-off, as measured tips are) and diagnostics (screw axis, residual, margins).</source>
        <extracomment>rotation_triad and diagnostics are row names of the table</extracomment>
        <translation>total : la force de manipulation, le pire des quatre cas de rotation de l’article, la force de serrage et la force interne, comme les additionne le tableau 1 de l’article. N’y figurent pas : rotation_triad (le recours pour des bouts de doigts qui ne sont pas rigides à l’arrondi près, comme ceux mesurés) et diagnostics (axe de vissage, résidu, marges).</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::FindGraspsDialog</name>
    <message>
        <source>Find Grasps</source>
        <translation>Trouver des prises</translation>
    </message>
    <message>
        <source>Surface samples</source>
        <translation>Échantillons de surface</translation>
    </message>
    <message>
        <source>Best K</source>
        <translation>K meilleures</translation>
    </message>
    <message>
        <source>Rank by</source>
        <translation>Classer par</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Graine</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Chercher</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>Aucun objet n&apos;est ouvert.</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>Recherche en cours…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Annulé.</translation>
    </message>
    <message>
        <source>No force-closure grasp among these samples.</source>
        <translation>Aucune prise en fermeture de force parmi ces échantillons.</translation>
    </message>
    <message>
        <source>%1 grasps found; point at one to see it, click to apply it.</source>
        <translation>%1 prises trouvées ; pointez-en une pour la voir, cliquez pour l&apos;appliquer.</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::GraspDocument</name>
    <message numerus="yes">
        <source>Place %n more contact(s) on the object</source>
        <translation>
            <numerusform>Placez encore %n contact sur l’objet</numerusform>
            <numerusform>Placez encore %n contacts sur l’objet</numerusform>
        </translation>
    </message>
    <message>
        <source>the object</source>
        <translation>l’objet</translation>
    </message>
    <message>
        <source>the table</source>
        <translation>la table</translation>
    </message>
    <message>
        <source>box %1</source>
        <translation>boîte %1</translation>
    </message>
    <message>
        <source>finger %1</source>
        <translation>doigt %1</translation>
    </message>
    <message>
        <source>%1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 and %2 are bodies such as &quot;finger 3&quot; and &quot;the table&quot;; %3 the penetration depth</extracomment>
        <translation>%1 entre en collision avec %2 (%3 mm de profondeur)</translation>
    </message>
    <message>
        <source>no contacts were placed automatically (%1): place three with Place Contacts</source>
        <translation>aucun contact n’a été placé automatiquement (%1) : placez-en trois avec « Placer les contacts »</translation>
    </message>
    <message>
        <source>expected a finite unit scale &gt; 0, got %1</source>
        <extracomment>a unit scale is metres per unit of the mesh file; %1 the number given</extracomment>
        <translation>facteur d’unité fini &gt; 0 attendu, reçu %1</translation>
    </message>
    <message>
        <source>no object is open</source>
        <translation>aucun objet n’est ouvert</translation>
    </message>
    <message>
        <source>the grasp could not be computed at that size: %1</source>
        <extracomment>%1 why the grasp model refuses the rescaled contacts</extracomment>
        <translation>la prise ne pourrait pas être calculée à cette taille : %1</translation>
    </message>
    <message>
        <source>in each of the %1 planes tried a ray misses the object</source>
        <extracomment>automatic placement; %1 the number of planes tried</extracomment>
        <translation>dans chacun des %1 plans essayés, un rayon manque l’objet</translation>
    </message>
    <message>
        <source>none of the %1 placements tried works: %2 have no feasible grasp, %3 collide (first: %4)</source>
        <extracomment>automatic placement; %1 placements tried, %2 of them infeasible, %3 colliding, %4 the first problem met</extracomment>
        <translation>aucun des %1 placements essayés ne convient : %2 n’ont pas de prise réalisable, %3 entrent en collision (le premier : %4)</translation>
    </message>
    <message>
        <source>a link of the hand</source>
        <translation>un segment de la main</translation>
    </message>
    <message>
        <source>the scene&apos;s hand was not loaded: %1</source>
        <extracomment>%1 why the scene&apos;s hand file could not be read</extracomment>
        <translation>la main de la scène n&apos;a pas été chargée : %1</translation>
    </message>
    <message>
        <source>The hand&apos;s link %1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 a link&apos;s name in the hand&apos;s URDF, %2 a body such as &quot;the table&quot;, %3 the depth</extracomment>
        <translation>Le segment %1 de la main entre en collision avec %2 (%3 mm de profondeur)</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::HandPanel</name>
    <message>
        <source>Serial port of the hand, or a path such as /dev/pts/3</source>
        <translation>Port série de la main, ou un chemin tel que /dev/pts/3</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Actualiser</translation>
    </message>
    <message>
        <source> Hz</source>
        <extracomment>Hz: commands per second sent to the hand.</extracomment>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Follow hand</source>
        <extracomment>Follow hand: the object&apos;s pose is computed from the hand&apos;s measured fingertips.</extracomment>
        <translation>Suivre la main</translation>
    </message>
    <message>
        <source>Drive</source>
        <extracomment>Drive: the object dragged in the viewport sets the fingertip targets.</extracomment>
        <translation>Piloter</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connecter</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>Diffuser</translation>
    </message>
    <message>
        <source>Approach the planned grasp, then stream fingertip forces</source>
        <translation>Approcher la prise planifiée, puis diffuser les forces aux bouts des doigts</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>ARRÊT D’URGENCE (Échap)</translation>
    </message>
    <message>
        <source>Sends ESTOP: the hand relaxes every finger at once</source>
        <translation>Envoie ESTOP : la main relâche tous les doigts d’un coup</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Bauds</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Fréquence</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <source>At %1 baud the line carries at most %2 commands/s (84-byte frames, 10 bits per byte): %3 Hz will be lowered to %2 Hz.</source>
        <translation>À %1 bauds, la ligne transporte au plus %2 commandes/s (trames de 84 octets, 10 bits par octet) : %3 Hz seront abaissés à %2 Hz.</translation>
    </message>
    <message>
        <source>At %1 baud the line carries up to %2 commands/s.</source>
        <translation>À %1 bauds, la ligne transporte jusqu’à %2 commandes/s.</translation>
    </message>
    <message>
        <source>emergency stop: not connected, nothing was sent</source>
        <translation>arrêt d’urgence : non connecté, rien n’a été envoyé</translation>
    </message>
    <message>
        <source>Error: </source>
        <translation>Erreur : </translation>
    </message>
    <message>
        <source>Warning: </source>
        <translation>Avertissement : </translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Déconnecter</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>Non connecté.</translation>
    </message>
    <message>
        <source>No grasp to teleoperate.</source>
        <translation>Aucune prise à téléopérer.</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>État : %1</translation>
    </message>
    <message>
        <source> — forces withheld: %1</source>
        <extracomment>Forces are not sent while the solution is infeasible; only HEARTBEAT frames keep the link alive.</extracomment>
        <translation> — forces retenues : %1</translation>
    </message>
    <message>
        <source>relaxed</source>
        <translation>relâchée</translation>
    </message>
    <message>
        <source>watchdog tripped</source>
        <extracomment>The hand&apos;s own watchdog: it relaxes after 100 ms without a valid frame.</extracomment>
        <translation>chien de garde déclenché</translation>
    </message>
    <message>
        <source>refused an over-force command</source>
        <translation>commande de force excessive refusée</translation>
    </message>
    <message>
        <source>Hand: %1, max force %2 / %3 / %4 N; status: %5</source>
        <translation>Main : %1, force max. %2 / %3 / %4 N ; état : %5</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>(aucune pour l’instant)</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>armée</translation>
    </message>
    <message>
        <source>finger %1: no sensor</source>
        <extracomment>Magnitude of the force a finger measures, in newtons; &quot;no sensor&quot; when the hand reports NaN.</extracomment>
        <translation>doigt %1 : pas de capteur</translation>
    </message>
    <message>
        <source>finger %1: %2 N</source>
        <translation>doigt %1 : %2 N</translation>
    </message>
    <message>
        <source>Measured forces: %1</source>
        <translation>Forces mesurées : %1</translation>
    </message>
    <message>
        <source>Link at %1 Hz: sent %2 (commands %3, heartbeats %4, withheld %5); received %6 (telemetry %7); lost %8; CRC errors %9; bad frames %10; reconnects %11; telemetry to command %12 µs median, %13 µs max</source>
        <translation>Liaison à %1 Hz : envoyées %2 (commandes %3, battements %4, retenues %5) ; reçues %6 (télémétrie %7) ; perdues %8 ; erreurs CRC %9 ; trames invalides %10 ; reconnexions %11 ; de la télémétrie à la commande %12 µs en médiane, %13 µs au maximum</translation>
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
        <translation>%1 — vieux de %2 : aucune TELEMETRY depuis</translation>
    </message>
    <message>
        <source>%1 (%2 ago)</source>
        <translation>%1 (il y a %2)</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>Connexion…</translation>
    </message>
    <message>
        <source> — held after the link was lost: no force until Stream is pressed again</source>
        <extracomment>After the link to the hand was lost, whatever hand answers again gets no force until the user asks.</extracomment>
        <translation> — maintenu après la perte de la liaison : aucune force tant que Diffuser n’est pas pressé à nouveau</translation>
    </message>
    <message>
        <source>Hand: no TELEMETRY yet</source>
        <translation>Main : pas encore de TELEMETRY</translation>
    </message>
    <message>
        <source>Hand link lost: no TELEMETRY for %1; the hand gets no force</source>
        <translation>Liaison avec la main perdue : aucune TELEMETRY depuis %1 ; la main ne reçoit aucune force</translation>
    </message>
    <message>
        <source>Hand link lost: the hand gets no force</source>
        <translation>Liaison avec la main perdue : la main ne reçoit aucune force</translation>
    </message>
    <message>
        <source>Hand link was lost: held, no force until Stream is pressed again</source>
        <translation>La liaison avec la main a été perdue : maintien, aucune force tant que Diffuser n’est pas pressé à nouveau</translation>
    </message>
    <message>
        <source>Hand link: no TELEMETRY for %1</source>
        <translation>Liaison avec la main : aucune TELEMETRY depuis %1</translation>
    </message>
    <message>
        <source>Backend</source>
        <translation>Backend</translation>
    </message>
    <message>
        <source>TriGrasp protocol</source>
        <extracomment>The hand has its own controller and speaks TriGrasp&apos;s protocol (docs/protocol.md).</extracomment>
        <translation>Protocole TriGrasp</translation>
    </message>
    <message>
        <source>DYNAMIXEL servo bus</source>
        <extracomment>The hand is a bus of DYNAMIXEL servos driven directly (docs/dynamixel.md).</extracomment>
        <translation>Bus de servos DYNAMIXEL</translation>
    </message>
    <message>
        <source>How the hand is driven: its own controller over the TriGrasp protocol, or the DYNAMIXEL servos of the scene&apos;s hand file, with joint positions and currents from the grasp</source>
        <translation>Comment la main est commandée : son propre contrôleur par le protocole TriGrasp, ou les servos DYNAMIXEL du fichier de main de la scène, avec les positions et courants articulaires tirés de la prise</translation>
    </message>
    <message>
        <source>Each frame: one SYNC READ of every servo&apos;s position and current, and one SYNC WRITE of their goal positions and currents.</source>
        <translation>À chaque trame : un SYNC READ de la position et du courant de chaque servo, et un SYNC WRITE de leurs positions et courants de consigne.</translation>
    </message>
    <message>
        <source>the scene has no hand: the DYNAMIXEL backend drives the servos its hand file names</source>
        <translation>la scène n’a pas de main : le backend DYNAMIXEL commande les servos que nomme son fichier de main</translation>
    </message>
    <message>
        <source>Servo bus: each joint&apos;s force bounded by its servo&apos;s current limit; status: %1</source>
        <translation>Bus de servos : la force de chaque articulation est bornée par la limite de courant de son servo ; état : %1</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>forces commandées</translation>
    </message>
    <message>
        <source>no forces</source>
        <translation>aucune force</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::JointsPanel</name>
    <message>
        <source>Joint</source>
        <translation>Articulation</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>Doigt</translation>
    </message>
    <message>
        <source>Value</source>
        <extracomment>a joint&apos;s angle (or a prismatic joint&apos;s position)</extracomment>
        <translation>Valeur</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Limites</translation>
    </message>
    <message>
        <source>Torque</source>
        <extracomment>the torque tau = J^T ff the joint&apos;s motor needs</extracomment>
        <translation>Couple</translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation>Couple maximal</translation>
    </message>
    <message>
        <source>Load</source>
        <extracomment>the torque as a share of its limit</extracomment>
        <translation>Charge</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <source>no limits</source>
        <extracomment>a continuous joint: it turns without limits</extracomment>
        <translation>sans limites</translation>
    </message>
    <message>
        <source>This scene has no hand. A scene&apos;s &quot;hand&quot; key names one (docs/hand-format.md).</source>
        <translation>Cette scène n&apos;a pas de main. La clé « hand » d&apos;une scène en désigne une (docs/hand-format.md).</translation>
    </message>
    <message>
        <source>%1: %2 joints, torques for the final forces</source>
        <extracomment>%1 the hand&apos;s name (from its URDF), %2 the number of moving joints</extracomment>
        <translation>%1 : %2 articulations, couples pour les forces finales</translation>
    </message>
    <message>
        <source>Finger %1 is out of reach: %2 mm short</source>
        <extracomment>%1 a finger (1..3), %2 how far its tip stays from its contact, in mm</extracomment>
        <translation>Le doigt %1 est hors d&apos;atteinte : il manque %2 mm</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::MatricesView</name>
    <message>
        <source>Place three contacts to see the matrices.</source>
        <translation>Placez trois contacts pour voir les matrices.</translation>
    </message>
    <message>
        <source>λ, internal-force coefficients (eq 6, |Nλ| = 1 at the initial grasp):</source>
        <translation>λ, coefficients de la force interne (éq. 6, |Nλ| = 1 à la prise initiale) :</translation>
    </message>
    <message>
        <source>R, rotation since the initial grasp (Appendix B):</source>
        <translation>R, rotation depuis la prise initiale (annexe B) :</translation>
    </message>
    <message>
        <source>W, grasp matrix (eq 1), 6×9:</source>
        <extracomment>W: the grasp matrix of eq 1, fingertip positions in metres</extracomment>
        <translation>W, matrice de préhension (éq. 1), 6×9 :</translation>
    </message>
    <message>
        <source>N = [N1 N2 N3], internal-force basis (eq 5), 9×3 (m):</source>
        <extracomment>N: the internal-force basis of eq 5</extracomment>
        <translation>N = [N1 N2 N3], base des forces internes (éq. 5), 9×3 (m) :</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::NumberField</name>
    <message>
        <source>none</source>
        <translation>aucun</translation>
    </message>
    <message>
        <source>a number is needed here</source>
        <translation>un nombre est requis ici</translation>
    </message>
    <message>
        <source>expected a number, got “%1”</source>
        <translation>nombre attendu, reçu « %1 »</translation>
    </message>
    <message>
        <source>must be greater than 0, got %1</source>
        <translation>doit être supérieur à 0, reçu %1</translation>
    </message>
    <message>
        <source>must lie strictly between %1 and %2, got %3</source>
        <translation>doit être strictement compris entre %1 et %2, reçu %3</translation>
    </message>
    <message>
        <source>must be at least %1, got %2</source>
        <translation>doit valoir au moins %1, reçu %2</translation>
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
        <translation>doigt critique : %1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>aucun doigt n’est critique</translation>
    </message>
    <message>
        <source> (k set by the force limit of finger %1)</source>
        <extracomment>k is raised above the cones&apos; bound by this finger&apos;s force limit (possible for mu0 &gt; 1)</extracomment>
        <translation> (k fixé par la limite de force du doigt %1)</translation>
    </message>
    <message>
        <source>blue: manipulation force</source>
        <translation>bleu : force de manipulation</translation>
    </message>
    <message>
        <source>orange: internal force k·fg</source>
        <translation>orange : force interne k·fg</translation>
    </message>
    <message>
        <source>magenta: final force</source>
        <translation>magenta : force finale</translation>
    </message>
    <message>
        <source>screw axis: %1°, %2 mm along the axis</source>
        <extracomment>screw displacement of the object: rotation angle and translation along the axis (pitch)</extracomment>
        <translation>axe de vissage : %1°, %2 mm le long de l’axe</translation>
    </message>
    <message>
        <source>red tip: finger %1, named below</source>
        <extracomment>the failing finger&apos;s tip is drawn larger and red; the banner below says why</extracomment>
        <translation>pointe rouge : doigt %1, nommé ci-dessous</translation>
    </message>
    <message>
        <source>arrows end at the contact they push on; 1 N = %1 mm</source>
        <extracomment>force arrows are drawn pointing at the contact they act on; the scale is on-screen length per newton of force</extracomment>
        <translation>les flèches se terminent au contact sur lequel elles poussent ; 1 N = %1 mm</translation>
    </message>
    <message>
        <source>cones open outward: green room to spare, amber on the safety limit, red outside</source>
        <extracomment>the friction cones open away from the object; their colour is each finger&apos;s margin</extracomment>
        <translation>les cônes s’ouvrent vers l’extérieur : vert avec de la marge, ambre à la limite de sécurité, rouge au-delà</translation>
    </message>
    <message>
        <source>teal triangle: internal-force basis N1, N2, N3, λ = (%1, %2, %3)</source>
        <extracomment>the teal triangle joins the contacts; lambda are the coefficients of the internal force on the basis N1, N2, N3 along its edges (eq 6)</extracomment>
        <translation>triangle bleu-vert : base des forces internes N1, N2, N3, λ = (%1, %2, %3)</translation>
    </message>
    <message>
        <source>finger %1 out of reach: %2 mm short</source>
        <extracomment>a finger of the hand cannot reach its contact; %2 the distance left in mm</extracomment>
        <translation>doigt %1 hors d&apos;atteinte : il manque %2 mm</translation>
    </message>
    <message>
        <source>joint %1 over its torque limit: %2 %4 of %3 %4</source>
        <extracomment>%1 a joint&apos;s name in the hand&apos;s URDF; %2 its torque, %3 its limit, %4 the unit</extracomment>
        <translation>articulation %1 au-delà de son couple maximal : %2 %4 sur %3 %4</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ParametersPanel</name>
    <message>
        <source>Change %1</source>
        <translation>Modifier %1</translation>
    </message>
    <message>
        <source>Friction</source>
        <translation>Frottement</translation>
    </message>
    <message>
        <source>μ₀</source>
        <extracomment>mu0: the assumed friction coefficient of the paper (dimensionless)</extracomment>
        <translation>μ₀</translation>
    </message>
    <message>
        <source>Safety factor sf</source>
        <extracomment>sf: the safety factor, strictly between 0 and 1</extracomment>
        <translation>Facteur de sécurité sf</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Objet</translation>
    </message>
    <message>
        <source>Mass (kg)</source>
        <extracomment>mass of the object in kilograms; empty uses the density</extracomment>
        <translation>Masse (kg)</translation>
    </message>
    <message>
        <source>Density (kg/m³)</source>
        <extracomment>density in kilograms per cubic metre, used when no mass is given</extracomment>
        <translation>Masse volumique (kg/m³)</translation>
    </message>
    <message>
        <source>Override the centre of mass</source>
        <translation>Imposer le centre de masse</translation>
    </message>
    <message>
        <source>Change the centre of mass</source>
        <translation>Modifier le centre de masse</translation>
    </message>
    <message>
        <source>Centre of mass %1 (m)</source>
        <extracomment>a coordinate of the centre of mass in the object frame, metres</extracomment>
        <translation>Centre de masse %1 (m)</translation>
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
        <translation>Doigts</translation>
    </message>
    <message>
        <source>Finger %1 force limit (N)</source>
        <extracomment>largest force the finger can apply, newtons; empty means unlimited</extracomment>
        <translation>Limite de force du doigt %1 (N)</translation>
    </message>
    <message>
        <source>Finger %1 capsule radius (m)</source>
        <translation>Rayon de la capsule du doigt %1 (m)</translation>
    </message>
    <message>
        <source>Finger %1 capsule length (m)</source>
        <translation>Longueur de la capsule du doigt %1 (m)</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>Affichage</translation>
    </message>
    <message>
        <source>Friction cones</source>
        <translation>Cônes de frottement</translation>
    </message>
    <message>
        <source>Manipulation forces</source>
        <translation>Forces de manipulation</translation>
    </message>
    <message>
        <source>Internal forces</source>
        <translation>Forces internes</translation>
    </message>
    <message>
        <source>Final forces</source>
        <translation>Forces finales</translation>
    </message>
    <message>
        <source>Internal-force basis</source>
        <translation>Base des forces internes</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>Axe de vissage</translation>
    </message>
    <message>
        <source>Ground grid</source>
        <translation>Grille au sol</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>Axes</translation>
    </message>
    <message>
        <source>Finger capsules</source>
        <translation>Capsules des doigts</translation>
    </message>
    <message>
        <source>Rotation gizmo</source>
        <translation>Poignée de rotation</translation>
    </message>
    <message>
        <source>%1 from the density</source>
        <extracomment>the mass the object gets from its density and volume, in kg</extracomment>
        <translation>%1 d’après la densité</translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <extracomment>the density used when neither mass nor density is given, in kg/m³</extracomment>
        <translation>%1 (par défaut)</translation>
    </message>
    <message>
        <source>%1 (computed)</source>
        <extracomment>the centre-of-mass coordinate computed from the mesh, in metres</extracomment>
        <translation>%1 (calculé)</translation>
    </message>
    <message>
        <source>Extra wrench from the fingers</source>
        <extracomment>a wrench the fingers apply to the object besides the force that holds its weight</extracomment>
        <translation>Torseur supplémentaire des doigts</translation>
    </message>
    <message>
        <source>Applied besides the force that holds the weight, in the world frame.</source>
        <extracomment>below the extra-wrench title: what the wrench is and its frame</extracomment>
        <translation>Appliqué en plus de la force qui porte le poids, dans le repère du monde.</translation>
    </message>
    <message>
        <source>must be at most half the capsule length (%1 m), got %2</source>
        <translation>doit valoir au plus la moitié de la longueur de la capsule (%1 m), reçu %2</translation>
    </message>
    <message>
        <source>must be at least twice the capsule radius (%1 m), got %2</source>
        <translation>doit valoir au moins deux fois le rayon de la capsule (%1 m), reçu %2</translation>
    </message>
    <message>
        <source>Unit of the mesh file</source>
        <extracomment>the length unit the mesh file&apos;s coordinates are in; changing it rescales the object</extracomment>
        <translation>Unité du fichier de maillage</translation>
    </message>
    <message>
        <source>Size (m)</source>
        <extracomment>the object&apos;s bounding box, in metres</extracomment>
        <translation>Taille (m)</translation>
    </message>
    <message>
        <source>Set the unit to %1</source>
        <extracomment>%1 a unit of length such as &quot;inch (in)&quot;</extracomment>
        <translation>Régler l’unité sur %1</translation>
    </message>
    <message>
        <source>metre (m)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>mètre (m)</translation>
    </message>
    <message>
        <source>inch (in)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol (25.4 mm)</extracomment>
        <translation>pouce (in)</translation>
    </message>
    <message>
        <source>centimetre (cm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>centimètre (cm)</translation>
    </message>
    <message>
        <source>millimetre (mm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>millimètre (mm)</translation>
    </message>
    <message>
        <source>custom: %1 m per unit</source>
        <extracomment>a scene&apos;s unit that is none of the named ones: %1 metres per unit of the mesh file&apos;s coordinates</extracomment>
        <translation>personnalisée : %1 m par unité</translation>
    </message>
    <message>
        <source>%1 × %2 × %3</source>
        <extracomment>the object&apos;s bounding-box sides along x, y and z, in metres</extracomment>
        <translation>%1 × %2 × %3</translation>
    </message>
    <message>
        <source>Legend explanations</source>
        <extracomment>the legend over the 3D view: when off, only its first line (k) is shown</extracomment>
        <translation>Explications de la légende</translation>
    </message>
    <message>
        <source>Hand</source>
        <extracomment>the scene&apos;s hand (its links, joint marks and reach lines) in the 3D view</extracomment>
        <translation>Main</translation>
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
        <translation>doigt %1</translation>
    </message>
    <message>
        <source>Squeeze and final forces over the drag</source>
        <translation>Serrage et forces finales pendant le déplacement</translation>
    </message>
    <message>
        <source>N</source>
        <extracomment>vertical axis of the force plot: newtons</extracomment>
        <translation>N</translation>
    </message>
    <message>
        <source>Cone margins</source>
        <translation>Marges au cône</translation>
    </message>
    <message>
        <source>degrees</source>
        <extracomment>vertical axis of the margin plot: degrees to the safety cone&apos;s surface</extracomment>
        <translation>degrés</translation>
    </message>
    <message>
        <source>step</source>
        <translation>pas</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityMapBar</name>
    <message>
        <source>%1, finger %2</source>
        <extracomment>the quality map&apos;s title: %1 the measure, %2 the finger (1..3) it is for</extracomment>
        <translation>%1, doigt %2</translation>
    </message>
    <message>
        <source>updating…</source>
        <translation>mise à jour…</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityPanel</name>
    <message>
        <source>Force closure</source>
        <translation>Fermeture en force</translation>
    </message>
    <message>
        <source>Characteristic length</source>
        <extracomment>the length torques are divided by in the wrench-space measures</extracomment>
        <translation>Longueur caractéristique</translation>
    </message>
    <message>
        <source>Torques are divided by this length: the largest distance from the centre of mass to the mesh&apos;s vertices.</source>
        <translation>Les moments sont divisés par cette longueur : la plus grande distance du centre de masse aux sommets du maillage.</translation>
    </message>
    <message>
        <source>Cone edges</source>
        <translation>Arêtes du cône</translation>
    </message>
    <message>
        <source>Robust measures</source>
        <translation>Mesures robustes</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>Mesure</translation>
    </message>
    <message>
        <source>Samples N</source>
        <translation>Échantillons N</translation>
    </message>
    <message>
        <source>Friction ±Δμ</source>
        <extracomment>the friction coefficient is drawn from mu0 - dmu to mu0 + dmu (the robust measures)</extracomment>
        <translation>Frottement ±Δμ</translation>
    </message>
    <message>
        <source>Position ±δ (mm)</source>
        <extracomment>contacts are moved up to delta along the surface, millimetres</extracomment>
        <translation>Position ±δ (mm)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Graine</translation>
    </message>
    <message>
        <source>Compute Robust Measures</source>
        <translation>Calculer les mesures robustes</translation>
    </message>
    <message>
        <source>P(force closure)</source>
        <translation>P(fermeture en force)</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Moyenne</translation>
    </message>
    <message>
        <source>5 % quantile</source>
        <translation>Quantile à 5 %</translation>
    </message>
    <message>
        <source>Place three contacts to measure the grasp.</source>
        <translation>Placez trois contacts pour mesurer la prise.</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>Aucun objet n&apos;est ouvert.</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <extracomment>a length in millimetres</extracomment>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>The paper&apos;s measure: the object cannot be held at rest with these contacts.</source>
        <translation>Mesure de l&apos;article : l&apos;objet ne peut pas être tenu au repos avec ces contacts.</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Calcul en cours…</translation>
    </message>
    <message>
        <source>%1 of %2 samples define the measure.</source>
        <translation>%1 échantillons sur %2 définissent la mesure.</translation>
    </message>
    <message>
        <source>Friction μ₀</source>
        <translation>Frottement μ₀</translation>
    </message>
    <message>
        <source>Finger %1, first cone edge</source>
        <extracomment>%1 the finger (1..3): the unit tangent of its friction cone&apos;s first edge</extracomment>
        <translation>Doigt %1, première arête du cône</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ResultsPanel</name>
    <message>
        <source>Squeeze k (N)</source>
        <extracomment>k: the squeeze, the magnitude of the optimal internal force, newtons</extracomment>
        <translation>Serrage k (N)</translation>
    </message>
    <message>
        <source>Feasible</source>
        <translation>Réalisable</translation>
    </message>
    <message>
        <source>Displacement case</source>
        <translation>Cas de déplacement</translation>
    </message>
    <message>
        <source>Rotation angle (°)</source>
        <translation>Angle de rotation (°)</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>Axe de vissage</translation>
    </message>
    <message>
        <source>Rigidity residual (mm)</source>
        <extracomment>largest change of a fingertip distance since the initial grasp, millimetres</extracomment>
        <translation>Résidu de rigidité (mm)</translation>
    </message>
    <message>
        <source>Finger 1</source>
        <translation>Doigt 1</translation>
    </message>
    <message>
        <source>Finger 2</source>
        <translation>Doigt 2</translation>
    </message>
    <message>
        <source>Finger 3</source>
        <translation>Doigt 3</translation>
    </message>
    <message>
        <source>Manipulation force fm (N)</source>
        <translation>Force de manipulation fm (N)</translation>
    </message>
    <message>
        <source>|fm| (N)</source>
        <translation>|fm| (N)</translation>
    </message>
    <message>
        <source>Final force ff (N)</source>
        <translation>Force finale ff (N)</translation>
    </message>
    <message>
        <source>|ff| (N)</source>
        <translation>|ff| (N)</translation>
    </message>
    <message>
        <source>Cone margin (N)</source>
        <extracomment>distance of the final force from the safety cone&apos;s surface</extracomment>
        <translation>Marge au cône (N)</translation>
    </message>
    <message>
        <source>Cone margin (°)</source>
        <translation>Marge au cône (°)</translation>
    </message>
    <message>
        <source>Lower bound aⱼ (N)</source>
        <extracomment>a_j: the smallest k that puts this finger&apos;s force in its safety cone</extracomment>
        <translation>Borne inférieure aⱼ (N)</translation>
    </message>
    <message>
        <source>Critical</source>
        <translation>Critique</translation>
    </message>
    <message>
        <source>translation or none (eq 29)</source>
        <translation>translation ou aucun (éq. 29)</translation>
    </message>
    <message>
        <source>general (eq 26)</source>
        <translation>général (éq. 26)</translation>
    </message>
    <message>
        <source>orthonormal triads (robust fallback)</source>
        <translation>trièdres orthonormés (repli robuste)</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation>non : %1</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>oui</translation>
    </message>
    <message>
        <source>no</source>
        <translation>non</translation>
    </message>
    <message>
        <source>none (stationary)</source>
        <translation>aucun (immobile)</translation>
    </message>
    <message>
        <source>Grasping force k·fg (N)</source>
        <extracomment>the internal (grasping) force k·fg at this finger</extracomment>
        <translation>Force de serrage k·fg (N)</translation>
    </message>
    <message>
        <source>|k·fg| (N)</source>
        <translation>|k·fg| (N)</translation>
    </message>
    <message>
        <source>none</source>
        <extracomment>no a_j: this finger&apos;s grasping force is outside its safety cone, no k helps</extracomment>
        <translation>aucune</translation>
    </message>
    <message>
        <source>Along the axis (mm)</source>
        <extracomment>pitch: translation along the screw axis (eq 28), millimetres the translation along the screw axis (not a pitch per radian)</extracomment>
        <translation>Le long de l’axe (mm)</translation>
    </message>
    <message>
        <source>axis parallel to the contact plane (eqs 30–33)</source>
        <translation>axe parallèle au plan des contacts (éq. 30–33)</translation>
    </message>
    <message>
        <source>axis parallel to an edge (eqs 34–35)</source>
        <translation>axe parallèle à une arête (éq. 34–35)</translation>
    </message>
    <message>
        <source>yes, but %1 collides with %2 (%3 mm deep)</source>
        <extracomment>the forces are feasible but two bodies overlap: %1, %2 such as &quot;finger 1&quot;, &quot;the object&quot;; %3 the depth</extracomment>
        <translation>oui, mais %1 entre en collision avec %2 (%3 mm de profondeur)</translation>
    </message>
</context>
</TS>
