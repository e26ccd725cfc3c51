// The recording protocol on the Capture page (issue 20): before Record, the clinician picks the
// movements to ask for (a preset such as "Upper limb, right", then ticks and reorders); while
// recording, the current step is shown as a prompt with Next step / Previous step. The panel only
// shows and edits; the Capture page runs the steps (session::ProtocolRun) and stores them.
#pragma once

#include "rehab/motion/movement_protocol.h"

#include <QStringList>
#include <QWidget>
#include <vector>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QToolButton;
QT_END_NAMESPACE

namespace rehab::ui {

/// The clinician's name of a protocol preset (translated).
QString protocolPresetLabel(motion::ProtocolPreset preset);
/// What the patient is asked to do for a movement (translated), e.g. "bend and straighten the
/// elbow as far as you can".
QString protocolInstruction(motion::AngleChannel channel);

class ProtocolPanel : public QWidget {
    Q_OBJECT
public:
    explicit ProtocolPanel(QWidget* parent = nullptr);

    /// The protocol's choice (title, preset, Edit) in one row. Not in the panel's own layout: the
    /// owner places it (the Capture page: beside Record).
    QWidget* headerWidget() const { return m_header; }

    // Object names the tests find these parts by (findChild); keep them stable. The first two are
    // in headerWidget(), so they are found under the widget that shows it:
    // - "protocolPresetCombo" (QComboBox): Item 0 applies nothing; the others are the presets in
    //   allProtocolPresets() order.
    // - "protocolEditButton" (QToolButton): Shows the movement list and its arrows (checkable; the
    //   list is folded away otherwise, so that the page keeps its room for the curves).
    // - "protocolMovementList" (QListWidget): Every movement, checkable; the ticked ones in list
    //   order are the protocol.
    // - "protocolPromptLabel" (QLabel)
    // - "protocolNextButton" (QPushButton)

    /// The ticked movements in list order.
    std::vector<motion::ProtocolMovement> protocol() const;
    /// Their keys (channel names), as the store keeps them.
    QStringList protocolKeys() const;
    /// Ticks these movements (unknown keys ignored) and puts them first in this order.
    void setProtocolKeys(const QStringList& keys);
    void applyPreset(motion::ProtocolPreset preset);

    /// While recording: shows step `index` (0-based) of the protocol as a prompt, or that every
    /// step is done (index == step count); editing is off. Without a protocol says so.
    void showStep(int index);
    /// Not recording: editing is on again, the prompt says what Record will ask for.
    void showEditing();

Q_SIGNALS:
    /// The clinician changed the protocol (ticked, reordered or chose a preset).
    void protocolEdited();
    void nextStepRequested();
    void previousStepRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void moveCurrent(int by);
    void refreshPrompt();

    QWidget* m_header = nullptr;
    QLabel* m_title = nullptr;
    QComboBox* m_presetCombo = nullptr;
    QToolButton* m_editButton = nullptr;
    QListWidget* m_list = nullptr;
    QToolButton* m_upButton = nullptr;
    QToolButton* m_downButton = nullptr;
    QLabel* m_prompt = nullptr;
    QPushButton* m_previousButton = nullptr;
    QPushButton* m_nextButton = nullptr;
    bool m_recording = false;
    int m_step = 0;
    bool m_updating = false;
};

} // namespace rehab::ui
