# json: a small strict parser and a round-tripping writer (std only).
quatview_module(json)
