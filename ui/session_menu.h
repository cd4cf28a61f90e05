#pragma once
// The "Session" menu (issue 18): open a session, open a recent one, save as (autosave into
// another file from now on); and the question asked when a session is open elsewhere.
#include <QMenu>

#include "ui/session_keeper.h"

namespace uscal::ui {

enum class WhenLocked { kAsk, kOpenReadOnly };

// Opens `path` through the keeper; when another instance holds it, asks (or opens it
// read-only without asking). kLocked means the user declined.
SessionKeeper::Outcome OpenSessionAsking(SessionKeeper* keeper, const QString& path,
                                         WhenLocked when_locked, QWidget* dialog_parent);

class SessionMenu : public QMenu {
  Q_OBJECT
 public:
  SessionMenu(SessionKeeper* keeper, QWidget* parent);

 private:
  void FillRecent();

  SessionKeeper* keeper_;
  QMenu* recent_;
};

}  // namespace uscal::ui
