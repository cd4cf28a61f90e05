<?xml version="1.0" encoding="ISO-8859-1"?>

<precomputed_transform>

    <description>
    US calibration - cambridge phantom (uscal, live)
    </description>

    <computation_date>
    2026 Dec 18 15:56:46
    </computation_date>

    <transformation estimation_error="0.5045289666">
    0.1280581113      -0.0646151068      0.5060078120      -70.8130499679
    0.0465980730      -0.0843502695      -0.8153043668      -43.5151299053
    0.0952328184      0.1281601107      -0.2814869157      52.4140296275
    </transformation>

</precomputed_transform>
