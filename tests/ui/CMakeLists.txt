# GUI tests are added here (label gui, run under xvfb-run).
