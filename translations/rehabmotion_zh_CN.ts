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
    <message>
        <source>--speed needs a factor above 0 and at most 1000, not &apos;%1&apos;.</source>
        <translation>--speed 需要大于 0 且不超过 1000 的倍率，而不是“%1”。</translation>
    </message>
    <message>
        <source>Cannot replay %1: %2</source>
        <translation>无法回放 %1：%2</translation>
    </message>
    <message>
        <source>Unknown --source &apos;%1&apos;: use sim or ble (or --replay FILE).</source>
        <translation>未知的 --source“%1”：请使用 sim 或 ble（或 --replay 文件）。</translation>
    </message>
    <message>
        <source>Where the samples come from: sim (the simulated suit, the default) or ble (Bluetooth LE: RehabMotion nodes and WitMotion sensors).</source>
        <translation>数据来源：sim（模拟套装，默认）或 ble（低功耗蓝牙：RehabMotion 节点和 WitMotion 传感器）。</translation>
    </message>
    <message>
        <source>Replay this raw recording (docs/formats.md) instead of a live source.</source>
        <translation>回放此原始录制文件（docs/formats.md），代替实时数据源。</translation>
    </message>
    <message>
        <source>Replay speed factor (with --replay); 1 is real time.</source>
        <translation>回放速度倍率（与 --replay 一起使用）；1 为实时。</translation>
    </message>
    <message>
        <source>Replay the stored session with this id (the sessions table&apos;s key) from the database instead of a live source.</source>
        <translation>从数据库回放具有此编号（sessions 表的主键）的已存会话，而不是使用实时数据源。</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::BleSource</name>
    <message numerus="yes">
        <source>Bluetooth LE nodes (%n connected)</source>
        <translation>
            <numerusform>低功耗蓝牙节点（已连接 %n 个）</numerusform>
        </translation>
    </message>
    <message>
        <source>Bluetooth nodes sample at 50, 100 or 200 Hz, not %1 Hz.</source>
        <translation>蓝牙节点的采样率为 50、100 或 200 Hz，不能为 %1 Hz。</translation>
    </message>
    <message>
        <source>Bluetooth is switched off. Switch it on to use the sensor nodes; the simulated suit and replay work without it.</source>
        <translation>蓝牙已关闭。请打开蓝牙以使用传感器节点；模拟套装和回放无需蓝牙。</translation>
    </message>
    <message>
        <source>No Bluetooth adapter was found (%1). Plug in or enable a Bluetooth LE adapter to use the sensor nodes; the simulated suit and replay work without one.</source>
        <translation>未找到蓝牙适配器（%1）。请插入或启用低功耗蓝牙适配器以使用传感器节点；模拟套装和回放无需适配器。</translation>
    </message>
    <message>
        <source>This program may not use Bluetooth. Allow it in the system&apos;s privacy settings.</source>
        <translation>本程序无权使用蓝牙。请在系统隐私设置中允许。</translation>
    </message>
    <message>
        <source>The Bluetooth scan failed: %1</source>
        <translation>蓝牙扫描失败：%1</translation>
    </message>
    <message>
        <source>No sensor nodes were found. Switch the nodes on, keep them within a few metres, and start again.</source>
        <translation>未找到传感器节点。请打开节点，使其保持在几米范围内，然后重新开始。</translation>
    </message>
    <message>
        <source>%1 sent unusable device information (%2); its samples are ignored.</source>
        <translation>%1 发送了无法使用的设备信息（%2）；其数据将被忽略。</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::NodeConnection</name>
    <message>
        <source>no data for %1 ms</source>
        <translation>%1 毫秒内无数据</translation>
    </message>
    <message>
        <source>connecting took longer than %1 s</source>
        <translation>连接耗时超过 %1 秒</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::QtNodeLink</name>
    <message>
        <source>the device disconnected</source>
        <translation>设备已断开连接</translation>
    </message>
    <message>
        <source>the device does not offer the expected service %1</source>
        <translation>设备未提供预期的服务 %1</translation>
    </message>
    <message>
        <source>the service could not be opened</source>
        <translation>无法打开该服务</translation>
    </message>
    <message>
        <source>GATT error %1</source>
        <translation>GATT 错误 %1</translation>
    </message>
    <message>
        <source>the stream characteristic is missing</source>
        <translation>缺少数据流特征值</translation>
    </message>
    <message>
        <source>the stream characteristic cannot notify</source>
        <translation>数据流特征值不支持通知</translation>
    </message>
    <message>
        <source>the device info characteristic is missing</source>
        <translation>缺少设备信息特征值</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::ReplaySource</name>
    <message>
        <source>Node %1 (%2)</source>
        <translation>节点 %1（%2）</translation>
    </message>
    <message numerus="yes">
        <source>Replay of %1 (%n nodes, x%2)</source>
        <translation>
            <numerusform>%1 的回放（%n 个节点，x%2）</numerusform>
        </translation>
    </message>
    <message>
        <source>a recording</source>
        <translation>一段录制</translation>
    </message>
    <message>
        <source>, simulated data</source>
        <translation>，模拟数据</translation>
    </message>
    <message>
        <source>The replay speed must be a positive factor (1 = as recorded).</source>
        <translation>回放速度必须是正的倍率（1 = 按录制速度）。</translation>
    </message>
    <message>
        <source>The recording holds no samples to replay.</source>
        <translation>该录制不包含可回放的数据。</translation>
    </message>
    <message>
        <source>Sample %1 belongs to node %2, which the recording does not declare.</source>
        <translation>第 %1 个样本属于节点 %2，但该录制未声明此节点。</translation>
    </message>
    <message>
        <source>Sample %1 (node %2) is out of time order; the recording cannot be replayed.</source>
        <translation>第 %1 个样本（节点 %2）时间顺序错误；无法回放该录制。</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::SensorSource</name>
    <message>
        <source>discovered</source>
        <translation>已发现</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>连接中</translation>
    </message>
    <message>
        <source>streaming</source>
        <translation>传输中</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>已丢失</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>重新连接中</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <source>Node %1 (%2)</source>
        <translation>节点 %1（%2）</translation>
    </message>
</context>
<context>
    <name>rehab::acquisition::SimulatedSuit</name>
    <message numerus="yes">
        <source>Simulated sensor suit (%n nodes, simulated data)</source>
        <translation>
            <numerusform>模拟传感器套装（%n 个节点，模拟数据）</numerusform>
        </translation>
    </message>
    <message>
        <source>Sim %1 (%2)</source>
        <translation>模拟 %1（%2）</translation>
    </message>
    <message>
        <source>The simulated suit needs at least one node, a positive sampling rate and a positive time scale.</source>
        <translation>模拟套装至少需要一个节点、正的采样率和正的时间倍率。</translation>
    </message>
    <message>
        <source>The simulated radio needs a packet loss below 100 % and non-negative latency and jitter.</source>
        <translation>模拟无线电需要低于 100 % 的丢包率，以及非负的延迟和抖动。</translation>
    </message>
</context>
<context>
    <name>rehab::session::StoredReplay</name>
    <message>
        <source>Cannot replay session %1: %2</source>
        <translation>无法回放会话 %1：%2</translation>
    </message>
    <message>
        <source>session %1 of %2</source>
        <translation>%2 的会话 %1</translation>
    </message>
    <message>
        <source>Cannot replay session %1: node %2 sits on &apos;%3&apos;, a segment this program does not know.</source>
        <translation>无法回放会话 %1：节点 %2 位于“%3”，本程序不认识该身体节段。</translation>
    </message>
    <message>
        <source>Session %1 holds no raw samples to replay (it was recorded before recordings kept them, or nothing was committed).</source>
        <translation>会话 %1 没有可回放的原始样本（它录制于保存原始数据之前，或者没有任何数据被提交）。</translation>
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
    <message>
        <source>Spine flexion</source>
        <translation>脊柱前屈</translation>
    </message>
    <message>
        <source>Spine lateral bending (right +)</source>
        <translation>脊柱侧屈（右为正）</translation>
    </message>
    <message>
        <source>Spine axial rotation (right +)</source>
        <translation>脊柱轴向旋转（右为正）</translation>
    </message>
    <message>
        <source>Neck flexion</source>
        <translation>颈部前屈</translation>
    </message>
    <message>
        <source>Neck lateral bending (right +)</source>
        <translation>颈部侧屈（右为正）</translation>
    </message>
    <message>
        <source>Neck axial rotation (right +)</source>
        <translation>颈部轴向旋转（右为正）</translation>
    </message>
    <message>
        <source>Left shoulder flexion</source>
        <translation>左肩前屈</translation>
    </message>
    <message>
        <source>Left shoulder abduction</source>
        <translation>左肩外展</translation>
    </message>
    <message>
        <source>Left shoulder internal rotation</source>
        <translation>左肩内旋</translation>
    </message>
    <message>
        <source>Right shoulder flexion</source>
        <translation>右肩前屈</translation>
    </message>
    <message>
        <source>Right shoulder abduction</source>
        <translation>右肩外展</translation>
    </message>
    <message>
        <source>Right shoulder internal rotation</source>
        <translation>右肩内旋</translation>
    </message>
    <message>
        <source>Left hip flexion</source>
        <translation>左髋前屈</translation>
    </message>
    <message>
        <source>Left hip abduction</source>
        <translation>左髋外展</translation>
    </message>
    <message>
        <source>Left hip internal rotation</source>
        <translation>左髋内旋</translation>
    </message>
    <message>
        <source>Right hip flexion</source>
        <translation>右髋前屈</translation>
    </message>
    <message>
        <source>Right hip abduction</source>
        <translation>右髋外展</translation>
    </message>
    <message>
        <source>Right hip internal rotation</source>
        <translation>右髋内旋</translation>
    </message>
</context>
<context>
    <name>rehab::ui::MagCalibrationDialog</name>
    <message>
        <source> (simulated node)</source>
        <translation>（模拟节点）</translation>
    </message>
    <message>
        <source>Calibrate magnetometer: %1%2</source>
        <translation>校准磁力计：%1%2</translation>
    </message>
    <message>
        <source>Node: %1%2</source>
        <translation>节点：%1%2</translation>
    </message>
    <message>
        <source>Rotate the sensor slowly around all axes, away from metal, until the bar is full; then press Finish.</source>
        <translation>请在远离金属的地方绕所有轴缓慢转动传感器，直到进度条填满；然后按“完成”。</translation>
    </message>
    <message>
        <source>Try again</source>
        <translation>重试</translation>
    </message>
    <message>
        <source>Finish</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Directions covered: %1 % (%2 readings)</source>
        <translation>已覆盖方向：%1 %（%2 个读数）</translation>
    </message>
    <message>
        <source>Not calibrated: %1</source>
        <translation>未校准：%1</translation>
    </message>
    <message>
        <source>Calibrated. Hard iron: (%1, %2, %3) µT. Field strength: %4 µT. Spread of the field strength: %5 % raw -&gt; %6 % corrected. Directions covered: %7 %. Condition number: %8.</source>
        <translation>已校准。硬铁偏移：(%1, %2, %3) µT。磁场强度：%4 µT。磁场强度离散度：原始 %5 % -&gt; 校正后 %6 %。已覆盖方向：%7 %。条件数：%8。</translation>
    </message>
    <message>
        <source>Stored and applied to the running session.</source>
        <translation>已保存并应用于当前会话。</translation>
    </message>
    <message>
        <source>Applied to the running session, but it could not be stored: %1</source>
        <translation>已应用于当前会话，但无法保存：%1</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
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
        <source>Simulated exercise circuit</source>
        <translation>模拟训练循环</translation>
    </message>
    <message>
        <source>Free exercise</source>
        <translation>自由训练</translation>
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
        <source>&lt;h3&gt;RehabMotion %1&lt;/h3&gt;&lt;p&gt;Joint range-of-motion measurement with wearable inertial sensors, after Chen et al., &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot; (2015).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Eigen. Not a certified medical device.&lt;/p&gt;</source>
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
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Sensors</source>
        <translation>传感器(&amp;S)</translation>
    </message>
    <message>
        <source>Show or hide the sensor nodes and their calibration</source>
        <translation>显示或隐藏传感器节点及其校准</translation>
    </message>
    <message>
        <source> (interrupted)</source>
        <translation>（已中断）</translation>
    </message>
    <message>
        <source> (recording)</source>
        <translation>（录制中）</translation>
    </message>
    <message>
        <source>The recording could not be started: %1</source>
        <translation>无法开始录制：%1</translation>
    </message>
    <message>
        <source>The session could not be saved completely: %1</source>
        <translation>评估未能完整保存：%1</translation>
    </message>
    <message>
        <source>The gyroscope bias of some nodes could not be stored: %1</source>
        <translation>部分节点的陀螺仪零偏无法保存：%1</translation>
    </message>
    <message>
        <source>Session %1. Replay it with: rehabmotion --replay-session %1</source>
        <translation>会话 %1。回放命令：rehabmotion --replay-session %1</translation>
    </message>
</context>
<context>
    <name>rehab::ui::NodePanel</name>
    <message>
        <source>Sensors</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Calibrate magnetometer...</source>
        <translation>校准磁力计...</translation>
    </message>
    <message>
        <source>Collect magnetometer readings while the selected node is turned in all directions, and fit its hard- and soft-iron correction</source>
        <translation>在向各个方向转动所选节点时采集磁力计读数，并拟合其硬铁和软铁校正</translation>
    </message>
</context>
<context>
    <name>rehab::ui::NodeStatusModel</name>
    <message>
        <source>Node</source>
        <translation>节点</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>身体节段</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Packet loss</source>
        <translation>丢包率</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>电量</translation>
    </message>
    <message>
        <source>Last calibrated</source>
        <translation>上次校准</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation>无法读取</translation>
    </message>
    <message>
        <source>never</source>
        <translation>从未</translation>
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
