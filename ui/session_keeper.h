#pragma once
// Where the session autosaves, and that nothing is lost there (issue 18). The keeper holds
// the session file and a lock on it (FILE.lock: two windows never write one session; a lock
// left by a killed instance is recognised as stale and taken over). It restores the file
// when it exists, autosaves into it only once data is loaded (an empty session never
// replaces a saved one), and before a new data source replaces a session worth keeping
// (annotations, lines or a calibration) it copies that session aside, beside the file, and
// lists the copy among the recent sessions.
#include <QLockFile>
#include <QObject>
#include <QString>
#include <memory>

#include "ui/session_controller.h"

namespace uscal::ui {

enum class SessionAccess { kReadWrite, kReadOnly };

class SessionKeeper : public QObject {
  Q_OBJECT
 public:
  enum class Outcome {
    kRestored,  // the file existed and is being restored
    kStarted,   // a new session: the file is written once data is loaded
    kLocked,    // another instance holds it (nothing changed; see LockHolder)
    kRefused,   // the session's state does not allow opening now (it said why)
  };

  explicit SessionKeeper(SessionController* controller, QObject* parent = nullptr);

  // Makes `path` the session. kReadOnly restores it without the lock and never writes it.
  Outcome Open(const QString& path, SessionAccess access);
  // Autosaves into `path` from now on (it is written at once when data is loaded); false
  // when another instance holds it.
  bool SaveAs(const QString& path);
  // "process 1234 on host" for a locked file, empty when it is free.
  static QString LockHolder(const QString& path);

  const QString& path() const { return path_; }
  bool read_only() const { return access_ == SessionAccess::kReadOnly; }

 signals:
  // What the user should know (restored, kept aside, opened read-only).
  void message(const QString& text);
  void sessionChanged(const QString& path, bool read_only);

 private:
  bool TakeLock(const QString& path);
  void OnStateChanged(SessionState state);
  // Copies the file aside when it holds work and a new data source is about to replace it.
  void KeepPrevious();

  SessionController* controller_;
  QString path_;
  SessionAccess access_ = SessionAccess::kReadWrite;
  std::unique_ptr<QLockFile> lock_;
  bool restoring_ = false;  // the load under way is the restore of path_ itself
  bool holding_writes_ = false;  // the previous session could not be copied aside
  QString pending_message_;      // for the end of the load under way
};

}  // namespace uscal::ui
