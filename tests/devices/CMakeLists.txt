# Device tests are added here.
