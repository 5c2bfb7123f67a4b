"""The model: the train graph (:mod:`.train`), train files (:mod:`.trainfile`), the
planetary builder (:mod:`.planetary`), planetary set recognition (:mod:`.sets`), body
sizes (:mod:`.sizes`) and the analyses a train may call (:mod:`.services`).

Imports :mod:`geartrain.components`, :mod:`geartrain.quantities` and
:mod:`geartrain.geometry` only. The train's analysis shortcuts (``train.modes()``)
call the layers above through :mod:`.services`, which those layers fill in; the model
never imports them.
"""
