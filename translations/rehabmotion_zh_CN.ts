<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>main</name>
    <message>
        <source>RehabMotion workstation: joint range of motion with wearable inertial sensors.</source>
        <translation>RehabMotion 工作站：使用可穿戴惯性传感器测量关节活动度。</translation>
    </message>
    <message>
        <source>Use this SQLite database file instead of the default.</source>
        <translation>使用此 SQLite 数据库文件代替默认文件。</translation>
    </message>
    <message>
        <source>Save a screenshot of the window to this PNG file and quit.</source>
        <translation>将窗口截图保存到此 PNG 文件后退出。</translation>
    </message>
    <message>
        <source>How long to run before taking the screenshot.</source>
        <translation>截图前运行的时长。</translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation>RehabMotion</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::SimulatedSuit</name>
    <message numerus="yes">
        <source>Simulated sensor suit (%n nodes, simulated data)</source>
        <translation>
            <numerusform>模拟传感器套装（%n 个节点，模拟数据）</numerusform></translation>
    </message>
    <message>
        <source>Sim %1 (%2)</source>
        <translation>模拟 %1（%2）</translation>
    </message>
    <message>
        <source>The simulated suit needs at least one node, a positive sampling rate and a positive time scale.</source>
        <translation>模拟套装至少需要一个节点、正的采样率和正的时间倍率。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::AngleChart</name>
    <message>
        <source>Time (s)</source>
        <translation>时间（秒）</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>角度（°）</translation>
    </message>
    <message>
        <source>Left elbow flexion</source>
        <translation>左肘屈曲</translation>
    </message>
    <message>
        <source>Right elbow flexion</source>
        <translation>右肘屈曲</translation>
    </message>
    <message>
        <source>Left wrist flexion</source>
        <translation>左腕屈曲</translation>
    </message>
    <message>
        <source>Right wrist flexion</source>
        <translation>右腕屈曲</translation>
    </message>
    <message>
        <source>Left knee flexion</source>
        <translation>左膝屈曲</translation>
    </message>
    <message>
        <source>Right knee flexion</source>
        <translation>右膝屈曲</translation>
    </message>
    <message>
        <source>Left ankle dorsiflexion</source>
        <translation>左踝背屈</translation>
    </message>
    <message>
        <source>Right ankle dorsiflexion</source>
        <translation>右踝背屈</translation>
    </message>
    <message>
        <source>%1 (Table 1 limits dashed)</source>
        <translation>%1（虚线为表 1 活动极限）</translation>
    </message>
</context>
<context>
    <name>rehab::ui::MainWindow</name>
    <message>
        <source>Baseline</source>
        <translation>基线</translation>
    </message>
    <message>
        <source>Pre-treatment</source>
        <translation>治疗前</translation>
    </message>
    <message>
        <source>Post-treatment</source>
        <translation>治疗后</translation>
    </message>
    <message>
        <source>Follow-up</source>
        <translation>随访</translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation>RehabMotion</translation>
    </message>
    <message>
        <source>&amp;New patient...</source>
        <translation>新建患者(&amp;N)...</translation>
    </message>
    <message>
        <source>Create a patient record</source>
        <translation>创建患者档案</translation>
    </message>
    <message>
        <source>&amp;Record</source>
        <translation>录制(&amp;R)</translation>
    </message>
    <message>
        <source>Start recording a session for the selected patient (Ctrl+R)</source>
        <translation>为所选患者开始录制一次评估（Ctrl+R）</translation>
    </message>
    <message>
        <source>&amp;Stop</source>
        <translation>停止(&amp;S)</translation>
    </message>
    <message>
        <source>Stop recording and save the session (Ctrl+T)</source>
        <translation>停止录制并保存本次评估（Ctrl+T）</translation>
    </message>
    <message>
        <source>&amp;Export session summary (CSV)...</source>
        <translation>导出评估摘要 (CSV)(&amp;E)...</translation>
    </message>
    <message>
        <source>Write the ranges of the selected session to a CSV file</source>
        <translation>将所选评估的活动范围写入 CSV 文件</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;About RehabMotion</source>
        <translation>关于 RehabMotion(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>评估(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>评估</translation>
    </message>
    <message>
        <source>Patient: </source>
        <translation>患者：</translation>
    </message>
    <message>
        <source>The patient whose session is recorded</source>
        <translation>正在录制其评估的患者</translation>
    </message>
    <message>
        <source>Session kind: </source>
        <translation>评估类型：</translation>
    </message>
    <message>
        <source>The joint angle drawn in the chart</source>
        <translation>图表中显示的关节角度</translation>
    </message>
    <message>
        <source>Joint angle:</source>
        <translation>关节角度：</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>日期</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>训练动作</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <source>Largest ranges</source>
        <translation>最大活动范围</translation>
    </message>
    <message>
        <source>Sessions of this patient</source>
        <translation>该患者的评估记录</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>数据库：%1</translation>
    </message>
    <message>
        <source>The skeleton could not be sized for a height of %1 m.</source>
        <translation>无法按身高 %1 米调整骨架尺寸。</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>模拟</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <source>Create or choose a patient before recording.</source>
        <translation>录制前请先创建或选择一位患者。</translation>
    </message>
    <message>
        <source>No sensor data is arriving; check the sensor source.</source>
        <translation>没有收到传感器数据，请检查传感器来源。</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>正在录制...</translation>
    </message>
    <message>
        <source>The recording could not be saved: no patient is selected.</source>
        <translation>无法保存录制：未选择患者。</translation>
    </message>
    <message>
        <source>Simulated exercise circuit</source>
        <translation>模拟训练循环</translation>
    </message>
    <message>
        <source>Free exercise</source>
        <translation>自由训练</translation>
    </message>
    <message>
        <source>The session could not be saved: %1</source>
        <translation>无法保存评估：%1</translation>
    </message>
    <message>
        <source>Session saved (%1 s).</source>
        <translation>评估已保存（%1 秒）。</translation>
    </message>
    <message>
        <source>Select a session in the list first.</source>
        <translation>请先在列表中选择一次评估。</translation>
    </message>
    <message>
        <source>Export session summary</source>
        <translation>导出评估摘要</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>Exported to %1</source>
        <translation>已导出到 %1</translation>
    </message>
    <message>
        <source>● REC %1:%2</source>
        <translation>● 录制 %1:%2</translation>
    </message>
    <message>
        <source>Create a patient to record</source>
        <translation>请先创建患者再录制</translation>
    </message>
    <message>
        <source>About RehabMotion</source>
        <translation>关于 RehabMotion</translation>
    </message>
    <message>
        <source>&lt;h3&gt;RehabMotion %1&lt;/h3&gt;&lt;p&gt;Joint range-of-motion measurement with wearable inertial sensors, after Chen et al., "Real-Time Human Motion Capture Driven by a Wireless Sensor Network" (2015).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Eigen. Not a certified medical device.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;RehabMotion %1&lt;/h3&gt;&lt;p&gt;使用可穿戴惯性传感器测量关节活动度，方法依据 Chen 等人的论文《Real-Time Human Motion Capture Driven by a Wireless Sensor Network》（2015）。&lt;/p&gt;&lt;p&gt;基于 Qt %2 和 Eigen 构建。本软件不是经认证的医疗器械。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>SIMULATED DATA: %1. Nothing shown here is a measurement of a patient.</source>
        <translation>模拟数据：%1。此处显示的内容均不是患者的测量结果。</translation>
    </message>
    <message>
        <source>Sensor source: %1</source>
        <translation>传感器来源：%1</translation>
    </message>
</context>
<context>
    <name>rehab::ui::PatientDialog</name>
    <message>
        <source>New patient</source>
        <translation>新建患者</translation>
    </message>
    <message>
        <source>e.g. P-2026-0042</source>
        <translation>例如 P-2026-0042</translation>
    </message>
    <message>
        <source>Known</source>
        <translation>已知</translation>
    </message>
    <message>
        <source> m</source>
        <translation> 米</translation>
    </message>
    <message>
        <source>Body height sets the segment lengths of the skeleton.</source>
        <translation>身高决定骨架各节段的长度。</translation>
    </message>
    <message>
        <source>Clinic ID</source>
        <translation>诊所编号</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>姓名</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>出生日期</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>身高</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
</context>
</TS>