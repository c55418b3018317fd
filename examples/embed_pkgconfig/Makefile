# embed_pkgconfig: build against an installed quatview with pkg-config:
#   make PKG_CONFIG_PATH=PREFIX/lib/pkgconfig    (not needed for /usr or /usr/local)
#   ./embed_pkgconfig
CXX ?= g++
CXXFLAGS ?= -O2 -Wall -Wextra
PKGS = quatview-trackball

embed_pkgconfig: main.cpp
	$(CXX) -std=c++17 $(CXXFLAGS) $$(pkg-config --cflags $(PKGS)) -o $@ main.cpp $$(pkg-config --libs $(PKGS))

clean:
	rm -f embed_pkgconfig

.PHONY: clean
