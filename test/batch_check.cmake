# sgsoft_batch end to end on generated bodies: one process; two MPI ranks give the same outputs;
# a batch killed part-way resumes and finishes with the same outputs; a broken shape is recorded
# in failed.tsv and the others go on.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${SYNTH} --out ${WORK}/bodies --count 4 --remesh 0.03 --seed 11 --makehuman ${MAKEHUMAN}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc)
  message(FATAL_ERROR "sgsoft_synth failed")
endif()
file(WRITE ${WORK}/bodies/broken.off "OFF\n3 1 0\n0 0 0\n")
file(WRITE ${WORK}/manifest.txt "bodies/human_0000.off\nbodies/human_0001.off\nbodies/broken.off\nbodies/human_0002.off\nbodies/human_0003.off\n")
set(ARGS --manifest ${WORK}/manifest.txt --template ${TEMPLATE} --threads 1)

execute_process(COMMAND ${BATCH} ${ARGS} --out ${WORK}/one RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "4 described, 0 kept, 1 failed")
  message(FATAL_ERROR "one process: ${rc} ${out}${err}")
endif()
file(READ ${WORK}/one/failed.tsv failed)
if(NOT failed MATCHES "broken\t.*broken.off: the header claims 3 vertices")
  message(FATAL_ERROR "the broken shape should be in failed.tsv with its reason: ${failed}")
endif()

function(expect_same_outputs dir what)
  foreach(id human_0000 human_0001 human_0002 human_0003)
    foreach(file descriptors/${id}.sgdesc maps/${id}.map)
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/one/${file} ${dir}/${file} RESULT_VARIABLE diff)
      if(diff)
        message(FATAL_ERROR "${what}: ${file} differs from the single-process run")
      endif()
    endforeach()
  endforeach()
endfunction()

execute_process(COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                        ${MPIEXEC} --oversubscribe -np 2 ${BATCH} ${ARGS} --out ${WORK}/two
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "rank 1/2")
  message(FATAL_ERROR "two MPI ranks: ${rc} ${out}${err}")
endif()
expect_same_outputs(${WORK}/two "two MPI ranks")

# Killed part-way (whatever it had finished by then), then resumed.
execute_process(COMMAND timeout -s KILL 3 ${BATCH} ${ARGS} --out ${WORK}/killed OUTPUT_QUIET ERROR_QUIET)
execute_process(COMMAND ${BATCH} ${ARGS} --out ${WORK}/killed RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "failed in")
  message(FATAL_ERROR "resumed batch: ${rc} ${out}${err}")
endif()
expect_same_outputs(${WORK}/killed "killed and resumed")
message(STATUS "resumed: ${out}")

# Two shards of a job array cover the manifest between them.
execute_process(COMMAND ${BATCH} ${ARGS} --out ${WORK}/shards --shard 0/2 OUTPUT_QUIET ERROR_QUIET)
execute_process(COMMAND ${BATCH} ${ARGS} --out ${WORK}/shards --shard 1/2 OUTPUT_QUIET ERROR_QUIET)
expect_same_outputs(${WORK}/shards "two shards")

# The repository index over the batch's descriptors: a vertex of an indexed shape finds itself,
# and its template vertex is its line of the stored map.
execute_process(COMMAND ${INDEX} build ${WORK}/one -o ${WORK}/repo.index RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "exact, [0-9]+ descriptors of 4 shapes")
  message(FATAL_ERROR "sgsoft_index build: ${rc} ${out}${err}")
endif()
execute_process(COMMAND ${INDEX} query ${WORK}/repo.index ${WORK}/one/descriptors/human_0002.sgdesc --vertices 7,300
                        --template-coordinates RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(STRINGS ${WORK}/one/maps/human_0002.map map)
list(GET map 7 template7)
list(GET map 300 template300)
if(rc OR NOT out MATCHES "\n7\t${template7}\thuman_0002\t7\t" OR NOT out MATCHES "\n300\t${template300}\thuman_0002\t300\t")
  message(FATAL_ERROR "an indexed vertex should find itself and its template vertex: ${rc} ${out}${err}")
endif()
execute_process(COMMAND ${INDEX} build ${WORK}/one -o ${WORK}/repo-ivf.index --kind ivf --nlist 8 --nprobe 8 OUTPUT_QUIET)
execute_process(COMMAND ${INDEX} evaluate ${WORK}/repo-ivf.index ${WORK}/one/descriptors/human_0001.sgdesc
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "ivf nprobe 8: recall@1 1,")
  message(FATAL_ERROR "an IVF index searching all its cells should agree with exact search: ${rc} ${out}${err}")
endif()
