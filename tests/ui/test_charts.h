// The series of a chart, for UI tests: a QChart and its series are no QObject children of the page
// that shows them (the QChartView's scene holds the chart), so a test finds the view by its object
// name and the series by theirs inside the view's chart.
#pragma once

#include "test_widgets.h"

#include <QChartView>

namespace rehab::test {

/// The series of type T named `name` in the chart of the QChartView named `view` under `parent`.
template <class T, class Parent>
T* series(const Parent& parent, const char* view, const char* name) {
    return child<T>(child<QChartView>(parent, view)->chart(), name);
}

} // namespace rehab::test
