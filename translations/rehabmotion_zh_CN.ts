<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>main</name>
    <message>
        <source>An operation failed and was abandoned (%1). The workstation keeps running; what is stored is kept.</source>
        <translation>操作失败，已中止（%1）。工作站继续运行；已存储的数据保持不变。</translation>
    </message>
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
    <message>
        <source>Read and write the settings in this file instead of the default one.</source>
        <translation>在此文件中读写设置，而不是默认文件。</translation>
    </message>
    <message>
        <source>Show the program in this language (en, zh_CN or de) instead of the one in the settings.</source>
        <translation>以此语言（en、zh_CN 或 de）显示程序，而不是设置中的语言。</translation>
    </message>
    <message>
        <source>Open the window on this page.</source>
        <translation>打开窗口时显示此页面。</translation>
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
    <message>
        <source>A node blinks for 1 to 30 seconds, not %1.</source>
        <translation>节点只能闪烁 1 到 30 秒，而不是 %1 秒。</translation>
    </message>
    <message>
        <source>WitMotion sensors have no light to blink; find node %1 by moving it and watching its row.</source>
        <translation>WitMotion 传感器没有可闪烁的指示灯；请移动节点 %1 并观察它所在的行来找到它。</translation>
    </message>
    <message>
        <source>Node %1 is not connected; it can blink once it streams.</source>
        <translation>节点 %1 未连接；开始传输数据后才能闪烁。</translation>
    </message>
    <message>
        <source>Node %1 has not been found yet.</source>
        <translation>尚未找到节点 %1。</translation>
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
        <source>Simulated sensor suit (%n nodes)</source>
        <translation>
            <numerusform>模拟传感器套装（%n 个节点）</numerusform>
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
    <message>
        <source>The simulated suit has no node %1.</source>
        <translation>模拟套装没有节点 %1。</translation>
    </message>
    <message>
        <source>A node blinks for 1 to 30 seconds, not %1.</source>
        <translation>节点只能闪烁 1 到 30 秒，而不是 %1 秒。</translation>
    </message>
</context>
<context>
    <name>rehab::motion</name>
    <message>
        <source>the angular rate gyr_%1 = %2 lies outside the sensor&apos;s full scale (+-2000 deg/s = +-34.9 rad/s).</source>
        <translation>角速度 gyr_%1 = %2 超出传感器量程（+-2000 °/s = +-34.9 rad/s）。</translation>
    </message>
    <message>
        <source>the acceleration acc_%1 = %2 lies outside the sensor&apos;s full scale (+-16 g = +-156.9 m/s^2).</source>
        <translation>加速度 acc_%1 = %2 超出传感器量程（+-16 g = +-156.9 m/s^2）。</translation>
    </message>
    <message>
        <source>the magnetic field mag_%1 = %2 lies outside the sensor&apos;s full scale (+-4912 uT).</source>
        <translation>磁场 mag_%1 = %2 超出传感器量程（+-4912 µT）。</translation>
    </message>
    <message>
        <source>the sampling rate %1 Hz is outside %2-%3 Hz, the rates an inertial node delivers.</source>
        <translation>采样率 %1 Hz 不在 %2-%3 Hz 之内，即惯性节点提供的采样率范围。</translation>
    </message>
    <message>
        <source>the time %1 s is not a finite session time (at most %2 s from zero).</source>
        <translation>时间 %1 s 不是有效的会话时间（与零点相差最多 %2 s）。</translation>
    </message>
    <message>
        <source>Line %1: %2</source>
        <translation>第 %1 行：%2</translation>
    </message>
    <message>
        <source>the line is longer than %1 bytes; a raw recording&apos;s lines are about 100 bytes.</source>
        <translation>该行超过 %1 字节；原始记录的每行约为 100 字节。</translation>
    </message>
    <message>
        <source>the recording is larger than %1 MiB, the largest this program reads.</source>
        <translation>记录大于 %1 MiB，超出本程序可读取的上限。</translation>
    </message>
    <message>
        <source>The raw recording could not be read to its end (read error after line %1).</source>
        <translation>无法读完原始记录（第 %1 行之后出现读取错误）。</translation>
    </message>
    <message>
        <source>this is not a RehabMotion raw recording: it must start with the line &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>这不是 RehabMotion 原始记录：文件必须以 &apos;# rehabmotion-raw 1&apos; 行开头。</translation>
    </message>
    <message>
        <source>a second &apos;# rehabmotion-raw&apos; line.</source>
        <translation>出现了第二行 &apos;# rehabmotion-raw&apos;。</translation>
    </message>
    <message>
        <source>the version line must read &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>版本行必须为 &apos;# rehabmotion-raw 1&apos;。</translation>
    </message>
    <message>
        <source>raw format version %1 is not supported (this program reads version 1).</source>
        <translation>不支持原始格式版本 %1（本程序读取版本 1）。</translation>
    </message>
    <message>
        <source>a second &apos;# rate_hz&apos; line.</source>
        <translation>出现了第二行 &apos;# rate_hz&apos;。</translation>
    </message>
    <message>
        <source>the sampling rate must be a positive number: &apos;# rate_hz &lt;R&gt;&apos; (e.g. &apos;# rate_hz 100&apos;).</source>
        <translation>采样率必须为正数：&apos;# rate_hz &lt;R&gt;&apos;（例如 &apos;# rate_hz 100&apos;）。</translation>
    </message>
    <message>
        <source>a node line must read &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;.</source>
        <translation>节点行必须为 &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;。</translation>
    </message>
    <message>
        <source>the node id %1 is not a whole number between 0 and 65535.</source>
        <translation>节点编号 %1 不是 0 到 65535 之间的整数。</translation>
    </message>
    <message>
        <source>unknown segment %1 (known segments: %2).</source>
        <translation>未知身体节段 %1（已知节段：%2）。</translation>
    </message>
    <message>
        <source>more than %1 nodes; a suit has at most %1.</source>
        <translation>节点超过 %1 个；一套传感器最多有 %1 个节点。</translation>
    </message>
    <message>
        <source>node %1 is declared twice.</source>
        <translation>节点 %1 被声明了两次。</translation>
    </message>
    <message>
        <source>a phase line must read &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; npose&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; walk&apos;, &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; functional &lt;segment_name&gt;&apos; or &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; hinge_axis &lt;knee_l|knee_r|elbow_l|elbow_r&gt;&apos;.</source>
        <translation>阶段行必须为 &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; npose&apos;、&apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; walk&apos;、&apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; functional &lt;segment_name&gt;&apos; 或 &apos;# phase &lt;t0_s&gt; &lt;t1_s&gt; hinge_axis &lt;knee_l|knee_r|elbow_l|elbow_r&gt;&apos;。</translation>
    </message>
    <message>
        <source>the phase times %1 and %2 must be numbers in seconds; %3</source>
        <translation>阶段时间 %1 和 %2 必须是以秒为单位的数字；%3</translation>
    </message>
    <message>
        <source>in a phase line, %1</source>
        <translation>在阶段行中：%1</translation>
    </message>
    <message>
        <source>the phase ends (%1 s) before it starts (%2 s): t1 must be greater than t0.</source>
        <translation>阶段的结束时间（%1 s）早于开始时间（%2 s）：t1 必须大于 t0。</translation>
    </message>
    <message>
        <source>unknown segment %1 in a functional phase (known segments: %2).</source>
        <translation>功能阶段中的未知节段 %1（已知节段：%2）。</translation>
    </message>
    <message>
        <source>unknown joint %1 in a hinge_axis phase (known: knee_l, knee_r, elbow_l, elbow_r).</source>
        <translation>hinge_axis 阶段中的未知关节 %1（已知：knee_l、knee_r、elbow_l、elbow_r）。</translation>
    </message>
    <message>
        <source>unknown phase %1; %2</source>
        <translation>未知阶段 %1；%2</translation>
    </message>
    <message>
        <source>this is not a RehabMotion raw recording: the first line must be &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>这不是 RehabMotion 原始记录：第一行必须为 &apos;# rehabmotion-raw 1&apos;。</translation>
    </message>
    <message>
        <source>the column line has no &apos;%1&apos; column; it must read &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;.</source>
        <translation>列标题行缺少 &apos;%1&apos; 列；它必须为 &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;。</translation>
    </message>
    <message>
        <source>the column &apos;%1&apos; appears twice.</source>
        <translation>列 &apos;%1&apos; 出现了两次。</translation>
    </message>
    <message>
        <source>more fields than the %1 columns of the column line.</source>
        <translation>字段数多于列标题行的 %1 列。</translation>
    </message>
    <message>
        <source>only %1 fields, %2 columns expected (time_s, node, three gyroscope, three accelerometer and three magnetometer values).</source>
        <translation>只有 %1 个字段，应有 %2 列（time_s、node，以及陀螺仪、加速度计和磁力计各三个值）。</translation>
    </message>
    <message>
        <source>column %1 holds %2, which is not a finite number.</source>
        <translation>列 %1 的值为 %2，不是有效的有限数值。</translation>
    </message>
    <message>
        <source>unknown node %1: every node needs a &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos; line in the header.</source>
        <translation>未知节点 %1：每个节点都需要在文件头中有一行 &apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;。</translation>
    </message>
    <message>
        <source>time %1 s is earlier than the row before it; rows must be in time order.</source>
        <translation>时间 %1 s 早于上一行；各行必须按时间顺序排列。</translation>
    </message>
    <message>
        <source>node %1 has two samples at time %2 s.</source>
        <translation>节点 %1 在时间 %2 s 有两个样本。</translation>
    </message>
    <message>
        <source>time %1 s lies more than 24 hours after the first sample; a recording spans at most a day.</source>
        <translation>时间 %1 s 比第一个样本晚 24 小时以上；一个记录最长为一天。</translation>
    </message>
    <message>
        <source>This is not a RehabMotion raw recording: the first line must be &apos;# rehabmotion-raw 1&apos;.</source>
        <translation>这不是 RehabMotion 原始记录：第一行必须为 &apos;# rehabmotion-raw 1&apos;。</translation>
    </message>
    <message>
        <source>The header has no &apos;# rate_hz &lt;R&gt;&apos; line giving the sampling rate.</source>
        <translation>文件头缺少给出采样率的 &apos;# rate_hz &lt;R&gt;&apos; 行。</translation>
    </message>
    <message>
        <source>The header declares no node (&apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;).</source>
        <translation>文件头未声明任何节点（&apos;# node &lt;id&gt; segment &lt;segment_name&gt;&apos;）。</translation>
    </message>
    <message>
        <source>The recording has no column line &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;.</source>
        <translation>记录缺少列标题行 &apos;time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z&apos;。</translation>
    </message>
    <message>
        <source>Node %1 (%2) is declared in the header but has no samples.</source>
        <translation>节点 %1（%2）已在文件头中声明，但没有样本。</translation>
    </message>
    <message>
        <source>the phase %1-%2 s lies outside the recording, which runs %3-%4 s.</source>
        <translation>阶段 %1-%2 s 超出了记录范围（记录为 %3-%4 s）。</translation>
    </message>
    <message>
        <source>a hinge_axis phase for the %1, but no node is declared on that segment.</source>
        <translation>为节段 %1 指定了 hinge_axis 阶段，但该节段上没有声明节点。</translation>
    </message>
    <message>
        <source>a functional phase for the %1, but no node is declared on that segment.</source>
        <translation>为节段 %1 指定了功能阶段，但该节段上没有声明节点。</translation>
    </message>
    <message>
        <source>Cannot open the raw recording &apos;%1&apos; for reading.</source>
        <translation>无法打开原始记录 &apos;%1&apos; 进行读取。</translation>
    </message>
    <message>
        <source>%1: the file is %2 MiB, larger than the %3 MiB this program reads.</source>
        <translation>%1：文件大小为 %2 MiB，超过本程序可读取的 %3 MiB。</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos; for writing.</source>
        <translation>无法打开 &apos;%1&apos; 进行写入。</translation>
    </message>
    <message>
        <source>Writing the raw recording &apos;%1&apos; failed (disk full?).</source>
        <translation>写入原始记录 &apos;%1&apos; 失败（磁盘已满？）。</translation>
    </message>
    <message>
        <source>%1: the file could not be read to its end (after line %2).</source>
        <translation>%1：无法读完文件（在第 %2 行之后）。</translation>
    </message>
    <message>
        <source>%1: no column line (e.g. &apos;PacketCounter,Acc_X,...&apos;) was found; is this an MT Manager text export?</source>
        <translation>%1：未找到列标题行（例如 &apos;PacketCounter,Acc_X,...&apos;）；这是 MT Manager 的文本导出文件吗？</translation>
    </message>
    <message>
        <source>%1: the file holds no complete sample.</source>
        <translation>%1：文件中没有完整的样本。</translation>
    </message>
    <message>
        <source>%1 line %2: %3</source>
        <translation>%1 第 %2 行：%3</translation>
    </message>
    <message>
        <source>the column line has no &apos;%1&apos; column; export the calibrated accelerations (Acc_X/Y/Z, m/s^2) and rates of turn (Gyr_X/Y/Z, rad/s).</source>
        <translation>列标题行缺少 &apos;%1&apos; 列；请导出校准后的加速度（Acc_X/Y/Z，m/s^2）和角速度（Gyr_X/Y/Z，rad/s）。</translation>
    </message>
    <message>
        <source>the column line has no &apos;PacketCounter&apos; column; export it, the import takes the samples&apos; times and dropouts from it.</source>
        <translation>列标题行缺少 &apos;PacketCounter&apos; 列；请将其一并导出，导入时由它确定样本时间和丢包。</translation>
    </message>
    <message>
        <source>the row has %1 fields, the column line %2.</source>
        <translation>该行有 %1 个字段，而列标题行有 %2 个。</translation>
    </message>
    <message>
        <source>the PacketCounter &apos;%1&apos; is not a whole number from 0 to 65535.</source>
        <translation>PacketCounter &apos;%1&apos; 不是 0 到 65535 之间的整数。</translation>
    </message>
    <message>
        <source>the %1 field is empty and no earlier row holds a magnetometer reading to keep.</source>
        <translation>字段 %1 为空，且之前没有任何行含有可沿用的磁力计读数。</translation>
    </message>
    <message>
        <source>the %1 field &apos;%2&apos; is not a number.</source>
        <translation>字段 %1 的值 &apos;%2&apos; 不是数字。</translation>
    </message>
    <message>
        <source>PacketCounter %1 repeats the previous row&apos;s; the file has a duplicated packet.</source>
        <translation>PacketCounter %1 与上一行重复；文件中有重复的数据包。</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos; for reading.</source>
        <translation>无法打开 &apos;%1&apos; 进行读取。</translation>
    </message>
    <message>
        <source>No sensor file was given; map at least one file to a segment.</source>
        <translation>未提供传感器文件；请至少将一个文件对应到一个节段。</translation>
    </message>
    <message>
        <source>The local field magnitude must be a positive number of microtesla.</source>
        <translation>当地磁场强度必须是以微特斯拉为单位的正数。</translation>
    </message>
    <message>
        <source>Two files are mapped to the %1; map one sensor per segment.</source>
        <translation>有两个文件对应到节段 %1；每个节段只能对应一个传感器。</translation>
    </message>
    <message>
        <source>The file of the %1 states no &apos;// Update Rate&apos;; give the rate (--rate HZ).</source>
        <translation>节段 %1 的文件未给出 &apos;// Update Rate&apos;；请指定采样率（--rate HZ）。</translation>
    </message>
    <message>
        <source>The files were recorded at different rates (%1 and %2 Hz); export them at one rate.</source>
        <translation>这些文件的采样率不同（%1 和 %2 Hz）；请以同一采样率导出。</translation>
    </message>
    <message>
        <source>The combined recording is not valid: %1</source>
        <translation>合并后的记录无效：%1</translation>
    </message>
</context>
<context>
    <name>rehab::reporting</name>
    <message>
        <source>The session has no frames to write.</source>
        <translation>该会话没有可写入的帧。</translation>
    </message>
    <message>
        <source>The session has too many frames for a C3D file.</source>
        <translation>该会话的帧数超出 C3D 文件的上限。</translation>
    </message>
    <message>
        <source>No output file was given.</source>
        <translation>未指定输出文件。</translation>
    </message>
    <message>
        <source>Cannot write &apos;%1&apos;: %2</source>
        <translation>无法写入 &apos;%1&apos;：%2</translation>
    </message>
    <message>
        <source>Writing &apos;%1&apos; failed: %2</source>
        <translation>写入 &apos;%1&apos; 失败：%2</translation>
    </message>
    <message>
        <source>Writing &apos;%1&apos; failed: %2 (disk full or no permission?)</source>
        <translation>写入 &apos;%1&apos; 失败：%2（磁盘已满或没有权限？）</translation>
    </message>
    <message>
        <source>Could not write %1: the summary contains an unknown angle channel.</source>
        <translation>无法写入 %1：摘要中含有未知的角度通道。</translation>
    </message>
</context>
<context>
    <name>rehab::reporting::ReportText</name>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 分 %2 秒</translation>
    </message>
    <message>
        <source>Before and after comparison</source>
        <translation>治疗前后对比</translation>
    </message>
    <message>
        <source>Range of motion report</source>
        <translation>关节活动度报告</translation>
    </message>
    <message>
        <source>SIMULATED DATA</source>
        <translation>模拟数据</translation>
    </message>
    <message>
        <source>Session %1 (%2) compared with session %3 (%4)</source>
        <translation>疗程 %1（%2）与疗程 %3（%4）的对比</translation>
    </message>
    <message>
        <source>Session %1 of %2</source>
        <translation>疗程 %1，%2</translation>
    </message>
    <message>
        <source>This report shows SIMULATED data from the built-in sensor simulator, not measurements of the patient.</source>
        <translation>本报告显示的是内置传感器模拟器生成的模拟数据，而非患者的测量数据。</translation>
    </message>
    <message>
        <source>Patient ID</source>
        <translation>患者编号</translation>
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
        <source>Sex</source>
        <translation>性别</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>身高</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 厘米</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>患侧</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>诊断</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>患者</translation>
    </message>
    <message>
        <source>Pseudonymised report: the name, date of birth, diagnosis and notes are withheld.</source>
        <translation>匿名化报告：已隐去姓名、出生日期、诊断和备注。</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>疗程</translation>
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
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>练习</translation>
    </message>
    <message>
        <source>Clinician</source>
        <translation>治疗师</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Sensor source</source>
        <translation>传感器来源</translation>
    </message>
    <message>
        <source>Sampling rate</source>
        <translation>采样率</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>疗程</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>治疗前</translation>
    </message>
    <message>
        <source>After</source>
        <translation>治疗后</translation>
    </message>
    <message>
        <source>No stored calibration</source>
        <translation>无已存储的校准</translation>
    </message>
    <message>
        <source>%1 °/s</source>
        <translation>%1 °/秒</translation>
    </message>
    <message>
        <source>not estimated</source>
        <translation>未估计</translation>
    </message>
    <message>
        <source>%1 m/s² residual, %2 poses</source>
        <translation>残差 %1 m/s²，%2 个姿势</translation>
    </message>
    <message>
        <source>not fitted</source>
        <translation>未拟合</translation>
    </message>
    <message>
        <source>%1 % spread, %2 % coverage</source>
        <translation>离散度 %1 %，覆盖率 %2 %</translation>
    </message>
    <message>
        <source>Posture calibrated</source>
        <translation>已做姿态校准</translation>
    </message>
    <message>
        <source>Assumed aligned</source>
        <translation>假定对齐</translation>
    </message>
    <message>
        <source>Node</source>
        <translation>节点</translation>
    </message>
    <message>
        <source>Segment</source>
        <translation>身体节段</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation>佩戴</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>校准时间</translation>
    </message>
    <message>
        <source>Gyroscope bias</source>
        <translation>陀螺仪零偏</translation>
    </message>
    <message>
        <source>Accelerometer</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <source>Magnetometer</source>
        <translation>磁力计</translation>
    </message>
    <message>
        <source>The session has no stored sensor setup.</source>
        <translation>该疗程没有已存储的传感器配置。</translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation>关节活动度</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>角度</translation>
    </message>
    <message>
        <source>Minimum (°)</source>
        <translation>最小值（°）</translation>
    </message>
    <message>
        <source>Maximum (°)</source>
        <translation>最大值（°）</translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation>活动范围（°）</translation>
    </message>
    <message>
        <source>Normal range, AAOS (°)</source>
        <translation>正常范围，AAOS（°）</translation>
    </message>
    <message>
        <source>Normal range reached (%)</source>
        <translation>达到正常范围（%）</translation>
    </message>
    <message>
        <source>Outside normal (s)</source>
        <translation>超出正常范围（秒）</translation>
    </message>
    <message>
        <source>No angle was measured in this session.</source>
        <translation>该疗程未测量任何角度。</translation>
    </message>
    <message>
        <source>Range of motion, before and after</source>
        <translation>关节活动度，治疗前后</translation>
    </message>
    <message>
        <source>Before min (°)</source>
        <translation>治疗前最小（°）</translation>
    </message>
    <message>
        <source>Before max (°)</source>
        <translation>治疗前最大（°）</translation>
    </message>
    <message>
        <source>Before range (°)</source>
        <translation>治疗前范围（°）</translation>
    </message>
    <message>
        <source>After min (°)</source>
        <translation>治疗后最小（°）</translation>
    </message>
    <message>
        <source>After max (°)</source>
        <translation>治疗后最大（°）</translation>
    </message>
    <message>
        <source>After range (°)</source>
        <translation>治疗后范围（°）</translation>
    </message>
    <message>
        <source>Change (°)</source>
        <translation>变化（°）</translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation>变化（%）</translation>
    </message>
    <message>
        <source>Reached after (%)</source>
        <translation>治疗后达到（%）</translation>
    </message>
    <message>
        <source>No angle was measured in these sessions.</source>
        <translation>这些疗程未测量任何角度。</translation>
    </message>
    <message>
        <source>No angle moved in these sessions.</source>
        <translation>这些疗程中没有任何角度发生活动。</translation>
    </message>
    <message>
        <source>Not moved in either session (range under %1°): %2.</source>
        <translation>两次疗程中均未活动（活动范围小于 %1°）：%2。</translation>
    </message>
    <message>
        <source>Normal range (AAOS)</source>
        <translation>正常范围（AAOS）</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>达到的范围</translation>
    </message>
    <message>
        <source>Range reached, before and after</source>
        <translation>达到的范围，治疗前后</translation>
    </message>
    <message>
        <source>Range reached against the normal range</source>
        <translation>达到的范围与正常范围对比</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>时间（秒）</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>角度（°）</translation>
    </message>
    <message>
        <source>Normal limits</source>
        <translation>正常界限</translation>
    </message>
    <message>
        <source>Angle curves (dotted lines: markers)</source>
        <translation>角度曲线（虚线：标记）</translation>
    </message>
    <message>
        <source>Trend of the range over the patient&apos;s sessions</source>
        <translation>患者各疗程活动范围的趋势</translation>
    </message>
    <message>
        <source>Only one session so far: no trend yet.</source>
        <translation>目前只有一个疗程：尚无趋势。</translation>
    </message>
    <message>
        <source>Marker</source>
        <translation>标记</translation>
    </message>
    <message>
        <source>No markers were set in this session.</source>
        <translation>该疗程未设置标记。</translation>
    </message>
    <message>
        <source>Withheld in a pseudonymised report.</source>
        <translation>匿名化报告中不显示。</translation>
    </message>
    <message>
        <source>No notes.</source>
        <translation>无备注。</translation>
    </message>
    <message>
        <source>Sensor setup and calibration, before (session %1)</source>
        <translation>传感器配置与校准，治疗前（疗程 %1）</translation>
    </message>
    <message>
        <source>Sensor setup and calibration, after (session %1)</source>
        <translation>传感器配置与校准，治疗后（疗程 %1）</translation>
    </message>
    <message>
        <source>Markers, before (session %1)</source>
        <translation>标记，治疗前（疗程 %1）</translation>
    </message>
    <message>
        <source>Markers, after (session %1)</source>
        <translation>标记，治疗后（疗程 %1）</translation>
    </message>
    <message>
        <source>Clinician&apos;s notes, before (session %1)</source>
        <translation>治疗师备注，治疗前（疗程 %1）</translation>
    </message>
    <message>
        <source>Clinician&apos;s notes, after (session %1)</source>
        <translation>治疗师备注，治疗后（疗程 %1）</translation>
    </message>
    <message>
        <source>Sensor setup and calibration</source>
        <translation>传感器配置与校准</translation>
    </message>
    <message>
        <source>Markers</source>
        <translation>标记</translation>
    </message>
    <message>
        <source>Clinician&apos;s notes</source>
        <translation>治疗师备注</translation>
    </message>
    <message>
        <source>RehabMotion</source>
        <translation>RehabMotion</translation>
    </message>
    <message>
        <source>Patient %1 · Printed %2 · RehabMotion %3</source>
        <translation>患者 %1 · 打印于 %2 · RehabMotion %3</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
    <message>
        <source>RehabMotion comparison, patient %1, sessions %2 and %3</source>
        <translation>RehabMotion 对比，患者 %1，疗程 %2 和 %3</translation>
    </message>
    <message>
        <source>RehabMotion report, patient %1, session %2</source>
        <translation>RehabMotion 报告，患者 %1，疗程 %2</translation>
    </message>
    <message>
        <source>Could not write %1: it is a folder.</source>
        <translation>无法写入 %1：这是一个文件夹。</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Could not write %1: the PDF could not be started.</source>
        <translation>无法写入 %1：无法创建 PDF。</translation>
    </message>
    <message>
        <source>Spine flexion</source>
        <translation>脊柱屈曲</translation>
    </message>
    <message>
        <source>Spine lateral bending</source>
        <translation>脊柱侧屈</translation>
    </message>
    <message>
        <source>Spine axial rotation</source>
        <translation>脊柱轴向旋转</translation>
    </message>
    <message>
        <source>Neck flexion</source>
        <translation>颈部屈曲</translation>
    </message>
    <message>
        <source>Neck lateral bending</source>
        <translation>颈部侧屈</translation>
    </message>
    <message>
        <source>Neck axial rotation</source>
        <translation>颈部轴向旋转</translation>
    </message>
    <message>
        <source>Left shoulder flexion</source>
        <translation>左肩屈曲</translation>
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
        <translation>右肩屈曲</translation>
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
        <source>Left hip flexion</source>
        <translation>左髋屈曲</translation>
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
        <translation>右髋屈曲</translation>
    </message>
    <message>
        <source>Right hip abduction</source>
        <translation>右髋外展</translation>
    </message>
    <message>
        <source>Right hip internal rotation</source>
        <translation>右髋内旋</translation>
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
        <source>Pelvis</source>
        <translation>骨盆</translation>
    </message>
    <message>
        <source>Thorax</source>
        <translation>胸廓</translation>
    </message>
    <message>
        <source>Neck</source>
        <translation>颈部</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>头部</translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation>左上臂</translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation>右上臂</translation>
    </message>
    <message>
        <source>Left forearm</source>
        <translation>左前臂</translation>
    </message>
    <message>
        <source>Right forearm</source>
        <translation>右前臂</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <source>Left thigh</source>
        <translation>左大腿</translation>
    </message>
    <message>
        <source>Right thigh</source>
        <translation>右大腿</translation>
    </message>
    <message>
        <source>Left shank</source>
        <translation>左小腿</translation>
    </message>
    <message>
        <source>Right shank</source>
        <translation>右小腿</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>左足</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>右足</translation>
    </message>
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
        <source>Complete</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>中断</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>记录中</translation>
    </message>
    <message>
        <source>Not stated</source>
        <translation>未说明</translation>
    </message>
    <message>
        <source>Female</source>
        <translation>女</translation>
    </message>
    <message>
        <source>Male</source>
        <translation>男</translation>
    </message>
    <message>
        <source>Diverse</source>
        <translation>多元</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左侧</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右侧</translation>
    </message>
    <message>
        <source>Both sides</source>
        <translation>双侧</translation>
    </message>
    <message>
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Left shoulder elevation</source>
        <translation>左肩上举</translation>
    </message>
    <message>
        <source>Left shoulder plane of elevation</source>
        <translation>左肩上举平面</translation>
    </message>
    <message>
        <source>Left shoulder horizontal abduction</source>
        <translation>左肩水平外展</translation>
    </message>
    <message>
        <source>Left forearm pronation</source>
        <translation>左前臂旋前</translation>
    </message>
    <message>
        <source>Left wrist radial deviation</source>
        <translation>左腕桡偏</translation>
    </message>
    <message>
        <source>Left knee varus</source>
        <translation>左膝内翻</translation>
    </message>
    <message>
        <source>Left knee internal rotation</source>
        <translation>左膝内旋</translation>
    </message>
    <message>
        <source>Left ankle inversion</source>
        <translation>左踝内翻</translation>
    </message>
    <message>
        <source>Right shoulder elevation</source>
        <translation>右肩上举</translation>
    </message>
    <message>
        <source>Right shoulder plane of elevation</source>
        <translation>右肩上举平面</translation>
    </message>
    <message>
        <source>Right shoulder horizontal abduction</source>
        <translation>右肩水平外展</translation>
    </message>
    <message>
        <source>Right forearm pronation</source>
        <translation>右前臂旋前</translation>
    </message>
    <message>
        <source>Right wrist radial deviation</source>
        <translation>右腕桡偏</translation>
    </message>
    <message>
        <source>Right knee varus</source>
        <translation>右膝内翻</translation>
    </message>
    <message>
        <source>Right knee internal rotation</source>
        <translation>右膝内旋</translation>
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
        <source>Imported recording</source>
        <translation>导入的记录</translation>
    </message>
    <message>
        <source>Right ankle inversion</source>
        <translation>右踝内翻</translation>
    </message>
    <message>
        <source>Left and right (no affected side recorded)</source>
        <translation>左侧与右侧（未记录患侧）</translation>
    </message>
    <message>
        <source>Affected right side, unaffected left side as the reference</source>
        <translation>患侧为右侧，以未受累的左侧为参照</translation>
    </message>
    <message>
        <source>Affected left side, unaffected right side as the reference</source>
        <translation>患侧为左侧，以未受累的右侧为参照</translation>
    </message>
    <message>
        <source>%1, session after</source>
        <translation>%1，后一次会话</translation>
    </message>
    <message>
        <source>Angle (affected side)</source>
        <translation>角度（患侧）</translation>
    </message>
    <message>
        <source>Affected min – max (°)</source>
        <translation>患侧 最小–最大 (°)</translation>
    </message>
    <message>
        <source>Left min – max (°)</source>
        <translation>左侧 最小–最大 (°)</translation>
    </message>
    <message>
        <source>Affected range (°)</source>
        <translation>患侧范围 (°)</translation>
    </message>
    <message>
        <source>Left range (°)</source>
        <translation>左侧范围 (°)</translation>
    </message>
    <message>
        <source>Reference min – max (°)</source>
        <translation>参照 最小–最大 (°)</translation>
    </message>
    <message>
        <source>Right min – max (°)</source>
        <translation>右侧 最小–最大 (°)</translation>
    </message>
    <message>
        <source>Reference range (°)</source>
        <translation>参照范围 (°)</translation>
    </message>
    <message>
        <source>Right range (°)</source>
        <translation>右侧范围 (°)</translation>
    </message>
    <message>
        <source>Difference (°)</source>
        <translation>差值 (°)</translation>
    </message>
    <message>
        <source>Left − right (°)</source>
        <translation>左 − 右 (°)</translation>
    </message>
    <message>
        <source>Of the reference (%)</source>
        <translation>占参照比例 (%)</translation>
    </message>
    <message>
        <source>Left of right (%)</source>
        <translation>左侧占右侧 (%)</translation>
    </message>
    <message>
        <source>%1: %2° → %3° (%4°)</source>
        <translation>%1：%2° → %3°（%4°）</translation>
    </message>
    <message>
        <source>%1: range %2° (%3° to %4°)</source>
        <translation>%1：活动范围 %2°（%3° 至 %4°）</translation>
    </message>
    <message>
        <source>; normal %1–%2° (AAOS)</source>
        <translation>；正常范围 %1–%2°（AAOS）</translation>
    </message>
    <message>
        <source>; unaffected side %1° after</source>
        <translation>；健侧治疗后 %1°</translation>
    </message>
    <message>
        <source>; unaffected side %1°</source>
        <translation>；健侧 %1°</translation>
    </message>
    <message>
        <source>; other side %1° after</source>
        <translation>；另一侧治疗后 %1°</translation>
    </message>
    <message>
        <source>; other side %1°</source>
        <translation>；另一侧 %1°</translation>
    </message>
    <message>
        <source>Result: largest changes first</source>
        <translation>结果：变化最大者在前</translation>
    </message>
    <message>
        <source>Result: affected right side, largest changes first</source>
        <translation>结果：右侧患侧，变化最大者在前</translation>
    </message>
    <message>
        <source>Result: affected left side, largest changes first</source>
        <translation>结果：左侧患侧，变化最大者在前</translation>
    </message>
    <message>
        <source>Result: ranges reached against the normal range</source>
        <translation>结果：达到的范围与正常范围对比</translation>
    </message>
    <message>
        <source>Result: affected right side against the normal range</source>
        <translation>结果：右侧患侧与正常范围对比</translation>
    </message>
    <message>
        <source>Result: affected left side against the normal range</source>
        <translation>结果：左侧患侧与正常范围对比</translation>
    </message>
    <message>
        <source>No angle of the affected side moved (%1° or more) in both sessions; the tables below list every angle.</source>
        <translation>患侧没有角度在两次疗程中都活动（%1° 或以上）；下方表格列出所有角度。</translation>
    </message>
    <message>
        <source>No angle moved (%1° or more) in both sessions; the tables below list every angle.</source>
        <translation>没有角度在两次疗程中都活动（%1° 或以上）；下方表格列出所有角度。</translation>
    </message>
    <message>
        <source>No angle of the affected side moved (%1° or more); the tables below list every angle.</source>
        <translation>患侧没有角度活动（%1° 或以上）；下方表格列出所有角度。</translation>
    </message>
    <message>
        <source>No angle moved (%1° or more); the tables below list every angle.</source>
        <translation>没有角度活动（%1° 或以上）；下方表格列出所有角度。</translation>
    </message>
    <message>
        <source>not performed</source>
        <translation>未执行</translation>
    </message>
    <message>
        <source>Angle curves by protocol step (time from the step&apos;s start)</source>
        <translation>按协议步骤的角度曲线（自该步骤开始计时）</translation>
    </message>
    <message>
        <source>Angle curves, whole sessions (time from each session&apos;s start)</source>
        <translation>角度曲线，整个会话（自各会话开始计时）</translation>
    </message>
    <message>
        <source>Unknown kind</source>
        <translation>未知会话类型</translation>
    </message>
    <message>
        <source>Unknown status</source>
        <translation>未知状态</translation>
    </message>
</context>
<context>
    <name>rehab::session::AppSettings</name>
    <message>
        <source>a settings file in INI format</source>
        <translation>INI 格式的设置文件</translation>
    </message>
    <message>
        <source>degrees or radians</source>
        <translation>degrees 或 radians</translation>
    </message>
    <message>
        <source>cm or ft_in</source>
        <translation>cm 或 ft_in</translation>
    </message>
    <message>
        <source>%1 (Hz)</source>
        <translation>%1（Hz）</translation>
    </message>
    <message>
        <source>A4 or Letter</source>
        <translation>A4 或 Letter</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true 或 false</translation>
    </message>
    <message>
        <source>sqlite or postgresql</source>
        <translation>sqlite 或 postgresql</translation>
    </message>
    <message>
        <source>a port number from 1 to 65535</source>
        <translation>1 到 65535 之间的端口号</translation>
    </message>
    <message>
        <source>an image file that exists and can be read</source>
        <translation>一个存在且可读取的图像文件</translation>
    </message>
    <message>
        <source>the clinic server&apos;s host name (PostgreSQL)</source>
        <translation>诊所服务器的主机名（PostgreSQL）</translation>
    </message>
    <message>
        <source>the clinic server&apos;s database name (PostgreSQL)</source>
        <translation>诊所服务器上的数据库名称（PostgreSQL）</translation>
    </message>
    <message>
        <source>The settings file %1 cannot be read; the defaults are used. Fix or delete the file, or save the settings again in File &gt; Settings.</source>
        <translation>无法读取设置文件 %1，将使用默认值。请修复或删除该文件，或在“文件 &gt; 设置”中重新保存设置。</translation>
    </message>
    <message>
        <source>The setting %1 in %2 is &apos;%3&apos;, but it must be %4. The default is used until you change it in File &gt; Settings.</source>
        <translation>%2 中的设置 %1 为“%3”，但它必须是 %4。在您于“文件 &gt; 设置”中更改之前，将使用默认值。</translation>
    </message>
    <message>
        <source>Cannot write the settings file %1. Check that its folder exists and that you may write to it.</source>
        <translation>无法写入设置文件 %1。请检查其文件夹是否存在以及您是否有写入权限。</translation>
    </message>
    <message>
        <source>The language &apos;%1&apos; is not available; choose one of %2.</source>
        <translation>没有语言“%1”；请从 %2 中选择。</translation>
    </message>
    <message>
        <source>Choose the database file.</source>
        <translation>请选择数据库文件。</translation>
    </message>
    <message>
        <source>Enter the clinic server&apos;s host name.</source>
        <translation>请输入诊所服务器的主机名。</translation>
    </message>
    <message>
        <source>Enter the name of the database on the clinic server.</source>
        <translation>请输入诊所服务器上数据库的名称。</translation>
    </message>
    <message>
        <source>The server port must be from 1 to 65535.</source>
        <translation>服务器端口必须在 1 到 65535 之间。</translation>
    </message>
    <message>
        <source>The sampling rate must be one of %1 Hz, not %2 Hz.</source>
        <translation>采样率必须是 %1 Hz 之一，而不是 %2 Hz。</translation>
    </message>
</context>
<context>
    <name>rehab::session::ReportData</name>
    <message>
        <source>A comparison needs two different sessions; both are session %1.</source>
        <translation>对比需要两个不同的疗程；两者都是疗程 %1。</translation>
    </message>
    <message>
        <source>Sessions %1 and %2 belong to different patients; a comparison needs two sessions of one patient.</source>
        <translation>疗程 %1 和 %2 属于不同的患者；对比需要同一患者的两个疗程。</translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionController</name>
    <message numerus="yes">
        <source>The computer could not keep up with the sensors: %n sample(s) were lost before processing. Close other programs; the recording shows the gap.</source>
        <translation>
            <numerusform>计算机跟不上传感器：%n 个采样在处理前丢失。请关闭其他程序；记录中会显示该间断。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionExport</name>
    <message>
        <source>Cannot export session %1: %2</source>
        <translation>无法导出会话 %1：%2</translation>
    </message>
    <message>
        <source>Cannot export session %1: node %2 sits on &apos;%3&apos;, a segment this program does not know.</source>
        <translation>无法导出会话 %1：节点 %2 位于“%3”，本程序不认识该身体节段。</translation>
    </message>
    <message>
        <source>Session %1 holds no raw samples to export.</source>
        <translation>会话 %1 没有可导出的原始采样。</translation>
    </message>
    <message>
        <source>Session %1 holds no joint angles to export.</source>
        <translation>会话 %1 没有可导出的关节角度。</translation>
    </message>
    <message>
        <source>Cannot compute the motion of session %1: %2</source>
        <translation>无法计算会话 %1 的运动：%2</translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionImport</name>
    <message>
        <source>No patient has the clinic identifier &apos;%1&apos;.</source>
        <translation>没有诊所编号为“%1”的患者。</translation>
    </message>
    <message>
        <source>Cannot import &apos;%1&apos;: %2</source>
        <translation>无法导入“%1”：%2</translation>
    </message>
    <message>
        <source>Imported raw recording %1 (SIMULATED data)</source>
        <translation>导入的原始记录 %1（模拟数据）</translation>
    </message>
    <message>
        <source>Imported raw recording %1</source>
        <translation>导入的原始记录 %1</translation>
    </message>
</context>
<context>
    <name>rehab::session::SessionPlayback</name>
    <message>
        <source>The recording holds no sensor nodes or no samples; there is nothing to play.</source>
        <translation>该录制不包含传感器节点或样本，无可回放内容。</translation>
    </message>
    <message>
        <source>The recording cannot be played for a subject of %1 m at %2 Hz: the height must lie between 0.5 and 2.5 m and the rate must be positive.</source>
        <translation>无法以身高 %1 米、采样率 %2 Hz 回放该录制：身高必须在 0.5 至 2.5 米之间，采样率必须为正数。</translation>
    </message>
    <message>
        <source>Playing the recording was cancelled.</source>
        <translation>录制回放已取消。</translation>
    </message>
    <message>
        <source>No sample of the recording belongs to one of its nodes; there is nothing to play.</source>
        <translation>该录制中没有任何样本属于其节点，无可回放内容。</translation>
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
    <message>
        <source>stored sample %1 of node %2: %3</source>
        <translation>节点 %2 的第 %1 个已存样本：%3</translation>
    </message>
    <message>
        <source>its time is not after the sample before it.</source>
        <translation>其时间不晚于前一个样本。</translation>
    </message>
    <message>
        <source>it lies more than 24 hours after the node&apos;s first sample.</source>
        <translation>它比该节点的第一个样本晚 24 小时以上。</translation>
    </message>
    <message>
        <source>the session&apos;s %1</source>
        <translation>会话的%1</translation>
    </message>
    <message>
        <source>the session has %1 nodes, more than the %2 of a suit.</source>
        <translation>该会话有 %1 个节点，超过一套传感器的 %2 个。</translation>
    </message>
</context>
<context>
    <name>rehab::session::StoredResult</name>
    <message>
        <source>Session %1 could not be processed again; its raw samples are kept and it has no summary: %2</source>
        <translation>会话 %1 无法重新处理；其原始数据已保留，但没有摘要：%2</translation>
    </message>
    <message>
        <source>The result of session %1 could not be stored; the session keeps the angles computed while recording: %2</source>
        <translation>会话 %1 的结果无法保存；该会话保留录制时计算的角度：%2</translation>
    </message>
</context>
<context>
    <name>rehab::storage</name>
    <message>
        <source>Could not read %1: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>%1 is not a RehabMotion database (it is not an SQLite file). The file was not changed.</source>
        <translation>%1 不是 RehabMotion 数据库（它不是 SQLite 文件）。该文件未被更改。</translation>
    </message>
    <message>
        <source>Could not create the backup %1 before updating the database: %2. The database was not changed.</source>
        <translation>更新数据库之前无法创建备份 %1：%2。数据库未被更改。</translation>
    </message>
    <message>
        <source>Could not restrict the permissions of the backup %1.</source>
        <translation>无法限制备份 %1 的访问权限。</translation>
    </message>
    <message>
        <source>No database file was given.</source>
        <translation>未指定数据库文件。</translation>
    </message>
    <message>
        <source>%1 is a folder, not a database file.</source>
        <translation>%1 是文件夹，不是数据库文件。</translation>
    </message>
    <message>
        <source>Could not create the folder %1 for the database.</source>
        <translation>无法为数据库创建文件夹 %1。</translation>
    </message>
    <message>
        <source>Could not create the database file %1: %2</source>
        <translation>无法创建数据库文件 %1：%2</translation>
    </message>
    <message>
        <source>The database file %1 is read-only; RehabMotion needs to write to it (check its permissions, or copy it). It was not changed.</source>
        <translation>数据库文件 %1 为只读；RehabMotion 需要写入该文件（请检查其权限，或复制一份）。该文件未被更改。</translation>
    </message>
    <message>
        <source>No PostgreSQL database name was given.</source>
        <translation>未指定 PostgreSQL 数据库名称。</translation>
    </message>
    <message>
        <source>Could not restrict the permissions of the new database file %1.</source>
        <translation>无法限制新数据库文件 %1 的访问权限。</translation>
    </message>
    <message>
        <source>Recording stopped: %1 What was recorded until then is kept.</source>
        <translation>记录已停止：%1 此前记录的数据已保留。</translation>
    </message>
    <message>
        <source>The recording was stopped before it was finished.</source>
        <translation>记录在完成之前被停止。</translation>
    </message>
    <message>
        <source>This recording writer has already been started.</source>
        <translation>该记录写入器已经启动。</translation>
    </message>
    <message>
        <source>The recording writer is not recording.</source>
        <translation>记录写入器当前未在记录。</translation>
    </message>
    <message>
        <source>The database %1 is in use by another program (another RehabMotion window, or rehabmotion-cli). Close that program and try again; nothing was changed.</source>
        <translation>数据库 %1 正被另一个程序使用（另一个 RehabMotion 窗口或 rehabmotion-cli）。请关闭该程序后重试；未做任何更改。</translation>
    </message>
    <message>
        <source>The database file %1 is damaged. It was not changed. Restore it from your backup, or give it to your IT support; RehabMotion can start with a new database file meanwhile (Settings, Database).</source>
        <translation>数据库文件 %1 已损坏，未被更改。请从备份中恢复，或交给您的 IT 支持人员；在此期间 RehabMotion 可以使用新的数据库文件启动（设置，数据库）。</translation>
    </message>
    <message>
        <source>%1 is not a database file, or its beginning is damaged. It was not changed. Choose the right file in Settings (Database), or restore it from your backup.</source>
        <translation>%1 不是数据库文件，或其开头已损坏。该文件未被更改。请在设置（数据库）中选择正确的文件，或从备份中恢复。</translation>
    </message>
    <message>
        <source>The database file %1 cannot be written (it or its folder is read-only). Nothing was changed; make it writable or choose another file in Settings.</source>
        <translation>无法写入数据库文件 %1（文件或其所在文件夹为只读）。未做任何更改；请使其可写，或在设置中选择其他文件。</translation>
    </message>
    <message>
        <source>The disk holding the database %1 is full. What was stored before is kept; free some space and try again.</source>
        <translation>存放数据库 %1 的磁盘已满。此前保存的数据已保留；请释放一些空间后重试。</translation>
    </message>
    <message>
        <source>The database %1 could not be written to the disk (it may be full, removed or failing). What was stored before is kept; free some space or check the disk, and try again.</source>
        <translation>无法将数据库 %1 写入磁盘（磁盘可能已满、已移除或出现故障）。此前保存的数据已保留；请释放空间或检查磁盘后重试。</translation>
    </message>
    <message>
        <source>Could not open %1: the SQLite driver of Qt is not installed (Debian package libqt6sql6-sqlite).</source>
        <translation>无法打开 %1：未安装 Qt 的 SQLite 驱动（Debian 软件包 libqt6sql6-sqlite）。</translation>
    </message>
    <message>
        <source>Could not open %1: the PostgreSQL driver of Qt is not installed (Debian package libqt6sql6-psql).</source>
        <translation>无法打开 %1：未安装 Qt 的 PostgreSQL 驱动（Debian 软件包 libqt6sql6-psql）。</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>%1 (SQLite: %2)</source>
        <translation>%1（SQLite：%2）</translation>
    </message>
    <message>
        <source>Could not open the database %1: %2</source>
        <translation>无法打开数据库 %1：%2</translation>
    </message>
    <message>
        <source>%1 (Could not %2: %3)</source>
        <translation>%1（操作失败：%2：%3）</translation>
    </message>
    <message>
        <source>Could not %1 in the database %2: %3</source>
        <translation>在数据库 %2 中操作失败：%1：%3</translation>
    </message>
    <message>
        <source>%1 is not a RehabMotion database (it holds the data of another program). It was not changed.</source>
        <translation>%1 不是 RehabMotion 数据库（其中是另一个程序的数据）。该文件未被更改。</translation>
    </message>
    <message>
        <source>The database %1 was written by a newer version of RehabMotion (schema %2); this version understands up to %3. Update RehabMotion to open it. It was not changed.</source>
        <translation>数据库 %1 由较新版本的 RehabMotion 写入（架构 %2）；此版本最多支持架构 %3。请更新 RehabMotion 后再打开。该数据库未被更改。</translation>
    </message>
    <message>
        <source>%1 has an invalid schema version (%2); it may be damaged. It was not changed.</source>
        <translation>%1 的架构版本无效（%2）；它可能已损坏。该文件未被更改。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::AboutDialog</name>
    <message>
        <source>About RehabMotion</source>
        <translation>关于 RehabMotion</translation>
    </message>
    <message>
        <source>Joint range of motion with wearable inertial sensors, for physiotherapy.</source>
        <translation>用可穿戴惯性传感器测量关节活动度，用于物理治疗。</translation>
    </message>
    <message>
        <source>RehabMotion is not a certified medical device. Do not base a diagnosis or a treatment decision on its figures alone.</source>
        <translation>RehabMotion 不是经过认证的医疗器械。请勿仅凭其数据作出诊断或治疗决定。</translation>
    </message>
    <message>
        <source>Built with Qt %1, running on Qt %2.</source>
        <translation>使用 Qt %1 构建，运行于 Qt %2。</translation>
    </message>
    <message>
        <source>Licences</source>
        <translation>许可证</translation>
    </message>
    <message>
        <source>Qt: GNU Lesser General Public License v3 (LGPL-3.0)</source>
        <translation>Qt：GNU 宽通用公共许可证第 3 版（LGPL-3.0）</translation>
    </message>
    <message>
        <source>Eigen: Mozilla Public License 2.0 (MPL-2.0)</source>
        <translation>Eigen：Mozilla 公共许可证 2.0（MPL-2.0）</translation>
    </message>
    <message>
        <source>tl::expected: CC0 1.0 (public domain)</source>
        <translation>tl::expected：CC0 1.0（公有领域）</translation>
    </message>
    <message>
        <source>Noto Sans CJK (Chinese text in reports): SIL Open Font License 1.1 (OFL-1.1)</source>
        <translation>Noto Sans CJK（报告中的中文文字）：SIL 开放字体许可证 1.1（OFL-1.1）</translation>
    </message>
    <message>
        <source>DejaVu Sans (Latin text in reports): Bitstream Vera licence with public-domain changes</source>
        <translation>DejaVu Sans（报告中的拉丁文字）：Bitstream Vera 许可证，修改部分属公有领域</translation>
    </message>
    <message>
        <source>Data and method</source>
        <translation>数据与方法</translation>
    </message>
    <message>
        <source>Orientation accuracy was validated on BROAD (CC BY 4.0): D. Laidig, M. Caruso, A. Cereatti, T. Seel, &quot;BROAD - A Benchmark for Robust Inertial Orientation Estimation&quot;, Data 6(7):72, 2021, doi:10.3390/data6070072.</source>
        <translation>姿态精度已在 BROAD 数据集（CC BY 4.0）上验证：D. Laidig, M. Caruso, A. Cereatti, T. Seel, &quot;BROAD - A Benchmark for Robust Inertial Orientation Estimation&quot;, Data 6(7):72, 2021, doi:10.3390/data6070072。</translation>
    </message>
    <message>
        <source>The method follows P.-z. Chen, J. Li, M. Luo, N.-h. Zhu, &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot;, International Journal of Computer Games Technology, 2015 (CC BY).</source>
        <translation>方法依据 P.-z. Chen, J. Li, M. Luo, N.-h. Zhu, &quot;Real-Time Human Motion Capture Driven by a Wireless Sensor Network&quot;, International Journal of Computer Games Technology, 2015（CC BY）。</translation>
    </message>
    <message>
        <source>Data from the built-in simulated sensor suit is always marked as simulated.</source>
        <translation>来自内置模拟传感器套装的数据始终标记为模拟数据。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::AngleChannelPicker</name>
    <message>
        <source>Tick the joint angles to draw; several at once</source>
        <translation>勾选要绘制的关节角度，可同时选择多个</translation>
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
    <message>
        <source>Left shoulder elevation</source>
        <translation>左肩上举</translation>
    </message>
    <message>
        <source>Left shoulder plane of elevation (forward +)</source>
        <translation>左肩上举平面（向前为正）</translation>
    </message>
    <message>
        <source>Left shoulder horizontal abduction</source>
        <translation>左肩水平外展</translation>
    </message>
    <message>
        <source>Left forearm pronation</source>
        <translation>左前臂旋前</translation>
    </message>
    <message>
        <source>Left wrist radial deviation</source>
        <translation>左腕桡偏</translation>
    </message>
    <message>
        <source>Left knee varus (secondary)</source>
        <translation>左膝内翻（次要）</translation>
    </message>
    <message>
        <source>Left knee internal rotation (secondary)</source>
        <translation>左膝内旋（次要）</translation>
    </message>
    <message>
        <source>Left ankle inversion</source>
        <translation>左踝内翻</translation>
    </message>
    <message>
        <source>Right shoulder elevation</source>
        <translation>右肩上举</translation>
    </message>
    <message>
        <source>Right shoulder plane of elevation (forward +)</source>
        <translation>右肩上举平面（向前为正）</translation>
    </message>
    <message>
        <source>Right shoulder horizontal abduction</source>
        <translation>右肩水平外展</translation>
    </message>
    <message>
        <source>Right forearm pronation</source>
        <translation>右前臂旋前</translation>
    </message>
    <message>
        <source>Right wrist radial deviation</source>
        <translation>右腕桡偏</translation>
    </message>
    <message>
        <source>Right knee varus (secondary)</source>
        <translation>右膝内翻（次要）</translation>
    </message>
    <message>
        <source>Right knee internal rotation (secondary)</source>
        <translation>右膝内旋（次要）</translation>
    </message>
    <message>
        <source>Right ankle inversion</source>
        <translation>右踝内翻</translation>
    </message>
    <message>
        <source>Show the paper&apos;s Table 1 activity limits (dashed lines)</source>
        <translation>显示论文表 1 的活动限值（虚线）</translation>
    </message>
    <message>
        <source>The activity limits of Table 1 of the paper the system implements: the range its exercises use, not a normal range of motion</source>
        <translation>本系统所依据论文表 1 的活动限值：其练习使用的范围，而非正常活动度</translation>
    </message>
    <message>
        <source>target range or normal range, AAOS, shaded</source>
        <translation>阴影为目标范围或正常范围（AAOS）</translation>
    </message>
    <message>
        <source>patient&apos;s target range shaded</source>
        <translation>阴影为患者的目标范围</translation>
    </message>
    <message>
        <source>normal range, AAOS, shaded</source>
        <translation>阴影为正常范围（AAOS）</translation>
    </message>
    <message>
        <source>no published normal range</source>
        <translation>无已发表的正常范围</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>%1: not measured (%2)</source>
        <translation>%1：未测量（%2）</translation>
    </message>
    <message>
        <source>Joint angles (%1)</source>
        <translation>关节角度（%1）</translation>
    </message>
    <message>
        <source>Table 1 activity limits (paper)</source>
        <translation>表 1 活动限值（论文）</translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation>未测量：%1</translation>
    </message>
    <message>
        <source>, </source>
        <translation>、</translation>
    </message>
</context>
<context>
    <name>rehab::ui::BodyFigure</name>
    <message>
        <source>Select a node in the list, then click the body segment it is strapped to.</source>
        <translation>先在列表中选择一个节点，然后点击它所绑定的身体部位。</translation>
    </message>
    <message>
        <source>Pelvis</source>
        <translation>骨盆</translation>
    </message>
    <message>
        <source>Thorax</source>
        <translation>胸廓</translation>
    </message>
    <message>
        <source>Neck</source>
        <translation>颈部</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>头部</translation>
    </message>
    <message>
        <source>Left upper arm</source>
        <translation>左上臂</translation>
    </message>
    <message>
        <source>Right upper arm</source>
        <translation>右上臂</translation>
    </message>
    <message>
        <source>Left forearm</source>
        <translation>左前臂</translation>
    </message>
    <message>
        <source>Right forearm</source>
        <translation>右前臂</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <source>Left thigh</source>
        <translation>左大腿</translation>
    </message>
    <message>
        <source>Right thigh</source>
        <translation>右大腿</translation>
    </message>
    <message>
        <source>Left shank</source>
        <translation>左小腿</translation>
    </message>
    <message>
        <source>Right shank</source>
        <translation>右小腿</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>左脚</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>右脚</translation>
    </message>
</context>
<context>
    <name>rehab::ui::CalibrationWizard</name>
    <message>
        <source>Calibration</source>
        <translation>校准</translation>
    </message>
    <message>
        <source>Repeat this step</source>
        <translation>重复此步</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>跳过</translation>
    </message>
    <message>
        <source>Keep the stored magnetometer calibrations.</source>
        <translation>保留已存储的磁力计校准。</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Step %1 of %2: magnetometers</source>
        <translation>第 %1 步，共 %2 步：磁力计</translation>
    </message>
    <message>
        <source>Step %1 of %2: neutral pose</source>
        <translation>第 %1 步，共 %2 步：中立姿势</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation>第 %1 步，共 %2 步：%3</translation>
    </message>
    <message>
        <source>Wave each sensor slowly in figures of eight, turning it to face every direction, away from metal.</source>
        <translation>远离金属，将每个传感器缓慢地按“8”字形挥动，并使其朝向各个方向。</translation>
    </message>
    <message>
        <source>Stand still: arms at the sides, palms to the thighs, looking forward.</source>
        <translation>站立不动：双臂放在身体两侧，掌心朝向大腿，目视前方。</translation>
    </message>
    <message>
        <source>Tilt the pelvis forward and back twice, keeping the legs still.</source>
        <translation>骨盆向前倾再回正，做两次，双腿保持不动。</translation>
    </message>
    <message>
        <source>Bend the trunk forward and back twice.</source>
        <translation>躯干向前弯曲再回正，做两次。</translation>
    </message>
    <message>
        <source>Nod the head forward and back twice.</source>
        <translation>向前点头再回正，做两次。</translation>
    </message>
    <message>
        <source>Raise the straight arm forward and lower it, twice.</source>
        <translation>伸直手臂向前抬起再放下，做两次。</translation>
    </message>
    <message>
        <source>Bend the elbow and straighten it, twice.</source>
        <translation>屈肘再伸直，做两次。</translation>
    </message>
    <message>
        <source>Lift the straight leg forward and lower it, twice.</source>
        <translation>伸直腿向前抬起再放下，做两次。</translation>
    </message>
    <message>
        <source>Bend the knee backwards and straighten it, twice.</source>
        <translation>向后屈膝再伸直，做两次。</translation>
    </message>
    <message>
        <source>Pull the toes up and lower them, twice.</source>
        <translation>勾起脚尖再放下，做两次。</translation>
    </message>
    <message>
        <source>Calibration done</source>
        <translation>校准完成</translation>
    </message>
    <message>
        <source>Get ready...</source>
        <translation>准备……</translation>
    </message>
    <message>
        <source>Skipped: the stored magnetometer calibrations stay in use.</source>
        <translation>已跳过：继续使用已存储的磁力计校准。</translation>
    </message>
    <message>
        <source>Keep turning the sensors...</source>
        <translation>继续转动传感器……</translation>
    </message>
    <message>
        <source>Node %1: %2</source>
        <translation>节点 %1：%2</translation>
    </message>
    <message>
        <source>The magnetometer calibration of node %1 is in use but could not be stored: %2</source>
        <translation>节点 %1 的磁力计校准已在使用，但无法保存：%2</translation>
    </message>
    <message numerus="yes">
        <source>%n sensor(s) calibrated.</source>
        <translation>
            <numerusform>已校准 %n 个传感器。</numerusform>
        </translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation>校准失败：%1</translation>
    </message>
    <message numerus="yes">
        <source>Calibration applied to %n node(s).</source>
        <translation>
            <numerusform>校准已应用于 %n 个节点。</numerusform>
        </translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Runs every step in turn, each after a short countdown.</source>
        <translation>依次执行每个步骤，每步之前有简短倒计时。</translation>
    </message>
    <message>
        <source>Simulated patient: performs each step when its countdown ends.</source>
        <translation>模拟患者：每个步骤在倒计时结束时执行。</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>Quality</source>
        <translation>质量</translation>
    </message>
    <message>
        <source>Refused or skipped</source>
        <translation>被拒绝或跳过</translation>
    </message>
    <message>
        <source>The live view now uses the calibration. What each sensor got:</source>
        <translation>实时视图现已使用此校准。各传感器的结果：</translation>
    </message>
    <message>
        <source>Press Start when the patient is ready: the steps then follow one another.</source>
        <translation>患者准备好后按“开始”：各步骤将依次进行。</translation>
    </message>
    <message>
        <source>Go!</source>
        <translation>开始！</translation>
    </message>
    <message>
        <source>Get ready... %1</source>
        <translation>准备…… %1</translation>
    </message>
    <message>
        <source>Directions covered: %1 % (the least covered sensor; %2 % needed)</source>
        <translation>已覆盖方向：%1 %（覆盖最少的传感器；需要 %2 %）</translation>
    </message>
    <message>
        <source>Recording: %1 s left</source>
        <translation>记录中：剩余 %1 秒</translation>
    </message>
    <message>
        <source>Good: the %1 turned %2 degrees about one axis.</source>
        <translation>良好：%1 绕一个轴转动了 %2 度。</translation>
    </message>
    <message>
        <source>Good: the %1 turned %2 degrees, mostly about one axis (%3 % of the movement).</source>
        <translation>良好：%1 转动了 %2 度，主要绕一个轴（占运动的 %3 %）。</translation>
    </message>
    <message>
        <source>Good: the patient stood still (the most any sensor turned was %1 degrees a second).</source>
        <translation>良好：患者保持静止（任一传感器的最大转速为每秒 %1 度）。</translation>
    </message>
    <message>
        <source>Not accepted: %1</source>
        <translation>未通过：%1</translation>
    </message>
    <message>
        <source>The steps have stopped. Repeat this step to go on.</source>
        <translation>步骤已停止。请重复此步骤以继续。</translation>
    </message>
    <message>
        <source>As strapped (no calibration)</source>
        <translation>按佩戴方向（未校准）</translation>
    </message>
    <message>
        <source>Neutral pose</source>
        <translation>中立姿势</translation>
    </message>
    <message>
        <source>Direction from the body&apos;s heading; %1 degrees from the neutral pose.</source>
        <translation>方向取自身体朝向；与中立姿势相差 %1 度。</translation>
    </message>
    <message>
        <source>Neutral pose and movement</source>
        <translation>中立姿势和运动</translation>
    </message>
    <message>
        <source>Neutral pose and walk</source>
        <translation>中立姿势和行走</translation>
    </message>
    <message>
        <source>Walked %1 m, %2 % of it straight ahead.</source>
        <translation>行走 %1 米，其中 %2 % 为直线前进。</translation>
    </message>
    <message>
        <source>Neutral pose and knee axis from walking</source>
        <translation>中立姿势和由行走得出的膝关节轴</translation>
    </message>
    <message>
        <source>The knee bent %1 degrees; the axis fits within %2 %.</source>
        <translation>膝关节屈曲 %1 度；轴的拟合误差在 %2 % 以内。</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>lower</source>
        <comment>How a body segment&apos;s name is written inside a sentence: &apos;lower&apos; (first letter lowercased, as in English) or &apos;keep&apos; (as the body figure writes it)</comment>
        <translation>keep</translation>
    </message>
    <message>
        <source>Also calibrate from a few steps of walking (the pelvis node may be strapped any way; calibrates the knees)</source>
        <translation>同时通过几步行走进行校准（骨盆传感器可任意方向佩戴；可校准膝关节）</translation>
    </message>
    <message>
        <source>Adds a walk after the neutral pose: the patient walks a few steps straight ahead and stops.</source>
        <translation>在中立姿势之后增加行走：患者向正前方走几步后停下。</translation>
    </message>
    <message>
        <source>Needs a sensor on the pelvis.</source>
        <translation>需要在骨盆上佩戴一个传感器。</translation>
    </message>
    <message>
        <source>Step %1 of %2: a few steps of walking</source>
        <translation>第 %1 步，共 %2 步：行走几步</translation>
    </message>
    <message>
        <source>Stay standing until Go, then walk about four steps straight ahead at an ordinary pace, stop, and stand still until the time is up.</source>
        <translation>保持站立直到“开始！”，然后以正常步速向正前方走约四步，停下并保持静止直到时间结束。</translation>
    </message>
    <message>
        <source>Repeat the neutral pose and the walk</source>
        <translation>重复中立姿势和行走</translation>
    </message>
    <message>
        <source>Good: the patient walked %1 m, %2 % of it straight ahead.</source>
        <translation>良好：患者行走了 %1 米，其中 %2 % 为直线前进。</translation>
    </message>
    <message>
        <source>Magnetometers</source>
        <translation>磁力计</translation>
    </message>
    <message>
        <source>Skipped: the stored calibrations stay in use</source>
        <translation>已跳过：继续使用已存储的校准</translation>
    </message>
    <message>
        <source>Fitted to the sensors&apos; turns</source>
        <translation>根据传感器的转动拟合</translation>
    </message>
    <message>
        <source>Walk (pelvis and knees)</source>
        <translation>行走（骨盆和膝关节）</translation>
    </message>
    <message>
        <source>Neutral pose (every sensor)</source>
        <translation>中立姿势（所有传感器）</translation>
    </message>
    <message>
        <source>The steps have stopped. Repeat the neutral pose and the walk to go on.</source>
        <translation>步骤已停止。请重复中立姿势和行走以继续。</translation>
    </message>
    <message>
        <source>Repeat the neutral pose, then, when told to go, walk four steps or more straight ahead at an easy pace and stand still again.</source>
        <translation>请重复中立姿势，然后在提示开始时以轻松的步速向正前方走四步或更多，再静止站立。</translation>
    </message>
    <message>
        <source>The walk was too short to measure.</source>
        <translation>行走太短，无法测量。</translation>
    </message>
    <message>
        <source>The patient moved only %1 m forward; at least %2 m are needed.</source>
        <translation>患者只向前移动了 %1 米；至少需要 %2 米。</translation>
    </message>
    <message>
        <source>The walk was not straight: %1 % of it went straight ahead, at least %2 % are needed.</source>
        <translation>行走不够直：只有 %1 % 是向正前方，至少需要 %2 %。</translation>
    </message>
    <message>
        <source>Turned %1 degrees about one axis.</source>
        <translation>绕一个轴转动了 %1 度。</translation>
    </message>
    <message>
        <source>Turned %1 degrees, mostly about one axis (%2 % of the movement).</source>
        <translation>转动了 %1 度，主要绕一个轴（占运动的 %2 %）。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::CapturePage</name>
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
        <source>Res&amp;ume</source>
        <translation>继续(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
    <message>
        <source>Pause the recording: nothing is stored until you resume, and the pause is marked in the session (Ctrl+P)</source>
        <translation>暂停录制：在继续之前不会存储任何数据，暂停会在会话中标记（Ctrl+P）</translation>
    </message>
    <message>
        <source>&amp;Marker</source>
        <translation>标记(&amp;M)</translation>
    </message>
    <message>
        <source>Mark this moment in the recording, e.g. the start of a repetition (M)</source>
        <translation>在录制中标记此刻，例如一次重复动作的开始（M）</translation>
    </message>
    <message>
        <source>The joint angle whose value is shown large; it is always drawn</source>
        <translation>以大字显示数值的关节角度；它始终会被绘制</translation>
    </message>
    <message>
        <source>Session kind:</source>
        <translation>评估类型：</translation>
    </message>
    <message>
        <source>Joint angle:</source>
        <translation>关节角度：</translation>
    </message>
    <message>
        <source>Markers of this recording:</source>
        <translation>本次录制的标记：</translation>
    </message>
    <message>
        <source>The skeleton could not be sized for a height of %1 m.</source>
        <translation>无法按身高 %1 米调整骨架尺寸。</translation>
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
        <source>The recording could not be started: %1</source>
        <translation>无法开始录制：%1</translation>
    </message>
    <message>
        <source>Recording...</source>
        <translation>正在录制...</translation>
    </message>
    <message>
        <source>The session could not be saved completely: %1</source>
        <translation>评估未能完整保存：%1</translation>
    </message>
    <message>
        <source>Session saved (%1 s).</source>
        <translation>评估已保存（%1 秒）。</translation>
    </message>
    <message>
        <source>The gyroscope bias of some nodes could not be stored: %1</source>
        <translation>部分节点的陀螺仪零偏无法保存：%1</translation>
    </message>
    <message>
        <source>%1  Recording paused</source>
        <translation>%1  录制已暂停</translation>
    </message>
    <message>
        <source>Recording paused: nothing is stored until you resume.</source>
        <translation>录制已暂停：在继续之前不会存储任何数据。</translation>
    </message>
    <message>
        <source>%1  Recording resumed</source>
        <translation>%1  录制已继续</translation>
    </message>
    <message>
        <source>Marker %1</source>
        <translation>标记 %1</translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation>%1  %2</translation>
    </message>
    <message>
        <source>%1 set.</source>
        <translation>已设置%1。</translation>
    </message>
    <message>
        <source>No marker set: no sensor data has arrived yet.</source>
        <translation>未设置标记：尚未收到传感器数据。</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>未测量</translation>
    </message>
    <message>
        <source>Nodes: %1 from %2</source>
        <translation>节点：%1 个，来自 %2</translation>
    </message>
    <message>
        <source>Nodes: %1 of %2 streaming, %3 lost; worst packet loss %4 %</source>
        <translation>节点：%2 个中有 %1 个正在传输，%3 个丢失；最大丢包率 %4 %</translation>
    </message>
    <message>
        <source>; lowest battery %1 %</source>
        <translation>；最低电量 %1 %</translation>
    </message>
    <message>
        <source>Details per node in the Sensors panel</source>
        <translation>各节点详情见&quot;传感器&quot;面板</translation>
    </message>
    <message>
        <source>Create a patient to record</source>
        <translation>请先创建患者再录制</translation>
    </message>
    <message>
        <source>PAUSED %1</source>
        <translation>已暂停 %1</translation>
    </message>
    <message>
        <source>● REC %1</source>
        <translation>● 录制 %1</translation>
    </message>
    <message>
        <source>What the next recording is: baseline, before treatment, after treatment or follow-up</source>
        <translation>下一次录制的类型：基线、治疗前、治疗后或随访</translation>
    </message>
    <message>
        <source>%1 rad</source>
        <translation>%1 rad</translation>
    </message>
    <message>
        <source>Simulated patient reaches:</source>
        <translation>模拟患者可达到：</translation>
    </message>
    <message>
        <source>How much of each exercise&apos;s full range the simulated patient moves through (simulated suit only). Record before treatment at a lower value and after it at a higher one to see a gain in the comparison.</source>
        <translation>模拟患者在每个练习的完整活动范围中能达到的比例（仅限模拟套装）。治疗前以较低的值录制，治疗后以较高的值录制，即可在对比中看到改善。</translation>
    </message>
    <message>
        <source>Target ranges...</source>
        <translation>目标范围...</translation>
    </message>
    <message>
        <source>Set this patient&apos;s own target range of an angle instead of the normal range</source>
        <translation>为该患者设定某个角度的目标范围，以替代正常范围</translation>
    </message>
    <message>
        <source>Each angle against its normal range, AAOS, both directions (green band; the patient&apos;s target range where one is set); the bar turns orange outside it</source>
        <translation>每个角度与其双向正常范围（AAOS）对照（绿色带；如已设定则为患者的目标范围）；超出时条形变为橙色</translation>
    </message>
    <message>
        <source>The protocol could not be remembered for this patient: %1</source>
        <translation>无法为该患者保存此方案：%1</translation>
    </message>
    <message>
        <source>Unknown kind</source>
        <translation>未知会话类型</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ComparisonPage</name>
    <message>
        <source>%1 to %2</source>
        <translation>%1 至 %2</translation>
    </message>
    <message>
        <source>Before:</source>
        <translation>治疗前：</translation>
    </message>
    <message>
        <source>The session measured before the treatment</source>
        <translation>治疗前测量的评估</translation>
    </message>
    <message>
        <source>After:</source>
        <translation>治疗后：</translation>
    </message>
    <message>
        <source>The session measured after the treatment</source>
        <translation>治疗后测量的评估</translation>
    </message>
    <message>
        <source>Latest pre/post pair</source>
        <translation>最近的治疗前/后一对</translation>
    </message>
    <message>
        <source>Compare the latest pre-treatment session with the latest post-treatment session</source>
        <translation>对比最近一次治疗前评估与最近一次治疗后评估</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>角度</translation>
    </message>
    <message>
        <source>Before: range (°)</source>
        <translation>治疗前：活动范围 (°)</translation>
    </message>
    <message>
        <source>Before: min to max (°)</source>
        <translation>治疗前：最小至最大 (°)</translation>
    </message>
    <message>
        <source>After: range (°)</source>
        <translation>治疗后：活动范围 (°)</translation>
    </message>
    <message>
        <source>After: min to max (°)</source>
        <translation>治疗后：最小至最大 (°)</translation>
    </message>
    <message>
        <source>Change (°)</source>
        <translation>变化 (°)</translation>
    </message>
    <message>
        <source>Change (%)</source>
        <translation>变化 (%)</translation>
    </message>
    <message>
        <source>Normal range, AAOS (°)</source>
        <translation>正常范围，AAOS (°)</translation>
    </message>
    <message>
        <source>Normal reached before</source>
        <translation>治疗前达到正常范围的比例</translation>
    </message>
    <message>
        <source>Normal reached after</source>
        <translation>治疗后达到正常范围的比例</translation>
    </message>
    <message>
        <source>Before / after / normal</source>
        <translation>治疗前 / 治疗后 / 正常</translation>
    </message>
    <message>
        <source>Curves</source>
        <translation>曲线</translation>
    </message>
    <message>
        <source>Trend</source>
        <translation>趋势</translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation>角度：</translation>
    </message>
    <message>
        <source>Before</source>
        <translation>治疗前</translation>
    </message>
    <message>
        <source>After</source>
        <translation>治疗后</translation>
    </message>
    <message>
        <source>Range of motion</source>
        <translation>活动范围</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>评估</translation>
    </message>
    <message>
        <source>Normal range (AAOS)</source>
        <translation>正常范围（AAOS）</translation>
    </message>
    <message>
        <source>%1 · %2 · %3</source>
        <translation>%1 · %2 · %3</translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation>（模拟）</translation>
    </message>
    <message>
        <source> (interrupted)</source>
        <translation>（已中断）</translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation>无法读取评估记录：%1</translation>
    </message>
    <message>
        <source>The session could not be read: %1</source>
        <translation>无法读取该评估：%1</translation>
    </message>
    <message>
        <source>Both sessions must belong to the same patient.</source>
        <translation>两次评估必须属于同一位患者。</translation>
    </message>
    <message>
        <source>This patient has neither a pre-treatment nor a post-treatment session.</source>
        <translation>该患者既没有治疗前评估，也没有治疗后评估。</translation>
    </message>
    <message>
        <source>This patient has no pre-treatment session.</source>
        <translation>该患者没有治疗前评估。</translation>
    </message>
    <message>
        <source>This patient has no post-treatment session.</source>
        <translation>该患者没有治疗后评估。</translation>
    </message>
    <message>
        <source>Record one (choose the session kind before recording) or pick two sessions above.</source>
        <translation>请录制一次（录制前选择评估类型），或在上方选择两次评估。</translation>
    </message>
    <message>
        <source>Choose a patient on the Patients page.</source>
        <translation>请在“患者”页面选择一位患者。</translation>
    </message>
    <message>
        <source>A comparison needs two sessions of this patient; %1 recorded so far.</source>
        <translation>对比需要该患者的两次评估；目前已录制 %1 次。</translation>
    </message>
    <message>
        <source>Choose a session before and a session after.</source>
        <translation>请选择一次治疗前评估和一次治疗后评估。</translation>
    </message>
    <message>
        <source>Choose two different sessions.</source>
        <translation>请选择两次不同的评估。</translation>
    </message>
    <message>
        <source>The sessions could not be compared: %1</source>
        <translation>无法对比这两次评估：%1</translation>
    </message>
    <message>
        <source>The two sessions have no angle in common.</source>
        <translation>这两次评估没有共同测量的角度。</translation>
    </message>
    <message>
        <source>%1 angles measured in both sessions. Before: %2. After: %3.</source>
        <translation>两次评估中都测量了 %1 个角度。治疗前：%2。治疗后：%3。</translation>
    </message>
    <message>
        <source>SIMULATED DATA: both sessions come from the simulated sensor suit. These numbers are not measurements of the patient.</source>
        <translation>模拟数据：两次评估均来自模拟传感器套装。这些数值不是患者的测量结果。</translation>
    </message>
    <message>
        <source>SIMULATED DATA: the session before comes from the simulated sensor suit; its numbers are not measurements of the patient.</source>
        <translation>模拟数据：治疗前的评估来自模拟传感器套装；其数值不是患者的测量结果。</translation>
    </message>
    <message>
        <source>SIMULATED DATA: the session after comes from the simulated sensor suit; its numbers are not measurements of the patient.</source>
        <translation>模拟数据：治疗后的评估来自模拟传感器套装；其数值不是患者的测量结果。</translation>
    </message>
    <message>
        <source>Minimum moved by %1°, maximum by %2°.</source>
        <translation>最小值变化 %1°，最大值变化 %2°。</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Normal (AAOS)</source>
        <translation>正常（AAOS）</translation>
    </message>
    <message>
        <source>No angle to draw</source>
        <translation>没有可绘制的角度</translation>
    </message>
    <message>
        <source>The curves could not be read: %1</source>
        <translation>无法读取曲线：%1</translation>
    </message>
    <message>
        <source>%1: these sessions stored no curve, only their ranges</source>
        <translation>%1：这些评估只保存了活动范围，没有保存曲线</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>时间 (秒)</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>角度 (°)</translation>
    </message>
    <message>
        <source>The trend could not be read: %1</source>
        <translation>无法读取趋势：%1</translation>
    </message>
    <message>
        <source>%1: range of motion per session</source>
        <translation>%1：每次评估的活动范围</translation>
    </message>
    <message>
        <source>Session date</source>
        <translation>评估日期</translation>
    </message>
    <message>
        <source>The range before was under %1°: a percentage of it would mostly measure noise. The change in degrees is shown.</source>
        <translation>之前的活动范围小于 %1°：其百分比主要反映的是测量噪声。此处显示以度为单位的变化。</translation>
    </message>
    <message numerus="yes">
        <source>%n interrupted or very short session(s) (under %1 s) left out.</source>
        <translation>
            <numerusform>已忽略 %n 个中断或过短（不足 %1 秒）的会话。</numerusform>
        </translation>
    </message>
    <message>
        <source>Largest changes:</source>
        <translation>最大变化：</translation>
    </message>
    <message>
        <source>Affected side (right), largest changes first:</source>
        <translation>患侧（右侧），按变化从大到小：</translation>
    </message>
    <message>
        <source>Affected side (left), largest changes first:</source>
        <translation>患侧（左侧），按变化从大到小：</translation>
    </message>
    <message numerus="yes">
        <source>Show all angles (%n did not move)</source>
        <translation>
            <numerusform>显示全部角度（%n 个未活动）</numerusform>
        </translation>
    </message>
    <message>
        <source>not performed (%1°)</source>
        <translation>未执行（%1°）</translation>
    </message>
    <message>
        <source>This movement was performed in one of the two sessions only: the sessions are not comparable for this angle.</source>
        <translation>此动作只在两次会话中的一次中执行：该角度的两次会话无法比较。</translation>
    </message>
    <message>
        <source>Left / right</source>
        <translation>左 / 右</translation>
    </message>
    <message>
        <source>Affected side:</source>
        <translation>患侧：</translation>
    </message>
    <message>
        <source>The side the treatment is for; the other side is the patient&apos;s own reference. Chosen here for this comparison only.</source>
        <translation>接受治疗的一侧；另一侧为患者自身的参照。此处的选择仅用于本次比较。</translation>
    </message>
    <message>
        <source>As in the patient record</source>
        <translation>按患者档案</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左侧</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右侧</translation>
    </message>
    <message>
        <source>Neither (left and right side by side)</source>
        <translation>无（左右并列）</translation>
    </message>
    <message>
        <source>Angle (affected side)</source>
        <translation>角度（患侧）</translation>
    </message>
    <message>
        <source>Affected before (°)</source>
        <translation>患侧 之前 (°)</translation>
    </message>
    <message>
        <source>Unaffected before (°)</source>
        <translation>健侧 之前 (°)</translation>
    </message>
    <message>
        <source>Affected after (°)</source>
        <translation>患侧 之后 (°)</translation>
    </message>
    <message>
        <source>Unaffected after, reference (°)</source>
        <translation>健侧 之后，参照 (°)</translation>
    </message>
    <message>
        <source>Affected − unaffected after (°)</source>
        <translation>患侧 − 健侧 之后 (°)</translation>
    </message>
    <message>
        <source>Affected of reference after (%)</source>
        <translation>之后患侧占参照 (%)</translation>
    </message>
    <message>
        <source>Left before (°)</source>
        <translation>左侧 之前 (°)</translation>
    </message>
    <message>
        <source>Right before (°)</source>
        <translation>右侧 之前 (°)</translation>
    </message>
    <message>
        <source>Left after (°)</source>
        <translation>左侧 之后 (°)</translation>
    </message>
    <message>
        <source>Right after (°)</source>
        <translation>右侧 之后 (°)</translation>
    </message>
    <message>
        <source>Left − right after (°)</source>
        <translation>之后 左 − 右 (°)</translation>
    </message>
    <message>
        <source>Left of right after (%)</source>
        <translation>之后左侧占右侧 (%)</translation>
    </message>
    <message>
        <source>No affected side set: left and right side by side.</source>
        <translation>未设定患侧：左右并列显示。</translation>
    </message>
    <message>
        <source>Reference: the unaffected right side.</source>
        <translation>参照：未受累的右侧。</translation>
    </message>
    <message>
        <source>Reference: the unaffected left side.</source>
        <translation>参照：未受累的左侧。</translation>
    </message>
    <message>
        <source>No motion was measured and moved on both sides.</source>
        <translation>没有在两侧都测量到且有活动的动作。</translation>
    </message>
    <message>
        <source>Ranges of motion; motions that moved less than %1° on both sides in both sessions are left out.</source>
        <translation>活动范围；两次会话中两侧活动均小于 %1° 的动作未列出。</translation>
    </message>
    <message numerus="yes">
        <source>Compared by protocol step: %n movement(s), each over its own step in each session. Before: %1. After: %2.</source>
        <translation>
            <numerusform>按方案步骤比较：%n 个动作，每个动作取各次评估中其自身步骤的时段。之前：%1。之后：%2。</numerusform>
        </translation>
    </message>
    <message>
        <source>not performed</source>
        <translation>未执行</translation>
    </message>
    <message>
        <source>The other side could not be read: %1</source>
        <translation>无法读取另一侧：%1</translation>
    </message>
    <message>
        <source>By protocol step: each side over the step of its movement, or over the other side&apos;s step when the protocol does not ask for it.</source>
        <translation>按协议步骤：每一侧取其动作所在的步骤；协议未要求该侧时，取另一侧的步骤。</translation>
    </message>
    <message>
        <source>Whole sessions (not both recorded with a protocol).</source>
        <translation>整个会话（并非两个会话都按协议记录）。</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>步骤 %1：%2</translation>
    </message>
    <message>
        <source>Range of motion per protocol step, each session over its own step (°)</source>
        <translation>每个协议步骤的活动范围，各会话取其自身的步骤（°）</translation>
    </message>
    <message>
        <source>Range of motion per angle, whole sessions (°)</source>
        <translation>每个角度的活动范围，整个会话（°）</translation>
    </message>
    <message>
        <source>Range of motion of the angles that moved at least %1°, whole sessions (°)</source>
        <translation>活动至少 %1° 的角度的活动范围，整个会话（°）</translation>
    </message>
    <message>
        <source>%1, whole sessions (time from each session&apos;s start; not both recorded with a protocol)</source>
        <translation>%1，整个会话（自各会话开始计时；并非两个会话都按协议记录）</translation>
    </message>
    <message>
        <source>%1, its protocol step (time from the step&apos;s start); not performed before</source>
        <translation>%1，其协议步骤（自该步骤开始计时）；治疗前未执行</translation>
    </message>
    <message>
        <source>%1, its protocol step (time from the step&apos;s start); not performed after</source>
        <translation>%1，其协议步骤（自该步骤开始计时）；治疗后未执行</translation>
    </message>
    <message>
        <source>%1, protocol step %2 before and step %3 after (time from the step&apos;s start)</source>
        <translation>%1，治疗前协议步骤 %2、治疗后步骤 %3（自该步骤开始计时）</translation>
    </message>
    <message>
        <source>Compared over the whole sessions: the session after was recorded without a protocol, so the steps cannot be paired.</source>
        <translation>按整个会话比较：治疗后的会话未按协议记录，因此无法按步骤配对。</translation>
    </message>
    <message>
        <source>Compared over the whole sessions: the session before was recorded without a protocol, so the steps cannot be paired.</source>
        <translation>按整个会话比较：治疗前的会话未按协议记录，因此无法按步骤配对。</translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation>活动范围（°）</translation>
    </message>
    <message>
        <source>Reading the curves of %1...</source>
        <translation>正在读取%1的曲线…</translation>
    </message>
    <message>
        <source>Reading the trend of %1...</source>
        <translation>正在读取%1的趋势…</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ExportDialog</name>
    <message>
        <source>Joint angles (CSV)</source>
        <translation>关节角度（CSV）</translation>
    </message>
    <message>
        <source>Raw sensor recording (CSV, re-importable)</source>
        <translation>原始传感器记录（CSV，可重新导入）</translation>
    </message>
    <message>
        <source>Skeleton motion (BVH, for Blender)</source>
        <translation>骨骼运动（BVH，用于 Blender）</translation>
    </message>
    <message>
        <source>Joint centres and angles (C3D)</source>
        <translation>关节中心和角度（C3D）</translation>
    </message>
    <message>
        <source>OpenSense orientations (.sto)</source>
        <translation>OpenSense 姿态（.sto）</translation>
    </message>
    <message>
        <source>OpenSim joint angles (.mot)</source>
        <translation>OpenSim 关节角度（.mot）</translation>
    </message>
    <message>
        <source>One column per clinical angle, in degrees, as the angles command writes it.</source>
        <translation>每个临床角度一列，单位为度，与 angles 命令的输出相同。</translation>
    </message>
    <message>
        <source>Every sample of every node, with the calibration phases: import it again or process it elsewhere.</source>
        <translation>每个节点的每个采样，包括校准阶段：可重新导入，或在其他软件中处理。</translation>
    </message>
    <message>
        <source>The skeleton scaled to the patient&apos;s height, with the rotation of every joint per frame.</source>
        <translation>按患者身高缩放的骨骼，每帧包含每个关节的旋转。</translation>
    </message>
    <message>
        <source>Joint centres in millimetres and the clinical angles as angle points (POINT:ANGLES, degrees), for gait analysis software.</source>
        <translation>关节中心（毫米）以及作为角度点的临床角度（POINT:ANGLES，度），供步态分析软件使用。</translation>
    </message>
    <message>
        <source>One quaternion column per sensor (pelvis_imu, radius_r_imu, ...) for OpenSense&apos;s IMU inverse kinematics.</source>
        <translation>每个传感器一列四元数（pelvis_imu、radius_r_imu ……），用于 OpenSense 的 IMU 逆运动学。</translation>
    </message>
    <message>
        <source>The clinical angles under OpenSim coordinate names, in degrees.</source>
        <translation>以 OpenSim 坐标名称表示的临床角度，单位为度。</translation>
    </message>
    <message>
        <source>Export session %1</source>
        <translation>导出会话 %1</translation>
    </message>
    <message>
        <source>Pseudonymise (no name, no date of birth in the file)</source>
        <translation>假名化（文件中不含姓名和出生日期）</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>格式：</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>Export session to</source>
        <translation>导出会话到</translation>
    </message>
    <message>
        <source>Choose the file to write.</source>
        <translation>请选择要写入的文件。</translation>
    </message>
    <message>
        <source>The export failed: %1</source>
        <translation>导出失败：%1</translation>
    </message>
    <message>
        <source>Wrote %1 (%2 rows).</source>
        <translation>已写入 %1（%2 行）。</translation>
    </message>
    <message>
        <source>Session %1 exported to %2</source>
        <translation>会话 %1 已导出到 %2</translation>
    </message>
    <message>
        <source>Exporting... (a long session takes a while; the window stays usable)</source>
        <translation>正在导出……（较长的会话需要一些时间；窗口仍可继续使用）</translation>
    </message>
    <message>
        <source>Session:</source>
        <translation>疗程：</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ImportDialog</name>
    <message>
        <source>Import recording</source>
        <translation>导入记录</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>患者 %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>A raw recording CSV (rehabmotion-raw 1)</source>
        <translation>原始记录 CSV（rehabmotion-raw 1）</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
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
        <source>Imported recording</source>
        <translation>导入的记录</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>导入</translation>
    </message>
    <message>
        <source>Patient:</source>
        <translation>患者：</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>Kind:</source>
        <translation>类型：</translation>
    </message>
    <message>
        <source>Exercise:</source>
        <translation>练习：</translation>
    </message>
    <message>
        <source>Import a raw recording</source>
        <translation>导入原始记录</translation>
    </message>
    <message>
        <source>Raw recordings (*.csv);;All files (*)</source>
        <translation>原始记录 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Choose the raw recording to import.</source>
        <translation>请选择要导入的原始记录。</translation>
    </message>
    <message>
        <source>Nothing was stored. %1</source>
        <translation>未存储任何内容。%1</translation>
    </message>
    <message>
        <source>Stored as session %1: %2 samples, %3 angles.</source>
        <translation>已存储为会话 %1：%2 个采样，%3 个角度。</translation>
    </message>
    <message>
        <source>The file holds SIMULATED data; the session says so.</source>
        <translation>该文件包含模拟（SIMULATED）数据；会话中已注明。</translation>
    </message>
    <message>
        <source>Recording imported as session %1</source>
        <translation>记录已导入为会话 %1</translation>
    </message>
    <message>
        <source>Importing... (a long recording takes a while; the window stays usable)</source>
        <translation>正在导入……（较长的录制需要一些时间；窗口仍可继续使用）</translation>
    </message>
</context>
<context>
    <name>rehab::ui::KeyboardShortcutsDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>键盘快捷键</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>操作</translation>
    </message>
    <message>
        <source>Shortcut</source>
        <translation>快捷键</translation>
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
        <source>Samples of further unknown nodes are ignored. Assign the suit&apos;s nodes on the Sensors page.</source>
        <translation>更多未知节点的数据被忽略。请在“传感器”页面分配传感服的节点。</translation>
    </message>
    <message>
        <source>Unknown node %1 ignored. Assign it to a segment on the Sensors page to use it.</source>
        <translation>已忽略未知节点 %1。如需使用，请在“传感器”页面将其分配到一个身体节段。</translation>
    </message>
    <message>
        <source>Clinician: %1</source>
        <translation>治疗师：%1</translation>
    </message>
    <message>
        <source>Named in the audit log; taken from the environment variable REHAB_CLINICIAN</source>
        <translation>记录在审计日志中；取自环境变量 REHAB_CLINICIAN</translation>
    </message>
    <message>
        <source>Named in the audit log; change it in File &gt; Settings</source>
        <translation>记录在审计日志中；可在“文件 &gt; 设置”中更改</translation>
    </message>
    <message>
        <source>Named in the audit log; the login name, as no clinician is set in File &gt; Settings</source>
        <translation>记录在审计日志中；因“文件 &gt; 设置”中未设定治疗师，使用登录名</translation>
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
        <source>Database: %1</source>
        <translation>数据库：%1</translation>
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
        <source>&amp;Settings...</source>
        <translation>设置(&amp;S)...</translation>
    </message>
    <message>
        <source>Language, units, database, sampling rate, clinic and report details</source>
        <translation>语言、单位、数据库、采样率、诊所和报告信息</translation>
    </message>
    <message>
        <source>Close RehabMotion</source>
        <translation>关闭 RehabMotion</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>键盘快捷键(&amp;K)</translation>
    </message>
    <message>
        <source>List the keyboard shortcuts</source>
        <translation>列出键盘快捷键</translation>
    </message>
    <message>
        <source>Version, licences and the method</source>
        <translation>版本、许可证和方法</translation>
    </message>
    <message>
        <source>Export session &amp;data...</source>
        <translation>导出会话数据(&amp;D)...</translation>
    </message>
    <message>
        <source>Write the selected session as CSV, raw CSV, BVH, C3D or OpenSim files</source>
        <translation>将所选会话写为 CSV、原始 CSV、BVH、C3D 或 OpenSim 文件</translation>
    </message>
    <message>
        <source>Choose a session on the Patients page first.</source>
        <translation>请先在“患者”页面选择一个会话。</translation>
    </message>
    <message>
        <source>&amp;Import recording...</source>
        <translation>导入记录(&amp;I)...</translation>
    </message>
    <message>
        <source>Import a raw recording CSV as a new session of the patient</source>
        <translation>将原始记录 CSV 导入为该患者的新会话</translation>
    </message>
    <message>
        <source>Choose or create a patient first.</source>
        <translation>请先选择或创建一位患者。</translation>
    </message>
    <message>
        <source>Export &amp;report...</source>
        <translation>导出报告(&amp;R)...</translation>
    </message>
    <message>
        <source>Preview and save the PDF report of the selected session, or of the comparison shown</source>
        <translation>预览并保存所选疗程或当前对比的 PDF 报告</translation>
    </message>
    <message>
        <source>Find, create and edit patients and see their sessions</source>
        <translation>查找、新建和编辑患者，查看其测量记录</translation>
    </message>
    <message>
        <source>Assign the sensor nodes to body segments</source>
        <translation>将传感器节点分配到身体部位</translation>
    </message>
    <message>
        <source>Calibrate, watch and record the patient moving</source>
        <translation>校准、观察并记录患者的运动</translation>
    </message>
    <message>
        <source>Play a recorded session back</source>
        <translation>回放已记录的测量</translation>
    </message>
    <message>
        <source>Compare two sessions of the patient</source>
        <translation>比较患者的两次测量</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>患者</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Capture</source>
        <translation>采集</translation>
    </message>
    <message>
        <source>Replay</source>
        <translation>回放</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>对比</translation>
    </message>
    <message>
        <source>Source: %1 (simulated)</source>
        <translation>数据源：%1（模拟）</translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation>数据源：%1</translation>
    </message>
    <message>
        <source>Where the sensor samples come from</source>
        <translation>传感器数据的来源</translation>
    </message>
    <message>
        <source>Where patients and sessions are stored; change it in File &gt; Settings</source>
        <translation>患者和测量记录的存储位置；可在“文件 &gt; 设置”中更改</translation>
    </message>
    <message>
        <source>Whether a session is being recorded</source>
        <translation>是否正在记录测量</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>未在记录</translation>
    </message>
    <message>
        <source>Recording paused</source>
        <translation>录制已暂停</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>录制中</translation>
    </message>
    <message>
        <source>Settings saved. Restart RehabMotion for the new language, database or sampling rate to take effect.</source>
        <translation>设置已保存。请重新启动 RehabMotion，使新的语言、数据库或采样率生效。</translation>
    </message>
    <message>
        <source>Settings saved.</source>
        <translation>设置已保存。</translation>
    </message>
    <message>
        <source>Select a session, or show a comparison, to report on.</source>
        <translation>请选择一个疗程或显示一个对比，以生成报告。</translation>
    </message>
    <message>
        <source>%1: session of %2</source>
        <translation>%1：%2 的会话</translation>
    </message>
    <message>
        <source>Recovered recordings</source>
        <translation>已恢复的录制</translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s) ended unexpectedly last time. What was stored is kept: the session is marked as interrupted, with its ranges computed from the stored samples.</source>
        <translation>
            <numerusform>上次有 %n 个录制意外结束。已存储的数据均被保留：会话标记为已中断，其活动范围根据存储的样本计算。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n interrupted recording(s) recovered.</source>
        <translation>
            <numerusform>已恢复 %n 个中断的录制。</numerusform>
        </translation>
    </message>
    <message>
        <source>Recording in progress</source>
        <translation>正在录制</translation>
    </message>
    <message>
        <source>A recording is running. Stop it and save the session before closing RehabMotion?</source>
        <translation>正在录制。关闭 RehabMotion 之前停止录制并保存会话？</translation>
    </message>
    <message>
        <source>Stop and save</source>
        <translation>停止并保存</translation>
    </message>
    <message>
        <source>Keep recording</source>
        <translation>继续录制</translation>
    </message>
    <message>
        <source>&amp;Messages...</source>
        <translation>消息(&amp;M)...</translation>
    </message>
    <message>
        <source>The status bar&apos;s messages of this run, to read again one that was cut or went by</source>
        <translation>本次运行中状态栏的消息，可重新阅读被截断或一闪而过的消息</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>消息</translation>
    </message>
    <message>
        <source>Before: session %1</source>
        <translation>治疗前：疗程 %1</translation>
    </message>
    <message>
        <source>After: session %1</source>
        <translation>治疗后：疗程 %1</translation>
    </message>
</context>
<context>
    <name>rehab::ui::MessageLogDialog</name>
    <message>
        <source>Messages</source>
        <translation>消息</translation>
    </message>
    <message>
        <source>The status bar&apos;s messages since the program started, newest first (the last %1).</source>
        <translation>程序启动以来状态栏的消息，最新的在前（最近 %1 条）。</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>消息</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>清空</translation>
    </message>
    <message>
        <source>Forget the messages listed (they are not stored anywhere)</source>
        <translation>清除列出的消息（它们不会保存在任何地方）</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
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
    <message>
        <source>Signal</source>
        <translation>信号</translation>
    </message>
    <message>
        <source>not assigned</source>
        <translation>未分配</translation>
    </message>
    <message>
        <source>%1 dBm</source>
        <translation>%1 dBm</translation>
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
    <message>
        <source>Clinic ID is required.</source>
        <translation>必须填写诊所编号。</translation>
    </message>
    <message>
        <source>Name is required.</source>
        <translation>必须填写姓名。</translation>
    </message>
    <message>
        <source>Date of birth cannot be in the future.</source>
        <translation>出生日期不能晚于今天。</translation>
    </message>
    <message>
        <source>Date of birth cannot be before 1900.</source>
        <translation>出生日期不能早于 1900 年。</translation>
    </message>
    <message>
        <source>Height must be between 0.5 and 2.5 m.</source>
        <translation>身高必须在 0.5 至 2.5 米之间。</translation>
    </message>
    <message>
        <source>Weight must be between 2 and 400 kg.</source>
        <translation>体重必须在 2 至 400 千克之间。</translation>
    </message>
    <message>
        <source>Sex is not one of the known values.</source>
        <translation>性别不是已知的取值之一。</translation>
    </message>
    <message>
        <source>Affected side is not one of the known values.</source>
        <translation>患侧不是已知的取值之一。</translation>
    </message>
    <message>
        <source>The clinic&apos;s own identifier of the patient; must be unique.</source>
        <translation>诊所为该患者分配的编号，必须唯一。</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>Female</source>
        <translation>女</translation>
    </message>
    <message>
        <source>Male</source>
        <translation>男</translation>
    </message>
    <message>
        <source>Diverse</source>
        <translation>其他</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> 千克</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>未记录</translation>
    </message>
    <message>
        <source>Leave at &quot;not recorded&quot; when the weight is unknown.</source>
        <translation>体重未知时请保持“未记录”。</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左侧</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右侧</translation>
    </message>
    <message>
        <source>Both</source>
        <translation>双侧</translation>
    </message>
    <message>
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Sex</source>
        <translation>性别</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>体重</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>患侧</translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation>诊断</translation>
    </message>
    <message>
        <source>Edit patient %1</source>
        <translation>编辑患者 %1</translation>
    </message>
    <message>
        <source>Another patient already has the clinic ID %1.</source>
        <translation>已有其他患者使用诊所编号 %1。</translation>
    </message>
    <message>
        <source>Please correct the fields marked in red.</source>
        <translation>请更正红色标出的字段。</translation>
    </message>
    <message>
        <source>The patient was not saved: %1</source>
        <translation>患者未保存：%1</translation>
    </message>
    <message>
        <source> in</source>
        <translation> 英寸</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> 厘米</translation>
    </message>
    <message>
        <source> ft</source>
        <translation> 英尺</translation>
    </message>
    <message>
        <source>Height must be between 1 ft 8 in and 8 ft 2 in.</source>
        <translation>身高必须在 1 英尺 8 英寸到 8 英尺 2 英寸之间。</translation>
    </message>
    <message>
        <source>Height is in centimetres and must be between 50 and 250 cm: for %1 m, type %2.</source>
        <translation>身高以厘米为单位，必须在 50 到 250 厘米之间：%1 米请输入 %2。</translation>
    </message>
    <message>
        <source>Height must be between 50 and 250 cm.</source>
        <translation>身高必须在 50 到 250 厘米之间。</translation>
    </message>
    <message>
        <source>The date of birth %1 is in the future (today is %2).</source>
        <translation>出生日期 %1 在未来（今天是 %2）。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::PatientsPage</name>
    <message>
        <source>female</source>
        <translation>女</translation>
    </message>
    <message>
        <source>male</source>
        <translation>男</translation>
    </message>
    <message>
        <source>diverse</source>
        <translation>其他</translation>
    </message>
    <message>
        <source>sex not recorded</source>
        <translation>性别未记录</translation>
    </message>
    <message>
        <source>affected side: left</source>
        <translation>患侧：左侧</translation>
    </message>
    <message>
        <source>affected side: right</source>
        <translation>患侧：右侧</translation>
    </message>
    <message>
        <source>affected side: both</source>
        <translation>患侧：双侧</translation>
    </message>
    <message>
        <source>no affected side</source>
        <translation>无患侧</translation>
    </message>
    <message>
        <source>affected side not recorded</source>
        <translation>患侧未记录</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>录制中</translation>
    </message>
    <message>
        <source>Interrupted</source>
        <translation>已中断</translation>
    </message>
    <message>
        <source>Complete</source>
        <translation>完整</translation>
    </message>
    <message>
        <source>%1 %2–%3°</source>
        <translation>%1 %2–%3°</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>患者</translation>
    </message>
    <message>
        <source>&amp;New...</source>
        <translation>新建(&amp;N)...</translation>
    </message>
    <message>
        <source>Create a patient record</source>
        <translation>创建患者档案</translation>
    </message>
    <message>
        <source>&amp;Edit...</source>
        <translation>编辑(&amp;E)...</translation>
    </message>
    <message>
        <source>Change the selected patient&apos;s record</source>
        <translation>修改所选患者的档案</translation>
    </message>
    <message>
        <source>&amp;Delete...</source>
        <translation>删除(&amp;D)...</translation>
    </message>
    <message>
        <source>Delete the selected patient with all of their sessions and recordings</source>
        <translation>删除所选患者及其全部评估和录制数据</translation>
    </message>
    <message>
        <source>Sessions (double-click to replay; select two to compare)</source>
        <translation>评估记录（双击回放；选择两次进行对比）</translation>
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
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>&amp;Replay</source>
        <translation>回放(&amp;R)</translation>
    </message>
    <message>
        <source>Play the selected session back on the Replay page</source>
        <translation>在“回放”页面回放所选评估</translation>
    </message>
    <message>
        <source>&amp;Compare</source>
        <translation>对比(&amp;C)</translation>
    </message>
    <message>
        <source>Compare the two selected sessions: the older one is &quot;before&quot;</source>
        <translation>对比所选的两次评估：较早的一次为“治疗前”</translation>
    </message>
    <message>
        <source>The patient list could not be read: %1</source>
        <translation>无法读取患者列表：%1</translation>
    </message>
    <message>
        <source>No patient matches &quot;%1&quot;.</source>
        <translation>没有与“%1”匹配的患者。</translation>
    </message>
    <message>
        <source>No patients yet: create one with &quot;New...&quot;.</source>
        <translation>尚无患者：请用“新建...”创建。</translation>
    </message>
    <message>
        <source>Choose a patient in the list.</source>
        <translation>请在列表中选择一位患者。</translation>
    </message>
    <message>
        <source>%1 (clinic ID %2)</source>
        <translation>%1（诊所编号 %2）</translation>
    </message>
    <message>
        <source>born %1</source>
        <translation>出生于 %1</translation>
    </message>
    <message>
        <source>date of birth not recorded</source>
        <translation>出生日期未记录</translation>
    </message>
    <message>
        <source>weight %1 kg</source>
        <translation>体重 %1 千克</translation>
    </message>
    <message>
        <source>weight not recorded</source>
        <translation>体重未记录</translation>
    </message>
    <message>
        <source>Diagnosis: %1</source>
        <translation>诊断：%1</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>备注：%1</translation>
    </message>
    <message>
        <source>The sessions could not be read: %1</source>
        <translation>无法读取评估记录：%1</translation>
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
        <source>Session %1 (%2). Double-click to replay it.</source>
        <translation>评估 %1（%2）。双击即可回放。</translation>
    </message>
    <message>
        <source>A patient cannot be deleted while recording.</source>
        <translation>录制期间不能删除患者。</translation>
    </message>
    <message>
        <source>Patient %1 saved.</source>
        <translation>患者 %1 已保存。</translation>
    </message>
    <message>
        <source>The patient could not be read: %1</source>
        <translation>无法读取患者：%1</translation>
    </message>
    <message>
        <source>Stop the recording before deleting a patient.</source>
        <translation>删除患者前请先停止录制。</translation>
    </message>
    <message>
        <source>Delete %1 (clinic ID %2) permanently?</source>
        <translation>永久删除 %1（诊所编号 %2）？</translation>
    </message>
    <message>
        <source>This deletes %1 sessions with %2 raw samples in %3 recorded chunks, %4 angle chunks and %5 markers. It cannot be undone.</source>
        <translation>将删除 %1 次评估，包括 %3 个录制数据块中的 %2 个原始样本、%4 个角度数据块和 %5 个标记。此操作无法撤销。</translation>
    </message>
    <message>
        <source>The audit log records the deletion with the time, your name (%1) and the patient&apos;s internal number %2 only, not the clinic ID. Nothing else of the patient is kept: the database file, its log and its backups are wiped of them.</source>
        <translation>审计日志仅记录此次删除的时间、您的姓名（%1）和该患者的内部编号 %2，不记录诊所编号。不保留该患者的其他任何信息：数据库文件、其日志和备份均会清除相关数据。</translation>
    </message>
    <message>
        <source>Delete patient</source>
        <translation>删除患者</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <source>The patient was not deleted: %1</source>
        <translation>患者未删除：%1</translation>
    </message>
    <message>
        <source> Audit entry: %1 by %2.</source>
        <translation> 审计记录：%1，操作人 %2。</translation>
    </message>
    <message>
        <source>Patient %1 deleted.</source>
        <translation>患者 %1 已删除。</translation>
    </message>
    <message>
        <source>Select one session to replay.</source>
        <translation>请选择一次评估进行回放。</translation>
    </message>
    <message>
        <source>Select two sessions to compare (Ctrl+click).</source>
        <translation>请选择两次评估进行对比（Ctrl+单击）。</translation>
    </message>
    <message>
        <source>height %1 ft %2 in</source>
        <translation>身高 %1 英尺 %2 英寸</translation>
    </message>
    <message>
        <source>height %1 cm</source>
        <translation>身高 %1 厘米</translation>
    </message>
    <message>
        <source>Correct session...</source>
        <translation>更正会话...</translation>
    </message>
    <message>
        <source>Correct the selected session&apos;s kind, exercise and notes (the measurement stays)</source>
        <translation>更正所选会话的类型、练习和备注（测量数据保持不变）</translation>
    </message>
    <message>
        <source>Delete session...</source>
        <translation>删除会话...</translation>
    </message>
    <message>
        <source>Delete the selected session with its recording (recorded in the audit log)</source>
        <translation>删除所选会话及其录制数据（记录在审计日志中）</translation>
    </message>
    <message>
        <source>The session was not changed: %1</source>
        <translation>会话未更改：%1</translation>
    </message>
    <message>
        <source>Session corrected (recorded in the audit log).</source>
        <translation>会话已更正（已记录在审计日志中）。</translation>
    </message>
    <message>
        <source>Stop the recording before deleting a session.</source>
        <translation>删除会话前请先停止录制。</translation>
    </message>
    <message>
        <source>Delete session</source>
        <translation>删除会话</translation>
    </message>
    <message>
        <source>Delete the %1 session of %2 permanently?</source>
        <translation>永久删除 %2 的“%1”会话？</translation>
    </message>
    <message>
        <source>Its recording, markers and ranges go with it; this cannot be undone. The audit log records the deletion with the time and your name (%1).</source>
        <translation>其录制数据、标记和活动范围将一并删除，且无法撤销。审计日志会记录删除时间和您的姓名（%1）。</translation>
    </message>
    <message>
        <source>The session was not deleted: %1</source>
        <translation>会话未删除：%1</translation>
    </message>
    <message>
        <source>Session of %1 deleted (recorded in the audit log).</source>
        <translation>%1 的会话已删除（已记录在审计日志中）。</translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation>搜索患者</translation>
    </message>
    <message>
        <source>Type any words (clinic ID, name, diagnosis, notes); the list shows the patients matching all of them.</source>
        <translation>输入任意词语（诊所编号、姓名、诊断、备注）；列表显示与所有词语都匹配的患者。</translation>
    </message>
    <message>
        <source>Unknown status</source>
        <translation>未知状态</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ProtocolPanel</name>
    <message>
        <source>Upper limb, right</source>
        <translation>上肢，右侧</translation>
    </message>
    <message>
        <source>Upper limb, left</source>
        <translation>上肢，左侧</translation>
    </message>
    <message>
        <source>Lower limb, right</source>
        <translation>下肢，右侧</translation>
    </message>
    <message>
        <source>Lower limb, left</source>
        <translation>下肢，左侧</translation>
    </message>
    <message>
        <source>raise the straight arm forwards and up as far as you can, then lower it</source>
        <translation>将伸直的手臂尽量向前上方抬起，然后放下</translation>
    </message>
    <message>
        <source>raise the straight arm sideways and up as far as you can, then lower it</source>
        <translation>将伸直的手臂尽量向侧上方抬起，然后放下</translation>
    </message>
    <message>
        <source>bend and straighten the elbow as far as you can</source>
        <translation>尽量弯曲并伸直肘关节</translation>
    </message>
    <message>
        <source>squat down as far as is comfortable and stand up again</source>
        <translation>在舒适范围内尽量下蹲，然后站起</translation>
    </message>
    <message>
        <source>standing, bend the knee to bring the heel towards the buttock, then straighten it</source>
        <translation>站立，屈膝使脚跟靠近臀部，然后伸直</translation>
    </message>
    <message>
        <source>move the joint through its whole range</source>
        <translation>使关节活动到其全部范围</translation>
    </message>
    <message>
        <source>No protocol: the recording asks for no particular movement.</source>
        <translation>无方案：本次录制不要求特定动作。</translation>
    </message>
    <message numerus="yes">
        <source>All %n step(s) done: Stop saves the session.</source>
        <translation>
            <numerusform>全部 %n 个步骤已完成：点击“停止”保存本次评估。</numerusform>
        </translation>
    </message>
    <message>
        <source>Step %1 of %2: %3 — %4</source>
        <translation>第 %1 步，共 %2 步：%3 — %4</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>方案：</translation>
    </message>
    <message>
        <source>Preset...</source>
        <translation>预设...</translation>
    </message>
    <message>
        <source>Start from a ready-made list of movements, then tick, untick and reorder</source>
        <translation>从现成的动作列表开始，然后勾选、取消勾选并调整顺序</translation>
    </message>
    <message>
        <source>The movements the recording asks for, in this order (ticked ones only). Two sessions recorded with the same protocol are compared movement by movement.</source>
        <translation>录制时按此顺序要求的动作（仅限已勾选的）。以相同方案录制的两次评估将逐个动作进行比较。</translation>
    </message>
    <message>
        <source>Move the selected movement up</source>
        <translation>将所选动作上移</translation>
    </message>
    <message>
        <source>Move the selected movement down</source>
        <translation>将所选动作下移</translation>
    </message>
    <message>
        <source>Previous step</source>
        <translation>上一步</translation>
    </message>
    <message>
        <source>Go back and perform the previous movement again</source>
        <translation>返回并重新执行上一个动作</translation>
    </message>
    <message>
        <source>Next step</source>
        <translation>下一步</translation>
    </message>
    <message>
        <source>This movement is done: ask for the next one</source>
        <translation>此动作已完成：要求下一个动作</translation>
    </message>
    <message>
        <source>Record will ask for, in this order: %1.</source>
        <translation>“录制”将按此顺序要求：%1。</translation>
    </message>
    <message>
        <source>Edit</source>
        <translation>编辑</translation>
    </message>
    <message>
        <source>Tick, untick and reorder the movements of the protocol</source>
        <translation>勾选、取消勾选并调整方案中动作的顺序</translation>
    </message>
</context>
<context>
    <name>rehab::ui::RangeBars</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1: no published normal range</source>
        <translation>%1：无已发表的正常范围</translation>
    </message>
    <message>
        <source>%1: patient&apos;s target range %2 to %3</source>
        <translation>%1：患者目标范围 %2 至 %3</translation>
    </message>
    <message>
        <source>%1: normal range %2 to %3 (AAOS)</source>
        <translation>%1：正常范围 %2 至 %3（AAOS）</translation>
    </message>
    <message>
        <source>not measured</source>
        <translation>未测量</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ReplayPage</name>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>Play the chosen session back through the pipeline</source>
        <translation>通过处理流程回放所选会话</translation>
    </message>
    <message>
        <source>The sessions of the current patient, newest first</source>
        <translation>当前患者的会话，最新的在前</translation>
    </message>
    <message>
        <source>SIMULATED DATA</source>
        <translation>模拟数据</translation>
    </message>
    <message>
        <source>This session was recorded from the simulated sensor suit, not from a patient</source>
        <translation>此会话由模拟传感器套装录制，并非来自患者</translation>
    </message>
    <message>
        <source>Angles shown</source>
        <translation>显示的角度</translation>
    </message>
    <message>
        <source>Markers (click to jump)</source>
        <translation>标记（点击跳转）</translation>
    </message>
    <message>
        <source>Markers set while recording; click one to go to its time</source>
        <translation>录制时设置的标记；点击可跳转到该时间</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <source>Play or pause the replay (Space)</source>
        <translation>播放或暂停回放（空格键）</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Replay speed relative to the recorded pace</source>
        <translation>相对于录制速度的回放速度</translation>
    </message>
    <message>
        <source>%1x</source>
        <translation>%1 倍</translation>
    </message>
    <message>
        <source>Drag to move through the session</source>
        <translation>拖动以在会话中移动</translation>
    </message>
    <message>
        <source>Choose a session of the current patient and press Open.</source>
        <translation>选择当前患者的一个会话，然后按&quot;打开&quot;。</translation>
    </message>
    <message>
        <source>%1, %2 s%3</source>
        <translation>%1，%2 秒%3</translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation>（模拟）</translation>
    </message>
    <message>
        <source>Computing session %1 ...</source>
        <translation>正在计算会话 %1 ...</translation>
    </message>
    <message>
        <source>Session %1 could not be replayed.</source>
        <translation>会话 %1 无法回放。</translation>
    </message>
    <message>
        <source>Session %1: %2 s, %3 nodes, subject %4 m</source>
        <translation>会话 %1：%2 秒，%3 个节点，受试者身高 %4 米</translation>
    </message>
    <message>
        <source>Recording paused</source>
        <translation>录制已暂停</translation>
    </message>
    <message>
        <source>Recording resumed</source>
        <translation>录制已继续</translation>
    </message>
    <message>
        <source>%1  %2</source>
        <translation>%1  %2</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Protocol steps (click to jump)</source>
        <translation>协议步骤（点击跳转）</translation>
    </message>
    <message>
        <source>The recording protocol&apos;s steps and when each was performed; click one to go to its start</source>
        <translation>记录协议的步骤及各步骤的执行时间；点击某一步骤可跳到其开始处</translation>
    </message>
    <message>
        <source>Step %1: %2</source>
        <translation>步骤 %1：%2</translation>
    </message>
    <message>
        <source>%1: not performed</source>
        <translation>%1：未执行</translation>
    </message>
    <message>
        <source>%1  %2 to %3</source>
        <translation>%1  %2 至 %3</translation>
    </message>
    <message>
        <source>Between protocol steps</source>
        <translation>协议步骤之间</translation>
    </message>
    <message>
        <source>Step %1 of %2: %3</source>
        <translation>步骤 %1/%2：%3</translation>
    </message>
</context>
<context>
    <name>rehab::ui::ReportDialog</name>
    <message>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <source>Letter</source>
        <translation>Letter（美国信纸）</translation>
    </message>
    <message>
        <source>The report could not be made: %1</source>
        <translation>无法生成报告：%1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
    <message>
        <source>There is no report to save.</source>
        <translation>没有可保存的报告。</translation>
    </message>
    <message>
        <source>Report saved to %1</source>
        <translation>报告已保存到 %1</translation>
    </message>
    <message>
        <source>Save report as PDF</source>
        <translation>将报告另存为 PDF</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF 文档 (*.pdf)</translation>
    </message>
    <message>
        <source>Report: comparison of sessions %1 and %2</source>
        <translation>报告：疗程 %1 与 %2 的对比</translation>
    </message>
    <message>
        <source>Report: session %1</source>
        <translation>报告：疗程 %1</translation>
    </message>
    <message>
        <source>&amp;Pseudonymise (no name, date of birth or notes)</source>
        <translation>匿名化(&amp;P)（不含姓名、出生日期和备注）</translation>
    </message>
    <message>
        <source>P&amp;aper:</source>
        <translation>纸张(&amp;A)：</translation>
    </message>
    <message>
        <source>&amp;Save as PDF...</source>
        <translation>另存为 PDF(&amp;S)...</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>关闭(&amp;C)</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SensorSetupPage</name>
    <message>
        <source>Full body (15 nodes)</source>
        <translation>全身（15 个节点）</translation>
    </message>
    <message>
        <source>Right arm</source>
        <translation>右臂</translation>
    </message>
    <message>
        <source>Left leg</source>
        <translation>左腿</translation>
    </message>
    <message>
        <source>Both legs</source>
        <translation>双腿</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>预设：</translation>
    </message>
    <message>
        <source>Use preset</source>
        <translation>使用预设</translation>
    </message>
    <message>
        <source>Assign the nodes to the preset&apos;s segments (then Apply setup).</source>
        <translation>将节点分配到预设的身体部位（然后应用设置）。</translation>
    </message>
    <message>
        <source>Identify</source>
        <translation>识别</translation>
    </message>
    <message>
        <source>Make the selected node blink so that you can find it.</source>
        <translation>让选中的节点闪烁，以便找到它。</translation>
    </message>
    <message>
        <source>Apply setup</source>
        <translation>应用设置</translation>
    </message>
    <message>
        <source>Use this setup for the live view and remember it for the current patient.</source>
        <translation>在实时视图中使用此设置，并为当前患者保存。</translation>
    </message>
    <message>
        <source>Calibrate...</source>
        <translation>校准……</translation>
    </message>
    <message>
        <source>Magnetometer and posture calibration, step by step.</source>
        <translation>逐步进行磁力计和姿势校准。</translation>
    </message>
    <message>
        <source>Select a node in the list, then click the segment it is strapped to. Grey segments have no node.</source>
        <translation>在列表中选择一个节点，然后点击它所绑定的身体部位。灰色部位没有节点。</translation>
    </message>
    <message>
        <source>Not assigned</source>
        <translation>未分配</translation>
    </message>
    <message>
        <source> (simulated suit)</source>
        <translation>（模拟套装）</translation>
    </message>
    <message numerus="yes">
        <source>%n node(s) in use%1.</source>
        <translation>
            <numerusform>正在使用 %n 个节点%1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n node(s) assigned, not applied yet: press Apply setup.</source>
        <translation>
            <numerusform>已分配 %n 个节点，尚未应用：请按“应用设置”。</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a node in the list first, then click its segment.</source>
        <translation>请先在列表中选择一个节点，再点击它的身体部位。</translation>
    </message>
    <message>
        <source>The sensor setup cannot change while recording; stop the recording first.</source>
        <translation>录制期间不能更改传感器设置；请先停止录制。</translation>
    </message>
    <message>
        <source>The setup is in use but could not be remembered for the patient: %1</source>
        <translation>设置已在使用，但无法为该患者保存：%1</translation>
    </message>
    <message numerus="yes">
        <source>Sensor setup applied: %n node(s).</source>
        <translation>
            <numerusform>传感器设置已应用：%n 个节点。</numerusform>
        </translation>
    </message>
    <message>
        <source>The patient&apos;s sensor setup could not be read: %1</source>
        <translation>无法读取该患者的传感器设置：%1</translation>
    </message>
    <message>
        <source>None of the nodes remembered for this patient is here.</source>
        <translation>为该患者记住的节点都不在此处。</translation>
    </message>
    <message>
        <source>Select the node to identify in the list.</source>
        <translation>请在列表中选择要识别的节点。</translation>
    </message>
    <message>
        <source>%1 is blinking for %2 s (simulated).</source>
        <translation>%1 正在闪烁 %2 秒（模拟）。</translation>
    </message>
    <message>
        <source>%1 is blinking for %2 s.</source>
        <translation>%1 正在闪烁 %2 秒。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SessionDetailsDialog</name>
    <message>
        <source>Correct session of %1</source>
        <translation>更正 %1 的会话</translation>
    </message>
    <message>
        <source>Session kind</source>
        <translation>会话类型</translation>
    </message>
    <message>
        <source>Exercise</source>
        <translation>练习</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SettingsDialog</name>
    <message>
        <source>Encryption (sslmode):</source>
        <translation>加密（sslmode）：</translation>
    </message>
    <message>
        <source>Default (prefer)</source>
        <translation>默认（prefer）</translation>
    </message>
    <message>
        <source>Over a clinic&apos;s network choose verify-full: the connection is encrypted and the server must prove it is the one named above.</source>
        <translation>在诊所网络中请选择 verify-full：连接会被加密，且服务器必须证明它就是上面所填的服务器。</translation>
    </message>
    <message>
        <source>CA certificate:</source>
        <translation>CA 证书：</translation>
    </message>
    <message>
        <source>The certificate of the authority that signed the server&apos;s certificate (empty: ~/.postgresql/root.crt).</source>
        <translation>为服务器证书签名的证书颁发机构的证书（留空：~/.postgresql/root.crt）。</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>Database</source>
        <translation>数据库</translation>
    </message>
    <message>
        <source>Clinic and reports</source>
        <translation>诊所与报告</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <source>The language of the program. It changes when you restart RehabMotion.</source>
        <translation>程序的语言。重新启动 RehabMotion 后生效。</translation>
    </message>
    <message>
        <source>&amp;Angles in:</source>
        <translation>角度单位(&amp;A)：</translation>
    </message>
    <message>
        <source>Degrees</source>
        <translation>度</translation>
    </message>
    <message>
        <source>Radians (research)</source>
        <translation>弧度（科研）</translation>
    </message>
    <message>
        <source>&amp;Height in:</source>
        <translation>身高单位(&amp;H)：</translation>
    </message>
    <message>
        <source>Centimetres</source>
        <translation>厘米</translation>
    </message>
    <message>
        <source>Feet and inches</source>
        <translation>英尺和英寸</translation>
    </message>
    <message>
        <source>Default &amp;sampling rate:</source>
        <translation>默认采样率(&amp;S)：</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>How often each sensor node measures. The simulated suit and the Bluetooth nodes use it from the next start.</source>
        <translation>每个传感器节点的测量频率。模拟套装和蓝牙节点在下次启动时使用。</translation>
    </message>
    <message>
        <source>A database &amp;file on this computer (SQLite)</source>
        <translation>本机上的数据库文件(&amp;F)（SQLite）</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>&amp;Browse...</source>
        <translation>浏览(&amp;B)...</translation>
    </message>
    <message>
        <source>The clinic&apos;s database &amp;server (PostgreSQL)</source>
        <translation>诊所的数据库服务器(&amp;S)（PostgreSQL）</translation>
    </message>
    <message>
        <source>Host:</source>
        <translation>主机：</translation>
    </message>
    <message>
        <source>The server&apos;s name or address, or the folder of its Unix socket.</source>
        <translation>服务器的名称或地址，或其 Unix 套接字所在的文件夹。</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>端口：</translation>
    </message>
    <message>
        <source>Database:</source>
        <translation>数据库：</translation>
    </message>
    <message>
        <source>User:</source>
        <translation>用户：</translation>
    </message>
    <message>
        <source>RehabMotion never stores a password. The server&apos;s password is read from ~/.pgpass (or the file named by PGPASSFILE); ask your administrator to set it up.</source>
        <translation>RehabMotion 从不保存密码。服务器密码从 ~/.pgpass（或 PGPASSFILE 指定的文件）读取；请让管理员为您设置。</translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation>测试连接(&amp;T)</translation>
    </message>
    <message>
        <source>Opens the database once to check that it can be used.</source>
        <translation>打开一次数据库，检查它是否可用。</translation>
    </message>
    <message>
        <source>Clinic &amp;name:</source>
        <translation>诊所名称(&amp;N)：</translation>
    </message>
    <message>
        <source>Clinic &amp;logo:</source>
        <translation>诊所标志(&amp;L)：</translation>
    </message>
    <message>
        <source>An image file (PNG, JPEG or SVG) printed at the top of reports.</source>
        <translation>打印在报告顶部的图像文件（PNG、JPEG 或 SVG）。</translation>
    </message>
    <message>
        <source>B&amp;rowse...</source>
        <translation>浏览(&amp;R)...</translation>
    </message>
    <message>
        <source>&amp;Clinician:</source>
        <translation>治疗师(&amp;C)：</translation>
    </message>
    <message>
        <source>Your name, printed on reports and written in the audit log.</source>
        <translation>您的姓名，打印在报告上并写入审计日志。</translation>
    </message>
    <message>
        <source>Report &amp;paper size:</source>
        <translation>报告纸张大小(&amp;P)：</translation>
    </message>
    <message>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <source>Letter</source>
        <translation>Letter（美国信纸）</translation>
    </message>
    <message>
        <source>&amp;Pseudonymise exports by default (replace the patient&apos;s name)</source>
        <translation>导出时默认使用化名(&amp;P)（替换患者姓名）</translation>
    </message>
    <message>
        <source>The language, the database and the sampling rate change when you restart RehabMotion.</source>
        <translation>语言、数据库和采样率在重新启动 RehabMotion 后更改。</translation>
    </message>
    <message>
        <source>Database file</source>
        <translation>数据库文件</translation>
    </message>
    <message>
        <source>RehabMotion databases (*.sqlite);;All files (*)</source>
        <translation>RehabMotion 数据库 (*.sqlite);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Clinic logo</source>
        <translation>诊所标志</translation>
    </message>
    <message>
        <source>Images (*.png *.jpg *.jpeg *.svg)</source>
        <translation>图像 (*.png *.jpg *.jpeg *.svg)</translation>
    </message>
    <message>
        <source>Choose the database file.</source>
        <translation>请选择数据库文件。</translation>
    </message>
    <message>
        <source>Enter the server&apos;s host and the name of the database on it.</source>
        <translation>请输入服务器主机及其上的数据库名称。</translation>
    </message>
    <message>
        <source>This database cannot be used: %1 Nothing was changed; correct the location or choose another one.</source>
        <translation>无法使用此数据库：%1 未做任何更改；请更正位置或选择其他数据库。</translation>
    </message>
    <message>
        <source>The database can be used: %1</source>
        <translation>此数据库可以使用：%1</translation>
    </message>
    <message>
        <source>The logo %1 is not an image that can be read. Choose a PNG, JPEG or SVG file, or leave the field empty.</source>
        <translation>标志 %1 不是可读取的图像。请选择 PNG、JPEG 或 SVG 文件，或将此栏留空。</translation>
    </message>
    <message>
        <source>The unit of the live angle readout on the Capture page; curves, tables and reports stay in degrees, as Table 1 gives them.</source>
        <translation>“采集”页面实时角度读数的单位；曲线、表格和报告仍使用度，与表 1 一致。</translation>
    </message>
    <message>
        <source>How a patient&apos;s height is shown on the Patients page; it is entered in centimetres.</source>
        <translation>“患者”页面上患者身高的显示方式；身高以厘米输入。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::SkeletonView</name>
    <message>
        <source>Front</source>
        <translation>正面</translation>
    </message>
    <message>
        <source>View the subject from the front: abduction and lateral bending read true</source>
        <translation>从正面观察受试者：外展和侧屈显示真实角度</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>侧面</translation>
    </message>
    <message>
        <source>View the subject from their right: flexion and extension read true</source>
        <translation>从受试者右侧观察：屈曲和伸展显示真实角度</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>顶部</translation>
    </message>
    <message>
        <source>View the subject from above</source>
        <translation>从上方观察受试者</translation>
    </message>
    <message>
        <source>3/4</source>
        <translation>3/4 视角</translation>
    </message>
    <message>
        <source>The default view from the front right, slightly above. Drag with the right mouse button to orbit, scroll to zoom.</source>
        <translation>默认视角：从右前方略高处观察。按住鼠标右键拖动可旋转视角，滚动滚轮可缩放。</translation>
    </message>
</context>
<context>
    <name>rehab::ui::TargetRangeDialog</name>
    <message>
        <source>Patient&apos;s target ranges</source>
        <translation>患者的目标范围</translation>
    </message>
    <message>
        <source>Set target</source>
        <translation>设定目标</translation>
    </message>
    <message>
        <source>Use the normal range</source>
        <translation>使用正常范围</translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation>角度：</translation>
    </message>
    <message>
        <source>Target minimum:</source>
        <translation>目标最小值：</translation>
    </message>
    <message>
        <source>Target maximum:</source>
        <translation>目标最大值：</translation>
    </message>
    <message>
        <source>A target replaces the published normal range of this angle for this patient: the curves shade it and the range bars warn outside it. Negative values are the opposite direction (extension, adduction, external rotation, ...).</source>
        <translation>目标将替代该患者此角度的已发表正常范围：曲线以阴影显示目标，超出时范围条发出警告。负值表示相反方向（伸展、内收、外旋等）。</translation>
    </message>
    <message>
        <source>Normal range, AAOS: %1° to %2°.</source>
        <translation>正常范围（AAOS）：%1° 至 %2°。</translation>
    </message>
    <message>
        <source>This patient&apos;s target: %1° to %2°.</source>
        <translation>该患者的目标：%1° 至 %2°。</translation>
    </message>
    <message>
        <source>No target set: the normal range applies.</source>
        <translation>未设定目标：适用正常范围。</translation>
    </message>
    <message>
        <source>Not set: %1</source>
        <translation>未设定：%1</translation>
    </message>
    <message>
        <source>Target set for %1.</source>
        <translation>已为%1设定目标。</translation>
    </message>
    <message>
        <source>%1 uses the normal range again.</source>
        <translation>%1 重新使用正常范围。</translation>
    </message>
    <message>
        <source>Not changed: %1</source>
        <translation>未更改：%1</translation>
    </message>
</context>
<context>
    <name>rehab::ui::WorkstationContext</name>
    <message>
        <source>Target ranges in the settings file that could not be used (the normal range applies): %1</source>
        <translation>设置文件中无法使用的目标范围（适用正常范围）：%1</translation>
    </message>
    <message>
        <source>Choose a patient first: a target range belongs to a patient.</source>
        <translation>请先选择患者：目标范围属于某位患者。</translation>
    </message>
</context>
</TS>
