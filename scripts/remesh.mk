# Remesh every mesh of a folder with ssq, one rule per stage, with real file
# dependencies: changing an input or an option reruns only what depends on it.
#
#   make -f scripts/remesh.mk MESHES=meshes OUT=remeshed -j2
#   make -f scripts/remesh.mk MESHES=meshes OUT=remeshed TARGET_FACES=5000 -j2   # reruns from the band choice on
#
# Needs jq. Installed as PREFIX/share/ssq/remesh.mk. For each MESHES/NAME.obj (or .off, .ply, .stl)
# it makes OUT/NAME.quads.obj and OUT/NAME/quality.json, with every intermediate in OUT/NAME/.
# As ssq-quadrangulate does, every stage works on OUT/NAME/surface.obj: the input, bisected
# first when it is tessellated coarser than its quads (ssq-bisect --if-coarse); the quality is
# measured against the input.

MESHES ?= meshes
OUT ?= remeshed
SSQ_BIN ?= $(patsubst %/,%,$(dir $(shell command -v ssq-laplace 2>/dev/null)))
# The band search's size. Unlike ssq-quadrangulate, which widens it by itself,
# the rules run one search: for targets beyond ~80 × 1.4 patches (e.g. 20000
# faces at d = 8), raise both in proportion (say 3500 and 290).
COARSE_VERTICES ?= 1000
BAND_PAIRS ?= 81
CANDIDATES ?= 20
MAX_CANDIDATES ?= 8
DENSITY ?= 8
# X,Y,Z: prefer eigenfunctions whose gradient follows it (ssq-select --align).
ALIGN ?=
# Empty: 0.6 × the input's vertex count.
TARGET_FACES ?=

ssq = $(if $(SSQ_BIN),$(SSQ_BIN)/,)ssq-$(1)
inputs := $(wildcard $(MESHES)/*.obj $(MESHES)/*.off $(MESHES)/*.ply $(MESHES)/*.stl)
names := $(basename $(notdir $(inputs)))
input_of = $(firstword $(wildcard $(MESHES)/$(1).obj $(MESHES)/$(1).off $(MESHES)/$(1).ply $(MESHES)/$(1).stl))

.PHONY: all clean FORCE
.DELETE_ON_ERROR:
.SECONDARY:
.SECONDEXPANSION:

all: $(names:%=$(OUT)/%.quads.obj) $(names:%=$(OUT)/%/quality.json)

clean:
	rm -rf $(OUT)

# Option files: rewritten only when the options of a stage change, so that
# the stage (and what follows it) reruns exactly then.
$(OUT)/%/simplify.opts: FORCE
	@mkdir -p $(@D); echo '$(COARSE_VERTICES)' | cmp -s - $@ || echo '$(COARSE_VERTICES)' > $@
$(OUT)/%/spectrum.opts: FORCE
	@mkdir -p $(@D); echo '$(BAND_PAIRS)' | cmp -s - $@ || echo '$(BAND_PAIRS)' > $@
$(OUT)/%/band.opts: FORCE
	@mkdir -p $(@D); echo '$(BAND_PAIRS) $(TARGET_FACES) $(DENSITY)' | cmp -s - $@ || echo '$(BAND_PAIRS) $(TARGET_FACES) $(DENSITY)' > $@
$(OUT)/%/select.opts: FORCE
	@mkdir -p $(@D); echo '$(CANDIDATES) $(MAX_CANDIDATES) $(TARGET_FACES) $(DENSITY)' | cmp -s - $@ || echo '$(CANDIDATES) $(MAX_CANDIDATES) $(TARGET_FACES) $(DENSITY)' > $@
$(OUT)/%/align.opts: FORCE
	@mkdir -p $(@D); echo '$(ALIGN)' | cmp -s - $@ || echo '$(ALIGN)' > $@
$(OUT)/%/remesh.opts: FORCE
	@mkdir -p $(@D); echo '$(TARGET_FACES)' | cmp -s - $@ || echo '$(TARGET_FACES)' > $@

# The surface the stages work on. Rewritten only when it changes, so that a new
# target reruns the stages before the band choice only if the bisection
# changed (the bisection itself then runs at every make: a fraction of a second).
$(OUT)/%/surface.obj: $$(call input_of,$$*) $(OUT)/%/remesh.opts
	$(call ssq,bisect) $< --if-coarse $(if $(TARGET_FACES),--target-faces $(TARGET_FACES)) -o $@.new
	@cmp -s $@.new $@ && rm $@.new || mv $@.new $@

# §3.2: coarse approximation, its spectrum and the band table.
$(OUT)/%/coarse.obj $(OUT)/%/coarse.M.mtx: $(OUT)/%/surface.obj $(OUT)/%/simplify.opts
	$(call ssq,simplify) $< -n $(COARSE_VERTICES) -o $(OUT)/$*/coarse.obj --mass $(OUT)/$*/coarse.M.mtx
$(OUT)/%/coarse.L.mtx: $(OUT)/%/coarse.obj
	$(call ssq,laplace) $< -o $@
$(OUT)/%/coarse.eigs.json: $(OUT)/%/coarse.L.mtx $(OUT)/%/coarse.M.mtx $(OUT)/%/spectrum.opts
	$(call ssq,eigs) $< --mass $(OUT)/$*/coarse.M.mtx -k $(BAND_PAIRS) -o $@
$(OUT)/%/band.json: $(OUT)/%/coarse.obj $(OUT)/%/coarse.eigs.json $(OUT)/%/band.opts
	$(call ssq,band) $< $(OUT)/$*/coarse.eigs.json --csv $(OUT)/$*/band.csv \
	  --fine-vertices $$(sed -n 's/^%ssq fine_vertices=//p' $(OUT)/$*/coarse.M.mtx) \
	  $(if $(TARGET_FACES),--target-faces $(TARGET_FACES)) --density $(DENSITY) -o $@

# Eq. 4: the pairs of the full mesh nearest the chosen eigenvalue.
$(OUT)/%/L.mtx $(OUT)/%/M.mtx: $(OUT)/%/surface.obj
	$(call ssq,laplace) $< -o $(OUT)/$*/L.mtx --mass $(OUT)/$*/M.mtx
$(OUT)/%/eigs.json: $(OUT)/%/L.mtx $(OUT)/%/M.mtx $(OUT)/%/band.json $(OUT)/%/select.opts
	$(call ssq,eigs) $< --mass $(OUT)/$*/M.mtx -k $(CANDIDATES) \
	  --sigma $$(jq .choice.mass_adjusted_eigenvalue $(OUT)/$*/band.json) -o $@

# §5.4: the base complex; §5.1–5.2: relaxation; §5.3: remeshing.
$(OUT)/%/complex.json $(OUT)/%/select.json: $(OUT)/%/surface.obj $(OUT)/%/eigs.json $(OUT)/%/band.json $(OUT)/%/select.opts $(OUT)/%/align.opts
	$(call ssq,select) $< $(OUT)/$*/eigs.json --max-candidates $(MAX_CANDIDATES) \
	  --target-patches $$(jq .choice.target_patches $(OUT)/$*/band.json) $(if $(ALIGN),--align $(ALIGN)) \
	  --winner $(OUT)/$*/complex.json -o $(OUT)/$*/select.json
# Best effort, as ssq-quadrangulate relaxes: the parameterization is written
# even when merged arcs or folds are left, and quality.json says whether the
# quad mesh is valid. (The driver also tries the next candidates; these rules
# take the winner of ssq-select.)
$(OUT)/%/param.json: $(OUT)/%/surface.obj $(OUT)/%/complex.json
	$(call ssq,relax) $< $(OUT)/$*/complex.json --best-effort -o $@
$(OUT)/%.quads.obj: $(OUT)/%/surface.obj $(OUT)/%/param.json $(OUT)/%/remesh.opts
	$(call ssq,remesh) $< $(OUT)/$*/param.json \
	  --target-faces $$(jq .generator.parameters.target_faces $(OUT)/$*/band.json) -o $@
$(OUT)/%/quality.json: $$(call input_of,$$*) $(OUT)/%.quads.obj
	$(call ssq,quality) $< $(OUT)/$*.quads.obj --json -o $@
