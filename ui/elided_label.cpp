#include "ui/elided_label.h"

#include <QFontMetrics>
#include <QResizeEvent>

namespace uscal::ui {

ElidedLabel::ElidedLabel(QWidget* parent) : QLabel(parent) {
  setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  setTextFormat(Qt::PlainText);
}

void ElidedLabel::SetFullText(const QString& text) {
  full_text_ = text;
  Elide();
}

QSize ElidedLabel::minimumSizeHint() const { return {0, QLabel::minimumSizeHint().height()}; }

QSize ElidedLabel::sizeHint() const { return {0, QLabel::sizeHint().height()}; }

void ElidedLabel::resizeEvent(QResizeEvent* event) {
  QLabel::resizeEvent(event);
  Elide();
}

void ElidedLabel::Elide() {
  const int room = contentsRect().width();
  const QString shown = fontMetrics().elidedText(full_text_, Qt::ElideRight, std::max(room, 0));
  setText(shown);
  setToolTip(shown == full_text_ ? QString() : full_text_);
}

}  // namespace uscal::ui
