#pragma once
// The annotation steps of `uscal-studio --screenshot F --screenshot-step STEP` (issue 8), on
// the embedded simulated cross-wire scan, through the window's own widgets:
// - annotate: clicks (synthetic mouse events at the truth plus seeded 0.5 px noise) on most
//   frames, suggestions accepted with Enter on others, a few skipped, one wrong click; the
//   frame shown with its point, its suggestion and the magnifier;
// - residuals: the same, then the residual list (the Frames tab) sorted worst first, at the
//   worst frame;
// - walkthrough: 50 frames annotated with the keyboard only, as a user who accepts a
//   suggestion (Enter) when it lies within kAcceptablePx of the cross and otherwise skips
//   (S); prints the keys pressed, the suggestions accepted, their error against the truth
//   and the wall time;
// - results before / after: annotated as for "annotate", then the Results tab before
//   calibrating (what to do next) or after it.
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <random>
#include <vector>

#include "ui/main_window.h"

namespace uscal::ui {

class AnnotationWorkspace;

class AnnotationDemo : public QObject {
  Q_OBJECT
 public:
  enum class Goal { kAnnotate, kResiduals, kWalkthrough, kResultsBefore, kResultsAfter };
  // A user looking at the screen takes a suggestion this close to the cross (pixels; 0.17
  // mm at the demo's 40 mm depth), and would click or skip otherwise.
  static constexpr double kAcceptablePx = 2.0;
  static constexpr int kWalkthroughFrames = 50;

  AnnotationDemo(MainWindow* window, Goal goal, QObject* parent = nullptr);
  // Loads the demo scan; the goal is worked on once every frame has its suggestion.
  void Start();

 signals:
  void finished(bool ok, const QString& message);

 private:
  void OnResults();
  void AnnotateByHand();
  void WalkthroughStep();
  void PressKey(int key);
  void ClickImagePoint(double u, double v);
  void Finish(bool ok, const QString& message);
  AnnotationWorkspace* Workspace();

  MainWindow* window_;
  Goal goal_;
  bool annotating_ = false;
  bool done_ = false;
  bool calibrate_requested_ = false;
  std::mt19937_64 random_{8};
  // Walkthrough figures.
  QElapsedTimer clock_;
  int keys_ = 0;
  std::vector<double> accepted_errors_px_;
};

}  // namespace uscal::ui
