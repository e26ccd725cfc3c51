// How the UI tests reach a page's widgets: by the object name the page gives each of them (the
// test-facing names are listed in docs/architecture.md, "Object names the tests use"), not by
// accessors that exist only for the tests. A missing or ambiguous name fails the test with a
// message naming it instead of handing back a null pointer to crash on.
#pragma once

#include <QObject>
#include <QString>
#include <gtest/gtest.h>
#include <memory>
#include <stdexcept>
#include <string>

namespace rehab::test {

/// Thrown after the failure is recorded, so that the test stops at the missing widget; GoogleTest
/// reports an exception escaping a test body as that test's failure. Code that runs inside Qt's
/// event loop (a slot, a QTimer::singleShot lambda) catches it: no exception may cross Qt.
class MissingChild : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The one descendant of `parent` of type T named `name`. Fails the test (and throws MissingChild)
/// when there is none or more than one.
template <class T>
T* child(const QObject* parent, const char* name) {
    const std::string typeName = T::staticMetaObject.className();
    if (parent == nullptr) {
        ADD_FAILURE() << "no parent to look for the " << typeName << " '" << name << "' in";
        throw MissingChild(name);
    }
    const QList<T*> found = parent->findChildren<T*>(QString::fromUtf8(name));
    if (found.size() != 1) {
        ADD_FAILURE() << (found.isEmpty() ? "no " : "more than one ") << typeName << " named '"
                      << name << "' under " << parent->metaObject()->className() << " '"
                      << parent->objectName().toStdString() << "'";
        throw MissingChild(name);
    }
    return found.front();
}

template <class T>
T* child(const QObject& parent, const char* name) {
    return child<T>(&parent, name);
}

template <class T, class Parent>
T* child(const std::unique_ptr<Parent>& parent, const char* name) {
    return child<T>(parent.get(), name);
}

} // namespace rehab::test
