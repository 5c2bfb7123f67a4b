"""The thesis application: Models A, B and C (:mod:`.models`), Table 3.2 (:mod:`.table`),
Figs. 3.4-3.14 (:mod:`.figures`, :mod:`.studies`) and the conclusions (:mod:`.report`),
built on the public library like any user's application: it may import every layer, and
none imports it."""
