# grove_media: jobs composed from the renderer - the render batch (`grove render`, `--batch`,
# the studio's export) and trajectory videos - linked by grove and grove-studio. Not in
# render/, so the renderer stays "engine state -> pixels" below engine/project; not in engine/,
# because it links the renderer and with it OSMesa (engine links no GL). The namespace stays
# grove::render (its API is rendering requests). app -> media -> render -> engine.
grove_library(media grove::render grove::sim PkgConfig::TOMLPP nlohmann_json::nlohmann_json)
