# Built-in phantom definitions, icons and default settings are installed from here.
