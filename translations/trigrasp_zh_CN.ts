<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>PipelineSteps</name>
    <message>
        <source>1. Grasp matrix and internal-force basis</source>
        <translation>1. 抓取矩阵与内力基</translation>
    </message>
    <message>
        <source>eqs 1, 2, 5</source>
        <translation>式 1、2、5</translation>
    </message>
    <message>
        <source>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</source>
        <translation>W = [I I I; [r1]× [r2]× [r3]×],  N1 = [r2−r1; r1−r2; 0], N2 = [r3−r1; 0; r1−r3], N3 = [0; r3−r2; r2−r3]</translation>
    </message>
    <message>
        <source>W N = 0: the three pairs push along the lines joining the contacts</source>
        <translation>W N = 0：三对力沿接触点连线作用</translation>
    </message>
    <message>
        <source>2. Initial grasping force</source>
        <translation>2. 初始抓持力</translation>
    </message>
    <message>
        <source>minimise (|fg1|−|fg2|)² + (|fg1|−|fg3|)² with fg = Nλ in the grasp cones (sf²·μ₀) and λᵀNᵀNλ = 1</source>
        <translation>最小化 (|fg1|−|fg2|)² + (|fg1|−|fg3|)²，约束 fg = Nλ 位于抓取锥内 (sf²·μ₀) 且 λᵀNᵀNλ = 1</translation>
    </message>
    <message>
        <source>μ₀ = %1, sf = %2, grasp cone sf²μ₀ = %3</source>
        <translation>μ₀ = %1，sf = %2，抓取锥 sf²μ₀ = %3</translation>
    </message>
    <message>
        <source>λ = %1</source>
        <translation>λ = %1</translation>
    </message>
    <message>
        <source>objective (eq 8) = %1</source>
        <translation>目标函数（式 8）= %1</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1</source>
        <translation>最大的最小抓取锥裕度 = %1</translation>
    </message>
    <message>
        <source>3. Manipulation force</source>
        <translation>3. 操作力</translation>
    </message>
    <message>
        <source>eqs 12, 13</source>
        <translation>式 12、13</translation>
    </message>
    <message>
        <source>Fm = Wᵀ(WWᵀ)⁻¹ Fe, equivalently fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</source>
        <translation>Fm = Wᵀ(WWᵀ)⁻¹ Fe, 等价地 fmⱼ = F/3 + (J⁻¹M_c) × ρⱼ</translation>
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
        <translation>4. 由指尖求物体位移</translation>
    </message>
    <message>
        <source>b = tan(φ/2) s from x2 − x1 = b × (x2 + x1); φ = 2 atan|b|; d = s·(p2−p1); S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</source>
        <translation>b = tan(φ/2) s，由 x2 − x1 = b × (x2 + x1) 求得；φ = 2 atan|b|；d = s·(p2−p1)；S = ½[(p2+p1) − (s·(p2+p1)) s + s × (p2−p1) / tan(φ/2)]</translation>
    </message>
    <message>
        <source>case: %1</source>
        <translation>情形：%1</translation>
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
        <translation>无</translation>
    </message>
    <message>
        <source>d = %1 mm</source>
        <translation>d = %1 mm</translation>
    </message>
    <message>
        <source>rigidity residual = %1 mm</source>
        <translation>刚性残差 = %1 mm</translation>
    </message>
    <message>
        <source>5. Current grasping force and normals</source>
        <translation>5. 当前抓持力与法向</translation>
    </message>
    <message>
        <source>eqs 36, 38</source>
        <translation>式 36、38</translation>
    </message>
    <message>
        <source>Fg = N(tips now) λ,  nⱼ = R nⱼ,initial</source>
        <translation>Fg = N(当前指尖) λ，  nⱼ = R nⱼ,初始</translation>
    </message>
    <message>
        <source>6. Per-finger bounds on k</source>
        <translation>6. 各手指对 k 的下界</translation>
    </message>
    <message>
        <source>m = 1 + μ² = %1 (μ = sf·μ₀ = %2)</source>
        <translation>m = 1 + μ² = %1（μ = sf·μ₀ = %2）</translation>
    </message>
    <message>
        <source>k = %1 N</source>
        <translation>k = %1 N</translation>
    </message>
    <message>
        <source>critical finger: %1</source>
        <translation>临界手指：%1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>没有临界手指</translation>
    </message>
    <message>
        <source>feasible</source>
        <translation>可行</translation>
    </message>
    <message>
        <source>not feasible</source>
        <translation>不可行</translation>
    </message>
    <message>
        <source>7. Optimal squeeze and final forces</source>
        <translation>7. 最优夹紧量与最终力</translation>
    </message>
    <message>
        <source>eqs 37, 41</source>
        <translation>式 37、41</translation>
    </message>
    <message>
        <source>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</source>
        <translation>k* = max(0, a1, a2, a3),  ffⱼ = fmⱼ + k* fgⱼ</translation>
    </message>
    <message>
        <source>eqs 7–11</source>
        <translation>式 7–11</translation>
    </message>
    <message>
        <source>eqs 25–35</source>
        <translation>式 25–35</translation>
    </message>
    <message>
        <source>eqs 37, 39–41</source>
        <translation>式 37、39–41</translation>
    </message>
    <message>
        <source>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</source>
        <translation>c0 = |fg|² − m(fg·n)², c1 = fg·fm − m(fg·n)(fm·n), c2 = |fm|² − m(fm·n)², aⱼ = (c1 + √(c1² − c0c2)) / (−c0)</translation>
    </message>
    <message>
        <source>a%1: none</source>
        <translation>a%1：无</translation>
    </message>
    <message>
        <source>no feasible initial grasp: no internal force lies inside all three grasp cones (worst at finger %1)</source>
        <translation>没有可行的初始抓取：没有内力同时位于三个抓取锥内（最差为手指 %1）</translation>
    </message>
    <message>
        <source>largest smallest grasp-cone margin = %1 (not positive)</source>
        <translation>抓取锥最小裕度的最大值 = %1（不为正）</translation>
    </message>
    <message>
        <source>finger %1: ff = %2 N, J =
%3</source>
        <extracomment>%1 a finger (1..3); %2 its final force ff (N); %3 its tip centre&apos;s Jacobian</extracomment>
        <translation>手指 %1：ff = %2 N，J =
%3</translation>
    </message>
    <message>
        <source>finger %1 is out of reach (%2 mm short): J is at its nearest reach</source>
        <extracomment>%1 a finger, %2 how far its tip stays from the contact, mm</extracomment>
        <translation>手指 %1 够不到（差 %2 mm）：J 取自其最近可达位置</translation>
    </message>
    <message>
        <source>%1 of %2 %3 (%4 %)</source>
        <translation>%1，上限 %2 %3（%4 %）</translation>
    </message>
    <message>
        <source>: over its limit</source>
        <translation>：超过上限</translation>
    </message>
    <message>
        <source>8. Joint torques</source>
        <translation>8. 关节力矩</translation>
    </message>
    <message>
        <source>virtual work</source>
        <translation>虚功</translation>
    </message>
    <message>
        <source>τ = Jᵀ ff: τ · dq = ff · (J dq) for every small motion dq of the joints</source>
        <extracomment>tau: the joints&apos; torques, J: a fingertip&apos;s Jacobian, ff: its final force</extracomment>
        <translation>τ = Jᵀ ff：对关节的任意微小运动 dq，τ · dq = ff · (J dq)</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Loading %1…</source>
        <translation>正在加载 %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>loading %1 was cancelled</source>
        <translation>已取消加载 %1</translation>
    </message>
    <message>
        <source>(%1; %2; %3)</source>
        <extracomment>a 3-vector as shown in the panels; %1, %2, %3 are the x, y, z components</extracomment>
        <translation>(%1; %2; %3)</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>the image is empty</source>
        <translation>图像为空</translation>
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
        <translation>GWS 体积</translation>
    </message>
    <message>
        <source>σ min</source>
        <comment>smallest singular value of the grasp matrix</comment>
        <translation>σ 最小值</translation>
    </message>
    <message>
        <source>Isotropy</source>
        <translation>各向同性</translation>
    </message>
    <message>
        <source>k* / weight</source>
        <comment>the paper&apos;s squeeze per unit weight</comment>
        <translation>k* / 重量</translation>
    </message>
    <message>
        <source>Largest force / weight</source>
        <comment>largest final fingertip force per unit weight</comment>
        <translation>最大力 / 重量</translation>
    </message>
    <message>
        <source>Holding margin</source>
        <comment>factor by which the weight may grow and still be held</comment>
        <translation>保持裕度</translation>
    </message>
    <message>
        <source>Smaller is better.</source>
        <translation>越小越好。</translation>
    </message>
    <message>
        <source>Larger is better.</source>
        <translation>越大越好。</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Autosave</name>
    <message>
        <source>cannot create the recovery folder %1</source>
        <translation>无法创建恢复文件夹 %1</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>无法读取 %1</translation>
    </message>
    <message>
        <source>%1: expected a trigrasp.recovery/1 object with a 16-number pose</source>
        <translation>%1：应为带有 16 个数字位姿的 trigrasp.recovery/1 对象</translation>
    </message>
    <message>
        <source>another TriGrasp window keeps its recovery in %1</source>
        <translation>另一个 TriGrasp 窗口正在 %1 中保存其恢复数据</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::EditController</name>
    <message>
        <source>Place contact %1</source>
        <translation>放置接触点 %1</translation>
    </message>
    <message>
        <source>Clear contacts</source>
        <translation>清除接触点</translation>
    </message>
    <message>
        <source>Reset object pose</source>
        <translation>重置物体位姿</translation>
    </message>
    <message>
        <source>Move object</source>
        <translation>移动物体</translation>
    </message>
    <message>
        <source>Rotate object</source>
        <translation>旋转物体</translation>
    </message>
    <message>
        <source>%1 was not applied: %2</source>
        <translation>%1 未应用：%2</translation>
    </message>
    <message>
        <source>Move hand</source>
        <translation>移动手</translation>
    </message>
    <message>
        <source>Turn hand</source>
        <translation>转动手</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::FileController</name>
    <message>
        <source>units: %1, guessed from the size (%2 units across)</source>
        <extracomment>%1 a unit (mm, cm, m), %2 the object&apos;s largest side in the file&apos;s own units</extracomment>
        <translation>单位：%1，根据尺寸推测（宽 %2 个单位）</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::Language</name>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::MainWindow</name>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <extracomment>%1 names the edit to undo (&quot;Move the object&quot;); it may be empty</extracomment>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <extracomment>%1 names the edit to redo; it may be empty</extracomment>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Clear Contacts</source>
        <translation>清除接触点(&amp;C)</translation>
    </message>
    <message>
        <source>Reset Object &amp;Pose</source>
        <translation>重置物体位姿(&amp;P)</translation>
    </message>
    <message>
        <source>Auto&amp;save Interval…</source>
        <translation>自动保存间隔(&amp;S)…</translation>
    </message>
    <message>
        <source>Autosave</source>
        <extracomment>seconds between two autosaves; 0 turns autosave off</extracomment>
        <translation>自动保存</translation>
    </message>
    <message>
        <source>Seconds between autosaves (0: off):</source>
        <translation>自动保存间隔秒数（0：关闭）：</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Frame All</source>
        <translation>全部显示(&amp;F)</translation>
    </message>
    <message>
        <source>F&amp;ull Screen</source>
        <translation>全屏(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Projector Mode</source>
        <translation>投影模式(&amp;P)</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Interaction</source>
        <translation>交互</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <source>Move Object</source>
        <translation>移动物体</translation>
    </message>
    <message>
        <source>Rotate Object</source>
        <translation>旋转物体</translation>
    </message>
    <message>
        <source>Place Contacts</source>
        <translation>放置接触点</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open a Scene or a Mesh</source>
        <translation>打开场景或网格</translation>
    </message>
    <message>
        <source>E&amp;xamples</source>
        <translation>示例(&amp;X)</translation>
    </message>
    <message>
        <source>No example scenes found</source>
        <translation>未找到示例场景</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>&amp;Forces as CSV…</source>
        <translation>力导出为 CSV(&amp;F)…</translation>
    </message>
    <message>
        <source>Export Forces</source>
        <translation>导出力</translation>
    </message>
    <message>
        <source>&amp;History as CSV…</source>
        <translation>历史导出为 CSV(&amp;H)…</translation>
    </message>
    <message>
        <source>Export History</source>
        <translation>导出历史</translation>
    </message>
    <message>
        <source>&amp;Plots as PNG…</source>
        <translation>图表导出为 PNG(&amp;P)…</translation>
    </message>
    <message>
        <source>Export Plots</source>
        <translation>导出图表</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>&amp;Report…</source>
        <translation>报告(&amp;R)…</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>导出报告</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>无法保存</translation>
    </message>
    <message>
        <source>Save Scene</source>
        <translation>保存场景</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json)</source>
        <translation>TriGrasp 场景 (*.trigrasp.json)</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <source>The grasp has unsaved changes. Save them?</source>
        <translation>抓取有未保存的更改。是否保存？</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message>
        <source>TriGrasp did not exit cleanly. Recover the unsaved work%1?</source>
        <translation>TriGrasp 未正常退出。是否恢复未保存的工作%1？</translation>
    </message>
    <message>
        <source> on %1</source>
        <translation>（%1）</translation>
    </message>
    <message>
        <source>Recovery failed</source>
        <translation>恢复失败</translation>
    </message>
    <message>
        <source>Comparisons</source>
        <translation>比较</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Matrices</source>
        <translation>矩阵</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>Classroom</source>
        <translation>课堂</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>机械手</translation>
    </message>
    <message>
        <source>OpenGL</source>
        <translation>OpenGL</translation>
    </message>
    <message>
        <source>The 3D view cannot start: %1</source>
        <translation>三维视图无法启动：%1</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <source>%1[*] — TriGrasp</source>
        <translation>%1[*] — TriGrasp</translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>无法打开</translation>
    </message>
    <message>
        <source>%1 could not be opened:
%2</source>
        <translation>无法打开 %1：
%2</translation>
    </message>
    <message>
        <source>No surface under the cursor</source>
        <translation>光标下没有表面</translation>
    </message>
    <message>
        <source>k = %1 N, feasible</source>
        <translation>k = %1 N，可行</translation>
    </message>
    <message>
        <source>k = %1 N, not feasible: %2</source>
        <translation>k = %1 N，不可行：%2</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>撤销(&amp;U) %1</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>重做(&amp;R) %1</translation>
    </message>
    <message>
        <source>Place contacts automatically</source>
        <translation>自动放置接触点</translation>
    </message>
    <message>
        <source>Automatic placement failed: %1</source>
        <translation>自动放置失败：%1</translation>
    </message>
    <message>
        <source>Place Contacts &amp;Automatically</source>
        <translation>自动放置接触点(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About TriGrasp</source>
        <translation>关于 TriGrasp(&amp;A)</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>关于 Qt(&amp;Q)</translation>
    </message>
    <message>
        <source>About TriGrasp</source>
        <translation>关于 TriGrasp</translation>
    </message>
    <message>
        <source>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;Fingertip forces of three-fingered robot grasps: the grasp matrix and its internal forces, the manipulation force, the object&apos;s displacement, and the smallest squeeze that keeps every fingertip force inside its friction cone.&lt;/p&gt;&lt;p&gt;Method: Y. C. Park and G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;Built with Qt %2, Eigen, NLopt, assimp and Bullet.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;TriGrasp %1&lt;/h3&gt;&lt;p&gt;三指机器人抓取的指尖力：抓取矩阵及其内力、操作力、物体位移，以及使每个指尖力保持在摩擦锥内的最小夹紧量。&lt;/p&gt;&lt;p&gt;方法：Y. C. Park and G. P. Starr, “Efficient fingertip force computation for object manipulation using dexterous robot hand”, &lt;i&gt;Computers &amp;amp; Electrical Engineering&lt;/i&gt; 16(1), 23–34, 1990.&lt;/p&gt;&lt;p&gt;基于 Qt %2、Eigen、NLopt、assimp 和 Bullet 构建。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>TriGrasp scenes (*.trigrasp.json);;Meshes (%1);;All files (*)</source>
        <translation>TriGrasp 场景 (*.trigrasp.json);;网格 (%1);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Opened %1: %2</source>
        <extracomment>%1 a file name, %2 what was noticed while opening it</extracomment>
        <translation>已打开 %1：%2</translation>
    </message>
    <message>
        <source>Opened with warnings</source>
        <translation>已打开，但有警告</translation>
    </message>
    <message>
        <source>%1 was opened, with these warnings:</source>
        <translation>%1 已打开，警告如下：</translation>
    </message>
    <message>
        <source>Undo</source>
        <extracomment>the Undo tool bar button; its tooltip names the edit</extracomment>
        <translation>撤销</translation>
    </message>
    <message>
        <source>Redo</source>
        <extracomment>the Redo tool bar button; its tooltip names the edit</extracomment>
        <translation>重做</translation>
    </message>
    <message>
        <source>&amp;Legend Explanations</source>
        <translation>图例说明(&amp;L)</translation>
    </message>
    <message>
        <source>Move Hand</source>
        <extracomment>drag the scene&apos;s hand by its base (Shift: turn it)</extracomment>
        <translation>移动手</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>质量</translation>
    </message>
</context>
<context>
    <name>trigrasp::app::QualityTools</name>
    <message>
        <source>Quality &amp;Map</source>
        <translation>质量图(&amp;M)</translation>
    </message>
    <message>
        <source>Colour the surface by the measure the dragged contact would give there</source>
        <translation>按被拖动接触点在各处会得到的度量为表面着色</translation>
    </message>
    <message>
        <source>Quality Map Mea&amp;sure</source>
        <translation>质量图度量(&amp;S)</translation>
    </message>
    <message>
        <source>%1 (slow)</source>
        <translation>%1（较慢）</translation>
    </message>
    <message>
        <source>Apply found grasp</source>
        <translation>应用找到的抓取</translation>
    </message>
    <message>
        <source>&amp;Find Grasps…</source>
        <translation>查找抓取(&amp;F)…</translation>
    </message>
    <message>
        <source>Search the surface for the best grasps by a quality measure and apply one</source>
        <translation>按质量度量在表面上搜索最佳抓取并应用其中之一</translation>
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
        <translation>没有最近的文件</translation>
    </message>
    <message>
        <source>Clear the list</source>
        <translation>清空列表</translation>
    </message>
</context>
<context>
    <name>trigrasp::grasp</name>
    <message>
        <source>%1: expected finite numbers, got %2</source>
        <translation>%1：应为有限数，实际为 %2</translation>
    </message>
    <message>
        <source>%1: expected a non-zero vector, got %2</source>
        <translation>%1：应为非零向量，实际为 %2</translation>
    </message>
    <message>
        <source>%1: expected points whose distances a double can hold, got points too far apart (their squared distances overflow)</source>
        <translation>%1：应为距离可用 double 表示的点，实际各点相距过远（距离的平方溢出）</translation>
    </message>
    <message>
        <source>%1: expected three non-collinear, distinct points, got collinear or coincident ones (2*area/longest_edge^2 = %2, needs &gt; %3)</source>
        <extracomment>%2 and %3 are numbers; 2*area/longest_edge^2 is a formula, keep it as it is.</extracomment>
        <translation>%1：应为三个互不重合且不共线的点，实际为共线或重合的点（2*area/longest_edge^2 = %2，需 &gt; %3）</translation>
    </message>
    <message>
        <source>%1: expected points between %2 and %3 m apart, got a longest distance of %4 m</source>
        <translation>%1：应为相距 %2 到 %3 m 的点，实际最大距离为 %4 m</translation>
    </message>
    <message>
        <source>%1: expected a finite number &gt; 0, got %2</source>
        <translation>%1：应为 &gt; 0 的有限数，实际为 %2</translation>
    </message>
    <message>
        <source>%1: expected a number in (0, 1), got %2</source>
        <translation>%1：应为 (0, 1) 内的数，实际为 %2</translation>
    </message>
    <message>
        <source>%1: expected a finite force &gt; 0 N, got %2</source>
        <translation>%1：应为 &gt; 0 N 的有限力，实际为 %2</translation>
    </message>
    <message>
        <source>no internal force lies inside all three grasp cones (sf^2*mu0 = %1)</source>
        <extracomment>The grasp cones are the friction cones narrowed twice by the safety factor sf (sf^2*mu0 is a formula).</extracomment>
        <translation>没有内力同时位于三个抓取锥内（sf^2*mu0 = %1）</translation>
    </message>
    <message>
        <source>%1: expected finite numbers</source>
        <translation>%1：应为有限数</translation>
    </message>
    <message>
        <source>%1: expected a non-zero internal force, got all zeros</source>
        <translation>%1：应为非零内力，实际全为零</translation>
    </message>
    <message>
        <source>%1: expected an internal force (W Fg = 0), got net force %2 N and net moment %3 N m</source>
        <extracomment>W Fg = 0 is a formula (the grasp matrix times the grasping force); N m is newton metres.</extracomment>
        <translation>%1：应为内力（W Fg = 0），实际合力为 %2 N，合力矩为 %3 N m</translation>
    </message>
    <message>
        <source>%1: expected a force strictly inside the safety cone (sf*mu0 = %2) of contact %3, got margin %4 N</source>
        <translation>%1：应为严格位于接触点 %3 的安全锥（sf*mu0 = %2）内的力，实际裕度为 %4 N</translation>
    </message>
    <message>
        <source>the fingertips slip: their distances changed by %1 mm</source>
        <extracomment>The fingertips no longer move rigidly with the object; %1 is the largest change of a distance between two of them.</extracomment>
        <translation>指尖打滑：其间距变化了 %1 mm</translation>
    </message>
    <message>
        <source>no finite k: the input is not finite</source>
        <translation>没有有限的 k：输入不是有限值</translation>
    </message>
    <message>
        <source>no finite k at finger %1: no squeeze puts its force in the safety cone</source>
        <extracomment>k is the squeeze (the internal force&apos;s scale); the safety cone is the friction cone narrowed by the safety factor.</extracomment>
        <translation>手指 %1 处没有有限的 k：任何夹紧量都无法使其力落入安全锥</translation>
    </message>
    <message>
        <source>the fingertips lie on one line (collinear or coincident): no force can hold the object</source>
        <translation>指尖共线（共线或重合）：没有任何力能握住物体</translation>
    </message>
    <message>
        <source>the forces or distances are too large or too small to compute with: the squares and products of this step&apos;s forces and lengths leave the double range (forces above about 1e150 N, or lengths outside about 1e-75 to 1e75 m)</source>
        <extracomment>&apos;double range&apos;: the range of the computer&apos;s double-precision numbers.</extracomment>
        <translation>力或距离过大或过小，无法计算：此步中力与长度的平方和乘积超出了 double 的范围（力大于约 1e150 N，或长度超出约 1e-75 到 1e75 m）</translation>
    </message>
    <message>
        <source>finger %1 needs %2 N, its limit is %3 N</source>
        <translation>手指 %1 需要 %2 N，其上限为 %3 N</translation>
    </message>
    <message>
        <source>%1; finger %2: its cone axis leaves the contact plane by %3 degrees, more than the cone half-angle of %4 degrees, and internal forces lie in that plane</source>
        <translation>%1；手指 %2：其锥轴偏离接触平面 %3 度，超过锥的半角 %4 度，而内力位于该平面内</translation>
    </message>
    <message>
        <source>%1; finger %2 fails worst (best margin %3 per unit normal force): every cone axis is within its half-angle (%4 degrees) of the contact plane (at most %5 degrees out of it), but no squeeze along the lines between the contacts points into all three cones at once</source>
        <translation>%1；手指 %2 最差（每单位法向力的最佳裕度为 %3）：每个锥轴与接触平面的夹角都在其半角（%4 度）以内（最多偏离 %5 度），但沿接触点连线的任何夹紧量都无法同时指向三个锥内</translation>
    </message>
</context>
<context>
    <name>trigrasp::hand</name>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1：%2：%3</translation>
    </message>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>一个数组</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>一个对象</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <source>expected a non-empty string, got %1</source>
        <translation>应为非空字符串，实际为 %1</translation>
    </message>
    <message>
        <source>expected a number of at least 0, got %1</source>
        <translation>应为不小于 0 的数，实际为 %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>应为正数，实际为 %1</translation>
    </message>
    <message>
        <source>expected a whole number from %1 to %2, got %3</source>
        <translation>应为 %1 到 %2 之间的整数，实际为 %3</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>应为对象，实际为 %1</translation>
    </message>
    <message>
        <source>expected 1 or -1, got %1</source>
        <translation>应为 1 或 -1，实际为 %1</translation>
    </message>
    <message>
        <source>%1: not valid JSON at character %2: %3</source>
        <translation>%1：第 %2 个字符处不是有效的 JSON：%3</translation>
    </message>
    <message>
        <source>expected &quot;trigrasp.hand/1&quot;, got %1</source>
        <translation>应为 &quot;trigrasp.hand/1&quot;，实际为 %1</translation>
    </message>
    <message>
        <source>expected an array of 3 fingers, got %1</source>
        <translation>应为包含 3 个手指的数组，实际为 %1</translation>
    </message>
    <message>
        <source>the ID %1 is another joint&apos;s too</source>
        <translation>ID %1 也属于另一个关节</translation>
    </message>
    <message>
        <source>%1: servos.%2: not a moving joint of %3</source>
        <translation>%1：servos.%2：不是 %3 中的活动关节</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos; is neither revolute, continuous, prismatic nor fixed (floating and planar joints are not supported)</source>
        <translation>%1：关节“%2”不是 revolute、continuous、prismatic 或 fixed 类型（不支持 floating 和 planar 关节）</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its origin is not finite</source>
        <translation>%1：关节“%2”：其原点不是有限值</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected an axis of nonzero length, got %3</source>
        <translation>%1：关节“%2”：应为长度非零的轴，实际为 %3</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: expected finite limits, got lower %3 and upper %4</source>
        <translation>%1：关节“%2”：应为有限的限位，实际下限 %3、上限 %4</translation>
    </message>
    <message>
        <source>%1: joint &apos;%2&apos;: its lower limit %3 is above its upper limit %4</source>
        <translation>%1：关节“%2”：下限 %3 高于上限 %4</translation>
    </message>
    <message>
        <source>%1: torque_limits names &apos;%2&apos;, which is not a moving joint of the URDF</source>
        <translation>%1：torque_limits 中的“%2”不是该 URDF 的活动关节</translation>
    </message>
    <message>
        <source>%1: link &apos;%2&apos; names the mesh &apos;%3&apos;, which is not a file (looked for %4)</source>
        <translation>%1：连杆“%2”引用的网格“%3”不是文件（查找位置：%4）</translation>
    </message>
    <message>
        <source>%1: finger %2: expected a radius of at least 0 m, got %3</source>
        <translation>%1：手指 %2：半径应不小于 0 m，实际为 %3</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is not a link of the URDF</source>
        <translation>%1：手指 %2：指尖连杆“%3”不是该 URDF 的连杆</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is the root link, not below it</source>
        <translation>%1：手指 %2：指尖连杆“%3”就是根连杆，不在其下方</translation>
    </message>
    <message>
        <source>%1: finger %2: the tip link &apos;%3&apos; is finger %4&apos;s too</source>
        <translation>%1：手指 %2：指尖连杆“%3”也是手指 %4 的</translation>
    </message>
    <message>
        <source>%1: finger %2: more than %3 moving joints between the root and &apos;%4&apos;</source>
        <translation>%1：手指 %2：根与“%4”之间的活动关节多于 %3 个</translation>
    </message>
    <message>
        <source>%1: the URDF does not parse: %2</source>
        <translation>%1：无法解析该 URDF：%2</translation>
    </message>
    <message>
        <source>%1: cannot open the file</source>
        <translation>%1：无法打开文件</translation>
    </message>
    <message>
        <source>%1: cannot read the file</source>
        <translation>%1：无法读取文件</translation>
    </message>
    <message>
        <source>%1: %2.model: expected one of %3, got &quot;%4&quot;</source>
        <translation>%1：%2.model：应为 %3 之一，实际为“%4”</translation>
    </message>
    <message>
        <source>%1: %2.current_unit_ma: an %3 has no current control, so no current unit</source>
        <translation>%1：%2.current_unit_ma：%3 没有电流控制，因此没有电流单位</translation>
    </message>
    <message>
        <source>%1: servos: the joint %2 of finger %3 has no servo; the DYNAMIXEL backend drives every joint of every finger</source>
        <translation>%1：servos：手指 %3 的关节 %2 没有舵机；DYNAMIXEL 后端驱动每根手指的每个关节</translation>
    </message>
    <message>
        <source>%1: operating_mode: expected 5 (current-based position) or 3 (position), got %2</source>
        <translation>%1：operating_mode：应为 5（基于电流的位置）或 3（位置），实际为 %2</translation>
    </message>
    <message>
        <source>%1: finger %2: the links above the tip link &apos;%3&apos; form a loop</source>
        <translation>%1：手指 %2：指尖连杆“%3”之上的连杆构成了环路</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CommandSource</name>
    <message>
        <source>no feasible force solution</source>
        <translation>没有可行的力解</translation>
    </message>
    <message>
        <source>finger %1 would need %2 N, above its limit of %3 N</source>
        <extracomment>The force (in newtons) a finger would have to apply exceeds the hand&apos;s limit for it.</extracomment>
        <translation>手指 %1 需要 %2 N，超过其上限 %3 N</translation>
    </message>
    <message>
        <source>the force solution is not finite</source>
        <translation>力解不是有限值</translation>
    </message>
    <message>
        <source>waiting for the fingertips to settle</source>
        <extracomment>After the approach the fingers get no force until no fingertip moves any more.</extracomment>
        <translation>正在等待指尖静止</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::CsvFile</name>
    <message>
        <source>cannot write the log %1: %2</source>
        <translation>无法写入日志 %1：%2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlBackend</name>
    <message>
        <source>%1: servos: missing; the DYNAMIXEL backend needs a servo for every finger joint (docs/dynamixel.md)</source>
        <translation>%1：servos：缺失；DYNAMIXEL 后端需要每个手指关节都有一个舵机（docs/dynamixel.md）</translation>
    </message>
    <message>
        <source>%1: palm down above the contacts, at no height from 1 to 30 cm do the fingers reach all three</source>
        <translation>%1：手掌朝下位于接触点上方时，在 1 到 30 cm 的任何高度手指都无法同时到达三个接触点</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlPort</name>
    <message>
        <source>baud rate %1: expected %2 to %3 for a DYNAMIXEL bus</source>
        <translation>波特率 %1：DYNAMIXEL 总线应为 %2 到 %3</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::DxlSession</name>
    <message>
        <source>the port went away: %1</source>
        <translation>端口已消失：%1</translation>
    </message>
    <message>
        <source>an unknown servo</source>
        <translation>未知的舵机</translation>
    </message>
    <message>
        <source>servo %1 (joint %2)</source>
        <extracomment>A servo on the DYNAMIXEL bus: its ID and the hand file&apos;s joint it drives.</extracomment>
        <translation>舵机 %1（关节 %2）</translation>
    </message>
    <message>
        <source>the hand file names %1 servos: expected 1 to %2</source>
        <translation>手文件列出了 %1 个舵机：应为 1 到 %2 个</translation>
    </message>
    <message>
        <source>%1 is an %2, which has no current control: current-based position control (operating mode 5) needs XM430 servos; set operating_mode 3</source>
        <translation>%1 是 %2，没有电流控制：基于电流的位置控制（工作模式 5）需要 XM430 舵机；请设置 operating_mode 3</translation>
    </message>
    <message>
        <source>%1 does not answer a PING</source>
        <translation>%1 不响应 PING</translation>
    </message>
    <message>
        <source>%1 answers a PING but not the setup</source>
        <translation>%1 响应 PING，但不响应设置</translation>
    </message>
    <message>
        <source>%1 refused a setup step: %2</source>
        <translation>%1 拒绝了一个设置步骤：%2</translation>
    </message>
    <message>
        <source>%1 is model %2 (%3), the hand file says %4 (%5)</source>
        <translation>%1 的型号是 %2（%3），手文件写的是 %4（%5）</translation>
    </message>
    <message>
        <source>%1 reports a hardware error; power it off and on, or reboot it</source>
        <translation>%1 报告硬件错误；请断电再上电，或重启它</translation>
    </message>
    <message numerus="yes">
        <source>%n servo(s) ready: torque on, bus watchdog %1 ms</source>
        <translation>
            <numerusform>%n 个舵机就绪：扭矩开启，总线看门狗 %1 ms</numerusform>
        </translation>
    </message>
    <message>
        <source>E-stop: goal current 0 and torque off for every servo</source>
        <translation>急停：所有舵机目标电流为 0 并关闭扭矩</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>已关闭</translation>
    </message>
    <message>
        <source>connecting to the servos</source>
        <translation>正在连接舵机</translation>
    </message>
    <message>
        <source>approaching</source>
        <translation>接近中</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>稳定中</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>传输中</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>保持</translation>
    </message>
    <message>
        <source>reconnecting to the servos</source>
        <translation>正在重新连接舵机</translation>
    </message>
    <message>
        <source>stopped (E-stop)</source>
        <translation>已停止（急停）</translation>
    </message>
    <message>
        <source>%1 missed %2 frames in a row</source>
        <translation>%1 连续 %2 帧未应答</translation>
    </message>
    <message>
        <source>no complete frame for %1 ms</source>
        <translation>%1 ms 内没有完整的帧</translation>
    </message>
    <message>
        <source>finger %1 cannot reach its target: goals held</source>
        <translation>手指 %1 无法到达目标：保持目标值</translation>
    </message>
    <message>
        <source>%1 would need %2 A, above its limit of %3 A: positions only</source>
        <translation>%1 需要 %2 A，超过其上限 %3 A：只发送位置</translation>
    </message>
    <message>
        <source>the fingers did not reach the grasp and come to rest within %1 s</source>
        <translation>手指未能在 %1 秒内到达抓取位置并静止</translation>
    </message>
    <message>
        <source>bit %1</source>
        <translation>位 %1</translation>
    </message>
    <message>
        <source>the alert bit, with no Hardware Error Status bit set</source>
        <translation>报警位，但 Hardware Error Status 中没有置位</translation>
    </message>
    <message>
        <source>%1: hardware error (%2): force commands stopped</source>
        <extracomment>%1 names the servo and its joint; %2 the e-manual&apos;s names of its hardware errors.</extracomment>
        <translation>%1：硬件错误（%2）：已停止力指令</translation>
    </message>
    <message>
        <source>%1: goals stopped, connecting again</source>
        <translation>%1：已停止目标值，正在重新连接</translation>
    </message>
    <message>
        <source>holding: the servos are back; press Stream to approach and command forces again</source>
        <translation>保持：舵机已恢复；按“传输”以重新接近并发送力指令</translation>
    </message>
    <message>
        <source>holding: press Stream to approach and command forces</source>
        <translation>保持：按“传输”以接近并发送力指令</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::LinkThread</name>
    <message>
        <source>the link runs on its own thread at real-time priority (SCHED_FIFO %1)</source>
        <translation>连接在独立线程中以实时优先级运行（SCHED_FIFO %1）</translation>
    </message>
    <message>
        <source>the link runs on its own thread at nice %1 (no real-time priority: %2)</source>
        <extracomment>nice: the Linux scheduling weight; lower is more CPU time.</extracomment>
        <translation>连接在独立线程中以 nice %1 运行（无实时优先级：%2）</translation>
    </message>
    <message>
        <source>the link runs on its own thread at normal priority: the system allows no higher one (%1)</source>
        <translation>连接在独立线程中以普通优先级运行：系统不允许更高的优先级（%1）</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::SerialLink</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>cannot open %1 (as %2): %3</source>
        <extracomment>%1 the port as given, %2 the path opened for it.</extracomment>
        <translation>无法打开 %1（作为 %2）：%3</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::Session</name>
    <message>
        <source>closed</source>
        <translation>已关闭</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <source>approaching</source>
        <extracomment>Fingers moving to the planned grasp before any force is commanded.</extracomment>
        <translation>正在接近</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>正在传输</translation>
    </message>
    <message>
        <source>holding</source>
        <translation>保持中</translation>
    </message>
    <message>
        <source>emergency stopped</source>
        <translation>已急停</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>正在重新连接</translation>
    </message>
    <message>
        <source>waiting for the port</source>
        <translation>正在等待端口</translation>
    </message>
    <message>
        <source>rate must be a positive number of commands per second, got %1</source>
        <translation>速率必须是每秒命令数的正数，实际为 %1</translation>
    </message>
    <message>
        <source>rate lowered from %1 Hz to %2 Hz: at %3 baud one direction carries at most %2 frames of 84 bytes per second (10 bits per byte)</source>
        <extracomment>Frames of the hand link; &quot;baud&quot; is the serial line speed in bits per second.</extracomment>
        <translation>速率从 %1 Hz 降至 %2 Hz：在 %3 波特下单向每秒最多传输 %2 个 84 字节的帧（每字节 10 位）</translation>
    </message>
    <message>
        <source>emergency stop: the port is not open, no ESTOP could be sent</source>
        <translation>急停：端口未打开，无法发送 ESTOP</translation>
    </message>
    <message>
        <source>emergency stop sent: the hand relaxes and stays relaxed until the next HELLO</source>
        <translation>已发送急停：机械手放松，并保持放松直到下一个 HELLO</translation>
    </message>
    <message>
        <source>lost the port %1 (%2): stopped commanding; reopening it every %3 ms</source>
        <translation>丢失端口 %1（%2）：已停止发送命令；每 %3 ms 重新打开一次</translation>
    </message>
    <message>
        <source>the hand acknowledged the emergency stop</source>
        <translation>机械手已确认急停</translation>
    </message>
    <message>
        <source>the hand reports error %1: %2</source>
        <translation>机械手报告错误 %1：%2</translation>
    </message>
    <message>
        <source>the hand speaks protocol version %1, expected %2</source>
        <translation>机械手使用协议版本 %1，应为 %2</translation>
    </message>
    <message>
        <source>the hand reports %1 fingers, expected 3</source>
        <translation>机械手报告有 %1 根手指，应为 3 根</translation>
    </message>
    <message>
        <source>the hand reports max_force %1 N for finger %2, expected a positive number</source>
        <extracomment>max_force is the largest force (newtons) a finger may be commanded to apply.</extracomment>
        <translation>机械手报告手指 %2 的 max_force 为 %1 N，应为正数</translation>
    </message>
    <message>
        <source>connected to %1 (max force %2, %3, %4 N); %5</source>
        <extracomment>The fingers first move to the planned grasp with zero force.</extracomment>
        <translation>已连接到 %1（最大力 %2、%3、%4 N）；%5</translation>
    </message>
    <message>
        <source>an unnamed hand</source>
        <translation>未命名的机械手</translation>
    </message>
    <message>
        <source>approaching the grasp at %1 Hz</source>
        <translation>以 %1 Hz 接近抓取位置</translation>
    </message>
    <message>
        <source>holding until asked to stream</source>
        <translation>保持，直到收到传输请求</translation>
    </message>
    <message>
        <source>the hand&apos;s watchdog tripped: it got no frame for 100 ms and relaxed</source>
        <translation>机械手看门狗触发：100 ms 内未收到帧，已放松</translation>
    </message>
    <message>
        <source>the hand refused a command above its force limit</source>
        <translation>机械手拒绝了超过其力上限的命令</translation>
    </message>
    <message>
        <source>force solution feasible again: commanding forces</source>
        <translation>力解再次可行：开始发送力命令</translation>
    </message>
    <message>
        <source>not sending forces, staying on HEARTBEAT: %1</source>
        <translation>不发送力，保持 HEARTBEAT：%1</translation>
    </message>
    <message>
        <source>approach failed: after %1 s finger %2 is still %3 mm from its target (tolerance %4 mm); not commanding forces</source>
        <translation>接近失败：%1 s 后手指 %2 距目标仍有 %3 mm（容差 %4 mm）；不发送力命令</translation>
    </message>
    <message>
        <source>incompatible hand</source>
        <extracomment>The hand answered but speaks another protocol version, has another finger count or bad force limits.</extracomment>
        <translation>不兼容的机械手</translation>
    </message>
    <message>
        <source>not streaming: %1</source>
        <translation>未传输：%1</translation>
    </message>
    <message>
        <source>TELEMETRY fingertip positions are finite again</source>
        <translation>TELEMETRY 的指尖位置已恢复为有限值</translation>
    </message>
    <message>
        <source>TELEMETRY finger %1 %2 is %3: expected finite fingertip positions (m); ignoring such frames and sending no forces until they are finite</source>
        <extracomment>%1 finger number, %2 coordinate (x, y or z), %3 NaN, +inf or -inf.</extracomment>
        <translation>TELEMETRY 手指 %1 的 %2 为 %3：应为有限的指尖位置（m）；忽略此类帧，在其恢复为有限值之前不发送力</translation>
    </message>
    <message>
        <source>approach done: every fingertip within %1 mm of its target</source>
        <translation>接近完成：每个指尖距目标不超过 %1 mm</translation>
    </message>
    <message>
        <source>no hand answered: %1 HELLO frames %2 ms apart on %3 got no HELLO_ACK</source>
        <translation>没有机械手应答：在 %3 上以 %2 ms 间隔发送的 %1 个 HELLO 帧均未收到 HELLO_ACK</translation>
    </message>
    <message>
        <source>%1; still trying</source>
        <translation>%1；仍在重试</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>开始发送力命令</translation>
    </message>
    <message>
        <source>the line drains again: commanding resumes (%1 COMMAND frames skipped so far)</source>
        <translation>线路恢复畅通：继续发送命令（迄今跳过 %1 个 COMMAND 帧）</translation>
    </message>
    <message>
        <source>the line is not draining: the previous frame has not left the host, so COMMAND frames are skipped rather than sent late</source>
        <translation>线路未排空：上一帧尚未离开主机，因此跳过 COMMAND 帧，而不是延迟发送</translation>
    </message>
    <message>
        <source>settling</source>
        <extracomment>After the approach: the fingers hold the targets with zero force until they stop moving.</extracomment>
        <translation>正在静止</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms</source>
        <translation>指尖在 %1 ms 后静止</translation>
    </message>
    <message>
        <source>fingertips settled after %1 ms: %2</source>
        <translation>指尖在 %1 ms 后静止：%2</translation>
    </message>
    <message>
        <source>approach failed: after %1 s the fingertips have not settled: finger %2 still moved %3 mm between two TELEMETRY frames (settle tolerance %4 mm); not commanding forces</source>
        <extracomment>Settle tolerance: how far a fingertip may move between two TELEMETRY frames and count as at rest.</extracomment>
        <translation>接近失败：%1 s 后指尖仍未静止：手指 %2 在两帧 TELEMETRY 之间仍移动了 %3 mm（静止容差 %4 mm）；不发送力指令</translation>
    </message>
    <message>
        <source>held after the lost link: heartbeats only, no force until asked to stream again</source>
        <translation>连接丢失后保持：只发送心跳，再次收到传输请求之前不施加任何力</translation>
    </message>
    <message>
        <source>the hand relaxed on its own (status 0x%1): re-arming it with HELLO, then holding without forces until asked to stream again</source>
        <translation>机械手自行放松（状态 0x%1）：以 HELLO 重新使能，然后保持且不施加力，直到再次收到传输请求</translation>
    </message>
    <message>
        <source>the port %1 is back: a HELLO, then holding without forces until asked to stream again</source>
        <extracomment>It may be another hand, or the same one after a power cycle: it gets no force until the user asks.</extracomment>
        <translation>端口 %1 已恢复：发送一个 HELLO，然后保持且不施加力，直到再次收到传输请求</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding and sent ESTOP; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>%1 ms 内没有 TELEMETRY：已停止发送命令并发送 ESTOP；以 HELLO 重新连接，然后保持且不施加力，直到再次收到传输请求</translation>
    </message>
    <message>
        <source>no TELEMETRY for %1 ms: stopped commanding; reconnecting with HELLO, then holding without forces until asked to stream again</source>
        <translation>%1 ms 内没有 TELEMETRY：已停止发送命令；以 HELLO 重新连接，然后保持且不施加力，直到再次收到传输请求</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TeleopLoop</name>
    <message>
        <source>grasp taken at the measured fingertips (largest offset from the plan: finger %1, %2 mm)</source>
        <extracomment>The grasp is rebuilt where the fingertips came to rest; the offset is the largest distance from the planned fingertip.</extracomment>
        <translation>已在测得的指尖位置建立抓取（与计划的最大偏差：手指 %1，%2 mm）</translation>
    </message>
    <message>
        <source>the initial grasp is not feasible at the measured fingertips: %1</source>
        <extracomment>The grasp rebuilt where the fingertips came to rest is invalid or has no feasible grasping force; %1 says why.</extracomment>
        <translation>在测得的指尖位置初始抓取不可行：%1</translation>
    </message>
</context>
<context>
    <name>trigrasp::hw::TtyPort</name>
    <message>
        <source>another program has it open (locked)</source>
        <translation>另一个程序已打开它（已锁定）</translation>
    </message>
    <message>
        <source>not a serial port or terminal</source>
        <translation>不是串口或终端</translation>
    </message>
    <message>
        <source>the device hung up</source>
        <translation>设备已断开连接</translation>
    </message>
    <message>
        <source>cannot set it to %1 baud, 8N1: %2</source>
        <translation>无法设置为 %1 波特、8N1：%2</translation>
    </message>
</context>
<context>
    <name>trigrasp::json</name>
    <message>
        <source>expected a finite number, got the literal %1</source>
        <translation>应为有限数，实际为字面量 %1</translation>
    </message>
    <message>
        <source>expected a JSON number, got %1</source>
        <translation>应为 JSON 数字，实际为 %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1, beyond the largest double</source>
        <translation>应为有限数，实际为 %1，超出最大的 double</translation>
    </message>
    <message>
        <source>expected a number a double can hold, got %1, nearer to zero than the smallest double</source>
        <translation>应为 double 能表示的数，实际为 %1，比最小的 double 更接近零</translation>
    </message>
    <message>
        <source>expected each key once in an object, got it twice</source>
        <translation>对象中每个键应只出现一次，实际出现两次</translation>
    </message>
    <message>
        <source>expected valid JSON, got %1 at line %2, column %3</source>
        <translation>应为有效的 JSON，实际在第 %2 行第 %3 列出现 %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <extracomment>A field of a JSON document (&quot;friction.mu0&quot;), then what is wrong with it.</extracomment>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>1 entry</source>
        <translation>1 个条目</translation>
    </message>
    <message>
        <source>%1 entries</source>
        <translation>%1 个条目</translation>
    </message>
    <message>
        <source>an empty array</source>
        <translation>空数组</translation>
    </message>
    <message>
        <source>an array of %1</source>
        <translation>含 %1 的数组</translation>
    </message>
    <message>
        <source>1 number</source>
        <translation>1 个数字</translation>
    </message>
    <message>
        <source>%1 numbers</source>
        <translation>%1 个数字</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>对象</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>缺失值</translation>
    </message>
    <message>
        <source>expected a number, got %1</source>
        <translation>应为数字，实际为 %1</translation>
    </message>
    <message>
        <source>expected a finite number, got %1</source>
        <translation>应为有限数，实际为 %1</translation>
    </message>
    <message>
        <source>expected a positive number, got %1</source>
        <translation>应为正数，实际为 %1</translation>
    </message>
    <message>
        <source>expected true or false, got %1</source>
        <translation>应为 true 或 false，实际为 %1</translation>
    </message>
    <message>
        <source>expected an array of 3 numbers, got %1</source>
        <translation>应为含 3 个数字的数组，实际为 %1</translation>
    </message>
    <message>
        <source>expected an object, got %1</source>
        <translation>应为对象，实际为 %1</translation>
    </message>
    <message>
        <source>expected an array, got %1</source>
        <translation>应为数组，实际为 %1</translation>
    </message>
    <message>
        <source>expected %1 entries, got %2</source>
        <translation>应为 %1 个条目，实际为 %2 个</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <extracomment>%1 names what the field holds (&quot;an array of 3 contacts&quot;).</extracomment>
        <translation>应为 %1，实际为 %2</translation>
    </message>
    <message>
        <source>expected one of the keys %1, got an unknown key</source>
        <extracomment>%1 lists the keys the object may have.</extracomment>
        <translation>应为键 %1 之一，实际为未知的键</translation>
    </message>
    <message>
        <source>3 fingertip positions [x, y, z]</source>
        <translation>3 个指尖位置 [x, y, z]</translation>
    </message>
    <message>
        <source>an array of 6 numbers [Fx, Fy, Fz, Mx, My, Mz]</source>
        <translation>由 6 个数组成的数组 [Fx, Fy, Fz, Mx, My, Mz]</translation>
    </message>
    <message>
        <source>expected a JSON object, got no text</source>
        <translation>应为 JSON 对象，实际没有文本</translation>
    </message>
    <message>
        <source>expected a JSON object, got %1</source>
        <translation>应为 JSON 对象，实际为 %1</translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <extracomment>A syntax error, then the field where it is.</extracomment>
        <translation>%1（在 %2 中）</translation>
    </message>
    <message>
        <source>expected a JSON object, got an array</source>
        <translation>应为 JSON 对象，实际为数组</translation>
    </message>
    <message>
        <source>an array of 3 forces in newtons</source>
        <translation>由 3 个力（牛顿）组成的数组</translation>
    </message>
    <message>
        <source>3 contacts</source>
        <translation>3 个接触点</translation>
    </message>
    <message>
        <source>3 forces [fx, fy, fz]</source>
        <translation>3 个力 [fx, fy, fz]</translation>
    </message>
</context>
<context>
    <name>trigrasp::quality</name>
    <message>
        <source>edges: expected an integer from %1 to %2, got %3</source>
        <translation>棱数：应为 %1 到 %2 之间的整数，实际为 %3</translation>
    </message>
    <message>
        <source>robust samples: expected at least 1, got %1</source>
        <translation>鲁棒采样数：应至少为 1，实际为 %1</translation>
    </message>
    <message>
        <source>dmu: expected a number from 0 up to mu (%1), not included, got %2</source>
        <translation>dmu：应为从 0 到 mu（%1，不含）之间的数，实际为 %2</translation>
    </message>
    <message>
        <source>dpos: expected a finite length &gt;= 0, got %1</source>
        <translation>dpos：应为有限长度 &gt;= 0，实际为 %1</translation>
    </message>
    <message>
        <source>surface samples: expected a mesh with a positive finite area and a count &gt;= 0, got area %1 and count %2</source>
        <translation>表面采样：应为面积为有限正数的网格且数量 &gt;= 0，实际面积为 %1，数量为 %2</translation>
    </message>
    <message>
        <source>synthesis: expected at least one grasp to keep, three samples and a keep fraction in [0, 1], got %1 grasps, %2 samples and %3</source>
        <translation>合成：应至少保留一个抓取、三个采样点且保留比例在 [0, 1] 内，实际为 %1 个抓取、%2 个采样点和 %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite non-zero vector, got %3</source>
        <translation>接触点 %1 %2：应为有限的非零向量，实际为 %3</translation>
    </message>
    <message>
        <source>contact %1 %2: expected a finite vector, got %3</source>
        <translation>接触点 %1 %2：应为有限向量，实际为 %3</translation>
    </message>
    <message>
        <source>%1: expected a positive finite number, got %2</source>
        <translation>%1：应为有限正数，实际为 %2</translation>
    </message>
    <message>
        <source>centre of mass: expected a finite vector, got %1</source>
        <translation>质心：应为有限向量，实际为 %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::scene</name>
    <message>
        <source>the mesh is not closed: volume, centre of mass and inertia are those of the surface closed by its origin cones, not of a solid</source>
        <extracomment>The origin cones: the volume is summed over cones from the origin to each triangle.</extracomment>
        <translation>网格未封闭：体积、质心和惯量是由其原点锥封闭的表面的值，而非实体的值</translation>
    </message>
    <message>
        <source>the mesh encloses no volume: no centre of mass or inertia</source>
        <translation>网格未包围任何体积：没有质心和惯量</translation>
    </message>
    <message>
        <source>the mesh encloses a negative volume: it is wound inward</source>
        <translation>网格包围的体积为负：其绕向朝内</translation>
    </message>
    <message>
        <source>dropped %1 of %2 triangles with a NaN or infinite coordinate</source>
        <translation>已丢弃 %2 个三角形中含 NaN 或无穷坐标的 %1 个</translation>
    </message>
    <message>
        <source>dropped %1 of %2 degenerate triangles (zero area)</source>
        <translation>已丢弃 %2 个三角形中的 %1 个退化三角形（面积为零）</translation>
    </message>
    <message>
        <source>the mesh is open (%1 boundary edges): volume, centre of mass and inertia are not those of a solid</source>
        <translation>网格不封闭（%1 条边界边）：体积、质心和惯量并非实体的值</translation>
    </message>
    <message>
        <source>%1 non-manifold edges (shared by three or more triangles): mass properties are unreliable</source>
        <translation>%1 条非流形边（由三个或更多三角形共享）：质量属性不可靠</translation>
    </message>
    <message>
        <source>the surface has no consistent winding: mass properties are unreliable</source>
        <translation>表面没有一致的绕向：质量属性不可靠</translation>
    </message>
    <message>
        <source>re-wound %1 triangles to a consistent outward winding</source>
        <translation>已将 %1 个三角形重新调整为一致的朝外绕向</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: no such file</source>
        <translation>无法打开网格 &apos;%1&apos;：文件不存在</translation>
    </message>
    <message>
        <source>cannot open mesh &apos;%1&apos;: not a regular file</source>
        <translation>无法打开网格 &apos;%1&apos;：不是常规文件</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: the file is empty (0 bytes)</source>
        <translation>无法读取网格 &apos;%1&apos;：文件为空（0 字节）</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a mesh file extension (%2), got %3</source>
        <extracomment>%2 lists file extensions, %3 the file&apos;s own (&apos;.txt&apos;) or &quot;no extension&quot;.</extracomment>
        <translation>无法读取网格 &apos;%1&apos;：应为网格文件扩展名（%2），实际为 %3</translation>
    </message>
    <message>
        <source>&apos;no extension&apos;</source>
        <translation>&apos;无扩展名&apos;</translation>
    </message>
    <message>
        <source>%1: expected a finite positive number, got %2</source>
        <translation>%1：应为有限正数，实际为 %2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: %2</source>
        <extracomment>%2 is the importer&apos;s own message.</extracomment>
        <translation>无法读取网格 &apos;%1&apos;：%2</translation>
    </message>
    <message>
        <source>cannot read mesh &apos;%1&apos;: expected a valid .%2 file, assimp says: %3</source>
        <extracomment>%2 is a file extension; %3 the importer&apos;s (assimp&apos;s) own message.</extracomment>
        <translation>无法读取网格 &apos;%1&apos;：应为有效的 .%2 文件，assimp 报告：%3</translation>
    </message>
    <message>
        <source>expected at least one usable triangle, got none</source>
        <translation>应至少有一个可用的三角形，实际一个也没有</translation>
    </message>
    <message>
        <source>%1 (all %2 were degenerate or non-finite)</source>
        <translation>%1（全部 %2 个均退化或含非有限值）</translation>
    </message>
    <message>
        <source>%1 (%2 points/lines ignored)</source>
        <translation>%1（已忽略 %2 个点/线）</translation>
    </message>
    <message>
        <source>cannot use mesh &apos;%1&apos;: %2</source>
        <translation>无法使用网格 &apos;%1&apos;：%2</translation>
    </message>
    <message>
        <source>dropped %1 triangles whose vertex indices are out of range</source>
        <translation>已丢弃 %1 个顶点索引越界的三角形</translation>
    </message>
    <message>
        <source>ignored %1 point and line primitives</source>
        <translation>已忽略 %1 个点和线图元</translation>
    </message>
    <message>
        <source>loading cancelled</source>
        <translation>已取消加载</translation>
    </message>
    <message>
        <source>automatic contacts: the ray at %1 degrees misses the object</source>
        <translation>自动接触点：%1 度方向的射线未击中物体</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>expected [x, y, z, angle_rad], got %1</source>
        <translation>应为 [x, y, z, angle_rad]，实际为 %1</translation>
    </message>
    <message>
        <source>expected a non-zero axis, got %1</source>
        <translation>应为非零轴，实际为 %1</translation>
    </message>
    <message>
        <source>expected a scene document (a JSON object), got %1</source>
        <translation>应为场景文档（JSON 对象），实际为 %1</translation>
    </message>
    <message>
        <source>an empty file</source>
        <translation>空文件</translation>
    </message>
    <message>
        <source>only white space</source>
        <translation>纯空白字符</translation>
    </message>
    <message>
        <source>expected a JSON object at the top level, got an array</source>
        <translation>顶层应为 JSON 对象，实际为数组</translation>
    </message>
    <message>
        <source>the file is %1, written by a newer TriGrasp; this one reads %2 only</source>
        <translation>该文件为 %1，由较新版本的 TriGrasp 写入；此版本只能读取 %2</translation>
    </message>
    <message>
        <source>expected %1, got %2</source>
        <translation>应为 %1，实际为 %2</translation>
    </message>
    <message>
        <source>expected a file path, got %1</source>
        <translation>应为文件路径，实际为 %1</translation>
    </message>
    <message>
        <source>expected a positive scale, got %1</source>
        <translation>应为正的缩放比例，实际为 %1</translation>
    </message>
    <message>
        <source>expected a non-zero normal, got %1</source>
        <translation>应为非零法向，实际为 %1</translation>
    </message>
    <message>
        <source>expected a number strictly between 0 and 1, got %1</source>
        <translation>应为严格介于 0 和 1 之间的数，实际为 %1</translation>
    </message>
    <message>
        <source>expected at least twice capsule_radius, %1, got %2 (radius %3)</source>
        <extracomment>capsule_radius is a field name of the scene file.</extracomment>
        <translation>应至少为 capsule_radius 的两倍，即 %1，实际为 %2（半径 %3）</translation>
    </message>
    <message>
        <source>expected three positive numbers, got %1</source>
        <translation>应为三个正数，实际为 %1</translation>
    </message>
    <message>
        <source>cannot open scene &apos;%1&apos;: %2</source>
        <extracomment>%2 is the system&apos;s reason.</extracomment>
        <translation>无法打开场景 &apos;%1&apos;：%2</translation>
    </message>
    <message>
        <source>cannot write scene &apos;%1&apos;: %2</source>
        <translation>无法写入场景 &apos;%1&apos;：%2</translation>
    </message>
    <message>
        <source>an array of 3 contacts</source>
        <translation>由 3 个接触点组成的数组</translation>
    </message>
    <message>
        <source>the grasp fails at the object&apos;s pose</source>
        <translation>在物体当前位姿下抓取失败</translation>
    </message>
    <message>
        <source>finger %1 (%2.position): expected a point on the surface (within %3 m, %4% of the object&apos;s size), got one %5 m from it</source>
        <translation>手指 %1（%2.position）：应为表面上的点（距离不超过 %3 m，即物体尺寸的 %4%），实际距表面 %5 m</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal pointing into the object, got one pointing out of it (%3 degrees from the surface normal)</source>
        <translation>手指 %1（%2.normal）：应为指向物体内部的法向，实际指向外部（与表面法向相差 %3 度）</translation>
    </message>
    <message>
        <source>finger %1 (%2.normal): expected a normal within %3 degrees of the surface normal, got one %4 degrees from it</source>
        <translation>手指 %1（%2.normal）：应为与表面法向相差不超过 %3 度的法向，实际相差 %4 度</translation>
    </message>
    <message>
        <source>expected an angle from 0 to 180 degrees, got %1</source>
        <translation>应为 0 到 180 度之间的角度，实际为 %1</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ClassroomPanel</name>
    <message>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <source>Numbers</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>◀ Previous</source>
        <translation>◀ 上一步</translation>
    </message>
    <message>
        <source>Next ▶</source>
        <translation>下一步 ▶</translation>
    </message>
    <message>
        <source>Projector mode</source>
        <translation>投影模式</translation>
    </message>
    <message>
        <source>Step through</source>
        <translation>逐步讲解</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ComparisonsView</name>
    <message>
        <source>Quantity</source>
        <translation>量</translation>
    </message>
    <message>
        <source>Exact / closed form</source>
        <translation>精确 / 闭式</translation>
    </message>
    <message>
        <source>Paper literal / full optimum</source>
        <translation>论文原式 / 完全最优</translation>
    </message>
    <message>
        <source>Difference</source>
        <translation>差异</translation>
    </message>
    <message>
        <source>Stage</source>
        <extracomment>multiplications / additions, as in the paper&apos;s Table 1</extracomment>
        <translation>阶段</translation>
    </message>
    <message>
        <source>Measured (mul / add)</source>
        <translation>实测（乘 / 加）</translation>
    </message>
    <message>
        <source>Paper Table 1 (mul / add)</source>
        <translation>论文表 1（乘 / 加）</translation>
    </message>
    <message>
        <source>The paper&apos;s literal variants and the full optimum, for the current state</source>
        <translation>论文原式的各变体与完全最优解（当前状态）</translation>
    </message>
    <message>
        <source>Operation counts per frame, measured on a counting scalar</source>
        <translation>每帧运算次数（用计数标量测得）</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>unavailable</source>
        <translation>不可用</translation>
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
        <translation>不同</translation>
    </message>
    <message>
        <source>agree</source>
        <translation>一致</translation>
    </message>
    <message>
        <source>squeeze |Nλ| (N), closed form vs full optimum</source>
        <extracomment>squeeze: the magnitude of the internal force |N lambda|, newtons</extracomment>
        <translation>夹紧量 |Nλ| (N)，闭式解与完全最优解对比</translation>
    </message>
    <message>
        <source>not converged</source>
        <translation>未收敛</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
    <message>
        <source>|fm%1| (N), eq 13 vs reduced eqs 21–24</source>
        <extracomment>fm: manipulation force; the paper&apos;s reduced scheme is eqs 21-24</extracomment>
        <translation>|fm%1| (N)，式 13 与简化式 21–24 对比</translation>
    </message>
    <message>
        <source>bound a%1 (N), eqs 39–41</source>
        <translation>下界 a%1 (N)，式 39–41</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>time (µs), one full step vs the optimum (mean of %1 and %2 calls)</source>
        <extracomment>mean time of one call in microseconds, measured now; %1 and %2 are how many calls were timed</extracomment>
        <translation>时间（µs），完整一步与最优解对比（%1 次与 %2 次调用的平均）</translation>
    </message>
    <message>
        <source>total: the manipulation force, the worst of the paper&apos;s four rotation cases, the grasping force and the internal force, as the paper&apos;s Table 1 adds them. Not in it: rotation_triad (the fallback for tips that are not rigid to round-off, as measured tips are) and diagnostics (screw axis, residual, margins).</source>
        <extracomment>rotation_triad and diagnostics are row names of the table</extracomment>
        <translation>total：操作力、论文四种旋转情形中最差者、抓持力与内力之和，与论文表 1 的加法相同。不包括：rotation_triad（指尖在舍入误差内不刚性时的后备方法，测得的指尖即如此）与 diagnostics（螺旋轴、残差、裕度）。</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::FindGraspsDialog</name>
    <message>
        <source>Find Grasps</source>
        <translation>查找抓取</translation>
    </message>
    <message>
        <source>Surface samples</source>
        <translation>表面采样点</translation>
    </message>
    <message>
        <source>Best K</source>
        <translation>最佳 K 个</translation>
    </message>
    <message>
        <source>Rank by</source>
        <translation>排序依据</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>搜索</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>没有打开的物体。</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>正在搜索…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>No force-closure grasp among these samples.</source>
        <translation>这些采样点中没有力封闭的抓取。</translation>
    </message>
    <message>
        <source>%1 grasps found; point at one to see it, click to apply it.</source>
        <translation>找到 %1 个抓取；指向其中一个可预览，单击即可应用。</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::GraspDocument</name>
    <message numerus="yes">
        <source>Place %n more contact(s) on the object</source>
        <translation>
            <numerusform>再在物体上放置 %n 个接触点</numerusform>
        </translation>
    </message>
    <message>
        <source>the object</source>
        <translation>物体</translation>
    </message>
    <message>
        <source>the table</source>
        <translation>桌面</translation>
    </message>
    <message>
        <source>box %1</source>
        <translation>方块 %1</translation>
    </message>
    <message>
        <source>finger %1</source>
        <translation>手指 %1</translation>
    </message>
    <message>
        <source>%1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 and %2 are bodies such as &quot;finger 3&quot; and &quot;the table&quot;; %3 the penetration depth</extracomment>
        <translation>%1 与 %2 碰撞（深 %3 mm）</translation>
    </message>
    <message>
        <source>no contacts were placed automatically (%1): place three with Place Contacts</source>
        <translation>未能自动放置接触点（%1）：请用“放置接触点”放置三个</translation>
    </message>
    <message>
        <source>expected a finite unit scale &gt; 0, got %1</source>
        <extracomment>a unit scale is metres per unit of the mesh file; %1 the number given</extracomment>
        <translation>应为有限且 &gt; 0 的单位比例，实际为 %1</translation>
    </message>
    <message>
        <source>no object is open</source>
        <translation>没有打开的物体</translation>
    </message>
    <message>
        <source>the grasp could not be computed at that size: %1</source>
        <extracomment>%1 why the grasp model refuses the rescaled contacts</extracomment>
        <translation>在该尺寸下无法计算抓取：%1</translation>
    </message>
    <message>
        <source>in each of the %1 planes tried a ray misses the object</source>
        <extracomment>automatic placement; %1 the number of planes tried</extracomment>
        <translation>在尝试的全部 %1 个平面中，都有射线未击中物体</translation>
    </message>
    <message>
        <source>none of the %1 placements tried works: %2 have no feasible grasp, %3 collide (first: %4)</source>
        <extracomment>automatic placement; %1 placements tried, %2 of them infeasible, %3 colliding, %4 the first problem met</extracomment>
        <translation>尝试的 %1 种放置都不可行：%2 种没有可行抓取，%3 种发生碰撞（首个：%4）</translation>
    </message>
    <message>
        <source>a link of the hand</source>
        <translation>手的一个连杆</translation>
    </message>
    <message>
        <source>the scene&apos;s hand was not loaded: %1</source>
        <extracomment>%1 why the scene&apos;s hand file could not be read</extracomment>
        <translation>场景中的手未能加载：%1</translation>
    </message>
    <message>
        <source>The hand&apos;s link %1 collides with %2 (%3 mm deep)</source>
        <extracomment>%1 a link&apos;s name in the hand&apos;s URDF, %2 a body such as &quot;the table&quot;, %3 the depth</extracomment>
        <translation>手的连杆 %1 与%2相撞（深 %3 mm）</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::HandPanel</name>
    <message>
        <source>Serial port of the hand, or a path such as /dev/pts/3</source>
        <translation>机械手的串口，或 /dev/pts/3 这样的路径</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source> Hz</source>
        <extracomment>Hz: commands per second sent to the hand.</extracomment>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Follow hand</source>
        <extracomment>Follow hand: the object&apos;s pose is computed from the hand&apos;s measured fingertips.</extracomment>
        <translation>跟随机械手</translation>
    </message>
    <message>
        <source>Drive</source>
        <extracomment>Drive: the object dragged in the viewport sets the fingertip targets.</extracomment>
        <translation>驱动</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>传输</translation>
    </message>
    <message>
        <source>Approach the planned grasp, then stream fingertip forces</source>
        <translation>接近规划的抓取位置，然后传输指尖力</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>急停 (Esc)</translation>
    </message>
    <message>
        <source>Sends ESTOP: the hand relaxes every finger at once</source>
        <translation>发送 ESTOP：机械手立即放松所有手指</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>端口</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>速率</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>模式</translation>
    </message>
    <message>
        <source>At %1 baud the line carries at most %2 commands/s (84-byte frames, 10 bits per byte): %3 Hz will be lowered to %2 Hz.</source>
        <translation>在 %1 波特下线路每秒最多传输 %2 条命令（84 字节帧，每字节 10 位）：%3 Hz 将降至 %2 Hz。</translation>
    </message>
    <message>
        <source>At %1 baud the line carries up to %2 commands/s.</source>
        <translation>在 %1 波特下线路每秒最多传输 %2 条命令。</translation>
    </message>
    <message>
        <source>emergency stop: not connected, nothing was sent</source>
        <translation>急停：未连接，未发送任何内容</translation>
    </message>
    <message>
        <source>Error: </source>
        <translation>错误：</translation>
    </message>
    <message>
        <source>Warning: </source>
        <translation>警告：</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <source>Not connected.</source>
        <translation>未连接。</translation>
    </message>
    <message>
        <source>No grasp to teleoperate.</source>
        <translation>没有可遥操作的抓取。</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>状态：%1</translation>
    </message>
    <message>
        <source> — forces withheld: %1</source>
        <extracomment>Forces are not sent while the solution is infeasible; only HEARTBEAT frames keep the link alive.</extracomment>
        <translation> — 力被暂缓：%1</translation>
    </message>
    <message>
        <source>relaxed</source>
        <translation>已放松</translation>
    </message>
    <message>
        <source>watchdog tripped</source>
        <extracomment>The hand&apos;s own watchdog: it relaxes after 100 ms without a valid frame.</extracomment>
        <translation>看门狗已触发</translation>
    </message>
    <message>
        <source>refused an over-force command</source>
        <translation>拒绝了超力命令</translation>
    </message>
    <message>
        <source>Hand: %1, max force %2 / %3 / %4 N; status: %5</source>
        <translation>机械手：%1，最大力 %2 / %3 / %4 N；状态：%5</translation>
    </message>
    <message>
        <source>(none yet)</source>
        <translation>（尚无）</translation>
    </message>
    <message>
        <source>armed</source>
        <translation>已使能</translation>
    </message>
    <message>
        <source>finger %1: no sensor</source>
        <extracomment>Magnitude of the force a finger measures, in newtons; &quot;no sensor&quot; when the hand reports NaN.</extracomment>
        <translation>手指 %1：无传感器</translation>
    </message>
    <message>
        <source>finger %1: %2 N</source>
        <translation>手指 %1：%2 N</translation>
    </message>
    <message>
        <source>Measured forces: %1</source>
        <translation>实测力：%1</translation>
    </message>
    <message>
        <source>Link at %1 Hz: sent %2 (commands %3, heartbeats %4, withheld %5); received %6 (telemetry %7); lost %8; CRC errors %9; bad frames %10; reconnects %11; telemetry to command %12 µs median, %13 µs max</source>
        <translation>链路 %1 Hz：已发送 %2（命令 %3，心跳 %4，暂缓 %5）；已接收 %6（遥测 %7）；丢失 %8；CRC 错误 %9；错误帧 %10；重连 %11；遥测到命令中位数 %12 µs，最大 %13 µs</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 毫秒</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 — %2 old: no TELEMETRY since</source>
        <extracomment>%1 a hand value, %2 how long ago the TELEMETRY it comes from arrived.</extracomment>
        <translation>%1 — 已过去 %2：此后没有 TELEMETRY</translation>
    </message>
    <message>
        <source>%1 (%2 ago)</source>
        <translation>%1（%2 前）</translation>
    </message>
    <message>
        <source>Connecting…</source>
        <translation>正在连接…</translation>
    </message>
    <message>
        <source> — held after the link was lost: no force until Stream is pressed again</source>
        <extracomment>After the link to the hand was lost, whatever hand answers again gets no force until the user asks.</extracomment>
        <translation> — 连接丢失后保持：再次按下“传输”之前不施加任何力</translation>
    </message>
    <message>
        <source>Hand: no TELEMETRY yet</source>
        <translation>机械手：尚无 TELEMETRY</translation>
    </message>
    <message>
        <source>Hand link lost: no TELEMETRY for %1; the hand gets no force</source>
        <translation>与机械手的连接丢失：%1 内没有 TELEMETRY；机械手不会收到任何力</translation>
    </message>
    <message>
        <source>Hand link lost: the hand gets no force</source>
        <translation>与机械手的连接丢失：机械手不会收到任何力</translation>
    </message>
    <message>
        <source>Hand link was lost: held, no force until Stream is pressed again</source>
        <translation>与机械手的连接曾丢失：保持，再次按下“传输”之前不施加任何力</translation>
    </message>
    <message>
        <source>Hand link: no TELEMETRY for %1</source>
        <translation>与机械手的连接：%1 内没有 TELEMETRY</translation>
    </message>
    <message>
        <source>Backend</source>
        <translation>后端</translation>
    </message>
    <message>
        <source>TriGrasp protocol</source>
        <extracomment>The hand has its own controller and speaks TriGrasp&apos;s protocol (docs/protocol.md).</extracomment>
        <translation>TriGrasp 协议</translation>
    </message>
    <message>
        <source>DYNAMIXEL servo bus</source>
        <extracomment>The hand is a bus of DYNAMIXEL servos driven directly (docs/dynamixel.md).</extracomment>
        <translation>DYNAMIXEL 舵机总线</translation>
    </message>
    <message>
        <source>How the hand is driven: its own controller over the TriGrasp protocol, or the DYNAMIXEL servos of the scene&apos;s hand file, with joint positions and currents from the grasp</source>
        <translation>手的驱动方式：通过 TriGrasp 协议由其自带控制器驱动，或直接驱动场景手文件中的 DYNAMIXEL 舵机，关节位置和电流由抓取计算得出</translation>
    </message>
    <message>
        <source>Each frame: one SYNC READ of every servo&apos;s position and current, and one SYNC WRITE of their goal positions and currents.</source>
        <translation>每帧：一次 SYNC READ 读取所有舵机的位置和电流，一次 SYNC WRITE 写入它们的目标位置和电流。</translation>
    </message>
    <message>
        <source>the scene has no hand: the DYNAMIXEL backend drives the servos its hand file names</source>
        <translation>场景中没有手：DYNAMIXEL 后端驱动的是其手文件中列出的舵机</translation>
    </message>
    <message>
        <source>Servo bus: each joint&apos;s force bounded by its servo&apos;s current limit; status: %1</source>
        <translation>舵机总线：每个关节的力受其舵机电流上限限制；状态：%1</translation>
    </message>
    <message>
        <source>commanding forces</source>
        <translation>正在发送力指令</translation>
    </message>
    <message>
        <source>no forces</source>
        <translation>无力指令</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::JointsPanel</name>
    <message>
        <source>Joint</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>Finger</source>
        <translation>手指</translation>
    </message>
    <message>
        <source>Value</source>
        <extracomment>a joint&apos;s angle (or a prismatic joint&apos;s position)</extracomment>
        <translation>数值</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>限位</translation>
    </message>
    <message>
        <source>Torque</source>
        <extracomment>the torque tau = J^T ff the joint&apos;s motor needs</extracomment>
        <translation>力矩</translation>
    </message>
    <message>
        <source>Torque limit</source>
        <translation>力矩上限</translation>
    </message>
    <message>
        <source>Load</source>
        <extracomment>the torque as a share of its limit</extracomment>
        <translation>负载</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>no limits</source>
        <extracomment>a continuous joint: it turns without limits</extracomment>
        <translation>无限位</translation>
    </message>
    <message>
        <source>This scene has no hand. A scene&apos;s &quot;hand&quot; key names one (docs/hand-format.md).</source>
        <translation>此场景没有手。场景的“hand”键可指定一只手（docs/hand-format.md）。</translation>
    </message>
    <message>
        <source>%1: %2 joints, torques for the final forces</source>
        <extracomment>%1 the hand&apos;s name (from its URDF), %2 the number of moving joints</extracomment>
        <translation>%1：%2 个关节，最终力对应的力矩</translation>
    </message>
    <message>
        <source>Finger %1 is out of reach: %2 mm short</source>
        <extracomment>%1 a finger (1..3), %2 how far its tip stays from its contact, in mm</extracomment>
        <translation>手指 %1 够不到：差 %2 mm</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::MatricesView</name>
    <message>
        <source>Place three contacts to see the matrices.</source>
        <translation>放置三个接触点以查看矩阵。</translation>
    </message>
    <message>
        <source>λ, internal-force coefficients (eq 6, |Nλ| = 1 at the initial grasp):</source>
        <translation>λ，内力系数（式 6，初始抓取时 |Nλ| = 1）：</translation>
    </message>
    <message>
        <source>R, rotation since the initial grasp (Appendix B):</source>
        <translation>R，自初始抓取以来的旋转（附录 B）：</translation>
    </message>
    <message>
        <source>W, grasp matrix (eq 1), 6×9:</source>
        <extracomment>W: the grasp matrix of eq 1, fingertip positions in metres</extracomment>
        <translation>W，抓取矩阵（式 1），6×9：</translation>
    </message>
    <message>
        <source>N = [N1 N2 N3], internal-force basis (eq 5), 9×3 (m):</source>
        <extracomment>N: the internal-force basis of eq 5</extracomment>
        <translation>N = [N1 N2 N3]，内力基（式 5），9×3 (m)：</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::NumberField</name>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>a number is needed here</source>
        <translation>此处需要一个数字</translation>
    </message>
    <message>
        <source>expected a number, got “%1”</source>
        <translation>应为数字，实际为“%1”</translation>
    </message>
    <message>
        <source>must be greater than 0, got %1</source>
        <translation>必须大于 0，实际为 %1</translation>
    </message>
    <message>
        <source>must lie strictly between %1 and %2, got %3</source>
        <translation>必须严格介于 %1 和 %2 之间，实际为 %3</translation>
    </message>
    <message>
        <source>must be at least %1, got %2</source>
        <translation>必须至少为 %1，实际为 %2</translation>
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
        <translation>临界手指：%1</translation>
    </message>
    <message>
        <source>no finger is critical</source>
        <translation>没有临界手指</translation>
    </message>
    <message>
        <source> (k set by the force limit of finger %1)</source>
        <extracomment>k is raised above the cones&apos; bound by this finger&apos;s force limit (possible for mu0 &gt; 1)</extracomment>
        <translation>（k 由手指 %1 的力上限决定）</translation>
    </message>
    <message>
        <source>blue: manipulation force</source>
        <translation>蓝色：操作力</translation>
    </message>
    <message>
        <source>orange: internal force k·fg</source>
        <translation>橙色：内力 k·fg</translation>
    </message>
    <message>
        <source>magenta: final force</source>
        <translation>品红：最终力</translation>
    </message>
    <message>
        <source>screw axis: %1°, %2 mm along the axis</source>
        <extracomment>screw displacement of the object: rotation angle and translation along the axis (pitch)</extracomment>
        <translation>螺旋轴：%1°，沿轴 %2 mm</translation>
    </message>
    <message>
        <source>red tip: finger %1, named below</source>
        <extracomment>the failing finger&apos;s tip is drawn larger and red; the banner below says why</extracomment>
        <translation>红色指尖：手指 %1，原因见下方</translation>
    </message>
    <message>
        <source>arrows end at the contact they push on; 1 N = %1 mm</source>
        <extracomment>force arrows are drawn pointing at the contact they act on; the scale is on-screen length per newton of force</extracomment>
        <translation>箭头止于其推压的接触点；1 N = %1 mm</translation>
    </message>
    <message>
        <source>cones open outward: green room to spare, amber on the safety limit, red outside</source>
        <extracomment>the friction cones open away from the object; their colour is each finger&apos;s margin</extracomment>
        <translation>锥向外张开：绿色有余量，琥珀色在安全极限上，红色在外</translation>
    </message>
    <message>
        <source>teal triangle: internal-force basis N1, N2, N3, λ = (%1, %2, %3)</source>
        <extracomment>the teal triangle joins the contacts; lambda are the coefficients of the internal force on the basis N1, N2, N3 along its edges (eq 6)</extracomment>
        <translation>青色三角形：内力基 N1、N2、N3，λ = (%1, %2, %3)</translation>
    </message>
    <message>
        <source>finger %1 out of reach: %2 mm short</source>
        <extracomment>a finger of the hand cannot reach its contact; %2 the distance left in mm</extracomment>
        <translation>手指 %1 够不到：差 %2 mm</translation>
    </message>
    <message>
        <source>joint %1 over its torque limit: %2 %4 of %3 %4</source>
        <extracomment>%1 a joint&apos;s name in the hand&apos;s URDF; %2 its torque, %3 its limit, %4 the unit</extracomment>
        <translation>关节 %1 超过力矩上限：%2 %4（上限 %3 %4）</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ParametersPanel</name>
    <message>
        <source>Change %1</source>
        <translation>修改 %1</translation>
    </message>
    <message>
        <source>Friction</source>
        <translation>摩擦</translation>
    </message>
    <message>
        <source>μ₀</source>
        <extracomment>mu0: the assumed friction coefficient of the paper (dimensionless)</extracomment>
        <translation>μ₀</translation>
    </message>
    <message>
        <source>Safety factor sf</source>
        <extracomment>sf: the safety factor, strictly between 0 and 1</extracomment>
        <translation>安全系数 sf</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>物体</translation>
    </message>
    <message>
        <source>Mass (kg)</source>
        <extracomment>mass of the object in kilograms; empty uses the density</extracomment>
        <translation>质量 (kg)</translation>
    </message>
    <message>
        <source>Density (kg/m³)</source>
        <extracomment>density in kilograms per cubic metre, used when no mass is given</extracomment>
        <translation>密度 (kg/m³)</translation>
    </message>
    <message>
        <source>Override the centre of mass</source>
        <translation>手动指定质心</translation>
    </message>
    <message>
        <source>Change the centre of mass</source>
        <translation>修改质心</translation>
    </message>
    <message>
        <source>Centre of mass %1 (m)</source>
        <extracomment>a coordinate of the centre of mass in the object frame, metres</extracomment>
        <translation>质心 %1 (m)</translation>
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
        <translation>手指</translation>
    </message>
    <message>
        <source>Finger %1 force limit (N)</source>
        <extracomment>largest force the finger can apply, newtons; empty means unlimited</extracomment>
        <translation>手指 %1 力上限 (N)</translation>
    </message>
    <message>
        <source>Finger %1 capsule radius (m)</source>
        <translation>手指 %1 胶囊半径 (m)</translation>
    </message>
    <message>
        <source>Finger %1 capsule length (m)</source>
        <translation>手指 %1 胶囊长度 (m)</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>显示</translation>
    </message>
    <message>
        <source>Friction cones</source>
        <translation>摩擦锥</translation>
    </message>
    <message>
        <source>Manipulation forces</source>
        <translation>操作力</translation>
    </message>
    <message>
        <source>Internal forces</source>
        <translation>内力</translation>
    </message>
    <message>
        <source>Final forces</source>
        <translation>最终力</translation>
    </message>
    <message>
        <source>Internal-force basis</source>
        <translation>内力基</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>螺旋轴</translation>
    </message>
    <message>
        <source>Ground grid</source>
        <translation>地面网格</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>坐标轴</translation>
    </message>
    <message>
        <source>Finger capsules</source>
        <translation>手指胶囊</translation>
    </message>
    <message>
        <source>Rotation gizmo</source>
        <translation>旋转控件</translation>
    </message>
    <message>
        <source>%1 from the density</source>
        <extracomment>the mass the object gets from its density and volume, in kg</extracomment>
        <translation>%1（由密度得出）</translation>
    </message>
    <message>
        <source>%1 (default)</source>
        <extracomment>the density used when neither mass nor density is given, in kg/m³</extracomment>
        <translation>%1（默认）</translation>
    </message>
    <message>
        <source>%1 (computed)</source>
        <extracomment>the centre-of-mass coordinate computed from the mesh, in metres</extracomment>
        <translation>%1（计算值）</translation>
    </message>
    <message>
        <source>Extra wrench from the fingers</source>
        <extracomment>a wrench the fingers apply to the object besides the force that holds its weight</extracomment>
        <translation>手指额外施加的力旋量</translation>
    </message>
    <message>
        <source>Applied besides the force that holds the weight, in the world frame.</source>
        <extracomment>below the extra-wrench title: what the wrench is and its frame</extracomment>
        <translation>在承托重力的力之外施加，以世界坐标系表示。</translation>
    </message>
    <message>
        <source>must be at most half the capsule length (%1 m), got %2</source>
        <translation>不得超过胶囊长度的一半（%1 m），实际为 %2</translation>
    </message>
    <message>
        <source>must be at least twice the capsule radius (%1 m), got %2</source>
        <translation>至少应为胶囊半径的两倍（%1 m），实际为 %2</translation>
    </message>
    <message>
        <source>Unit of the mesh file</source>
        <extracomment>the length unit the mesh file&apos;s coordinates are in; changing it rescales the object</extracomment>
        <translation>网格文件的单位</translation>
    </message>
    <message>
        <source>Size (m)</source>
        <extracomment>the object&apos;s bounding box, in metres</extracomment>
        <translation>尺寸（m）</translation>
    </message>
    <message>
        <source>Set the unit to %1</source>
        <extracomment>%1 a unit of length such as &quot;inch (in)&quot;</extracomment>
        <translation>将单位设为 %1</translation>
    </message>
    <message>
        <source>metre (m)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>米（m）</translation>
    </message>
    <message>
        <source>inch (in)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol (25.4 mm)</extracomment>
        <translation>英寸（in）</translation>
    </message>
    <message>
        <source>centimetre (cm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>厘米（cm）</translation>
    </message>
    <message>
        <source>millimetre (mm)</source>
        <extracomment>a unit of length of the mesh file&apos;s coordinates, with its symbol</extracomment>
        <translation>毫米（mm）</translation>
    </message>
    <message>
        <source>custom: %1 m per unit</source>
        <extracomment>a scene&apos;s unit that is none of the named ones: %1 metres per unit of the mesh file&apos;s coordinates</extracomment>
        <translation>自定义：每单位 %1 m</translation>
    </message>
    <message>
        <source>%1 × %2 × %3</source>
        <extracomment>the object&apos;s bounding-box sides along x, y and z, in metres</extracomment>
        <translation>%1 × %2 × %3</translation>
    </message>
    <message>
        <source>Legend explanations</source>
        <extracomment>the legend over the 3D view: when off, only its first line (k) is shown</extracomment>
        <translation>图例说明</translation>
    </message>
    <message>
        <source>Hand</source>
        <extracomment>the scene&apos;s hand (its links, joint marks and reach lines) in the 3D view</extracomment>
        <translation>手</translation>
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
        <translation>手指 %1</translation>
    </message>
    <message>
        <source>Squeeze and final forces over the drag</source>
        <translation>拖动过程中的夹紧量与最终力</translation>
    </message>
    <message>
        <source>N</source>
        <extracomment>vertical axis of the force plot: newtons</extracomment>
        <translation>N</translation>
    </message>
    <message>
        <source>Cone margins</source>
        <translation>摩擦锥裕度</translation>
    </message>
    <message>
        <source>degrees</source>
        <extracomment>vertical axis of the margin plot: degrees to the safety cone&apos;s surface</extracomment>
        <translation>度</translation>
    </message>
    <message>
        <source>step</source>
        <translation>步</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityMapBar</name>
    <message>
        <source>%1, finger %2</source>
        <extracomment>the quality map&apos;s title: %1 the measure, %2 the finger (1..3) it is for</extracomment>
        <translation>%1，手指 %2</translation>
    </message>
    <message>
        <source>updating…</source>
        <translation>正在更新…</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::QualityPanel</name>
    <message>
        <source>Force closure</source>
        <translation>力封闭</translation>
    </message>
    <message>
        <source>Characteristic length</source>
        <extracomment>the length torques are divided by in the wrench-space measures</extracomment>
        <translation>特征长度</translation>
    </message>
    <message>
        <source>Torques are divided by this length: the largest distance from the centre of mass to the mesh&apos;s vertices.</source>
        <translation>力矩除以此长度：质心到网格顶点的最大距离。</translation>
    </message>
    <message>
        <source>Cone edges</source>
        <translation>锥棱数</translation>
    </message>
    <message>
        <source>Robust measures</source>
        <translation>鲁棒度量</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>度量</translation>
    </message>
    <message>
        <source>Samples N</source>
        <translation>样本数 N</translation>
    </message>
    <message>
        <source>Friction ±Δμ</source>
        <extracomment>the friction coefficient is drawn from mu0 - dmu to mu0 + dmu (the robust measures)</extracomment>
        <translation>摩擦 ±Δμ</translation>
    </message>
    <message>
        <source>Position ±δ (mm)</source>
        <extracomment>contacts are moved up to delta along the surface, millimetres</extracomment>
        <translation>位置 ±δ (mm)</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>Compute Robust Measures</source>
        <translation>计算鲁棒度量</translation>
    </message>
    <message>
        <source>P(force closure)</source>
        <translation>P(力封闭)</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <source>5 % quantile</source>
        <translation>5% 分位数</translation>
    </message>
    <message>
        <source>Place three contacts to measure the grasp.</source>
        <translation>请放置三个接触点以评估抓取。</translation>
    </message>
    <message>
        <source>No object is open.</source>
        <translation>没有打开的物体。</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <extracomment>a length in millimetres</extracomment>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>The paper&apos;s measure: the object cannot be held at rest with these contacts.</source>
        <translation>论文的度量：使用这些接触点无法静止地保持物体。</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>正在计算…</translation>
    </message>
    <message>
        <source>%1 of %2 samples define the measure.</source>
        <translation>%2 个样本中有 %1 个定义了该度量。</translation>
    </message>
    <message>
        <source>Friction μ₀</source>
        <translation>摩擦系数 μ₀</translation>
    </message>
    <message>
        <source>Finger %1, first cone edge</source>
        <extracomment>%1 the finger (1..3): the unit tangent of its friction cone&apos;s first edge</extracomment>
        <translation>手指 %1，第一条锥棱</translation>
    </message>
</context>
<context>
    <name>trigrasp::widgets::ResultsPanel</name>
    <message>
        <source>Squeeze k (N)</source>
        <extracomment>k: the squeeze, the magnitude of the optimal internal force, newtons</extracomment>
        <translation>夹紧量 k (N)</translation>
    </message>
    <message>
        <source>Feasible</source>
        <translation>可行</translation>
    </message>
    <message>
        <source>Displacement case</source>
        <translation>位移情形</translation>
    </message>
    <message>
        <source>Rotation angle (°)</source>
        <translation>旋转角 (°)</translation>
    </message>
    <message>
        <source>Screw axis</source>
        <translation>螺旋轴</translation>
    </message>
    <message>
        <source>Rigidity residual (mm)</source>
        <extracomment>largest change of a fingertip distance since the initial grasp, millimetres</extracomment>
        <translation>刚性残差 (mm)</translation>
    </message>
    <message>
        <source>Finger 1</source>
        <translation>手指 1</translation>
    </message>
    <message>
        <source>Finger 2</source>
        <translation>手指 2</translation>
    </message>
    <message>
        <source>Finger 3</source>
        <translation>手指 3</translation>
    </message>
    <message>
        <source>Manipulation force fm (N)</source>
        <translation>操作力 fm (N)</translation>
    </message>
    <message>
        <source>|fm| (N)</source>
        <translation>|fm| (N)</translation>
    </message>
    <message>
        <source>Final force ff (N)</source>
        <translation>最终力 ff (N)</translation>
    </message>
    <message>
        <source>|ff| (N)</source>
        <translation>|ff| (N)</translation>
    </message>
    <message>
        <source>Cone margin (N)</source>
        <extracomment>distance of the final force from the safety cone&apos;s surface</extracomment>
        <translation>摩擦锥裕度 (N)</translation>
    </message>
    <message>
        <source>Cone margin (°)</source>
        <translation>摩擦锥裕度 (°)</translation>
    </message>
    <message>
        <source>Lower bound aⱼ (N)</source>
        <extracomment>a_j: the smallest k that puts this finger&apos;s force in its safety cone</extracomment>
        <translation>下界 aⱼ (N)</translation>
    </message>
    <message>
        <source>Critical</source>
        <translation>临界</translation>
    </message>
    <message>
        <source>translation or none (eq 29)</source>
        <translation>平移或无位移（式 29）</translation>
    </message>
    <message>
        <source>general (eq 26)</source>
        <translation>一般情形（式 26）</translation>
    </message>
    <message>
        <source>orthonormal triads (robust fallback)</source>
        <translation>正交标架（稳健备选）</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>no: %1</source>
        <translation>否：%1</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>none (stationary)</source>
        <translation>无（静止）</translation>
    </message>
    <message>
        <source>Grasping force k·fg (N)</source>
        <extracomment>the internal (grasping) force k·fg at this finger</extracomment>
        <translation>抓持力 k·fg (N)</translation>
    </message>
    <message>
        <source>|k·fg| (N)</source>
        <translation>|k·fg| (N)</translation>
    </message>
    <message>
        <source>none</source>
        <extracomment>no a_j: this finger&apos;s grasping force is outside its safety cone, no k helps</extracomment>
        <translation>无</translation>
    </message>
    <message>
        <source>Along the axis (mm)</source>
        <extracomment>pitch: translation along the screw axis (eq 28), millimetres the translation along the screw axis (not a pitch per radian)</extracomment>
        <translation>沿轴位移 (mm)</translation>
    </message>
    <message>
        <source>axis parallel to the contact plane (eqs 30–33)</source>
        <translation>轴平行于接触平面（式 30–33）</translation>
    </message>
    <message>
        <source>axis parallel to an edge (eqs 34–35)</source>
        <translation>轴平行于一条边（式 34–35）</translation>
    </message>
    <message>
        <source>yes, but %1 collides with %2 (%3 mm deep)</source>
        <extracomment>the forces are feasible but two bodies overlap: %1, %2 such as &quot;finger 1&quot;, &quot;the object&quot;; %3 the depth</extracomment>
        <translation>是，但%1与%2碰撞（深 %3 mm）</translation>
    </message>
</context>
</TS>
