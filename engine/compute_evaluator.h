#pragma once
// The GPU compute evaluator: evaluates every surface of a GpuModel on its parameter grid (about
// grid x grid samples per surface, even in arc length over the model and laid per knot span so
// that neighbouring surfaces share their samples along seams: engine/compute_grid.h) into a vertex
// buffer of positions and unit normals. The grid rows' and columns' bases are tabulated once per
// grid, by the first evaluation recorded after planning it (shaders/tabulate_columns.comp); each
// evaluation then runs one workgroup per block of grid rows (shaders/evaluate_grid.comp), and the
// vertices on seams take their owner's positions (shaders/seam_copy.comp), so surfaces meet bitwise.

#include "engine/compute_grid.h"
#include "engine/gpu_model.h"

namespace mf {

// A surface's grid columns (samples v) in runs of up to gpu::kRunColumns consecutive columns inside
// one knot span, which the evaluation shares work over: the span that the tabulation pass finds
// (the same mfFindSpan on the same float knots and samples).
std::vector<gpu::GpuColumnRun> columnRuns(const Surface<double>& surface, std::span<const double> v);

class ComputeEvaluator {
public:
    // The buffers of one grid's plan and output.
    struct GridBuffers {
        Buffer vertices;
        Buffer columns;     // GpuBasisColumn per surface and grid column, tabulated once
        Buffer parameters;  // every surface's u, then v samples (float)
        Buffer copies;      // ComputeGrid::seamCopies
        Buffer blockTable;  // planBlocks()
        Buffer runTable;    // and its column runs
        OwnedDescriptorSet output;
    };

    static Result<std::unique_ptr<ComputeEvaluator>> create(Context& context, const GpuModel& model, int grid);
    // Re-plans for another grid (2..1024), keeping the pipelines, whose creation costs lavapipe
    // about half a second: new buffers and descriptor set, the bases tabulated again by the next
    // record(). Waits for nothing: the previous grid's buffers are handed back, for the caller to
    // keep until no submitted frame reads them. Renderers of the old vertices must be recreated.
    Result<std::unique_ptr<GridBuffers>> setGrid(int grid);

    // Records the dispatch, with barriers: uploads before it, and after it its vertices visible to
    // vertex input, shader reads, transfers and the host; after a (re-)plan, the tabulation first.
    // only[s] false skips surface s (its vertices stay as they were); empty: every surface.
    void record(VkCommandBuffer cmd, std::span<const char> only = {}) const;
    // Records, submits and waits.
    void evaluate();

    const Buffer& vertices() const { return buffers_->vertices; }
    std::vector<gpu::GpuVertex> readVertices() const;
    // Every surface's samples and first vertex; vertex (i, j) of surface s samples (u[i], v[j]).
    const ComputeGrid& grid() const { return grid_; }
    int vertexOffset(int surface) const { return grid_.surfaces[static_cast<size_t>(surface)].firstVertex; }
    int vertexCount() const { return grid_.vertexCount; }

private:
    ComputeEvaluator(Context& context, const GpuModel& model) : context_(context), model_(model) {}
    struct Plan {  // the evaluation's workgroups and the column runs they evaluate
        std::vector<gpu::GpuGridBlock> blocks;
        std::vector<gpu::GpuColumnRun> columnRuns;
    };
    // Sets surfaceBlocks_.
    Plan planBlocks(std::span<const int> firstParameters);
    void recordTabulation(VkCommandBuffer cmd) const;

    struct SurfaceBlocks {  // one surface's blocks in the block table
        int surface, firstBlock, blocks;
        int variant;  // of the evaluation shader
    };

    Context& context_;
    const GpuModel& model_;
    ComputeGrid grid_;
    std::vector<SurfaceBlocks> surfaceBlocks_;  // in block-table order
    std::vector<int> firstParameters_;          // per surface, into the parameter table
    std::unique_ptr<GridBuffers> buffers_;
    mutable bool tabulated_ = false;  // the current grid's bases, by the first record()
    vk::UniquePipeline seamCopy_, tabulate_;
    vk::UniqueDescriptorSetLayout outputLayout_;
    vk::UniquePipelineLayout pipelineLayout_;
    // Variant 1 applies the degenerate-normal rule, 2 evaluates point by point, 3 both; only those
    // the model needs are created.
    static constexpr int kVariants = 4;
    vk::UniquePipeline pipelines_[kVariants];
};

}  // namespace mf
