#pragma once
// A one-line label that never widens its pane (issue 18): text longer than the room it has
// is elided with "...", and the whole text is its tooltip. A QLabel asks for the width of
// its whole text, so a frame line that grows would push the splitter and move the image
// under the cursor.
#include <QLabel>

namespace uscal::ui {

class ElidedLabel : public QLabel {
  Q_OBJECT
 public:
  explicit ElidedLabel(QWidget* parent = nullptr);

  void SetFullText(const QString& text);
  const QString& full_text() const { return full_text_; }
  // True when the text shown is shortened.
  bool elided() const { return text() != full_text_; }

  QSize minimumSizeHint() const override;
  QSize sizeHint() const override;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void Elide();

  QString full_text_;
};

}  // namespace uscal::ui
