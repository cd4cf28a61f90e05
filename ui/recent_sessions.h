#pragma once
// The recent-sessions list (issue 18): the session files the studio autosaved into or
// opened, newest first, remembered in the user's settings.
#include <QString>
#include <QStringList>

namespace uscal::ui {

// The files of the list that still exist, newest first (at most kRecentSessionCount).
QStringList RecentSessions();
// Puts `path` first in the list.
void RememberSession(const QString& path);

constexpr int kRecentSessionCount = 10;

}  // namespace uscal::ui
